//! Ideal joints as exact constraints.
//!
//! Linearised, each joint condition is one row of `G q = 0` over the bodies' coordinates,
//! with purely geometric coefficients (the same rows as an element along that direction):
//!
//! - `pin`: the two material points coincide in world x and z;
//! - `slider`: they coincide across the slide axis, and (unless `rotation: free`) the
//!   relative rotation is zero;
//! - `weld`: x, z and rotation.
//!
//! A column-pivoted Gauss–Jordan elimination of `G` picks one dependent coordinate per
//! condition (preferring the joint's `at` body, then the largest pivot, so translations
//! with coefficient 1 are eliminated before rotations), and the rest stay independent:
//! `q_full = T q`, with `T` the identity on the kept coordinates and `−G_d⁻¹ G_k` on the
//! eliminated ones. Element, point and site rows become `r T` and the mass terms `Tᵀ M T`,
//! so every symbolic entry stays `Σ coef · param` and the runtime sees an ordinary model.
//! A condition that the earlier ones already imply is refused, naming the joints.

use super::{clean, geometry_row, BodyDofs, DeriveError, Terms};
use seatdyn_core::{Dof, ModelDescription, ModelInput, Reduction};
use seatdyn_spec::{ElementGeometry, JointKind, ResolvedJoint, ResolvedModel};
use std::collections::BTreeMap;

/// A pivot smaller than this share of its condition's largest coefficient is rounding.
const RANK_TOL: f64 = 1e-9;

/// One scalar condition of a joint.
struct Condition {
    joint: usize,
    what: &'static str,
    row: Vec<f64>,
    /// The condition in its exact form (`Reduction::joints`).
    element: seatdyn_core::Element,
}

/// The conditions of every joint, in joint order (trivially satisfied ones dropped).
fn conditions(
    model: &ResolvedModel,
    body_dofs: &BodyDofs,
    inputs: &[ModelInput],
    n: usize,
) -> Result<Vec<Condition>, DeriveError> {
    let mut out = Vec::new();
    for (ji, j) in model.joints.iter().enumerate() {
        let trans = |axis: [f64; 2]| ElementGeometry::Translational {
            a: j.a,
            b: j.b,
            axis,
        };
        let rot = ElementGeometry::Rotational {
            a: j.a.anchor,
            b: j.b.anchor,
        };
        let list: Vec<(&'static str, ElementGeometry)> = match j.kind {
            JointKind::Pin => vec![("x", trans([1.0, 0.0])), ("z", trans([0.0, 1.0]))],
            JointKind::Weld => vec![
                ("x", trans([1.0, 0.0])),
                ("z", trans([0.0, 1.0])),
                ("rotation", rot),
            ],
            JointKind::Slider {
                axis,
                rotation_locked,
            } => {
                let mut v = vec![("across-the-slide", trans([-axis[1], axis[0]]))];
                if rotation_locked {
                    v.push(("rotation", rot));
                }
                v
            }
        };
        for (what, g) in list {
            let (row, input) = geometry_row(model, body_dofs, inputs, &g);
            if input.iter().any(|s| *s != 0.0) {
                return Err(err(
                    model,
                    j,
                    format!(
                        "joint `{}` ties its {what} motion to a moving ground (a prescribed input): \
                         a body held to the prescribed floor would need the floor's acceleration \
                         as an input, which f_c = [u, u̇] does not carry; put a base \
                         body on mounts between the joint and the floor, or use a bushing",
                        j.name
                    ),
                ));
            }
            if row.is_empty() {
                continue; // e.g. the rotation of two point masses: nothing to hold
            }
            let mut dense = vec![0.0; n];
            for (i, v) in row {
                dense[i] = v;
            }
            out.push(Condition {
                joint: ji,
                what,
                row: dense,
                element: super::joint_elements::element(model, body_dofs, inputs, j, what, &g),
            });
        }
    }
    Ok(out)
}

fn err(model: &ResolvedModel, j: &ResolvedJoint, message: String) -> DeriveError {
    DeriveError {
        file: model.source.clone(),
        message: format!("{message} ({})", j.loc),
    }
}

/// A pivot row of the reduced row-echelon form: its column, the normalised row and the
/// combination of conditions it is.
struct Pivot {
    col: usize,
    row: Vec<f64>,
    comb: Vec<f64>,
}

/// The reduction `q_full = T q` for the model's joints (`full` are the bodies'
/// coordinates) and the full coordinates kept as the reduced DOFs, in order.
pub(crate) fn reduction(
    model: &ResolvedModel,
    body_dofs: &BodyDofs,
    full: &[Dof],
    inputs: &[ModelInput],
) -> Result<(Reduction, Vec<usize>), DeriveError> {
    let n = full.len();
    let conds = conditions(model, body_dofs, inputs, n)?;
    let m = conds.len();
    let mut pivots: Vec<Pivot> = Vec::new();
    for (ci, c) in conds.iter().enumerate() {
        let mut g = c.row.clone();
        let mut comb = vec![0.0; m];
        comb[ci] = 1.0;
        let scale = g.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        for p in &pivots {
            let f = g[p.col];
            if f != 0.0 {
                sub_scaled(&mut g, f, &p.row);
                sub_scaled(&mut comb, f, &p.comb);
            }
        }
        let Some(col) = choose_pivot(model, body_dofs, c, &g, scale) else {
            return Err(redundant(model, &conds, ci, &comb));
        };
        let inv = 1.0 / g[col];
        g.iter_mut().for_each(|v| *v *= inv);
        comb.iter_mut().for_each(|v| *v *= inv);
        g[col] = 1.0;
        for p in &mut pivots {
            let f = p.row[col];
            if f != 0.0 {
                sub_scaled(&mut p.row, f, &g);
                sub_scaled(&mut p.comb, f, &comb);
                p.row[col] = 0.0;
            }
        }
        pivots.push(Pivot { col, row: g, comb });
    }
    let dependent: Vec<Option<usize>> = (0..n)
        .map(|i| pivots.iter().position(|p| p.col == i))
        .collect();
    let kept: Vec<usize> = (0..n).filter(|i| dependent[*i].is_none()).collect();
    if kept.is_empty() {
        return Err(DeriveError {
            file: model.source.clone(),
            message: "the joints fix every coordinate: the model has no degree of freedom left"
                .into(),
        });
    }
    let t = (0..n)
        .map(|i| match dependent[i] {
            None => vec![(kept.iter().position(|k| *k == i).unwrap(), 1.0)],
            Some(pi) => kept
                .iter()
                .enumerate()
                .map(|(r, &k)| (r, clean(-pivots[pi].row[k])))
                .filter(|(_, v)| *v != 0.0)
                .collect(),
        })
        .collect();
    let red = Reduction {
        full_dofs: full.to_vec(),
        t,
        joints: conds.into_iter().map(|c| c.element).collect(),
    };
    Ok((red, kept))
}

/// `y −= f x`.
fn sub_scaled(y: &mut [f64], f: f64, x: &[f64]) {
    for (a, b) in y.iter_mut().zip(x) {
        *a -= f * b;
    }
}

/// The column to eliminate for condition `c` (residual `g`): a coordinate of the joint's
/// `at` body if one has a pivot within a factor 10 of the largest, else the largest;
/// `None` if the residual is rounding (the condition follows from earlier ones).
fn choose_pivot(
    model: &ResolvedModel,
    body_dofs: &BodyDofs,
    c: &Condition,
    g: &[f64],
    scale: f64,
) -> Option<usize> {
    let best = |cols: &mut dyn Iterator<Item = usize>| {
        cols.filter(|&i| g[i].abs() > RANK_TOL * scale)
            .fold(None, |a: Option<usize>, i| match a {
                Some(b) if g[b].abs() > g[i].abs() => Some(b),
                _ => Some(i),
            })
    };
    let any = best(&mut (0..g.len()))?;
    let own: Vec<usize> = match model.joints[c.joint].a.anchor {
        seatdyn_spec::Anchor::Body(bi) => body_dofs[bi].iter().flatten().copied().collect(),
        seatdyn_spec::Anchor::Ground | seatdyn_spec::Anchor::Base(_) => Vec::new(),
    };
    match best(&mut own.into_iter()) {
        Some(o) if g[o].abs() >= 0.1 * g[any].abs() => Some(o),
        _ => Some(any),
    }
}

/// The error for condition `ci`, which the earlier ones (`comb`) already imply.
fn redundant(model: &ResolvedModel, conds: &[Condition], ci: usize, comb: &[f64]) -> DeriveError {
    let c = &conds[ci];
    let j = &model.joints[c.joint];
    let mut names: Vec<&str> = Vec::new();
    for (k, v) in comb.iter().enumerate() {
        let name = model.joints[conds[k].joint].name.as_str();
        if v.abs() > 1e-6 && !names.contains(&name) {
            names.push(name);
        }
    }
    let others: Vec<String> = names
        .iter()
        .filter(|n| **n != j.name)
        .map(|n| format!("`{n}`"))
        .collect();
    let by = if others.is_empty() {
        "its own earlier conditions".to_string()
    } else {
        others.join(", ")
    };
    err(
        model,
        j,
        format!(
            "redundant joints: the {} condition of joint `{}` already follows from {by} \
             (the joints fix the same motion twice, so the reduced coordinates would not be \
             unique); free one of them: a `pin` instead of a `weld`, a `slider` with \
             `rotation: free`, or a bushing",
            c.what, j.name
        ),
    )
}

/// `r T` of a sparse row over the full coordinates.
fn map_row(row: &[(usize, f64)], t: &[Vec<(usize, f64)>]) -> Vec<(usize, f64)> {
    let mut out: BTreeMap<usize, f64> = BTreeMap::new();
    for &(i, v) in row {
        for &(a, ta) in &t[i] {
            *out.entry(a).or_default() += v * ta;
        }
    }
    out.into_iter()
        .map(|(i, v)| (i, clean(v)))
        .filter(|(_, v)| *v != 0.0)
        .collect()
}

/// `Tᵀ M T` of symbolic terms keyed `(row, col, param)` over the full coordinates.
pub(crate) fn project_terms(mm: &Terms, t: &[Vec<(usize, f64)>]) -> Terms {
    let mut out = Terms::new();
    for (&(i, j, p), &c) in mm {
        for &(a, ta) in &t[i] {
            for &(b, tb) in &t[j] {
                *out.entry((a, b, p)).or_insert(0.0) += c * (ta * tb);
            }
        }
    }
    out.into_iter().map(|(k, v)| (k, clean(v))).collect()
}

/// Put `description` in the reduced coordinates: the kept DOFs, every row times `T`.
pub(crate) fn apply(description: &mut ModelDescription, red: Reduction, kept: &[usize]) {
    let t = &red.t;
    description.dofs = kept.iter().map(|&i| red.full_dofs[i].clone()).collect();
    for e in &mut description.elements {
        e.dof_row = map_row(&e.dof_row, t);
    }
    for p in &mut description.points {
        p.x_row = map_row(&p.x_row, t);
        p.z_row = map_row(&p.z_row, t);
    }
    for s in &mut description.sites {
        s.x_row = map_row(&s.x_row, t);
        s.z_row = map_row(&s.z_row, t);
    }
    // A force input's generalised force is Tᵀ of its full-coordinate force.
    for u in &mut description.inputs {
        u.force_row = map_row(&u.force_row, t);
    }
    description.reduction = Some(red);
}
