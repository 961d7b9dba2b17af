//! ISO 8608 road roughness: displacement PSDs and seeded synthetic elevation records.
//!
//! ISO 8608 (5.3, Table 1 of the 1995 edition; clause numbering differs in the 2016
//! edition) fits a measured road by the one-sided displacement PSD
//!
//! ```text
//! G_d(n) = G_d(n0) · (n / n0)^(−w),   n0 = 0.1 cycles/m,  w = 2
//! ```
//!
//! and names eight classes A … H by the geometric mean `G_d(n0) = 16·4^k × 10⁻⁶ m³`
//! (k = 0 for A … 7 for H): each class is a factor 4 (6 dB in elevation) rougher than the
//! one before. The class spectra are tabulated over the octave bands centred 1/64 …
//! 2 cycles/m, i.e. between the band edges `0.011 = (1/64)/√2` and `2.83 = 2·√2` cycles/m;
//! outside that band [`RoadPsd::spatial`] returns 0 rather than extrapolating a
//! power law whose integral diverges at `n → 0`.
//!
//! **PSD convention.** Every PSD here is *one-sided*: the variance of the elevation is
//! `σ² = ∫₀^∞ G_d(n) dn` (m²) and, at a constant speed `v`, the temporal PSD is
//! `G(f) = G_d(f / v) / v` (m²/Hz) with `σ² = ∫₀^∞ G(f) df` — the same variance, since
//! `df = v dn`.
//!
//! [`synthesize`] turns a PSD into an elevation history seen by a wheel at constant speed,
//! as a sum of cosines with seeded random phases evaluated by an inverse FFT, so the same
//! seed always gives the same record (the generator is the workspace's one seeded
//! generator, [`Rng`], SplitMix64).

use crate::error::Error;
use crate::fft::fft_in_place;
use seatdyn_rng::Rng;
use std::f64::consts::PI;

/// Reference spatial frequency `n0` of the ISO 8608 fit (cycles/m).
pub const N0: f64 = 0.1;
/// Waviness `w` of the ISO 8608 class spectra (the exponent of `n`).
pub const WAVINESS: f64 = 2.0;
/// Lower edge of the ISO 8608 tabulated band, `(1/64)/√2` cycles/m (rounded as printed).
pub const N_MIN: f64 = 0.011;
/// Upper edge of the ISO 8608 tabulated band, `2·√2` cycles/m (rounded as printed).
pub const N_MAX: f64 = 2.83;

/// Largest record [`synthesize`] will build (FFT length), to bound memory (~270 MB).
pub const MAX_SAMPLES: usize = 1 << 24;

/// An ISO 8608 road class.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum RoadClass {
    A,
    B,
    C,
    D,
    E,
    F,
    G,
    H,
}

impl RoadClass {
    /// Every class, smoothest first.
    pub const ALL: [RoadClass; 8] = [
        RoadClass::A,
        RoadClass::B,
        RoadClass::C,
        RoadClass::D,
        RoadClass::E,
        RoadClass::F,
        RoadClass::G,
        RoadClass::H,
    ];

    /// `k` in `G_d(n0) = 16·4^k × 10⁻⁶ m³`: 0 for A … 7 for H.
    pub fn index(self) -> u32 {
        self as u32
    }

    /// The class letter, `"A"` … `"H"`.
    pub fn name(self) -> &'static str {
        ["A", "B", "C", "D", "E", "F", "G", "H"][self as usize]
    }

    /// Parses a class letter (`"C"`, `"c"`, `" C "`, `"class C"`).
    pub fn parse(s: &str) -> Result<Self, Error> {
        let t = s.trim();
        let t = t
            .strip_prefix("class")
            .or_else(|| t.strip_prefix("Class"))
            .map_or(t, str::trim);
        let mut chars = t.chars();
        match (chars.next(), chars.next()) {
            (Some(c), None) => RoadClass::ALL
                .into_iter()
                .find(|k| k.name().starts_with(c.to_ascii_uppercase()))
                .ok_or_else(|| Error::from(format!("`{s}`: ISO 8608 road classes are A to H"))),
            _ => Err(Error::from(format!(
                "`{s}`: expected one ISO 8608 class letter, A to H"
            ))),
        }
    }

    /// Geometric-mean displacement PSD at `n0`, `G_d(n0) = 16·4^k × 10⁻⁶` m³ (ISO 8608
    /// Table 1, "geometric mean" column).
    pub fn gd_n0(self) -> f64 {
        16e-6 * 4f64.powi(self.index() as i32)
    }

    /// Class limits of `G_d(n0)` in m³: the geometric mean ÷ 2 and × 2 (ISO 8608 Table 1
    /// lower/upper limits, 8·4^k and 32·4^k × 10⁻⁶). Class A has no lower limit and class H
    /// no upper one, so every positive `G_d(n0)` falls in exactly one class.
    pub fn gd_n0_limits(self) -> (Option<f64>, Option<f64>) {
        let gm = self.gd_n0();
        let lower = (self != RoadClass::A).then_some(gm / 2.0);
        let upper = (self != RoadClass::H).then_some(gm * 2.0);
        (lower, upper)
    }

    /// The class whose limits contain a fitted `G_d(n0)` (m³); a value on a limit belongs
    /// to the rougher class. `None` for a non-positive or non-finite value.
    pub fn classify(gd_n0: f64) -> Option<Self> {
        if !(gd_n0 > 0.0 && gd_n0.is_finite()) {
            return None;
        }
        RoadClass::ALL.into_iter().rev().find(|c| {
            let (lo, _) = c.gd_n0_limits();
            lo.is_none_or(|lo| gd_n0 >= lo)
        })
    }
}

/// One power-law piece `G(n) = g_a (n/n_a)^p` on `[lo, hi]` (cycles/m, m³).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Segment {
    lo: f64,
    hi: f64,
    n_a: f64,
    g_a: f64,
    p: f64,
}

impl Segment {
    fn eval(&self, n: f64) -> f64 {
        self.g_a * (n / self.n_a).powf(self.p)
    }

    /// Exact `∫ G dn` over `[a, b] ∩ [lo, hi]`.
    fn integral(&self, a: f64, b: f64) -> f64 {
        let (a, b) = (a.max(self.lo), b.min(self.hi));
        if !(b > a) {
            return 0.0;
        }
        let q = self.p + 1.0;
        let (la, lb) = ((a / self.n_a).ln(), (b / self.n_a).ln());
        // ((b/n_a)^q − (a/n_a)^q)/q, written to stay accurate as q → 0 (p = −1).
        let shape = if q.abs() < 1e-12 {
            lb - la
        } else {
            (q * la).exp() * (q * (lb - la)).exp_m1() / q
        };
        self.g_a * self.n_a * shape
    }
}

/// A one-sided road displacement PSD `G_d(n)` (m³ against cycles/m): an ISO 8608 class, or
/// a user table interpolated linearly in log-log coordinates (a power law between points).
#[derive(Clone, Debug, PartialEq)]
pub struct RoadPsd {
    class: Option<RoadClass>,
    segments: Vec<Segment>,
}

impl RoadPsd {
    /// The ISO 8608 class spectrum on `N_MIN ..= N_MAX`.
    pub fn class(c: RoadClass) -> Self {
        RoadPsd {
            class: Some(c),
            segments: vec![Segment {
                lo: N_MIN,
                hi: N_MAX,
                n_a: N0,
                g_a: c.gd_n0(),
                p: -WAVINESS,
            }],
        }
    }

    /// A measured or specified PSD from `(n cycles/m, G_d m³)` pairs: `n` strictly
    /// increasing, both finite and positive (log-log interpolation needs `G > 0`). The PSD
    /// is 0 outside the first and last `n`.
    pub fn table(points: &[(f64, f64)]) -> Result<Self, Error> {
        if points.len() < 2 {
            return Err(Error::from(
                "a road PSD table needs at least two (n, G_d) points",
            ));
        }
        for (i, &(n, g)) in points.iter().enumerate() {
            if !(n > 0.0 && n.is_finite() && g > 0.0 && g.is_finite()) {
                return Err(Error::from(format!(
                    "point {i}: ({n}, {g}); n and G_d must be finite and positive"
                )));
            }
        }
        let mut segments = Vec::with_capacity(points.len() - 1);
        for (i, w) in points.windows(2).enumerate() {
            let ((n1, g1), (n2, g2)) = (w[0], w[1]);
            if !(n2 > n1) {
                return Err(Error::from(format!(
                    "point {}: n = {n2} does not increase",
                    i + 1
                )));
            }
            let p = (g2 / g1).ln() / (n2 / n1).ln();
            segments.push(Segment {
                lo: n1,
                hi: n2,
                n_a: n1,
                g_a: g1,
                p,
            });
        }
        Ok(RoadPsd {
            class: None,
            segments,
        })
    }

    /// The ISO 8608 class this PSD was built from, if any.
    pub fn road_class(&self) -> Option<RoadClass> {
        self.class
    }

    /// Spatial band `(n_lo, n_hi)` (cycles/m) outside which the PSD is 0.
    pub fn spatial_band(&self) -> (f64, f64) {
        let first = self.segments.first().map_or(0.0, |s| s.lo);
        let last = self.segments.last().map_or(0.0, |s| s.hi);
        (first, last)
    }

    /// The temporal frequencies (Hz) where the PSD is not zero at speed `v` (m/s): the
    /// spatial band times `v`. A quadrature over a band that crosses its ends meets a jump.
    pub fn temporal_support(&self, speed_m_s: f64) -> (f64, f64) {
        let lo = self.segments.first().map_or(0.0, |s| s.lo);
        let hi = self.segments.last().map_or(0.0, |s| s.hi);
        (lo * speed_m_s, hi * speed_m_s)
    }

    /// One-sided displacement PSD `G_d(n)` in m³ at `n` cycles/m; 0 outside the band (and
    /// for `n < 0`, which a one-sided PSD does not have); NaN for NaN.
    pub fn spatial(&self, n: f64) -> f64 {
        if n.is_nan() {
            return f64::NAN;
        }
        self.segments
            .iter()
            .find(|s| n >= s.lo && n <= s.hi)
            .map_or(0.0, |s| s.eval(n))
    }

    /// One-sided temporal PSD `G(f) = G_d(f/v)/v` in m²/Hz seen at speed `v` (m/s).
    /// NaN when the speed is not finite and positive or `f` is NaN.
    pub fn temporal(&self, f_hz: f64, speed_m_s: f64) -> f64 {
        if !(speed_m_s > 0.0 && speed_m_s.is_finite()) {
            return f64::NAN;
        }
        self.spatial(f_hz / speed_m_s) / speed_m_s
    }

    /// `∫ G_d dn` over `[n_a, n_b]` (m²), exact for the power-law pieces.
    pub fn spatial_integral(&self, n_a: f64, n_b: f64) -> f64 {
        if n_a.is_nan() || n_b.is_nan() {
            return f64::NAN;
        }
        self.segments.iter().map(|s| s.integral(n_a, n_b)).sum()
    }

    /// `∫ G df` over `[f_a, f_b]` Hz at speed `v` (m²): the spatial integral over
    /// `[f_a/v, f_b/v]`. NaN for a bad speed.
    pub fn temporal_integral(&self, f_a: f64, f_b: f64, speed_m_s: f64) -> f64 {
        if !(speed_m_s > 0.0 && speed_m_s.is_finite()) {
            return f64::NAN;
        }
        self.spatial_integral(f_a / speed_m_s, f_b / speed_m_s)
    }

    /// Elevation variance `σ² = ∫₀^∞ G_d dn` (m²). For a class this is
    /// `G_d(n0) n0² (1/N_MIN − 1/N_MAX)`.
    pub fn variance(&self) -> f64 {
        self.spatial_integral(0.0, f64::INFINITY)
    }
}

/// A seeded synthetic road elevation history (m) sampled every `dt_s` for `duration_s`, as
/// seen by a wheel at constant `speed_m_s`, whose one-sided PSD is `psd.temporal(·, v)`.
///
/// Method: `N` = the next power of two ≥ `duration/dt` samples, `Δf = 1/(N dt)`;
/// `z(t) = Σ_k A_k cos(2π k Δf t + φ_k)` with `φ_k` uniform from [`Rng`]`(seed)` and
/// `A_k² / 2 = ∫ G df` over bin `k` (`[(k−½)Δf, (k+½)Δf]`), for `k = 1 … N/2 − 1`; evaluated
/// by one inverse FFT and truncated to `round(duration/dt)` samples. Content at or
/// above `(N/2 − ½)Δf ≈ 1/(2 dt)` is dropped (choose `dt` so that the Nyquist frequency
/// covers `N_MAX · v` if the full variance matters).
///
/// Because the amplitudes are deterministic and the frequencies are harmonics of the
/// record period, a record whose length is exactly a power of two samples has a sample
/// variance equal to the band-limited `∫ G df` to rounding, whatever the seed; a shorter
/// (truncated) record matches it statistically.
pub fn synthesize(
    psd: &RoadPsd,
    speed_m_s: f64,
    duration_s: f64,
    dt_s: f64,
    seed: u64,
) -> Result<Vec<f64>, Error> {
    if !(speed_m_s > 0.0 && speed_m_s.is_finite()) {
        return Err(Error::from(format!(
            "speed must be finite and positive, got {speed_m_s}"
        )));
    }
    if !(dt_s > 0.0 && dt_s.is_finite()) {
        return Err(Error::from(format!(
            "time step must be finite and positive, got {dt_s}"
        )));
    }
    if !(duration_s > 0.0 && duration_s.is_finite()) {
        return Err(Error::from(format!(
            "duration must be finite and positive, got {duration_s}"
        )));
    }
    let n_req = (duration_s / dt_s).round();
    if !(n_req >= 2.0) {
        return Err(Error::from(format!(
            "duration {duration_s} s at dt = {dt_s} s gives fewer than two samples"
        )));
    }
    if n_req > MAX_SAMPLES as f64 {
        return Err(Error::from(format!(
            "{n_req} samples requested; at most {MAX_SAMPLES} are supported"
        )));
    }
    let n_out = n_req as usize;
    let n = n_out.next_power_of_two();
    let df = 1.0 / (n as f64 * dt_s);

    let mut rng = Rng::new(seed);
    let mut re = vec![0.0; n];
    let mut im = vec![0.0; n];
    for k in 1..n / 2 {
        let f = k as f64 * df;
        let power = psd.temporal_integral(f - 0.5 * df, f + 0.5 * df, speed_m_s);
        // Draw the phase for every bin, even empty ones, so that the phase of a given bin
        // does not depend on which other bins the PSD happens to cover.
        let phi = 2.0 * PI * rng.uniform();
        if power > 0.0 {
            let a = (2.0 * power).sqrt();
            re[k] = a * phi.cos();
            im[k] = a * phi.sin();
        }
    }
    fft_in_place(&mut re, &mut im, true);
    re.truncate(n_out);
    Ok(re)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn class_values_follow_16_times_4_to_the_k() {
        // ISO 8608 Table 1 geometric means: 16, 64, 256, ..., 262144 × 10⁻⁶ m³.
        let want = [
            16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0, 65536.0, 262144.0,
        ];
        for (c, w) in RoadClass::ALL.into_iter().zip(want) {
            assert!((c.gd_n0() / (w * 1e-6) - 1.0).abs() < 1e-12);
            let psd = RoadPsd::class(c);
            assert!((psd.spatial(N0) / c.gd_n0() - 1.0).abs() < 1e-12);
            // w = 2: one decade up in n is two decades down in G_d.
            assert!((psd.spatial(1.0) / psd.spatial(0.1) - 0.01).abs() < 1e-12);
            assert_eq!(RoadClass::classify(c.gd_n0()), Some(c));
            assert_eq!(RoadClass::parse(c.name()), Ok(c));
        }
        assert_eq!(RoadClass::parse(" class c "), Ok(RoadClass::C));
        for bad in ["", "I", "AB", "é", "class"] {
            assert!(RoadClass::parse(bad).is_err(), "{bad:?}");
        }
        assert_eq!(RoadClass::classify(1e-9), Some(RoadClass::A));
        assert_eq!(RoadClass::classify(1.0), Some(RoadClass::H));
        assert_eq!(RoadClass::classify(32e-6), Some(RoadClass::B));
        assert_eq!(RoadClass::classify(f64::NAN), None);
    }

    #[test]
    fn band_edges_and_bad_input() {
        let psd = RoadPsd::class(RoadClass::C);
        assert_eq!(psd.spatial(0.0109), 0.0);
        assert_eq!(psd.spatial(2.84), 0.0);
        assert_eq!(psd.spatial(-1.0), 0.0);
        assert!(psd.spatial(N_MIN) > 0.0 && psd.spatial(N_MAX) > 0.0);
        assert!(psd.spatial(f64::NAN).is_nan());
        assert!(psd.temporal(1.0, 0.0).is_nan());
        assert!(psd.temporal(1.0, f64::NAN).is_nan());
        assert!(RoadPsd::table(&[(0.1, 1e-6)]).is_err());
        assert!(RoadPsd::table(&[(0.1, 1e-6), (0.1, 2e-6)]).is_err());
        assert!(RoadPsd::table(&[(0.1, 1e-6), (0.2, 0.0)]).is_err());
        assert!(RoadPsd::table(&[(0.1, 1e-6), (f64::NAN, 1e-6)]).is_err());
    }

    #[test]
    fn temporal_psd_conserves_variance() {
        // G(f) = G_d(f/v)/v and df = v dn: the same variance in both domains.
        let psd = RoadPsd::class(RoadClass::D);
        let v = 25.0;
        assert!((psd.temporal(2.5, v) - psd.spatial(0.1) / v).abs() < 1e-18);
        let spatial = psd.variance();
        let temporal = psd.temporal_integral(0.0, 1e6, v);
        assert!((temporal / spatial - 1.0).abs() < 1e-12);
        // Closed form for w = 2.
        let closed = RoadClass::D.gd_n0() * N0 * N0 * (1.0 / N_MIN - 1.0 / N_MAX);
        assert!((spatial / closed - 1.0).abs() < 1e-12);
    }

    #[test]
    fn table_interpolates_log_log_and_integrates_exactly() {
        // A table sampled from a class spectrum reproduces it between the points.
        let c = RoadPsd::class(RoadClass::B);
        let pts: Vec<(f64, f64)> = [0.02, 0.1, 0.5, 2.0]
            .iter()
            .map(|&n| (n, c.spatial(n)))
            .collect();
        let t = RoadPsd::table(&pts).unwrap();
        for n in [0.02, 0.03, 0.1, 0.37, 1.9] {
            assert!((t.spatial(n) / c.spatial(n) - 1.0).abs() < 1e-12, "{n}");
        }
        assert_eq!(t.spatial(0.019), 0.0);
        let exact = RoadClass::B.gd_n0() * N0 * N0 * (1.0 / 0.02 - 1.0 / 2.0);
        assert!((t.variance() / exact - 1.0).abs() < 1e-12);
        // A flat (p = 0) and a p = −1 piece integrate to their closed forms.
        let flat = RoadPsd::table(&[(1.0, 2.0), (3.0, 2.0)]).unwrap();
        assert!((flat.variance() - 4.0).abs() < 1e-12);
        let inv = RoadPsd::table(&[(1.0, 1.0), (10.0, 0.1)]).unwrap();
        assert!((inv.variance() - 10f64.ln()).abs() < 1e-12);
    }

    #[test]
    fn fft_matches_direct_sum() {
        let n = 16;
        let mut re: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).sin()).collect();
        let mut im: Vec<f64> = (0..n).map(|i| (i as f64 * 0.3).cos()).collect();
        let (r0, i0) = (re.clone(), im.clone());
        fft_in_place(&mut re, &mut im, true);
        for k in 0..n {
            let (mut sr, mut si) = (0.0, 0.0);
            for j in 0..n {
                let a = 2.0 * PI * (j * k) as f64 / n as f64;
                sr += r0[j] * a.cos() - i0[j] * a.sin();
                si += r0[j] * a.sin() + i0[j] * a.cos();
            }
            assert!((re[k] - sr).abs() < 1e-12 && (im[k] - si).abs() < 1e-12);
        }
    }

    #[test]
    fn full_period_record_has_the_psd_variance() {
        // 2^15 samples at 100 Hz: the record is one period of every component, so its
        // sample variance is Σ A_k²/2 = Σ ∫_bin G df. At 20 m/s the class band is
        // 0.22–56.6 Hz, inside the bins (Δf/2 = 0.0015 Hz to ≈ 50 Hz), so this is
        // ∫ G df up to Nyquist: 1e-9 relative covers rounding only.
        let psd = RoadPsd::class(RoadClass::C);
        let (v, dt) = (20.0, 0.01);
        let n = 1usize << 15;
        let z = synthesize(&psd, v, n as f64 * dt, dt, 7).unwrap();
        assert_eq!(z.len(), n);
        let mean = z.iter().sum::<f64>() / n as f64;
        let var = z.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n as f64;
        let df = 1.0 / (n as f64 * dt);
        let band = psd.temporal_integral(0.5 * df, (n as f64 / 2.0 - 0.5) * df, v);
        assert!(mean.abs() < 1e-12, "{mean}");
        assert!((var / band - 1.0).abs() < 1e-9, "{var} vs {band}");
        // Same seed, same record; another seed, another record of the same variance.
        assert_eq!(z, synthesize(&psd, v, n as f64 * dt, dt, 7).unwrap());
        let other = synthesize(&psd, v, n as f64 * dt, dt, 8).unwrap();
        assert_ne!(z, other);
        let var8 = other.iter().map(|x| x * x).sum::<f64>() / n as f64;
        assert!((var8 / band - 1.0).abs() < 1e-9);
    }

    #[test]
    fn periodogram_follows_the_psd() {
        // One-sided periodogram 2|X_k|²/(N² Δf) at harmonic k equals the bin's mean G.
        let psd = RoadPsd::class(RoadClass::B);
        let (v, dt) = (15.0, 0.02);
        let n = 1usize << 13;
        let z = synthesize(&psd, v, n as f64 * dt, dt, 3).unwrap();
        let df = 1.0 / (n as f64 * dt);
        for k in [40usize, 200, 1000, 3000] {
            let (mut xr, mut xi) = (0.0, 0.0);
            for (i, x) in z.iter().enumerate() {
                let a = -2.0 * PI * ((k * i) % n) as f64 / n as f64;
                xr += x * a.cos();
                xi += x * a.sin();
            }
            let p = 2.0 * (xr * xr + xi * xi) / ((n * n) as f64 * df);
            let g = psd.temporal(k as f64 * df, v);
            assert!((p / g - 1.0).abs() < 1e-3, "k={k}: {p} vs {g}");
        }
    }

    #[test]
    fn truncated_records_match_statistically() {
        // 300 s of a 327.68 s period: no longer exact, but with thousands of components
        // of random phase the variance stays within a few per cent of ∫ G df.
        let psd = RoadPsd::class(RoadClass::D);
        let v = 20.0;
        for seed in 0..5 {
            let z = synthesize(&psd, v, 300.0, 0.01, seed).unwrap();
            assert_eq!(z.len(), 30_000);
            let var = z.iter().map(|x| x * x).sum::<f64>() / z.len() as f64;
            let want = psd.variance();
            assert!(
                (var / want - 1.0).abs() < 0.05,
                "seed {seed}: {var} vs {want}"
            );
        }
    }

    #[test]
    fn synthesize_rejects_bad_input() {
        let psd = RoadPsd::class(RoadClass::A);
        assert!(synthesize(&psd, 0.0, 10.0, 0.01, 1).is_err());
        assert!(synthesize(&psd, 10.0, -1.0, 0.01, 1).is_err());
        assert!(synthesize(&psd, 10.0, 10.0, 0.0, 1).is_err());
        assert!(synthesize(&psd, 10.0, 0.01, 0.01, 1).is_err());
        assert!(synthesize(&psd, 10.0, 1e9, 1e-3, 1).is_err());
        assert!(synthesize(&psd, f64::NAN, 10.0, 0.01, 1).is_err());
    }
}
