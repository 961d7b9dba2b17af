//! The static equilibrium of a model with ideal joints at finite motion.
//!
//! The reduction `q_full = T q` holds the joints only to first order: a scissor's links
//! turning by 0.2 rad under the occupant would open its pins by millimetres. Here the
//! potential is minimised over every body coordinate `y` (the reduction's `full_dofs`)
//! subject to the joints' exact conditions `c(y) = 0` (`Reduction::joints`: a pin's two
//! points coincide, a slider's point stays on its rail's turning line, a weld's rotation
//! is held), by Newton's method on the Lagrange conditions
//!
//! ```text
//! [W  Jᵀ] [Δy]     [∇V + Jᵀλ]
//! [J  0 ] [Δλ] = − [c       ],   W = ∇²V + Σ λ_j ∇²c_j
//! ```
//!
//! with the exact derivatives of the statics' kinematics (hyper-dual numbers) for both the
//! elements and the conditions, and the weight applied in load steps as in [`super::solve`].
//! The reported DOFs are the model's (the reduction's kept coordinates, read from `y`); the
//! tangent is `W` on the constraint manifold, `T*ᵀ W T*` with `T*` the exact tangent of the
//! manifold at the equilibrium parametrised by the kept coordinates.

use super::kinematics::Geometry;
use super::solve::{check_stable, evaluate, finish, weights, Equilibrium, Eval};
use crate::Error;
use nalgebra::{DMatrix, DVector};
use seatdyn_core::ModelDescription;

const MAX_ITERATIONS: usize = 30;
const MIN_LOAD_STEP: f64 = 1e-4;

/// The full-coordinate problem: elements and conditions over `y`.
struct Problem<'a> {
    elements: Geometry<'a>,
    conditions: Geometry<'a>,
    /// Index in `y` of each of the model's DOFs.
    kept: Vec<usize>,
}

/// The conditions' values, Jacobian (m × N) and `Σ λ_j ∇²c_j` at `y`.
fn conditions(geo: &Geometry, y: &DVector<f64>, lambda: &DVector<f64>) -> Conditions {
    let n = y.len();
    let m = geo.desc.elements.len();
    let mut x: Vec<f64> = y.iter().copied().collect();
    x.extend([0.0, 0.0]);
    let mut c = Conditions {
        value: DVector::zeros(m),
        jac: DMatrix::zeros(m, n),
        hess: DMatrix::zeros(n, n),
    };
    for j in 0..m {
        let d = geo.derivs(j, &x);
        c.value[j] = d.value;
        for &(i, gi) in d.grad.iter().filter(|(i, _)| *i < n) {
            c.jac[(j, i)] += gi;
        }
        for &(a, b, h) in &d.hess {
            if a < n && b < n {
                c.hess[(a, b)] += lambda[j] * h;
            }
        }
    }
    c
}

struct Conditions {
    value: DVector<f64>,
    jac: DMatrix<f64>,
    hess: DMatrix<f64>,
}

/// The equilibrium of `desc` (which has a reduction) under gravity `g`.
pub(super) fn solve(desc: &ModelDescription, p: &[f64], g: f64) -> Result<Equilibrium, Error> {
    let red = desc
        .reduction
        .as_ref()
        .expect("called for a model with joints");
    if red.joints.is_empty() {
        return Err(Error::Invalid(format!(
            "model `{}`: its reduction carries no exact joint conditions (a description \
             generated before they were kept); regenerate it (`cargo xtask codegen`)",
            desc.name
        )));
    }
    let mut full = desc.clone();
    full.dofs = red.full_dofs.clone();
    full.reduction = None;
    let mut cons = full.clone();
    cons.elements = red.joints.clone();
    let kept = desc
        .dofs
        .iter()
        .map(|d| full.dofs.iter().position(|f| f.name == d.name))
        .collect::<Option<Vec<usize>>>()
        .ok_or_else(|| Error::Invalid("a DOF is not among the body coordinates".into()))?;
    let pb = Problem {
        elements: Geometry::new(&full),
        conditions: Geometry::new(&cons),
        kept,
    };
    let w = weights(&full, p, g);
    let nf = full.dofs.len();
    let (mut y, mut lambda) = (DVector::zeros(nf), DVector::zeros(cons.elements.len()));
    let (mut load, mut dl, mut iterations) = (0.0_f64, 1.0_f64, 0);
    while load < 1.0 {
        let target = (load + dl).min(1.0);
        match newton(&pb, p, &(&w * target), &y, &lambda) {
            Some((y1, l1, it)) => {
                (y, lambda, load) = (y1, l1, target);
                iterations += it;
                dl = (2.0 * dl).min(1.0);
            }
            None => dl *= 0.5,
        }
        if load < 1.0 && dl < MIN_LOAD_STEP {
            return Err(Error::Numerical(format!(
                "no static equilibrium: loading from the drawn posture, Newton's method on the \
                 joints' exact conditions stops converging at {:.1} % of the weight",
                100.0 * load
            )));
        }
    }
    let ev = evaluate(&pb.elements, p, &w, &y);
    let c = conditions(&pb.conditions, &y, &lambda);
    let t = manifold_tangent(&c.jac, &pb.kept)?;
    let reduce = |a: &DMatrix<f64>| t.transpose() * a * &t;
    let ev = Eval {
        tangent: reduce(&(&ev.tangent + &c.hess)),
        k_geo: reduce(&(&ev.k_geo + &c.hess)),
        f_geo: t.transpose() * &ev.f_geo,
        ..ev
    };
    check_stable(desc, p, &ev.tangent)?;
    let q = DVector::from_iterator(pb.kept.len(), pb.kept.iter().map(|&i| y[i]));
    let mut eq = finish(desc, p, g, q, ev, iterations);
    eq.q_full = y.iter().copied().collect();
    Ok(eq)
}

/// Newton's method on the Lagrange conditions for the load `w` from `(y0, λ0)`.
fn newton(
    pb: &Problem,
    p: &[f64],
    w: &DVector<f64>,
    y0: &DVector<f64>,
    l0: &DVector<f64>,
) -> Option<(DVector<f64>, DVector<f64>, usize)> {
    let (n, m) = (y0.len(), l0.len());
    let scale = w.amax().max(1e-300);
    let (mut y, mut lambda) = (y0.clone(), l0.clone());
    for it in 0..=MAX_ITERATIONS {
        let ev = evaluate(&pb.elements, p, w, &y);
        let c = conditions(&pb.conditions, &y, &lambda);
        let r1 = &ev.grad + c.jac.transpose() * &lambda;
        let length = 1e-13 * (1e-3 + y.amax());
        // `!(x <= tol)`: a NaN never counts as converged.
        if r1.amax() <= 1e-12 * scale && c.value.amax() <= length {
            return Some((y, lambda, it));
        }
        if it == MAX_ITERATIONS || !r1.iter().chain(c.value.iter()).all(|v| v.is_finite()) {
            return None;
        }
        let mut kkt = DMatrix::zeros(n + m, n + m);
        kkt.view_mut((0, 0), (n, n))
            .copy_from(&(&ev.tangent + &c.hess));
        kkt.view_mut((0, n), (n, m)).copy_from(&c.jac.transpose());
        kkt.view_mut((n, 0), (m, n)).copy_from(&c.jac);
        let mut rhs = DVector::zeros(n + m);
        rhs.rows_mut(0, n).copy_from(&(-&r1));
        rhs.rows_mut(n, m).copy_from(&(-&c.value));
        let step = kkt.lu().solve(&rhs)?;
        let dy = step.rows(0, n).into_owned();
        y += &dy;
        lambda += step.rows(n, m);
        // Rounding of the forces no longer lets the residual fall: converged if the
        // conditions hold.
        if dy.amax() <= 1e-15 * (1.0 + y.amax()) && c.value.amax() <= 1e3 * length {
            return Some((y, lambda, it + 1));
        }
    }
    None
}

/// `T*` (N × n): the tangent of the constraint manifold `c(y) = 0` at the equilibrium,
/// parametrised by the kept coordinates (identity rows there, `−J_d⁻¹ J_k` on the others).
fn manifold_tangent(jac: &DMatrix<f64>, kept: &[usize]) -> Result<DMatrix<f64>, Error> {
    let nf = jac.ncols();
    let dependent: Vec<usize> = (0..nf).filter(|i| !kept.contains(i)).collect();
    let jd = DMatrix::from_fn(jac.nrows(), dependent.len(), |r, c| jac[(r, dependent[c])]);
    let jk = DMatrix::from_fn(jac.nrows(), kept.len(), |r, c| jac[(r, kept[c])]);
    let x = jd.lu().solve(&(-jk)).ok_or_else(|| {
        Error::Numerical(
            "the joints' conditions are singular at the loaded posture (the mechanism is at \
             a dead point)"
                .into(),
        )
    })?;
    let mut t = DMatrix::zeros(nf, kept.len());
    for (c, &k) in kept.iter().enumerate() {
        t[(k, c)] = 1.0;
    }
    for (r, &d) in dependent.iter().enumerate() {
        t.row_mut(d).copy_from(&x.row(r));
    }
    Ok(t)
}
