//! Robust seat design: one seat for several occupants and excitations.
//!
//! A seat is bought once and sat on by light and heavy drivers over different floors. The
//! robust problem minimises the worst case (or a weighted mean) of the weighted absorbed
//! power over the cases, and every case must meet the same sag and travel limits. Each
//! case is a [`SeatProblem`] of its own (occupant parameters and excitation); they share
//! the design variables and bounds.
//!
//! Occupant populations scale the model's occupant (every mass parameter of the parts
//! whose role is `occupant`) by a mass factor `s`, and its rotational inertias by
//! `s^(5/3)` (geometric similarity at constant density: lengths scale as `s^(1/3)`,
//! inertia as mass × length²). Stiffness and damping of the body are kept: no source
//! gives how they scale with body mass (documented in docs/optimisation.md).

use super::SeatProblem;
use seatdyn_core::{ModelDescription, ParamRole, PartRole};
use seatdyn_design::optimize::{Problem, FEASIBLE};

/// How the cases' powers combine into the objective.
#[derive(Clone, Debug, PartialEq)]
pub enum Combine {
    /// The largest power of the cases (minimax).
    Worst,
    /// `Σ w_i P_i / Σ w_i`.
    Mean(Vec<f64>),
}

impl Combine {
    /// The combined objective of the cases' powers.
    pub fn of(&self, powers: &[f64]) -> f64 {
        match self {
            Combine::Worst => powers.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            Combine::Mean(w) => {
                let sw: f64 = w.iter().sum();
                powers.iter().zip(w).map(|(p, w)| p * w).sum::<f64>() / sw
            }
        }
    }
}

/// Total mass (kg) of the occupant: the mass parameters of the `occupant` parts.
pub fn occupant_mass(desc: &ModelDescription, p: &[f64]) -> f64 {
    occupant_params(desc)
        .filter(|&i| desc.params[i].role == ParamRole::Mass)
        .map(|i| p[i])
        .sum()
}

fn occupant_params(desc: &ModelDescription) -> impl Iterator<Item = usize> + '_ {
    (0..desc.params.len()).filter(move |&i| {
        let q = &desc.params[i];
        q.part_role == PartRole::Occupant && matches!(q.role, ParamRole::Mass | ParamRole::Inertia)
    })
}

/// The parameters with the occupant scaled by mass factor `s` (masses × s, inertias ×
/// s^(5/3)); `(index, value)` of every changed parameter, in parameter order.
pub fn scaled_occupant(desc: &ModelDescription, p: &[f64], s: f64) -> Vec<(usize, f64)> {
    occupant_params(desc)
        .map(|i| {
            let f = if desc.params[i].role == ParamRole::Mass {
                s
            } else {
                s.powf(5.0 / 3.0)
            };
            (i, p[i] * f)
        })
        .collect()
}

/// The robust problem over `cases` (same variables and bounds in each).
pub struct RobustProblem {
    pub cases: Vec<SeatProblem>,
    pub combine: Combine,
}

impl RobustProblem {
    /// Each case's power and violation at physical values `x`.
    pub fn per_case(&self, x: &[f64]) -> Vec<(f64, f64)> {
        self.cases
            .iter()
            .map(|c| {
                let (e, v) = c.assess(x);
                (e.power, v)
            })
            .collect()
    }
}

impl Problem for RobustProblem {
    fn dim(&self) -> usize {
        self.cases[0].dim()
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        self.cases[0].bounds()
    }
    /// The combined power; the violation is the sum over the cases (each must hold).
    fn eval(&self, y: &[f64]) -> (f64, f64) {
        let r: Vec<(f64, f64)> = self.cases.iter().map(|c| c.eval(y)).collect();
        let powers: Vec<f64> = r.iter().map(|x| x.0).collect();
        (self.combine.of(&powers), r.iter().map(|x| x.1).sum())
    }
    /// Mean: the weighted gradients; worst: the gradient of the worst case (a
    /// subgradient of the max, enough for the polish, which only accepts descent).
    fn gradient(&self, y: &[f64]) -> Option<Vec<f64>> {
        match &self.combine {
            Combine::Mean(w) => {
                let sw: f64 = w.iter().sum();
                let mut g = vec![0.0; self.dim()];
                for (c, wi) in self.cases.iter().zip(w) {
                    for (gk, ck) in g.iter_mut().zip(c.gradient(y)?) {
                        *gk += wi / sw * ck;
                    }
                }
                Some(g)
            }
            Combine::Worst => {
                let worst = self
                    .cases
                    .iter()
                    .map(|c| c.eval(y).0)
                    .enumerate()
                    .max_by(|a, b| a.1.total_cmp(&b.1))?
                    .0;
                self.cases[worst].gradient(y)
            }
        }
    }
}

/// Whether every case of a design meets its limits.
pub fn all_feasible(per_case: &[(f64, f64)]) -> bool {
    per_case.iter().all(|c| c.1 <= FEASIBLE)
}
