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
    solve_full(desc, p, g).map(|(eq, _, _)| eq)
}

/// The equilibrium, the body coordinates' description and the manifold tangent `T*`.
fn solve_full(
    desc: &ModelDescription,
    p: &[f64],
    g: f64,
) -> Result<(Equilibrium, ModelDescription, DMatrix<f64>), Error> {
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
    Ok((eq, full, t))
}

/// `desc` linearised about its loaded equilibrium with the joints held exactly: the
/// reduction becomes the manifold's tangent `T*` there (so the mass is `T*ᵀ M T*`), every
/// element row `∇Δ_e(y*) T*`, every point and site row the exact point rows at `y*` times
/// `T*`, and the geometric stiffness `T*ᵀ (Σ F_e ∇²Δ_e + Σ λ_j ∇²c_j) T*` (the joints'
/// reactions `λ` turning with the links are part of it).
pub(super) fn linearise(
    desc: &ModelDescription,
    p: &[f64],
    g: f64,
) -> Result<(ModelDescription, Equilibrium), Error> {
    let (eq, full, t) = solve_full(desc, p, g)?;
    let nf = full.dofs.len();
    let geo = Geometry::new(&full);
    let mut x = eq.q_full.clone();
    x.extend([0.0, 0.0]);
    let reduce = |full_row: &[(usize, f64)]| -> Vec<(usize, f64)> {
        let mut r = vec![0.0; t.ncols()];
        for &(i, v) in full_row.iter().filter(|(i, _)| *i < nf) {
            for (c, rc) in r.iter_mut().enumerate() {
                *rc += v * t[(i, c)];
            }
        }
        r.into_iter()
            .enumerate()
            .map(|(i, v)| (i, super::clean(v)))
            .filter(|(_, v)| *v != 0.0)
            .collect()
    };
    let mut out = desc.clone();
    for (ei, e) in out.elements.iter_mut().enumerate() {
        let d = geo.derivs(ei, &x);
        e.dof_row = reduce(&d.grad);
        let mut input = vec![0.0; 2];
        for &(i, v) in d.grad.iter().filter(|(i, _)| *i >= nf) {
            input[i - nf] = super::clean(v);
        }
        e.input_row = input;
    }
    let point_rows = |body: &str, pos: [f64; 2]| -> Option<[Vec<(usize, f64)>; 2]> {
        let b = full.bodies.iter().find(|b| b.name == body)?;
        let (mut xr, mut zr) = (Vec::new(), Vec::new());
        if let Some(i) = b.dofs[0] {
            xr.push((i, 1.0));
        }
        if let Some(i) = b.dofs[1] {
            zr.push((i, 1.0));
        }
        if let Some(it) = b.dofs[2] {
            let (s, c) = x[it].sin_cos();
            let (dx, dz) = (pos[0] - b.cg[0], pos[1] - b.cg[1]);
            xr.push((it, -(s * dx + c * dz)));
            zr.push((it, c * dx - s * dz));
        }
        Some([reduce(&xr), reduce(&zr)])
    };
    for pt in &mut out.points {
        if let Some([xr, zr]) = point_rows(&pt.body, pt.position) {
            (pt.x_row, pt.z_row) = (xr, zr);
        }
    }
    for s in out.sites.iter_mut().filter(|s| !s.on_ground()) {
        if let Some([xr, zr]) = point_rows(&s.body, s.position) {
            (s.x_row, s.z_row) = (xr, zr);
        }
    }
    if let Some(red) = &mut out.reduction {
        red.t = (0..nf)
            .map(|i| {
                (0..t.ncols())
                    .map(|c| (c, super::clean(t[(i, c)])))
                    .filter(|(_, v)| *v != 0.0)
                    .collect()
            })
            .collect();
    }
    out.operating_point = Some(seatdyn_core::OperatingPoint {
        g,
        q_static: eq.q.clone(),
        params: p.to_vec(),
        k_geo: eq.k_geo.clone(),
        f_geo: eq.f_geo.clone(),
    });
    Ok((out, eq))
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
