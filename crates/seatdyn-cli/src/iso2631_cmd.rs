//! `seatdyn iso2631 <record.csv>`: a measured acceleration time history evaluated per
//! ISO 2631-1. The CSV names its columns with units: `time_s` and any of `ax_m_s2`,
//! `ay_m_s2`, `az_m_s2` (or `ax_g`, … in units of standard gravity), read by
//! `seatdyn::record_csv` (the reader `ride --floor-accel` uses too). Each axis's mean is
//! removed before weighting and reported.

use seatdyn::iso2631::{Axis, HealthZone, Location};
use seatdyn::record::{evaluate_record, AxisEvaluation, RecordEvaluation};
use serde_json::{json, Map, Value};

pub struct Request<'a> {
    pub path: &'a str,
    pub axis: &'a str,
    pub site: &'a str,
    pub exposure_h: f64,
    pub json: bool,
    /// CSV `quantity,value`: every number of the JSON under its path.
    pub csv: bool,
}

/// The record as read (means removed) and the means it had.
pub(crate) struct Record {
    pub(crate) fs_hz: f64,
    pub(crate) axes: Vec<(Axis, Vec<f64>)>,
    /// Each axis's mean (m/s²), removed before weighting: a static offset (gravity, a
    /// sensor's bias) is not vibration, and would count as a step at the record's start.
    pub(crate) means: Vec<(Axis, f64)>,
}

pub(crate) fn read(path: &str) -> Result<Record, String> {
    let text = crate::files::read_bounded(path.as_ref(), crate::files::MAX_CSV_BYTES)
        .map_err(|e| format!("{path}: {e}"))?;
    let mut rec = seatdyn::record_csv::parse(&text, path)?;
    let means = rec.remove_means();
    Ok(Record {
        fs_hz: rec.fs_hz,
        axes: rec.axes,
        means,
    })
}

fn axis_name(a: Axis) -> &'static str {
    match a {
        Axis::X => "x",
        Axis::Y => "y",
        _ => "z",
    }
}

fn axis_json(e: &AxisEvaluation, mean: f64) -> Value {
    let mut v = json!({
        "weighting": e.weighting.name(),
        "k_comfort": e.k_comfort,
        "a_w_m_s2": e.summary.a_w,
        "vdv_m_s1_75": e.summary.vdv,
        "mtvv_m_s2": e.summary.mtvv,
        "additional_methods_needed": e.additional_methods_needed,
        "mean_removed_m_s2": mean,
    });
    // Peak over r.m.s. is undefined for an axis without vibration: left out.
    if e.summary.crest_factor.is_finite() {
        v["crest_factor"] = json!(e.summary.crest_factor);
    }
    v
}

fn mean_of(rec: &Record, axis: Axis) -> f64 {
    rec.means
        .iter()
        .find(|(a, _)| *a == axis)
        .map_or(0.0, |m| m.1)
}

fn zone(z: HealthZone) -> &'static str {
    match z {
        HealthZone::Below => "below the caution zone",
        HealthZone::Caution => "in the caution zone",
        HealthZone::Above => "above the caution zone",
    }
}

fn to_json(r: &Request, rec: &Record, ev: &RecordEvaluation, pick: &AxisEvaluation) -> Value {
    let mut axes = Map::new();
    for e in &ev.axes {
        axes.insert(axis_name(e.axis).into(), axis_json(e, mean_of(rec, e.axis)));
    }
    let mut out = json!({
        "file": r.path,
        "site": r.site,
        "fs_hz": rec.fs_hz,
        "duration_s": pick.summary.duration_s,
        "axis": r.axis,
        "a_w_m_s2": pick.summary.a_w,
        "vdv_m_s1_75": pick.summary.vdv,
        "mtvv_m_s2": pick.summary.mtvv,
        "axes": axes,
        "vector_sum_m_s2": ev.vector_sum,
        "comfort": ev.comfort.primary.label(),
    });
    if pick.summary.crest_factor.is_finite() {
        out["crest_factor"] = json!(pick.summary.crest_factor);
    }
    if let Some(m) = ev.msdv_z {
        out["msdv_m_s1_5"] = json!(m);
    }
    if let Some(h) = &ev.health {
        out["health"] = json!({
            "a_w_m_s2": h.a_w,
            "a8_m_s2": h.a8,
            "exposure_h": h.exposure_h,
            "caution_zone": zone(h.zone),
        });
    }
    out
}

/// The text: every axis, `>` marking the `--axis` one (the axis `--json` reports on top).
fn text(r: &Request, rec: &Record, ev: &RecordEvaluation, picked: Axis) -> String {
    let mut s = format!(
        "{}: {} samples at {} Hz, {} site\n{:>4} {:>6} {:>10} {:>10} {:>10} {:>7}\n",
        r.path,
        rec.axes[0].1.len(),
        rec.fs_hz,
        r.site,
        "axis",
        "W",
        "a_w m/s2",
        "MTVV m/s2",
        "VDV m/s1.75",
        "crest"
    );
    for e in &ev.axes {
        let crest = if e.summary.crest_factor.is_finite() {
            format!("{:.2}", e.summary.crest_factor)
        } else {
            "-".into() // no vibration on this axis: peak over r.m.s. is undefined
        };
        s += &format!(
            "{}{:>3} {:>6} {:>10.4} {:>10.4} {:>10.4} {:>7}{}\n",
            if e.axis == picked { ">" } else { " " },
            axis_name(e.axis),
            e.weighting.name(),
            e.summary.a_w,
            e.summary.mtvv,
            e.summary.vdv,
            crest,
            if e.additional_methods_needed {
                "  (additional method advised, 6.3.3)"
            } else {
                ""
            }
        );
    }
    s += &format!(
        "> the --axis axis ({}): the one `--json` reports as a_w_m_s2, vdv_m_s1_75, mtvv_m_s2\n",
        axis_name(picked)
    );
    let means: Vec<String> = rec
        .means
        .iter()
        .filter(|m| m.1 != 0.0)
        .map(|(a, m)| format!("{} {m:.4}", axis_name(*a)))
        .collect();
    if !means.is_empty() {
        s += &format!(
            "mean removed before weighting (a static offset, not vibration): {} m/s2\n",
            means.join(", ")
        );
    }
    s += &format!(
        "vibration total value a_v = {:.4} m/s2: {}\n",
        ev.vector_sum,
        ev.comfort.primary.label()
    );
    if let Some(h) = &ev.health {
        s += &format!(
            "health: a_w = {:.4} m/s2, A({}) = {:.4} m/s2, {}\n",
            h.a_w,
            h.exposure_h,
            h.a8,
            zone(h.zone)
        );
    }
    if let Some(m) = ev.msdv_z {
        s += &format!("MSDV_z = {m:.4} m/s1.5 (W_f)\n");
    }
    s
}

pub fn run(r: &Request) -> Result<String, String> {
    let location = match r.site {
        "seat" => Location::SeatSurface,
        "backrest" => Location::Backrest,
        "feet" => Location::Feet,
        other => return Err(format!("--site `{other}`: use seat, backrest or feet")),
    };
    let want = match r.axis {
        "x" => Axis::X,
        "y" => Axis::Y,
        "z" => Axis::Z,
        other => return Err(format!("--axis `{other}`: use x, y or z")),
    };
    if !(r.exposure_h > 10.0 / 60.0 && r.exposure_h <= 24.0) {
        return Err(format!(
            "--exposure-h {}: ISO 2631-1 Figure B.1 covers 10 min to 24 h",
            r.exposure_h
        ));
    }
    let rec = read(r.path)?;
    let axes: Vec<(Axis, &[f64])> = rec.axes.iter().map(|(a, v)| (*a, v.as_slice())).collect();
    let ev =
        evaluate_record(location, rec.fs_hz, &axes, r.exposure_h).map_err(|e| e.to_string())?;
    let pick = ev.axes.iter().find(|e| e.axis == want).ok_or(format!(
        "--axis {}: the record has no `a{}_m_s2` column",
        r.axis, r.axis
    ))?;
    Ok(if r.json || r.csv {
        let v = to_json(r, &rec, &ev, pick);
        crate::validate::whole(&v)?;
        if r.csv {
            crate::csv_out::leaves(&v)?
        } else {
            v.to_string() + "\n"
        }
    } else {
        text(r, &rec, &ev, pick.axis)
    })
}
