//! `frf`, `modes` and `power` commands: JSON for programs, tables for people.

use crate::csv_out::Out;
use crate::model::Loaded;
use seatdyn::frf::{FrequencyResponse, Input};
use seatdyn::power::{absorbed_power, Amplitude, Combination, DamperSet, PowerOptions};
use seatdyn_core::{PartRole, WeightingClass};
use serde_json::{json, Map, Value};

/// `--freq`: `START:STOP:STEP`, `log:START:STOP:N` or `F1,F2,…` ([`crate::grid`]).
pub fn parse_grid(s: &str) -> Result<Vec<f64>, String> {
    Ok(seatdyn_app::grid::parse("--freq", s)?)
}

/// `--input NAME`: one of the model's inputs (`x0`, `z0` for a model that declares none);
/// on a model with named inputs `x0`/`z0` mean every ground moving rigidly along x or z.
pub fn parse_input(desc: &seatdyn_core::ModelDescription, s: &str) -> Result<Input, String> {
    Input::named(desc, s).map_err(|e| format!("--input {e}"))
}

/// Unit of input `s` (for the response's per-unit label).
fn input_unit(desc: &seatdyn_core::ModelDescription, s: &str) -> &'static str {
    desc.input_index(s).map_or("m", |j| desc.inputs[j].unit())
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
        .collect()
}

/// The CSV of `seatdyn frf --csv`: `freq_hz`, then per DOF `<dof>_mag`, `<dof>_phase_deg`
/// (or `<dof>_re`, `<dof>_im`), with `_rad_m` on a rotation's response per metre of input.
fn frf_csv(
    l: &Loaded,
    f: &[f64],
    r: &FrequencyResponse,
    fmt: &FrfFormat,
) -> Result<String, String> {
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
                let z = r.q[(i, j)];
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
    let u = parse_input(&l.desc, input)?;
    let f = parse_grid(freq)?;
    let r = FrequencyResponse::compute(&l.desc, &l.params, &f, u);
    if let Some(j) = (0..f.len()).find(|&j| r.q.column(j).iter().any(|z| !z.is_finite())) {
        return Err(format!(
            "the response at {} Hz is not finite for these parameters; nothing was printed",
            f[j]
        ));
    }
    if fmt.csv {
        print!("{}", frf_csv(l, &f, &r, fmt)?);
    } else if fmt.json {
        let mut resp = Map::new();
        for (i, d) in l.desc.dofs.iter().enumerate() {
            resp.insert(
                d.name.clone(),
                Value::Array(r.dof(i).iter().map(|z| json!([z.re, z.im])).collect()),
            );
        }
        let dof: Vec<&str> = l.desc.dofs.iter().map(|d| d.name.as_str()).collect();
        crate::validate::print_json(
            &json!({"model": l.desc.name, "input": input, "freq_hz": f, "dof": dof, "response": resp}),
            false,
        )?;
    } else {
        println!(
            "{}: |response| per unit {input} (m/{u}; rad/{u} for rotations)",
            l.desc.name,
            u = input_unit(&l.desc, input)
        );
        print!("{:>8}", "f [Hz]");
        for d in &l.desc.dofs {
            print!("{:>9}", d.name);
        }
        println!();
        for (j, hz) in f.iter().enumerate() {
            print!("{hz:>8.3}");
            for i in 0..l.desc.n_dof() {
                print!("{:>9.4}", r.q[(i, j)].norm());
            }
            println!();
        }
    }
    Ok(())
}

/// `seatdyn modes --csv`: the undamped modes, or with `damped` the poles (eigenvalues of A).
fn modes_csv(l: &Loaded, m: &seatdyn::modes::Modes, damped: bool) -> Result<String, String> {
    let dof = |i: usize| crate::csv_out::name(&l.desc.dofs[i].name);
    let mut s = String::new();
    if damped {
        s += "pole,re_1_s,im_rad_s,freq_hz,damped_hz,zeta,real,dominant_dof\n";
        for (k, p) in m.damped.iter().enumerate() {
            let cells =
                [p.lambda.re, p.lambda.im, p.freq_hz, p.damped_hz, p.zeta].map(crate::csv_out::num);
            let cells: Vec<String> = cells.into_iter().collect::<Result<_, _>>()?;
            s += &format!(
                "{},{},{},{}\n",
                k + 1,
                cells.join(","),
                u8::from(p.real),
                p.dominant.map(dof).unwrap_or_default()
            );
        }
    } else {
        s += "mode,freq_hz,dominant_dof,energy_share\n";
        for (k, x) in m.undamped.iter().enumerate() {
            s += &format!(
                "{},{},{},{}\n",
                k + 1,
                crate::csv_out::num(x.freq_hz)?,
                dof(x.dominant),
                crate::csv_out::num(x.share)?
            );
        }
    }
    Ok(s)
}

pub fn modes(l: &Loaded, out: Out, damped: bool) -> Result<(), String> {
    let as_json = out == Out::Json;
    let m = seatdyn::modes::modes(&l.desc, &l.params);
    let dof = |i: usize| l.desc.dofs[i].name.clone();
    let finite = m
        .undamped
        .iter()
        .all(|x| x.freq_hz.is_finite() && x.share.is_finite())
        && m.damped.iter().all(|p| {
            p.freq_hz.is_finite()
                && p.zeta.is_finite()
                && p.damped_hz.is_finite()
                && p.lambda.is_finite()
        });
    if !finite {
        return Err("the modes are not finite for these parameters; nothing was printed".into());
    }
    if out == Out::Csv {
        print!("{}", modes_csv(l, &m, damped)?);
        return Ok(());
    }
    if as_json {
        let und: Vec<f64> = m.undamped.iter().map(|x| x.freq_hz).collect();
        let und_dom: Vec<Value> = m.undamped.iter().map(|x| json!({"freq_hz": x.freq_hz, "dominant_dof": dof(x.dominant), "energy_share": x.share})).collect();
        let damped: Vec<Value> = m
            .damped
            .iter()
            .map(|p| {
                let mut v = Map::new();
                v.insert("freq_hz".into(), json!(p.freq_hz));
                v.insert("zeta".into(), json!(p.zeta));
                v.insert("damped_hz".into(), json!(p.damped_hz));
                v.insert("real".into(), json!(p.real));
                // A pole with no dominant DOF has no such key (rather than a `null`).
                if let Some(d) = p.dominant {
                    v.insert("dominant_dof".into(), json!(dof(d)));
                }
                v.insert("re".into(), json!(p.lambda.re));
                v.insert("im".into(), json!(p.lambda.im));
                Value::Object(v)
            })
            .collect();
        crate::validate::print_json(
            &json!({"model": l.desc.name, "undamped_hz": und, "undamped": und_dom, "damped": damped}),
            false,
        )?;
    } else {
        println!("{}: undamped modes (K phi = w^2 M phi)", l.desc.name);
        println!(
            "{:>4} {:>10} {:>10} {:>8}",
            "#", "f [Hz]", "dominant", "share"
        );
        for (k, x) in m.undamped.iter().enumerate() {
            println!(
                "{:>4} {:>10.4} {:>10} {:>7.0}%",
                k + 1,
                x.freq_hz,
                dof(x.dominant),
                100.0 * x.share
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
                p.dominant.map(dof).unwrap_or_default()
            );
        }
    }
    Ok(())
}

pub fn power_options(
    l: &Loaded,
    input: &str,
    weighted: bool,
    dampers: &str,
    combine: &str,
    weightings: &[String],
) -> Result<PowerOptions, String> {
    crate::validate::amplitude("--input", input)?;
    let (amplitude, axis_scale) =
        Amplitude::parse_axes(input).map_err(|e| format!("--input: {e}"))?;
    let dampers = match dampers {
        "thesis" => DamperSet::Thesis,
        // `human` was this set's name when the occupant was always the thesis's human.
        "occupant" | "human" => DamperSet::Occupant,
        "all" => DamperSet::All,
        other => {
            let names: Vec<String> = other.split(',').map(|s| s.trim().to_string()).collect();
            for n in &names {
                if l.desc.element_index(n).is_none() {
                    return Err(format!("--dampers: no element `{n}` (use thesis, occupant, all or a comma list of element names)"));
                }
            }
            DamperSet::Named(names)
        }
    };
    if matches!(dampers, DamperSet::Thesis | DamperSet::Occupant)
        && !l.desc.has_role(PartRole::Occupant)
    {
        return Err(format!(
            "model `{}` has no part with `role: occupant`, so no occupant damper absorbs \
             power: add `role: occupant` to the occupant's part file, or pass --dampers all",
            l.desc.name
        ));
    }
    let combination = match combine.split_once(':') {
        None if combine == "independent" => Combination::Independent,
        Some(("coherent", ph)) => Combination::Coherent {
            phase_rad: crate::validate::phase_deg("--combine", ph)?.to_radians(),
        },
        _ => {
            return Err(format!(
                "--combine `{combine}`: use independent or coherent:PHASE_DEG"
            ))
        }
    };
    let mut weighting = Vec::new();
    for w in weightings {
        let (e, c) = w
            .split_once('=')
            .ok_or_else(|| format!("--weighting `{w}`: expected ELEMENT=CLASS"))?;
        if l.desc.element_index(e).is_none() {
            return Err(format!("--weighting: no element `{e}`"));
        }
        let class = WeightingClass::from_name(c).ok_or_else(|| {
            format!("--weighting: unknown class `{c}` (Wk, Wd, Wc, We, Wj, Wf, none)")
        })?;
        weighting.push((e.to_string(), class));
    }
    Ok(PowerOptions {
        axis_scale,
        amplitude,
        combination,
        weighted,
        dampers,
        weighting,
    })
}

/// The amplitude as people say it: kind, value with unit, and that it is a peak.
fn amplitude_label(opts: &PowerOptions, input: &str) -> String {
    let (what, unit, v) = match opts.amplitude {
        Amplitude::Displacement(x) => ("displacement", "m", x),
        Amplitude::Acceleration(a) => ("acceleration", "m/s2", a),
    };
    let [sx, sz] = opts.axis_scale;
    format!(
        "{what} amplitude (peak) x0 {} {unit}, z0 {} {unit} per tone ({input})",
        v * sx,
        v * sz
    )
}

/// The tone sum split by floor axis (independent tones only; coherent ones do not split).
fn per_axis(l: &Loaded, opts: &PowerOptions, f: &[f64]) -> Option<[f64; 2]> {
    if opts.combination != Combination::Independent {
        return None;
    }
    let part = |k: usize| {
        let mut o = opts.clone();
        o.axis_scale = [0.0, 0.0];
        o.axis_scale[k] = opts.axis_scale[k];
        if o.axis_scale[k] == 0.0 {
            return 0.0;
        }
        absorbed_power(&l.desc, &l.params, f, &o).total()
    };
    Some([part(0), part(1)])
}

const TONE_SUM: &str = "sum over the grid's tones of the mean power of each tone (thesis \
eq. 4.60-4.61): it grows with the number of tones; --spectrum gives a grid-independent mean power";

pub fn power(
    l: &Loaded,
    opts: &PowerOptions,
    input: &str,
    freq: &str,
    out_fmt: Out,
) -> Result<(), String> {
    let as_json = out_fmt == Out::Json;
    let f = parse_grid(freq)?;
    let ap = absorbed_power(&l.desc, &l.params, &f, opts);
    if out_fmt == Out::Csv {
        // freq_hz, total_w, then each counted damper's power at that tone.
        let mut head = vec!["freq_hz".to_string(), "total_w".to_string()];
        head.extend(
            ap.dampers
                .iter()
                .map(|d| format!("{}_w", crate::csv_out::name(d))),
        );
        let tot = ap.per_freq();
        let rows: Vec<Vec<f64>> = (0..f.len())
            .map(|j| {
                let mut r = vec![f[j], tot[j]];
                r.extend(ap.per_damper.column(j).iter());
                r
            })
            .collect();
        print!("{}", crate::csv_out::table(&head, &rows)?);
        return Ok(());
    }
    let split = per_axis(l, opts, &f);
    let mut per = Map::new();
    for (n, v) in ap.per_damper_total() {
        per.insert(n, json!(v));
    }
    let mut body = Map::new();
    for (n, v) in ap.by_body() {
        body.insert(n, json!(v));
    }
    let mut out = json!({"model": l.desc.name, "weighted": opts.weighted, "freq_hz": f,
        "total_w": ap.total(), "per_damper_w": per, "per_body_w": body,
        "per_freq_w": ap.per_freq(), "definition": TONE_SUM,
        "amplitude": amplitude_label(opts, input), "tones": f.len()});
    if let Some([x, z]) = split {
        out["per_axis_w"] = json!({"x": x, "z": z});
    }
    crate::validate::whole(&out)?;
    if as_json {
        println!("{out}");
    } else {
        println!(
            "{}: {} absorbed power, {}\n{} tones; total = {TONE_SUM}",
            l.desc.name,
            if opts.weighted {
                "weighted"
            } else {
                "unweighted"
            },
            amplitude_label(opts, input),
            f.len()
        );
        println!("{:>10} {:>12}", "f [Hz]", "P [W]");
        for (hz, p) in f.iter().zip(ap.per_freq()) {
            println!("{hz:>10.3} {p:>12.4}");
        }
        println!("{:>10} {:>12.4}\n", "total", ap.total());
        if let Some([x, z]) = split {
            println!("by floor axis: x0 {x:.4} W, z0 {z:.4} W");
        }
        println!("by damper:");
        for (n, v) in ap.per_damper_total() {
            println!("  {n:<22} {v:>12.4} W");
        }
        println!("by body:");
        for (n, v) in ap.by_body() {
            println!("  {n:<22} {v:>12.4} W");
        }
    }
    Ok(())
}
