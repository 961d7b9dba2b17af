//! `seatdyn optimize`: seat parameters minimising the weighted absorbed power.

use crate::model::Loaded;
use seatdyn::design::{sensitivity, Design, Limit, LimitKind, SeatProblem, Variable};
use seatdyn::optimize::Settings;
use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, Evaluation, PowerOptions};
use serde_json::{json, Map, Value};
use std::io::{IsTerminal, Write};
use std::time::Instant;

pub struct Request<'a> {
    pub input: &'a str,
    pub unconstrained: bool,
    pub seed: u64,
    pub restarts: u64,
    pub population: usize,
    pub generations: usize,
    pub limits: &'a [String],
    pub vary: &'a [String],
    pub quiet: bool,
    pub json: bool,
    pub extra: &'a Extra,
}

/// The Pareto and robust options of `seatdyn optimize`.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct Extra {
    /// The non-dominated seats of weighted power against static sag and peak travel
    /// (ε-constraint runs: each limit kind tightened to k/LEVELS, k = 1..LEVELS, of what the
    /// optimum within the full limits uses).
    #[arg(long)]
    pub pareto: bool,
    /// Levels per limit kind of --pareto (1 to 10, default 3): LEVELS² constrained runs.
    #[arg(long)]
    pub pareto_levels: Option<usize>,
    /// Robust optimisation over occupants: comma list of p5 and p95 (the occupant's masses
    /// scaled to a 53.5 kg or 100.5 kg body, ISO 7096's light and heavy test persons), p50
    /// (the model's own occupant) or mass factors (e.g. 0.8,1,1.2); every occupant must
    /// meet the limits.
    #[arg(long, value_name = "LIST")]
    pub occupants: Option<String>,
    /// A further excitation for the robust objective (repeatable, docs/cli.md): a tone
    /// amplitude (displacement:M, acceleration:M_S2) or an ISO 8608 road road:CLASS:KMH
    /// moving the floor vertically, whose case counts the mean weighted power (as `power
    /// --excitation road:CLASS:KMH --input z0 --weighted`) and limits travel at 3σ. The
    /// cases: --excitation, then the tones, then the roads, each in the order given.
    #[arg(long = "also-excitation", value_name = "KIND:ARGS")]
    pub also_excitation: Vec<String>,
    /// Deprecated: --also-excitation AMPLITUDE.
    #[arg(long = "also-input", value_name = "AMPLITUDE", hide = true)]
    pub also_input: Vec<String>,
    /// Deprecated: --also-excitation road:CLASS:KMH.
    #[arg(long = "also-road", value_name = "CLASS:KMH", hide = true)]
    pub also_road: Vec<String>,
    /// How the robust objective combines the cases: worst (largest power) or mean
    /// (weighted mean, weights from --weights).
    #[arg(long, default_value = "worst")]
    pub robust: String,
    /// Weights of the cases for --robust mean, comma list (default: equal), in the order
    /// occupants × inputs (inputs varying fastest).
    #[arg(long)]
    pub weights: Option<String>,
}

/// Options that only mean something with another are refused without it, not ignored.
fn check_extra(e: &Extra) -> Result<(), String> {
    let robust_cases = e.occupants.is_some() || !e.also_input.is_empty() || !e.also_road.is_empty();
    if !["worst", "mean"].contains(&e.robust.as_str()) {
        return Err(format!("--robust `{}`: use worst or mean", e.robust));
    }
    if e.robust != "worst" && !robust_cases {
        return Err("--robust applies with --occupants, --also-input or --also-road".into());
    }
    if e.weights.is_some() && e.robust != "mean" {
        return Err("--weights applies with --robust mean".into());
    }
    if e.pareto_levels.is_some() && !e.pareto {
        return Err("--pareto-levels applies with --pareto".into());
    }
    Ok(())
}

/// Design variables: `--vary` if given, else those the spec declares (`design:`).
pub fn variables(l: &Loaded, vary: &[String]) -> Result<Vec<Variable>, String> {
    Ok(seatdyn_app::optimize::variables(l, vary)?)
}

/// `ELEMENT:static=MM` or `ELEMENT:travel=MM` overrides/additions to the default limits.
pub fn limits(
    l: &Loaded,
    vars: &[Variable],
    unconstrained: bool,
    extra: &[String],
) -> Result<Vec<Limit>, String> {
    Ok(seatdyn_app::optimize::limits(
        l,
        vars,
        unconstrained,
        extra,
    )?)
}

/// Search for the seat minimising the weighted absorbed power, then print the optimum
/// against the model's own seat (JSON or text).
pub fn run(l: &Loaded, r: &Request) -> Result<(), String> {
    let amplitude = Amplitude::parse(r.input)?;
    let opts = PowerOptions {
        amplitude,
        weighted: true,
        ..Default::default()
    };
    let vars = variables(l, r.vary)?;
    crate::validate::design_box(l, &vars)?;
    let lim = limits(l, &vars, r.unconstrained, r.limits)?;
    if l.desc.operating_point.is_some() && !r.quiet {
        eprintln!("note: {}", crate::model::ONE_OPERATING_POINT);
    }
    if r.restarts == 0 || r.generations == 0 {
        return Err("--restarts and --generations must be at least 1".into());
    }
    let settings = Settings {
        seed: r.seed,
        population: r.population,
        max_generations: r.generations,
        ..Default::default()
    };
    check_extra(r.extra)?;
    if r.extra.pareto && r.unconstrained {
        // The front is traced by tightening the limits; without them it does not exist (the
        // message said the model had no limits).
        return Err(
            "--pareto trades power against the sag and travel limits, which --unconstrained \
             drops: use one or the other"
                .into(),
        );
    }
    if r.extra.pareto {
        if r.extra.occupants.is_some()
            || !r.extra.also_input.is_empty()
            || !r.extra.also_road.is_empty()
        {
            return Err(
                "--pareto is for one occupant and one input; drop --occupants/--also-input/--also-road".into(),
            );
        }
        return crate::pareto_cmd::run(
            l,
            &crate::pareto_cmd::Request {
                input: r.input,
                opts: &opts,
                variables: &vars,
                limits: &lim,
                levels: r.extra.pareto_levels.unwrap_or(3),
                settings,
                quiet: r.quiet,
                json: r.json,
            },
        );
    }
    if r.extra.occupants.is_some()
        || !r.extra.also_input.is_empty()
        || !r.extra.also_road.is_empty()
    {
        return crate::robust_cmd::run(l, r, &vars, &lim, settings);
    }
    if !r.unconstrained && lim.is_empty() && !r.quiet {
        eprintln!(
            "warning: no default sag or travel limit applies to the elements of `{}` (the defaults name the thesis seat's elements); the optimum may be a seat that sags without bound — give limits with --limit ELEMENT:static=MM",
            l.desc.name
        );
    }
    let grid = thesis_grid();
    let problem = SeatProblem::new(&l.desc, &l.params, vars, &grid, &opts, lim)?;
    let tty = std::io::stderr().is_terminal();
    let Search {
        design,
        evaluations,
        wall,
    } = search(&problem, r, tty)?;
    let p = seatdyn_app::optimize::optimum_params(l, &problem, &design)?;
    let objective = absorbed_power(&l.desc, &p, &grid, &opts).total();
    let baseline = absorbed_power(&l.desc, &l.params, &grid, &opts).total();
    let base_vals: Vec<f64> = problem
        .variables
        .iter()
        .map(|v| l.params[l.desc.param_index(&v.param).unwrap()])
        .collect();
    let (base_eval, base_viol) = problem.assess(&base_vals);
    let result = Outcome {
        design: &design,
        evaluations,
        wall,
        objective,
        baseline,
        base_vals: &base_vals,
        base_eval: &base_eval,
        base_viol,
    };
    let mut out = result_json(l, r, &problem, &result);
    crate::model::mark_operating_point(l, &mut out);
    crate::validate::whole(&out)?;
    if r.json {
        println!("{out}");
    } else {
        print_text(l, r, &problem, &result);
        if let Some(note) = out["linearised_about"].as_str() {
            println!("note: {note}");
        }
    }
    Ok(())
}

/// The best design of the restarts, the evaluations spent and the wall time.
struct Search {
    design: Design,
    evaluations: usize,
    wall: f64,
}

/// `r.restarts` runs (`seatdyn_app::optimize::search`), progress on stderr unless quiet (a
/// bar on a terminal, deciles otherwise).
fn search(problem: &SeatProblem, r: &Request, tty: bool) -> Result<Search, String> {
    let mut last_decile = 0;
    let mut progress = |g: usize, max: usize, best: f64| {
        if r.quiet {
            return;
        }
        let frac = g as f64 / max as f64;
        if tty {
            let n = (frac * 30.0) as usize;
            eprint!(
                "\r[{}{}] generation {g:>4}/{max}  best {best:.6} W",
                "#".repeat(n),
                ".".repeat(30 - n)
            );
            let _ = std::io::stderr().flush();
        } else if (frac * 10.0) as usize > last_decile {
            last_decile = (frac * 10.0) as usize;
            eprintln!("generation {g}/{max}: best {best:.6} W");
        }
    };
    let t = Instant::now();
    let how = seatdyn_app::optimize::Search {
        seed: r.seed,
        restarts: r.restarts,
        population: r.population,
        generations: r.generations,
    };
    let found = seatdyn_app::optimize::search(problem, &how, &mut progress)?;
    let wall = t.elapsed().as_secs_f64();
    if !r.quiet && tty {
        eprintln!();
    }
    Ok(Search {
        design: found.design,
        evaluations: found.evaluations,
        wall,
    })
}

/// The optimum and the baseline (the model's own seat) it is compared with.
struct Outcome<'a> {
    design: &'a Design,
    evaluations: usize,
    wall: f64,
    objective: f64,
    baseline: f64,
    base_vals: &'a [f64],
    base_eval: &'a Evaluation,
    base_viol: f64,
}

/// The JSON document of `seatdyn optimize --json`.
fn result_json(l: &Loaded, r: &Request, problem: &SeatProblem, o: &Outcome) -> Value {
    let Outcome {
        design,
        evaluations,
        wall,
        objective,
        baseline,
        base_vals,
        base_eval,
        base_viol,
    } = *o;
    let names = problem.evaluator.varying_elements();
    let to_map = |v: &[f64]| {
        let mut m = Map::new();
        for (n, x) in names.iter().zip(v) {
            m.insert(n.to_string(), json!(x));
        }
        Value::Object(m)
    };
    let mut params = Map::new();
    for (v, x) in problem.variables.iter().zip(&design.values) {
        params.insert(v.param.clone(), json!(x));
    }
    let sens = |x: &[f64]| -> Value {
        Value::Array(
            sensitivity(problem, x)
                .into_iter()
                .map(|(n, s)| json!({"param": n, "dP_dlnx_w": s}))
                .collect(),
        )
    };
    let limits_json = limits_json(&problem.limit_list);
    json!({
        "model": l.desc.name,
        "input": r.input,
        "constrained": !r.unconstrained,
        "params": params,
        "objective_w": objective,
        "baseline_w": baseline,
        "optimizer_objective_w": design.evaluation.power,
        "feasible": design.violation <= seatdyn::optimize::FEASIBLE,
        "violation": design.violation,
        "evaluations": evaluations,
        "restarts": r.restarts,
        "generations": design.outcome.generations,
        "wall_s": wall,
        "seed": r.seed,
        "limits": limits_json,
        "static_deflection_m": to_map(&design.evaluation.static_deflection),
        "peak_travel_m": to_map(&design.evaluation.peak_travel),
        "baseline_static_deflection_m": to_map(&base_eval.static_deflection),
        "baseline_peak_travel_m": to_map(&base_eval.peak_travel),
        "baseline_feasible": base_viol <= seatdyn::optimize::FEASIBLE,
        "sensitivity_baseline": sens(base_vals),
        "sensitivity_optimum": sens(&design.values),
        "units": problem.variables.iter().map(|v| {
            let i = l.desc.param_index(&v.param).expect("validated variable");
            (v.param.clone(), json!(l.desc.params[i].role.si_unit()))
        }).collect::<serde_json::Map<_, _>>(),
        "at_bound": problem.variables.iter().zip(&design.values)
            .filter_map(|(v, x)| on_bound(v, *x).map(|b| (v.param.clone(), json!(b))))
            .collect::<serde_json::Map<_, _>>(),
    })
}

/// The limits as JSON: element, kind (static or travel) and max_m.
pub fn limits_json(limits: &[Limit]) -> Vec<Value> {
    limits
        .iter()
        .map(|l| json!({"element": l.element, "kind": match l.kind { LimitKind::Static => "static", LimitKind::Travel => "travel" }, "max_m": l.max_m}))
        .collect()
}

/// The text summary: powers, parameters, deflections and sensitivities.
fn print_text(l: &Loaded, r: &Request, problem: &SeatProblem, o: &Outcome) {
    let names = problem.evaluator.varying_elements();
    let (design, evaluations, wall) = (o.design, o.evaluations, o.wall);
    let (objective, baseline, base_eval) = (o.objective, o.baseline, o.base_eval);
    println!(
        "{} {}: weighted absorbed power {:.4} W -> {:.4} W ({} evaluations, {:.2} s, {})",
        l.desc.name,
        r.input,
        baseline,
        objective,
        evaluations,
        wall,
        if r.unconstrained {
            "unconstrained"
        } else if design.violation <= seatdyn::optimize::FEASIBLE {
            "all limits met"
        } else {
            "LIMITS NOT MET"
        }
    );
    print_parameters(l, &problem.variables, &design.values);
    print_deflections(&names, &problem.limit_list, base_eval, &design.evaluation);
    println!("\nsensitivity at the optimum, dP/dln(x) [W]:");
    for (n, s) in sensitivity(problem, &design.values) {
        println!("  {n:<10} {s:>12.5}");
    }
}

/// Whether a value sits on one of its bounds (within 0.1 % in log terms, where a search in
/// log coordinates cannot tell it from the bound).
pub fn on_bound(v: &Variable, x: f64) -> Option<&'static str> {
    let near = |b: f64| (x / b).ln().abs() < 1e-3;
    if near(v.lower) {
        Some("lower")
    } else if near(v.upper) {
        Some("upper")
    } else {
        None
    }
}

fn print_parameters(l: &Loaded, vars: &[Variable], values: &[f64]) {
    println!(
        "\n{:<10} {:>12} {:>12} {:>12} {:>12}  {:<10}",
        "parameter", "baseline", "optimum", "lower", "upper", "unit"
    );
    for (v, x) in vars.iter().zip(values) {
        let i = l.desc.param_index(&v.param).expect("validated variable");
        let flag = on_bound(v, *x).map_or(String::new(), |b| format!("  at its {b} bound"));
        println!(
            "{:<10} {:>12.3} {:>12.3} {:>12.3} {:>12.3}  {:<10}{flag}",
            v.param,
            l.params[i],
            x,
            v.lower,
            v.upper,
            l.desc.params[i].role.si_unit()
        );
    }
}

fn print_deflections(
    names: &[&str],
    limits: &[Limit],
    base: &seatdyn::power::Evaluation,
    opt: &seatdyn::power::Evaluation,
) {
    let limit = |n: &str, k: LimitKind| {
        limits
            .iter()
            .find(|l| l.element == n && l.kind == k)
            .map(|l| l.max_m)
    };
    let cell = |v: Option<f64>| v.map_or(format!("{:>9}", "-"), |m| format!("{:>7.1}mm", 1e3 * m));
    println!(
        "\n{:<24} {:>10} {:>10} {:>9} {:>10} {:>10} {:>9}",
        "element", "sag base", "sag opt", "limit", "travel base", "travel opt", "limit"
    );
    for (i, n) in names.iter().enumerate() {
        let (ls, lt) = (limit(n, LimitKind::Static), limit(n, LimitKind::Travel));
        let binding = |v: f64, l: Option<f64>| l.is_some_and(|m| v.abs() >= 0.999 * m);
        let mark = if binding(opt.static_deflection[i], ls) || binding(opt.peak_travel[i], lt) {
            "  at its limit"
        } else {
            ""
        };
        println!(
            "{:<24} {:>8.1}mm {:>8.1}mm {} {:>10.1}mm {:>8.1}mm {}{mark}",
            n,
            1e3 * base.static_deflection[i],
            1e3 * opt.static_deflection[i],
            cell(ls),
            1e3 * base.peak_travel[i],
            1e3 * opt.peak_travel[i],
            cell(lt)
        );
    }
    // The same sag is shown differently by `statics` (issue 26): say which one this is.
    println!(
        "sag: linear statics about the drawn posture (K q = weight), as the limits are \
         defined; `seatdyn statics` solves the nonlinear equilibrium (finite rotations), \
         which sags more or less"
    );
}
