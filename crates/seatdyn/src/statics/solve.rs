//! Newton's method on the potential energy, with the exact tangent and a line search.

use super::kinematics::{Derivs, Geometry};
use crate::Error;
use nalgebra::{DMatrix, DVector};
use seatdyn_core::{Element, ElementKind, ModelDescription, SoftestMode, Table, Term};

/// Newton iterations of one load step before the step is halved.
const MAX_ITERATIONS: usize = 30;
/// Smallest fraction of the weight a load step may add.
const MIN_LOAD_STEP: f64 = 1e-4;
/// Newton iterations over all load steps before the search is declared failed (bounds the
/// time of a pathological case to well under a second for the shipped model sizes).
const MAX_TOTAL_ITERATIONS: usize = 2000;
/// A rotation beyond this (rad) from the drawn posture is reported as implausible.
const PLAUSIBLE_ROTATION: f64 = 0.5;
/// A contact or joint deflection beyond this (m) is reported as implausible.
const PLAUSIBLE_DEFLECTION: f64 = 0.1;

/// The static equilibrium under gravity.
#[derive(Clone, Debug)]
pub struct Equilibrium {
    /// Gravitational acceleration (m/s², −z).
    pub g: f64,
    /// Displacement of every DOF from the reference (m, rad).
    pub q: Vec<f64>,
    /// Deflection of every element along its line (m, rad), in element order.
    pub deflection: Vec<f64>,
    /// Spring force of every element `k Δ` (N, N m): positive when the first end has moved
    /// along the element's axis from the second (tension for a contact whose axis points
    /// from the surface to the point resting on it).
    pub force: Vec<f64>,
    /// Tangent stiffness `∂²V/∂q²` at the equilibrium (elastic + geometric).
    pub tangent: DMatrix<f64>,
    /// Geometric stiffness `Σ F_e ∂²Δ_e/∂q²`.
    pub k_geo: DMatrix<f64>,
    /// `−Σ F_e ∂²Δ_e/∂q∂[x0, z0]`.
    pub f_geo: DMatrix<f64>,
    /// Newton iterations taken.
    pub iterations: usize,
    /// Contact axes that end up pulling (element indices).
    pub pulling: Vec<usize>,
    /// Why the loaded posture is implausible, if it is (pulling contacts, large rotations
    /// or joint openings), one sentence each.
    pub warnings: Vec<String>,
    /// For a model with ideal joints: every body coordinate (the reduction's `full_dofs`)
    /// at the equilibrium, the joints held exactly; empty otherwise.
    pub q_full: Vec<f64>,
}

/// Energy, gradient and tangent of the potential at `q`, with each element's derivatives.
pub(super) struct Eval {
    pub energy: f64,
    pub grad: DVector<f64>,
    pub tangent: DMatrix<f64>,
    pub k_geo: DMatrix<f64>,
    pub f_geo: DMatrix<f64>,
    pub derivs: Vec<Derivs>,
}

/// The elastic law of element `e` at deflection `d`: energy, force and tangent (`k Δ`, or a
/// measured curve's; `None` without either). Stops, whose gaps are measured from this
/// equilibrium, and friction, which holds no static load here, take no part.
pub(crate) fn spring(e: &Element, p: &[f64], d: f64) -> Option<(f64, f64, f64)> {
    if let Some(ki) = e.stiffness() {
        let k = p[ki];
        return Some((0.5 * k * d * d, k * d, k));
    }
    e.terms().iter().find_map(|l| match l {
        Term::Curve { deflection, force } => {
            let t = Table::new(deflection, force)?;
            let (f, k, v) = t.eval(d);
            // Energy from the drawn reference (Δ = 0), where the linear spring's is zero.
            Some((v - t.eval(0.0).2, f, k))
        }
        _ => None,
    })
}

pub(super) fn weights(desc: &ModelDescription, p: &[f64], g: f64) -> DVector<f64> {
    // ∂(Σ m g z)/∂q: the negative of the generalised gravity load.
    DVector::from_iterator(
        desc.n_dof(),
        desc.gravity_load(p, g).into_iter().map(|f| -f),
    )
}

pub(super) fn evaluate(geo: &Geometry, p: &[f64], w: &DVector<f64>, q: &DVector<f64>) -> Eval {
    let desc = geo.desc;
    let n = desc.n_dof();
    let mut x: Vec<f64> = q.iter().copied().collect();
    x.extend([0.0, 0.0]);
    let mut energy = w.dot(q);
    let mut grad = w.clone();
    let mut elastic = DMatrix::zeros(n, n);
    let mut k_geo = DMatrix::zeros(n, n);
    let mut f_geo = DMatrix::zeros(n, 2);
    let mut derivs = Vec::with_capacity(desc.elements.len());
    for (ei, e) in desc.elements.iter().enumerate() {
        let d = geo.derivs(ei, &x);
        if let Some((v, f, k)) = spring(e, p, d.value) {
            energy += v;
            for &(i, gi) in d.grad.iter().filter(|(i, _)| *i < n) {
                grad[i] += f * gi;
                for &(j, gj) in d.grad.iter().filter(|(j, _)| *j < n) {
                    elastic[(i, j)] += k * (gi * gj);
                }
            }
            for &(i, j, h) in &d.hess {
                if i < n && j < n {
                    k_geo[(i, j)] += f * h;
                } else if i < n {
                    f_geo[(i, j - n)] -= f * h;
                }
            }
        }
        derivs.push(d);
    }
    Eval {
        energy,
        grad,
        tangent: &elastic + &k_geo,
        k_geo,
        f_geo,
        derivs,
    }
}

/// The static equilibrium of `desc` with parameters `p` under gravity `g` (m/s², −z).
///
/// Errors: no equilibrium found (Newton does not converge), or an equilibrium whose tangent
/// stiffness is not positive definite (the loaded posture buckles: a small disturbance
/// grows). Contacts that end up pulling and implausible postures are warnings.
pub fn solve(desc: &ModelDescription, p: &[f64], g: f64) -> Result<Equilibrium, Error> {
    if !g.is_finite() || g < 0.0 {
        return Err(Error::Invalid(format!(
            "gravity {g} m/s^2: must be finite and not negative"
        )));
    }
    if desc.inputs != seatdyn_core::ModelInput::defaults() {
        // The kinematics move the ground rigidly by x0, z0; named grounds, rotations and
        // force inputs would need their own finite motion.
        return Err(Error::Invalid(format!(
            "model `{}` declares named inputs: its static equilibrium under gravity is not \
             available yet (the statics move the ground only by the default x0, z0); run it \
             without --gravity",
            desc.name
        )));
    }
    if desc.reduction.is_some() {
        // The joints held in their exact form over every body coordinate.
        return super::joints::solve(desc, p, g);
    }
    let n = desc.n_dof();
    let geo = Geometry::new(desc);
    let w = weights(desc, p, g);
    // Load stepping: the weight is applied in fractions λ → 1 (the whole weight at once
    // first), each solved by Newton from the last; a fraction that does not converge is
    // halved. The path follows the stable branch from the drawn posture, as the occupant
    // is lowered onto the seat.
    let mut q = DVector::zeros(n);
    let (mut lambda, mut dl) = (0.0_f64, 1.0_f64);
    let mut iterations = 0;
    let mut ev = evaluate(&geo, p, &w, &q);
    // Iterations spent, counting a failed step as its whole budget.
    let mut spent = 0;
    while lambda < 1.0 {
        let target = (lambda + dl).min(1.0);
        match newton(&geo, p, &(&w * target), &q) {
            Some((q_new, ev_new, it)) => {
                iterations += it;
                spent += it;
                q = q_new;
                ev = ev_new;
                lambda = target;
                dl = (2.0 * dl).min(1.0);
            }
            None => {
                dl *= 0.5;
                spent += MAX_ITERATIONS;
            }
        }
        if lambda < 1.0 && (dl < MIN_LOAD_STEP || spent > MAX_TOTAL_ITERATIONS) {
            return Err(Error::Numerical(format!(
                "no static equilibrium: loading from the drawn posture, Newton's method stops converging at {:.1} % of the weight; the springs cannot carry the rest of it near that posture",
                100.0 * lambda
            )));
        }
    }
    check_stable(desc, p, &ev.tangent)?;
    Ok(finish(desc, p, g, q, ev, iterations))
}

/// Newton's method for the load `w` from `q0`: the equilibrium, its evaluation and the
/// iterations taken, or `None` if it does not converge in [`MAX_ITERATIONS`].
fn newton(
    geo: &Geometry,
    p: &[f64],
    w: &DVector<f64>,
    q0: &DVector<f64>,
) -> Option<(DVector<f64>, Eval, usize)> {
    let scale = w.amax().max(1e-300);
    let mut q = q0.clone();
    let mut ev = evaluate(geo, p, w, &q);
    let mut iterations = 0;
    // `!(x <= tol)`: a NaN never counts as converged.
    while !(ev.grad.amax() <= 1e-12 * scale) {
        if iterations == MAX_ITERATIONS || !finite(&ev) {
            return None;
        }
        iterations += 1;
        let step = newton_step(&ev)?;
        let (q_new, ev_new) = line_search(geo, p, w, &q, &ev, &step);
        let moved = (&q_new - &q).amax();
        q = q_new;
        ev = ev_new;
        if moved <= 1e-15 * (1.0 + q.amax()) {
            break;
        }
    }
    finite(&ev).then_some((q, ev, iterations))
}

/// Whether the energy, forces and tangent are finite (values the double range resolves).
fn finite(ev: &Eval) -> bool {
    ev.energy.is_finite()
        && ev.grad.iter().all(|x| x.is_finite())
        && ev.tangent.iter().all(|x| x.is_finite())
}

/// The generalised nonlinear force `−∂V/∂q` (N, N m) at displacement `q`: element forces
/// through their exact kinematics plus the weights. Zero at an equilibrium.
pub fn residual(desc: &ModelDescription, p: &[f64], g: f64, q: &[f64]) -> Vec<f64> {
    let geo = Geometry::new(desc);
    let w = weights(desc, p, g);
    let ev = evaluate(&geo, p, &w, &DVector::from_column_slice(q));
    ev.grad.iter().map(|v| -v).collect()
}

/// `−K_T⁻¹ ∇V`, by Cholesky while the tangent is positive definite, else by LU (the line
/// search then decides whether the step is a descent).
fn newton_step(ev: &Eval) -> Option<DVector<f64>> {
    let rhs = -&ev.grad;
    if let Some(ch) = ev.tangent.clone().cholesky() {
        return Some(ch.solve(&rhs));
    }
    ev.tangent.clone().lu().solve(&rhs)
}

/// Halve the step until the energy does not increase (at most 40 times; a step that never
/// lowers it is taken whole when the gradient is already at rounding level).
fn line_search(
    geo: &Geometry,
    p: &[f64],
    w: &DVector<f64>,
    q: &DVector<f64>,
    ev: &Eval,
    step: &DVector<f64>,
) -> (DVector<f64>, Eval) {
    let descent = step.dot(&ev.grad) < 0.0;
    let dir = if descent {
        step.clone()
    } else {
        -&ev.grad * (1.0 / ev.tangent.amax().max(1e-300))
    };
    let mut t = 1.0;
    for _ in 0..40 {
        let trial = q + &dir * t;
        let ev_t = evaluate(geo, p, w, &trial);
        if ev_t.energy <= ev.energy || ev_t.grad.amax() < ev.grad.amax() * 1e-3 {
            return (trial, ev_t);
        }
        t *= 0.5;
    }
    let trial = q + &dir * t;
    let ev_t = evaluate(geo, p, w, &trial);
    (trial, ev_t)
}

/// Refuse an equilibrium whose tangent is not positive definite, naming the DOFs of the
/// softest mode of `K_T φ = ω² M φ`.
pub(super) fn check_stable(
    desc: &ModelDescription,
    p: &[f64],
    kt: &DMatrix<f64>,
) -> Result<(), Error> {
    let mode = SoftestMode::of(desc, &desc.mass_matrix(p), kt);
    let max = mode.omega_sq.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let (min, names) = (mode.min, &mode.dofs);
    if min > 1e-12 * max {
        return Ok(());
    }
    let kind = if mode.omega_sq.iter().all(|&x| x < 0.0) {
        "negative definite"
    } else if min < 0.0 {
        "indefinite"
    } else {
        "singular"
    };
    Err(Error::Invalid(format!(
        "the loaded posture buckles under its weight: the tangent stiffness at the static equilibrium is {kind} (ω² = {:.3e} s^-2 in the mode moving {}); stiffen the elements holding those DOFs or linearise about the reference (no gravity)",
        min,
        names.join(", ")
    )))
}

pub(super) fn finish(
    desc: &ModelDescription,
    p: &[f64],
    g: f64,
    q: DVector<f64>,
    ev: Eval,
    iterations: usize,
) -> Equilibrium {
    let deflection: Vec<f64> = ev.derivs.iter().map(|d| d.value).collect();
    let force: Vec<f64> = desc
        .elements
        .iter()
        .zip(&deflection)
        .map(|(e, d)| spring(e, p, *d).map_or(0.0, |s| s.1))
        .collect();
    let pulling = pulling(desc, &force);
    let mut warnings: Vec<String> = pulling
        .iter()
        .map(|&ei| {
            format!(
                "contact `{}` pulls: it carries {:.1} N in tension at the loaded equilibrium, which a real contact cannot",
                desc.elements[ei].name, force[ei]
            )
        })
        .collect();
    for (i, d) in desc.dofs.iter().enumerate() {
        if d.kind == seatdyn_core::DofKind::Theta && q[i].abs() > PLAUSIBLE_ROTATION {
            warnings.push(format!(
                "`{}` rotates by {:.0} deg from the drawn posture under its weight",
                d.name,
                q[i].to_degrees()
            ));
        }
    }
    for (e, d) in desc.elements.iter().zip(&deflection) {
        if e.kind == ElementKind::Translational && d.abs() > PLAUSIBLE_DEFLECTION {
            warnings.push(format!(
                "`{}` deflects by {:.0} mm under the weight",
                e.name,
                d * 1000.0
            ));
        }
    }
    Equilibrium {
        g,
        q: q.iter().copied().collect(),
        deflection,
        force,
        tangent: ev.tangent,
        k_geo: ev.k_geo,
        f_geo: ev.f_geo,
        iterations,
        pulling,
        warnings,
        q_full: Vec::new(),
    }
}

/// Contact axes declared the surface normal (`normal: true`) that end up in tension: the
/// first end (the point resting on the surface) held back towards it, which a contact
/// cannot do.
fn pulling(desc: &ModelDescription, force: &[f64]) -> Vec<usize> {
    desc.elements
        .iter()
        .enumerate()
        .filter(|(ei, e)| e.normal && force[*ei] > 0.0)
        .map(|(ei, _)| ei)
        .collect()
}
