//! `frf`, `modes` and `power` rendered: JSON for programs (serde from the application
//! layer's result types), CSV and tables for people. The numbers are `seatdyn_app`'s.

use crate::csv_out::Out;
use crate::model::Loaded;
use seatdyn::power::PowerOptions;
use seatdyn_app::frf::Response;

/// `--freq`: `START:STOP:STEP`, `log:START:STOP:N` or `F1,F2,…` ([`crate::grid`]).
pub fn parse_grid(s: &str) -> Result<Vec<f64>, String> {
    Ok(seatdyn_app::grid::parse("--freq", s)?)
}

/// How `seatdyn frf` prints: JSON, CSV (magnitude and phase, or `complex` real and
/// imaginary parts, of the `dofs` listed, default all) or a text table.
pub struct FrfFormat<'a> {
    pub json: bool,
    pub csv: bool,
    pub complex: bool,
    pub dofs: Option<&'a str>,
}

/// `--dofs a,b,…` as indices (all DOFs without it).
fn dof_selection(l: &Loaded, dofs: Option<&str>) -> Result<Vec<usize>, String> {
    let Some(list) = dofs else {
        return Ok((0..l.desc.n_dof()).collect());
    };
    list.split(',')
        .map(|d| {
            l.desc.dof_index(d.trim()).ok_or_else(|| {
                let all: Vec<&str> = l.desc.dofs.iter().map(|d| d.name.as_str()).collect();
                format!(
                    "--dofs: model `{}` has no DOF `{d}`{} (it has: {})",
                    l.desc.name,
                    seatdyn_core::suggest::did_you_mean(d.trim(), all.iter().copied()),
                    all.join(", ")
                )
            })
        })
        .collect::<Result<Vec<usize>, String>>()
        .and_then(|v| match seatdyn_app::options::first_repeat(&v) {
            // Two columns with one header.
            Some(&d) => Err(format!(
                "--dofs {list}: `{}` is listed twice",
                l.desc.dofs[d].name
            )),
            None => Ok(v),
        })
}

/// The CSV of `seatdyn frf --csv`: `freq_hz`, then per DOF `<dof>_mag`, `<dof>_phase_deg`
/// (or `<dof>_re`, `<dof>_im`), with `_rad_m` on a rotation's response per metre of input.
fn frf_csv(l: &Loaded, r: &Response, fmt: &FrfFormat) -> Result<String, String> {
    let f = &r.freq_hz;
    let sel = dof_selection(l, fmt.dofs)?;
    let mut head = vec!["freq_hz".to_string()];
    for &i in &sel {
        let d = &l.desc.dofs[i];
        let unit = if d.kind == seatdyn_core::DofKind::Theta {
            "_rad_m"
        } else {
            ""
        };
        let n = crate::csv_out::name(&d.name);
        if fmt.complex {
            head.push(format!("{n}_re{unit}"));
            head.push(format!("{n}_im{unit}"));
        } else {
            head.push(format!("{n}_mag{unit}"));
            head.push(format!("{n}_phase_deg"));
        }
    }
    let rows: Vec<Vec<f64>> = (0..f.len())
        .map(|j| {
            let mut row = vec![f[j]];
            for &i in &sel {
                let (re, im) = r.response.0[i].1[j];
                let z = seatdyn::C64::new(re, im);
                if fmt.complex {
                    row.extend([z.re, z.im]);
                } else {
                    row.extend([z.norm(), z.arg().to_degrees()]);
                }
            }
            row
        })
        .collect();
    crate::csv_out::table(&head, &rows)
}

pub fn frf(l: &Loaded, input: &str, freq: &str, fmt: &FrfFormat) -> Result<(), String> {
    let req = seatdyn_app::frf::Request {
        input: input.to_string(),
        freq_hz: parse_grid(freq)?,
    };
    let r = seatdyn_app::frf::run(l, &req)?;
    if fmt.csv {
        print!("{}", frf_csv(l, &r, fmt)?);
    } else if fmt.json {
        crate::validate::print_json(&crate::csv_out::value(&r)?, false)?;
    } else {
        println!(
            "{}: |response| per unit {input} (m/{u}; rad/{u} for rotations)",
            r.model,
            u = r.input_unit
        );
        print!("{:>8}", "f [Hz]");
        for d in &r.dof {
            print!("{d:>9}");
        }
        println!();
        for (j, hz) in r.freq_hz.iter().enumerate() {
            print!("{hz:>8.3}");
            for (_, q) in r.response.iter() {
                let (re, im) = q[j];
                print!("{:>9.4}", re.hypot(im));
            }
            println!();
        }
    }
    Ok(())
}

/// `seatdyn modes --csv`: the undamped modes, or with `damped` the poles (eigenvalues of A).
fn modes_csv(m: &seatdyn_app::modes::Modes, damped: bool) -> Result<String, String> {
    use crate::csv_out::{name, num};
    let mut s = String::new();
    if damped {
        s += "pole,re_1_s,im_rad_s,freq_hz,damped_hz,zeta,real,dominant_dof\n";
        for (k, p) in m.damped.iter().enumerate() {
            let cells = [p.re, p.im, p.freq_hz, p.damped_hz, p.zeta].map(num);
            let cells: Vec<String> = cells.into_iter().collect::<Result<_, _>>()?;
            s += &format!(
                "{},{},{},{}\n",
                k + 1,
                cells.join(","),
                u8::from(p.real),
                p.dominant_dof.as_deref().map(name).unwrap_or_default()
            );
        }
    } else {
        s += "mode,freq_hz,dominant_dof,energy_share\n";
        for (k, x) in m.undamped.iter().enumerate() {
            s += &format!(
                "{},{},{},{}\n",
                k + 1,
                num(x.freq_hz)?,
                name(&x.dominant_dof),
                num(x.energy_share)?
            );
        }
    }
    Ok(s)
}

pub fn modes(l: &Loaded, out: Out, damped: bool) -> Result<(), String> {
    let m = seatdyn_app::modes::run(l)?;
    match out {
        Out::Csv => print!("{}", modes_csv(&m, damped)?),
        Out::Json => crate::validate::print_json(&crate::csv_out::value(&m)?, false)?,
        Out::Text => modes_text(&m),
    }
    Ok(())
}

fn modes_text(m: &seatdyn_app::modes::Modes) {
    println!("{}: undamped modes (K phi = w^2 M phi)", m.model);
    println!(
        "{:>4} {:>10} {:>10} {:>8}",
        "#", "f [Hz]", "dominant", "share"
    );
    for (k, x) in m.undamped.iter().enumerate() {
        println!(
            "{:>4} {:>10.4} {:>10} {:>7.0}%",
            k + 1,
            x.freq_hz,
            x.dominant_dof,
            100.0 * x.energy_share
        );
    }
    println!("\ndamped poles (eigenvalues of A)");
    println!(
        "{:>4} {:>10} {:>10} {:>10}",
        "#", "f_n [Hz]", "zeta", "dominant"
    );
    for (k, p) in m.damped.iter().enumerate() {
        let z = if p.real {
            "real".to_string()
        } else {
            format!("{:.4}", p.zeta)
        };
        println!(
            "{:>4} {:>10.4} {:>10} {:>10}",
            k + 1,
            p.freq_hz,
            z,
            p.dominant_dof.as_deref().unwrap_or_default()
        );
    }
}

/// The power options of `seatdyn power` (and `sweep`) from their written form.
pub fn power_options(
    l: &Loaded,
    input: &str,
    weighted: bool,
    dampers: &str,
    combine: &str,
    weightings: &[String],
) -> Result<PowerOptions, String> {
    let spec = seatdyn_app::options::PowerSpec {
        input,
        weighted,
        dampers,
        combine,
        weightings,
    };
    Ok(seatdyn_app::options::power(&l.desc, &spec)?)
}

pub fn power(
    l: &Loaded,
    opts: &PowerOptions,
    input: &str,
    freq: &str,
    out_fmt: Out,
) -> Result<(), String> {
    let req = seatdyn_app::power::Request {
        options: opts.clone(),
        input: input.to_string(),
        freq_hz: parse_grid(freq)?,
    };
    let ap = seatdyn_app::power::run(l, &req)?;
    if out_fmt == Out::Csv {
        // freq_hz, total_w, then each counted damper's power at that tone.
        let mut head = vec!["freq_hz".to_string(), "total_w".to_string()];
        head.extend(
            ap.dampers
                .iter()
                .map(|d| format!("{}_w", crate::csv_out::name(d))),
        );
        let rows: Vec<Vec<f64>> = (0..ap.freq_hz.len())
            .map(|j| {
                let mut r = vec![ap.freq_hz[j], ap.per_freq_w[j]];
                r.extend(ap.per_damper_per_freq.iter().map(|d| d[j]));
                r
            })
            .collect();
        print!("{}", crate::csv_out::table(&head, &rows)?);
        return Ok(());
    }
    let out = crate::csv_out::value(&ap)?;
    crate::validate::whole(&out)?;
    if out_fmt == Out::Json {
        println!("{out}");
    } else {
        power_text(&ap);
    }
    Ok(())
}

fn power_text(ap: &seatdyn_app::power::ToneSum) {
    println!(
        "{}: {} absorbed power, {}\n{} tones; total = {}",
        ap.model,
        if ap.weighted {
            "weighted"
        } else {
            "unweighted"
        },
        ap.amplitude,
        ap.tones,
        ap.definition
    );
    println!("{:>10} {:>12}", "f [Hz]", "P [W]");
    for (hz, p) in ap.freq_hz.iter().zip(&ap.per_freq_w) {
        println!("{hz:>10.3} {p:>12.4}");
    }
    println!("{:>10} {:>12.4}\n", "total", ap.total_w);
    if let Some(a) = ap.per_axis_w {
        println!("by floor axis: x0 {:.4} W, z0 {:.4} W", a.x, a.z);
    }
    println!("by damper:");
    for (n, v) in ap.per_damper_w.iter() {
        println!("  {n:<22} {v:>12.4} W");
    }
    println!("by body:");
    for (n, v) in ap.per_body_w.iter() {
        println!("  {n:<22} {v:>12.4} W");
    }
}
