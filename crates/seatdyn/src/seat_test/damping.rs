//! The damping test (ISO 7096 / ISO 10326-1): the seat loaded with an inert mass, a sine of
//! constant platform displacement swept through the suspension's resonance, the
//! transmissibility (seat over platform acceleration) at resonance.
//!
//! The sweep is stepped: the tangent model's frequency response locates the resonance
//! first, then each step dwells (a lead-in of at least 4 s or 8 periods, then at least
//! 4 s measured) at frequencies 1/12 octave apart over one octave either side, and the
//! peak is refined by a parabola in log frequency and one more dwell there. The amplitude
//! at each step is the least-squares fit of a sine and cosine at the drive frequency, so
//! the harmonics a stop or friction makes do not count as transmission.

use super::run;
use crate::ride::Simulator;
use crate::simulate::{self, Request as SimRequest};
use crate::system::{LinearSystem, C64};
use crate::Error;
use seatdyn_core::{ModelDescription, SiteTag};
use std::f64::consts::PI;

/// Sample interval of the dwells (s).
const DT: f64 = 1.0 / 1024.0;

/// The result of the damping test.
#[derive(Clone, Debug)]
pub struct DampingTest {
    pub resonance_hz: f64,
    /// Seat over platform acceleration amplitude at resonance.
    pub transmissibility: f64,
    /// Every dwell: frequency (Hz) and transmissibility, by frequency.
    pub curve: Vec<(f64, f64)>,
    /// Platform displacement amplitude (m).
    pub amplitude_m: f64,
}

/// The seat's resonance from the tangent model: the peak of |T| over 0.3-30 Hz, or `None`
/// when the loaded point does not resonate (it rests on the ground, or |T| never exceeds 1
/// above the scan's first frequency).
fn estimate(desc: &ModelDescription, p: &[f64]) -> Option<f64> {
    let site = desc.site(SiteTag::SeatPan)?;
    if site.on_ground() {
        return None;
    }
    let (lin, lp, _) = desc.tangent(p, None);
    let sys = LinearSystem::new(&lin, &lp);
    let u: Vec<C64> = lin
        .rigid_input(1)
        .iter()
        .map(|v| C64::new(*v, 0.0))
        .collect();
    let mut best = (0.0, 0usize, 0.0);
    let n = 400;
    for k in 0..=n {
        let f = 0.3 * 100f64.powf(k as f64 / n as f64);
        let q = sys.solve(2.0 * PI * f, &u)?;
        let z: C64 = site.z_row.iter().map(|&(i, r)| q[i] * r).sum();
        if z.norm() > best.0 {
            best = (z.norm(), k, f);
        }
    }
    (best.1 > 0 && best.0 > 1.0).then_some(best.2)
}

/// The amplitude of the component at `w` (rad/s) of `a` sampled at `DT` from `t0`.
fn amplitude_at(a: &[f64], w: f64, t0: f64) -> f64 {
    let (mut ss, mut cc, mut sc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (k, y) in a.iter().enumerate() {
        let (s, c) = (w * (t0 + k as f64 * DT)).sin_cos();
        ss += s * s;
        cc += c * c;
        sc += s * c;
        ys += y * s;
        yc += y * c;
    }
    let det = ss * cc - sc * sc;
    let bs = (ys * cc - yc * sc) / det;
    let bc = (yc * ss - ys * sc) / det;
    bs.hypot(bc)
}

/// One dwell at `f_hz`: the transmissibility.
fn dwell(
    desc: &ModelDescription,
    p: &[f64],
    linear: Option<&Simulator>,
    f_hz: f64,
    amplitude_m: f64,
) -> Result<f64, Error> {
    let w = 2.0 * PI * f_hz;
    let lead = (4.0f64.max(8.0 / f_hz) / DT).ceil() as usize;
    let window = (4.0f64.max(4.0 / f_hz) / DT).ceil() as usize;
    let z: Vec<f64> = (0..lead + window)
        .map(|k| amplitude_m * (w * k as f64 * DT).sin())
        .collect();
    let seat = match linear {
        Some(sim) => {
            let k = sim
                .channels()
                .iter()
                .position(|c| c.name == "seat.z")
                .ok_or_else(|| Error::Invalid("no seat.z channel".into()))?;
            sim.run(&vec![0.0; z.len()], &z)?.accel.swap_remove(k)
        }
        None => {
            let rows = desc.rigid_input(1);
            let req = SimRequest {
                params: p,
                gravity: crate::statics::STANDARD_GRAVITY,
                inputs: rows
                    .iter()
                    .map(|r| z.iter().map(|v| r * v).collect())
                    .collect(),
                dt: DT,
                substeps: 2,
            };
            let out = simulate::simulate(desc, &req)?;
            let i = desc
                .sites
                .iter()
                .position(|s| s.tag == SiteTag::SeatPan)
                .ok_or_else(|| Error::Invalid("no seat_pan site".into()))?;
            out.site_accel[i][1].clone()
        }
    };
    let a = amplitude_at(&seat[lead..], w, lead as f64 * DT);
    Ok(a / (amplitude_m * w * w))
}

/// The damping test of `desc` (the seat with the inert mass on its seat pan) at platform
/// displacement amplitude `amplitude_m`; `None` when the seat has no resonance to test (a
/// hard seat: the mass rests on the floor).
pub fn damping_test(
    desc: &ModelDescription,
    p: &[f64],
    amplitude_m: f64,
) -> Result<Option<DampingTest>, Error> {
    run::check_model(desc)?;
    if !(amplitude_m > 0.0 && amplitude_m <= 0.5) {
        return Err(Error::Invalid(format!(
            "damping test amplitude {amplitude_m} m: must be positive and at most 0.5 m"
        )));
    }
    let Some(f0) = estimate(desc, p) else {
        return Ok(None);
    };
    let sim = if desc.is_nonlinear() {
        None
    } else {
        Some(Simulator::new(desc, p, DT)?)
    };
    let mut curve = Vec::new();
    for j in -12..=12 {
        let f = f0 * 2f64.powf(j as f64 / 12.0);
        curve.push((f, dwell(desc, p, sim.as_ref(), f, amplitude_m)?));
    }
    let (k, _) = curve
        .iter()
        .enumerate()
        .fold((0, 0.0), |b, (i, c)| if c.1 > b.1 { (i, c.1) } else { b });
    let mut best = curve[k];
    if k > 0 && k + 1 < curve.len() {
        // Parabola through the three points in log f.
        let (y0, y1, y2) = (curve[k - 1].1, curve[k].1, curve[k + 1].1);
        let denom = y0 - 2.0 * y1 + y2;
        if denom < 0.0 {
            let shift = 0.5 * (y0 - y2) / denom;
            let f = curve[k].0 * 2f64.powf(shift / 12.0);
            let t = dwell(desc, p, sim.as_ref(), f, amplitude_m)?;
            curve.push((f, t));
            if t > best.1 {
                best = (f, t);
            }
        }
    }
    curve.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(Some(DampingTest {
        resonance_hz: best.0,
        transmissibility: best.1,
        curve,
        amplitude_m,
    }))
}
