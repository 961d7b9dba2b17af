//! ISO 2631-1:1997 evaluation data and rules for a seated person, plus the EU whole-body
//! values of Directive 2002/44/EC, in one place so that every number carries its clause.
//!
//! Sources: the clause and equation numbers are ISO 2631-1:1997's. The multiplying factors,
//! the comfort scale, the additional-method ratios and the Directive values agree with the
//! standard as quoted by independent secondary sources (the standard's own text could not
//! be consulted here). The caution-zone boundaries of Figure B.1 are read from the figure as
//! reproduced in the literature and are marked *unverified* below.

use crate::error::Error;
use crate::metrics::Summary;
use crate::weighting::Weighting;

// ---------------------------------------------------------------------------------------
// Multiplying factors and the vibration total value.
// ---------------------------------------------------------------------------------------

/// What the evaluation is for: the factors differ (clause 7 health, clause 8 comfort).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Purpose {
    Health,
    Comfort,
}

/// Where on a seated person the vibration is measured (ISO 2631-1 5.3, Figure 1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Location {
    SeatSurface,
    Backrest,
    Feet,
}

/// Basicentric axis: translations x (fore-aft), y (lateral), z (vertical) and rotations
/// about them (roll r_x, pitch r_y, yaw r_z).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    X,
    Y,
    Z,
    Roll,
    Pitch,
    Yaw,
}

/// A multiplying factor with the weighting it applies to.
///
/// For rotations `k` is in m/rad: `k · a_w` turns a weighted rotational acceleration in
/// rad/s² into an equivalent m/s² for the vibration total value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Factor {
    pub k: f64,
    pub weighting: Weighting,
    /// Where the number is stated.
    pub clause: &'static str,
}

/// The multiplying factor `k` and weighting for a seated person, or `None` where the
/// standard gives none (e.g. health at the backrest or feet, health for rotations: clause
/// 7.2 assesses health on the seat pan only).
///
/// - Health, seat surface (7.2.3): x `W_d` 1.4, y `W_d` 1.4, z `W_k` 1.0.
/// - Comfort, seat surface (8.2.2): x `W_d` 1, y `W_d` 1, z `W_k` 1; roll `W_e`
///   0.63 m/rad, pitch `W_e` 0.40 m/rad, yaw `W_e` 0.20 m/rad.
/// - Comfort, backrest (8.2.2): x `W_c` 0.8, y `W_d` 0.5, z `W_d` 0.4.
/// - Comfort, feet (8.2.2): x `W_k` 0.25, y `W_k` 0.25, z `W_k` **0.4** (not 0.25).
pub fn multiplying_factor(purpose: Purpose, location: Location, axis: Axis) -> Option<Factor> {
    use Axis::*;
    use Location::*;
    use Weighting::*;
    let f = |k, weighting, clause| {
        Some(Factor {
            k,
            weighting,
            clause,
        })
    };
    const HEALTH: &str = "ISO 2631-1:1997 7.2.3";
    const COMFORT: &str = "ISO 2631-1:1997 8.2.2";
    match (purpose, location, axis) {
        (Purpose::Health, SeatSurface, X) => f(1.4, Wd, HEALTH),
        (Purpose::Health, SeatSurface, Y) => f(1.4, Wd, HEALTH),
        (Purpose::Health, SeatSurface, Z) => f(1.0, Wk, HEALTH),
        (Purpose::Health, _, _) => None,
        (Purpose::Comfort, SeatSurface, X) => f(1.0, Wd, COMFORT),
        (Purpose::Comfort, SeatSurface, Y) => f(1.0, Wd, COMFORT),
        (Purpose::Comfort, SeatSurface, Z) => f(1.0, Wk, COMFORT),
        (Purpose::Comfort, SeatSurface, Roll) => f(0.63, We, COMFORT),
        (Purpose::Comfort, SeatSurface, Pitch) => f(0.40, We, COMFORT),
        (Purpose::Comfort, SeatSurface, Yaw) => f(0.20, We, COMFORT),
        (Purpose::Comfort, Backrest, X) => f(0.8, Wc, COMFORT),
        (Purpose::Comfort, Backrest, Y) => f(0.5, Wd, COMFORT),
        (Purpose::Comfort, Backrest, Z) => f(0.4, Wd, COMFORT),
        (Purpose::Comfort, Feet, X) => f(0.25, Wk, COMFORT),
        (Purpose::Comfort, Feet, Y) => f(0.25, Wk, COMFORT),
        (Purpose::Comfort, Feet, Z) => f(0.4, Wk, COMFORT),
        (Purpose::Comfort, Backrest | Feet, Roll | Pitch | Yaw) => None,
    }
}

/// Vibration total value `a_v = [Σ (k_j a_wj)²]^½` (6.5, eq. 10) from `(a_w, k)` pairs.
///
/// 0 for no components; NaN if any `a_w` or `k` is negative or not finite.
pub fn vibration_total_value(components: &[(f64, f64)]) -> f64 {
    let mut sum = 0.0;
    for &(a, k) in components {
        if !(a >= 0.0 && a.is_finite() && k >= 0.0 && k.is_finite()) {
            return f64::NAN;
        }
        sum += (k * a) * (k * a);
    }
    sum.sqrt()
}

/// The value a seated health assessment uses: the largest of `1.4 a_wx`, `1.4 a_wy`,
/// `a_wz` on the seat pan (7.2.3: each axis assessed separately, the highest one governs;
/// also the basis of `A(8)` in Directive 2002/44/EC, Annex, Part B, 1). NaN on bad input.
pub fn health_axis_value(a_wx: f64, a_wy: f64, a_wz: f64) -> f64 {
    let ok = |a: f64| a >= 0.0 && a.is_finite();
    if !(ok(a_wx) && ok(a_wy) && ok(a_wz)) {
        return f64::NAN;
    }
    (1.4 * a_wx).max(1.4 * a_wy).max(a_wz)
}

// ---------------------------------------------------------------------------------------
// Comfort reactions, Annex C.2.3.
// ---------------------------------------------------------------------------------------

/// The likely reactions of Annex C.2.3 (public transport), mildest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Comfort {
    NotUncomfortable,
    ALittleUncomfortable,
    FairlyUncomfortable,
    Uncomfortable,
    VeryUncomfortable,
    ExtremelyUncomfortable,
}

impl Comfort {
    /// Mildest first.
    pub const ALL: [Comfort; 6] = [
        Comfort::NotUncomfortable,
        Comfort::ALittleUncomfortable,
        Comfort::FairlyUncomfortable,
        Comfort::Uncomfortable,
        Comfort::VeryUncomfortable,
        Comfort::ExtremelyUncomfortable,
    ];

    /// The standard's wording.
    pub fn label(self) -> &'static str {
        match self {
            Comfort::NotUncomfortable => "not uncomfortable",
            Comfort::ALittleUncomfortable => "a little uncomfortable",
            Comfort::FairlyUncomfortable => "fairly uncomfortable",
            Comfort::Uncomfortable => "uncomfortable",
            Comfort::VeryUncomfortable => "very uncomfortable",
            Comfort::ExtremelyUncomfortable => "extremely uncomfortable",
        }
    }

    /// The band `(lo, hi)` in m/s² (Annex C.2.3): `< 0.315`; 0.315–0.63; 0.5–1; 0.8–1.6;
    /// 1.25–2.5; `> 2`. Interior bands are closed; the first excludes 0.315 and the last
    /// excludes 2 ("less than", "greater than").
    pub fn band(self) -> (f64, f64) {
        match self {
            Comfort::NotUncomfortable => (0.0, 0.315),
            Comfort::ALittleUncomfortable => (0.315, 0.63),
            Comfort::FairlyUncomfortable => (0.5, 1.0),
            Comfort::Uncomfortable => (0.8, 1.6),
            Comfort::VeryUncomfortable => (1.25, 2.5),
            Comfort::ExtremelyUncomfortable => (2.0, f64::INFINITY),
        }
    }

    fn contains(self, a: f64) -> bool {
        let (lo, hi) = self.band();
        match self {
            Comfort::NotUncomfortable => a < hi,
            Comfort::ExtremelyUncomfortable => a > lo,
            _ => a >= lo && a <= hi,
        }
    }
}

/// Every Annex C.2.3 label that applies to a vibration total value, and one primary label.
#[derive(Clone, Debug, PartialEq)]
pub struct ComfortAssessment {
    /// All matching labels, mildest first (one or two: the bands overlap).
    pub matching: Vec<Comfort>,
    /// Where two bands overlap, the one the value is deeper into on a log scale: the
    /// primary label switches at the geometric middle of each overlap (√(0.5·0.63) ≈ 0.561,
    /// √(0.8·1) ≈ 0.894, √(1.25·1.6) ≈ 1.414, √(2·2.5) ≈ 2.236 m/s²), which is also where
    /// the value is equally far, in ratio, from the two bands' centres.
    pub primary: Comfort,
}

/// Annex C.2.3 reaction to a vibration total value `a_v` (m/s²). Fails for a negative or
/// non-finite value.
pub fn comfort_reaction(a_v: f64) -> Result<ComfortAssessment, Error> {
    if !(a_v >= 0.0 && a_v.is_finite()) {
        return Err(Error::from(format!(
            "vibration total value must be ≥ 0 and finite, got {a_v}"
        )));
    }
    let matching: Vec<Comfort> = Comfort::ALL
        .into_iter()
        .filter(|c| c.contains(a_v))
        .collect();
    // Switch points between neighbours: the geometric middle of each overlap (0.315 for
    // the first pair, which meet without overlapping).
    let mut primary = Comfort::NotUncomfortable;
    for pair in Comfort::ALL.windows(2) {
        let (lo_hi, hi_lo) = (pair[0].band().1, pair[1].band().0);
        let switch = if hi_lo < lo_hi {
            (hi_lo * lo_hi).sqrt()
        } else {
            hi_lo
        };
        if a_v >= switch && pair[1].contains(a_v) {
            primary = pair[1];
        }
    }
    Ok(ComfortAssessment { matching, primary })
}

// ---------------------------------------------------------------------------------------
// Health guidance caution zone, Annex B.3.1 and Figure B.1.
// ---------------------------------------------------------------------------------------

/// Which time dependence Annex B applies between two exposures of equal effect.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Rule {
    /// Eq. B.1: `a_w1 T1^½ = a_w2 T2^½` (energy equivalence).
    B1,
    /// Eq. B.2: `a_w1 T1^¼ = a_w2 T2^¼` (fourth-power, VDV-like).
    B2,
}

/// Shortest exposure Figure B.1 covers: 10 min (h).
pub const CAUTION_MIN_HOURS: f64 = 10.0 / 60.0;
/// Longest exposure Figure B.1 covers: 24 h.
pub const CAUTION_MAX_HOURS: f64 = 24.0;

/// Vibration dose values bounding the eq. B.2 caution zone, 8.5 and 17 m/s^1.75
/// (ISO 2631-1 Annex B.3.1 as quoted in the literature; **unverified** against the text).
pub const CAUTION_VDV: (f64, f64) = (8.5, 17.0);

impl Rule {
    /// Exponent `e` in `a T^e = const`.
    pub fn exponent(self) -> f64 {
        match self {
            Rule::B1 => 0.5,
            Rule::B2 => 0.25,
        }
    }

    /// The zone's `(lower, upper)` weighted accelerations at 8 h, m/s² (Figure B.1).
    ///
    /// **Unverified against the standard's text** (the figure could not be consulted):
    /// - B.1: 0.43 and 0.86 m/s², the lines through ≈3 and ≈6 m/s² at 10 min
    ///   (`× √48 = 6.93`), as widely quoted;
    /// - B.2: 0.47 and 0.93 m/s², the `a_w` at which 8 h gives the quoted
    ///   [`CAUTION_VDV`] through the estimated VDV `1.4 a_w T^¼` (T in s).
    ///
    /// The two zones cross inside the 4–8 h range that Annex B.3.1 says the guidance is
    /// mainly based on.
    pub fn boundaries_8h(self) -> (f64, f64) {
        match self {
            Rule::B1 => (0.43, 0.86),
            Rule::B2 => (0.47, 0.93),
        }
    }

    /// The zone's `(lower, upper)` boundary at an exposure of `hours`, or `None` outside
    /// Figure B.1's 10 min – 24 h (or for NaN).
    pub fn boundaries_at(self, hours: f64) -> Option<(f64, f64)> {
        if !(CAUTION_MIN_HOURS..=CAUTION_MAX_HOURS).contains(&hours) {
            return None;
        }
        let s = (8.0 / hours).powf(self.exponent());
        let (lo, hi) = self.boundaries_8h();
        Some((lo * s, hi * s))
    }
}

/// When a caution-zone boundary is reached at a constant `a_w`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reach {
    /// Reached after this many hours, within Figure B.1's 10 min – 24 h.
    Hours(f64),
    /// Already exceeded at 10 min: earlier than the figure covers.
    Before10Min,
    /// Not reached within 24 h, the longest exposure the figure covers.
    After24H,
}

impl Reach {
    /// The duration in hours, if it lies within the figure.
    pub fn hours(self) -> Option<f64> {
        match self {
            Reach::Hours(h) => Some(h),
            _ => None,
        }
    }

    /// Why there is no duration, if there is none.
    pub fn reason(self) -> Option<&'static str> {
        match self {
            Reach::Hours(_) => None,
            Reach::Before10Min => {
                Some("boundary exceeded within 10 min (below Figure B.1's range)")
            }
            Reach::After24H => Some("boundary not reached within 24 h (beyond Figure B.1's range)"),
        }
    }
}

/// Exposure durations at which a constant weighted acceleration `a_w` reaches the lower and
/// the upper caution-zone boundary: `T = 8 h · (a_8h / a_w)^(1/e)` from eq. B.1 (`e = ½`)
/// or B.2 (`e = ¼`), clipped to the 10 min – 24 h of Figure B.1. Fails for a non-positive
/// or non-finite `a_w`.
pub fn hours_to_caution_zone(a_w: f64, rule: Rule) -> Result<(Reach, Reach), Error> {
    if !(a_w > 0.0 && a_w.is_finite()) {
        return Err(Error::from(format!(
            "a_w must be finite and positive, got {a_w}"
        )));
    }
    let (lo, hi) = rule.boundaries_8h();
    let reach = |b: f64| {
        let t = 8.0 * (b / a_w).powf(1.0 / rule.exponent());
        if t < CAUTION_MIN_HOURS {
            Reach::Before10Min
        } else if t > CAUTION_MAX_HOURS {
            Reach::After24H
        } else {
            Reach::Hours(t)
        }
    };
    Ok((reach(lo), reach(hi)))
}

/// Where an exposure falls relative to the caution zone (Annex B.3.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum HealthZone {
    /// Below the zone: health effects not clearly documented or observed.
    Below,
    /// In the zone: caution with respect to potential health risks.
    Caution,
    /// Above the zone: health risks likely.
    Above,
}

/// The zone of a daily exposure at `a_w` for `hours` (boundaries inclusive to the zone).
/// Fails outside 10 min – 24 h or for a negative or non-finite `a_w`.
pub fn health_zone(a_w: f64, hours: f64, rule: Rule) -> Result<HealthZone, Error> {
    if !(a_w >= 0.0 && a_w.is_finite()) {
        return Err(Error::from(format!(
            "a_w must be ≥ 0 and finite, got {a_w}"
        )));
    }
    let (lo, hi) = rule.boundaries_at(hours).ok_or_else(|| {
        format!("{hours} h is outside the 10 min – 24 h of ISO 2631-1 Figure B.1")
    })?;
    Ok(if a_w < lo {
        HealthZone::Below
    } else if a_w <= hi {
        HealthZone::Caution
    } else {
        HealthZone::Above
    })
}

// ---------------------------------------------------------------------------------------
// When the basic (r.m.s.) method may underestimate, 6.2.2 and 6.3.3.
// ---------------------------------------------------------------------------------------

/// Crest factor above which the basic method may not be sufficient (6.2.2).
pub const CREST_FACTOR_LIMIT: f64 = 9.0;
/// `MTVV / a_w` above which an additional method should be used (6.3.3).
pub const MTVV_RATIO_LIMIT: f64 = 1.5;
/// `VDV / (a_w T^¼)` (T in s) above which an additional method should be used (6.3.3).
pub const VDV_RATIO_LIMIT: f64 = 1.75;

/// Which of the three criteria trip.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct AdditionalMethods {
    /// Crest factor > 9.
    pub crest_factor: bool,
    /// `MTVV / a_w` > 1.5.
    pub mtvv_ratio: bool,
    /// `VDV / (a_w T^¼)` > 1.75.
    pub vdv_ratio: bool,
}

impl AdditionalMethods {
    /// Whether the basic method may underestimate (any criterion trips).
    pub fn any(self) -> bool {
        self.crest_factor || self.mtvv_ratio || self.vdv_ratio
    }
}

/// Evaluates the three criteria from a record's metrics (`duration_s` is the measurement
/// time T in seconds). Fails for `a_w ≤ 0`, `T ≤ 0` or any non-finite input.
pub fn additional_methods(
    crest_factor: f64,
    a_w: f64,
    mtvv: f64,
    vdv: f64,
    duration_s: f64,
) -> Result<AdditionalMethods, Error> {
    let all_finite = [crest_factor, a_w, mtvv, vdv, duration_s]
        .iter()
        .all(|v| v.is_finite());
    if !(all_finite && a_w > 0.0 && duration_s > 0.0) {
        return Err(Error::from(format!(
            "need finite metrics with a_w > 0 and T > 0 (crest {crest_factor}, a_w {a_w}, \
             MTVV {mtvv}, VDV {vdv}, T {duration_s})"
        )));
    }
    Ok(AdditionalMethods {
        crest_factor: crest_factor > CREST_FACTOR_LIMIT,
        mtvv_ratio: mtvv / a_w > MTVV_RATIO_LIMIT,
        vdv_ratio: vdv / (a_w * duration_s.powf(0.25)) > VDV_RATIO_LIMIT,
    })
}

/// [`additional_methods`] from a [`Summary`] of [`crate::metrics`].
pub fn additional_methods_for(s: &Summary) -> Result<AdditionalMethods, Error> {
    additional_methods(s.crest_factor, s.a_w, s.mtvv, s.vdv, s.duration_s)
}

// ---------------------------------------------------------------------------------------
// Directive 2002/44/EC, whole-body vibration.
// ---------------------------------------------------------------------------------------

/// Daily exposure action value, `A(8)` = 0.5 m/s² (Directive 2002/44/EC, Article 3(2)).
pub const EU_A8_ACTION: f64 = 0.5;
/// Daily exposure limit value, `A(8)` = 1.15 m/s² (Article 3(2)).
pub const EU_A8_LIMIT: f64 = 1.15;
/// Alternative action value as a daily VDV, 9.1 m/s^1.75 (Article 3(2)).
pub const EU_VDV_ACTION: f64 = 9.1;
/// Alternative limit value as a daily VDV, 21 m/s^1.75 (Article 3(2)).
pub const EU_VDV_LIMIT: f64 = 21.0;
/// Reference period of `A(8)` (Article 3(2); Annex, Part B, 1), hours.
pub const EU_REFERENCE_HOURS: f64 = 8.0;

/// Daily exposure `A(8) = a_w √(T / 8 h)` (Directive Annex, Part B, 1), with `a_w` the
/// governing axis value ([`health_axis_value`]) and `T` the daily exposure in hours.
/// NaN for negative or non-finite input.
pub fn daily_exposure_a8(a_w: f64, hours: f64) -> f64 {
    if !(a_w >= 0.0 && a_w.is_finite() && hours >= 0.0 && hours.is_finite()) {
        return f64::NAN;
    }
    a_w * (hours / EU_REFERENCE_HOURS).sqrt()
}

/// Hours of exposure at constant `a_w` after which `A(8)` reaches `target` (e.g.
/// [`EU_A8_ACTION`]): `8 h (target / a_w)²`. NaN for non-positive or non-finite input.
pub fn hours_to_a8(a_w: f64, target: f64) -> f64 {
    if !(a_w > 0.0 && a_w.is_finite() && target > 0.0 && target.is_finite()) {
        return f64::NAN;
    }
    EU_REFERENCE_HOURS * (target / a_w) * (target / a_w)
}

/// A day's VDV from one measured over `t_meas_s`, assuming the measured conditions last
/// the whole `t_day_s`: `VDV_day = VDV_meas (T_day / T_meas)^¼` (the fourth-power dose adds
/// linearly in time, ISO 2631-1 6.3.2). NaN for bad input.
pub fn daily_vdv(vdv_meas: f64, t_meas_s: f64, t_day_s: f64) -> f64 {
    if !(vdv_meas >= 0.0
        && vdv_meas.is_finite()
        && t_meas_s > 0.0
        && t_meas_s.is_finite()
        && t_day_s >= 0.0
        && t_day_s.is_finite())
    {
        return f64::NAN;
    }
    vdv_meas * (t_day_s / t_meas_s).powf(0.25)
}

/// A daily exposure against the Directive's two values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum DirectiveLevel {
    /// At or below the action value.
    BelowAction,
    /// Above the action value, at or below the limit value (Article 5 duties apply).
    AboveAction,
    /// Above the limit value (Article 7: must not be exceeded).
    AboveLimit,
}

fn level(v: f64, action: f64, limit: f64) -> Option<DirectiveLevel> {
    if !(v >= 0.0 && v.is_finite()) {
        return None;
    }
    Some(if v > limit {
        DirectiveLevel::AboveLimit
    } else if v > action {
        DirectiveLevel::AboveAction
    } else {
        DirectiveLevel::BelowAction
    })
}

/// `A(8)` against 0.5 / 1.15 m/s². `None` for a negative or non-finite value.
pub fn assess_a8(a8: f64) -> Option<DirectiveLevel> {
    level(a8, EU_A8_ACTION, EU_A8_LIMIT)
}

/// A daily VDV against 9.1 / 21 m/s^1.75. `None` for a negative or non-finite value.
pub fn assess_vdv(vdv_day: f64) -> Option<DirectiveLevel> {
    level(vdv_day, EU_VDV_ACTION, EU_VDV_LIMIT)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn factors_table() {
        let k = |p, l, a| multiplying_factor(p, l, a).map(|f| f.k);
        use Axis::*;
        use Location::*;
        use Purpose::*;
        assert_eq!(k(Health, SeatSurface, X), Some(1.4));
        assert_eq!(k(Health, SeatSurface, Z), Some(1.0));
        assert_eq!(k(Health, Feet, Z), None);
        assert_eq!(k(Health, SeatSurface, Roll), None);
        assert_eq!(k(Comfort, Backrest, X), Some(0.8));
        assert_eq!(k(Comfort, Feet, Z), Some(0.4));
        assert_eq!(k(Comfort, SeatSurface, Pitch), Some(0.40));
        assert_eq!(k(Comfort, Feet, Yaw), None);
        let f = multiplying_factor(Comfort, Backrest, X).unwrap();
        assert_eq!(f.weighting, Weighting::Wc);
    }

    #[test]
    fn total_value_and_health_axis() {
        assert_eq!(vibration_total_value(&[]), 0.0);
        assert!((vibration_total_value(&[(3.0, 1.0), (4.0, 1.0)]) - 5.0).abs() < 1e-12);
        assert!(vibration_total_value(&[(-1.0, 1.0)]).is_nan());
        assert!(vibration_total_value(&[(1.0, f64::NAN)]).is_nan());
        assert!((health_axis_value(0.5, 0.2, 0.6) - 0.7).abs() < 1e-12);
        assert!(health_axis_value(f64::NAN, 0.0, 0.0).is_nan());
    }

    #[test]
    fn comfort_overlaps() {
        let r = |a| comfort_reaction(a).unwrap();
        assert_eq!(r(0.0).primary, Comfort::NotUncomfortable);
        assert_eq!(r(0.314).matching, vec![Comfort::NotUncomfortable]);
        assert_eq!(r(0.315).matching, vec![Comfort::ALittleUncomfortable]);
        let x = r(0.55);
        assert_eq!(
            x.matching,
            vec![Comfort::ALittleUncomfortable, Comfort::FairlyUncomfortable]
        );
        assert_eq!(x.primary, Comfort::ALittleUncomfortable);
        assert_eq!(r(0.57).primary, Comfort::FairlyUncomfortable);
        assert_eq!(r(0.7).matching, vec![Comfort::FairlyUncomfortable]);
        assert_eq!(r(0.9).primary, Comfort::Uncomfortable);
        assert_eq!(r(2.0).matching, vec![Comfort::VeryUncomfortable]);
        assert_eq!(r(2.2).primary, Comfort::VeryUncomfortable);
        assert_eq!(r(2.3).primary, Comfort::ExtremelyUncomfortable);
        assert_eq!(r(10.0).matching, vec![Comfort::ExtremelyUncomfortable]);
        // Every value has at least one label and the primary is one of them.
        for i in 0..400 {
            let a = i as f64 * 0.01;
            let x = r(a);
            assert!(
                !x.matching.is_empty() && x.matching.contains(&x.primary),
                "{a}"
            );
        }
        assert!(comfort_reaction(-0.1).is_err());
        assert!(comfort_reaction(f64::NAN).is_err());
    }

    #[test]
    fn caution_zone_times() {
        // Eq. B.1 at the 8 h lower boundary value: reached at 8 h, upper at 32 h (> 24 h).
        let (lo, hi) = hours_to_caution_zone(0.43, Rule::B1).unwrap();
        assert!((lo.hours().unwrap() - 8.0).abs() < 1e-12);
        assert_eq!(hi, Reach::After24H);
        assert!(hi.reason().is_some());
        // Doubling a_w quarters the time under B.1 and divides it by 16 under B.2.
        let (lo, _) = hours_to_caution_zone(0.86, Rule::B1).unwrap();
        assert!((lo.hours().unwrap() - 2.0).abs() < 1e-12);
        let (lo, _) = hours_to_caution_zone(0.94, Rule::B2).unwrap();
        assert!((lo.hours().unwrap() - 0.5).abs() < 1e-12);
        let (lo, hi) = hours_to_caution_zone(100.0, Rule::B1).unwrap();
        assert_eq!((lo, hi), (Reach::Before10Min, Reach::Before10Min));
        assert!(hours_to_caution_zone(0.0, Rule::B1).is_err());
        assert!(hours_to_caution_zone(f64::NAN, Rule::B2).is_err());
        assert_eq!(Rule::B1.boundaries_at(0.1), None);
        assert_eq!(Rule::B1.boundaries_at(f64::NAN), None);
        assert_eq!(health_zone(0.6, 8.0, Rule::B1), Ok(HealthZone::Caution));
        assert_eq!(health_zone(0.3, 8.0, Rule::B1), Ok(HealthZone::Below));
        assert_eq!(health_zone(1.0, 8.0, Rule::B2), Ok(HealthZone::Above));
        assert!(health_zone(0.6, 30.0, Rule::B1).is_err());
    }

    #[test]
    fn zones_cross_between_4_and_8_hours() {
        // Annex B.3.1: the guidance rests mainly on 4–8 h, where the two zones coincide.
        for i in 0..2 {
            let f = |t: f64| {
                let b1 = Rule::B1.boundaries_at(t).unwrap();
                let b2 = Rule::B2.boundaries_at(t).unwrap();
                if i == 0 {
                    b1.0 - b2.0
                } else {
                    b1.1 - b2.1
                }
            };
            assert!(f(4.0) > 0.0 && f(8.0) < 0.0);
        }
        // And the B.2 8 h boundaries give the quoted VDVs through eVDV = 1.4 a_w T^¼.
        let t4 = (8.0f64 * 3600.0).powf(0.25);
        let (lo, hi) = Rule::B2.boundaries_8h();
        assert!((1.4 * lo * t4 / CAUTION_VDV.0 - 1.0).abs() < 0.01);
        assert!((1.4 * hi * t4 / CAUTION_VDV.1 - 1.0).abs() < 0.01);
    }

    #[test]
    fn additional_method_criteria() {
        let ok = additional_methods(3.0, 1.0, 1.2, 1.4 * 60f64.powf(0.25), 60.0).unwrap();
        assert!(!ok.any());
        let t = additional_methods(9.5, 1.0, 1.6, 1.8 * 60f64.powf(0.25), 60.0).unwrap();
        assert!(t.crest_factor && t.mtvv_ratio && t.vdv_ratio);
        assert!(additional_methods(3.0, 0.0, 1.0, 1.0, 60.0).is_err());
        assert!(additional_methods(f64::NAN, 1.0, 1.0, 1.0, 60.0).is_err());
    }

    #[test]
    fn directive() {
        assert!((daily_exposure_a8(1.0, 2.0) - 0.5).abs() < 1e-12);
        assert!((hours_to_a8(1.0, EU_A8_ACTION) - 2.0).abs() < 1e-12);
        assert!((daily_vdv(5.0, 3600.0, 16.0 * 3600.0) - 10.0).abs() < 1e-12);
        assert_eq!(assess_a8(0.5), Some(DirectiveLevel::BelowAction));
        assert_eq!(assess_a8(0.51), Some(DirectiveLevel::AboveAction));
        assert_eq!(assess_a8(1.2), Some(DirectiveLevel::AboveLimit));
        assert_eq!(assess_vdv(21.0), Some(DirectiveLevel::AboveAction));
        assert_eq!(assess_vdv(f64::NAN), None);
        assert!(daily_exposure_a8(-1.0, 1.0).is_nan());
        assert!(daily_vdv(1.0, 0.0, 1.0).is_nan());
    }
}
