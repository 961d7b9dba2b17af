//! `optimize`'s shared core: the design variables (`--vary` or the spec's `design:`), the
//! sag and travel limits (`--limit`, mm), the restarts of the search and the optimum's
//! parameters. The CLI's `optimize` (and `sweep`, `--pareto`, `--occupants`) and Python's
//! `Model.optimize` both run it. The JSON of `optimize` is still built by the CLI.

use crate::error::{Error, Result};
use crate::Session;
use seatdyn::design::{default_limits, optimize, Design, Limit, LimitKind, SeatProblem, Variable};
use seatdyn::optimize::Settings;

fn bad(option: &str, m: String) -> Error {
    Error::option(option, m)
}

/// Design variables: `--vary NAME=LOWER:UPPER` if given, else those the spec declares.
pub fn variables(s: &Session, vary: &[String]) -> Result<Vec<Variable>> {
    if !vary.is_empty() {
        let mut names: Vec<&str> = vary
            .iter()
            .filter_map(|v| v.split_once('=').map(|x| x.0))
            .collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(bad("--vary", format!("--vary {} is given twice", w[0])));
        }
        return vary.iter().map(|v| variable(v)).collect();
    }
    let v = seatdyn::design::declared_variables(&s.desc);
    if v.is_empty() {
        let knobs: Vec<&str> = seatdyn::design::seat_parameters(&s.desc)
            .into_iter()
            .map(|i| s.desc.params[i].name.as_str())
            .collect();
        let hint = match knobs.first() {
            Some(k) => format!(
                "; e.g. `design: {{{k}: {{min: …, max: …}}}}` (SI). Its seat parameters: {}",
                knobs.join(", ")
            ),
            None => "; it has no part with `role: seat` and so no seat parameters".to_string(),
        };
        return Err(Error::Model(format!(
            "model `{}` declares no design variables: add a `design:` section with bounds to \
             the model or seat part file, or pass --vary NAME=LOWER:UPPER{hint}",
            s.desc.name
        )));
    }
    Ok(v)
}

fn variable(v: &str) -> Result<Variable> {
    let shape = || bad("--vary", format!("--vary `{v}`: expected NAME=LOWER:UPPER"));
    let (name, range) = v.split_once('=').ok_or_else(shape)?;
    let (a, b) = range.split_once(':').ok_or_else(shape)?;
    let number = |x: &str| {
        x.parse::<f64>()
            .map_err(|_| bad("--vary", format!("--vary {name}: `{x}` is not a number")))
    };
    Ok(Variable {
        param: name.to_string(),
        lower: number(a)?,
        upper: number(b)?,
    })
}

/// The default sag and travel limits with `ELEMENT:static_m=M` / `ELEMENT:travel_m=M`
/// overrides in metres (0 removes one); none when `unconstrained`.
pub fn limits(
    s: &Session,
    vars: &[Variable],
    unconstrained: bool,
    extra: &[String],
) -> Result<Vec<Limit>> {
    if unconstrained {
        return Ok(Vec::new());
    }
    let mut lim = default_limits(&s.desc, vars);
    for e in extra {
        // `ELEMENT:static_m=M` / `travel_m=M` (or the deprecated mm spelling, whose note the
        // front end printed when it checked the request).
        let (el, is_static, max_m) = crate::options::limit(e, &mut Vec::new())?;
        let kind = if is_static {
            LimitKind::Static
        } else {
            LimitKind::Travel
        };
        lim.retain(|x| !(x.element == el && x.kind == kind));
        if max_m > 0.0 {
            lim.push(Limit {
                element: el,
                kind,
                max_m,
            });
        }
    }
    Ok(lim)
}

/// How the search runs: the first seed, restarts (seeds `seed, seed + 1, …`), DE settings.
#[derive(Clone, Copy, Debug)]
pub struct Search {
    pub seed: u64,
    pub restarts: u64,
    pub population: usize,
    pub generations: usize,
}

/// The best design of the restarts and the evaluations spent.
pub struct Found {
    pub design: Design,
    pub evaluations: usize,
}

/// Run the restarts and keep the best (feasible first); `progress(generation, max, best)`.
pub fn search(
    problem: &SeatProblem,
    r: &Search,
    progress: &mut dyn FnMut(usize, usize, f64),
) -> Result<Found> {
    if r.restarts == 0 || r.generations == 0 {
        return Err(Error::option(
            "--restarts",
            "--restarts and --generations must be at least 1",
        ));
    }
    let mut design: Option<Design> = None;
    let mut evaluations = 0;
    for k in 0..r.restarts {
        let settings = Settings {
            seed: r.seed.wrapping_add(k),
            population: r.population,
            max_generations: r.generations,
            ..Default::default()
        };
        let d = optimize(problem, &settings, progress);
        evaluations += d.outcome.evaluations;
        let better = match &design {
            None => true,
            Some(b) => seatdyn::optimize::better(
                (d.evaluation.power, d.violation),
                (b.evaluation.power, b.violation),
            ),
        };
        if better {
            design = Some(d);
        }
    }
    Ok(Found {
        design: design.expect("at least one run"),
        evaluations,
    })
}

/// The model's parameters with the optimum's values, checked solvable.
pub fn optimum_params(s: &Session, problem: &SeatProblem, design: &Design) -> Result<Vec<f64>> {
    let p = seatdyn::design::with_design(&s.desc, &s.params, &problem.variables, &design.values);
    // The box corners were checked; the optimum must pass the same check `power --param` does.
    if let Some(msg) = seatdyn_derive::ill_posed(&s.desc, &p) {
        return Err(Error::Analysis(format!(
            "the optimum found is not a solvable model ({msg}); narrow --vary"
        )));
    }
    Ok(p)
}
