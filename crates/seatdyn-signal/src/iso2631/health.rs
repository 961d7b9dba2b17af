//! ISO 2631-1 Annex B: the health guidance caution zone of a daily exposure (eq. B.1 and
//! B.2, Figure B.1).

use crate::error::Error;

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
