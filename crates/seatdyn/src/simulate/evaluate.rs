//! A simulation's figures: ISO 2631-1 values of the seat and floor channels, SEAT, the
//! occupant's absorbed power and each element's peak travel.

use super::Outcome;
use crate::metrics::summarize;
use crate::power::DamperSet;
use crate::ride::{channels, seat_values, weight_history, Channel};
use crate::Error;
use seatdyn_core::{ModelDescription, SiteTag};

/// ISO 2631-1 figures of one weighted channel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Metrics {
    /// Weighted r.m.s. (m/s²).
    pub a_w: f64,
    /// Vibration dose value (m/s^1.75).
    pub vdv: f64,
    /// Maximum transient vibration value, τ = 1 s (m/s²).
    pub mtvv: f64,
    /// Peak over r.m.s.; 0 for a channel that does not move.
    pub crest_factor: f64,
}

/// The figures of a run.
#[derive(Clone, Debug)]
pub struct Evaluation {
    /// The seated channels (`seat.z`, …) and the floor under the seat (`floor.x`,
    /// `floor.z`, weighted as the seat channel of that axis), in order.
    pub channels: Vec<(String, Metrics)>,
    /// SEAT per seat axis (`seat.x`, `seat.z`), where the floor moves on that axis.
    pub seat_value_percent: Vec<(String, f64)>,
    /// Largest |deflection| from the static equilibrium, per element (m, rad).
    pub peak_travel: Vec<f64>,
    /// Mean power absorbed by the occupant's translational dampers (W), `⟨Σ c Δ̇²⟩`.
    pub absorbed_power_w: f64,
}

/// Evaluate `out` of `desc` (parameters `p`).
pub fn evaluate(desc: &ModelDescription, p: &[f64], out: &Outcome) -> Result<Evaluation, Error> {
    let fs = 1.0 / out.dt;
    let ch = channels(desc)?;
    let mut figures = Vec::new();
    let mut a_w = Vec::new();
    for c in &ch {
        let a = site_channel(desc, out, c)?;
        let m = metrics(c, &a, fs)?;
        a_w.push(m.a_w);
        figures.push((c.name.clone(), m));
    }
    let floor = floor_accel(desc, out);
    let mut floor_a_w = [0.0; 2];
    for c in ch.iter().filter(|c| c.name.starts_with("seat.")) {
        let m = metrics(c, &floor[c.axis], fs)?;
        floor_a_w[c.axis] = m.a_w;
        figures.push((format!("floor.{}", axis_name(c.axis)), m));
    }
    let seat = seat_values(&ch, &a_w, floor_a_w);
    let seat_value_percent = (0..2)
        .filter_map(|ax| seat[ax].map(|v| (format!("seat.{}", axis_name(ax)), v)))
        .collect();
    let peak_travel = out
        .deflection
        .iter()
        .map(|d| d.iter().fold(0.0f64, |m, x| m.max(x.abs())))
        .collect();
    Ok(Evaluation {
        channels: figures,
        seat_value_percent,
        peak_travel,
        absorbed_power_w: absorbed_power(desc, p, out),
    })
}

fn axis_name(axis: usize) -> &'static str {
    if axis == 0 {
        "x"
    } else {
        "z"
    }
}

fn metrics(c: &Channel, a: &[f64], fs: f64) -> Result<Metrics, Error> {
    let aw = weight_history(c, a, fs)?;
    let s = summarize(&aw, fs)?;
    Ok(Metrics {
        a_w: s.a_w,
        vdv: s.vdv,
        mtvv: s.mtvv,
        // A channel that does not move (a DOF-less axis) has no crest factor: 0, not NaN.
        crest_factor: if s.crest_factor.is_finite() {
            s.crest_factor
        } else {
            0.0
        },
    })
}

/// The acceleration history of the site a channel is placed at.
fn site_channel(desc: &ModelDescription, out: &Outcome, c: &Channel) -> Result<Vec<f64>, Error> {
    let tag = match c.location {
        crate::iso2631::Location::SeatSurface => SiteTag::SeatPan,
        crate::iso2631::Location::Backrest => SiteTag::Backrest,
        crate::iso2631::Location::Feet => SiteTag::Feet,
    };
    let i = desc
        .sites
        .iter()
        .position(|s| s.tag == tag)
        .ok_or_else(|| {
            Error::Invalid(format!("no `{}` site for channel {}", tag.name(), c.name))
        })?;
    Ok(out.site_accel[i][c.axis].clone())
}

/// The floor under the seat: the site tagged `floor`, or the prescribed ground motion.
fn floor_accel(desc: &ModelDescription, out: &Outcome) -> [Vec<f64>; 2] {
    if let Some(i) = desc.sites.iter().position(|s| s.tag == SiteTag::Floor) {
        return out.site_accel[i].clone();
    }
    // No floor site: the seat stands on the prescribed ground.
    out.ground_accel.clone()
}

/// `⟨Σ c Δ̇²⟩` of the occupant's translational dampers, rates by central differences.
fn absorbed_power(desc: &ModelDescription, p: &[f64], out: &Outcome) -> f64 {
    let n = out.q.first().map_or(0, |q| q.len());
    if n < 3 {
        return 0.0;
    }
    let mut sum = 0.0;
    for (e, d) in desc.elements.iter().zip(&out.deflection) {
        if !DamperSet::Thesis.selects(e) {
            continue;
        }
        let c = e.damping().map_or(0.0, |i| p[i]);
        for k in 1..n - 1 {
            let rate = (d[k + 1] - d[k - 1]) / (2.0 * out.dt);
            sum += c * rate * rate;
        }
    }
    sum / (n - 2) as f64
}
