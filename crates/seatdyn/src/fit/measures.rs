//! Error measures between a model's curve and a target, as used in the biodynamics
//! literature to judge a lumped model against measured data: the normalised r.m.s. error
//! of the magnitude and of the complex difference, and the differences of the primary
//! resonance (peak frequency and peak value of the magnitude).

use super::response::Probe;
use super::Target;
use crate::error::{Error, Result};
use crate::system::C64;
use seatdyn_core::ModelDescription;

/// How far a model's curve is from a target.
#[derive(Clone, Debug, PartialEq)]
pub struct Comparison {
    pub name: String,
    /// The headline error: `nrmse_complex` when the target has a phase, else
    /// `nrmse_magnitude`.
    pub nrmse: f64,
    /// `√(Σ (|H_m| − |H_t|)² / Σ |H_t|²)`.
    pub nrmse_magnitude: f64,
    /// `√(Σ |H_m − H_t|² / Σ |H_t|²)`; `None` when the target has no phase.
    pub nrmse_complex: Option<f64>,
    /// Frequency (Hz) and value of the largest magnitude (parabola through the grid's
    /// maximum and its neighbours).
    pub peak_hz_model: f64,
    pub peak_hz_target: f64,
    pub peak_model: f64,
    pub peak_target: f64,
}

/// Frequency and magnitude of the largest `|h|`, refined by the parabola through the
/// grid maximum and its two neighbours (the grid point itself at an end).
pub fn peak(freq_hz: &[f64], h: &[C64]) -> (f64, f64) {
    let m: Vec<f64> = h.iter().map(|z| z.norm()).collect();
    let mut i = 0;
    for j in 1..m.len() {
        if m[j] > m[i] {
            i = j;
        }
    }
    if i == 0 || i + 1 >= m.len() {
        return (freq_hz[i], m[i]);
    }
    let (x0, x1, x2) = (freq_hz[i - 1], freq_hz[i], freq_hz[i + 1]);
    let (y0, y1, y2) = (m[i - 1], m[i], m[i + 1]);
    // Newton form: y = y0 + d01 (x − x0) + a (x − x0)(x − x1).
    let d01 = (y1 - y0) / (x1 - x0);
    let d12 = (y2 - y1) / (x2 - x1);
    let a = (d12 - d01) / (x2 - x0);
    if !(a < 0.0) {
        return (x1, y1);
    }
    let xv = (0.5 * (x0 + x1) - d01 / (2.0 * a)).clamp(x0, x2);
    let yv = y0 + d01 * (xv - x0) + a * (xv - x0) * (xv - x1);
    (xv, yv.max(y1))
}

/// The error measures of `model` (on the target's grid) against `target`.
pub fn measures(target: &Target, model: &[C64]) -> Comparison {
    let t2: f64 = target.value.iter().map(|z| z.norm_sqr()).sum();
    let t2 = t2.max(f64::MIN_POSITIVE);
    let mag: f64 = model
        .iter()
        .zip(&target.value)
        .map(|(m, t)| (m.norm() - t.norm()).powi(2))
        .sum();
    let cplx: f64 = model
        .iter()
        .zip(&target.value)
        .map(|(m, t)| (m - t).norm_sqr())
        .sum();
    let nrmse_magnitude = (mag / t2).sqrt();
    let nrmse_complex = target.has_phase.then(|| (cplx / t2).sqrt());
    let (peak_hz_model, peak_model) = peak(&target.freq_hz, model);
    let (peak_hz_target, peak_target) = peak(&target.freq_hz, &target.value);
    Comparison {
        name: target.name.clone(),
        nrmse: nrmse_complex.unwrap_or(nrmse_magnitude),
        nrmse_magnitude,
        nrmse_complex,
        peak_hz_model,
        peak_hz_target,
        peak_model,
        peak_target,
    }
}

/// A model's curve against a target: the measures and the model's curve on the target's
/// grid (for an overlay figure).
#[derive(Clone, Debug)]
pub struct Compared {
    pub comparison: Comparison,
    pub model: Vec<C64>,
}

/// Compare the model at parameters `p` with each target.
pub fn compare(desc: &ModelDescription, p: &[f64], targets: &[Target]) -> Result<Vec<Compared>> {
    if targets.is_empty() {
        return Err(Error::Invalid("no target to compare with".into()));
    }
    targets
        .iter()
        .map(|t| {
            t.check()?;
            let model = Probe::new(desc, t.quantity)?.response(p, &t.freq_hz)?;
            Ok(Compared {
                comparison: measures(t, &model),
                model,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fit::Quantity;

    fn target(v: Vec<C64>, f: Vec<f64>) -> Target {
        Target {
            name: "t".into(),
            quantity: Quantity::SeatTransmissibility,
            freq_hz: f,
            value: v,
            has_phase: true,
            sd: None,
        }
    }

    /// A parabola sampled off its vertex: the refinement finds the vertex exactly.
    #[test]
    fn peak_refines_to_the_vertex_of_a_parabola() {
        let f: Vec<f64> = vec![1.0, 2.0, 3.5, 4.0, 6.0];
        let h: Vec<C64> = f
            .iter()
            .map(|x| C64::new(5.0 - (x - 3.2_f64).powi(2), 0.0))
            .collect();
        let (fp, mp) = peak(&f, &h);
        assert!(
            (fp - 3.2).abs() < 1e-12 && (mp - 5.0).abs() < 1e-12,
            "{fp} {mp}"
        );
    }

    /// A model 10 % above the target everywhere: both normalised errors are 0.1; a model
    /// with the right magnitude and a phase error of θ has no magnitude error and a complex
    /// one of 2 sin(θ/2).
    #[test]
    fn normalised_errors_have_their_closed_forms() {
        let f: Vec<f64> = (1..=20).map(f64::from).collect();
        let t: Vec<C64> = f
            .iter()
            .map(|x| C64::from_polar(1.0 + 0.1 * x, -0.2 * x))
            .collect();
        let up: Vec<C64> = t.iter().map(|z| z * 1.1).collect();
        let c = measures(&target(t.clone(), f.clone()), &up);
        assert!((c.nrmse_magnitude - 0.1).abs() < 1e-12);
        assert!((c.nrmse - 0.1).abs() < 1e-12);
        let th = 0.3_f64;
        let turned: Vec<C64> = t.iter().map(|z| z * C64::from_polar(1.0, th)).collect();
        let c = measures(&target(t, f), &turned);
        assert!(c.nrmse_magnitude < 1e-12);
        assert!((c.nrmse - 2.0 * (th / 2.0).sin()).abs() < 1e-12);
    }
}
