//! The linear model vocabulary shared by every stage of seatdyn.
//!
//! A [`ModelDescription`] is what the derivation produces and what the generated model
//! modules and the runtime consume: named degrees of freedom, named physical parameters,
//! the mass terms and — the heart of it — the **element table**. Every spring/damper of
//! the model is one [`Element`] whose relative displacement is a linear function of the
//! DOFs and the prescribed inputs `u` ([`ModelDescription::inputs`]; the floor's `[x0, z0]`
//! for a model that declares none),
//!
//! ```text
//! Δ_e = r_e · q + s_e · u
//! ```
//!
//! so its force is `k Δ_e + c Δ̇_e` and its generalised force is `−r_eᵀ (k Δ_e + c Δ̇_e)`.
//! Assembling the element table gives the thesis's `M q̈ + C q̇ + K q = f_c X0` with
//! `X0 = [x0, z0, ẋ0, ż0]`:
//!
//! ```text
//! K = Σ k_e r_e r_eᵀ      C = Σ c_e r_e r_eᵀ
//! f_c[:, 0..2] = −Σ k_e r_e s_eᵀ      f_c[:, 2..4] = −Σ c_e r_e s_eᵀ
//! ```
//!
//! which is symmetric by construction for any topology. With `m` named inputs `f_c` is
//! `n × 2m`, `[−Σ k r sᵀ + F | −Σ c r sᵀ]`, `F` the generalised forces of force inputs. The same table gives the runtime
//! per-element forces and absorbed power without one formula per damper.

use nalgebra::DMatrix;

mod assemble;
mod element;
mod inputs;
mod law;
mod roles;
mod softest;
pub mod sparse;
mod sparse_order;
pub mod suggest;
pub use element::{Element, ElementKind, Line};
pub use inputs::{channel_name, derivative_name, derivative_of, InputKind, ModelInput, INPUTS};
pub use law::{Law, Linearised, Table, Term, STOP_REFERENCE};
pub use roles::{ParamRole, PartRole, SiteTag, WeightingClass};
pub use softest::SoftestMode;

/// A tagged measurement site: a material point whose motion is a channel.
#[derive(Clone, Debug, PartialEq)]
pub struct Site {
    pub tag: SiteTag,
    /// Body the point belongs to (`ground` for the prescribed floor input).
    pub body: String,
    /// Position in the reference configuration (m).
    pub position: [f64; 2],
    /// Sparse rows giving the point's x and z displacement from the DOFs (empty on the
    /// ground, whose motion is the input `x0, z0`).
    pub x_row: Vec<(usize, f64)>,
    pub z_row: Vec<(usize, f64)>,
    /// On a (moving) ground: the point's x and z displacement per unit of each input
    /// (`[1, 0]` and `[0, 1]` for the default ground); empty on a body.
    pub input_x: Vec<f64>,
    pub input_z: Vec<f64>,
    /// Element groups that rest on the site's surface (`support_of`): together they carry
    /// the seat-pan force of apparent mass. Empty for a point site.
    pub groups: Vec<String>,
}

impl Site {
    /// Whether the site moves with the prescribed inputs rather than with DOFs.
    pub fn on_ground(&self) -> bool {
        !self.input_x.is_empty() || self.body == GROUND
    }
}

/// Name of the ground in element ends and sites.
pub const GROUND: &str = "ground";

/// Design limits on one element's relative displacement (m), declared by the seat part.
#[derive(Clone, Debug, PartialEq)]
pub struct ElementLimit {
    pub element: String,
    /// Largest static deflection under the weight of every mass.
    pub static_m: Option<f64>,
    /// Largest dynamic travel amplitude under the excitation.
    pub travel_m: Option<f64>,
}

/// A declared design variable: a stiffness or damping parameter and its search bounds (SI).
#[derive(Clone, Debug, PartialEq)]
pub struct DesignBound {
    pub param: String,
    pub lower: f64,
    pub upper: f64,
}

/// A mass that moves rigidly with another body or the ground (a literature model's
/// "mass in rigid contact with the seat"): it adds to its carrier's translational inertia
/// and weight but has no DOFs of its own.
#[derive(Clone, Debug, PartialEq)]
pub struct CarriedMass {
    pub name: String,
    pub part: String,
    pub part_role: PartRole,
    /// Parameter index of the mass.
    pub mass: usize,
    /// Body index of the carrier; `None` for the ground (moves with the input).
    pub carrier: Option<usize>,
}

/// A named physical parameter: stays a run-time input, with the spec's default in SI.
#[derive(Clone, Debug, PartialEq)]
pub struct Param {
    /// Name as written in the spec (thesis notation, e.g. `K_h1`).
    pub name: String,
    /// Rust field name in generated code (e.g. `k_h1`).
    pub field: String,
    pub role: ParamRole,
    /// Default value in SI units.
    pub default: f64,
    /// Part (spec file) that declares it (provenance only; analysis uses `part_role`).
    pub part: String,
    /// Role of the declaring part.
    pub part_role: PartRole,
    pub description: String,
}

/// Which coordinate of a body a DOF is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DofKind {
    X,
    Z,
    Theta,
}

/// One generalised coordinate: absolute displacement (m) or rotation (rad) of a body's CG.
#[derive(Clone, Debug, PartialEq)]
pub struct Dof {
    pub name: String,
    pub body: String,
    pub kind: DofKind,
}

/// A rigid body (or point mass) of the model; its DOFs sit at its CG.
#[derive(Clone, Debug, PartialEq)]
pub struct Body {
    pub name: String,
    pub part: String,
    pub part_role: PartRole,
    /// CG position in the reference configuration (m), after any posture transform.
    pub cg: [f64; 2],
    /// Parameter index of the mass.
    pub mass: usize,
    /// Parameter index of the inertia about the CG; `None` for a point mass (x, z only).
    pub inertia: Option<usize>,
    /// DOF indices of x, z and (if any) θ.
    pub dofs: [Option<usize>; 3],
}

/// The linear model's operating point when it is linearised about a loaded static
/// equilibrium rather than the drawn reference (`seatdyn::statics::linearise`).
#[derive(Clone, Debug, PartialEq)]
pub struct OperatingPoint {
    /// Gravitational acceleration (m/s², acting in −z) the equilibrium carries.
    pub g: f64,
    /// Displacement of every DOF at the equilibrium from the reference (m, rad).
    pub q_static: Vec<f64>,
    /// The parameter vector the equilibrium was solved for.
    pub params: Vec<f64>,
    /// Geometric stiffness `Σ F_e ∂²Δ_e/∂q²` of the preloaded elements, `n × n`, added to K.
    pub k_geo: DMatrix<f64>,
    /// `−Σ F_e ∂²Δ_e/∂q∂[x0, z0]`, `n × 2`, added to the first two columns of `f_c`.
    pub f_geo: DMatrix<f64>,
}

/// A named material point whose absolute motion can be an output.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputPoint {
    /// `body.point`, e.g. `head.cg`, `torso.c3`.
    pub name: String,
    pub body: String,
    /// Position in the reference configuration (m).
    pub position: [f64; 2],
    /// Sparse rows giving the point's x and z displacement from the DOFs.
    pub x_row: Vec<(usize, f64)>,
    pub z_row: Vec<(usize, f64)>,
}

/// The assembled numeric matrices of `M q̈ + C q̇ + K q = f_c X0`, SI units.
#[derive(Clone, Debug, PartialEq)]
pub struct Matrices {
    pub m: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub k: DMatrix<f64>,
    /// `n × 2m` for `m` inputs: displacement (or force) columns, then rate columns; for a
    /// model that declares no inputs `n × 4`, columns following [`INPUTS`].
    pub f_c: DMatrix<f64>,
}

/// Ideal joints (exact constraints) reduce the bodies' coordinates to independent ones:
/// `q_full = T q`. The bodies' `dofs` index `full_dofs`; everything else of the
/// description (element rows, points, sites, `dofs`) is already in the reduced
/// coordinates `q`, so only the mass matrix and the weight need `T`.
#[derive(Clone, Debug, PartialEq)]
pub struct Reduction {
    /// Every body coordinate before the constraints (x, z, θ of each body).
    pub full_dofs: Vec<Dof>,
    /// Row `i` of `T`: full coordinate `i` as `(reduced DOF, coefficient)` pairs.
    pub t: Vec<Vec<(usize, f64)>>,
    /// The joints' conditions in their exact form, for finite motion (the statics): each
    /// a geometric element over the full coordinates (bodies' `dofs`) whose deflection the
    /// joint holds at zero — a pin's world x and z, a slider's across-the-slide axis turning
    /// with its `to` body (`Line::WithTo`), a relative rotation. Named `<joint>.<what>`;
    /// no stiffness. `T` is their linearisation at the reference.
    pub joints: Vec<Element>,
}

/// Everything the runtime needs about one linear model.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelDescription {
    pub name: String,
    /// One-line description from the spec.
    pub description: String,
    /// Spec file the model came from (for provenance in reports).
    pub source: String,
    pub dofs: Vec<Dof>,
    pub params: Vec<Param>,
    pub bodies: Vec<Body>,
    pub elements: Vec<Element>,
    pub points: Vec<OutputPoint>,
    /// Tagged measurement sites (at most one per tag).
    pub sites: Vec<Site>,
    /// Limits the seat parts declare on their elements.
    pub limits: Vec<ElementLimit>,
    /// Declared design variables, in declaration order.
    pub design: Vec<DesignBound>,
    /// Masses carried rigidly by a body or the ground.
    pub carried: Vec<CarriedMass>,
    /// The spec asks for the linear model about the static equilibrium under gravity
    /// (`gravity: true` in the model file).
    pub gravity: bool,
    /// Set when this description has been linearised about a loaded equilibrium: the
    /// element rows are then the gradients there, and K and f_c gain the geometric terms.
    pub operating_point: Option<OperatingPoint>,
    /// The constraint reduction `q_full = T q` of a model with ideal joints; `None` when
    /// the DOFs are the bodies' own coordinates.
    pub reduction: Option<Reduction>,
    /// The prescribed inputs, in `f_c` column order ([`ModelInput::defaults`] unless the
    /// spec declares some).
    pub inputs: Vec<ModelInput>,
}

impl ModelDescription {
    pub fn n_dof(&self) -> usize {
        self.dofs.len()
    }

    /// Default parameter vector (SI), in `params` order.
    pub fn defaults(&self) -> Vec<f64> {
        self.params.iter().map(|p| p.default).collect()
    }

    pub fn param_index(&self, name: &str) -> Option<usize> {
        self.params
            .iter()
            .position(|p| p.name == name || p.field == name)
    }

    pub fn dof_index(&self, name: &str) -> Option<usize> {
        self.dofs.iter().position(|d| d.name == name)
    }

    /// Number of prescribed inputs `m` (`f_c` has `2m` columns).
    pub fn n_inputs(&self) -> usize {
        self.inputs.len()
    }

    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.inputs.iter().position(|u| u.name == name)
    }

    /// Names of the `2m` columns of `f_c`: the inputs, then their rates (`x0, z0, x0_dot,
    /// z0_dot` for a model that declares none; `NAME_dot` otherwise).
    pub fn input_columns(&self) -> Vec<String> {
        if self.inputs == ModelInput::defaults() {
            return INPUTS.iter().map(|s| s.to_string()).collect();
        }
        let names = self.inputs.iter().map(|u| u.name.clone());
        let rates = self.inputs.iter().map(|u| derivative_name(&u.name));
        names.chain(rates).collect()
    }

    /// The input vector that moves every ground rigidly by a unit along world x
    /// (`axis = 0`) or z (`axis = 1`): ±1 on each displacement input along that axis (−1
    /// for one declared along −x or −z), 0 elsewhere. For a model that declares no inputs,
    /// `x0` or `z0` alone; for two axle inputs, both tied together.
    pub fn rigid_input(&self, axis: usize) -> Vec<f64> {
        self.inputs
            .iter()
            .map(|u| match u.kind {
                InputKind::Displacement if u.axis[1 - axis] == 0.0 => u.axis[axis],
                _ => 0.0,
            })
            .collect()
    }

    /// The model driven by its grounds moving rigidly together in world x and z: the two
    /// default inputs `x0, z0`, every element's `s` projected on [`Self::rigid_input`]
    /// (rotation and force inputs are held at zero). A model that declares no inputs is
    /// returned unchanged. Analyses defined per floor axis (the thesis's x0 and z0, the
    /// optimiser, apparent mass) run on this view.
    pub fn rigid_axes(&self) -> ModelDescription {
        if self.inputs == ModelInput::defaults() {
            return self.clone();
        }
        let r = [self.rigid_input(0), self.rigid_input(1)];
        let proj = |s: &[f64]| -> Vec<f64> {
            r.iter()
                .map(|rj| s.iter().zip(rj).map(|(a, b)| a * b).sum())
                .collect()
        };
        let mut d = self.clone();
        for e in &mut d.elements {
            e.input_row = proj(&e.input_row);
        }
        for s in &mut d.sites {
            if !s.input_x.is_empty() {
                s.input_x = proj(&s.input_x);
                s.input_z = proj(&s.input_z);
            }
        }
        d.inputs = ModelInput::defaults();
        d
    }

    /// Whether any element has a nonlinear force law.
    pub fn is_nonlinear(&self) -> bool {
        self.elements.iter().any(|e| !e.is_linear())
    }

    pub fn element_index(&self, name: &str) -> Option<usize> {
        self.elements.iter().position(|e| e.name == name)
    }

    pub fn point(&self, name: &str) -> Option<&OutputPoint> {
        self.points.iter().find(|p| p.name == name)
    }

    /// The site with this tag, if the spec declares one.
    pub fn site(&self, tag: SiteTag) -> Option<&Site> {
        self.sites.iter().find(|s| s.tag == tag)
    }

    /// Whether any element belongs to a part of this role.
    pub fn has_role(&self, role: PartRole) -> bool {
        self.elements.iter().any(|e| e.part_role == role)
    }

    pub fn body_index(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }
}
