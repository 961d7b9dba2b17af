//! `seatdyn simulate`: a model with nonlinear laws in the time domain. Parses the input,
//! loads the model, calls `seatdyn::simulate` and renders text, JSON and the history CSV.

use crate::model::{self, Loaded};
use seatdyn::iso2631::Axis;
use seatdyn::road::RoadClass;
use seatdyn::simulate::{self, Evaluation, Excitation, Outcome, Request as SimRequest};
use seatdyn_core::{DofKind, ElementKind, ModelDescription};
use serde_json::{json, Map, Value};

/// Output sample interval (s): 1 kHz.
const OUTPUT_DT: f64 = 1e-3;
/// The integrator's longest step (s): the trapezoidal rule's relative frequency error is
/// `(ωh)²/12`, 3e-4 at 20 Hz (docs/decisions.md).
const MAX_STEP: f64 = 5e-4;

/// The command's arguments.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: crate::ModelArgs,
    /// sine:F_HZ:A_M_S2 (vertical floor acceleration), road:CLASS:KMH (ISO 8608, through
    /// the built-in quarter car), record:FILE (the iso2631 CSV format) or class:NAME.
    #[arg(long)]
    input: String,
    /// Simulated time (s), at most 3600; a record is cut to it.
    #[arg(long, default_value_t = 10.0)]
    duration_s: f64,
    /// Road profile (or class:NAME record) seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Exact finite-rotation kinematics (not available yet).
    #[arg(long)]
    large_motion: bool,
    /// Write the time histories to FILE as CSV (time_s, DOFs, element deflections and
    /// forces, site accelerations).
    #[arg(long, value_name = "FILE")]
    history: Option<String>,
    /// Write the equations integrated (mass matrix, gravity load, every element's rows and
    /// laws, the static equilibrium, the input histories) to FILE as JSON, for another
    /// solver (docs/json.md; bench/simulate_peer.py).
    #[arg(long, value_name = "FILE")]
    equations: Option<String>,
    /// JSON: a_w_m_s2, vdv_m_s1_75, mtvv_m_s2, crest_factor, seat_value_percent,
    /// peak_travel_m, absorbed_power_w, events, duration_s, wall_s.
    #[arg(long)]
    json: bool,
}

/// The parsed `--input`.
enum Input {
    Sine(f64, f64),
    Road(RoadClass, f64),
    Record(String),
    /// A seat-test input class (the platform acceleration, synthesised with `--seed`).
    Class(String),
}

fn parse_input(s: &str) -> Result<Input, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let num = |x: &str, what: &str| -> Result<f64, String> {
        x.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite() && *v > 0.0)
            .ok_or(format!(
                "--input {s}: {what} `{x}` is not a positive number"
            ))
    };
    match parts.as_slice() {
        ["sine", f, a] => Ok(Input::Sine(
            num(f, "frequency (Hz)")?,
            num(a, "amplitude (m/s^2)")?,
        )),
        ["road", c, v] => {
            let kmh = num(v, "speed (km/h)")?;
            if kmh > 500.0 {
                return Err(format!("--input {s}: speed {kmh} km/h is above 500"));
            }
            Ok(Input::Road(
                RoadClass::parse(c).map_err(|e| format!("--input {s}: {e}"))?,
                kmh / 3.6,
            ))
        }
        ["record", ..] if s.len() > 7 => Ok(Input::Record(s[7..].to_string())),
        ["class", name] => Ok(Input::Class(name.to_string())),
        _ => Err(format!(
            "--input `{s}`: expected sine:F_HZ:A_M_S2, road:CLASS:KMH, record:FILE or class:NAME"
        )),
    }
}

/// Run the command; the JSON document (printed by the caller) or the text.
pub fn run(r: &Args) -> Result<String, String> {
    if r.large_motion {
        return Err(
            "--large-motion: exact finite-rotation kinematics in the time domain are not \
             available yet; simulate uses the element table's linear rows (the default)"
                .into(),
        );
    }
    if !(r.duration_s > 0.0 && r.duration_s <= 3600.0) {
        return Err(format!(
            "--duration-s {}: must be in (0, 3600]",
            r.duration_s
        ));
    }
    let input = parse_input(&r.input)?;
    let l = match &input {
        Input::Road(..) => model::load_reference_on_quarter_car(&r.model.model, &r.model.params)?,
        _ => model::load_reference(&r.model.model, &r.model.params)?,
    };
    let exc = match input {
        Input::Sine(f, a) => Excitation::Sine { f_hz: f, a_m_s2: a },
        Input::Road(class, v) => Excitation::Road {
            class,
            speed_m_s: v,
        },
        Input::Record(path) => record(&path)?,
        Input::Class(name) => class_record(&name, r.duration_s, r.seed)?,
    };
    let start = std::time::Instant::now();
    let (dt, inputs) = simulate::histories(&l.desc, &exc, r.duration_s, OUTPUT_DT, r.seed)
        .map_err(|e| format!("--input {}: {e}", r.input))?;
    let req = SimRequest {
        params: &l.params,
        gravity: seatdyn::statics::STANDARD_GRAVITY,
        inputs,
        dt,
        substeps: (dt / MAX_STEP).ceil().max(1.0) as usize,
    };
    if let Some(path) = &r.equations {
        let eq = simulate::equations(&l.desc, &req)
            .map_err(|e| format!("model `{}`: {e}", l.desc.name))?;
        let text = serde_json::to_string(&equations_json(&eq)).map_err(|e| e.to_string())?;
        crate::outdir::write_file(
            std::path::Path::new(path),
            "--equations",
            (text + "\n").as_bytes(),
        )?;
    }
    let out =
        simulate::simulate(&l.desc, &req).map_err(|e| format!("model `{}`: {e}", l.desc.name))?;
    let ev = simulate::evaluate(&l.desc, &l.params, &out).map_err(|e| e.to_string())?;
    let wall = start.elapsed().as_secs_f64();
    if let Some(path) = &r.history {
        let csv = history_csv(&l.desc, &out)?;
        crate::outdir::write_file(std::path::Path::new(path), "--history", csv.as_bytes())?;
    }
    let doc = to_json(&l, &out, &ev, wall);
    if r.json {
        crate::validate::whole(&doc)?;
        return Ok(serde_json::to_string(&doc).map_err(|e| e.to_string())? + "\n");
    }
    Ok(text(&l.desc, &out, &ev))
}

/// `class:NAME`: the class's platform acceleration as `seat-test` synthesises it (seed
/// `--seed`), at least `duration_s` long, as a vertical floor record.
fn class_record(name: &str, duration_s: f64, seed: u64) -> Result<Excitation, String> {
    use seatdyn::seat_test::{classes, synthesis};
    let table = classes::builtin().map_err(|e| e.to_string())?;
    let class = classes::find(&table, name).map_err(|e| {
        format!(
            "--input class:{name}: {}",
            e.message().trim_start_matches("--class ")
        )
    })?;
    let s = synthesis::synthesize(class, duration_s.max(8.0), seed)
        .map_err(|e| format!("--input class:{name}: {e}"))?;
    Ok(Excitation::Record {
        dt: s.dt,
        ax: vec![0.0; s.accel.len()],
        az: s.accel,
    })
}

fn record(path: &str) -> Result<Excitation, String> {
    let rec = crate::iso2631_cmd::read(path)?;
    let col = |a: Axis| {
        rec.axes
            .iter()
            .find(|(b, _)| *b == a)
            .map(|(_, v)| v.clone())
    };
    let n = rec.axes[0].1.len();
    Ok(Excitation::Record {
        dt: 1.0 / rec.fs_hz,
        ax: col(Axis::X).unwrap_or_else(|| vec![0.0; n]),
        az: col(Axis::Z).unwrap_or_else(|| vec![0.0; n]),
    })
}

fn to_json(l: &Loaded, out: &Outcome, ev: &Evaluation, wall: f64) -> Value {
    let mut maps: [Map<String, Value>; 4] = Default::default();
    for (name, m) in &ev.channels {
        for (map, v) in maps.iter_mut().zip([m.a_w, m.vdv, m.mtvv, m.crest_factor]) {
            map.insert(name.clone(), json!(v));
        }
    }
    let [a_w, vdv, mtvv, crest] = maps;
    let seat: Map<String, Value> = ev
        .seat_value_percent
        .iter()
        .map(|(k, v)| (k.clone(), json!(v)))
        .collect();
    let travel: Map<String, Value> = l
        .desc
        .elements
        .iter()
        .zip(&ev.peak_travel)
        .filter(|(e, _)| e.kind == ElementKind::Translational)
        .map(|(e, t)| (e.name.clone(), json!(t)))
        .collect();
    let events: Vec<Value> = out
        .events
        .iter()
        .map(|e| json!({"t_s": e.t_s, "element": l.desc.elements[e.element].name, "kind": e.kind.name()}))
        .collect();
    let n = out.q.first().map_or(0, |q| q.len());
    json!({
        "duration_s": (n.saturating_sub(1)) as f64 * out.dt,
        "a_w_m_s2": a_w,
        "vdv_m_s1_75": vdv,
        "mtvv_m_s2": mtvv,
        "crest_factor": crest,
        "seat_value_percent": seat,
        "peak_travel_m": travel,
        "absorbed_power_w": ev.absorbed_power_w,
        "events": events,
        "wall_s": wall,
    })
}

/// `--equations FILE`: [`simulate::Equations`] as JSON (docs/json.md).
fn equations_json(eq: &simulate::Equations) -> Value {
    let row = |r: &[(usize, f64)]| -> Value { r.iter().map(|(i, v)| json!([i, v])).collect() };
    let table = |t: &Option<(Vec<f64>, Vec<f64>)>| t.as_ref().map(|(x, y)| json!({"x": x, "y": y}));
    let elements: Vec<Value> = eq
        .elements
        .iter()
        .map(|e| {
            json!({
                "name": e.name, "dof_row": row(&e.dof_row), "input_row": e.input_row,
                "k": e.k, "c": e.c, "curve": table(&e.curve),
                "damper_curve": table(&e.damper_curve),
                "stop": e.stop.map(|s| json!({"lower": s.lower, "upper": s.upper, "k": s.k,
                    "exponent": s.exponent, "c": s.c, "reference": s.reference})),
                "friction": e.friction.map(|f| json!({"force": f[0], "static": f[1],
                    "stribeck_velocity": f[2]})),
            })
        })
        .collect();
    let mass: Vec<Vec<f64>> = (0..eq.mass.nrows())
        .map(|i| eq.mass.row(i).iter().copied().collect())
        .collect();
    json!({
        "dof": eq.dof,
        "inputs": eq.inputs,
        "mass": mass,
        "gravity_load": eq.gravity_load,
        "force_rows": eq.force_rows.iter().map(|r| r.as_ref().map(|r| row(r))).collect::<Vec<_>>(),
        "elements": elements,
        "q_static": eq.q_static,
        "sites": eq.sites.iter().map(|s| json!({"tag": s.tag, "x_row": row(&s.x_row), "z_row": row(&s.z_row)})).collect::<Vec<_>>(),
        "dt": eq.dt,
        "histories": eq.histories,
    })
}

fn unit(desc: &ModelDescription, dof: usize) -> &'static str {
    if desc.dofs[dof].kind == DofKind::Theta {
        "rad"
    } else {
        "m"
    }
}

/// `--history FILE`: time_s, every DOF, every element's deflection and force, every site's
/// acceleration (docs/json.md).
fn history_csv(desc: &ModelDescription, out: &Outcome) -> Result<String, String> {
    let mut head = vec!["time_s".to_string()];
    let mut cols: Vec<&[f64]> = Vec::new();
    for (i, d) in desc.dofs.iter().enumerate() {
        head.push(format!("{}_{}", d.name, unit(desc, i)));
        cols.push(&out.q[i]);
    }
    for (i, e) in desc.elements.iter().enumerate() {
        let rot = e.kind == ElementKind::Rotational;
        head.push(format!(
            "{}_deflection_{}",
            e.name,
            if rot { "rad" } else { "m" }
        ));
        head.push(format!(
            "{}_force_{}",
            e.name,
            if rot { "n_m" } else { "n" }
        ));
        cols.push(&out.deflection[i]);
        cols.push(&out.force[i]);
    }
    for (i, s) in desc.sites.iter().enumerate() {
        for (axis, name) in ["x", "z"].iter().enumerate() {
            head.push(format!("{}.{name}_m_s2", s.tag.name()));
            cols.push(&out.site_accel[i][axis]);
        }
    }
    let n = out.q.first().map_or(0, |q| q.len());
    let mut s = head.join(",") + "\n";
    for k in 0..n {
        s += &crate::csv_out::num(k as f64 * out.dt)?;
        for c in &cols {
            s.push(',');
            s += &crate::csv_out::num(c[k])?;
        }
        s.push('\n');
    }
    Ok(s)
}

fn text(desc: &ModelDescription, out: &Outcome, ev: &Evaluation) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let n = out.q.first().map_or(0, |q| q.len());
    let _ = writeln!(
        s,
        "model {}: {:.1} s simulated from the static equilibrium under gravity\n",
        desc.name,
        n.saturating_sub(1) as f64 * out.dt
    );
    let _ = writeln!(
        s,
        "{:<12} {:>10} {:>12} {:>10} {:>7}",
        "channel", "a_w m/s2", "VDV m/s1.75", "MTVV m/s2", "crest"
    );
    for (name, m) in &ev.channels {
        let _ = writeln!(
            s,
            "{name:<12} {:>10.4} {:>12.4} {:>10.4} {:>7.2}",
            m.a_w, m.vdv, m.mtvv, m.crest_factor
        );
    }
    for (k, v) in &ev.seat_value_percent {
        let _ = writeln!(s, "SEAT {k}: {v:.1} %");
    }
    let _ = writeln!(s, "absorbed power (occupant): {:.4} W", ev.absorbed_power_w);
    let _ = writeln!(s, "\n{:<20} {:>10}", "element", "peak travel");
    for (e, t) in desc.elements.iter().zip(&ev.peak_travel) {
        if !e.is_linear() {
            let _ = writeln!(s, "{:<20} {:>7.1} mm", e.name, t * 1000.0);
        }
    }
    let _ = writeln!(
        s,
        "\n{} events (stop contact/release, stick/slip)",
        out.events.len()
    );
    for e in out.events.iter().take(20) {
        let _ = writeln!(
            s,
            "  {:>9.4} s  {:<20} {}",
            e.t_s,
            desc.elements[e.element].name,
            e.kind.name()
        );
    }
    if out.events.len() > 20 {
        let _ = writeln!(s, "  … ({} more; --json lists all)", out.events.len() - 20);
    }
    s
}
