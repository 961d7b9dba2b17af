//! One run of the procedure: the model on the shaker driven by a platform record, the seat
//! channel evaluated against the platform (ISO 10326-1: W_k-weighted r.m.s. of both, SEAT
//! their ratio).
//!
//! A linear model runs through the exact first-order-hold discretisation of its state space
//! ([`crate::ride::Simulator`]); a model with nonlinear laws through [`crate::simulate`]
//! from its static equilibrium under gravity. Either way the record is preceded by a
//! lead-in cut from its own end: the record is periodic, so the measured window starts in
//! the periodic steady state, and the weighting filters have settled too.

use crate::digital::DigitalWeighting;
use crate::metrics::{rms, vdv};
use crate::ride::Simulator;
use crate::simulate::{self, Request as SimRequest};
use crate::weighting::Weighting;
use crate::Error;
use seatdyn_core::{ModelDescription, SiteTag};

/// The longest integration step for a nonlinear run (s), as `simulate` uses.
const MAX_STEP: f64 = 5e-4;

/// A platform (shaker) history: vertical acceleration and displacement at `dt`, and how
/// many samples of lead-in to run before the measured window (taken from the record's end).
#[derive(Clone, Copy, Debug)]
pub struct Platform<'a> {
    pub dt: f64,
    pub accel: &'a [f64],
    pub displacement: &'a [f64],
    pub lead_in: usize,
}

/// What one run measured.
#[derive(Clone, Debug)]
pub struct RunResult {
    /// SEAT as a ratio: `a_w(seat) / a_w(platform)`, both W_k.
    pub seat_value: f64,
    pub a_w_seat_m_s2: f64,
    pub a_w_platform_m_s2: f64,
    /// VDV of the seat channel over the window (m/s^1.75).
    pub vdv_seat_m_s1_75: f64,
    /// The seat channel's unweighted acceleration over the window (m/s²).
    pub seat_accel: Vec<f64>,
}

/// Why a model cannot go on the shaker, if it cannot.
pub fn check_model(desc: &ModelDescription) -> Result<(), Error> {
    if desc.site(SiteTag::SeatPan).is_none() {
        return Err(Error::Invalid(format!(
            "model `{}` tags no `seat_pan` site: the seat test measures SEAT there (docs/spec.md §2.8)",
            desc.name
        )));
    }
    if desc.site(SiteTag::Floor).is_some_and(|s| !s.on_ground()) {
        return Err(Error::Invalid(format!(
            "model `{}` stands on its own vehicle (its `floor` site is on a body): the seat \
             test drives the seat's floor directly on a shaker; test the seat without the vehicle",
            desc.name
        )));
    }
    Ok(())
}

/// The platform displacement with its lead-in, and the same for the acceleration.
fn with_lead_in(p: &Platform) -> Result<(Vec<f64>, Vec<f64>), Error> {
    let n = p.displacement.len();
    if p.accel.len() != n || n < 2 || p.lead_in > n {
        return Err(Error::Invalid(
            "platform record: acceleration and displacement of equal length, lead-in within it"
                .into(),
        ));
    }
    let join = |x: &[f64]| [&x[n - p.lead_in..], x].concat();
    Ok((join(p.displacement), join(p.accel)))
}

/// The seat-pan site's vertical acceleration over lead-in and window.
fn seat_history(
    desc: &ModelDescription,
    params: &[f64],
    dt: f64,
    z: &[f64],
) -> Result<Vec<f64>, Error> {
    if desc.is_nonlinear() {
        let rows = desc.rigid_input(1);
        let inputs = rows
            .iter()
            .map(|r| z.iter().map(|v| r * v).collect())
            .collect();
        let req = SimRequest {
            params,
            gravity: crate::statics::STANDARD_GRAVITY,
            inputs,
            dt,
            substeps: (dt / MAX_STEP).ceil().max(1.0) as usize,
        };
        let out = simulate::simulate(desc, &req)?;
        let i = desc
            .sites
            .iter()
            .position(|s| s.tag == SiteTag::SeatPan)
            .ok_or_else(|| Error::Invalid("no seat_pan site".into()))?;
        return Ok(out.site_accel[i][1].clone());
    }
    let sim = Simulator::new(desc, params, dt)?;
    let k = sim
        .channels()
        .iter()
        .position(|c| c.name == "seat.z")
        .ok_or_else(|| Error::Invalid("no seat.z channel".into()))?;
    let x = vec![0.0; z.len()];
    Ok(sim.run(&x, z)?.accel.swap_remove(k))
}

/// Run `desc` (parameters `params`) on `platform`.
pub fn run(
    desc: &ModelDescription,
    params: &[f64],
    platform: &Platform,
) -> Result<RunResult, Error> {
    check_model(desc)?;
    let (z, a_floor) = with_lead_in(platform)?;
    let seat = seat_history(desc, params, platform.dt, &z)?;
    let fs = 1.0 / platform.dt;
    let weigh = |a: &[f64]| -> Result<Vec<f64>, Error> {
        Ok(DigitalWeighting::new(Weighting::Wk, fs)?.filter_slice(a))
    };
    let l = platform.lead_in;
    let seat_w = weigh(&seat)?;
    let floor_w = weigh(&a_floor)?;
    let a_w_seat = rms(&seat_w[l..]);
    let a_w_platform = rms(&floor_w[l..]);
    if !(a_w_platform > 0.0) || !a_w_seat.is_finite() {
        return Err(Error::Numerical(format!(
            "model `{}`: the run gave a platform a_w of {a_w_platform} and a seat a_w of {a_w_seat} m/s^2",
            desc.name
        )));
    }
    Ok(RunResult {
        seat_value: a_w_seat / a_w_platform,
        a_w_seat_m_s2: a_w_seat,
        a_w_platform_m_s2: a_w_platform,
        vdv_seat_m_s1_75: vdv(&seat_w[l..], fs),
        seat_accel: seat[l..].to_vec(),
    })
}
