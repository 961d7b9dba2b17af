//! YAML model specs for seatdyn.
//!
//! A **part** file describes reusable pieces — bodies with named points, parameters with
//! units, elements (bushings, contacts, inclined springs, spring-dampers, rotational
//! spring-dampers), the interfaces it offers to other parts and named postures. A **model**
//! file lists parts (with variable settings and an optional posture) and fixes the DOF order.
//! [`load_model`] reads a model file, composes its parts, applies postures and validates
//! everything, reporting problems as `file:line:column: message`.
//!
//! The result is a [`ResolvedModel`]: geometry in metres, parameters in SI, every element
//! reduced to a translational spring-damper along a fixed axis between two material points,
//! or a rotational one between two bodies. Derivation of the equations of motion lives in
//! `seatdyn-derive`; this crate does no mechanics beyond geometry.

mod decl;
mod error;
mod expr;
mod law_decl;
mod load;
mod schema;
mod units;
pub mod write_edit;

pub use error::{Loc, SpecError};
pub use load::{load_model, load_model_composed, load_model_with};
pub use seatdyn_core::{
    DesignBound, ElementLimit, InputKind, Line, ParamRole, PartRole, SiteTag, WeightingClass,
};
pub use units::{length_factor, param_unit};

/// A parameter after unit conversion.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedParam {
    pub name: String,
    pub role: ParamRole,
    /// Value in SI units.
    pub value: f64,
    pub part: String,
    pub part_role: PartRole,
    pub description: String,
    pub loc: Loc,
}

/// A body in the reference configuration (after the posture, in metres).
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedBody {
    pub name: String,
    pub part: String,
    pub part_role: PartRole,
    pub description: String,
    /// Parameter index of the mass.
    pub mass: usize,
    /// Parameter index of the inertia; `None` for a point mass.
    pub inertia: Option<usize>,
    pub cg: [f64; 2],
    /// Rotation of the body (rad, counter-clockwise) applied by the posture.
    pub orientation: f64,
    /// Named points (including `cg`), positions in metres.
    pub points: Vec<(String, [f64; 2])>,
    /// DOF names, one per entry of `dof_slots`.
    pub dof_names: Vec<String>,
    /// Which coordinates the body has: 0 = x, 1 = z, 2 = θ (ascending).
    pub dof_slots: Vec<usize>,
    pub loc: Loc,
}

/// What an element end is attached to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// The floor: prescribed motion `x0, z0`.
    Ground,
    /// Index into [`ResolvedModel::bodies`].
    Body(usize),
    /// A named base (a ground point moved by its own inputs): index into
    /// [`ResolvedModel::bases`].
    Base(usize),
}

/// One end of a translational element: the material point of `anchor` at `position`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct End {
    pub anchor: Anchor,
    pub position: [f64; 2],
}

/// Geometry of an element in the reference configuration.
#[derive(Clone, Debug, PartialEq)]
pub enum ElementGeometry {
    /// Acts on `axis · (u_a − u_b)`, `axis` a world unit vector.
    Translational { a: End, b: End, axis: [f64; 2] },
    /// Acts on `θ_a − θ_b`.
    Rotational { a: Anchor, b: Anchor },
}

#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedElement {
    pub name: String,
    pub group: String,
    pub part: String,
    pub part_role: PartRole,
    pub geometry: ElementGeometry,
    /// How a translational element's line behaves under finite rotation.
    pub line: Line,
    /// A contact's surface-normal axis (`normal: true`): it can push, not pull.
    pub normal: bool,
    pub weighting: WeightingClass,
    /// Its force: stiffness, damping and nonlinear terms (`stop`, `friction`, `curve`,
    /// `damper_curve`).
    pub law: seatdyn_core::Law,
    pub loc: Loc,
}

impl ResolvedElement {
    /// Parameter index of the stiffness, if the element has a spring.
    pub fn stiffness(&self) -> Option<usize> {
        self.law.k
    }

    /// Parameter index of the damping, if the element has a damper.
    pub fn damping(&self) -> Option<usize> {
        self.law.c
    }

    /// The nonlinear terms of its force.
    pub fn terms(&self) -> &[seatdyn_core::Term] {
        &self.law.terms
    }
}

/// What an ideal joint holds fixed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointKind {
    /// The two points coincide; relative rotation is free.
    Pin,
    /// Relative translation only along `axis` (a world unit vector); relative rotation
    /// locked (a guide) or free (a roller in a slot).
    Slider {
        axis: [f64; 2],
        rotation_locked: bool,
    },
    /// No relative motion.
    Weld,
}

/// An ideal joint between the material point `a` of one body and the coincident material
/// point `b` of another body (or the ground).
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedJoint {
    pub name: String,
    pub part: String,
    pub kind: JointKind,
    pub a: End,
    pub b: End,
    pub loc: Loc,
}

/// A composed, validated model.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedModel {
    pub name: String,
    pub description: String,
    /// The model file.
    pub source: String,
    /// Every file read, the model file first.
    pub files: Vec<String>,
    pub params: Vec<ResolvedParam>,
    pub bodies: Vec<ResolvedBody>,
    pub elements: Vec<ResolvedElement>,
    /// Ideal joints (exact constraints), in part and declaration order.
    pub joints: Vec<ResolvedJoint>,
    /// Explicit DOF order, if the model file gives one (validated to be a permutation).
    pub dof_order: Option<Vec<String>>,
    /// Tagged measurement sites.
    pub sites: Vec<ResolvedSite>,
    /// Deflection limits declared on elements (m).
    pub limits: Vec<ElementLimit>,
    /// Design variables (the model file's, else the parts' in part order).
    pub design: Vec<DesignBound>,
    /// Masses carried rigidly by a body or the ground.
    pub carried: Vec<ResolvedCarried>,
    /// `gravity: true`: the model is linearised about its static equilibrium under gravity.
    pub gravity: bool,
    /// Named bases (moving ground points) that declared inputs move.
    pub bases: Vec<String>,
    /// Declared inputs in declaration order; empty: the default `x0, z0` of the ground.
    pub inputs: Vec<ResolvedInput>,
}

/// A declared input after resolution (metres, world directions).
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedInput {
    pub name: String,
    pub kind: InputKind,
    /// The base a displacement or rotation moves (`Ground` or `Base`), or the body a force
    /// acts on.
    pub anchor: Anchor,
    /// World unit direction (displacement, force); `[0, 0]` for a rotation.
    pub axis: [f64; 2],
    /// Rotation centre, force point, or the base point's position (`[0, 0]` if not given).
    pub position: [f64; 2],
    pub loc: Loc,
}

/// A measurement site: the material point of `anchor` at `position`.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedSite {
    pub tag: SiteTag,
    pub anchor: Anchor,
    pub position: [f64; 2],
    /// For `support_of` sites: the element groups resting on the site's surface.
    pub groups: Vec<String>,
    pub loc: Loc,
}

/// A mass without DOFs of its own, moving with `carrier`.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedCarried {
    pub name: String,
    pub part: String,
    pub part_role: PartRole,
    /// Parameter index of the mass.
    pub mass: usize,
    pub carrier: Anchor,
    pub loc: Loc,
}

impl ResolvedModel {
    pub fn param_index(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p.name == name)
    }
}
