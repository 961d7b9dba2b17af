//! The equations a simulation integrates, as plain numbers: what another solver needs to
//! integrate the same model (`bench/simulate_peer.py` runs SciPy's `solve_ivp` on them).
//!
//! `M q̈ = w + Σ_force-inputs f u − Σ_e r_e F_e(Δ_e, Δ̇_e)`, `Δ_e = r_e·q + s_e·u` (the
//! displacement inputs), `q` from the drawn reference; `F_e` is the element's linear
//! `k Δ + c Δ̇` plus its laws with their parameters read, a stop's contact deflections
//! already absolute (the static equilibrium plus the gaps, as the integrator holds them).

use super::forces::ElementLaw;
use super::{equilibrium, Model, Request};
use crate::Error;
use nalgebra::DMatrix;
use seatdyn_core::{InputKind, ModelDescription, Term};

/// One element of [`Equations`].
#[derive(Clone, Debug)]
pub struct ElementEquation {
    pub name: String,
    /// `r_e` (dof index, coefficient) and `s_e` (per input; force inputs' entries unused).
    pub dof_row: Vec<(usize, f64)>,
    pub input_row: Vec<f64>,
    /// Linear stiffness and damping (0 where absent).
    pub k: f64,
    pub c: f64,
    /// Force–deflection and force–rate tables (monotone cubic, Fritsch–Carlson slopes,
    /// linear beyond the ends), as the spec gave them in SI and the element's sign.
    pub curve: Option<(Vec<f64>, Vec<f64>)>,
    pub damper_curve: Option<(Vec<f64>, Vec<f64>)>,
    /// Stop: contact deflections (absolute), stiffness, exponent, damping.
    pub stop: Option<StopEquation>,
    /// Friction: sliding force, breakaway force, Stribeck velocity.
    pub friction: Option<[f64; 3]>,
}

#[derive(Clone, Copy, Debug)]
pub struct StopEquation {
    pub lower: f64,
    pub upper: f64,
    pub k: f64,
    pub exponent: f64,
    pub c: f64,
    /// The reference penetration `p₀` of `F = (p/p₀)ⁿ (k p₀ + c ṗ)`.
    pub reference: f64,
}

/// A site by its tag name, with the x and z rows of its displacement in the DOFs.
#[derive(Clone, Debug)]
pub struct SiteRows {
    pub tag: String,
    pub x_row: Vec<(usize, f64)>,
    pub z_row: Vec<(usize, f64)>,
}

/// The model and its inputs as one simulation sees them.
#[derive(Clone, Debug)]
pub struct Equations {
    pub dof: Vec<String>,
    pub inputs: Vec<String>,
    pub mass: DMatrix<f64>,
    /// Gravity load on the DOFs (N, N m).
    pub gravity_load: Vec<f64>,
    /// Per input: its generalised force row (a force input) or `None` (a displacement).
    pub force_rows: Vec<Option<Vec<(usize, f64)>>>,
    pub elements: Vec<ElementEquation>,
    /// The static equilibrium the run starts from (at rest).
    pub q_static: Vec<f64>,
    pub sites: Vec<SiteRows>,
    /// The input histories, sampled at `dt` (linear between samples).
    pub dt: f64,
    pub histories: Vec<Vec<f64>>,
}

/// The equations `simulate(desc, req)` integrates.
pub fn equations(desc: &ModelDescription, req: &Request) -> Result<Equations, Error> {
    super::check(desc, req)?;
    let force_rows: Vec<_> = desc
        .inputs
        .iter()
        .map(|u| (u.kind == InputKind::Force).then(|| u.force_row.clone()))
        .collect();
    let model = Model {
        desc,
        laws: Vec::new(),
        m: desc.mass_matrix(req.params),
        w: desc.gravity_load(req.params, req.gravity),
        force_rows: force_rows.clone(),
    };
    let u0: Vec<f64> = req.inputs.iter().map(|h| h[0]).collect();
    let (q_static, d_static) = equilibrium::solve(desc, &model, req.params, &u0)?;
    let elements = desc
        .elements
        .iter()
        .zip(&d_static)
        .map(|(e, d)| {
            let l = ElementLaw::new(e, req.params, *d);
            let table = |name: &str| {
                e.terms().iter().find_map(|law| match law {
                    Term::Curve { deflection, force } if name == "curve" => {
                        Some((deflection.clone(), force.clone()))
                    }
                    Term::DamperCurve { velocity, force } if name == "damper_curve" => {
                        Some((velocity.clone(), force.clone()))
                    }
                    _ => None,
                })
            };
            ElementEquation {
                name: e.name.clone(),
                dof_row: e.dof_row.clone(),
                input_row: e.input_row.clone(),
                k: l.k,
                c: l.c,
                curve: table("curve"),
                damper_curve: table("damper_curve"),
                stop: l.stop.map(|s| StopEquation {
                    lower: s.lower,
                    upper: s.upper,
                    k: s.k,
                    exponent: s.exponent,
                    c: s.c,
                    reference: seatdyn_core::STOP_REFERENCE,
                }),
                friction: l
                    .friction
                    .map(|f| [f.kinetic, f.breakaway, f.stribeck_velocity]),
            }
        })
        .collect();
    Ok(Equations {
        dof: desc.dofs.iter().map(|d| d.name.clone()).collect(),
        inputs: desc.inputs.iter().map(|u| u.name.clone()).collect(),
        mass: model.m,
        gravity_load: model.w,
        force_rows,
        elements,
        q_static,
        sites: desc
            .sites
            .iter()
            .map(|s| SiteRows {
                tag: s.tag.name().to_string(),
                x_row: s.x_row.clone(),
                z_row: s.z_row.clone(),
            })
            .collect(),
        dt: req.dt,
        histories: req.inputs.clone(),
    })
}
