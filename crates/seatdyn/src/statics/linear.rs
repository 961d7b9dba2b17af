//! The linear model about the loaded equilibrium.

use super::clean;
use super::kinematics::Geometry;
use super::solve::{solve, Equilibrium};
use crate::Error;
use seatdyn_core::{ModelDescription, OperatingPoint};

/// `desc` linearised about its static equilibrium under gravity `g` for parameters `p`:
/// element rows `∇Δ_e(q*)`, the rows of points on rotated bodies at `θ*`, and the geometric
/// stiffness in [`OperatingPoint`] (which `ModelDescription::matrices` adds to K and f_c).
///
/// The operating point belongs to `p`: matrices for other parameters keep the geometric
/// terms and rows of this equilibrium (what the optimiser does with `--gravity`, see
/// docs/decisions.md). Positions (`cg`, points, element ends) and element axes stay those of
/// the reference: they are the geometry the statics are solved from.
pub fn linearise(
    desc: &ModelDescription,
    p: &[f64],
    g: f64,
) -> Result<(ModelDescription, Equilibrium), Error> {
    if desc.reduction.is_some() {
        // The joints held exactly: linearised over the body coordinates, reduced by the
        // constraint manifold's tangent at the loaded posture.
        return super::joints::linearise(desc, p, g);
    }
    let eq = solve(desc, p, g)?;
    let n = desc.n_dof();
    let geo = Geometry::new(desc);
    let mut x = eq.q.clone();
    x.extend([0.0, 0.0]);
    let mut out = desc.clone();
    for (ei, e) in out.elements.iter_mut().enumerate() {
        let d = geo.derivs(ei, &x);
        let mut row: Vec<(usize, f64)> = d
            .grad
            .iter()
            .filter(|(i, _)| *i < n)
            .map(|&(i, v)| (i, clean(v)))
            .filter(|(_, v)| *v != 0.0)
            .collect();
        row.sort_by_key(|(i, _)| *i);
        // `solve` refuses declared inputs, so the inputs are the default x0, z0.
        let mut input = vec![0.0; 2];
        for &(i, v) in d.grad.iter().filter(|(i, _)| *i >= n) {
            input[i - n] = clean(v);
        }
        e.dof_row = row;
        e.input_row = input;
    }
    rotate_rows(&mut out, &eq.q);
    out.operating_point = Some(OperatingPoint {
        g,
        q_static: eq.q.clone(),
        params: p.to_vec(),
        k_geo: eq.k_geo.clone(),
        f_geo: eq.f_geo.clone(),
    });
    Ok((out, eq))
}

/// Rows of output points and sites on bodies that have rotated: `∂u_P/∂θ` at `θ*`.
fn rotate_rows(desc: &mut ModelDescription, q: &[f64]) {
    let bodies = desc.bodies.clone();
    let rows = |body: &str,
                pos: [f64; 2],
                x_row: &mut Vec<(usize, f64)>,
                z_row: &mut Vec<(usize, f64)>| {
        let Some(b) = bodies.iter().find(|b| b.name == body) else {
            return;
        };
        let Some(it) = b.dofs[2] else { return };
        if q[it] == 0.0 {
            return;
        }
        let (s, c) = q[it].sin_cos();
        let (dx, dz) = (clean(pos[0] - b.cg[0]), clean(pos[1] - b.cg[1]));
        set(x_row, it, clean(-(s * dx + c * dz)));
        set(z_row, it, clean(c * dx - s * dz));
    };
    for p in &mut desc.points {
        rows(&p.body, p.position, &mut p.x_row, &mut p.z_row);
    }
    for s in &mut desc.sites {
        rows(&s.body, s.position, &mut s.x_row, &mut s.z_row);
    }
}

/// Set the coefficient of `dof` in a sparse row (removing it if zero).
fn set(row: &mut Vec<(usize, f64)>, dof: usize, v: f64) {
    row.retain(|(i, _)| *i != dof);
    if v != 0.0 {
        row.push((dof, v));
        row.sort_by_key(|(i, _)| *i);
    }
}
