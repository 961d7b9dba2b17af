//! ISO 2631-5:2018 spinal dose of a seat's vertical acceleration: the seat-to-lumbar-spine
//! transfer, the dose of the response's positive peaks, the daily dose, the compressive
//! stress and the risk factor R with its probability. Model-free.
//!
//! Constants (docs/decisions.md "ISO 2631-5"): the transfer's zero and poles, `D_z = 1.07
//! (Σ A_i⁶)^(1/6)`, `m_z`, the ultimate strength `S_u,i = 6.75 − S_age (b + i)` MPa with
//! `S_age` 0.052 (male) / 0.039 (female) MPa a year, the static stress `m_z · 9.81` and the
//! Weibull constants, all of ISO 2631-5:2018 clause 5 and Annex C (Formulae C.1–C.5,
//! Table C.1). Second source: the standard's own Annex C worked example (five 40 m/s² peaks
//! a day, male, from age 20 for 20 years at 120 days a year: D_zd = 55.97 m/s², R = 1.22,
//! P = 0.37), as the public `phonometry` implementation transcribes it; the unit test below
//! reproduces it. (An earlier draft took the 2004 edition's `6.75 − 0.066 (b + i)` and
//! `c = 0.25`, which gives R = 1.36 there.)

use crate::Error;
use std::f64::consts::PI;

/// The spinal transfer's zero pair (rad/s, damping ratio).
pub const ZERO: (f64, f64) = (34.0, 0.35);
/// Its pole pairs (rad/s, damping ratio).
pub const POLES: [(f64, f64); 6] = [
    (31.0, 0.21),
    (230.0, 0.88),
    (260.0, 0.80),
    (320.0, 0.40),
    (380.0, 0.75),
    (420.0, 0.65),
];
/// `D_z = DOSE_FACTOR (Σ A_i⁶)^(1/6)`.
pub const DOSE_FACTOR: f64 = 1.07;
/// Compressive stress per unit dose, male and female (MPa per m/s²).
pub const M_Z_MALE: f64 = 0.029;
pub const M_Z_FEMALE: f64 = 0.025;
/// Age slope of the ultimate lumbar strength, male and female (MPa a year, Formula C.4).
pub const STRENGTH_AGE_SLOPE_MALE: f64 = 0.052;
pub const STRENGTH_AGE_SLOPE_FEMALE: f64 = 0.039;
/// The acceleration of gravity in the static stress `m_z · 9.81` (Annex C, as printed).
const STATIC_G: f64 = 9.81;
/// Weibull scale and shape of the probability of an adverse effect, male and female.
pub const WEIBULL_MALE: (f64, f64) = (1.613, 2.799);
pub const WEIBULL_FEMALE: (f64, f64) = (0.959, 3.709);

/// The exposure the dose is extrapolated to (the R factor's assumptions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exposure {
    /// Daily exposure (s).
    pub daily_s: f64,
    /// Exposure days a year.
    pub days_per_year: f64,
    /// Age at the start of exposure and years exposed.
    pub start_age_years: f64,
    pub years: u32,
}

impl Default for Exposure {
    /// 8 h a day, 240 days a year, from age 20 for 40 years.
    fn default() -> Self {
        Exposure {
            daily_s: 8.0 * 3600.0,
            days_per_year: 240.0,
            start_age_years: 20.0,
            years: 40,
        }
    }
}

/// The spinal dose of one seat record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpinalDose {
    /// Acceleration dose of the measured record (m/s²).
    pub d_z_m_s2: f64,
    /// Daily dose (m/s²), extrapolated by `(t_d/t_m)^(1/6)`.
    pub d_zd_m_s2: f64,
    /// Daily compressive dose `S_d = m_z D_zd` (MPa), male and female.
    pub s_d_male_mpa: f64,
    pub s_d_female_mpa: f64,
    /// Risk factor R (male; female) and the probability of an adverse health effect.
    pub r_factor: f64,
    pub r_factor_female: f64,
    pub probability_male: f64,
    pub probability_female: f64,
}

/// Bilinear biquad (prewarped at its own frequency) of `(b2 s² + b1 s + b0)/(s² + a1 s +
/// a0)`: coefficients `[b0, b1, b2, a1, a2]` of the difference equation.
fn biquad(num: [f64; 3], den: [f64; 2], w_warp: f64, fs: f64) -> [f64; 5] {
    let k = w_warp / (w_warp / (2.0 * fs)).tan();
    let (b0, b1, b2) = (num[0], num[1], num[2]);
    let (a0, a1) = (den[0], den[1]);
    let d = k * k + a1 * k + a0;
    [
        (b2 * k * k + b1 * k + b0) / d,
        (2.0 * b0 - 2.0 * b2 * k * k) / d,
        (b2 * k * k - b1 * k + b0) / d,
        (2.0 * a0 - 2.0 * k * k) / d,
        (k * k - a1 * k + a0) / d,
    ]
}

/// The seat-to-spine response (m/s²) of a seat acceleration `a` sampled at `fs_hz`: unit
/// gain at 0 Hz, the zero pair with the first pole pair, the other pole pairs alone.
pub fn spine_response(a: &[f64], fs_hz: f64) -> Result<Vec<f64>, Error> {
    if !(fs_hz >= 400.0 && fs_hz.is_finite()) {
        return Err(Error::Invalid(format!(
            "ISO 2631-5 needs at least 400 Hz sampling (its poles reach 67 Hz), got {fs_hz} Hz"
        )));
    }
    let mut sections = Vec::new();
    let (wz, zz) = ZERO;
    let (w1, z1) = POLES[0];
    let g = (w1 * w1) / (wz * wz);
    sections.push(biquad(
        [g * wz * wz, g * 2.0 * zz * wz, g],
        [w1 * w1, 2.0 * z1 * w1],
        w1,
        fs_hz,
    ));
    for &(w, z) in &POLES[1..] {
        sections.push(biquad([w * w, 0.0, 0.0], [w * w, 2.0 * z * w], w, fs_hz));
    }
    let mut y = a.to_vec();
    for s in &sections {
        let (mut x1, mut x2, mut y1, mut y2) = (0.0, 0.0, 0.0, 0.0);
        for v in y.iter_mut() {
            let x0 = *v;
            let out = s[0] * x0 + s[1] * x1 + s[2] * x2 - s[3] * y1 - s[4] * y2;
            (x2, x1, y2, y1) = (x1, x0, y1, out);
            *v = out;
        }
    }
    Ok(y)
}

/// The positive peaks of `r`: the largest value of each run of positive samples between
/// zero crossings.
pub fn positive_peaks(r: &[f64]) -> Vec<f64> {
    let mut peaks = Vec::new();
    let mut current: Option<f64> = None;
    for &v in r {
        if v > 0.0 {
            current = Some(current.map_or(v, |c: f64| c.max(v)));
        } else if let Some(c) = current.take() {
            peaks.push(c);
        }
    }
    peaks.extend(current);
    peaks
}

/// `D = 1.07 (Σ A_i⁶)^(1/6)` of the positive peaks of a spine response (m/s²).
pub fn dose_of_response(r: &[f64]) -> f64 {
    let s: f64 = positive_peaks(r).iter().map(|a| a.powi(6)).sum();
    DOSE_FACTOR * s.powf(1.0 / 6.0)
}

/// R = [Σ_{i=0..n−1} (S_d N^(1/6) / (S_u,i − S_stat))⁶]^(1/6) over the years of `exp`
/// (Formula C.3), with `S_u,i = 6.75 − age_slope (b + i)` (C.4) and `S_stat = m_z · 9.81`.
pub fn r_factor(s_d_mpa: f64, exp: &Exposure, m_z: f64, age_slope: f64) -> f64 {
    let n6 = exp.days_per_year.powf(1.0 / 6.0);
    let sum: f64 = (0..exp.years)
        .map(|i| {
            let s_u = 6.75 - age_slope * (exp.start_age_years + f64::from(i));
            (s_d_mpa * n6 / (s_u - m_z * STATIC_G)).powi(6)
        })
        .sum();
    sum.powf(1.0 / 6.0)
}

/// Weibull probability of an adverse effect at risk factor `r`.
pub fn probability(r: f64, (alpha, beta): (f64, f64)) -> f64 {
    1.0 - (-(r / alpha).powf(beta)).exp()
}

/// The spinal dose of a seat acceleration record of `duration_s` (its length over the rate).
pub fn spinal_dose(a: &[f64], fs_hz: f64, exp: &Exposure) -> Result<SpinalDose, Error> {
    let t_m = a.len() as f64 / fs_hz;
    if !(t_m > 0.0) || !(exp.daily_s > 0.0) {
        return Err(Error::Invalid(
            "spinal dose of an empty record or of no daily exposure".into(),
        ));
    }
    let d_z = dose_of_response(&spine_response(a, fs_hz)?);
    let d_zd = d_z * (exp.daily_s / t_m).powf(1.0 / 6.0);
    let (sm, sf) = (M_Z_MALE * d_zd, M_Z_FEMALE * d_zd);
    let rm = r_factor(sm, exp, M_Z_MALE, STRENGTH_AGE_SLOPE_MALE);
    let rf = r_factor(sf, exp, M_Z_FEMALE, STRENGTH_AGE_SLOPE_FEMALE);
    Ok(SpinalDose {
        d_z_m_s2: d_z,
        d_zd_m_s2: d_zd,
        s_d_male_mpa: sm,
        s_d_female_mpa: sf,
        r_factor: rm,
        r_factor_female: rf,
        probability_male: probability(rm, WEIBULL_MALE),
        probability_female: probability(rf, WEIBULL_FEMALE),
    })
}

/// `|H(jω)|` of the continuous transfer at `f_hz` (for checks and the test sheet).
pub fn transfer_magnitude(f_hz: f64) -> f64 {
    let w = 2.0 * PI * f_hz;
    let pair =
        |(wn, z): (f64, f64)| ((wn * wn - w * w).powi(2) + (2.0 * z * wn * w).powi(2)).sqrt();
    let mut m = pair(ZERO) / (ZERO.0 * ZERO.0);
    for &p in &POLES {
        m *= p.0 * p.0 / pair(p);
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISO 2631-5:2018 Annex C's worked example: five response peaks of 40 m/s² a day, a
    /// male exposed from age 20 for 20 years at 120 days a year: D_zd = 55.97 m/s²,
    /// R = 1.22, P = 0.37 (the standard's printed values, to their digits).
    #[test]
    fn annex_c_worked_example() {
        let d_zd = dose_of_response(&[
            0.0, 40.0, -1.0, 40.0, -1.0, 40.0, -1.0, 40.0, -1.0, 40.0, 0.0,
        ]);
        assert!((d_zd - 55.97).abs() < 0.005, "{d_zd}");
        let exp = Exposure {
            daily_s: 1.0,
            days_per_year: 120.0,
            start_age_years: 20.0,
            years: 20,
        };
        let r = r_factor(M_Z_MALE * d_zd, &exp, M_Z_MALE, STRENGTH_AGE_SLOPE_MALE);
        assert!((r - 1.22).abs() < 0.005, "{r}");
        let p = probability(r, WEIBULL_MALE);
        assert!((p - 0.37).abs() < 0.005, "{p}");
    }
}
