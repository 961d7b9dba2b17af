//! `seatdyn sweep`: every design of a Sobol, Latin-hypercube or grid plan over the design
//! variables, evaluated on all cores; the best design, and optionally every design as CSV.

use crate::model::Loaded;
use seatdyn::design::{SeatProblem, Variable};
use seatdyn::power::absorbed_power;
use seatdyn::sweep::sampling::{Design, Plan};
use seatdyn::sweep::{sweep, Mode, Record, Summary};
use serde_json::{json, Map, Value};
use std::time::Instant;

/// `seatdyn sweep`'s options.
#[derive(clap::Args)]
pub struct Args {
    /// Built-in model name (`seatdyn models` lists them) or a model spec file.
    model: String,
    /// Override a parameter, SI units (repeatable), e.g. --param K_cv1=15000.
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
    /// Tone amplitude (peak), as for `seatdyn power`: displacement:METRES,
    /// acceleration:M_PER_S2 or acceleration:AX,AZ.
    #[arg(long, default_value = "displacement:0.005")]
    input: String,
    /// Weight each damper's power with |W(f)|^2 of its ISO 2631-1 class.
    #[arg(long)]
    weighted: bool,
    /// Tone grid START:STOP:STEP in Hz (the thesis sums f = 1..20 Hz).
    #[arg(long, default_value = "1:20:1")]
    freq: String,
    /// Design variable NAME=LOWER:UPPER (SI, sampled log-uniformly) or, for a grid,
    /// NAME=LOWER:UPPER:LEVELS (repeatable; default: the spec's `design:` variables).
    #[arg(long = "vary", value_name = "NAME=LO:HI[:N]")]
    vary: Vec<String>,
    /// Number of designs (lhs, sobol; for a grid without LEVELS, the levels per variable
    /// are floor(N^(1/d)), at least 2), 1 to 2^32.
    #[arg(long, default_value_t = 10000)]
    samples: u64,
    /// lhs (seeded Latin hypercube), sobol (unscrambled, Joe & Kuo) or grid (default: lhs,
    /// or grid when a --vary gives LEVELS).
    #[arg(long)]
    design: Option<String>,
    /// Seed of the Latin hypercube (same seed, same designs).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Skip the sag and travel limits: only the power is computed (about twice as fast), and
    /// the best design is the lowest power whether or not the seat could be built. By
    /// default each design's static sag and peak travel are checked against the spec's
    /// limits and the best design is the best one meeting them.
    #[arg(long)]
    unconstrained: bool,
    /// Deprecated: the sweep is constrained by default (accepted, no effect).
    #[arg(long, hide = true, conflicts_with = "unconstrained")]
    constrained: bool,
    /// Change a limit, ELEMENT:static=MM or ELEMENT:travel=MM (repeatable).
    #[arg(long = "limit", value_name = "ELEMENT:KIND=MM")]
    limits: Vec<String>,
    /// What is evaluated: power (the tone-sum absorbed power of `seatdyn power`).
    #[arg(long, default_value = "power")]
    objective: String,
    /// Worker threads (0: every core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Write every design and its figures to this CSV file, in design order.
    #[arg(long, value_name = "FILE")]
    csv: Option<String>,
    /// No progress on stderr.
    #[arg(long)]
    pub(crate) quiet: bool,
    #[arg(long)]
    json: bool,
}

/// Loads the model and runs the sweep.
pub fn main(a: &Args) -> Result<(), String> {
    crate::validate::amplitude("--input", &a.input)?;
    let l = crate::model::load(&a.model, &a.params)?;
    run(&l, a)
}

/// Largest Latin hypercube, in designs × variables (4 bytes each).
const MAX_LHS_CELLS: u64 = 250_000_000;
/// Most worker threads.
const MAX_THREADS: usize = 256;

/// Most designs one sweep evaluates.
const MAX_SAMPLES: u64 = 1 << 32;

/// `--vary NAME=LO:HI[:N]`: the variables and, per variable, its grid level count if given.
fn variables(l: &Loaded, vary: &[String]) -> Result<(Vec<Variable>, Vec<Option<usize>>), String> {
    let mut plain = Vec::new();
    let mut levels = Vec::new();
    for v in vary {
        let (name, range) = v
            .split_once('=')
            .ok_or_else(|| format!("--vary `{v}`: expected NAME=LOWER:UPPER[:LEVELS]"))?;
        let parts: Vec<&str> = range.split(':').collect();
        match parts.len() {
            2 => levels.push(None),
            3 => {
                let n: usize = parts[2]
                    .parse()
                    .ok()
                    .filter(|n| (1..=1_000_000).contains(n))
                    .ok_or_else(|| {
                        format!(
                            "--vary {name}: `{}` is not a level count from 1 to 1000000",
                            parts[2]
                        )
                    })?;
                levels.push(Some(n));
            }
            _ => return Err(format!("--vary `{v}`: expected NAME=LOWER:UPPER[:LEVELS]")),
        }
        plain.push(format!("{name}={}:{}", parts[0], parts[1]));
    }
    let vars = crate::optimize_cmd::variables(l, &plain)?;
    if levels.is_empty() {
        levels = vec![None; vars.len()];
    }
    Ok((vars, levels))
}

/// The plan: `--design`, or a grid when some `--vary` gives its levels, else Latin hypercube.
fn plan(r: &Args, levels: &[Option<usize>]) -> Result<Plan, String> {
    if !(1..=MAX_SAMPLES).contains(&r.samples) {
        return Err(format!(
            "--samples must be from 1 to {MAX_SAMPLES}, got {}",
            r.samples
        ));
    }
    let n = r.samples as usize;
    let any_levels = levels.iter().any(Option::is_some);
    let kind = r
        .design
        .as_deref()
        .unwrap_or(if any_levels { "grid" } else { "lhs" });
    if any_levels && kind != "grid" {
        return Err(format!(
            "--vary NAME=LO:HI:LEVELS sets grid levels; they do not apply to --design {kind}"
        ));
    }
    match kind {
        "lhs" => Ok(Plan::Lhs { n, seed: r.seed }),
        "sobol" => Ok(Plan::Sobol { n }),
        "grid" => {
            let d = levels.len() as f64;
            let default = ((r.samples as f64).powf(1.0 / d).floor() as usize).max(2);
            Ok(Plan::Grid {
                levels: levels.iter().map(|l| l.unwrap_or(default)).collect(),
            })
        }
        _ => Err(format!("--design `{kind}`: use lhs, sobol or grid")),
    }
}

fn plan_name(p: &Plan) -> &'static str {
    match p {
        Plan::Lhs { .. } => "lhs",
        Plan::Sobol { .. } => "sobol",
        Plan::Grid { .. } => "grid",
    }
}

pub fn run(l: &Loaded, r: &Args) -> Result<(), String> {
    if r.objective != "power" {
        return Err(format!(
            "--objective `{}`: the sweep's objective is `power` (the tone-sum absorbed power of `seatdyn power`)",
            r.objective
        ));
    }
    let opts =
        crate::analysis::power_options(l, &r.input, r.weighted, "thesis", "independent", &[])?;
    let grid = crate::analysis::parse_grid(&r.freq)?;
    let (vars, levels) = variables(l, &r.vary)?;
    crate::validate::design_box(l, &vars)?;
    let plan = plan(r, &levels)?;
    if let Plan::Lhs { n, .. } = plan {
        // The hypercube keeps one stratum index (4 bytes) per design and variable.
        if n as u64 * vars.len() as u64 > MAX_LHS_CELLS {
            return Err(format!(
                "--samples {n} with {} variables: a Latin hypercube that size needs more than 1 GB; use --design sobol (no memory per design)",
                vars.len()
            ));
        }
    }
    if r.threads > MAX_THREADS {
        return Err(format!(
            "--threads must be at most {MAX_THREADS}, got {}",
            r.threads
        ));
    }
    let design = Design::new(&plan, vars.len())?;
    if design.len() as u64 > MAX_SAMPLES {
        return Err(format!(
            "the grid has {} designs, more than {MAX_SAMPLES}",
            design.len()
        ));
    }
    let constrained = !r.unconstrained;
    let lim = if constrained {
        crate::optimize_cmd::limits(l, &vars, false, &r.limits)?
    } else if !r.limits.is_empty() {
        return Err("--limit: no limits are checked with --unconstrained".into());
    } else {
        Vec::new()
    };
    let mut problem = SeatProblem::new(&l.desc, &l.params, vars, &grid, &opts, lim)?;
    problem.fast = true;
    let mode = if constrained {
        Mode::Constrained
    } else {
        Mode::Power
    };
    let mut csv = match r.csv.as_deref() {
        // Streamed into a partial file renamed over FILE only when the sweep is complete:
        // an interrupt leaves the old CSV whole.
        Some(path) => {
            let mut w = crate::outdir::AtomicFile::create(path.as_ref(), "--csv")?;
            w.write(format!("{}\n", csv_header(&problem, mode)).as_bytes())?;
            Some(w)
        }
        None => None,
    };
    let want_csv = csv.is_some();
    let t = Instant::now();
    let total_blocks = design.len().div_ceil(2048).max(1);
    let mut done = 0usize;
    let mut write_err = None;
    let summary = sweep(
        &problem,
        &design,
        mode,
        r.threads,
        &|records: &[Record]| {
            if want_csv {
                csv_rows(records)
            } else {
                String::new()
            }
        },
        &mut |text: String| {
            done += 1;
            if let Some(w) = csv.as_mut() {
                if write_err.is_none() {
                    if let Err(e) = w.write(text.as_bytes()) {
                        write_err = Some(e);
                    }
                }
            }
            if !r.quiet && (done * 10 / total_blocks) > ((done - 1) * 10 / total_blocks) {
                eprintln!("{} %", done * 100 / total_blocks);
            }
        },
    );
    let wall = t.elapsed().as_secs_f64();
    if let Some(e) = write_err {
        return Err(e);
    }
    if let Some(w) = csv {
        w.commit()?;
    }
    let out = result_json(l, r, &problem, &plan, &summary, wall, &opts, &grid)?;
    crate::validate::whole(&out)?;
    if r.json {
        println!("{out}");
    } else {
        print_text(&out);
    }
    Ok(())
}

fn csv_header(problem: &SeatProblem, mode: Mode) -> String {
    let mut h = vec!["index".to_string()];
    h.extend(problem.variables.iter().map(|v| v.param.clone()));
    h.push("objective_w".into());
    if mode == Mode::Constrained {
        let names = problem.evaluator.varying_elements();
        h.extend(names.iter().map(|n| format!("static_m:{n}")));
        h.extend(names.iter().map(|n| format!("travel_m:{n}")));
        h.push("violation".into());
        h.push("feasible".into());
    }
    h.join(",")
}

/// CSV lines of a block; numbers in Rust's shortest round-trip form, so that a row's
/// values passed to `seatdyn power --param` are the very numbers evaluated.
fn csv_rows(records: &[Record]) -> String {
    use std::fmt::Write as _;
    let mut s = String::with_capacity(records.len() * 256);
    for r in records {
        let _ = write!(s, "{}", r.index);
        for v in &r.values {
            let _ = write!(s, ",{v}");
        }
        let _ = write!(s, ",{}", r.power);
        if !r.peak_travel.is_empty() || !r.static_deflection.is_empty() {
            for v in r.static_deflection.iter().chain(&r.peak_travel) {
                let _ = write!(s, ",{v}");
            }
            let _ = write!(s, ",{},{}", r.violation, r.feasible());
        }
        s.push('\n');
    }
    s
}

#[allow(clippy::too_many_arguments)]
fn result_json(
    l: &Loaded,
    r: &Args,
    problem: &SeatProblem,
    plan: &Plan,
    s: &Summary,
    wall: f64,
    opts: &seatdyn::power::PowerOptions,
    grid: &[f64],
) -> Result<Value, String> {
    let best = s
        .best
        .as_ref()
        .ok_or("no design of the sweep has a finite objective; narrow --vary")?;
    let p = seatdyn::design::with_design(&l.desc, &l.params, &problem.variables, &best.values);
    let params: Map<String, Value> = problem
        .variables
        .iter()
        .zip(&best.values)
        .map(|(v, x)| (v.param.clone(), json!(x)))
        .collect();
    // The best design's objective through the same computation as `seatdyn power`.
    let objective = absorbed_power(&l.desc, &p, grid, opts).total();
    let names = problem.evaluator.varying_elements();
    let map = |v: &[f64]| -> Value {
        names
            .iter()
            .zip(v)
            .map(|(n, x)| (n.to_string(), json!(x)))
            .collect::<Map<_, _>>()
            .into()
    };
    let mut best_json = json!({
        "index": best.index,
        "params": params,
        "objective_w": objective,
        "sweep_objective_w": best.power,
    });
    if !r.unconstrained {
        best_json["feasible"] = json!(best.feasible());
        best_json["violation"] = json!(best.violation);
        best_json["static_deflection_m"] = map(&best.static_deflection);
        best_json["travel_m"] = map(&best.peak_travel);
    }
    let limits = crate::optimize_cmd::limits_json(&problem.limit_list);
    let variables: Vec<Value> = problem
        .variables
        .iter()
        .enumerate()
        .map(|(k, v)| {
            let mut o =
                json!({"param": v.param, "lower": v.lower, "upper": v.upper, "spacing": "log"});
            if let Plan::Grid { levels } = plan {
                o["levels"] = json!(levels[k]);
            }
            o
        })
        .collect();
    let mut out = json!({
        "model": l.desc.name,
        "input": r.input,
        "weighted": r.weighted,
        "objective": "power",
        "design": plan_name(plan),
        "seed": r.seed,
        "evaluations": s.evaluations,
        "wall_s": wall,
        "designs_per_s": s.evaluations as f64 / wall.max(1e-9),
        "constrained": !r.unconstrained,
        "limits": limits,
        "non_finite": s.non_finite,
        "variables": variables,
        "best": best_json,
    });
    // An unconstrained sweep checks no limit, so it counts no feasible design.
    if !r.unconstrained {
        out["feasible"] = json!(s.feasible);
    }
    if let Some(path) = &r.csv {
        out["csv"] = json!(path);
    }
    crate::model::mark_operating_point(l, &mut out);
    Ok(out)
}

fn print_text(out: &Value) {
    if let Some(note) = out["linearised_about"].as_str() {
        println!("note: {note}");
    }
    let best = &out["best"];
    let limits = match out.get("feasible") {
        Some(n) => format!("{n} within the sag and travel limits"),
        None => "unconstrained: sag and travel not checked".into(),
    };
    println!(
        "{}: {} designs ({}, {}) in {:.3} s, {:.0} designs/s; {limits}",
        out["model"].as_str().unwrap_or(""),
        out["evaluations"],
        out["design"].as_str().unwrap_or(""),
        if out["weighted"] == json!(true) {
            "weighted power"
        } else {
            "unweighted power"
        },
        out["wall_s"].as_f64().unwrap_or(0.0),
        out["designs_per_s"].as_f64().unwrap_or(0.0),
    );
    println!(
        "best design #{}: {:.6} W{}",
        best["index"],
        best["objective_w"].as_f64().unwrap_or(f64::NAN),
        match best.get("feasible") {
            Some(Value::Bool(false)) => " (NO design meets the limits: least violating shown)",
            _ => "",
        }
    );
    if let Some(Value::Object(m)) = best.get("params") {
        for (k, v) in m {
            println!("  {k:<10} {:>14.6}", v.as_f64().unwrap_or(f64::NAN));
        }
    }
    if let Some(p) = out.get("csv") {
        println!("every design: {}", p.as_str().unwrap_or(""));
    }
}
