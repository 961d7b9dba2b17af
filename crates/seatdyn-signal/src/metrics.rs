//! Time-domain metrics of a frequency-weighted acceleration history `a(t)` (m/s²)
//! sampled at `f_s`, as ISO 2631-1:1997 clause 6 defines them.
//!
//! - overall r.m.s. `a_w = [1/T ∫ a² dt]^½` (eq. 1, 6.1; thesis eq. 1.1);
//! - running r.m.s. with integration time `τ` (6.3.1): ISO allows linear integration over
//!   the last `τ` (eq. 2) or exponential averaging (eq. 3,
//!   `a(t0) = [1/τ ∫_{−∞}^{t0} a² e^{(t−t0)/τ} dt]^½`); both are here, exponential is the
//!   default, with `τ = 1 s` as 6.3.1 recommends for the MTVV;
//! - MTVV, the maximum of the running r.m.s. (eq. 4);
//! - VDV `= [∫ a⁴ dt]^¼` (eq. 5, 6.3.2), in m/s^1.75;
//! - crest factor `= max|a| / a_w` (6.2.1).
//!
//! Integrals are sums times `1/f_s` (the signal is taken as constant over each sample).
//! Functions returning `f64` give NaN for an empty record or a sample rate that is not
//! finite and positive; a NaN sample propagates into every metric.

use crate::error::Error;
/// Running-r.m.s. integration recommended for the MTVV (ISO 2631-1 6.3.1), in seconds.
pub const MTVV_TAU_S: f64 = 1.0;

/// How the running r.m.s. integrates (ISO 2631-1 6.3.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Averaging {
    /// Eq. 2: the mean square over the last `τ` (samples before the start count as 0).
    Linear,
    /// Eq. 3: exponential weighting `e^{(t−t0)/τ}/τ` of the past, starting from rest.
    Exponential,
}

fn valid_rate(fs_hz: f64) -> bool {
    fs_hz > 0.0 && fs_hz.is_finite()
}

/// Overall r.m.s. `a_w` (eq. 1). NaN for an empty record.
pub fn rms(a: &[f64]) -> f64 {
    if a.is_empty() {
        return f64::NAN;
    }
    (a.iter().map(|v| v * v).sum::<f64>() / a.len() as f64).sqrt()
}

/// Running r.m.s. (6.3.1) with integration time `tau_s`, one value per sample.
///
/// Exponential (eq. 3) is discretised exactly for a sample-and-hold signal:
/// `m[n] = α m[n−1] + (1 − α) a[n]²`, `α = e^{−1/(f_s τ)}`, which keeps the unit gain of
/// the kernel (a steady mean square is reproduced exactly). Linear (eq. 2) uses the last
/// `round(τ f_s)` samples (at least one).
pub fn running_rms(
    a: &[f64],
    fs_hz: f64,
    tau_s: f64,
    averaging: Averaging,
) -> Result<Vec<f64>, Error> {
    if !valid_rate(fs_hz) {
        return Err(Error::from(format!(
            "sample rate must be finite and positive, got {fs_hz}"
        )));
    }
    if !(tau_s > 0.0 && tau_s.is_finite()) {
        return Err(Error::from(format!(
            "integration time must be finite and positive, got {tau_s}"
        )));
    }
    Ok(match averaging {
        Averaging::Exponential => {
            let alpha = (-1.0 / (fs_hz * tau_s)).exp();
            let mut m = 0.0;
            a.iter()
                .map(|&v| {
                    m = alpha * m + (1.0 - alpha) * v * v;
                    m.sqrt()
                })
                .collect()
        }
        Averaging::Linear => {
            let w = ((tau_s * fs_hz).round() as usize).max(1);
            // Window divided by τ's sample count even while it fills (eq. 2 integrates
            // over [t0 − τ, t0] and the signal is zero before the record).
            let mut sum = 0.0;
            let mut out = Vec::with_capacity(a.len());
            for i in 0..a.len() {
                sum += a[i] * a[i];
                if i >= w {
                    sum -= a[i - w] * a[i - w];
                }
                if i % 4096 == 4095 {
                    // Re-sum now and then so the running subtraction cannot drift.
                    sum = a[(i + 1).saturating_sub(w)..=i].iter().map(|v| v * v).sum();
                }
                out.push((sum.max(0.0) / w as f64).sqrt());
            }
            out
        }
    })
}

/// MTVV, the largest running r.m.s. (eq. 4), with exponential averaging and `τ = 1 s`.
/// NaN for an empty record or a bad sample rate.
pub fn mtvv(a: &[f64], fs_hz: f64) -> f64 {
    mtvv_with(a, fs_hz, MTVV_TAU_S, Averaging::Exponential).unwrap_or(f64::NAN)
}

/// MTVV for another integration time or averaging.
pub fn mtvv_with(a: &[f64], fs_hz: f64, tau_s: f64, averaging: Averaging) -> Result<f64, Error> {
    if a.is_empty() {
        return Err(Error::from("empty record"));
    }
    let r = running_rms(a, fs_hz, tau_s, averaging)?;
    // `fold` with NaN-propagating max so a NaN sample cannot hide.
    Ok(r.iter().fold(0.0f64, |m, &v| {
        if v.is_nan() || m.is_nan() {
            f64::NAN
        } else {
            m.max(v)
        }
    }))
}

/// Vibration dose value `[∫ a⁴ dt]^¼` (eq. 5), m/s^1.75.
pub fn vdv(a: &[f64], fs_hz: f64) -> f64 {
    if a.is_empty() || !valid_rate(fs_hz) {
        return f64::NAN;
    }
    (a.iter().map(|v| (v * v) * (v * v)).sum::<f64>() / fs_hz).powf(0.25)
}

/// Crest factor `max|a| / a_w` (6.2.1). NaN for an empty or all-zero record.
pub fn crest_factor(a: &[f64]) -> f64 {
    let r = rms(a);
    if !(r > 0.0) {
        return f64::NAN;
    }
    let peak = a.iter().fold(0.0f64, |m, &v| {
        if v.is_nan() || m.is_nan() {
            f64::NAN
        } else {
            m.max(v.abs())
        }
    });
    peak / r
}

/// Every clause 6 metric of one weighted record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// Overall r.m.s. `a_w` (m/s²).
    pub a_w: f64,
    /// Maximum transient vibration value, exponential `τ = 1 s` (m/s²).
    pub mtvv: f64,
    /// Vibration dose value (m/s^1.75).
    pub vdv: f64,
    /// Peak over r.m.s.
    pub crest_factor: f64,
    /// Record length `N / f_s` (s).
    pub duration_s: f64,
}

/// Computes [`Summary`]; fails on an empty record or a bad sample rate.
pub fn summarize(a: &[f64], fs_hz: f64) -> Result<Summary, Error> {
    if a.is_empty() {
        return Err(Error::from("empty record"));
    }
    if !valid_rate(fs_hz) {
        return Err(Error::from(format!(
            "sample rate must be finite and positive, got {fs_hz}"
        )));
    }
    Ok(Summary {
        a_w: rms(a),
        mtvv: mtvv(a, fs_hz),
        vdv: vdv(a, fs_hz),
        crest_factor: crest_factor(a),
        duration_s: a.len() as f64 / fs_hz,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, SQRT_2};

    /// `amp · cos(2π f t)` over whole periods, sampled so that the crests are samples.
    fn cosine(amp: f64, f: f64, fs: f64, periods: usize) -> Vec<f64> {
        let n = (fs / f) as usize * periods;
        (0..n)
            .map(|i| amp * (2.0 * PI * f * i as f64 / fs).cos())
            .collect()
    }

    #[test]
    fn sinusoid_rms_crest_vdv() {
        // A sin: rms A/√2, crest √2, ∫A⁴cos⁴ = 3A⁴T/8 so VDV = A (3T/8)^¼.
        let (amp, f, fs) = (1.7, 5.0, 1000.0);
        let a = cosine(amp, f, fs, 100);
        let t = a.len() as f64 / fs;
        assert!((rms(&a) / (amp / SQRT_2) - 1.0).abs() < 1e-12);
        assert!((crest_factor(&a) / SQRT_2 - 1.0).abs() < 1e-12);
        assert!((vdv(&a, fs) / (amp * (3.0 * t / 8.0).powf(0.25)) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn mtvv_of_a_steady_sinusoid() {
        // Exponential mean square of A²cos²: A²/2 plus a ripple (A²/2)/√(1 + (2ωτ)²) at 2ω,
        // so once settled the running rms peaks at (A/√2)·√(1 + 1/√(1 + (2ωτ)²)).
        let (amp, f, fs) = (1.0, 2.0, 500.0);
        let a = cosine(amp, f, fs, 40);
        let w2t = 2.0 * 2.0 * PI * f * MTVV_TAU_S;
        let want = amp / SQRT_2 * (1.0 + 1.0 / (1.0 + w2t * w2t).sqrt()).sqrt();
        let got = mtvv(&a, fs);
        assert!((got / want - 1.0).abs() < 1e-3, "{got} vs {want}");
        // Linear 1 s window over whole periods of cos² is exactly A²/2.
        let lin = mtvv_with(&a, fs, 1.0, Averaging::Linear).unwrap();
        assert!((lin / (amp / SQRT_2) - 1.0).abs() < 1e-9, "{lin}");
    }

    #[test]
    fn running_rms_tracks_a_step() {
        // Exponential: after a step to level c, rms = c √(1 − e^{−t/τ}).
        let fs = 100.0;
        let a = vec![2.0; 300];
        let r = running_rms(&a, fs, 1.0, Averaging::Exponential).unwrap();
        let t = 300.0 / fs;
        assert!((r[299] / (2.0 * (1.0 - (-t).exp()).sqrt()) - 1.0).abs() < 1e-12);
        let l = running_rms(&a, fs, 1.0, Averaging::Linear).unwrap();
        assert!((l[49] - 2.0 * 0.5f64.sqrt()).abs() < 1e-12);
        assert!((l[299] - 2.0).abs() < 1e-12);
    }

    #[test]
    fn bad_input() {
        assert!(rms(&[]).is_nan());
        assert!(vdv(&[1.0], 0.0).is_nan());
        assert!(mtvv(&[], 100.0).is_nan());
        assert!(mtvv(&[1.0], f64::NAN).is_nan());
        assert!(crest_factor(&[0.0, 0.0]).is_nan());
        assert!(crest_factor(&[1.0, f64::NAN]).is_nan());
        assert!(running_rms(&[1.0], 100.0, 0.0, Averaging::Linear).is_err());
        assert!(summarize(&[], 100.0).is_err());
        assert!(summarize(&[1.0], -1.0).is_err());
        assert!(mtvv(&[1.0, f64::NAN, 0.0], 10.0).is_nan());
    }
}
