//! Ride in the frequency domain: response PSDs of every channel under independent random
//! sources, their weighted r.m.s., the vibration total value, the SEAT value and the
//! absorbed power.

use super::channel::{channels, Channel, Motion};
use crate::error::Error;
use crate::frf::{FrfSolver, Input};
use crate::power::{element_delta, DamperSet};
use crate::system::{LinearSystem, C64};
use nalgebra::DMatrix;
use seatdyn_core::{ModelDescription, SiteTag};
use seatdyn_signal::iso2631::Location;
use std::f64::consts::PI;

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
            let c = p[e.damping().unwrap()];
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
