//! The joints' conditions in their exact form (`Reduction::joints`): each scalar condition
//! as a geometric element over the bodies' full coordinates, held at zero deflection by
//! the nonlinear statics at finite rotation. The linear rows the reduction eliminates are
//! these elements' rows at the reference.

use super::{end_bodies, geometry_row, BodyDofs};
use seatdyn_core::{Element, ElementKind, Law, Line, ModelInput, PartRole, WeightingClass};
use seatdyn_spec::{ElementGeometry, JointKind, ResolvedJoint, ResolvedModel};

/// The element of condition `what` of joint `j` with geometry `g`: a pin's x and z along
/// the world axes (the two points coincide at any rotation), a slider's across-the-slide
/// axis turning with its `to` body (the rail is part of that body, so the point stays on
/// the rail's line as it turns), a rotation as the relative rotation.
pub(crate) fn element(
    model: &ResolvedModel,
    body_dofs: &BodyDofs,
    inputs: &[ModelInput],
    j: &ResolvedJoint,
    what: &str,
    g: &ElementGeometry,
) -> Element {
    let (dof_row, input_row) = geometry_row(model, body_dofs, inputs, g);
    let (kind, axis, ends) = match g {
        ElementGeometry::Translational { a, b, axis } => {
            (ElementKind::Translational, *axis, [a.position, b.position])
        }
        ElementGeometry::Rotational { .. } => (ElementKind::Rotational, [0.0, 0.0], [[0.0; 2]; 2]),
    };
    let line = match j.kind {
        JointKind::Slider { .. } if kind == ElementKind::Translational => Line::WithTo,
        _ => Line::World,
    };
    let part_role = model
        .bodies
        .iter()
        .find(|b| b.part == j.part)
        .map_or(PartRole::Unassigned, |b| b.part_role);
    Element {
        name: format!("{}.{what}", j.name),
        group: j.name.clone(),
        part: j.part.clone(),
        part_role,
        kind,
        axis,
        weighting: WeightingClass::None,
        dof_row,
        input_row,
        bodies: end_bodies(model, g),
        ends,
        line,
        normal: false,
        law: Law::default(),
    }
}
