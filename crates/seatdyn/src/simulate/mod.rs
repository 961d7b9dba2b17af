//! Time-domain simulation of a model with nonlinear force laws (end-stops, friction,
//! measured force curves), from its static equilibrium under gravity.
//!
//! Kinematics are the element table's linear rows `Δ_e = r_e·q + s_e·u` (about the drawn
//! reference, as every linear analysis; the practice for seat models), the laws act on
//! each element's deflection and its rate ([`forces`]), gravity acts on every body. The
//! static equilibrium is solved first in the same kinematics ([`equilibrium`]); a stop's
//! gaps are measured from it and friction starts stuck there. [`simulate_large_motion`]
//! integrates the statics' exact finite-rotation kinematics instead, the joints held as
//! constraints (`simulate/large.rs`).
//!
//! The integrator ([`step`]) is the discrete-gradient form of the trapezoidal rule
//! (Gonzalez 1996): implicit, second order, unconditionally stable for the stiff stops, and
//! energy-consistent — over every step the stored energy changes by exactly the input work
//! less the dissipation, so [`Outcome::energy`] balances to the Newton tolerance. Friction
//! is resolved as a set-valued law by an active set per step (stick: the element's
//! deflection held, its force a multiplier bounded by the breakaway force; slip: the
//! sliding force), so a stuck element does not creep. docs/decisions.md says why this and
//! not a library integrator.

mod equations;
mod equilibrium;
mod evaluate;
pub(crate) mod forces;
mod input;
mod large;
mod step;

pub use equations::{equations, ElementEquation, Equations, SiteRows, StopEquation};
pub use evaluate::{evaluate, Evaluation, Metrics};
pub use input::{histories, Excitation};
pub use large::simulate_large_motion;

use crate::Error;
use forces::ElementLaw;
use nalgebra::DMatrix;
use seatdyn_core::{InputKind, ModelDescription};

/// What to simulate: parameters, gravity and one history per model input.
#[derive(Clone, Debug)]
pub struct Request<'a> {
    pub params: &'a [f64],
    /// Gravitational acceleration (m/s², −z); 0 for no weight.
    pub gravity: f64,
    /// One history per input of [`ModelDescription::inputs`] (m, rad or N), sampled at
    /// `dt` from `t = 0`, all the same length; linear between samples.
    pub inputs: Vec<Vec<f64>>,
    /// Output sample interval (s).
    pub dt: f64,
    /// Integration steps per output sample (≥ 1).
    pub substeps: usize,
}

/// A change of state of a nonlinear element.
#[derive(Clone, Debug, PartialEq)]
pub struct Event {
    pub t_s: f64,
    /// Element index in the description.
    pub element: usize,
    pub kind: EventKind,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EventKind {
    /// A stop comes into contact / leaves it.
    StopContact,
    StopRelease,
    /// A friction element sticks / breaks away.
    Stick,
    Slip,
}

impl EventKind {
    pub fn name(self) -> &'static str {
        match self {
            EventKind::StopContact => "stop_contact",
            EventKind::StopRelease => "stop_release",
            EventKind::Stick => "stick",
            EventKind::Slip => "slip",
        }
    }
}

/// The energy account over the run (J): `input = dissipated + stored`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energy {
    /// Work done by the inputs on the model.
    pub input_j: f64,
    /// Dissipated by dampers, stop damping and friction.
    pub dissipated_j: f64,
    /// Change of kinetic, elastic and gravitational energy from the start.
    pub stored_j: f64,
}

/// The time histories of a run, sampled at `dt`.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub dt: f64,
    /// Per DOF: displacement from the static equilibrium (m, rad), and velocity.
    pub q: Vec<Vec<f64>>,
    pub qd: Vec<Vec<f64>>,
    /// Per element: deflection from the static equilibrium (m, rad) and total force (N,
    /// N m; the static preload included, positive as `k Δ`).
    pub deflection: Vec<Vec<f64>>,
    pub force: Vec<Vec<f64>>,
    /// Per site of the description and axis (x, z): absolute acceleration (m/s²).
    pub site_accel: Vec<[Vec<f64>; 2]>,
    /// The default ground's acceleration in x and z (m/s²; zero for a model with named
    /// inputs).
    pub ground_accel: [Vec<f64>; 2],
    /// Static equilibrium: DOF displacements from the reference and element deflections.
    pub q_static: Vec<f64>,
    pub deflection_static: Vec<f64>,
    pub events: Vec<Event>,
    pub energy: Energy,
}

/// The model prepared for stepping.
pub(crate) struct Model<'a> {
    pub desc: &'a ModelDescription,
    pub laws: Vec<ElementLaw>,
    pub m: DMatrix<f64>,
    /// Gravity load (N, N m) on the DOFs.
    pub w: Vec<f64>,
    /// Per input: its generalised force row (force inputs) or `None` (through `s`).
    pub force_rows: Vec<Option<Vec<(usize, f64)>>>,
}

impl Model<'_> {
    /// Each element with its law, by index: the loop every step's assembly runs.
    pub fn element_laws(
        &self,
    ) -> impl Iterator<Item = (usize, (&seatdyn_core::Element, &ElementLaw))> + '_ {
        self.desc.elements.iter().zip(&self.laws).enumerate()
    }

    /// Element deflections at DOFs `q` and inputs `u`.
    pub fn deflections(&self, q: &[f64], u: &[f64]) -> Vec<f64> {
        self.desc
            .elements
            .iter()
            .map(|e| {
                let mut d: f64 = e.dof_row.iter().map(|&(i, r)| r * q[i]).sum();
                for (j, s) in e.input_row.iter().enumerate() {
                    if self.force_rows[j].is_none() {
                        d += s * u[j];
                    }
                }
                d
            })
            .collect()
    }

    /// The generalised force of the force inputs at `u`.
    pub fn input_force(&self, u: &[f64], out: &mut [f64]) {
        for (j, row) in self.force_rows.iter().enumerate() {
            for &(i, v) in row.iter().flatten() {
                out[i] += v * u[j];
            }
        }
    }
}

/// Simulate `desc` under `req`: the static equilibrium, then the motion from it.
pub fn simulate(desc: &ModelDescription, req: &Request) -> Result<Outcome, Error> {
    check(desc, req)?;
    let n_in = desc.n_inputs();
    let force_rows = desc
        .inputs
        .iter()
        .map(|u| (u.kind == InputKind::Force).then(|| u.force_row.clone()))
        .collect();
    let mut model = Model {
        desc,
        laws: Vec::new(),
        m: desc.mass_matrix(req.params),
        w: desc.gravity_load(req.params, req.gravity),
        force_rows,
    };
    let u0: Vec<f64> = (0..n_in).map(|j| req.inputs[j][0]).collect();
    let (q_static, d_static) = equilibrium::solve(desc, &model, req.params, &u0)?;
    model.laws = desc
        .elements
        .iter()
        .zip(&d_static)
        .map(|(e, d)| ElementLaw::new(e, req.params, *d))
        .collect();
    step::run(&model, req, q_static, d_static)
}

fn check(desc: &ModelDescription, req: &Request) -> Result<(), Error> {
    if desc.operating_point.is_some() {
        return Err(Error::Invalid(format!(
            "model `{}` is linearised about its loaded equilibrium; simulate takes the model \
             about its drawn reference and solves the equilibrium itself (run it without \
             --gravity and without `gravity: true`)",
            desc.name
        )));
    }
    if req.params.len() != desc.params.len() {
        return Err(Error::Invalid(format!(
            "{} parameters given, the model has {}",
            req.params.len(),
            desc.params.len()
        )));
    }
    if !(req.dt > 0.0 && req.dt.is_finite()) || req.substeps == 0 {
        return Err(Error::Invalid(format!(
            "the output step must be positive and the substeps at least 1, got {} s and {}",
            req.dt, req.substeps
        )));
    }
    if !(req.gravity >= 0.0 && req.gravity.is_finite()) {
        return Err(Error::Invalid(format!(
            "gravity {} m/s^2: must be finite and not negative",
            req.gravity
        )));
    }
    let n = req.inputs.first().map_or(0, |h| h.len());
    if req.inputs.len() != desc.n_inputs() || n < 2 || req.inputs.iter().any(|h| h.len() != n) {
        return Err(Error::Invalid(format!(
            "simulate needs one history per model input ({}), at least two samples each and \
             all the same length",
            desc.n_inputs()
        )));
    }
    if req.inputs.iter().flatten().any(|x| !x.is_finite()) {
        return Err(Error::Invalid(
            "an input history holds a non-finite value".into(),
        ));
    }
    Ok(())
}
