//! `sweep`: every design of a Sobol, Latin-hypercube or grid plan over the design
//! variables, evaluated on all cores; the best design (within the sag and travel limits
//! unless unconstrained), and optionally every design as CSV rows handed to the front end
//! in design order.

use crate::error::{analysis, Error, Result};
use crate::optimize::{by_element, by_variable, limits_out, LimitOut};
use crate::{Named, Session};
use seatdyn::design::{SeatProblem, Variable};
use seatdyn::power::{absorbed_power, PowerOptions};
use seatdyn::sweep::sampling::{Design, Plan};
use seatdyn::sweep::{sweep, Mode, Record, Summary};
use serde::Serialize;
use std::time::Instant;

/// Largest Latin hypercube, in designs × variables (4 bytes each).
const MAX_LHS_CELLS: u64 = 250_000_000;
/// Most worker threads.
pub const MAX_THREADS: usize = 256;
/// Most designs one sweep evaluates.
pub const MAX_SAMPLES: u64 = 1 << 32;
/// Designs per block of CSV rows (the runtime's block).
const BLOCK: usize = 2048;

/// `seatdyn sweep`'s request, as written on the command line.
#[derive(Clone, Debug)]
pub struct Request {
    /// The tone amplitude, as for `power`.
    pub input: String,
    pub weighted: bool,
    /// The tone grid (`--freq`).
    pub freq: String,
    /// `NAME=LOWER:UPPER[:LEVELS]` (default: the spec's `design:` variables).
    pub vary: Vec<String>,
    pub samples: u64,
    /// `lhs`, `sobol` or `grid` (default: lhs, or grid when a `--vary` gives LEVELS).
    pub design: Option<String>,
    pub seed: u64,
    pub unconstrained: bool,
    /// `ELEMENT:static_m=M` / `ELEMENT:travel_m=M` overrides (the old `static=MM` with a note).
    pub limits: Vec<String>,
    /// `power` (the only objective).
    pub objective: String,
    /// Worker threads (0: every core).
    pub threads: usize,
    /// Where the front end writes every design, echoed in the result (`csv`).
    pub csv: Option<String>,
}

impl Default for Request {
    fn default() -> Self {
        Request {
            input: "displacement:0.005".into(),
            weighted: false,
            freq: "1:20:1".into(),
            vary: Vec::new(),
            samples: 10_000,
            design: None,
            seed: 1,
            unconstrained: false,
            limits: Vec::new(),
            objective: "power".into(),
            threads: 0,
            csv: None,
        }
    }
}

/// A checked request: the problem and the plan.
pub struct Prepared {
    pub problem: SeatProblem,
    pub plan: Plan,
    pub design: Design,
    pub mode: Mode,
    pub opts: PowerOptions,
    pub grid: Vec<f64>,
}

/// `--vary NAME=LO:HI[:N]`: the variables and, per variable, its grid level count if given.
fn variables(s: &Session, vary: &[String]) -> Result<(Vec<Variable>, Vec<Option<usize>>)> {
    let shape = |v: &str| {
        Error::option(
            "--vary",
            format!("--vary `{v}`: expected NAME=LOWER:UPPER[:LEVELS]"),
        )
    };
    let mut plain = Vec::new();
    let mut levels = Vec::new();
    for v in vary {
        let (name, range) = v.split_once('=').ok_or_else(|| shape(v))?;
        let parts: Vec<&str> = range.split(':').collect();
        match parts.len() {
            2 => levels.push(None),
            3 => {
                let n: usize = parts[2]
                    .parse()
                    .ok()
                    .filter(|n| (1..=1_000_000).contains(n))
                    .ok_or_else(|| {
                        Error::option(
                            "--vary",
                            format!(
                                "--vary {name}: `{}` is not a level count from 1 to 1000000",
                                parts[2]
                            ),
                        )
                    })?;
                levels.push(Some(n));
            }
            _ => return Err(shape(v)),
        }
        plain.push(format!("{name}={}:{}", parts[0], parts[1]));
    }
    let vars = crate::optimize::variables(s, &plain)?;
    if levels.is_empty() {
        levels = vec![None; vars.len()];
    }
    Ok((vars, levels))
}

/// The plan: `--design`, or a grid when some `--vary` gives its levels, else Latin hypercube.
fn plan(r: &Request, levels: &[Option<usize>]) -> Result<Plan> {
    if !(1..=MAX_SAMPLES).contains(&r.samples) {
        return Err(Error::option(
            "--samples",
            format!(
                "--samples must be from 1 to {MAX_SAMPLES}, got {}",
                r.samples
            ),
        ));
    }
    let n = r.samples as usize;
    let any_levels = levels.iter().any(Option::is_some);
    let kind = r
        .design
        .as_deref()
        .unwrap_or(if any_levels { "grid" } else { "lhs" });
    if any_levels && kind != "grid" {
        return Err(Error::option(
            "--design",
            format!(
                "--vary NAME=LO:HI:LEVELS sets grid levels; they do not apply to --design {kind}"
            ),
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
        _ => Err(Error::option(
            "--design",
            format!("--design `{kind}`: use lhs, sobol or grid"),
        )),
    }
}

/// The plan's name as `--design` spells it.
pub fn plan_name(p: &Plan) -> &'static str {
    match p {
        Plan::Lhs { .. } => "lhs",
        Plan::Sobol { .. } => "sobol",
        Plan::Grid { .. } => "grid",
    }
}

/// Check `r` against the model; nothing is evaluated yet.
pub fn prepare(s: &Session, r: &Request) -> Result<Prepared> {
    crate::bounds::amplitude("--input", &r.input)?;
    if r.objective != "power" {
        return Err(Error::option(
            "--objective",
            format!(
                "--objective `{}`: the sweep's objective is `power` (the tone-sum absorbed power of `seatdyn power`)",
                r.objective
            ),
        ));
    }
    let spec = crate::options::PowerSpec {
        input: &r.input,
        weighted: r.weighted,
        ..Default::default()
    };
    let opts = crate::options::power(&s.desc, &spec)?;
    let grid = crate::grid::parse("--freq", &r.freq)?;
    let (vars, levels) = variables(s, &r.vary)?;
    crate::bounds::design_box(s, &vars)?;
    let plan = plan(r, &levels)?;
    if let Plan::Lhs { n, .. } = plan {
        // The hypercube keeps one stratum index (4 bytes) per design and variable.
        if n as u64 * vars.len() as u64 > MAX_LHS_CELLS {
            return Err(Error::option("--samples", format!(
                "--samples {n} with {} variables: a Latin hypercube that size needs more than 1 GB; use --design sobol (no memory per design)",
                vars.len()
            )));
        }
    }
    if r.threads > MAX_THREADS {
        return Err(Error::option(
            "--threads",
            format!("--threads must be at most {MAX_THREADS}, got {}", r.threads),
        ));
    }
    let design =
        Design::new(&plan, vars.len()).map_err(|e| Error::option("--design", e.to_string()))?;
    if design.len() as u64 > MAX_SAMPLES {
        return Err(Error::option(
            "--vary",
            format!(
                "the grid has {} designs, more than {MAX_SAMPLES}",
                design.len()
            ),
        ));
    }
    let lim = crate::optimize::limits(s, &vars, r.unconstrained, &r.limits)?;
    let mut problem =
        SeatProblem::new(&s.desc, &s.params, vars, &grid, &opts, lim).map_err(analysis)?;
    problem.fast = true;
    let mode = if r.unconstrained {
        Mode::Power
    } else {
        Mode::Constrained
    };
    Ok(Prepared {
        problem,
        plan,
        design,
        mode,
        opts,
        grid,
    })
}

impl Prepared {
    /// The header of the CSV of every design: index, the variables, the objective and, when
    /// constrained, sag and travel per element, the violation and whether it is feasible.
    pub fn csv_header(&self) -> String {
        let mut h = vec!["index".to_string()];
        h.extend(self.problem.variables.iter().map(|v| v.param.clone()));
        h.push("objective_w".into());
        if self.mode == Mode::Constrained {
            let names = self.problem.evaluator.varying_elements();
            h.extend(names.iter().map(|n| format!("static_m:{n}")));
            h.extend(names.iter().map(|n| format!("travel_m:{n}")));
            h.push("violation".into());
            h.push("feasible".into());
        }
        h.join(",")
    }

    /// Blocks of designs the sweep hands out (each a call of the sink).
    pub fn blocks(&self) -> usize {
        self.design.len().div_ceil(BLOCK).max(1)
    }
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

/// A variable of the plan.
#[derive(Clone, Debug, Serialize)]
pub struct PlanVariable {
    pub param: String,
    pub lower: f64,
    pub upper: f64,
    pub spacing: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub levels: Option<usize>,
}

/// The best design of the sweep.
#[derive(Clone, Debug, Serialize)]
pub struct Best {
    pub index: usize,
    pub params: Named<f64>,
    /// Through the same computation as `seatdyn power`.
    pub objective_w: f64,
    /// The power the sweep saw (its fast path).
    pub sweep_objective_w: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feasible: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub violation: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub static_deflection_m: Option<Named<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub travel_m: Option<Named<f64>>,
    /// The design values, in the order of the variables.
    #[serde(skip)]
    pub values: Vec<f64>,
}

/// `seatdyn sweep --json`.
#[derive(Clone, Debug, Serialize)]
pub struct Sweep {
    pub model: String,
    pub input: String,
    pub weighted: bool,
    pub objective: &'static str,
    pub design: &'static str,
    pub seed: u64,
    pub evaluations: usize,
    pub wall_s: f64,
    pub designs_per_s: f64,
    pub constrained: bool,
    pub limits: Vec<LimitOut>,
    pub non_finite: usize,
    pub variables: Vec<PlanVariable>,
    pub best: Best,
    /// Designs within the limits (an unconstrained sweep checks none, so counts none).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub feasible: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub csv: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub linearised_about: Option<&'static str>,
}

/// Evaluate every design. With `rows`, each block's CSV rows reach `sink` in design order
/// (empty text without); `sink(text, blocks_done, blocks)` runs on the calling thread.
pub fn run(
    s: &Session,
    r: &Request,
    p: &Prepared,
    rows: bool,
    sink: &mut dyn FnMut(&str, usize, usize),
) -> Result<Sweep> {
    let t = Instant::now();
    let total = p.blocks();
    let mut done = 0usize;
    let map = |records: &[Record]| {
        if rows {
            csv_rows(records)
        } else {
            String::new()
        }
    };
    let summary = sweep(
        &p.problem,
        &p.design,
        p.mode,
        r.threads,
        &map,
        &mut |text: String| {
            done += 1;
            sink(&text, done, total);
        },
    );
    let wall_s = t.elapsed().as_secs_f64();
    let best = best(s, r, p, &summary)?;
    let problem = &p.problem;
    let variables = problem
        .variables
        .iter()
        .enumerate()
        .map(|(k, v)| PlanVariable {
            param: v.param.clone(),
            lower: v.lower,
            upper: v.upper,
            spacing: "log",
            levels: match &p.plan {
                Plan::Grid { levels } => Some(levels[k]),
                _ => None,
            },
        })
        .collect();
    Ok(Sweep {
        model: s.desc.name.clone(),
        input: r.input.clone(),
        weighted: r.weighted,
        objective: "power",
        design: plan_name(&p.plan),
        seed: r.seed,
        evaluations: summary.evaluations,
        wall_s,
        designs_per_s: summary.evaluations as f64 / wall_s.max(1e-9),
        constrained: !r.unconstrained,
        limits: limits_out(&problem.limit_list),
        non_finite: summary.non_finite,
        variables,
        best,
        feasible: (!r.unconstrained).then_some(summary.feasible),
        csv: r.csv.clone(),
        linearised_about: s
            .desc
            .operating_point
            .is_some()
            .then_some(crate::session::ONE_OPERATING_POINT),
    })
}

fn best(s: &Session, r: &Request, p: &Prepared, summary: &Summary) -> Result<Best> {
    let best = summary.best.as_ref().ok_or_else(|| {
        Error::Analysis("no design of the sweep has a finite objective; narrow --vary".into())
    })?;
    let vars = &p.problem.variables;
    let full = seatdyn::design::with_design(&s.desc, &s.params, vars, &best.values);
    let names = p.problem.evaluator.varying_elements();
    let constrained = !r.unconstrained;
    Ok(Best {
        index: best.index,
        params: by_variable(vars, &best.values),
        // The best design's objective through the same computation as `seatdyn power`.
        objective_w: absorbed_power(&s.desc, &full, &p.grid, &p.opts).total(),
        sweep_objective_w: best.power,
        feasible: constrained.then(|| best.feasible()),
        violation: constrained.then_some(best.violation),
        static_deflection_m: constrained.then(|| by_element(&names, &best.static_deflection)),
        travel_m: constrained.then(|| by_element(&names, &best.peak_travel)),
        values: best.values.clone(),
    })
}

#[cfg(test)]
mod tests {
    use super::{plan, Plan, Request};

    #[test]
    fn the_plan_follows_the_levels_and_refuses_by_option() {
        let r = |samples: u64, design: Option<&str>| Request {
            samples,
            design: design.map(str::to_string),
            ..Default::default()
        };
        // Levels on one variable make a grid; the other gets floor(N^(1/d)) = 10 levels.
        match plan(&r(100, None), &[Some(3), None]).unwrap() {
            Plan::Grid { levels } => assert_eq!(levels, vec![3, 10]),
            p => panic!("{p:?}"),
        }
        assert!(matches!(
            plan(&r(100, None), &[None, None]).unwrap(),
            Plan::Lhs { n: 100, seed: 1 }
        ));
        for (req, levels, option) in [
            (r(100, Some("sobol")), vec![Some(3)], "--design"),
            (r(100, Some("halton")), vec![None], "--design"),
            (r(0, None), vec![None], "--samples"),
        ] {
            let e = plan(&req, &levels).unwrap_err();
            assert_eq!(e.option_name(), Some(option), "{e}");
        }
    }
}
