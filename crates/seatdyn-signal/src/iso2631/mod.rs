//! ISO 2631-1:1997 evaluation data and rules for a seated person, plus the EU whole-body
//! values of Directive 2002/44/EC, in one place so that every number carries its clause.
//!
//! Sources: the clause and equation numbers are ISO 2631-1:1997's. The multiplying factors,
//! the comfort scale, the additional-method ratios and the Directive values agree with the
//! standard as quoted by independent secondary sources (the standard's own text could not
//! be consulted here). The caution-zone boundaries of Figure B.1 are read from the figure as
//! reproduced in the literature and are marked *unverified* below.
//!
//! By concern: this file the locations, axes, multiplying factors, the vibration total
//! value and the clause 6.2.2 criteria for the additional methods; `comfort` (Annex C),
//! `health` (Annex B) and `directive` (2002/44/EC), re-exported here.

mod comfort;
mod directive;
mod health;

pub use comfort::*;
pub use directive::*;
pub use health::*;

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
