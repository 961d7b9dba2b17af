//! Design-space sweeps: every design of a space-filling plan over the design variables,
//! evaluated in parallel and delivered in order, and the non-dominated (Pareto) set of
//! absorbed power against static sag and dynamic travel.
//!
//! A design's values come from its unit-cube point `t` by log-uniform mapping between the
//! variable's bounds, `x = lower · (upper/lower)^t` (the bounds span decades, as in the
//! optimiser's log coordinates). Results do not depend on the number of threads: each
//! design is a pure function of its index, and blocks are handed to the caller in index
//! order.
//!
//! # Example
//!
//! ```
//! use seatdyn::design::{declared_variables, SeatProblem};
//! use seatdyn::power::{thesis_grid, Amplitude, PowerOptions};
//! use seatdyn::sweep::{sampling::{Design, Plan}, sweep, Mode};
//!
//! let d = seatdyn_models::case3_21::description();
//! let opts = PowerOptions { amplitude: Amplitude::Acceleration(1.0), weighted: true,
//!                           ..Default::default() };
//! let vars = declared_variables(&d);
//! let problem = SeatProblem::new(&d, &d.defaults(), vars, &thesis_grid(), &opts, vec![]).unwrap();
//! let plan = Design::new(&Plan::Sobol { n: 256 }, problem.variables.len()).unwrap();
//! let s = sweep(&problem, &plan, Mode::Power, 0, &|_| (), &mut |_| {});
//! assert_eq!(s.evaluations, 256);
//! assert!(s.best.unwrap().power > 0.0);
//! ```

pub mod pareto;
pub use seatdyn_design::sampling;

use super::SeatProblem;
use sampling::Design;
use seatdyn_design::optimize::FEASIBLE;
use seatdyn_design::parallel::Workers;

/// What is computed per design.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// The objective alone (the fast path).
    Power,
    /// The objective, static deflection and peak travel of every varying element, and the
    /// violation of the problem's limits.
    Constrained,
}

/// One evaluated design.
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    pub index: usize,
    /// Physical values of the variables, in the problem's order.
    pub values: Vec<f64>,
    /// Objective (W).
    pub power: f64,
    /// Per varying element (empty in [`Mode::Power`]).
    pub static_deflection: Vec<f64>,
    pub peak_travel: Vec<f64>,
    /// Sum of relative limit excesses (0 in [`Mode::Power`]).
    pub violation: f64,
}

impl Record {
    pub fn feasible(&self) -> bool {
        self.violation <= FEASIBLE
    }
}

/// What a sweep found.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    pub evaluations: usize,
    /// Designs meeting every limit (all of them in [`Mode::Power`]).
    pub feasible: usize,
    /// Designs whose objective is not a finite number (ill-posed corners of the box).
    pub non_finite: usize,
    /// Lowest objective among the feasible designs (lowest index on ties); if none is
    /// feasible, the least-violating design.
    pub best: Option<Record>,
}

/// Physical values of a unit-cube point for the problem's variables (log-uniform).
pub fn values_of(problem: &SeatProblem, t: &[f64]) -> Vec<f64> {
    problem
        .variables
        .iter()
        .zip(t)
        .map(|(v, t)| {
            if *t <= 0.0 {
                v.lower
            } else if *t >= 1.0 {
                v.upper
            } else {
                v.lower * (v.upper / v.lower).powf(*t)
            }
        })
        .collect()
}

/// Evaluates design `i` of `plan`.
pub fn evaluate(problem: &SeatProblem, plan: &Design, i: usize, mode: Mode) -> Record {
    let mut t = vec![0.0; plan.dim()];
    plan.point(i, &mut t);
    let values = values_of(problem, &t);
    match mode {
        Mode::Power => Record {
            index: i,
            power: problem.evaluator.total(&values),
            values,
            static_deflection: Vec::new(),
            peak_travel: Vec::new(),
            violation: 0.0,
        },
        Mode::Constrained => {
            let (e, violation) = problem.assess(&values);
            Record {
                index: i,
                values,
                power: e.power,
                static_deflection: e.static_deflection,
                peak_travel: e.peak_travel,
                violation,
            }
        }
    }
}

/// Whether `a` is a better sweep result than `b` (feasible first, then objective, then
/// violation; ties to the lower index).
fn better(a: &Record, b: &Record) -> bool {
    let key = |r: &Record| {
        (
            !r.feasible(),
            if r.feasible() { r.power } else { r.violation },
        )
    };
    let (ka, kb) = (key(a), key(b));
    if !a.power.is_finite() {
        return false;
    }
    if !b.power.is_finite() {
        return true;
    }
    (ka.0, ka.1, a.index) < (kb.0, kb.1, b.index)
}

/// Designs per block handed out to a worker.
const BLOCK: usize = 2048;

/// Evaluates every design of `plan` on `threads` workers (0: all cores). Each block of
/// consecutive designs is turned into a `T` by `map` on its worker (e.g. formatted), and
/// the blocks reach `sink` on the calling thread in index order.
pub fn sweep<T: Send>(
    problem: &SeatProblem,
    plan: &Design,
    mode: Mode,
    threads: usize,
    map: &(dyn Fn(&[Record]) -> T + Sync),
    sink: &mut dyn FnMut(T),
) -> Summary {
    let n = plan.len();
    let mut summary = Summary {
        evaluations: n,
        feasible: 0,
        non_finite: 0,
        best: None,
    };
    let block = |b: usize| {
        let records: Vec<Record> = (b * BLOCK..((b + 1) * BLOCK).min(n))
            .map(|i| evaluate(problem, plan, i, mode))
            .collect();
        (map(&records), summarise(&records))
    };
    Workers::new(threads).for_each_ordered(n.div_ceil(BLOCK), block, &mut |(t, part)| {
        merge(&mut summary, part);
        sink(t);
    });
    summary
}

fn summarise(records: &[Record]) -> Summary {
    let mut s = Summary {
        evaluations: records.len(),
        feasible: 0,
        non_finite: 0,
        best: None,
    };
    for r in records {
        if !r.power.is_finite() {
            s.non_finite += 1;
            continue;
        }
        if r.feasible() {
            s.feasible += 1;
        }
        if s.best.as_ref().is_none_or(|b| better(r, b)) {
            s.best = Some(r.clone());
        }
    }
    s
}

fn merge(into: &mut Summary, part: Summary) {
    into.feasible += part.feasible;
    into.non_finite += part.non_finite;
    if let Some(r) = part.best {
        if into.best.as_ref().is_none_or(|b| better(&r, b)) {
            into.best = Some(r);
        }
    }
}
