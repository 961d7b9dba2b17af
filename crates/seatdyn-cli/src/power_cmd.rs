//! `seatdyn power --axis …` and `--spectrum …`: which floor axes are excited, and the
//! grid-independent mean absorbed power for a random floor motion.

use crate::model::Loaded;
use seatdyn::power::PowerOptions;
use seatdyn::road::{RoadClass, RoadPsd};
use seatdyn::spectral_power::{mean_absorbed_power, Band, SpectralPower, Spectrum};
use serde_json::{json, Map};

/// `--axis x|z|both`: keep only the chosen axes of the excitation.
pub fn select_axis(opts: &mut PowerOptions, axis: &str) -> Result<(), String> {
    let mask = match axis {
        "both" => [1.0, 1.0],
        "x" => [1.0, 0.0],
        "z" => [0.0, 1.0],
        other => return Err(format!("--axis `{other}`: use x, z or both")),
    };
    for (s, m) in opts.axis_scale.iter_mut().zip(mask) {
        *s *= m;
    }
    if opts.axis_scale == [0.0, 0.0] {
        return Err(format!(
            "--axis {axis}: the --input amplitude of that axis is zero, so nothing is excited"
        ));
    }
    Ok(())
}

pub(crate) fn band(s: &str) -> Result<Band, String> {
    let (a, b) = s
        .split_once(':')
        .ok_or(format!("--band `{s}`: expected LOW:HIGH in Hz"))?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| format!("--band: `{t}` is not a number"))
    };
    Band::new(num(a)?, num(b)?).map_err(|e| format!("--band: {e}"))
}

/// One spectrum per named input: `NAME=white:S,NAME=CSV,…` — `white:S` a white
/// acceleration PSD ((unit/s²)²/Hz; a force's PSD itself, N²/Hz), a CSV `f_hz,psd` the
/// input's acceleration (force) PSD. The inputs are independent.
fn per_input<'a>(desc: &seatdyn_core::ModelDescription, s: &str) -> Result<Spectrum<'a>, String> {
    let mut psds: Vec<(usize, seatdyn::spectral_power::Psd)> = Vec::new();
    for item in s.split(',') {
        let (name, spec) = item
            .split_once('=')
            .ok_or(format!("--spectrum `{item}`: expected NAME=SPEC"))?;
        let j = desc.input_index(name.trim()).ok_or_else(|| {
            let names: Vec<&str> = desc.inputs.iter().map(|u| u.name.as_str()).collect();
            format!(
                "--spectrum: model `{}` has no input `{name}`{} (its inputs: {})",
                desc.name,
                seatdyn_core::suggest::did_you_mean(name.trim(), names.iter().copied()),
                names.join(", ")
            )
        })?;
        if psds.iter().any(|(k, _)| *k == j) {
            return Err(format!("--spectrum: input `{name}` is given twice"));
        }
        let force = desc.inputs[j].kind == seatdyn_core::InputKind::Force;
        // Acceleration PSD to the displacement PSD the integral takes (a force stays as it is).
        let to_disp = move |f: f64, a: f64| {
            if force {
                a
            } else {
                a / (2.0 * std::f64::consts::PI * f).powi(4)
            }
        };
        let psd: Box<dyn Fn(f64) -> f64> = match spec.strip_prefix("white:") {
            Some(v) => {
                let s_a: f64 = v
                    .parse()
                    .map_err(|_| format!("--spectrum {name}=white:{v}: `{v}` is not a number"))?;
                if !(s_a > 0.0 && s_a.is_finite()) {
                    return Err(format!(
                        "--spectrum {name}=white:{v}: the PSD must be positive"
                    ));
                }
                Box::new(move |f| to_disp(f, s_a))
            }
            None => {
                let a = seatdyn::signal::log_log_table(crate::ride_cmd::read_psd(spec)?);
                Box::new(move |f| to_disp(f, a(f)))
            }
        };
        psds.push((j, psd));
    }
    Ok(Spectrum::per_input(
        desc,
        psds,
        format!("independent input spectra {s}"),
    ))
}

/// `white:S_A`, `road:CLASS:KMH` or a CSV of floor acceleration PSD; on a model with named
/// inputs also `NAME=SPEC,…` (one spectrum per input), and `road:` drives every wheel with
/// the wheelbase delay.
pub(crate) fn spectrum<'a>(
    desc: &'a seatdyn_core::ModelDescription,
    s: &str,
    axes: [f64; 2],
) -> Result<Spectrum<'a>, String> {
    if s.contains('=') {
        return per_input(desc, s);
    }
    if let Some(v) = s.strip_prefix("white:") {
        let s_a: f64 = v
            .parse()
            .map_err(|_| format!("--spectrum white:{v}: `{v}` is not a number"))?;
        if !(s_a > 0.0 && s_a.is_finite()) {
            return Err(format!("--spectrum white:{v}: the PSD must be positive"));
        }
        return Ok(Spectrum::white_acceleration(s_a, axes));
    }
    if let Some(v) = s.strip_prefix("road:") {
        let Road {
            psd: road,
            class,
            kmh: speed,
            v,
        } = road_at_speed(v)?;
        if axes[1] == 0.0 {
            return Err("--spectrum road excites z0 only; use --axis z or both".into());
        }
        if desc.inputs != seatdyn_core::ModelInput::defaults() {
            let label = format!(
                "ISO 8608 class {class} road at {speed} km/h under every wheel (wheelbase delay)"
            );
            let (lo, hi) = road.temporal_support(v);
            return Spectrum::road(desc, move |f| road.temporal(f, v), v, label)
                .map(|s| s.with_support(lo, hi))
                .map_err(|e| format!("--spectrum road: {e}"));
        }
        let label = format!("ISO 8608 class {class} road at {speed} km/h (vertical)");
        let (lo, hi) = road.temporal_support(v);
        return Ok(
            Spectrum::displacement(|_| 0.0, move |f| road.temporal(f, v), label)
                .with_support(lo, hi),
        );
    }
    let table = crate::ride_cmd::read_psd(s)?;
    let f = |k: f64| {
        let a = seatdyn::signal::log_log_table(table.clone());
        move |f: f64| k * a(f) / (2.0 * std::f64::consts::PI * f).powi(4)
    };
    Ok(Spectrum::displacement(
        f(axes[0]),
        f(axes[1]),
        format!("floor acceleration PSD from {s}"),
    ))
}

/// An ISO 8608 class road driven at a speed.
struct Road<'a> {
    pub psd: RoadPsd,
    pub class: &'a str,
    pub kmh: f64,
    /// m/s
    pub v: f64,
}

/// `CLASS:KMH`: an ISO 8608 class road at a speed.
fn road_at_speed(v: &str) -> Result<Road<'_>, String> {
    let (class, kmh) = v.split_once(':').ok_or(format!(
        "--spectrum road:{v}: expected road:CLASS:KMH, e.g. road:C:60"
    ))?;
    let road = RoadPsd::class(RoadClass::parse(class)?);
    let speed: f64 = kmh
        .parse()
        .map_err(|_| format!("--spectrum road: `{kmh}` is not a speed in km/h"))?;
    // The same bounds as `ride --speed-kmh` (they were 400 here, 500 there).
    use crate::validate::{MAX_SPEED_KMH, MIN_SPEED_KMH};
    if !(MIN_SPEED_KMH..=MAX_SPEED_KMH).contains(&speed) {
        return Err(format!(
            "--spectrum road: speed must be {MIN_SPEED_KMH} to {MAX_SPEED_KMH} km/h, got {speed:?}"
        ));
    }
    Ok(Road {
        psd: road,
        class,
        kmh: speed,
        v: speed / 3.6,
    })
}

/// Relative change below which the refined integral is taken as converged.
pub(crate) const TOLERANCE: f64 = 1e-5;

pub fn mean_power(
    l: &Loaded,
    opts: &PowerOptions,
    spec: &str,
    band_arg: &str,
    out: crate::csv_out::Out,
) -> Result<(), String> {
    let as_json = out == crate::csv_out::Out::Json;
    // Per-axis amplitudes scale the PSDs by their square.
    let axes = opts.axis_scale.map(|s| s * s);
    let sp = spectrum(&l.desc, spec, axes)?;
    let b = band(band_arg)?;
    let r: SpectralPower = mean_absorbed_power(&l.desc, &l.params, &sp, b, opts, TOLERANCE)?;
    if out == crate::csv_out::Out::Csv {
        // One row per counted damper: its mean power for the spectrum.
        let mut s = String::from("damper,body,mean_power_w\n");
        for (n, b, v) in &r.per_damper {
            let cell = |t: &str| crate::csv_out::name(t);
            s += &format!("{},{},{}\n", cell(n), cell(b), crate::csv_out::num(*v)?);
        }
        print!("{s}");
        return Ok(());
    }
    if as_json {
        let mut per = Map::new();
        for (n, _, v) in &r.per_damper {
            per.insert(n.clone(), json!(v));
        }
        let mut body = Map::new();
        for (n, v) in r.by_body() {
            body.insert(n, json!(v));
        }
        let out = json!({"model": l.desc.name, "weighted": opts.weighted, "spectrum": sp.label,
                "band_hz": [b.lo, b.hi], "mean_power_w": r.total_w, "total_w": r.total_w,
                "per_axis_w": {"x": r.per_axis_w[0], "z": r.per_axis_w[1]},
                "per_source_w": r.per_source_w.iter().map(|(n, v)| (n.clone(), json!(v))).collect::<Map<String, serde_json::Value>>(),
                "per_damper_w": per, "per_body_w": body,
                "definition": "mean absorbed power for the spectrum (independent sources: x0 and z0, or one per named input, or one road coherent under every wheel), integrated until it changes by less than 1e-5 on refining the grid",
                "grid_points": r.points, "relative_change": r.relative_change});
        crate::validate::whole(&out)?;
        println!("{out}");
        return Ok(());
    }
    println!(
        "{}: mean {} absorbed power for {} over {}-{} Hz",
        l.desc.name,
        if opts.weighted {
            "weighted"
        } else {
            "unweighted"
        },
        sp.label,
        b.lo,
        b.hi
    );
    let parts: Vec<String> = r
        .per_source_w
        .iter()
        .map(|(n, v)| format!("{n} {v:.6} W"))
        .collect();
    println!(
        "total {:.6} W ({}); converged on {} points (last change {:.1e})",
        r.total_w,
        parts.join(", "),
        r.points,
        r.relative_change
    );
    println!("by body:");
    for (n, v) in r.by_body() {
        println!("  {n:<22} {v:>12.6} W");
    }
    Ok(())
}
