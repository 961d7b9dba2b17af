//! ISO 2631-1 evaluation of a measured acceleration record: per axis the frequency-weighted
//! r.m.s. (clause 6.4), running r.m.s. and MTVV, VDV and crest factor (6.3), the vibration
//! total value (6.5), the health assessment with `A(8)` and the Annex B caution zone (seat
//! only, clause 7), the Annex C comfort reaction, and the motion-sickness dose value MSDV_z
//! with `W_f` (Annex D).
//!
//! Pure: the record arrives as samples and a sample rate; reading files is the CLI's job.

use crate::digital::DigitalWeighting;
use crate::iso2631::{
    self, comfort_reaction, health_axis_value, multiplying_factor, Axis, ComfortAssessment,
    HealthZone, Location, Purpose, Rule,
};
use crate::metrics::{self, Summary};
use crate::weighting::Weighting;

/// Why a record cannot be evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum RecordError {
    /// Fewer samples than one second of record needs for the metrics to mean anything.
    TooShort { samples: usize, needed: usize },
    /// The sample rate is below what the weighting filters need (their top corner).
    SampleRate { fs_hz: f64, reason: String },
    /// The standard gives no weighting for this site and axis.
    NoWeighting { location: Location, axis: Axis },
    /// A sample is not finite.
    NotFinite { index: usize },
    /// An evaluation setting is out of the standard's range (e.g. the exposure time).
    Setting(String),
}

impl std::fmt::Display for RecordError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RecordError::TooShort { samples, needed } => write!(
                f,
                "the record has {samples} samples; ISO 2631-1 metrics need at least {needed} \
                 (one second)"
            ),
            RecordError::SampleRate { fs_hz, reason } => {
                write!(f, "sample rate {fs_hz} Hz: {reason}")
            }
            RecordError::NoWeighting { location, axis } => write!(
                f,
                "ISO 2631-1 gives no weighting for the {location:?} {axis:?} axis"
            ),
            RecordError::NotFinite { index } => {
                write!(f, "sample {index} is not a finite number")
            }
            RecordError::Setting(reason) => f.write_str(reason),
        }
    }
}

impl std::error::Error for RecordError {}

/// The clause 6 metrics of one weighted axis.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisEvaluation {
    pub axis: Axis,
    pub weighting: Weighting,
    /// Comfort multiplying factor (8.2.2).
    pub k_comfort: f64,
    /// Health multiplying factor (7.2.3), seat surface only.
    pub k_health: Option<f64>,
    pub summary: Summary,
    /// Whether a crest factor, MTVV or VDV criterion calls for an additional method (6.3.3).
    pub additional_methods_needed: bool,
}

/// The health assessment on the seat pan (clause 7.2 and Annex B).
#[derive(Clone, Debug, PartialEq)]
pub struct Health {
    /// The governing value: max(1.4 a_wx, 1.4 a_wy, a_wz) over the axes present.
    pub a_w: f64,
    /// Daily exposure `A(8)` for the exposure hours (Directive 2002/44/EC).
    pub a8: f64,
    pub exposure_h: f64,
    /// Annex B.3.1 zone by eq. B.1, for the exposure hours.
    pub zone: HealthZone,
}

/// Everything ISO 2631-1 says about one record at one site.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordEvaluation {
    pub location: Location,
    pub fs_hz: f64,
    pub axes: Vec<AxisEvaluation>,
    /// Vibration total value `a_v` for comfort (6.5, eq. 10).
    pub vector_sum: f64,
    pub comfort: ComfortAssessment,
    /// Seat surface only.
    pub health: Option<Health>,
    /// MSDV_z (m/s^1.5) with `W_f`, where a z axis is present.
    pub msdv_z: Option<f64>,
}

/// Evaluates `axes` (samples in m/s², uniform at `fs_hz`) measured at `location`.
pub fn evaluate_record(
    location: Location,
    fs_hz: f64,
    axes: &[(Axis, &[f64])],
    exposure_h: f64,
) -> Result<RecordEvaluation, RecordError> {
    let needed = fs_hz.ceil().max(1.0) as usize;
    let mut out = Vec::new();
    for (axis, a) in axes {
        if a.len() < needed {
            return Err(RecordError::TooShort {
                samples: a.len(),
                needed,
            });
        }
        if let Some(index) = a.iter().position(|x| !x.is_finite()) {
            return Err(RecordError::NotFinite { index });
        }
        let factor = multiplying_factor(Purpose::Comfort, location, *axis).ok_or(
            RecordError::NoWeighting {
                location,
                axis: *axis,
            },
        )?;
        let weighted = weigh(factor.weighting, fs_hz, a)?;
        let summary =
            metrics::summarize(&weighted, fs_hz).map_err(|reason| RecordError::SampleRate {
                fs_hz,
                reason: reason.to_string(),
            })?;
        let extra = iso2631::additional_methods_for(&summary).is_ok_and(|m| m.any());
        out.push(AxisEvaluation {
            axis: *axis,
            weighting: factor.weighting,
            k_comfort: factor.k,
            k_health: multiplying_factor(Purpose::Health, location, *axis).map(|f| f.k),
            summary,
            additional_methods_needed: extra,
        });
    }
    let vector_sum = iso2631::vibration_total_value(
        &out.iter()
            .map(|e| (e.summary.a_w, e.k_comfort))
            .collect::<Vec<_>>(),
    );
    let comfort = comfort_reaction(vector_sum).map_err(|e| RecordError::Setting(e.to_string()))?;
    let health = (location == Location::SeatSurface)
        .then(|| health(&out, exposure_h))
        .transpose()?;
    let msdv_z = axes
        .iter()
        .find(|(a, _)| *a == Axis::Z)
        .map(|(_, a)| {
            let w = weigh(Weighting::Wf, fs_hz, a)?;
            Ok(msdv(&w, fs_hz))
        })
        .transpose()?;
    Ok(RecordEvaluation {
        location,
        fs_hz,
        axes: out,
        vector_sum,
        comfort,
        health,
        msdv_z,
    })
}

fn weigh(w: Weighting, fs_hz: f64, a: &[f64]) -> Result<Vec<f64>, RecordError> {
    let mut f = DigitalWeighting::new(w, fs_hz).map_err(|reason| RecordError::SampleRate {
        fs_hz,
        reason: reason.to_string(),
    })?;
    Ok(f.filter_slice(a))
}

fn health(axes: &[AxisEvaluation], exposure_h: f64) -> Result<Health, RecordError> {
    let of = |x: Axis| {
        axes.iter()
            .find(|e| e.axis == x)
            .map_or(0.0, |e| e.summary.a_w)
    };
    let a_w = health_axis_value(of(Axis::X), of(Axis::Y), of(Axis::Z));
    let zone = iso2631::health_zone(a_w, exposure_h, Rule::B1)
        .map_err(|e| RecordError::Setting(e.to_string()))?;
    Ok(Health {
        a_w,
        a8: iso2631::daily_exposure_a8(a_w, exposure_h),
        exposure_h,
        zone,
    })
}

/// Motion sickness dose value (Annex D, eq. D.1): `MSDV = (∫ a_w² dt)^½` of the
/// `W_f`-weighted vertical acceleration, m/s^1.5.
pub fn msdv(a_wf: &[f64], fs_hz: f64) -> f64 {
    (a_wf.iter().map(|x| x * x).sum::<f64>() / fs_hz).sqrt()
}
