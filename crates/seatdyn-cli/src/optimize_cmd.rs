//! `seatdyn optimize`: its clap options and how its result is shown; the search and every
//! number are `seatdyn_app::optimize`'s.

use crate::model::Loaded;
use seatdyn_app::optimize::{self, on_bound, optimum::Optimum, LimitOut, Outcome, Progress};
use seatdyn_app::Diagnostic;
use std::io::{IsTerminal, Write};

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

impl Extra {
    fn to_app(&self) -> seatdyn_app::optimize::Extra {
        seatdyn_app::optimize::Extra {
            pareto: self.pareto,
            pareto_levels: self.pareto_levels,
            occupants: self.occupants.clone(),
            also_input: self.also_input.clone(),
            also_road: self.also_road.clone(),
            robust: self.robust.clone(),
            weights: self.weights.clone(),
        }
    }
}

impl Request<'_> {
    /// The application layer's request.
    pub fn to_app(&self) -> optimize::Request {
        optimize::Request {
            input: self.input.to_string(),
            unconstrained: self.unconstrained,
            search: optimize::Search {
                seed: self.seed,
                restarts: self.restarts,
                population: self.population,
                generations: self.generations,
            },
            limits: self.limits.to_vec(),
            vary: self.vary.to_vec(),
            extra: self.extra.to_app(),
        }
    }
}

/// Search for the seat (`seatdyn_app::optimize`), then print the optimum against the
/// model's own seat, the front or the robust seat (JSON or text).
pub fn run(l: &Loaded, r: &Request) -> Result<(), String> {
    let req = r.to_app();
    let prepared = optimize::prepare(l, &req)?;
    if !r.quiet {
        for d in &prepared.diagnostics {
            match d {
                Diagnostic::Note(n) => eprintln!("note: {n}"),
                Diagnostic::Warning(w) => eprintln!("warning: {w}"),
            }
        }
    }
    let tty = std::io::stderr().is_terminal();
    let mut last_decile = 0;
    let mut progress = |p: Progress| {
        if !r.quiet {
            show(p, tty, &mut last_decile);
        }
    };
    let outcome = optimize::run(l, &req, &prepared, &mut progress)?;
    if !r.quiet && tty && prepared.variant == optimize::Variant::Optimum {
        eprintln!();
    }
    let out = serde_json::to_value(&outcome).map_err(|e| e.to_string())?;
    crate::validate::whole(&out)?;
    if r.json {
        println!("{out}");
        return Ok(());
    }
    match &outcome {
        Outcome::Optimum(o) => {
            print_text(o);
            if let Some(note) = o.linearised_about {
                println!("note: {note}");
            }
        }
        Outcome::Pareto(_) => crate::pareto_cmd::print_text(&out),
        Outcome::Robust(_) => crate::robust_cmd::print_text(&out),
    }
    Ok(())
}

/// Progress on stderr: a bar on a terminal, deciles otherwise; each run of a front; every
/// 50th generation of a robust search.
fn show(p: Progress, tty: bool, last_decile: &mut usize) {
    match p {
        Progress::Generation { done, of, best } => {
            let frac = done as f64 / of as f64;
            if tty {
                let n = (frac * 30.0) as usize;
                eprint!(
                    "\r[{}{}] generation {done:>4}/{of}  best {best:.6} W",
                    "#".repeat(n),
                    ".".repeat(30 - n)
                );
                let _ = std::io::stderr().flush();
            } else if (frac * 10.0) as usize > *last_decile {
                *last_decile = (frac * 10.0) as usize;
                eprintln!("generation {done}/{of}: best {best:.6} W");
            }
        }
        Progress::ParetoRun { done, of } => eprintln!("pareto run {done}/{of}"),
        Progress::Robust { done, of, best } => {
            if done % 50 == 0 {
                eprintln!("generation {done}/{of}: robust objective {best:.6} W");
            }
        }
    }
}

/// The text summary: powers, parameters, deflections and sensitivities.
fn print_text(o: &Optimum) {
    println!(
        "{} {}: weighted absorbed power {:.4} W -> {:.4} W ({} evaluations, {:.2} s, {})",
        o.model,
        o.input,
        o.baseline_w,
        o.objective_w,
        o.evaluations,
        o.wall_s,
        if !o.constrained {
            "unconstrained"
        } else if o.feasible {
            "all limits met"
        } else {
            "LIMITS NOT MET"
        }
    );
    print_parameters(o);
    print_deflections(o);
    println!("\nsensitivity at the optimum, dP/dln(x) [W]:");
    for s in &o.sensitivity_optimum {
        println!("  {:<10} {:>12.5}", s.param, s.dp_dlnx_w);
    }
}

fn print_parameters(o: &Optimum) {
    println!(
        "\n{:<10} {:>12} {:>12} {:>12} {:>12}  {:<10}",
        "parameter", "baseline", "optimum", "lower", "upper", "unit"
    );
    for ((v, (_, x)), base) in o
        .variables
        .iter()
        .zip(o.params.iter())
        .zip(&o.baseline_values)
    {
        let flag = on_bound(v, *x).map_or(String::new(), |b| format!("  at its {b} bound"));
        println!(
            "{:<10} {:>12.3} {:>12.3} {:>12.3} {:>12.3}  {:<10}{flag}",
            v.param,
            base,
            x,
            v.lower,
            v.upper,
            o.units.get(&v.param).copied().unwrap_or("")
        );
    }
}

fn print_deflections(o: &Optimum) {
    let limit = |n: &str, k: &str| {
        o.limits
            .iter()
            .find(|l: &&LimitOut| l.element == n && l.kind == k)
            .map(|l| l.max_m)
    };
    let cell = |v: Option<f64>| v.map_or(format!("{:>9}", "-"), |m| format!("{:>7.1}mm", 1e3 * m));
    println!(
        "\n{:<24} {:>10} {:>10} {:>9} {:>10} {:>10} {:>9}",
        "element", "sag base", "sag opt", "limit", "travel base", "travel opt", "limit"
    );
    let rows = o
        .baseline_static_deflection_m
        .iter()
        .zip(o.static_deflection_m.iter())
        .zip(o.baseline_peak_travel_m.iter().zip(o.peak_travel_m.iter()));
    for (((n, sag_base), (_, sag_opt)), ((_, travel_base), (_, travel_opt))) in rows {
        let (ls, lt) = (limit(n, "static"), limit(n, "travel"));
        let binding = |v: f64, l: Option<f64>| l.is_some_and(|m| v.abs() >= 0.999 * m);
        let mark = if binding(*sag_opt, ls) || binding(*travel_opt, lt) {
            "  at its limit"
        } else {
            ""
        };
        println!(
            "{:<24} {:>8.1}mm {:>8.1}mm {} {:>10.1}mm {:>8.1}mm {}{mark}",
            n,
            1e3 * sag_base,
            1e3 * sag_opt,
            cell(ls),
            1e3 * travel_base,
            1e3 * travel_opt,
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
