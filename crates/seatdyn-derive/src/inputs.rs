//! The prescribed inputs: how each one moves the grounds (bases) elements attach to, and
//! the generalised force of a force input.
//!
//! A displacement input `u_j` along world direction `d` moves every point of its base by
//! `d u_j`; a rotation input turns its base by `u_j` about its centre `O`, moving a point
//! `P` by `(−(P_z − O_z), P_x − O_x) u_j` (small rotation); a force input applies
//! `F = d u_j` at a body point, i.e. the generalised force `J_Pᵀ d u_j`. A model that
//! declares no inputs has the two defaults `x0, z0` moving the ground rigidly.

use super::{clean, point_rows, BodyDofs};
use seatdyn_core::{InputKind, ModelInput, GROUND};
use seatdyn_spec::{Anchor, ResolvedModel};
use std::collections::BTreeMap;

/// The model's inputs in `f_c` column order, with force rows.
pub(crate) fn model_inputs(model: &ResolvedModel, body_dofs: &BodyDofs) -> Vec<ModelInput> {
    if model.inputs.is_empty() {
        return ModelInput::defaults();
    }
    model
        .inputs
        .iter()
        .map(|u| {
            let (body, force_row) = match u.anchor {
                Anchor::Body(bi) => (
                    model.bodies[bi].name.clone(),
                    force_row(model, body_dofs, bi, u.position, u.axis),
                ),
                a => (base_name(model, a), Vec::new()),
            };
            ModelInput {
                name: u.name.clone(),
                kind: u.kind,
                body,
                axis: u.axis,
                position: u.position,
                force_row,
            }
        })
        .collect()
}

/// `d_x · x_row + d_z · z_row` of a point: the generalised force of a unit force along `d`.
fn force_row(
    model: &ResolvedModel,
    body_dofs: &BodyDofs,
    bi: usize,
    p: [f64; 2],
    d: [f64; 2],
) -> Vec<(usize, f64)> {
    let (xr, zr) = point_rows(model, body_dofs, bi, p);
    let mut row: BTreeMap<usize, f64> = BTreeMap::new();
    for (r, c) in [(xr, d[0]), (zr, d[1])] {
        for (i, v) in r {
            if i != usize::MAX {
                *row.entry(i).or_default() += c * v;
            }
        }
    }
    row.into_iter()
        .map(|(i, v)| (i, clean(v)))
        .filter(|(_, v)| *v != 0.0)
        .collect()
}

/// Name of a base anchor (`ground` for the default ground).
pub(crate) fn base_name(model: &ResolvedModel, a: Anchor) -> String {
    match a {
        Anchor::Base(b) => model.bases[b].clone(),
        Anchor::Ground => GROUND.to_string(),
        Anchor::Body(bi) => model.bodies[bi].name.clone(),
    }
}

/// x and z motion of the point at `p` of base `base` per unit of each input.
pub(crate) fn base_motion(inputs: &[ModelInput], base: &str, p: [f64; 2]) -> [Vec<f64>; 2] {
    let mut x = vec![0.0; inputs.len()];
    let mut z = vec![0.0; inputs.len()];
    for (j, u) in inputs.iter().enumerate() {
        if u.body != base {
            continue;
        }
        match u.kind {
            InputKind::Displacement => {
                x[j] = u.axis[0];
                z[j] = u.axis[1];
            }
            InputKind::Rotation => {
                x[j] = -(p[1] - u.position[1]);
                z[j] = p[0] - u.position[0];
            }
            InputKind::Force => {}
        }
    }
    [x, z]
}

/// Rotation of base `base` per unit of each input.
pub(crate) fn base_rotation(inputs: &[ModelInput], base: &str) -> Vec<f64> {
    inputs
        .iter()
        .map(|u| {
            if u.body == base && u.kind == InputKind::Rotation {
                1.0
            } else {
                0.0
            }
        })
        .collect()
}

/// A declared input whose columns of `f_c` are empty drives nothing (a displacement of a
/// ground along a direction no element to it resists, a force along a direction its body
/// has no DOF in): refused at the input rather than analysed as a zero response.
pub(crate) fn drive_something(
    model: &seatdyn_spec::ResolvedModel,
    d: &seatdyn_core::ModelDescription,
    fm: &crate::Terms,
) -> Result<(), crate::DeriveError> {
    if model.inputs.is_empty() {
        return Ok(());
    }
    let ni = d.n_inputs();
    for (j, u) in model.inputs.iter().enumerate() {
        let drives = fm
            .iter()
            .any(|(&(_, c, _), v)| (c == j || c == ni + j) && *v != 0.0);
        if !drives {
            let why = if u.kind == seatdyn_core::InputKind::Force {
                "its body has no DOF that moves along its direction"
            } else {
                "no element to its ground has stiffness or damping along its motion"
            };
            return Err(crate::DeriveError {
                file: u.loc.to_string(),
                message: format!(
                    "input `{}` drives nothing ({why}): its columns of f_c would be zero",
                    u.name
                ),
            });
        }
    }
    Ok(())
}
