//! `iso2631`: a measured acceleration time history evaluated per ISO 2631-1. The CSV names
//! its columns with units (`time_s`, `ax_m_s2` … or `*_g`), read by `seatdyn::record_csv`
//! (the reader `ride --floor-accel` uses too); each axis's mean is removed before
//! weighting and reported.

use crate::error::{analysis, Error, Result};
use crate::ride::Text;
use crate::Named;
use seatdyn::iso2631::{Axis, HealthZone, Location};
use seatdyn::record::{evaluate_record, AxisEvaluation, RecordEvaluation};
use serde::Serialize;

/// How the record is evaluated: the `--axis` reported on top, the `--site` (seat,
/// backrest, feet) and the daily exposure in hours.
#[derive(Clone, Debug)]
pub struct Options {
    pub axis: String,
    pub site: String,
    pub exposure_h: f64,
}

impl Options {
    /// Checked before the record is read: the site's location and the axis.
    pub fn check(&self) -> Result<(Location, Axis)> {
        let location = match self.site.as_str() {
            "seat" => Location::SeatSurface,
            "backrest" => Location::Backrest,
            "feet" => Location::Feet,
            other => {
                return Err(Error::option(
                    "--site",
                    format!("--site `{other}`: use seat, backrest or feet"),
                ))
            }
        };
        let axis = match self.axis.as_str() {
            "x" => Axis::X,
            "y" => Axis::Y,
            "z" => Axis::Z,
            other => {
                return Err(Error::option(
                    "--axis",
                    format!("--axis `{other}`: use x, y or z"),
                ))
            }
        };
        if !(self.exposure_h > 10.0 / 60.0 && self.exposure_h <= 24.0) {
            return Err(Error::option(
                "--exposure-h",
                format!(
                    "--exposure-h {}: ISO 2631-1 Figure B.1 covers 10 min to 24 h",
                    self.exposure_h
                ),
            ));
        }
        Ok((location, axis))
    }
}

#[derive(Clone, Debug, Serialize)]
pub struct AxisResult {
    pub weighting: &'static str,
    pub k_comfort: f64,
    pub a_w_m_s2: f64,
    pub vdv_m_s1_75: f64,
    pub mtvv_m_s2: f64,
    pub additional_methods_needed: bool,
    pub mean_removed_m_s2: f64,
    /// Peak over r.m.s. is undefined for an axis without vibration: left out.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crest_factor: Option<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct HealthResult {
    pub a_w_m_s2: f64,
    pub a8_m_s2: f64,
    pub exposure_h: f64,
    pub caution_zone: &'static str,
}

/// The evaluation, as `seatdyn iso2631 --json` prints it.
#[derive(Clone, Debug, Serialize)]
pub struct Iso2631 {
    pub file: String,
    pub site: String,
    pub fs_hz: f64,
    pub duration_s: f64,
    pub axis: String,
    pub a_w_m_s2: f64,
    pub vdv_m_s1_75: f64,
    pub mtvv_m_s2: f64,
    pub axes: Named<AxisResult>,
    pub vector_sum_m_s2: f64,
    pub comfort: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub crest_factor: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub msdv_m_s1_5: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub health: Option<HealthResult>,
    /// For the text form: the runtime's evaluation, the samples, the means removed.
    #[serde(skip)]
    pub evaluation: RecordEvaluation,
    #[serde(skip)]
    pub samples: usize,
    #[serde(skip)]
    pub means: Vec<(Axis, f64)>,
    #[serde(skip)]
    pub picked: Axis,
}

pub fn axis_name(a: Axis) -> &'static str {
    match a {
        Axis::X => "x",
        Axis::Y => "y",
        _ => "z",
    }
}

pub fn zone(z: HealthZone) -> &'static str {
    match z {
        HealthZone::Below => "below the caution zone",
        HealthZone::Caution => "in the caution zone",
        HealthZone::Above => "above the caution zone",
    }
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

fn axis_result(e: &AxisEvaluation, mean: f64) -> AxisResult {
    AxisResult {
        weighting: e.weighting.name(),
        k_comfort: e.k_comfort,
        a_w_m_s2: e.summary.a_w,
        vdv_m_s1_75: e.summary.vdv,
        mtvv_m_s2: e.summary.mtvv,
        additional_methods_needed: e.additional_methods_needed,
        mean_removed_m_s2: mean,
        crest_factor: finite(e.summary.crest_factor),
    }
}

/// A record as read, each axis's mean removed: a static offset (gravity, a sensor's bias)
/// is not vibration, and would count as a step at the record's start.
pub struct Record {
    pub fs_hz: f64,
    pub axes: Vec<(Axis, Vec<f64>)>,
    /// Each axis's mean (m/s²), removed.
    pub means: Vec<(Axis, f64)>,
}

/// Parse a record's text (columns by name and unit) and remove the means.
pub fn record(file: &Text) -> Result<Record> {
    let mut rec = seatdyn::record_csv::parse(&file.text, &file.name).map_err(analysis)?;
    let means = rec.remove_means();
    Ok(Record {
        fs_hz: rec.fs_hz,
        axes: rec.axes,
        means,
    })
}

/// Evaluate `record` (its name as the user wrote it, and its text).
pub fn run(o: &Options, record: &Text) -> Result<Iso2631> {
    let (location, want) = o.check()?;
    let Record { fs_hz, axes, means } = self::record(record)?;
    let mean_of = |a: Axis| means.iter().find(|(x, _)| *x == a).map_or(0.0, |m| m.1);
    let views: Vec<(Axis, &[f64])> = axes.iter().map(|(a, v)| (*a, v.as_slice())).collect();
    let ev = evaluate_record(location, fs_hz, &views, o.exposure_h).map_err(analysis)?;
    let pick = ev.axes.iter().find(|e| e.axis == want).ok_or_else(|| {
        Error::option(
            "--axis",
            format!(
                "--axis {}: the record has no `a{}_m_s2` column",
                o.axis, o.axis
            ),
        )
    })?;
    Ok(Iso2631 {
        file: record.name.clone(),
        site: o.site.clone(),
        fs_hz,
        duration_s: pick.summary.duration_s,
        axis: o.axis.clone(),
        a_w_m_s2: pick.summary.a_w,
        vdv_m_s1_75: pick.summary.vdv,
        mtvv_m_s2: pick.summary.mtvv,
        axes: ev
            .axes
            .iter()
            .map(|e| {
                (
                    axis_name(e.axis).to_string(),
                    axis_result(e, mean_of(e.axis)),
                )
            })
            .collect(),
        vector_sum_m_s2: ev.vector_sum,
        comfort: ev.comfort.primary.label(),
        crest_factor: finite(pick.summary.crest_factor),
        msdv_m_s1_5: ev.msdv_z,
        health: ev.health.as_ref().map(|h| HealthResult {
            a_w_m_s2: h.a_w,
            a8_m_s2: h.a8,
            exposure_h: h.exposure_h,
            caution_zone: zone(h.zone),
        }),
        picked: pick.axis,
        samples: axes[0].1.len(),
        means,
        evaluation: ev,
    })
}
