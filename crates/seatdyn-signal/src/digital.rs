//! ISO 2631-1 frequency weightings as digital IIR filters, for weighting sampled
//! acceleration histories before the time-domain metrics of [`crate::metrics`].
//!
//! Each weighting is realised section by section from the same Annex A constants as the
//! analytic [`Weighting`] (via [`Weighting::parameters`]): the band-limiting high-pass
//! and low-pass, the a–v transition and the upward step (ISO 2631-1 Annex A, eq. A.1–A.4)
//! each become one biquad by the bilinear transform
//! `s = K (1 − z⁻¹)/(1 + z⁻¹)`, with `K = ω_c / tan(ω_c/(2 f_s))` pre-warped so that the
//! section is exact at its own characteristic frequency `ω_c` (`f1`, `f2`, `f4`, and
//! `√(f5 f6)` for the step). Sections run in direct form II transposed, in `f64`, which
//! keeps the `W_f` high-pass at 0.08 Hz (poles within 4·10⁻⁴ of `z = 1` at 1 kHz) exact
//! to rounding.
//!
//! **Where the digital filter matches.** The bilinear transform maps analog frequency
//! `Ω = K tan(ω/(2 f_s))`, so away from its pre-warp frequency each section is evaluated at
//! a slightly wrong frequency, too high by about `(π/f_s)² (f² − f_c²)/3`. That matters only
//! where the section's own magnitude is sloped: the transition's `f3/f` tail (slope −1) and,
//! above `f2`, the low-pass tail (slope −2), so the digital filter reads low at high
//! frequency. Measured against the analytic [`Weighting::magnitude`] (tests below), the
//! agreement is within 2 % or 0.001 absolute from 0.01 Hz up to 85 Hz at `f_s` = 1 kHz and
//! up to 120 Hz at 2 kHz — both cover the 0.5–80 Hz band of ISO 2631-1 clause 1 (`W_k` is
//! 1.4 % low at 80 Hz at 1 kHz, 0.35 % at 2 kHz). It does *not* hold to `0.3·f_s/2`:
//! there `W_k` is 14 % low (150 Hz at 1 kHz) and 19 % low (300 Hz at 2 kHz), because both
//! tails are warped at once; no choice of pre-warp frequency fixes a tail.

use crate::error::Error;
use crate::weighting::{Weighting, WeightingParams};
use std::f64::consts::PI;

/// One second-order section `(b0 + b1 z⁻¹ + b2 z⁻²)/(1 + a1 z⁻¹ + a2 z⁻²)` with its
/// direct-form-II-transposed state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Biquad {
    pub b: [f64; 3],
    pub a: [f64; 2],
    s1: f64,
    s2: f64,
}

impl Biquad {
    /// Bilinear transform of `(n0 + n1 s + n2 s²)/(d0 + d1 s + d2 s²)` with warping
    /// constant `k` (`s = k (1 − z⁻¹)/(1 + z⁻¹)`).
    fn bilinear(num: [f64; 3], den: [f64; 3], k: f64) -> Result<Self, Error> {
        let map = |c: [f64; 3]| {
            let (c1k, c2k2) = (c[1] * k, c[2] * k * k);
            [c[0] + c1k + c2k2, 2.0 * (c[0] - c2k2), c[0] - c1k + c2k2]
        };
        let (n, d) = (map(num), map(den));
        if !(d[0].is_finite() && d[0] != 0.0) {
            return Err(Error::Numerical(
                "degenerate section (denominator vanishes)".into(),
            ));
        }
        let bq = Biquad {
            b: [n[0] / d[0], n[1] / d[0], n[2] / d[0]],
            a: [d[1] / d[0], d[2] / d[0]],
            s1: 0.0,
            s2: 0.0,
        };
        if bq.b.iter().chain(&bq.a).all(|c| c.is_finite()) {
            Ok(bq)
        } else {
            Err(Error::Numerical(
                "section coefficients are not finite".into(),
            ))
        }
    }

    /// One sample through the section (direct form II transposed).
    #[inline]
    pub fn process(&mut self, x: f64) -> f64 {
        let y = self.b[0] * x + self.s1;
        self.s1 = self.b[1] * x - self.a[0] * y + self.s2;
        self.s2 = self.b[2] * x - self.a[1] * y;
        y
    }

    /// Clears the state.
    pub fn reset(&mut self) {
        self.s1 = 0.0;
        self.s2 = 0.0;
    }

    /// `H(e^{jθ})` as `(re, im)`, `θ = 2π f / f_s`.
    fn response(&self, theta: f64) -> (f64, f64) {
        // z⁻¹ = e^{−jθ}, z⁻² = e^{−2jθ}.
        let (s1, c1) = (-theta).sin_cos();
        let (s2, c2) = (-2.0 * theta).sin_cos();
        let nr = self.b[0] + self.b[1] * c1 + self.b[2] * c2;
        let ni = self.b[1] * s1 + self.b[2] * s2;
        let dr = 1.0 + self.a[0] * c1 + self.a[1] * c2;
        let di = self.a[0] * s1 + self.a[1] * s2;
        let d = dr * dr + di * di;
        ((nr * dr + ni * di) / d, (ni * dr - nr * di) / d)
    }
}

/// An ISO 2631-1 weighting as a cascade of biquads at a fixed sample rate.
#[derive(Clone, Debug, PartialEq)]
pub struct DigitalWeighting {
    weighting: Weighting,
    fs_hz: f64,
    sections: Vec<Biquad>,
}

impl DigitalWeighting {
    /// Designs `w` for sample rate `fs_hz`. Fails if `fs_hz` is not finite and positive
    /// or if a characteristic frequency of the weighting is not below `fs/2` (the
    /// pre-warp `tan(π f_c / f_s)` would be infinite or negative; e.g. `W_k` needs
    /// `f_s > 200 Hz` for its 100 Hz low-pass).
    pub fn new(w: Weighting, fs_hz: f64) -> Result<Self, Error> {
        if !(fs_hz > 0.0 && fs_hz.is_finite()) {
            return Err(Error::from(format!(
                "sample rate must be finite and positive, got {fs_hz}"
            )));
        }
        let p: WeightingParams = w.parameters();
        let warp = |f_c: f64| -> Result<f64, Error> {
            if !(f_c < 0.5 * fs_hz) {
                return Err(Error::from(format!(
                    "{}: corner {f_c} Hz is not below fs/2 = {} Hz",
                    w.name(),
                    0.5 * fs_hz
                )));
            }
            let wc = 2.0 * PI * f_c;
            Ok(wc / (PI * f_c / fs_hz).tan())
        };
        let q = WeightingParams::BAND_LIMIT_Q;
        let mut sections = Vec::with_capacity(4);

        // High-pass s²/(s² + ω1 s/Q + ω1²) (eq. A.1), exact at f1.
        let w1 = 2.0 * PI * p.f1_hz;
        sections.push(Biquad::bilinear(
            [0.0, 0.0, 1.0],
            [w1 * w1, w1 / q, 1.0],
            warp(p.f1_hz)?,
        )?);
        // Low-pass ω2²/(s² + ω2 s/Q + ω2²) (eq. A.2), exact at f2.
        let w2 = 2.0 * PI * p.f2_hz;
        sections.push(Biquad::bilinear(
            [w2 * w2, 0.0, 0.0],
            [w2 * w2, w2 / q, 1.0],
            warp(p.f2_hz)?,
        )?);
        // Transition (1 + s/ω3)/(1 + s/(Q4 ω4) + s²/ω4²) (eq. A.3), exact at f4.
        if let (Some(f4), Some(q4)) = (p.f4_hz, p.q4) {
            let w4 = 2.0 * PI * f4;
            let n1 = p.f3_hz.map_or(0.0, |f3| 1.0 / (2.0 * PI * f3));
            sections.push(Biquad::bilinear(
                [1.0, n1, 0.0],
                [1.0, 1.0 / (q4 * w4), 1.0 / (w4 * w4)],
                warp(f4)?,
            )?);
        }
        // Upward step (eq. A.4) with the (ω5/ω6)² factor of `weighting`, exact at √(f5 f6).
        if let (Some(f5), Some(q5), Some(f6), Some(q6)) = (p.f5_hz, p.q5, p.f6_hz, p.q6) {
            let (w5, w6) = (2.0 * PI * f5, 2.0 * PI * f6);
            let g = (w5 / w6) * (w5 / w6);
            sections.push(Biquad::bilinear(
                [g, g / (q5 * w5), g / (w5 * w5)],
                [1.0, 1.0 / (q6 * w6), 1.0 / (w6 * w6)],
                warp((f5 * f6).sqrt())?,
            )?);
        }
        Ok(DigitalWeighting {
            weighting: w,
            fs_hz,
            sections,
        })
    }

    /// The weighting this filter realises.
    pub fn weighting(&self) -> Weighting {
        self.weighting
    }

    /// The design sample rate (Hz).
    pub fn sample_rate(&self) -> f64 {
        self.fs_hz
    }

    /// The biquad cascade (high-pass, low-pass, then transition and step if present).
    pub fn sections(&self) -> &[Biquad] {
        &self.sections
    }

    /// Filters one sample (NaN propagates into the state until [`reset`](Self::reset)).
    pub fn filter(&mut self, x: f64) -> f64 {
        self.sections.iter_mut().fold(x, |v, s| s.process(v))
    }

    /// Filters a whole record, continuing from the current state.
    pub fn filter_slice(&mut self, x: &[f64]) -> Vec<f64> {
        x.iter().map(|&v| self.filter(v)).collect()
    }

    /// Clears every section's state.
    pub fn reset(&mut self) {
        self.sections.iter_mut().for_each(Biquad::reset);
    }

    /// Frequency response `H(e^{j2πf/f_s})` as `(re, im)`; periodic in `f_s`, conjugate
    /// for negative `f`; NaN for a non-finite `f`.
    pub fn response(&self, f_hz: f64) -> (f64, f64) {
        if !f_hz.is_finite() {
            return (f64::NAN, f64::NAN);
        }
        let theta = 2.0 * PI * f_hz / self.fs_hz;
        self.sections.iter().fold((1.0, 0.0), |(ar, ai), s| {
            let (br, bi) = s.response(theta);
            (ar * br - ai * bi, ar * bi + ai * br)
        })
    }

    /// `|H(e^{j2πf/f_s})|`.
    pub fn magnitude(&self, f_hz: f64) -> f64 {
        let (re, im) = self.response(f_hz);
        re.hypot(im)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn log_sweep(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
        let (a, b) = (lo.ln(), hi.ln());
        (0..n).map(move |i| (a + (b - a) * i as f64 / (n - 1) as f64).exp())
    }

    /// 2 % relative or 0.001 absolute, the acceptance rule of the brief.
    fn close(d: f64, a: f64) -> bool {
        (d - a).abs() <= 0.02 * a || (d - a).abs() <= 1e-3
    }

    #[test]
    fn matches_analytic_magnitude_over_the_iso_band() {
        // The verified band of the module docs: to 85 Hz at 1 kHz, 120 Hz at 2 kHz.
        for (fs, f_top) in [(1000.0, 85.0), (2000.0, 120.0)] {
            for w in Weighting::ALL {
                let dw = DigitalWeighting::new(w, fs).unwrap();
                for f in log_sweep(0.5, f_top, 400) {
                    let (d, a) = (dw.magnitude(f), w.magnitude(f));
                    assert!(close(d, a), "{} fs={fs} f={f:.2}: {d} vs {a}", w.name());
                }
                // Also below the band (the W_f pass band and the high-pass skirts).
                for f in log_sweep(0.01, 0.5, 100) {
                    let (d, a) = (dw.magnitude(f), w.magnitude(f));
                    assert!(close(d, a), "{} fs={fs} f={f:.3}: {d} vs {a}", w.name());
                }
            }
        }
    }

    #[test]
    fn exact_at_prewarped_corners() {
        // Pre-warping makes each band-limiting section exact at its corner, so where the
        // other sections are flat the cascade matches closely: W_j at 100 Hz.
        let dw = DigitalWeighting::new(Weighting::Wj, 1000.0).unwrap();
        let (d, a) = (dw.magnitude(100.0), Weighting::Wj.magnitude(100.0));
        assert!((d / a - 1.0).abs() < 2e-3, "{d} vs {a}");
    }

    #[test]
    fn warping_error_beyond_the_band_is_as_documented() {
        // At 0.3·f_s/2 the warped tails put W_k well outside 2 % (why the verified band
        // stops below it): about 14 % low at 150 Hz for 1 kHz, 19 % low at 300 Hz for 2 kHz.
        for (fs, f) in [(1000.0, 150.0), (2000.0, 300.0)] {
            let dw = DigitalWeighting::new(Weighting::Wk, fs).unwrap();
            let r = dw.magnitude(f) / Weighting::Wk.magnitude(f);
            assert!(r < 0.9, "{fs} {f} {r}");
        }
    }

    #[test]
    fn time_domain_sine_has_the_response_amplitude() {
        let fs = 1000.0;
        for (w, f) in [
            (Weighting::Wk, 6.3),
            (Weighting::Wd, 1.0),
            (Weighting::Wf, 0.2),
        ] {
            let mut dw = DigitalWeighting::new(w, fs).unwrap();
            let settle = 60.0; // s; the slowest pole (W_f high-pass) decays as e^{−0.36 t}
            let n = ((settle + 20.0 / f) * fs) as usize;
            let y: Vec<f64> = (0..n)
                .map(|i| dw.filter((2.0 * PI * f * i as f64 / fs).sin()))
                .collect();
            let tail = &y[(settle * fs) as usize..];
            let rms = (tail.iter().map(|v| v * v).sum::<f64>() / tail.len() as f64).sqrt();
            let want = dw.magnitude(f) / 2f64.sqrt();
            assert!(
                (rms / want - 1.0).abs() < 2e-3,
                "{} {rms} vs {want}",
                w.name()
            );
        }
    }

    #[test]
    fn reset_and_bad_input() {
        assert!(DigitalWeighting::new(Weighting::Wk, 0.0).is_err());
        assert!(DigitalWeighting::new(Weighting::Wk, f64::NAN).is_err());
        assert!(DigitalWeighting::new(Weighting::Wk, f64::INFINITY).is_err());
        assert!(DigitalWeighting::new(Weighting::Wk, 200.0).is_err());
        assert!(DigitalWeighting::new(Weighting::Wf, 10.0).is_ok());
        let mut dw = DigitalWeighting::new(Weighting::Wk, 500.0).unwrap();
        let first: Vec<f64> = (0..50)
            .map(|i| dw.filter(if i == 0 { 1.0 } else { 0.0 }))
            .collect();
        dw.reset();
        let again: Vec<f64> = (0..50)
            .map(|i| dw.filter(if i == 0 { 1.0 } else { 0.0 }))
            .collect();
        assert_eq!(first, again);
        let (re, im) = dw.response(f64::NAN);
        assert!(re.is_nan() && im.is_nan());
        let (r1, i1) = dw.response(7.0);
        let (r2, i2) = dw.response(-7.0);
        assert!((r1 - r2).abs() < 1e-15 && (i1 + i2).abs() < 1e-15);
        // DC is blocked exactly by the high-pass's double zero at z = 1.
        assert!(dw.magnitude(0.0) < 1e-12);
    }
}
