//! `seatdyn optimize --pareto`: the non-dominated seats of weighted absorbed power against
//! static sag and dynamic travel (ε-constraint runs of the constrained optimiser).

use crate::model::Loaded;
use seatdyn::design::{Limit, SeatProblem};
use seatdyn::optimize::Settings;
use seatdyn::power::{absorbed_power, PowerOptions};
use seatdyn::sweep::pareto::{front, FrontPoint, FrontProblem};
use serde_json::{json, Map, Value};
use std::time::Instant;

/// What `--pareto` needs beyond the model.
pub struct Request<'a> {
    pub input: &'a str,
    pub opts: &'a PowerOptions,
    pub variables: &'a [seatdyn::design::Variable],
    pub limits: &'a [Limit],
    pub levels: usize,
    pub settings: Settings,
    pub quiet: bool,
    pub json: bool,
}

pub fn run(l: &Loaded, r: &Request) -> Result<(), String> {
    if !(1..=10).contains(&r.levels) {
        return Err(format!(
            "--pareto-levels must be from 1 to 10, got {}",
            r.levels
        ));
    }
    if r.limits.is_empty() {
        return Err(format!(
            "--pareto trades power against the sag and travel limits, and no limit applies to \
             the design variables of `{}`: give limits with --limit ELEMENT:static=MM",
            l.desc.name
        ));
    }
    let grid = seatdyn::power::thesis_grid();
    let t = Instant::now();
    let quiet = r.quiet;
    let pts = front(
        &FrontProblem {
            desc: &l.desc,
            base: &l.params,
            variables: r.variables,
            freq_hz: &grid,
            opts: r.opts,
            limits: r.limits,
        },
        r.levels,
        &r.settings,
        &mut |k, n| {
            if !quiet {
                eprintln!("pareto run {k}/{n}");
            }
        },
    )?;
    let wall = t.elapsed().as_secs_f64();
    if pts.is_empty() {
        return Err("no run of the front met its limits; loosen --limit or widen --vary".into());
    }
    let probe = SeatProblem::new(
        &l.desc,
        &l.params,
        r.variables.to_vec(),
        &grid,
        r.opts,
        vec![],
    )?;
    let names: Vec<String> = probe
        .evaluator
        .varying_elements()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let rows: Vec<Value> = pts
        .iter()
        .map(|p| point_json(l, r, &names, &grid, p))
        .collect::<Result<_, _>>()?;
    let out = json!({
        "model": l.desc.name,
        "input": r.input,
        "objective": "weighted absorbed power (W), tone sum 1..20 Hz",
        "levels": r.levels,
        "wall_s": wall,
        "limits": crate::optimize_cmd::limits_json(r.limits),
        "front": rows,
    });
    crate::validate::whole(&out)?;
    if r.json {
        println!("{out}");
    } else {
        print_text(&out);
    }
    Ok(())
}

fn point_json(
    l: &Loaded,
    r: &Request,
    names: &[String],
    grid: &[f64],
    pt: &FrontPoint,
) -> Result<Value, String> {
    let p = seatdyn::design::with_design(&l.desc, &l.params, r.variables, &pt.values);
    let params: Map<String, Value> = r
        .variables
        .iter()
        .zip(&pt.values)
        .map(|(v, x)| (v.param.clone(), json!(x)))
        .collect();
    if let Some(msg) = seatdyn_derive::ill_posed(&l.desc, &p) {
        return Err(format!(
            "a front design is not a solvable model ({msg}); narrow --vary"
        ));
    }
    let map = |v: &[f64]| -> Value {
        names
            .iter()
            .zip(v)
            .map(|(n, x)| (n.clone(), json!(x)))
            .collect::<Map<_, _>>()
            .into()
    };
    Ok(json!({
        "params": params,
        // Through the same computation as `seatdyn power --param … --weighted`.
        "objective_w": absorbed_power(&l.desc, &p, grid, r.opts).total(),
        "static_deflection_m": map(&pt.evaluation.static_deflection),
        "travel_m": map(&pt.evaluation.peak_travel),
        "sag_use": pt.sag_use,
        "travel_use": pt.travel_use,
        "limit_scale": {"static": pt.limit_scale[0], "travel": pt.limit_scale[1]},
    }))
}

fn print_text(out: &Value) {
    println!(
        "{} {}: Pareto front of weighted absorbed power against sag and travel ({} seats, {:.1} s)",
        out["model"].as_str().unwrap_or(""),
        out["input"].as_str().unwrap_or(""),
        out["front"].as_array().map_or(0, Vec::len),
        out["wall_s"].as_f64().unwrap_or(0.0)
    );
    println!("sag use, travel use: the largest deflection over its limit (1 = at the limit)\n");
    println!(
        "{:>4} {:>12} {:>9} {:>11} {:>16}",
        "#", "power [W]", "sag use", "travel use", "limits scaled"
    );
    for (i, p) in out["front"].as_array().into_iter().flatten().enumerate() {
        println!(
            "{:>4} {:>12.5} {:>9.3} {:>11.3} {:>7.2} x {:<6.2}",
            i + 1,
            p["objective_w"].as_f64().unwrap_or(f64::NAN),
            p["sag_use"].as_f64().unwrap_or(f64::NAN),
            p["travel_use"].as_f64().unwrap_or(f64::NAN),
            p["limit_scale"]["static"].as_f64().unwrap_or(f64::NAN),
            p["limit_scale"]["travel"].as_f64().unwrap_or(f64::NAN),
        );
    }
    println!("\n(--json gives each seat's parameters, sag and travel per element)");
}
