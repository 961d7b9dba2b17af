//! Ride on a real road: random floor or road input, ISO 2631-1 evaluation.
//!
//! Frequency domain: response PSDs `S_y(f) = |H_x(f)|² S_x0(f) + |H_z(f)|² S_z0(f)` for
//! independent fore-aft and vertical inputs, weighted r.m.s. `a_w² = ∫ |W(f)|² S_a(f) df`
//! (ISO 2631-1 / thesis eq. 1.3), vibration total values and absorbed power
//! `P = Σ c ∫ ω² S_Δ(f) df`. Time domain: the state space discretised exactly for inputs
//! linear over each step (first-order hold, one matrix exponential of an augmented matrix;
//! the system is stiff, with poles down to about −3300 s⁻¹), then the digital ISO
//! weightings and the clause 6 metrics.
//!
//! Measurement locations are the spec's tagged sites (`seat_pan`, `backrest`, `feet`): the
//! material point each site names, so a seat written only in YAML gets the same channels.
//!
//! # Example
//!
//! The seat-pan weighted acceleration on an ISO 8608 class C road at 60 km/h, with the floor
//! moving as the road (no vehicle):
//!
//! ```
//! use seatdyn::ride::{random_grid, spectrum, RandomInput};
//! use seatdyn::road::{RoadClass, RoadPsd};
//!
//! let d = seatdyn_models::case3_21::description();
//! let road = RoadPsd::class(RoadClass::parse("C").unwrap());
//! let (z, x) = (|f: f64| road.temporal(f, 60.0 / 3.6), |_: f64| 0.0);
//! let r = spectrum(&d, &d.defaults(), &RandomInput { x0: &x, z0: &z }, &random_grid(400)).unwrap();
//! let seat_z = r.channels.iter().position(|c| c.name == "seat.z").unwrap();
//! assert!(r.a_w[seat_z] > 0.0);
//! // SEAT: the suspended seat isolates vertically.
//! assert!(r.seat_value_percent()[1].unwrap() < 100.0);
//! ```

use crate::error::Error;
use crate::frf::{FrfSolver, Input};
use crate::power::{element_delta, DamperSet};
use crate::system::{LinearSystem, C64};
use nalgebra::DMatrix;
use seatdyn_core::{ModelDescription, Site, SiteTag};
use seatdyn_signal::digital::DigitalWeighting;
use seatdyn_signal::iso2631::{multiplying_factor, Axis, Location, Purpose};
use seatdyn_signal::weighting::Weighting;
use std::f64::consts::PI;

pub use crate::wheels::{road_spectrum, wheel_delays};

/// Where a measurement location's motion comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Motion {
    /// The prescribed input (x0, z0).
    Ground,
    /// A point on a ground that named inputs move: its x and z displacement per unit of
    /// each input.
    Inputs { x: Vec<f64>, z: Vec<f64> },
    /// A material point: sparse rows of its x and z displacement over the DOFs.
    Point {
        x: Vec<(usize, f64)>,
        z: Vec<(usize, f64)>,
    },
}

impl Motion {
    fn of(site: &Site) -> Motion {
        let default =
            site.input_x.is_empty() || (site.input_x == [1.0, 0.0] && site.input_z == [0.0, 1.0]);
        if site.on_ground() && default {
            Motion::Ground
        } else if site.on_ground() {
            Motion::Inputs {
                x: site.input_x.clone(),
                z: site.input_z.clone(),
            }
        } else {
            Motion::Point {
                x: site.x_row.clone(),
                z: site.z_row.clone(),
            }
        }
    }

    /// The DOF row of one axis (0 = x, 1 = z); `None` on the ground.
    pub fn row(&self, axis: usize) -> Option<&[(usize, f64)]> {
        match self {
            Motion::Ground | Motion::Inputs { .. } => None,
            Motion::Point { x, z } => Some(if axis == 0 { x } else { z }),
        }
    }

    /// On the ground: the motion along `axis` per unit of each input (`x0`, `z0` for the
    /// default ground); `None` on a body.
    pub fn input_row(&self, axis: usize) -> Option<Vec<f64>> {
        match self {
            Motion::Ground => Some(if axis == 0 {
                vec![1.0, 0.0]
            } else {
                vec![0.0, 1.0]
            }),
            Motion::Inputs { x, z } => Some(if axis == 0 { x.clone() } else { z.clone() }),
            Motion::Point { .. } => None,
        }
    }
}

/// One ISO 2631-1 measurement channel.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    /// e.g. `seat.z`.
    pub name: String,
    pub location: Location,
    pub motion: Motion,
    /// 0 = x, 1 = z.
    pub axis: usize,
    pub weighting: Weighting,
    /// Comfort multiplying factor (clause 8.2).
    pub k_comfort: f64,
    /// Health multiplying factor (clause 7.2), seat surface only.
    pub k_health: Option<f64>,
}

/// Why a model cannot be evaluated on a ride.
#[derive(Clone, Debug, PartialEq)]
pub enum RideError {
    /// The spec tags no seat-pan site, so there is nowhere to put the seat accelerometer.
    NoSeatPan { model: String },
    /// Anything else (bad settings, numerical failure).
    Other(String),
}

impl std::fmt::Display for RideError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RideError::NoSeatPan { model } => write!(
                f,
                "model `{model}` tags no `seat_pan` site: add `sites: {{seat_pan: {{support_of: \
                 <the occupant's seat contact>}}}}` to the occupant's part file (docs/spec.md, Sites)"
            ),
            RideError::Other(m) => f.write_str(m),
        }
    }
}

impl From<String> for RideError {
    fn from(s: String) -> Self {
        RideError::Other(s)
    }
}

impl From<RideError> for String {
    fn from(e: RideError) -> Self {
        e.to_string()
    }
}

/// The seated channels ISO 2631-1 evaluates in the sagittal plane, from the spec's sites:
/// seat x, z (required); backrest x and feet x, z where the spec tags them (no y: the model
/// is planar).
pub fn channels(desc: &ModelDescription) -> Result<Vec<Channel>, RideError> {
    let seat = desc
        .site(SiteTag::SeatPan)
        .ok_or_else(|| RideError::NoSeatPan {
            model: desc.name.clone(),
        })?;
    let mut wanted = vec![
        ("seat.x", Location::SeatSurface, seat, 0),
        ("seat.z", Location::SeatSurface, seat, 1),
    ];
    if let Some(back) = desc.site(SiteTag::Backrest) {
        wanted.push(("backrest.x", Location::Backrest, back, 0));
    }
    if let Some(feet) = desc.site(SiteTag::Feet) {
        wanted.push(("feet.x", Location::Feet, feet, 0));
        wanted.push(("feet.z", Location::Feet, feet, 1));
    }
    let mut out = Vec::new();
    for (name, loc, site, axis) in wanted {
        let ax = if axis == 0 { Axis::X } else { Axis::Z };
        let comfort = multiplying_factor(Purpose::Comfort, loc, ax)
            .ok_or_else(|| format!("no comfort factor for {name}"))?;
        let health = multiplying_factor(Purpose::Health, loc, ax).map(|f| f.k);
        out.push(Channel {
            name: name.to_string(),
            location: loc,
            motion: Motion::of(site),
            axis,
            weighting: comfort.weighting,
            k_comfort: comfort.k,
            k_health: health,
        });
    }
    Ok(out)
}

/// One-sided displacement PSDs (m²/Hz) of the two inputs as functions of frequency.
pub struct RandomInput<'a> {
    pub x0: &'a dyn Fn(f64) -> f64,
    pub z0: &'a dyn Fn(f64) -> f64,
}

/// Frequency-domain evaluation of one model on one random input.
#[derive(Clone, Debug)]
pub struct RideSpectrum {
    pub freq_hz: Vec<f64>,
    pub channels: Vec<Channel>,
    /// Per channel: unweighted acceleration PSD ((m/s²)²/Hz).
    pub accel_psd: Vec<Vec<f64>>,
    /// Per channel: frequency-weighted r.m.s. acceleration (m/s²).
    pub a_w: Vec<f64>,
    /// Per channel: unweighted r.m.s. acceleration (m/s²).
    pub a_rms: Vec<f64>,
    /// Comfort vibration total value (clause 8.2): √Σ (k a_w)².
    pub vtv: f64,
    /// Health: the largest k·a_w on the seat surface (clause 7.2.3).
    pub health_a_w: f64,
    /// Mean absorbed power of the occupant's translational dampers (W), unweighted.
    pub absorbed_power_w: f64,
    /// Per DOF: r.m.s. displacement (m or rad) and r.m.s. acceleration (m/s² or rad/s²).
    pub dof_rms: Vec<(f64, f64)>,
    /// Frequency-weighted r.m.s. acceleration of the floor under the seat (the `floor`
    /// site, else the input), x and z, with the seat channels' weightings (W_d, W_k).
    pub floor_a_w: [f64; 2],
}

impl RideSpectrum {
    /// SEAT value (ISO 10326-1) per axis, x and z, in %: the seat-surface weighted r.m.s.
    /// over the floor's with the same weighting. `None` where the floor does not move.
    pub fn seat_value_percent(&self) -> [Option<f64>; 2] {
        seat_values(&self.channels, &self.a_w, self.floor_a_w)
    }
}

/// SEAT per axis from the seat channels' a_w and the floor's (same weighting).
pub fn seat_values(channels: &[Channel], a_w: &[f64], floor_a_w: [f64; 2]) -> [Option<f64>; 2] {
    let mut out = [None, None];
    for (c, a) in channels.iter().zip(a_w) {
        if c.location == Location::SeatSurface && floor_a_w[c.axis] > 0.0 {
            out[c.axis] = Some(100.0 * a / floor_a_w[c.axis]);
        }
    }
    out
}

/// Log-spaced grid for random-vibration integrals: 0.05–100 Hz, `n` points.
pub fn random_grid(n: usize) -> Vec<f64> {
    let (a, b) = (0.05f64.ln(), 100f64.ln());
    (0..n)
        .map(|i| (a + (b - a) * i as f64 / (n - 1).max(1) as f64).exp())
        .collect()
}

fn trapz(f: &[f64], y: &[f64]) -> f64 {
    f.windows(2)
        .zip(y.windows(2))
        .map(|(x, v)| 0.5 * (v[0] + v[1]) * (x[1] - x[0]))
        .sum()
}

/// Acceleration PSD ((m/s²)²/Hz) of a motion along `axis` under independent sources
/// `Σ_k |G_k|² S_k`, from each source's DOF responses (or its ground motion on the ground).
fn motion_accel_psd(motion: &Motion, axis: usize, grid: &[f64], src: &[Source]) -> Vec<f64> {
    let zero = C64::new(0.0, 0.0);
    (0..grid.len())
        .map(|j| {
            let w4 = (2.0 * PI * grid[j]).powi(4);
            let sum = src.iter().fold(0.0, |acc, sk| {
                let g = match (motion, motion.row(axis)) {
                    (Motion::Inputs { x, z }, _) => {
                        let c = if axis == 0 { x } else { z };
                        c.iter().zip(&sk.u[j]).fold(zero, |g, (c, u)| g + u * *c)
                    }
                    (_, None) => sk.ground[axis],
                    (_, Some(row)) => row.iter().fold(zero, |g, &(d, k)| g + sk.h[(d, j)] * k),
                };
                acc + g.norm_sqr() * sk.s[j]
            });
            w4 * sum
        })
        .collect()
}

/// Response PSDs, weighted accelerations, vibration total value and absorbed power.
///
/// The two spectra drive the floor axes: a model with named inputs moves them together
/// ([`ModelDescription::rigid_axes`]); [`road_spectrum`] gives the wheelbase delay.
pub fn spectrum(
    desc: &ModelDescription,
    p: &[f64],
    input: &RandomInput,
    grid: &[f64],
) -> Result<RideSpectrum, Error> {
    let rigid = desc.rigid_axes();
    let desc = &rigid;
    let sys = LinearSystem::new(desc, p);
    let solver = FrfSolver::for_grid(&sys, grid.len());
    let mut r = solver.sweep_many(grid, &[Input::x0(), Input::z0()]);
    let hz = r.pop().unwrap();
    let hx = r.pop().unwrap();
    let sx: Vec<f64> = grid.iter().map(|f| (input.x0)(*f).max(0.0)).collect();
    let sz: Vec<f64> = grid.iter().map(|f| (input.z0)(*f).max(0.0)).collect();
    let one = C64::new(1.0, 0.0);
    let zero = C64::new(0.0, 0.0);
    let sources = [
        Source {
            h: hx,
            s: sx,
            u: vec![Input::x0().u; grid.len()],
            ground: [one, zero],
        },
        Source {
            h: hz,
            s: sz,
            u: vec![Input::z0().u; grid.len()],
            ground: [zero, one],
        },
    ];
    spectrum_of_sources(desc, p, &sources, grid)
}

/// One independent random source: the DOF responses to it (`n × grid`), its displacement
/// PSD, the input amplitudes it drives at each frequency, and how it moves the ground (x, z).
pub(crate) struct Source {
    pub h: DMatrix<C64>,
    pub s: Vec<f64>,
    pub u: Vec<Vec<C64>>,
    pub ground: [C64; 2],
}

/// Channels, weighted accelerations and absorbed power under independent sources (their
/// PSDs add; each one may drive several inputs coherently).
pub(crate) fn spectrum_of_sources(
    desc: &ModelDescription,
    p: &[f64],
    src: &[Source],
    grid: &[f64],
) -> Result<RideSpectrum, Error> {
    let ch = channels(desc)?;
    let n = desc.n_dof();
    let mut accel_psd = Vec::new();
    let mut a_w = Vec::new();
    let mut a_rms = Vec::new();
    for c in &ch {
        let psd = motion_accel_psd(&c.motion, c.axis, grid, src);
        let weighted: Vec<f64> = psd
            .iter()
            .zip(grid)
            .map(|(s, f)| s * c.weighting.magnitude_squared(*f))
            .collect();
        a_w.push(trapz(grid, &weighted).sqrt());
        a_rms.push(trapz(grid, &psd).sqrt());
        accel_psd.push(psd);
    }
    let vtv = ch
        .iter()
        .zip(&a_w)
        .map(|(c, a)| (c.k_comfort * a).powi(2))
        .sum::<f64>()
        .sqrt();
    let health_a_w = ch
        .iter()
        .zip(&a_w)
        .filter_map(|(c, a)| c.k_health.map(|k| k * a))
        .fold(0.0, f64::max);
    // Absorbed power: Σ_e c_e ∫ ω² Σ_k |Δ_k|² S_k df over the thesis's dampers.
    let mut integrand = vec![0.0; grid.len()];
    let set = DamperSet::Thesis;
    let mut q = vec![vec![C64::new(0.0, 0.0); n]; src.len()];
    for (j, f) in grid.iter().enumerate() {
        let w2 = (2.0 * PI * f).powi(2);
        for (qk, sk) in q.iter_mut().zip(src) {
            for i in 0..n {
                qk[i] = sk.h[(i, j)];
            }
        }
        for e in desc.elements.iter().filter(|e| set.selects(e)) {
            let c = p[e.damping.unwrap()];
            let sum = q.iter().zip(src).fold(0.0, |acc, (qk, sk)| {
                acc + element_delta(e, qk, &sk.u[j]).norm_sqr() * sk.s[j]
            });
            integrand[j] += c * w2 * sum;
        }
    }
    let floor = desc
        .site(SiteTag::Floor)
        .map(Motion::of)
        .unwrap_or(Motion::Ground);
    let mut floor_a_w = [0.0; 2];
    for c in ch.iter().filter(|c| c.location == Location::SeatSurface) {
        let psd: Vec<f64> = motion_accel_psd(&floor, c.axis, grid, src)
            .iter()
            .zip(grid)
            .map(|(s, f)| s * c.weighting.magnitude_squared(*f))
            .collect();
        floor_a_w[c.axis] = trapz(grid, &psd).sqrt();
    }
    let dof_rms = (0..n)
        .map(|i| {
            let disp: Vec<f64> = (0..grid.len())
                .map(|j| {
                    src.iter()
                        .fold(0.0, |acc, sk| acc + sk.h[(i, j)].norm_sqr() * sk.s[j])
                })
                .collect();
            let acc: Vec<f64> = disp
                .iter()
                .zip(grid)
                .map(|(s, f)| s * (2.0 * PI * f).powi(4))
                .collect();
            (trapz(grid, &disp).sqrt(), trapz(grid, &acc).sqrt())
        })
        .collect();
    Ok(RideSpectrum {
        dof_rms,
        freq_hz: grid.to_vec(),
        channels: ch,
        accel_psd,
        a_w,
        a_rms,
        vtv,
        health_a_w,
        absorbed_power_w: trapz(grid, &integrand),
        floor_a_w,
    })
}

/// First-order-hold discretisation of the state space and the channel outputs: exact for
/// inputs linear over each step (see [`Simulator::new`]).
pub struct Simulator {
    n2: usize,
    /// Column-major Φ (2n × 2n) and Γ (2n × 2m) of the first-order-hold discretisation:
    /// columns for the input u and for its rate over the step.
    phi: Vec<f64>,
    gamma: Vec<f64>,
    /// Number of inputs `m`.
    ni: usize,
    /// Per channel: output row over the state (2n) and over the input (2m), giving the
    /// acceleration `(A y + B u)` of the DOF, or the ground's motion per input.
    out: Vec<ChannelOut>,
    channels: Vec<Channel>,
    /// Thesis dampers: damping coefficient and the rows giving Δ̇ = r·q̇ + s·u̇.
    dampers: Vec<DamperRate>,
    /// `K⁻¹ f_k`: the static displacement per unit input (n × m), to start a
    /// record in equilibrium with its first input sample rather than with a step.
    statics: DMatrix<f64>,
    pub dt: f64,
}

/// A damper's coefficient and the rows of its rate `Δ̇ = r·y + s·u̇` over the state.
type DamperRate = (f64, Vec<(usize, f64)>, Vec<f64>);

/// Time-domain results of [`Simulator::run`].
#[derive(Clone, Debug)]
pub struct History {
    /// Per channel: unweighted acceleration (m/s²).
    pub accel: Vec<Vec<f64>>,
    /// Mean absorbed power of the thesis's dampers over the record (W), `Σ c ⟨Δ̇²⟩`.
    pub absorbed_power_w: f64,
}

impl Simulator {
    /// The simulator of the floor axes: `x0`, `z0` histories (named inputs move together,
    /// [`ModelDescription::rigid_axes`]).
    pub fn new(desc: &ModelDescription, p: &[f64], dt: f64) -> Result<Self, Error> {
        Simulator::with_inputs(&desc.rigid_axes(), p, dt)
    }

    /// The simulator of every input of `desc` ([`Simulator::run_inputs`] takes one history
    /// per input, in [`ModelDescription::inputs`] order).
    pub fn with_inputs(desc: &ModelDescription, p: &[f64], dt: f64) -> Result<Self, Error> {
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(Error::from(format!("time step must be positive, got {dt}")));
        }
        let ch = channels(desc)?;
        let sys = LinearSystem::new(desc, p);
        let ss = sys.state_space();
        let n2 = 2 * sys.n;
        let ni = sys.n_inputs();
        // The floor enters with its rate (ẏ = A y + B0 u + B1 u̇: dampers to the floor), so a
        // zero-order hold on u and u̇ would be inconsistent within a step. A first-order hold
        // is exact for inputs linear over each step, with u̇ = (u_{k+1} − u_k)/dt constant:
        // the augmented state [y; u; w], u̇ = w, ẇ = 0 gives
        // exp([[A, B0, B1], [0, 0, I], [0, 0, 0]] dt) = [[Φ, Γu, Γw], …] and
        // y_{k+1} = Φ y_k + Γu u_k + Γw (u_{k+1} − u_k)/dt.
        let b0 = ss.b.columns(0, ni).into_owned();
        let b1 = ss.b.columns(ni, ni).into_owned();
        let m = n2 + 2 * ni;
        let mut aug = DMatrix::zeros(m, m);
        aug.view_mut((0, 0), (n2, n2)).copy_from(&(&ss.a * dt));
        aug.view_mut((0, n2), (n2, ni)).copy_from(&(&b0 * dt));
        aug.view_mut((0, n2 + ni), (n2, ni)).copy_from(&(&b1 * dt));
        for j in 0..ni {
            aug[(n2 + j, n2 + ni + j)] = dt;
        }
        let e = aug.exp();
        if !e.iter().all(|x| x.is_finite()) {
            return Err(Error::Numerical(
                "matrix exponential did not converge".into(),
            ));
        }
        let phi: Vec<f64> = e.view((0, 0), (n2, n2)).iter().copied().collect();
        // Γ (2n × 2m): columns for u (x0, z0) then w (ẋ0, ż0 over the step).
        let gamma: Vec<f64> = e.view((0, n2), (n2, 2 * ni)).iter().copied().collect();
        let n = sys.n;
        let out = ch
            .iter()
            .map(|c| match c.motion.row(c.axis) {
                Some(row) => {
                    let mut a = vec![0.0; n2];
                    let mut b = vec![0.0; 2 * ni];
                    for &(d, k) in row {
                        for (o, v) in a.iter_mut().zip(ss.a.row(n + d).iter()) {
                            *o += v * k;
                        }
                        for (o, v) in b.iter_mut().zip(ss.b.row(n + d).iter()) {
                            *o += v * k;
                        }
                    }
                    ChannelOut::State(a, b)
                }
                None => ChannelOut::Input(c.motion.input_row(c.axis).unwrap_or_default()),
            })
            .collect();
        let dampers = desc
            .elements
            .iter()
            .filter(|e| DamperSet::Thesis.selects(e))
            .map(|e| {
                (
                    p[e.damping.unwrap()],
                    e.dof_row.iter().map(|(i, c)| (n + i, *c)).collect(),
                    e.input_row.clone(),
                )
            })
            .collect();
        let statics = sys
            .k
            .clone()
            .lu()
            .solve(&sys.fk)
            .ok_or_else(|| Error::Numerical("singular stiffness matrix".into()))?;
        Ok(Simulator {
            n2,
            ni,
            phi,
            gamma,
            out,
            channels: ch,
            dampers,
            statics,
            dt,
        })
    }

    pub fn channels(&self) -> &[Channel] {
        &self.channels
    }

    /// Simulate floor/road displacement histories `x0`, `z0` (m, sampled at `dt`, same
    /// length) from rest: each channel's acceleration and the dampers' absorbed power.
    pub fn run(&self, x0: &[f64], z0: &[f64]) -> Result<History, Error> {
        if x0.len() != z0.len() {
            return Err(Error::from("x0 and z0 histories differ in length"));
        }
        self.run_inputs(&[x0, z0])
    }

    /// Simulate one displacement (or force) history per input (sampled at `dt`, same
    /// length), from static equilibrium with the first samples.
    pub fn run_inputs(&self, u_hist: &[&[f64]]) -> Result<History, Error> {
        let ni = self.ni;
        if u_hist.len() != ni {
            return Err(Error::from(format!(
                "the model has {ni} inputs, but {} histories were given",
                u_hist.len()
            )));
        }
        let n = u_hist.first().map_or(0, |h| h.len());
        if u_hist.iter().any(|h| h.len() != n) {
            return Err(Error::from("input histories differ in length"));
        }
        let n2 = self.n2;
        let dt = self.dt;
        let vel = |s: &[f64], k: usize| -> f64 {
            if n < 2 {
                0.0
            } else if k == 0 {
                (s[1] - s[0]) / dt
            } else if k == n - 1 {
                (s[n - 1] - s[n - 2]) / dt
            } else {
                (s[k + 1] - s[k - 1]) / (2.0 * dt)
            }
        };
        let acc = |s: &[f64], k: usize| -> f64 {
            if n < 3 || k == 0 || k == n - 1 {
                0.0
            } else {
                (s[k + 1] - 2.0 * s[k] + s[k - 1]) / (dt * dt)
            }
        };
        // Start in static equilibrium with the first input sample, at rest.
        let mut y = vec![0.0; n2];
        if n > 0 {
            for (i, yi) in y.iter_mut().enumerate().take(n2 / 2) {
                *yi = (0..ni).fold(0.0, |a, j| a + self.statics[(i, j)] * u_hist[j][0]);
            }
        }
        let mut next = vec![0.0; n2];
        let mut outs = vec![Vec::with_capacity(n); self.channels.len()];
        let mut energy = 0.0;
        let mut u = vec![0.0; 2 * ni];
        let mut hold = vec![0.0; 2 * ni];
        for k in 0..n {
            for j in 0..ni {
                u[j] = u_hist[j][k];
                u[ni + j] = vel(u_hist[j], k);
            }
            for (ci, o) in self.out.iter().enumerate() {
                let a = match o {
                    ChannelOut::Input(c) => c.iter().zip(u_hist).fold(0.0, |a, (c, h)| {
                        a + if *c == 0.0 { 0.0 } else { c * acc(h, k) }
                    }),
                    ChannelOut::State(ra, rb) => {
                        let mut s = 0.0;
                        for i in 0..n2 {
                            s += ra[i] * y[i];
                        }
                        for i in 0..2 * ni {
                            s += rb[i] * u[i];
                        }
                        s
                    }
                };
                outs[ci].push(a);
            }
            for (c, row, sr) in &self.dampers {
                let mut d = sr.iter().zip(&u[ni..]).fold(0.0, |a, (s, v)| a + s * v);
                for (i, r) in row {
                    d += y[*i] * r;
                }
                energy += c * d * d;
            }
            // y ← Φ y + Γ u (column-major axpy form, vectorises).
            next.iter_mut().for_each(|v| *v = 0.0);
            for j in 0..n2 {
                let yj = y[j];
                let col = &self.phi[j * n2..(j + 1) * n2];
                for i in 0..n2 {
                    next[i] += col[i] * yj;
                }
            }
            // First-order hold: the input and its slope over [k, k+1].
            for j in 0..ni {
                hold[j] = u[j];
                hold[ni + j] = if k + 1 < n {
                    (u_hist[j][k + 1] - u_hist[j][k]) / dt
                } else {
                    0.0
                };
            }
            for (j, uj) in hold.iter().enumerate() {
                let col = &self.gamma[j * n2..(j + 1) * n2];
                for i in 0..n2 {
                    next[i] += col[i] * uj;
                }
            }
            std::mem::swap(&mut y, &mut next);
        }
        Ok(History {
            accel: outs,
            absorbed_power_w: if n > 0 { energy / n as f64 } else { 0.0 },
        })
    }
}

/// How a channel's acceleration is formed: from the state and the inputs (a point on a
/// body), or from the inputs alone (a point on a ground), per unit of each input.
enum ChannelOut {
    State(Vec<f64>, Vec<f64>),
    Input(Vec<f64>),
}

/// Weight a channel's acceleration history with its ISO 2631-1 digital filter.
pub fn weight_history(c: &Channel, a: &[f64], fs_hz: f64) -> Result<Vec<f64>, Error> {
    let mut f = DigitalWeighting::new(c.weighting, fs_hz)?;
    Ok(f.filter_slice(a))
}
