//! Derivation of the linearised equations of motion (pure: no I/O).
//!
//! Small-rotation planar kinematics: a point `P` of body `b` (CG `G`) moves by
//!
//! ```text
//! x_P = x_b − (P_z − G_z) θ_b        z_P = z_b + (P_x − G_x) θ_b
//! ```
//!
//! Each element acts on `Δ = n · (u_a − u_b)` (translational, fixed axis `n`) or
//! `Δ = θ_a − θ_b` (rotational), and applies `−(kΔ + cΔ̇)` to end `a` and the reaction to
//! end `b`. Writing `Δ = r·q + s·u` (`u = [x0, z0]` unless the spec declares inputs, see
//! `inputs`) turns every element into one row of the element
//! table; [`derive`] builds that table and the symbolic matrices, whose entries are sums of
//! *(full-precision geometric coefficient × named parameter)*. K and C are `Σ k r rᵀ` and
//! `Σ c r rᵀ`: symmetric for every spec.

use seatdyn_core::{
    Body, CarriedMass, Dof, DofKind, Element, ElementKind, ModelDescription, ModelInput,
    OutputPoint, Param, Site,
};
use seatdyn_spec::{Anchor, ElementGeometry, End, ResolvedElement, ResolvedModel};
use std::collections::BTreeMap;
use std::fmt;

mod constraints;
mod inputs;
mod joint_elements;
mod symbolic;
mod wellposed;
pub use symbolic::{Entry, SymMatrix};
pub use wellposed::{
    free_mode, ill_posed, MAX_DAMPING_RATE, MAX_NATURAL_HZ, PARAM_RANGE, STIFFNESS_SPREAD,
};

/// The derivation's output: the runtime description and the symbolic matrices.
#[derive(Clone, Debug, PartialEq)]
pub struct Derived {
    pub description: ModelDescription,
    pub mass: SymMatrix,
    pub damping: SymMatrix,
    pub stiffness: SymMatrix,
    /// `n × 2m` input matrix `f_c`: the `m` inputs, then their rates (x0, z0, ẋ0, ż0 for
    /// a model that declares no inputs). A force input's entries are constants: terms
    /// with parameter index [`CONSTANT`].
    pub input: SymMatrix,
}

/// A model that is syntactically valid but physically ill-posed.
#[derive(Clone, Debug, PartialEq)]
pub struct DeriveError {
    pub file: String,
    pub message: String,
}

impl fmt::Display for DeriveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.file, self.message)
    }
}

impl std::error::Error for DeriveError {}

/// Sparse displacement row of a point coordinate: `(dof, coef)` for the body's translation
/// and rotation (`usize::MAX` marks a missing rotation DOF).
type PointRow = [(usize, f64); 2];

/// Parameter index of a constant term (a force input's generalised force has no parameter).
pub const CONSTANT: usize = usize::MAX;

/// Geometric coefficients below this are exact zeros spoiled by rounding (e.g. cos 90°).
const ZERO: f64 = 1e-14;

fn clean(x: f64) -> f64 {
    if x.abs() < ZERO {
        0.0
    } else {
        x
    }
}

/// A phase of [`derive_with_progress`], reported as it starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stage {
    /// The element table: each element's `Δ = r·q + s·u`.
    ElementTable,
    /// The symbolic M, C, K and f_c (and the joints' reduction).
    Matrices,
    /// The well-posedness check ([`ill_posed`]) at the spec's values.
    WellPosed,
}

impl fmt::Display for Stage {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Stage::ElementTable => "element table",
            Stage::Matrices => "symbolic matrices",
            Stage::WellPosed => "well-posedness check",
        })
    }
}

/// Derive the element table and the symbolic M, C, K, f_c of a resolved model.
///
/// ```
/// let spec = "model: m\ndescription: one mass on a spring\nparts: [{file: p.yaml}]\n";
/// let part = "part: p\nrole: occupant\nlength_unit: mm\nparameters:\n  m: {value: 2, unit: kg}\n  \
///             k: {value: 800, unit: N/m}\nbodies:\n  - {name: b, mass: m, dofs: [z], \
///             cg: [0, 0]}\nelements:\n  - contact: {name: s, point: b, to: ground, \
///             axes: [{name: z, axis: z, k: k}]}\n";
/// let read = |p: &std::path::Path| Ok(if p.ends_with("p.yaml") { part } else { spec }.to_string());
/// let model = seatdyn_spec::load_model_with("m.yaml".as_ref(), &read).unwrap();
/// let d = seatdyn_derive::derive(&model).unwrap();
/// let k = d.stiffness.eval(&d.description.defaults());
/// assert_eq!(k[(0, 0)], 800.0); // one spring to the ground
/// ```
pub fn derive(model: &ResolvedModel) -> Result<Derived, DeriveError> {
    derive_with_progress(model, &mut |_| {})
}

/// [`derive`], calling `progress` as each [`Stage`] starts: a front end shows it for a
/// large model (a 2000-DOF chain derives in about 50 ms, so only models far beyond the
/// shipped ones take long enough to need it). The library never prints.
pub fn derive_with_progress(
    model: &ResolvedModel,
    progress: &mut dyn FnMut(Stage),
) -> Result<Derived, DeriveError> {
    progress(Stage::ElementTable);
    let order = dof_order(model);
    let n = order.len();
    if n == 0 {
        return Err(DeriveError {
            file: model.source.clone(),
            message: "the model has no bodies".into(),
        });
    }
    let (body_dofs, dofs) = number_dofs(model, &order);
    let model_inputs = inputs::model_inputs(model, &body_dofs);
    let mut description = ModelDescription {
        name: model.name.clone(),
        description: model.description.clone(),
        source: model.source.clone(),
        dofs,
        params: params(model),
        bodies: bodies(model, &body_dofs),
        elements: model
            .elements
            .iter()
            .map(|e| element(model, &body_dofs, &model_inputs, e))
            .collect(),
        points: output_points(model, &body_dofs),
        sites: sites(model, &body_dofs, &model_inputs),
        limits: model.limits.clone(),
        design: model.design.clone(),
        carried: carried(model),
        gravity: model.gravity,
        operating_point: None,
        reduction: None,
        inputs: model_inputs,
    };
    progress(Stage::Matrices);
    let mut mm = mass_terms(&description);
    if !model.joints.is_empty() {
        let (red, kept) =
            constraints::reduction(model, &body_dofs, &description.dofs, &description.inputs)?;
        mm = constraints::project_terms(&mm, &red.t);
        constraints::apply(&mut description, red, &kept);
    }
    let n = description.n_dof();
    let (cm, km, fm) = element_terms(&description);
    inputs::drive_something(model, &description, &fm)?;
    let derived = Derived {
        mass: SymMatrix::from_map(n, n, mm),
        damping: SymMatrix::from_map(n, n, cm),
        stiffness: SymMatrix::from_map(n, n, km),
        input: SymMatrix::from_map(n, 2 * description.n_inputs(), fm),
        description,
    };
    progress(Stage::WellPosed);
    check_well_posed(&derived, &model.source)?;
    Ok(derived)
}

/// The DOF index of each body's coordinate slots (x, z, θ), `None` where it has none.
type BodyDofs = Vec<[Option<usize>; 3]>;

/// Symbolic terms keyed by `(row, column, parameter)`.
type Terms = BTreeMap<(usize, usize, usize), f64>;

/// DOF numbering: the model's explicit order, else bodies in part order; as
/// `(body, slot)` pairs.
fn dof_order(model: &ResolvedModel) -> Vec<(usize, usize)> {
    let natural: Vec<(usize, usize)> = model
        .bodies
        .iter()
        .enumerate()
        .flat_map(|(bi, b)| b.dof_slots.iter().map(move |&k| (bi, k)))
        .collect();
    match &model.dof_order {
        None => natural,
        Some(names) => names
            .iter()
            .map(|n| {
                natural
                    .iter()
                    .copied()
                    .find(|&(bi, k)| dof_name(&model.bodies[bi], k) == n)
                    .expect("spec validated dof_order")
            })
            .collect(),
    }
}

/// Each body's DOF indices and the DOF list, in `order`.
fn number_dofs(model: &ResolvedModel, order: &[(usize, usize)]) -> (BodyDofs, Vec<Dof>) {
    let mut body_dofs = vec![[None; 3]; model.bodies.len()];
    let mut dofs = Vec::with_capacity(order.len());
    for (i, &(bi, k)) in order.iter().enumerate() {
        body_dofs[bi][k] = Some(i);
        let b = &model.bodies[bi];
        dofs.push(Dof {
            name: dof_name(b, k).to_string(),
            body: b.name.clone(),
            kind: [DofKind::X, DofKind::Z, DofKind::Theta][k],
        });
    }
    (body_dofs, dofs)
}

/// The runtime parameters, with their generated field names.
fn params(model: &ResolvedModel) -> Vec<Param> {
    model
        .params
        .iter()
        .map(|p| Param {
            name: p.name.clone(),
            field: p.name.to_ascii_lowercase(),
            role: p.role,
            default: p.value,
            part: p.part.clone(),
            part_role: p.part_role,
            description: p.description.clone(),
        })
        .collect()
}

/// The runtime bodies, with their DOF indices.
fn bodies(model: &ResolvedModel, body_dofs: &BodyDofs) -> Vec<Body> {
    model
        .bodies
        .iter()
        .enumerate()
        .map(|(bi, b)| Body {
            name: b.name.clone(),
            part: b.part.clone(),
            part_role: b.part_role,
            cg: b.cg,
            mass: b.mass,
            inertia: b.inertia,
            dofs: body_dofs[bi],
        })
        .collect()
}

/// Displacement rows of a material point (x and z) of a body; a coordinate the body
/// does not have (a vertical-only mass's x) contributes nothing.
fn point_rows(
    model: &ResolvedModel,
    body_dofs: &BodyDofs,
    bi: usize,
    p: [f64; 2],
) -> (PointRow, PointRow) {
    let b = &model.bodies[bi];
    let d = body_dofs[bi];
    let th = d[2];
    let dx = clean(p[0] - b.cg[0]);
    let dz = clean(p[1] - b.cg[1]);
    let none = usize::MAX;
    let xr = [(d[0].unwrap_or(none), 1.0), (th.unwrap_or(none), -dz)];
    let zr = [(d[1].unwrap_or(none), 1.0), (th.unwrap_or(none), dx)];
    (xr, zr)
}

/// The relative displacement `Δ = r·q + s·u` of a geometry: sparse `r` (zeros dropped)
/// and `s`, one coefficient per input (`u = [x0, z0]` for a model that declares none).
fn geometry_row(
    model: &ResolvedModel,
    body_dofs: &BodyDofs,
    model_inputs: &[ModelInput],
    geometry: &ElementGeometry,
) -> (Vec<(usize, f64)>, Vec<f64>) {
    let mut row: BTreeMap<usize, f64> = BTreeMap::new();
    let mut input = vec![0.0; model_inputs.len()];
    match geometry {
        ElementGeometry::Translational { a, b, axis } => {
            let axis = [clean(axis[0]), clean(axis[1])];
            for (end, sign) in [(a, 1.0), (b, -1.0)] {
                let End { anchor, position } = *end;
                match anchor {
                    Anchor::Ground | Anchor::Base(_) => {
                        let base = inputs::base_name(model, anchor);
                        let [mx, mz] = inputs::base_motion(model_inputs, &base, position);
                        for (j, s) in input.iter_mut().enumerate() {
                            *s += sign * (axis[0] * mx[j] + axis[1] * mz[j]);
                        }
                    }
                    Anchor::Body(bi) => {
                        let (xr, zr) = point_rows(model, body_dofs, bi, position);
                        for (i, v) in xr {
                            if i != usize::MAX {
                                *row.entry(i).or_default() += sign * axis[0] * v;
                            }
                        }
                        for (i, v) in zr {
                            if i != usize::MAX {
                                *row.entry(i).or_default() += sign * axis[1] * v;
                            }
                        }
                    }
                }
            }
        }
        ElementGeometry::Rotational { a, b } => {
            for (anchor, sign) in [(a, 1.0), (b, -1.0)] {
                // A body without a rotation DOF does not rotate (nor does a ground
                // without a rotation input).
                match anchor {
                    Anchor::Body(bi) => {
                        if let Some(th) = body_dofs[*bi][2] {
                            *row.entry(th).or_default() += sign;
                        }
                    }
                    a => {
                        let base = inputs::base_name(model, *a);
                        let rot = inputs::base_rotation(model_inputs, &base);
                        for (s, r) in input.iter_mut().zip(rot) {
                            *s += sign * r;
                        }
                    }
                }
            }
        }
    }
    let dof_row: Vec<(usize, f64)> = row
        .into_iter()
        .map(|(i, v)| (i, clean(v)))
        .filter(|(_, v)| *v != 0.0)
        .collect();
    (dof_row, input.into_iter().map(clean).collect())
}

/// One row of the element table: `Δ = r·q + s·u` of element `e`.
fn element(
    model: &ResolvedModel,
    body_dofs: &BodyDofs,
    model_inputs: &[ModelInput],
    e: &ResolvedElement,
) -> Element {
    let (kind, axis) = match &e.geometry {
        ElementGeometry::Translational { axis, .. } => {
            (ElementKind::Translational, [clean(axis[0]), clean(axis[1])])
        }
        ElementGeometry::Rotational { .. } => (ElementKind::Rotational, [0.0, 0.0]),
    };
    let (dof_row, input_row) = geometry_row(model, body_dofs, model_inputs, &e.geometry);
    Element {
        name: e.name.clone(),
        group: e.group.clone(),
        part: e.part.clone(),
        part_role: e.part_role,
        kind,
        axis,
        weighting: e.weighting,
        dof_row,
        input_row,
        bodies: end_bodies(model, &e.geometry),
        ends: match &e.geometry {
            ElementGeometry::Translational { a, b, .. } => [a.position, b.position],
            ElementGeometry::Rotational { .. } => [[0.0; 2]; 2],
        },
        line: e.line,
        normal: e.normal,
        law: e.law.clone(),
    }
}

/// A point row without missing coordinates and zero coefficients.
fn keep(r: [(usize, f64); 2]) -> Vec<(usize, f64)> {
    r.into_iter()
        .filter(|(i, v)| *i != usize::MAX && *v != 0.0)
        .collect()
}

/// Every named point of every body, with its displacement rows.
fn output_points(model: &ResolvedModel, body_dofs: &BodyDofs) -> Vec<OutputPoint> {
    let mut points = Vec::new();
    for (bi, b) in model.bodies.iter().enumerate() {
        for (pn, p) in &b.points {
            let (xr, zr) = point_rows(model, body_dofs, bi, *p);
            points.push(OutputPoint {
                name: format!("{}.{pn}", b.name),
                body: b.name.clone(),
                position: *p,
                x_row: keep(xr),
                z_row: keep(zr),
            });
        }
    }
    points
}

/// The measurement sites, with their displacement rows.
fn sites(model: &ResolvedModel, body_dofs: &BodyDofs, model_inputs: &[ModelInput]) -> Vec<Site> {
    model
        .sites
        .iter()
        .map(|s| {
            let (body, x_row, z_row, [input_x, input_z]) = match s.anchor {
                Anchor::Body(bi) => {
                    let (xr, zr) = point_rows(model, body_dofs, bi, s.position);
                    let none = [Vec::new(), Vec::new()];
                    (model.bodies[bi].name.clone(), keep(xr), keep(zr), none)
                }
                a => {
                    let base = inputs::base_name(model, a);
                    let motion = inputs::base_motion(model_inputs, &base, s.position);
                    (
                        base,
                        Vec::new(),
                        Vec::new(),
                        motion.map(|v| v.into_iter().map(clean).collect()),
                    )
                }
            };
            Site {
                tag: s.tag,
                body,
                position: s.position,
                x_row,
                z_row,
                input_x,
                input_z,
                groups: s.groups.clone(),
            }
        })
        .collect()
}

/// The masses carried rigidly, by carrier body index.
fn carried(model: &ResolvedModel) -> Vec<CarriedMass> {
    model
        .carried
        .iter()
        .map(|c| CarriedMass {
            name: c.name.clone(),
            part: c.part.clone(),
            part_role: c.part_role,
            mass: c.mass,
            carrier: match c.carrier {
                Anchor::Ground | Anchor::Base(_) => None,
                Anchor::Body(bi) => Some(bi),
            },
        })
        .collect()
}

/// The mass matrix terms: each body's mass (plus the masses it carries) on its
/// translations, its inertia on its rotation.
fn mass_terms(description: &ModelDescription) -> Terms {
    let mut mm = BTreeMap::new();
    for (bi, b) in description.bodies.iter().enumerate() {
        for (slot, d) in b.dofs.iter().enumerate() {
            let Some(i) = d else { continue };
            if slot == 2 {
                if let Some(p) = b.inertia {
                    mm.insert((*i, *i, p), 1.0);
                }
                continue;
            }
            mm.insert((*i, *i, b.mass), 1.0);
            // Masses this body carries rigidly add to its translational inertia.
            for c in description.carried.iter().filter(|c| c.carrier == Some(bi)) {
                *mm.entry((*i, *i, c.mass)).or_insert(0.0) += 1.0;
            }
        }
    }
    mm
}

/// Damping, stiffness and input matrix terms: `Σ c r rᵀ`, `Σ k r rᵀ` and `−Σ (k, c) r sᵀ`.
fn element_terms(description: &ModelDescription) -> (Terms, Terms, Terms) {
    let mut cm = BTreeMap::new();
    let mut km = BTreeMap::new();
    let mut fm = BTreeMap::new();
    let ni = description.n_inputs();
    for e in &description.elements {
        for (param, target, col0) in [(e.stiffness(), &mut km, 0usize), (e.damping(), &mut cm, ni)]
        {
            let Some(p) = param else { continue };
            for &(i, ri) in &e.dof_row {
                for &(j, rj) in &e.dof_row {
                    *target.entry((i, j, p)).or_insert(0.0) += ri * rj;
                }
                for (c, s) in e.input_row.iter().enumerate() {
                    if *s != 0.0 {
                        *fm.entry((i, col0 + c, p)).or_insert(0.0) -= ri * s;
                    }
                }
            }
        }
    }
    for (j, u) in description.inputs.iter().enumerate() {
        for &(i, v) in &u.force_row {
            *fm.entry((i, j, CONSTANT)).or_insert(0.0) += v;
        }
    }
    (cm, km, fm)
}

/// Name of the DOF in coordinate slot `k` (0 = x, 1 = z, 2 = θ) of body `b`.
fn dof_name(b: &seatdyn_spec::ResolvedBody, k: usize) -> &str {
    let i = b
        .dof_slots
        .iter()
        .position(|&s| s == k)
        .expect("slot exists");
    &b.dof_names[i]
}

fn end_bodies(model: &ResolvedModel, g: &ElementGeometry) -> [String; 2] {
    let name = |a: Anchor| inputs::base_name(model, a);
    match g {
        ElementGeometry::Translational { a, b, .. } => [name(a.anchor), name(b.anchor)],
        ElementGeometry::Rotational { a, b } => [name(*a), name(*b)],
    }
}

/// Reject models the runtime could not solve: a free (rigid-body or mechanism) mode makes
/// K singular, and the floor must drive the model.
fn check_well_posed(d: &Derived, file: &str) -> Result<(), DeriveError> {
    let p = d.description.defaults();
    let err = |message: String| DeriveError {
        file: file.to_string(),
        message,
    };
    // A model that nothing connects to the floor always has a free mode, so this one check
    // also covers ungrounded models (and values the solver could not resolve).
    if let Some(f) = ill_posed(&d.description, &p) {
        return Err(err(f));
    }
    Ok(())
}
