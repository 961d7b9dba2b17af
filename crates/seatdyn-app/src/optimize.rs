//! `optimize`: seat parameters minimising the weighted absorbed power, in three variants —
//! one seat for the model's occupant ([`optimum`]), the Pareto front of power against sag
//! and travel (`--pareto`, [`pareto`]) and one seat for several occupants and excitations
//! (`--occupants`, `--also-excitation`, [`robust`]). Here: the request and its
//! checks, the design variables (`--vary` or the spec's `design:`), the sag and travel
//! limits (`--limit`, mm), the restarts of the search and the optimum's parameters. The
//! CLI's `optimize`, the report's design-space section and Python's `Model.optimize` run it.

pub mod optimum;
pub mod pareto;
pub mod robust;

use crate::error::{Error, Result};
use crate::{Diagnostic, Session};
use seatdyn::design::{default_limits, optimize, Design, Limit, LimitKind, SeatProblem, Variable};
use seatdyn::optimize::Settings;
use seatdyn::power::{Amplitude, PowerOptions};
use serde::Serialize;

fn bad(option: &str, m: String) -> Error {
    Error::option(option, m)
}

/// Design variables: `--vary NAME=LOWER:UPPER` if given, else those the spec declares.
pub fn variables(s: &Session, vary: &[String]) -> Result<Vec<Variable>> {
    if !vary.is_empty() {
        let names: Vec<&str> = vary
            .iter()
            .filter_map(|v| v.split_once('=').map(|x| x.0))
            .collect();
        if let Some(n) = crate::options::first_repeat(&names) {
            return Err(bad("--vary", format!("--vary {n} is given twice")));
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
        // Given and never checked would be a silent no-op (`optimize` did just that).
        if !extra.is_empty() {
            return Err(Error::option(
                "--limit",
                "--limit: no limits are checked with --unconstrained",
            ));
        }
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

impl Search {
    /// The DE settings of the first restart (the Pareto and robust runs use one).
    pub fn settings(&self) -> Settings {
        Settings {
            seed: self.seed,
            population: self.population,
            max_generations: self.generations,
            ..Default::default()
        }
    }
}

impl Default for Search {
    /// `seatdyn optimize`'s defaults: seed 1, one run, automatic population, 300 generations.
    fn default() -> Self {
        Search {
            seed: 1,
            restarts: 1,
            population: 0,
            generations: 300,
        }
    }
}

/// The Pareto and robust options (`--pareto`, `--occupants`, `--also-excitation`, …) as written.
#[derive(Clone, Debug)]
pub struct Extra {
    pub pareto: bool,
    /// Levels per limit kind of `--pareto` (1 to 10; default 3).
    pub pareto_levels: Option<usize>,
    /// `p5,p50,p95` or mass factors.
    pub occupants: Option<String>,
    /// Further tone amplitudes, as `--input`.
    pub also_input: Vec<String>,
    /// Roads `CLASS:KMH`.
    pub also_road: Vec<String>,
    /// `worst` or `mean`.
    pub robust: String,
    /// Weights of `--robust mean`, comma list.
    pub weights: Option<String>,
}

impl Default for Extra {
    fn default() -> Self {
        Extra {
            pareto: false,
            pareto_levels: None,
            occupants: None,
            also_input: Vec::new(),
            also_road: Vec::new(),
            robust: "worst".into(),
            weights: None,
        }
    }
}

impl Extra {
    /// Whether a robust case beyond the model's occupant and `--input` is asked for.
    pub fn robust_cases(&self) -> bool {
        self.occupants.is_some() || !self.also_input.is_empty() || !self.also_road.is_empty()
    }
}

/// `seatdyn optimize`'s request, as written on the command line.
#[derive(Clone, Debug)]
pub struct Request {
    /// The tone amplitude (`displacement:M` or `acceleration:A`).
    pub input: String,
    /// Bounds only: no sag or travel limits.
    pub unconstrained: bool,
    pub search: Search,
    /// `ELEMENT:static_m=M` / `ELEMENT:travel_m=M` overrides (the old `static=MM` with a note).
    pub limits: Vec<String>,
    /// `NAME=LOWER:UPPER` (default: the spec's `design:` variables).
    pub vary: Vec<String>,
    pub extra: Extra,
}

impl Default for Request {
    fn default() -> Self {
        Request {
            input: "displacement:0.005".into(),
            unconstrained: false,
            search: Search::default(),
            limits: Vec::new(),
            vary: Vec::new(),
            extra: Extra::default(),
        }
    }
}

impl Request {
    /// What can be checked without the model: the amplitude, the optimiser's bounds and
    /// the options that only mean something with another (refused without it, not ignored).
    pub fn check(&self) -> Result<()> {
        crate::bounds::amplitude("--input", &self.input)?;
        let h = &self.search;
        crate::bounds::optimizer(h.population, h.generations, h.restarts)?;
        let e = &self.extra;
        if !["worst", "mean"].contains(&e.robust.as_str()) {
            return Err(bad(
                "--robust",
                format!("--robust `{}`: use worst or mean", e.robust),
            ));
        }
        if e.robust != "worst" && !e.robust_cases() {
            return Err(bad(
                "--robust",
                "--robust applies with --occupants or --also-excitation".into(),
            ));
        }
        if e.weights.is_some() && e.robust != "mean" {
            return Err(bad(
                "--weights",
                "--weights applies with --robust mean".into(),
            ));
        }
        if e.pareto_levels.is_some() && !e.pareto {
            return Err(bad(
                "--pareto-levels",
                "--pareto-levels applies with --pareto".into(),
            ));
        }
        if e.pareto && self.unconstrained {
            // The front is traced by tightening the limits; without them it does not exist.
            return Err(bad(
                "--pareto",
                "--pareto trades power against the sag and travel limits, which \
                 --unconstrained drops: use one or the other"
                    .into(),
            ));
        }
        if e.pareto && e.robust_cases() {
            return Err(bad(
                "--pareto",
                "--pareto is for one occupant and one excitation; drop \
                 --occupants/--also-excitation"
                    .into(),
            ));
        }
        Ok(())
    }
}

/// Which search the request asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// One seat for the model's occupant under `--input`.
    Optimum,
    /// `--pareto`.
    Pareto,
    /// `--occupants`, `--also-excitation` (tones and roads).
    Robust,
}

/// A checked request: the power options, variables and limits, and what to tell the user
/// before the search starts.
#[derive(Clone, Debug)]
pub struct Prepared {
    pub opts: PowerOptions,
    pub variables: Vec<Variable>,
    pub limits: Vec<Limit>,
    pub variant: Variant,
    pub diagnostics: Vec<Diagnostic>,
}

/// Check `req` against the model: everything is refused here, before any search.
pub fn prepare(s: &Session, req: &Request) -> Result<Prepared> {
    req.check()?;
    let amplitude =
        Amplitude::parse(&req.input).map_err(|e| bad("--input", format!("--input: {e}")))?;
    let opts = PowerOptions {
        amplitude,
        weighted: true,
        ..Default::default()
    };
    let variables = variables(s, &req.vary)?;
    crate::bounds::design_box(s, &variables)?;
    let limits = limits(s, &variables, req.unconstrained, &req.limits)?;
    let mut diagnostics = Vec::new();
    if s.desc.operating_point.is_some() {
        diagnostics.push(Diagnostic::Note(crate::session::ONE_OPERATING_POINT.into()));
    }
    let variant = if req.extra.pareto {
        Variant::Pareto
    } else if req.extra.robust_cases() {
        Variant::Robust
    } else {
        Variant::Optimum
    };
    if variant == Variant::Optimum && !req.unconstrained && limits.is_empty() {
        diagnostics.push(Diagnostic::Warning(format!(
            "no default sag or travel limit applies to the elements of `{}` (the defaults \
             name the thesis seat's elements); the optimum may be a seat that sags without \
             bound — give limits with --limit ELEMENT:static_m=M",
            s.desc.name
        )));
    }
    Ok(Prepared {
        opts,
        variables,
        limits,
        variant,
        diagnostics,
    })
}

/// How far a search is, for a front end's progress display.
#[derive(Clone, Copy, Debug)]
pub enum Progress {
    /// A generation of the single-occupant search (`best` in W).
    Generation { done: usize, of: usize, best: f64 },
    /// A finished ε-constraint run of the front.
    ParetoRun { done: usize, of: usize },
    /// A generation of the robust search (`best`: the combined objective, W).
    Robust { done: usize, of: usize, best: f64 },
}

/// What `seatdyn optimize --json` prints, by variant.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum Outcome {
    Optimum(Box<optimum::Optimum>),
    Pareto(pareto::Front),
    Robust(robust::Robust),
}

/// Run the search `prepared` describes.
pub fn run(
    s: &Session,
    req: &Request,
    prepared: &Prepared,
    progress: &mut dyn FnMut(Progress),
) -> Result<Outcome> {
    Ok(match prepared.variant {
        Variant::Optimum => Outcome::Optimum(Box::new(optimum::run(s, req, prepared, progress)?)),
        Variant::Pareto => Outcome::Pareto(pareto::run(s, req, prepared, progress)?),
        Variant::Robust => Outcome::Robust(robust::run(s, req, prepared, progress)?),
    })
}

/// A limit as the JSON shows it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LimitOut {
    pub element: String,
    /// `static` or `travel`.
    pub kind: &'static str,
    pub max_m: f64,
}

/// The limits as the results list them.
pub fn limits_out(limits: &[Limit]) -> Vec<LimitOut> {
    limits
        .iter()
        .map(|l| LimitOut {
            element: l.element.clone(),
            kind: match l.kind {
                LimitKind::Static => "static",
                LimitKind::Travel => "travel",
            },
            max_m: l.max_m,
        })
        .collect()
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

/// Values by the names of the varying elements (sag and travel per element).
pub(crate) fn by_element(names: &[&str], v: &[f64]) -> crate::Named<f64> {
    names
        .iter()
        .map(|n| n.to_string())
        .zip(v.iter().copied())
        .collect()
}

/// Values by design variable.
pub(crate) fn by_variable(vars: &[Variable], v: &[f64]) -> crate::Named<f64> {
    vars.iter()
        .map(|v| v.param.clone())
        .zip(v.iter().copied())
        .collect()
}

/// The tone grid every `optimize` variant sums over: 1, 2, …, 20 Hz (thesis ch. 5).
pub use seatdyn::power::thesis_grid;

#[cfg(test)]
mod tests {
    use super::{Extra, Request};

    /// Options that only mean something with another are refused without it, by name (so
    /// Python can rename them), before any model is loaded.
    #[test]
    fn a_request_is_refused_by_the_option_at_fault() {
        let with = |extra: Extra, unconstrained: bool| Request {
            extra,
            unconstrained,
            ..Default::default()
        };
        let robust = |s: &str| Extra {
            robust: s.into(),
            ..Default::default()
        };
        let cases = [
            (with(robust("best"), false), "--robust"),
            (with(robust("mean"), false), "--robust"),
            (
                with(
                    Extra {
                        weights: Some("1".into()),
                        ..Default::default()
                    },
                    false,
                ),
                "--weights",
            ),
            (
                with(
                    Extra {
                        pareto_levels: Some(2),
                        ..Default::default()
                    },
                    false,
                ),
                "--pareto-levels",
            ),
            (
                with(
                    Extra {
                        pareto: true,
                        ..Default::default()
                    },
                    true,
                ),
                "--pareto",
            ),
            (
                with(
                    Extra {
                        pareto: true,
                        occupants: Some("p5".into()),
                        ..Default::default()
                    },
                    false,
                ),
                "--pareto",
            ),
        ];
        for (req, option) in cases {
            let e = req.check().unwrap_err();
            assert_eq!(e.option_name(), Some(option), "{e}");
        }
        assert!(Request::default().check().is_ok());
    }
}
