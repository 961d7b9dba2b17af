//! The non-dominated set of absorbed power against static sag and dynamic travel.
//!
//! A seat engineer trades comfort against how far the seat sinks under the occupant and
//! how much suspension stroke it uses. Each point of the front is the optimum of the
//! constrained problem with the static limits scaled by `a` and the travel limits by `b`,
//! `(a, b) = (u_s i/L, u_t j/L)`, `i, j = 1..L`, where `u_s, u_t` are the sag and travel
//! use of the optimum within the full limits (the ε-constraint method, Haimes et al. 1971;
//! a limit tightened above its use would not bind); the optima that no other optimum beats in all three of power, sag use and travel
//! use form the front. "Use" is the largest deflection over its limit among the elements
//! that have a limit of that kind (metres, over every varying element, when none has one).

use crate::design::{optimize, Limit, LimitKind, SeatProblem, Variable};
use crate::power::{Evaluation, PowerOptions};
use seatdyn_core::ModelDescription;
use seatdyn_design::optimize::{Settings, FEASIBLE};

/// One design on the front.
#[derive(Clone, Debug, PartialEq)]
pub struct FrontPoint {
    pub values: Vec<f64>,
    /// Objective, sag and travel per varying element.
    pub evaluation: Evaluation,
    /// Largest static deflection over its limit (see the module's definition).
    pub sag_use: f64,
    /// Largest peak travel over its limit.
    pub travel_use: f64,
    /// The factors `(a, b)` on the static and travel limits of the run that found it.
    pub limit_scale: [f64; 2],
}

pub use seatdyn_design::pareto::non_dominated;

/// Sag and travel use of an evaluation under `limits` (the module's definition).
pub fn uses(problem: &SeatProblem, limits: &[Limit], e: &Evaluation) -> (f64, f64) {
    let names = problem.evaluator.varying_elements();
    let one = |kind: LimitKind, of: &[f64]| {
        let mine: Vec<&Limit> = limits.iter().filter(|l| l.kind == kind).collect();
        if mine.is_empty() {
            return of.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        }
        mine.iter()
            .filter_map(|l| {
                let k = names.iter().position(|n| *n == l.element)?;
                Some(of[k].abs() / l.max_m)
            })
            .fold(0.0f64, f64::max)
    };
    (
        one(LimitKind::Static, &e.static_deflection),
        one(LimitKind::Travel, &e.peak_travel),
    )
}

/// The problem a front is computed for.
pub struct FrontProblem<'a> {
    pub desc: &'a ModelDescription,
    pub base: &'a [f64],
    pub variables: &'a [Variable],
    pub freq_hz: &'a [f64],
    pub opts: &'a PowerOptions,
    pub limits: &'a [Limit],
}

/// The Pareto front over `levels × levels` ε-constraint runs (fewer when the problem has
/// limits of one kind only), sorted by increasing power. `progress(run, runs)` is called
/// after each run.
pub fn front(
    p: &FrontProblem,
    levels: usize,
    settings: &Settings,
    progress: &mut dyn FnMut(usize, usize),
) -> crate::error::Result<Vec<FrontPoint>> {
    if levels == 0 {
        return Err("at least one level per limit kind".into());
    }
    let has = |k: LimitKind| p.limits.iter().any(|l| l.kind == k);
    let steps = |k: LimitKind| if has(k) { levels } else { 1 };
    let (ns, nt) = (steps(LimitKind::Static), steps(LimitKind::Travel));
    let reference = SeatProblem::new(
        p.desc,
        p.base,
        p.variables.to_vec(),
        p.freq_hz,
        p.opts,
        p.limits.to_vec(),
    )?;
    let run = |scale: [f64; 2]| -> crate::error::Result<Option<FrontPoint>> {
        let scaled: Vec<Limit> = p
            .limits
            .iter()
            .map(|l| Limit {
                max_m: l.max_m
                    * match l.kind {
                        LimitKind::Static => scale[0],
                        LimitKind::Travel => scale[1],
                    },
                ..l.clone()
            })
            .collect();
        let mut problem = SeatProblem::new(
            p.desc,
            p.base,
            p.variables.to_vec(),
            p.freq_hz,
            p.opts,
            scaled,
        )?;
        problem.fast = true;
        let d = optimize(&problem, settings, &mut |_, _, _| {});
        if d.violation > FEASIBLE || !d.evaluation.power.is_finite() {
            return Ok(None);
        }
        let (sag_use, travel_use) = uses(&reference, p.limits, &d.evaluation);
        Ok(Some(FrontPoint {
            values: d.values,
            evaluation: d.evaluation,
            sag_use,
            travel_use,
            limit_scale: scale,
        }))
    };
    let runs = ns * nt;
    // The optimum within the full limits sets how much of each limit is worth tightening:
    // a limit it does not reach would not bind at any level above its use.
    let Some(full) = run([1.0, 1.0])? else {
        return Err("no design meets the limits".into());
    };
    progress(1, runs);
    let top = [
        if has(LimitKind::Static) {
            full.sag_use.min(1.0)
        } else {
            1.0
        },
        if has(LimitKind::Travel) {
            full.travel_use.min(1.0)
        } else {
            1.0
        },
    ];
    let mut candidates = vec![full];
    let mut done = 1;
    for i in 1..=ns {
        for j in 1..=nt {
            if i == ns && j == nt {
                continue;
            }
            let scale = [top[0] * i as f64 / ns as f64, top[1] * j as f64 / nt as f64];
            if let Some(pt) = run(scale)? {
                candidates.push(pt);
            }
            done += 1;
            progress(done, runs);
        }
    }
    let objs: Vec<[f64; 3]> = candidates
        .iter()
        .map(|c| [c.evaluation.power, c.sag_use, c.travel_use])
        .collect();
    let keep = non_dominated(&objs);
    let mut out: Vec<FrontPoint> = keep.into_iter().map(|i| candidates[i].clone()).collect();
    out.sort_by(|a, b| a.evaluation.power.total_cmp(&b.evaluation.power));
    Ok(out)
}
