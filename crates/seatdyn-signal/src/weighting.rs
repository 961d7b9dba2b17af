//! ISO 2631-1:1997 Annex A frequency weightings as analytic transfer functions.
//!
//! Each weighting is the product of up to four sections in the Laplace variable `s`,
//! with `ωi = 2π fi`:
//!
//! ```text
//! band-limiting high-pass  H_h = 1 / (1 + √2 ω1/s + (ω1/s)²)
//! band-limiting low-pass   H_l = 1 / (1 + √2 s/ω2 + (s/ω2)²)
//! a-v transition           H_t = (1 + s/ω3) / (1 + s/(Q4 ω4) + (s/ω4)²)
//! upward step              H_s = (1 + s/(Q5 ω5) + (s/ω5)²) / (1 + s/(Q6 ω6) + (s/ω6)²) · (ω5/ω6)²
//! ```
//!
//! The `(ω5/ω6)²` factor makes the step tend to 1 at high frequency (and to `(f5/f6)²`,
//! about 0.5, at low frequency); that is the form that reproduces the tabulated values
//! (e.g. `W_k` ≈ 0.48 at 1 Hz and ≈ 1.05 at 6.3 Hz). A section whose corner is absent
//! (`f3 = ∞`, or no transition/step at all) contributes a factor of 1.
//!
//! Everything is evaluated in closed form on `s = j 2π f` with plain `f64` arithmetic, so
//! the module needs no complex-number dependency. Sections are evaluated in a scaled form
//! above their corner frequency so that no intermediate overflows, even at `f = ∞`.

use std::f64::consts::PI;

/// One of the ISO 2631-1:1997 frequency weightings.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Weighting {
    /// Vertical (z) seat/floor acceleration for health, comfort and perception.
    Wk,
    /// Horizontal (x, y) acceleration for health, comfort and perception.
    Wd,
    /// Fore-and-aft (x) acceleration at the seat-back.
    Wc,
    /// Rotational acceleration (roll, pitch, yaw).
    We,
    /// Vertical acceleration under the head of a recumbent person.
    Wj,
    /// Vertical acceleration for motion sickness (0.1 Hz to 0.5 Hz band).
    Wf,
}

/// The Annex A (Table A.2) constants of one weighting.
///
/// Kept as data rather than hidden in the evaluation so that digital (e.g. bilinear)
/// realisations can be designed from exactly the same numbers. Frequencies are in Hz;
/// `None` means the section or corner is absent (corner at infinity), i.e. that factor
/// of the transfer function is 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WeightingParams {
    /// High-pass (2nd-order Butterworth) corner `f1`.
    pub f1_hz: f64,
    /// Low-pass (2nd-order Butterworth) corner `f2`.
    pub f2_hz: f64,
    /// Transition numerator corner `f3`; `None` when `f3 = ∞`.
    pub f3_hz: Option<f64>,
    /// Transition denominator corner `f4`; `None` when there is no transition section.
    pub f4_hz: Option<f64>,
    /// Transition denominator quality factor `Q4`.
    pub q4: Option<f64>,
    /// Upward-step numerator corner `f5`; `None` when there is no step section.
    pub f5_hz: Option<f64>,
    /// Upward-step numerator quality factor `Q5`.
    pub q5: Option<f64>,
    /// Upward-step denominator corner `f6`.
    pub f6_hz: Option<f64>,
    /// Upward-step denominator quality factor `Q6`.
    pub q6: Option<f64>,
}

impl WeightingParams {
    /// Quality factor of the band-limiting Butterworth sections (both `1/√2`).
    pub const BAND_LIMIT_Q: f64 = std::f64::consts::FRAC_1_SQRT_2;
}

/// Band limits shared by every weighting except `W_f`.
const BAND_0_4_TO_100: (f64, f64) = (0.4, 100.0);

impl Weighting {
    /// Every weighting, in a fixed order (for iteration in tests and reports).
    pub const ALL: [Weighting; 6] = [
        Weighting::Wk,
        Weighting::Wd,
        Weighting::Wc,
        Weighting::We,
        Weighting::Wj,
        Weighting::Wf,
    ];

    /// The standard's symbol, e.g. `"W_k"`.
    pub fn name(self) -> &'static str {
        match self {
            Weighting::Wk => "W_k",
            Weighting::Wd => "W_d",
            Weighting::Wc => "W_c",
            Weighting::We => "W_e",
            Weighting::Wj => "W_j",
            Weighting::Wf => "W_f",
        }
    }

    /// Parses a weighting symbol leniently (`"W_k"`, `"Wk"`, `"wk"`, `"W-k"`, `"W k"`),
    /// because specs and tables spell it in all these ways.
    pub fn from_name(s: &str) -> Option<Self> {
        let mut chars = s
            .trim()
            .chars()
            .filter(|c| !matches!(c, '_' | '-' | ' '))
            .map(|c| c.to_ascii_lowercase());
        let (w, letter) = (chars.next()?, chars.next()?);
        if w != 'w' || chars.next().is_some() {
            return None;
        }
        Weighting::ALL
            .into_iter()
            .find(|wt| wt.name().ends_with(letter))
    }

    /// The Annex A constants of this weighting (ISO 2631-1:1997 Table A.2).
    pub fn parameters(self) -> WeightingParams {
        let (f1, f2) = BAND_0_4_TO_100;
        // Transition with f3 = f4 (the "acceleration-velocity" weightings W_d, W_c, W_e).
        let av = |f: f64| WeightingParams {
            f1_hz: f1,
            f2_hz: f2,
            f3_hz: Some(f),
            f4_hz: Some(f),
            q4: Some(0.63),
            f5_hz: None,
            q5: None,
            f6_hz: None,
            q6: None,
        };
        match self {
            Weighting::Wk => WeightingParams {
                f5_hz: Some(2.37),
                q5: Some(0.91),
                f6_hz: Some(3.35),
                q6: Some(0.91),
                ..av(12.5)
            },
            Weighting::Wd => av(2.0),
            Weighting::Wc => av(8.0),
            Weighting::We => av(1.0),
            // No transition section at all (f3 = f4 = ∞).
            Weighting::Wj => WeightingParams {
                f1_hz: f1,
                f2_hz: f2,
                f3_hz: None,
                f4_hz: None,
                q4: None,
                f5_hz: Some(3.75),
                q5: Some(0.91),
                f6_hz: Some(5.32),
                q6: Some(0.91),
            },
            Weighting::Wf => WeightingParams {
                f1_hz: 0.08,
                f2_hz: 0.63,
                f3_hz: None,
                f4_hz: Some(0.25),
                q4: Some(0.86),
                f5_hz: Some(0.0625),
                q5: Some(0.80),
                f6_hz: Some(0.1),
                q6: Some(0.80),
            },
        }
    }

    /// Complex value `(re, im)` of the weighting at `f_hz`, i.e. `H(j 2π f)`.
    ///
    /// Negative frequencies give the complex conjugate (the filter is real); `f = 0`
    /// gives `(0, 0)` (the high-pass blocks DC); NaN propagates.
    pub fn response(self, f_hz: f64) -> (f64, f64) {
        if f_hz.is_nan() {
            return (f64::NAN, f64::NAN);
        }
        let (re, im) = eval(&self.parameters(), f_hz.abs()).response();
        if f_hz < 0.0 {
            (re, -im)
        } else {
            (re, im)
        }
    }

    /// `|H(j 2π f)|`, the weighting factor tabulated by the standard.
    pub fn magnitude(self, f_hz: f64) -> f64 {
        self.magnitude_squared(f_hz).sqrt()
    }

    /// `|H(j 2π f)|²`: what power spectra are multiplied by. Uses no transcendental
    /// functions (only `+ − × ÷`), because it sits in per-bin loops.
    pub fn magnitude_squared(self, f_hz: f64) -> f64 {
        if f_hz.is_nan() {
            return f64::NAN;
        }
        eval(&self.parameters(), f_hz.abs()).magnitude_squared()
    }

    /// Phase of `H(j 2π f)` in radians, *unwrapped*: the sum of the section phases, so it
    /// is continuous in `f` (useful for group delay and for plotting). For `f > 0` it
    /// tends to `+π` as `f → 0` (the high-pass), and it may lie outside `(−π, π]`.
    ///
    /// Odd in `f`; `0.0` at `f = 0` where the magnitude is zero and the phase undefined.
    pub fn phase_rad(self, f_hz: f64) -> f64 {
        if f_hz.is_nan() {
            return f64::NAN;
        }
        if f_hz == 0.0 {
            return 0.0;
        }
        let p = eval(&self.parameters(), f_hz.abs()).phase();
        if f_hz < 0.0 {
            -p
        } else {
            p
        }
    }
}

/// A complex number as `(re, im)`; the module needs only multiply, divide and modulus.
#[derive(Clone, Copy, Debug)]
struct C(f64, f64);

impl C {
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: C) -> C {
        let d = o.norm_sqr();
        C(
            (self.0 * o.0 + self.1 * o.1) / d,
            (self.1 * o.0 - self.0 * o.1) / d,
        )
    }
    fn norm_sqr(self) -> f64 {
        self.0 * self.0 + self.1 * self.1
    }
    fn arg(self) -> f64 {
        self.1.atan2(self.0)
    }
}

/// The quadratic `1 + s/(Q ω0) + (s/ω0)²` at `s = jω`, with `x = ω/ω0 = f/f0`, divided by
/// `x²` when `x > 1` so that it stays O(1) (and finite at `x = ∞`). The scaling is
/// positive, so the argument (the section phase) is unchanged. Returns the value and
/// whether it was scaled.
fn quad(x: f64, q: f64) -> (C, bool) {
    if x <= 1.0 {
        (C(1.0 - x * x, x / q), false)
    } else {
        let r = 1.0 / x;
        (C(r * r - 1.0, r / q), true)
    }
}

/// How a section's numerator phase is obtained. Kept symbolic so that
/// `magnitude_squared` never pays for an `atan`.
#[derive(Clone, Copy)]
enum NumPhase {
    /// A constant: `+π` for the high-pass's `−x²` (stated explicitly so that a signed
    /// zero can never turn it into `−π`), `0` for a real positive numerator.
    Const(f64),
    /// `atan(x)`, the phase of the transition's `1 + j x`.
    Atan(f64),
    /// The argument of the (scaled) numerator value itself.
    Arg,
}

/// A weighting evaluated at one frequency: up to four (numerator, denominator) pairs,
/// each pair scaled by the same positive factor.
struct Eval {
    sections: [(C, C, NumPhase); 4],
    n: usize,
}

impl Eval {
    fn push(&mut self, num: C, den: C, ph: NumPhase) {
        self.sections[self.n] = (num, den, ph);
        self.n += 1;
    }
    fn response(&self) -> (f64, f64) {
        let mut acc = C(1.0, 0.0);
        for &(num, den, _) in &self.sections[..self.n] {
            acc = acc.mul(num.div(den));
        }
        (acc.0, acc.1)
    }
    fn magnitude_squared(&self) -> f64 {
        self.sections[..self.n]
            .iter()
            .map(|(num, den, _)| num.norm_sqr() / den.norm_sqr())
            .product()
    }
    /// Sum of section phases. Each denominator has a non-negative imaginary part, so its
    /// `atan2` moves continuously through `[0, π]` and the sum needs no unwrapping.
    fn phase(&self) -> f64 {
        self.sections[..self.n]
            .iter()
            .map(|&(num, den, ph)| {
                let pn = match ph {
                    NumPhase::Const(c) => c,
                    NumPhase::Atan(x) => x.atan(),
                    NumPhase::Arg => num.arg(),
                };
                pn - den.arg()
            })
            .sum()
    }
}

/// Evaluates every section of `p` at `f > 0` (or `+∞`).
fn eval(p: &WeightingParams, f: f64) -> Eval {
    let mut e = Eval {
        sections: [(C(1.0, 0.0), C(1.0, 0.0), NumPhase::Const(0.0)); 4],
        n: 0,
    };
    let bq = WeightingParams::BAND_LIMIT_Q;

    // High-pass: −x² / (1 − x² + j√2 x); numerator scaled like the denominator.
    let x1 = f / p.f1_hz;
    let (den, scaled) = quad(x1, bq);
    let num = C(if scaled { -1.0 } else { -x1 * x1 }, 0.0);
    e.push(num, den, NumPhase::Const(PI));

    // Low-pass: 1 / (1 − x² + j√2 x).
    let x2 = f / p.f2_hz;
    let (den, scaled) = quad(x2, bq);
    let num = C(if scaled { 1.0 / (x2 * x2) } else { 1.0 }, 0.0);
    e.push(num, den, NumPhase::Const(0.0));

    // Transition: (1 + j f/f3) / quad(f/f4, Q4); f3 = ∞ makes the numerator 1.
    if let (Some(f4), Some(q4)) = (p.f4_hz, p.q4) {
        let x4 = f / f4;
        let (den, scaled) = quad(x4, q4);
        let num = if scaled {
            // (1 + j x3)/x4² = r (r + j f4/f3) with r = 1/x4: no ∞·0 at f = ∞.
            let r = 1.0 / x4;
            C(r * r, r * p.f3_hz.map_or(0.0, |f3| f4 / f3))
        } else {
            C(1.0, p.f3_hz.map_or(0.0, |f3| f / f3))
        };
        let ph = p
            .f3_hz
            .map_or(NumPhase::Const(0.0), |f3| NumPhase::Atan(f / f3));
        e.push(num, den, ph);
    }

    // Upward step: quad(f/f5, Q5) (f5/f6)² / quad(f/f6, Q6). Above f5 each quadratic is
    // divided by its own x², which absorbs the (f5/f6)² exactly since (x5/x6)² = (f6/f5)².
    if let (Some(f5), Some(q5), Some(f6), Some(q6)) = (p.f5_hz, p.q5, p.f6_hz, p.q6) {
        let (x5, x6) = (f / f5, f / f6);
        let (num, den) = if x5 <= 1.0 {
            let g = (f5 / f6) * (f5 / f6);
            let n = quad(x5, q5).0;
            (C(n.0 * g, n.1 * g), quad(x6, q6).0)
        } else {
            let (r5, r6) = (1.0 / x5, 1.0 / x6);
            (C(r5 * r5 - 1.0, r5 / q5), C(r6 * r6 - 1.0, r6 / q6))
        };
        e.push(num, den, NumPhase::Arg);
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    fn log_sweep(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
        let (a, b) = (lo.ln(), hi.ln());
        (0..n).map(move |i| (a + (b - a) * i as f64 / (n - 1) as f64).exp())
    }

    #[test]
    fn wd_is_unity_near_1_hz() {
        let m = Weighting::Wd.magnitude(1.0);
        assert!((m - 1.011).abs() < 0.005, "|W_d(1 Hz)| = {m}");
    }

    #[test]
    fn wk_peaks_near_6_hz_at_about_1_05() {
        let (f_peak, m_peak) = log_sweep(1.0, 20.0, 2000)
            .map(|f| (f, Weighting::Wk.magnitude(f)))
            .fold((0.0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
        assert!((5.0..7.5).contains(&f_peak), "peak at {f_peak} Hz");
        assert!((m_peak - 1.05).abs() < 0.01, "peak {m_peak}");
    }

    #[test]
    fn asymptotes() {
        for w in Weighting::ALL {
            let p = w.parameters();
            // Below f1 the high-pass falls at 40 dB/decade: |H| ∝ f².
            let (fa, fb) = (p.f1_hz * 1e-3, p.f1_hz * 1e-4);
            let ratio = w.magnitude(fa) / w.magnitude(fb);
            assert!(
                (ratio - 100.0).abs() < 0.1,
                "{} low slope {ratio}",
                w.name()
            );
            // Far above f2 the total slope is -40 dB/decade (low-pass) plus -20 dB/decade
            // for a transition with f3 = f4 < ∞, or -40 dB/decade when f3 = ∞.
            let slope_decades = match (p.f4_hz, p.f3_hz) {
                (None, _) => 2.0,
                (Some(_), Some(_)) => 3.0,
                (Some(_), None) => 4.0,
            };
            let (fa, fb) = (p.f2_hz * 1e3, p.f2_hz * 1e4);
            let ratio = w.magnitude(fa) / w.magnitude(fb);
            let want = 10f64.powf(slope_decades);
            assert!(
                (ratio / want - 1.0).abs() < 1e-3,
                "{} high slope {ratio}",
                w.name()
            );
        }
        // In the pass band the step sets the level: (f5/f6)² ≈ 0.5 below it, 1 above it.
        for w in [Weighting::Wk, Weighting::Wj] {
            let p = w.parameters();
            let (f5, f6) = (p.f5_hz.unwrap(), p.f6_hz.unwrap());
            let below = w.magnitude(1.0) / (f5 / f6).powi(2);
            assert!((below - 1.0).abs() < 0.05, "{} {below}", w.name());
        }
        assert!((Weighting::Wj.magnitude(30.0) - 1.0).abs() < 0.02);
    }

    #[test]
    fn edge_frequencies_never_panic() {
        for w in Weighting::ALL {
            assert_eq!(w.magnitude(0.0), 0.0);
            assert_eq!(w.response(0.0), (0.0, 0.0));
            assert_eq!(w.phase_rad(0.0), 0.0);
            assert!(w.magnitude(f64::NAN).is_nan());
            assert!(w.magnitude_squared(f64::NAN).is_nan());
            assert!(w.phase_rad(f64::NAN).is_nan());
            let (re, im) = w.response(f64::NAN);
            assert!(re.is_nan() && im.is_nan());
            assert_eq!(w.magnitude(f64::INFINITY), 0.0);
            assert!(w.phase_rad(f64::INFINITY).is_finite());
            for f in [1e-300, 1e-30, 1e30, 1e300, f64::MAX, f64::MIN_POSITIVE] {
                let m = w.magnitude(f);
                assert!(m.is_finite() && m >= 0.0, "{} at {f}: {m}", w.name());
                let (re, im) = w.response(f);
                assert!(re.is_finite() && im.is_finite());
            }
            // Real filter: even magnitude, conjugate response, odd phase.
            let (re, im) = w.response(3.0);
            assert_eq!(w.response(-3.0), (re, -im));
            assert_eq!(w.magnitude(-3.0), w.magnitude(3.0));
            assert_eq!(w.phase_rad(-3.0), -w.phase_rad(3.0));
        }
    }

    #[test]
    fn phase_is_continuous_and_consistent_with_response() {
        for w in Weighting::ALL {
            let mut prev: Option<f64> = None;
            for f in log_sweep(1e-3, 1e4, 20_000) {
                let ph = w.phase_rad(f);
                if let Some(p) = prev {
                    assert!((ph - p).abs() < 0.05, "{} jumps at {f} Hz", w.name());
                }
                prev = Some(ph);
                let (re, im) = w.response(f);
                let m = w.magnitude(f);
                assert!((re.hypot(im) - m).abs() <= 1e-12 * m.max(1e-300));
                assert!((ph.cos() * m - re).abs() <= 1e-9 * m);
                assert!((ph.sin() * m - im).abs() <= 1e-9 * m);
            }
            // Low-frequency limit of the unwrapped phase is the high-pass's +π.
            assert!((w.phase_rad(1e-6) - PI).abs() < 1e-3, "{}", w.name());
        }
    }

    #[test]
    fn names_round_trip() {
        for w in Weighting::ALL {
            assert_eq!(Weighting::from_name(w.name()), Some(w));
            let short: String = w.name().chars().filter(|&c| c != '_').collect();
            assert_eq!(Weighting::from_name(&short), Some(w));
            assert_eq!(Weighting::from_name(&short.to_lowercase()), Some(w));
            assert_eq!(Weighting::from_name(&short.to_uppercase()), Some(w));
        }
        for bad in ["", "W", "W_", "W_b", "Wkk", "k", "Xk", "W_ké", "W\u{16b}"] {
            assert_eq!(Weighting::from_name(bad), None, "{bad:?}");
        }
    }
}
