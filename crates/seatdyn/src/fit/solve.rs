//! Fitting a model's parameters to target curves: a global start by the seeded
//! differential evolution of [`crate::optimize`], then Levenberg–Marquardt on the exact
//! Jacobian of [`super::response`], in log coordinates (parameters stay positive and their
//! bounds span decades).
//!
//! The residual of target `t` at frequency `j` is `√w_t (H_model − H_target) / σ_tj`
//! (real and imaginary parts, or the magnitudes when the target has no phase), with `σ_tj`
//! the target's standard deviation when it gives one, else `rms|H_t| · √N_t`, so that a
//! target without deviations adds `w_t · nrmse_t²`. Statistics are those of nonlinear least
//! squares (Bates & Watts 1988): `s² = Σ r² / (m − n)`, covariance of the log-parameters
//! `s² (JᵀJ)⁻¹`, 95 % intervals `exp(θ ± t₀.₉₇₅,ₘ₋ₙ σ)` — multiplicative, as for any
//! positive parameter — and correlations from the same matrix. A parameter is flagged as
//! not determined by the data when `JᵀJ` is singular along it, or when its interval spans
//! more than a factor e (σ > 0.5 in log): the data leave it free (or nearly so) and its
//! value is the start's, or any other.

use super::measures::{measures, Comparison};
use super::response::Probe;
use super::stats::{estimate, Covariance};
pub use super::stats::{t975, Estimate};
use super::Target;
use crate::design::Variable;
use crate::error::{Error, Result};
use crate::optimize::{minimize, Problem, Settings as DeSettings};
use nalgebra::{DMatrix, DVector};
use seatdyn_core::{ModelDescription, PartRole};

/// How the search runs.
#[derive(Clone, Debug, PartialEq)]
pub struct Settings {
    pub seed: u64,
    /// DE population (0: 5 × the number of parameters, at least 20).
    pub population: usize,
    /// DE generations; 0 skips the global start (Levenberg–Marquardt from the model's
    /// values alone).
    pub generations: usize,
    /// Frequencies per target the DE ranks candidates on (evenly picked; the polish uses
    /// them all).
    pub de_frequencies: usize,
    /// Worker threads for DE (0: all cores).
    pub threads: usize,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            seed: 1,
            population: 0,
            generations: 40,
            de_frequencies: 40,
            threads: 0,
        }
    }
}

/// One target of a fit and its weight.
#[derive(Clone, Debug)]
pub struct Weighted {
    pub target: Target,
    pub weight: f64,
}

/// The fit's result.
#[derive(Clone, Debug)]
pub struct Fit {
    pub estimates: Vec<Estimate>,
    pub correlation: Vec<Vec<f64>>,
    /// Minimised weighted sum of squared residuals.
    pub residual: f64,
    /// Sum of squared residuals at the model's own parameters (before).
    pub residual_before: f64,
    /// Each target at the fitted parameters.
    pub targets: Vec<Comparison>,
    /// Model curve evaluations on a target grid (DE's on its subset included; a
    /// Jacobian counts as one).
    pub evaluations: usize,
    pub jacobians: usize,
    /// Residuals and degrees of freedom `m − n`.
    pub residuals: usize,
    pub dof: usize,
    /// The model's parameter vector with the fitted values.
    pub params: Vec<f64>,
    /// Plain-language warnings: undetermined parameters, values at a bound.
    pub warnings: Vec<String>,
}

/// The default parameters to fit: every stiffness and damping of the occupant with a
/// positive value, within a decade either side of it.
pub fn default_variables(desc: &ModelDescription, p: &[f64]) -> Vec<Variable> {
    desc.params
        .iter()
        .enumerate()
        .filter(|(i, q)| {
            q.part_role == PartRole::Occupant
                && (q.role.is_stiffness() || q.role.is_damping())
                && p[*i] > 0.0
        })
        .map(|(i, q)| Variable {
            param: q.name.clone(),
            lower: p[i] / 10.0,
            upper: p[i] * 10.0,
        })
        .collect()
}

/// One target prepared for the residual: its probe, point scales and DE subset.
struct Term {
    probe: Probe,
    target: Target,
    /// `√w / σ_j` per point.
    scale: Vec<f64>,
    subset: Vec<usize>,
    sub_freq: Vec<f64>,
}

/// The least-squares problem in log coordinates.
pub(super) struct Residual {
    terms: Vec<Term>,
    base: Vec<f64>,
    vary: Vec<usize>,
    lo: Vec<f64>,
    hi: Vec<f64>,
}

impl Residual {
    fn new(
        desc: &ModelDescription,
        base: &[f64],
        targets: &[Weighted],
        vars: &[Variable],
        de_n: usize,
    ) -> Result<Self> {
        let vary = check_variables(desc, vars)?;
        let mut terms = Vec::new();
        for w in targets {
            if !(w.weight > 0.0 && w.weight.is_finite()) {
                return Err(Error::Invalid(format!(
                    "target `{}`: the weight must be positive and finite, got {}",
                    w.target.name, w.weight
                )));
            }
            let t = &w.target;
            let n = t.freq_hz.len();
            t.check()?;
            let rms = (t.value.iter().map(|z| z.norm_sqr()).sum::<f64>() / n as f64).sqrt();
            let scale = (0..n)
                .map(|j| match &t.sd {
                    Some(sd) => w.weight.sqrt() / sd[j],
                    None => w.weight.sqrt() / (rms.max(f64::MIN_POSITIVE) * (n as f64).sqrt()),
                })
                .collect();
            let k = de_n.max(2).min(n);
            let subset: Vec<usize> = (0..k).map(|i| i * (n - 1) / (k - 1).max(1)).collect();
            terms.push(Term {
                probe: Probe::new(desc, t.quantity)?,
                sub_freq: subset.iter().map(|&j| t.freq_hz[j]).collect(),
                subset,
                scale,
                target: t.clone(),
            });
        }
        if terms.is_empty() {
            return Err(Error::Invalid("fit: give at least one target".into()));
        }
        Ok(Residual {
            lo: vars.iter().map(|v| v.lower.ln()).collect(),
            hi: vars.iter().map(|v| v.upper.ln()).collect(),
            terms,
            base: base.to_vec(),
            vary,
        })
    }

    fn params(&self, theta: &[f64]) -> Vec<f64> {
        let mut p = self.base.clone();
        for (k, &i) in self.vary.iter().enumerate() {
            p[i] = theta[k].exp();
        }
        p
    }

    /// Residuals on every point (or the DE subset) at `theta`.
    fn residuals(&self, theta: &[f64], subset: bool) -> Result<Vec<f64>> {
        let p = self.params(theta);
        let mut r = Vec::new();
        for t in &self.terms {
            let (freq, idx): (&[f64], Vec<usize>) = if subset {
                (&t.sub_freq, t.subset.clone())
            } else {
                (&t.target.freq_hz, (0..t.target.freq_hz.len()).collect())
            };
            let h = t.probe.response(&p, freq)?;
            for (m, &j) in h.iter().zip(&idx) {
                push_residual(&mut r, t, j, *m);
            }
        }
        Ok(r)
    }

    /// Residuals and their Jacobian with respect to the log-parameters.
    fn jacobian(&self, theta: &[f64]) -> Result<(Vec<f64>, DMatrix<f64>)> {
        let p = self.params(theta);
        let d = self.vary.len();
        let mut r = Vec::new();
        let mut rows: Vec<Vec<f64>> = Vec::new();
        for t in &self.terms {
            let s = t.probe.sensitive(&p, &t.target.freq_hz, &self.vary)?;
            for (j, (h, dh)) in s.value.iter().zip(&s.jac).enumerate() {
                push_residual(&mut r, t, j, *h);
                let dtheta: Vec<_> = dh.iter().zip(&self.vary).map(|(g, &i)| g * p[i]).collect();
                if t.target.has_phase {
                    rows.push(dtheta.iter().map(|g| g.re * t.scale[j]).collect());
                    rows.push(dtheta.iter().map(|g| g.im * t.scale[j]).collect());
                } else {
                    let m = h.norm().max(f64::MIN_POSITIVE);
                    rows.push(
                        dtheta
                            .iter()
                            .map(|g| (h.conj() * g).re / m * t.scale[j])
                            .collect(),
                    );
                }
            }
        }
        let jac = DMatrix::from_fn(rows.len(), d, |i, k| rows[i][k]);
        Ok((r, jac))
    }
}

fn push_residual(r: &mut Vec<f64>, t: &Term, j: usize, m: crate::C64) {
    let v = t.target.value[j];
    if t.target.has_phase {
        let e = (m - v) * t.scale[j];
        r.push(e.re);
        r.push(e.im);
    } else {
        r.push((m.norm() - v.norm()) * t.scale[j]);
    }
}

fn sumsq(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// Indices of the variables, refused with the reason when a name, a bound or a duplicate
/// is wrong.
fn check_variables(desc: &ModelDescription, vars: &[Variable]) -> Result<Vec<usize>> {
    if vars.is_empty() {
        return Err(Error::Invalid("fit: no parameter to vary".into()));
    }
    let mut idx = Vec::new();
    for v in vars {
        let i = desc.param_index(&v.param).ok_or_else(|| {
            Error::Invalid(format!(
                "--vary: model `{}` has no parameter `{}`",
                desc.name, v.param
            ))
        })?;
        if idx.contains(&i) {
            return Err(Error::Invalid(format!(
                "--vary: `{}` is given twice",
                v.param
            )));
        }
        if !(v.lower > 0.0 && v.upper > v.lower && v.upper.is_finite()) {
            return Err(Error::Invalid(format!(
                "--vary {}: bounds must satisfy 0 < LO < HI < infinity, got {}:{}",
                v.param, v.lower, v.upper
            )));
        }
        idx.push(i);
    }
    Ok(idx)
}

impl Problem for Residual {
    fn dim(&self) -> usize {
        self.vary.len()
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (self.lo.clone(), self.hi.clone())
    }
    fn eval(&self, y: &[f64]) -> (f64, f64) {
        (
            self.residuals(y, true).map_or(f64::INFINITY, |r| sumsq(&r)),
            0.0,
        )
    }
    fn gradient(&self, _y: &[f64]) -> Option<Vec<f64>> {
        None
    }
}

/// Counters of a run.
#[derive(Default)]
struct Count {
    evaluations: usize,
    jacobians: usize,
}

/// The damped Gauss–Newton step `(A + μ diag A) δ = −g` over the parameters not held at a
/// bound: a parameter at a bound whose step would leave the box is held there and the
/// step recomputed without it (an active set), so the others move as if it were fixed.
fn damped_step(
    a: &DMatrix<f64>,
    g: &DVector<f64>,
    mu: f64,
    dmax: f64,
    theta: &[f64],
    lo: &[f64],
    hi: &[f64],
) -> Option<DVector<f64>> {
    let d = theta.len();
    let mut fixed: Vec<bool> = (0..d)
        .map(|k| (theta[k] <= lo[k] && g[k] > 0.0) || (theta[k] >= hi[k] && g[k] < 0.0))
        .collect();
    for _ in 0..=d {
        let mut lhs = a.clone();
        let mut rhs = -g;
        for k in 0..d {
            lhs[(k, k)] += mu * a[(k, k)].max(1e-12 * dmax);
        }
        for k in (0..d).filter(|&k| fixed[k]) {
            lhs.row_mut(k).fill(0.0);
            lhs.column_mut(k).fill(0.0);
            lhs[(k, k)] = 1.0;
            rhs[k] = 0.0;
        }
        let step = lhs.cholesky()?.solve(&rhs);
        let leaving: Vec<usize> = (0..d)
            .filter(|&k| {
                !fixed[k]
                    && ((theta[k] <= lo[k] && step[k] < 0.0)
                        || (theta[k] >= hi[k] && step[k] > 0.0))
            })
            .collect();
        if leaving.is_empty() {
            return Some(step);
        }
        for k in leaving {
            fixed[k] = true;
        }
    }
    None
}

/// Levenberg–Marquardt (Marquardt's diagonal scaling, Nielsen's damping update) inside
/// the box, from `theta`. Returns the point and its sum of squares.
fn levenberg_marquardt(
    res: &Residual,
    theta0: &[f64],
    count: &mut Count,
) -> Result<(Vec<f64>, f64)> {
    let d = theta0.len();
    let mut theta = theta0.to_vec();
    let (mut r, mut jac) = res.jacobian(&theta)?;
    count.jacobians += 1;
    count.evaluations += 1;
    let mut cost = sumsq(&r);
    let mut mu = -1.0;
    let mut nu = 2.0;
    for _ in 0..100 {
        let a = jac.transpose() * &jac;
        let g = jac.transpose() * DVector::from_column_slice(&r);
        let dmax = (0..d).map(|k| a[(k, k)]).fold(0.0, f64::max);
        if !(dmax > 0.0) || g.amax() <= 1e-15 * cost.max(1e-300).sqrt() * dmax.sqrt() {
            break;
        }
        if mu < 0.0 {
            mu = 1e-3;
        }
        let mut accepted = false;
        while mu < 1e16 {
            let Some(step) = damped_step(&a, &g, mu, dmax, &theta, &res.lo, &res.hi) else {
                mu *= nu;
                nu *= 2.0;
                continue;
            };
            let cand: Vec<f64> = (0..d)
                .map(|k| (theta[k] + step[k]).clamp(res.lo[k], res.hi[k]))
                .collect();
            let rc = res.residuals(&cand, false);
            count.evaluations += 1;
            let cc = rc.as_ref().map_or(f64::INFINITY, |x| sumsq(x));
            if cc < cost {
                let taken = DVector::from_fn(d, |k, _| cand[k] - theta[k]);
                let pred = -(taken.dot(&g) * 2.0 + (taken.transpose() * &a * &taken)[(0, 0)]);
                let rho = if pred > 0.0 { (cost - cc) / pred } else { 0.0 };
                mu *= (1.0 - (2.0 * rho - 1.0).powi(3)).max(1.0 / 3.0);
                nu = 2.0;
                let rel = (cost - cc) / cost.max(1e-300);
                let moved = taken.amax();
                theta = cand;
                cost = cc;
                let (r2, j2) = res.jacobian(&theta)?;
                count.jacobians += 1;
                count.evaluations += 1;
                r = r2;
                jac = j2;
                accepted = rel > 1e-10 && moved > 1e-12;
                break;
            }
            mu *= nu;
            nu *= 2.0;
        }
        if !accepted {
            break;
        }
    }
    Ok((theta, cost))
}

/// Fit `vars` of the model (other parameters at `base`) to the weighted targets.
pub fn fit(
    desc: &ModelDescription,
    base: &[f64],
    targets: &[Weighted],
    vars: &[Variable],
    s: &Settings,
) -> Result<Fit> {
    let res = Residual::new(desc, base, targets, vars, s.de_frequencies)?;
    let d = vars.len();
    let nominal: Vec<f64> = res
        .vary
        .iter()
        .enumerate()
        .map(|(k, &i)| {
            base[i]
                .max(f64::MIN_POSITIVE)
                .ln()
                .clamp(res.lo[k], res.hi[k])
        })
        .collect();
    let mut count = Count::default();
    let before = sumsq(&res.residuals(&nominal, false)?);
    count.evaluations += 1;
    let mut starts = vec![nominal];
    if s.generations > 0 {
        let de = DeSettings {
            population: if s.population > 0 {
                s.population
            } else {
                (5 * d).max(20)
            },
            max_generations: s.generations,
            seed: s.seed,
            threads: s.threads,
            polish: false,
            ..DeSettings::default()
        };
        let out = minimize(&res, &de, &mut |_, _, _| {});
        count.evaluations += out.evaluations;
        starts.push(out.y);
    }
    let mut best: Option<(Vec<f64>, f64)> = None;
    for st in &starts {
        let (th, c) = levenberg_marquardt(&res, st, &mut count)?;
        if best.as_ref().is_none_or(|b| c < b.1) {
            best = Some((th, c));
        }
    }
    let (theta, cost) = best.expect("at least the nominal start");
    statistics(&res, vars, &theta, cost, before, count)
}

/// Pairs of determined parameters correlated beyond ±0.95: the data fix a combination of
/// the two better than either.
fn correlated(est: &[Estimate], rho: &[Vec<f64>]) -> Vec<String> {
    let mut out = Vec::new();
    for i in 0..est.len() {
        for j in i + 1..est.len() {
            if est[i].determined && est[j].determined && rho[i][j].abs() > 0.95 {
                out.push(format!(
                    "`{}` and `{}` are correlated at {:.3}: the data fix a combination of the \
                     two better than either",
                    est[i].name, est[j].name, rho[i][j]
                ));
            }
        }
    }
    out
}

/// Intervals, correlations and warnings at the optimum.
fn statistics(
    res: &Residual,
    vars: &[Variable],
    theta: &[f64],
    cost: f64,
    before: f64,
    mut count: Count,
) -> Result<Fit> {
    let d = theta.len();
    let (r, jac) = res.jacobian(theta)?;
    count.jacobians += 1;
    count.evaluations += 1;
    let m = r.len();
    if m <= d {
        return Err(Error::Invalid(format!(
            "fit: {m} residuals for {d} parameters; the targets need more frequencies than \
             there are parameters"
        )));
    }
    let dof = m - d;
    let cov = Covariance::new(&jac, cost / dof as f64);
    let t = t975(dof);
    let p = res.params(theta);
    let mut estimates = Vec::new();
    let mut warnings = Vec::new();
    for (k, v) in vars.iter().enumerate() {
        let at_bound = (theta[k] - res.lo[k]).abs() < 1e-9 || (res.hi[k] - theta[k]).abs() < 1e-9;
        let (e, w) = estimate(v, p[res.vary[k]], &cov, k, t, at_bound);
        estimates.push(e);
        warnings.extend(w);
    }
    let correlation = cov.correlation();
    warnings.extend(correlated(&estimates, &correlation));
    let targets = res
        .terms
        .iter()
        .map(|t| {
            Ok(measures(
                &t.target,
                &t.probe.response(&p, &t.target.freq_hz)?,
            ))
        })
        .collect::<Result<Vec<_>>>()?;
    count.evaluations += res.terms.len();
    Ok(Fit {
        estimates,
        correlation,
        residual: cost,
        residual_before: before,
        targets,
        evaluations: count.evaluations,
        jacobians: count.jacobians,
        residuals: m,
        dof,
        params: p,
        warnings,
    })
}

#[cfg(test)]
#[path = "solve_tests.rs"]
mod tests;
