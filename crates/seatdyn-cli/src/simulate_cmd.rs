//! `seatdyn simulate`: a model with nonlinear laws in the time domain. A renderer: the
//! arguments (and a record's file) become a `seatdyn_app::simulate::SimulateRequest`, the
//! app runs it, and this renders text, JSON and the history CSV.

use crate::model;
use seatdyn::simulate::{self, Outcome};
use seatdyn_app::simulate::{Parsed, SimulateRequest, Simulation};
use seatdyn_core::{DofKind, ElementKind, ModelDescription};
use serde_json::{json, Value};

/// Above this simulated time (s) the command says on stderr what it is doing.
const ANNOUNCE_S: f64 = 30.0;

/// The command's arguments.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: crate::ModelArgs,
    /// --excitation sine:F_HZ:A_M_S2 (vertical floor acceleration), road:CLASS:KMH (ISO
    /// 8608, through the built-in quarter car), record:FILE (the iso2631 CSV format) or
    /// class:NAME (a seat-test input class); `--input KIND:…` is the deprecated spelling.
    #[command(flatten)]
    drive: crate::args::ExcitationArgs,
    /// Simulated time (s), at most 3600; a record is cut to it.
    #[arg(long, default_value_t = 10.0)]
    duration_s: f64,
    /// Road profile (or class:NAME record) seed.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Exact finite-rotation kinematics (as `statics`: every element's deflection an exact
    /// function of the body coordinates, pins and sliders held exactly as constraints),
    /// integrated from the exact static equilibrium; the default is the element table's
    /// linear rows about the drawn reference (docs/decisions.md).
    #[arg(long)]
    large_motion: bool,
    /// Write the time histories to FILE as CSV (time_s, DOFs, element deflections and
    /// forces, site accelerations).
    #[arg(long, value_name = "FILE")]
    history: Option<String>,
    /// Write the equations integrated (mass matrix, gravity load, every element's rows and
    /// laws, the static equilibrium, the input histories) to FILE as JSON, for another
    /// solver (docs/json.md; bench/simulate_peer.py). Linear kinematics only.
    #[arg(long, value_name = "FILE")]
    equations: Option<String>,
    /// Print nothing on stderr but errors (no notes about linearised laws, no progress).
    #[arg(long)]
    pub(crate) quiet: bool,
    /// JSON: duration_s, kinematics, a_w_m_s2, vdv_m_s1_75, mtvv_m_s2, crest_factor,
    /// seat_value_percent, peak_travel_m, absorbed_power_w, events, wall_s.
    #[arg(long)]
    json: bool,
}

/// Run the command; the JSON document (printed by the caller) or the text.
pub fn run(r: &Args) -> Result<String, String> {
    let drive = r.drive.drive(&seatdyn_app::excitation::SIMULATE)?;
    if let Some(n) = drive.inputs.first() {
        return Err(format!(
            "--input {n}: simulate moves the floor (x0, z0) or the model's road inputs; \
             say how with --excitation KIND:ARGS"
        ));
    }
    let e = drive
        .single()
        .ok_or("--excitation: give one excitation (sine:F_HZ:A_M_S2, road:CLASS:KMH, record:FILE or class:NAME)")?;
    if crate::model::gravity_requested() {
        return Err(
            "--gravity: simulate always runs under gravity, from the static \
                    equilibrium it solves itself; its element rows are the drawn \
                    reference's (or exact, with --large-motion): run it without --gravity"
                .into(),
        );
    }
    let input_text = e.text();
    let mut record = None;
    let input = match seatdyn_app::simulate::from_excitation(e)? {
        Parsed::Ready(i) => i,
        Parsed::RecordFile(path) => {
            let input = seatdyn_app::simulate::record_input(&crate::iso2631_cmd::read(&path)?)?;
            record = Some(path);
            input
        }
    };
    let reads: Vec<(&str, &str)> = record.iter().map(|p| ("the record", p.as_str())).collect();
    let outputs: Vec<(&str, &str)> = [("--history", &r.history), ("--equations", &r.equations)]
        .into_iter()
        .filter_map(|(o, p)| p.as_deref().map(|p| (o, p)))
        .collect();
    for (option, path) in &outputs {
        crate::outdir::refuse_overwrite(std::path::Path::new(path), option, &reads, &outputs)?;
    }
    let mut req = SimulateRequest::new(input, &input_text, r.duration_s, r.seed)?;
    req.large_motion = r.large_motion;
    req.equations = r.equations.is_some();
    if r.large_motion && r.equations.is_some() {
        return Err(
            "--equations: the equations written are the linear kinematics'; \
                    run without --large-motion to write them"
                .into(),
        );
    }
    let l = model::open_with(&req.load(&r.model.model, &r.model.params), r.quiet)?;
    if !r.quiet && r.duration_s > ANNOUNCE_S {
        eprintln!(
            "simulating {} s of model `{}` ({} kinematics) ...",
            r.duration_s,
            l.desc.name,
            if r.large_motion {
                "exact finite-rotation"
            } else {
                "linear"
            }
        );
    }
    let sim = seatdyn_app::simulate::run(&l, &req)?;
    if let (Some(path), Some(eq)) = (&r.equations, &sim.equations) {
        let text = serde_json::to_string(&equations_json(eq)).map_err(|e| e.to_string())?;
        crate::outdir::write_file(
            std::path::Path::new(path),
            "--equations",
            (text + "\n").as_bytes(),
        )?;
    }
    if let Some(path) = &r.history {
        let csv = history_csv(&l.desc, &sim.outcome)?;
        crate::outdir::write_file(std::path::Path::new(path), "--history", csv.as_bytes())?;
    }
    if r.json {
        let doc = crate::csv_out::value(&sim)?;
        crate::validate::whole(&doc)?;
        return Ok(serde_json::to_string(&doc).map_err(|e| e.to_string())? + "\n");
    }
    Ok(text(&l.desc, &sim))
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

fn text(desc: &ModelDescription, sim: &Simulation) -> String {
    use std::fmt::Write;
    let (out, ev) = (&sim.outcome, &sim.evaluation);
    let mut s = String::new();
    let n = out.q.first().map_or(0, |q| q.len());
    let _ = writeln!(
        s,
        "model {}: {:.1} s simulated from the static equilibrium under gravity ({})\n",
        desc.name,
        n.saturating_sub(1) as f64 * out.dt,
        if sim.kinematics == "large_motion" {
            "exact finite-rotation kinematics, --large-motion"
        } else {
            "linear kinematics about the drawn reference"
        }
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
