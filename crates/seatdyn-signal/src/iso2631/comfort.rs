//! ISO 2631-1 Annex C.2.3: the likely comfort reactions to a vibration total value.

use crate::error::Error;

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
