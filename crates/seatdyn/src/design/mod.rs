//! Seat design optimisation (thesis chapter 5) with realistic limits.
//!
//! Minimises the total weighted absorbed power over the seat parameters within bounds, in
//! log coordinates (the bounds span decades), subject to limits on the static sag under the
//! occupant's and seat's weight and on the peak travel under the excitation. Unconstrained,
//! the optimum drives stiffnesses to their lower bounds — a seat that sags metres; the
//! limits are the default.
//!
//! # Example
//!
//! The literature occupant of Boileau & Rakheja on the suspended seat, optimised over the
//! design variables its spec declares, within the seat parts' limits:
//!
//! ```
//! use seatdyn::design::{declared_variables, default_limits, optimize, SeatProblem};
//! use seatdyn::optimize::Settings;
//! use seatdyn::power::{thesis_grid, Amplitude, PowerOptions};
//!
//! let d = seatdyn_models::boileau_rakheja4_suspension::description();
//! let vars = declared_variables(&d);
//! let opts = PowerOptions { amplitude: Amplitude::Acceleration(1.0), weighted: true,
//!                           ..Default::default() };
//! let limits = default_limits(&d, &vars);
//! let problem = SeatProblem::new(&d, &d.defaults(), vars, &thesis_grid(), &opts, limits).unwrap();
//! let best = optimize(&problem, &Settings { max_generations: 40, ..Default::default() },
//!                     &mut |_, _, _| {});
//! let baseline = seatdyn::power::absorbed_power(&d, &d.defaults(), &thesis_grid(), &opts);
//! assert!(best.evaluation.power < baseline.total());
//! ```

pub mod robust;
pub mod sweep;

use crate::error::Error;
use crate::power::{Evaluation, PowerEvaluator, PowerOptions};
use seatdyn_core::{ModelDescription, PartRole};
use seatdyn_design::optimize::{minimize, Outcome, Problem, Settings};

/// Which deflection a limit bounds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LimitKind {
    /// Static deflection under gravity on every mass.
    Static,
    /// Peak displacement amplitude under the excitation over the frequency grid.
    Travel,
}

/// `|deflection of element| ≤ max_m`.
#[derive(Clone, Debug, PartialEq)]
pub struct Limit {
    pub element: String,
    pub kind: LimitKind,
    pub max_m: f64,
}

/// The limits the model's seat parts declare (`limits:` in their spec files; the shipped
/// seats' values are explained in docs/optimisation.md). Only limits on elements whose
/// stiffness or damping is one of `variables` apply: a limit on an element the design does
/// not change would be a fixed fact, not a constraint.
pub fn default_limits(desc: &ModelDescription, variables: &[Variable]) -> Vec<Limit> {
    let varies = |element: &str| {
        desc.element_index(element).is_some_and(|i| {
            let el = &desc.elements[i];
            [el.stiffness(), el.damping()]
                .iter()
                .flatten()
                .any(|p| variables.iter().any(|v| v.param == desc.params[*p].name))
        })
    };
    let mut out = Vec::new();
    for l in desc.limits.iter().filter(|l| varies(&l.element)) {
        for (kind, max) in [
            (LimitKind::Static, l.static_m),
            (LimitKind::Travel, l.travel_m),
        ] {
            if let Some(max_m) = max {
                out.push(Limit {
                    element: l.element.clone(),
                    kind,
                    max_m,
                });
            }
        }
    }
    out
}

/// A design variable: parameter name and bounds (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub param: String,
    pub lower: f64,
    pub upper: f64,
}

/// The model's parameters `base` with the design variables set to `values` (in `variables`
/// order): the full vector `seatdyn power --param …` evaluates.
///
/// # Panics
/// If a variable names no parameter of `desc` (variables are validated when read).
pub fn with_design(
    desc: &ModelDescription,
    base: &[f64],
    variables: &[Variable],
    values: &[f64],
) -> Vec<f64> {
    let mut p = base.to_vec();
    for (v, x) in variables.iter().zip(values) {
        p[desc.param_index(&v.param).expect("validated variable")] = *x;
    }
    p
}

/// The design variables the spec declares (`design:` in the model or its parts), in
/// declaration order; empty when it declares none.
pub fn declared_variables(desc: &ModelDescription) -> Vec<Variable> {
    desc.design
        .iter()
        .map(|b| Variable {
            param: b.param.clone(),
            lower: b.lower,
            upper: b.upper,
        })
        .collect()
}

/// The seat designer's knobs: indices of every stiffness and damping parameter of the parts
/// whose role is `seat`.
pub fn seat_parameters(desc: &ModelDescription) -> Vec<usize> {
    (0..desc.params.len())
        .filter(|&i| {
            let p = &desc.params[i];
            p.part_role == PartRole::Seat && (p.role.is_stiffness() || p.role.is_damping())
        })
        .collect()
}

/// The optimisation problem for one model and excitation.
pub struct SeatProblem {
    pub evaluator: PowerEvaluator,
    pub variables: Vec<Variable>,
    /// `(index into the evaluator's varying elements, kind, max)`.
    limits: Vec<(usize, LimitKind, f64)>,
    pub limit_list: Vec<Limit>,
    /// Assess designs with the evaluator's fixed-size kernel
    /// ([`PowerEvaluator::evaluate_fast`]); off by default, so the thesis optimisation keeps
    /// its bit-for-bit results.
    pub fast: bool,
}

impl SeatProblem {
    pub fn new(
        desc: &ModelDescription,
        base: &[f64],
        variables: Vec<Variable>,
        freq_hz: &[f64],
        opts: &PowerOptions,
        limits: Vec<Limit>,
    ) -> Result<Self, Error> {
        let mut idx = Vec::new();
        for v in &variables {
            let i = desc.param_index(&v.param).ok_or_else(|| {
                Error::Invalid(format!(
                    "model `{}` has no parameter `{}`",
                    desc.name, v.param
                ))
            })?;
            let r = desc.params[i].role;
            if !(r.is_stiffness() || r.is_damping()) {
                return Err(Error::Invalid(format!(
                    "`{}` is a {}; only stiffness and damping are design variables",
                    v.param,
                    r.describe()
                )));
            }
            if !(v.lower > 0.0 && v.upper > v.lower && v.upper.is_finite()) {
                return Err(Error::Invalid(format!(
                    "`{}`: bounds must satisfy 0 < lower < upper",
                    v.param
                )));
            }
            idx.push(i);
        }
        let evaluator = PowerEvaluator::new(desc, base, &idx, freq_hz, opts);
        let names = evaluator.varying_elements();
        let mut lim = Vec::new();
        for l in &limits {
            let k = names.iter().position(|n| *n == l.element).ok_or_else(|| {
                Error::Invalid(format!(
                    "limit on `{}`: not an element whose parameters are design variables ({})",
                    l.element,
                    names.join(", ")
                ))
            })?;
            if !(l.max_m > 0.0) {
                return Err(Error::Invalid(format!(
                    "limit on `{}` must be positive",
                    l.element
                )));
            }
            lim.push((k, l.kind, l.max_m));
        }
        Ok(SeatProblem {
            evaluator,
            variables,
            limits: lim,
            limit_list: limits,
            fast: false,
        })
    }

    /// Physical values from search coordinates (log10).
    pub fn values(&self, y: &[f64]) -> Vec<f64> {
        y.iter().map(|v| 10f64.powf(*v)).collect()
    }

    pub fn search_point(&self, x: &[f64]) -> Vec<f64> {
        x.iter().map(|v| v.log10()).collect()
    }

    /// Sum of relative limit excesses `max(0, |δ|/max − 1)`.
    pub fn violation_of(&self, e: &Evaluation) -> f64 {
        self.limits
            .iter()
            .map(|&(k, kind, max)| {
                let v = match kind {
                    LimitKind::Static => e.static_deflection[k].abs(),
                    LimitKind::Travel => e.peak_travel[k],
                };
                (v / max - 1.0).max(0.0)
            })
            .sum()
    }

    /// Objective, violation and details of a design (physical values).
    pub fn assess(&self, x: &[f64]) -> (Evaluation, f64) {
        let e = if self.fast {
            self.evaluator.evaluate_fast(x)
        } else {
            self.evaluator.evaluate(x)
        };
        let v = self.violation_of(&e);
        (e, v)
    }
}

impl Problem for SeatProblem {
    fn dim(&self) -> usize {
        self.variables.len()
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (
            self.variables.iter().map(|v| v.lower.log10()).collect(),
            self.variables.iter().map(|v| v.upper.log10()).collect(),
        )
    }
    fn eval(&self, y: &[f64]) -> (f64, f64) {
        let x = self.values(y);
        if self.limits.is_empty() {
            return (self.evaluator.total(&x), 0.0);
        }
        let (e, v) = self.assess(&x);
        (e.power, v)
    }
    fn gradient(&self, y: &[f64]) -> Option<Vec<f64>> {
        let x = self.values(y);
        let (_, g) = self.evaluator.gradient(&x);
        // d/dy with x = 10^y: dx/dy = x ln 10.
        Some(
            g.iter()
                .zip(&x)
                .map(|(gi, xi)| gi * xi * std::f64::consts::LN_10)
                .collect(),
        )
    }
}

/// Result of one optimisation in physical terms.
#[derive(Clone, Debug)]
pub struct Design {
    pub values: Vec<f64>,
    pub evaluation: Evaluation,
    pub violation: f64,
    pub outcome: Outcome,
}

pub fn optimize(
    problem: &SeatProblem,
    settings: &Settings,
    progress: &mut dyn FnMut(usize, usize, f64),
) -> Design {
    let out = minimize(problem, settings, progress);
    let values = problem.values(&out.y);
    let (evaluation, violation) = problem.assess(&values);
    Design {
        values,
        evaluation,
        violation,
        outcome: out,
    }
}

/// Sensitivity of the objective to each variable: `∂P/∂ln x = x ∂P/∂x` (W per unit
/// relative change), ranked by magnitude.
pub fn sensitivity(problem: &SeatProblem, x: &[f64]) -> Vec<(String, f64)> {
    let (_, g) = problem.evaluator.gradient(x);
    let mut v: Vec<(String, f64)> = problem
        .variables
        .iter()
        .zip(g.iter().zip(x))
        .map(|(var, (gi, xi))| (var.param.clone(), gi * xi))
        .collect();
    v.sort_by(|a, b| b.1.abs().total_cmp(&a.1.abs()));
    v
}
