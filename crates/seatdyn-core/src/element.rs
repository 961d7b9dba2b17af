//! One row of the element table: an element's line of action (`Δ = r·q + s·u`, its ends and
//! how its line turns) and its force law.

use crate::{Law, PartRole, Term, WeightingClass};

/// Whether an element acts on a translation along an axis or on a relative rotation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ElementKind {
    Translational,
    Rotational,
}

/// How a translational element's line of action behaves when the bodies rotate by finite
/// angles (the nonlinear statics, `seatdyn::statics`). The linear model about the reference
/// is the same for every choice; the static equilibrium under gravity and the geometric
/// stiffness are not. docs/spec.md §2.6 gives the choice of each element kind and why.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum Line {
    /// `axis` stays fixed in the world: `Δ = n · (p_a − p_b) − n · (P_a − P_b)` (bushing
    /// axes, inclined springs; rotational elements, which have no line).
    #[default]
    World,
    /// `axis` turns with the body at the second (`to`) end, the surface a contact rests on:
    /// `n = R(θ_b) n₀` (fixed where that end is the ground or a body without rotation).
    WithTo,
    /// The line between the two end points (spring-damper): `Δ = L₀ − |p_b − p_a|`.
    EndToEnd,
}

impl Line {
    pub fn name(self) -> &'static str {
        match self {
            Line::World => "world",
            Line::WithTo => "with_to",
            Line::EndToEnd => "end_to_end",
        }
    }
}

/// One spring/damper of the model with the linear map to its relative displacement.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// Unique name, e.g. `J1.x`, `c3.h3`, `v5`.
    pub name: String,
    /// The spec element it came from (a bushing yields several elements).
    pub group: String,
    /// Part that declares it (provenance only).
    pub part: String,
    /// Role of the declaring part: selects damper sets (the occupant's absorbed power).
    pub part_role: PartRole,
    pub kind: ElementKind,
    /// World direction of the element axis in the reference configuration (unit vector;
    /// `[0, 0]` for rotational elements).
    pub axis: [f64; 2],
    pub weighting: WeightingClass,
    /// Sparse row `r_e`: `(dof index, coefficient)`.
    pub dof_row: Vec<(usize, f64)>,
    /// `s_e`: the coefficient of each input of [`ModelDescription::inputs`] (of `x0` and
    /// `z0` for a model that declares none).
    pub input_row: Vec<f64>,
    /// Bodies at the two ends (`ground` for the floor); the first is the body the spec
    /// element is declared on (bushing `at`, contact `point`, `from`), to which reports
    /// attribute the element's absorbed power.
    pub bodies: [String; 2],
    /// Reference positions (m) of the material points at the two ends (`[0, 0]` for
    /// rotational elements): with the bodies' CGs, the geometry of the nonlinear statics.
    pub ends: [[f64; 2]; 2],
    /// How the line of action behaves under finite rotation.
    pub line: Line,
    /// A contact axis declared the surface normal (`normal: true`), its axis pointing from
    /// the surface to the point resting on it: it can push but not pull, so the statics
    /// warn when it ends up in tension.
    pub normal: bool,
    /// The force along the line: `k Δ + c Δ̇` and any nonlinear terms ([`Law`]).
    pub law: Law,
}

impl Element {
    /// Whether the element's force is `k Δ + c Δ̇` alone.
    pub fn is_linear(&self) -> bool {
        self.law.is_linear()
    }

    /// Parameter index of the stiffness, if the element has a spring ([`Law::k`]).
    pub fn stiffness(&self) -> Option<usize> {
        self.law.k
    }

    /// Parameter index of the damping, if the element has a damper ([`Law::c`]).
    pub fn damping(&self) -> Option<usize> {
        self.law.c
    }

    /// The nonlinear terms of the force ([`Law::terms`]); empty for a linear element.
    pub fn terms(&self) -> &[Term] {
        &self.law.terms
    }

    /// `r_e` as a dense vector of length `n`.
    pub fn dense_row(&self, n: usize) -> Vec<f64> {
        let mut r = vec![0.0; n];
        for &(i, v) in &self.dof_row {
            r[i] += v;
        }
        r
    }
}
