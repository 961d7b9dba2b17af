//! The static equilibrium under gravity in the simulation's linear kinematics:
//! `Σ r_e F_e(Δ_e) = w + f u₀` with `Δ_e = r_e·q + s_e·u₀`, by Newton's method on the
//! tangent (linear springs and measured curves; a stop's gaps are measured from this
//! equilibrium and friction holds no load at it, so neither takes part).

use super::forces::ElementLaw;
use super::Model;
use crate::Error;
use nalgebra::{DMatrix, DVector};
use seatdyn_core::ModelDescription;

const MAX_ITERATIONS: usize = 100;

/// DOF displacements (from the reference) and element deflections at the equilibrium.
pub(super) fn solve(
    desc: &ModelDescription,
    model: &Model,
    p: &[f64],
    u0: &[f64],
) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let n = desc.n_dof();
    let springs: Vec<ElementLaw> = desc
        .elements
        .iter()
        .map(|e| {
            let mut l = ElementLaw::new(e, p, 0.0);
            l.stop = None;
            l.friction = None;
            l
        })
        .collect();
    let mut load = model.w.clone();
    model.input_force(u0, &mut load);
    let residual = |q: &[f64]| -> (DVector<f64>, DMatrix<f64>) {
        let d = model.deflections(q, u0);
        let mut r = DVector::from_iterator(n, load.iter().map(|f| -f));
        let mut k = DMatrix::zeros(n, n);
        for ((e, l), de) in desc.elements.iter().zip(&springs).zip(&d) {
            let (f, kt) = l.elastic(*de);
            for &(i, ri) in &e.dof_row {
                r[i] += ri * f;
                for &(j, rj) in &e.dof_row {
                    k[(i, j)] += kt * ri * rj;
                }
            }
        }
        (r, k)
    };
    let scale = load.iter().fold(1.0f64, |a, f| a.max(f.abs()));
    let mut q = vec![0.0; n];
    let (mut r, mut k) = residual(&q);
    for _ in 0..MAX_ITERATIONS {
        let norm = r.amax();
        if norm <= 1e-12 * scale {
            let d = model.deflections(&q, u0);
            return Ok((q, d));
        }
        let dq = k.clone().lu().solve(&(-&r)).ok_or_else(|| {
            Error::Numerical(format!(
                "model `{}`: the tangent stiffness is singular at the static equilibrium",
                desc.name
            ))
        })?;
        // Backtrack until the residual falls (a monotone law keeps the problem convex).
        let mut t = 1.0;
        loop {
            let trial: Vec<f64> = q.iter().zip(dq.iter()).map(|(a, b)| a + t * b).collect();
            let (rt, kt) = residual(&trial);
            if rt.amax() < norm || t < 1e-6 {
                q = trial;
                r = rt;
                k = kt;
                break;
            }
            t *= 0.5;
        }
    }
    Err(Error::Numerical(format!(
        "model `{}`: no static equilibrium found under gravity in {MAX_ITERATIONS} Newton \
         iterations",
        desc.name
    )))
}
