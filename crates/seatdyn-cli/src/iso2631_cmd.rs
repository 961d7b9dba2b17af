//! `seatdyn iso2631 <record.csv>`: a measured acceleration time history evaluated per
//! ISO 2631-1. The CSV names its columns with units: `time_s` and any of `ax_m_s2`,
//! `ay_m_s2`, `az_m_s2` (or `ax_g`, … in units of standard gravity).

use seatdyn::iso2631::{Axis, HealthZone, Location};
use seatdyn::record::{evaluate_record, AxisEvaluation, RecordEvaluation};
use serde_json::{json, Map, Value};

/// Standard gravity (m/s²), for columns given in g.
const G: f64 = 9.80665;

pub struct Request<'a> {
    pub path: &'a str,
    pub axis: &'a str,
    pub site: &'a str,
    pub exposure_h: f64,
    pub json: bool,
    /// CSV `quantity,value`: every number of the JSON under its path.
    pub csv: bool,
}

pub(crate) struct Record {
    pub(crate) fs_hz: f64,
    pub(crate) axes: Vec<(Axis, Vec<f64>)>,
}

fn axis_of(name: &str) -> Option<(Axis, f64)> {
    let (ax, unit) = name.split_once('_')?;
    let axis = match ax {
        "ax" => Axis::X,
        "ay" => Axis::Y,
        "az" => Axis::Z,
        _ => return None,
    };
    let scale = match unit {
        "m_s2" => 1.0,
        "g" => G,
        _ => return None,
    };
    Some((axis, scale))
}

pub(crate) fn read(path: &str) -> Result<Record, String> {
    let text = crate::specs::read_bounded(path.as_ref(), crate::specs::MAX_CSV_BYTES)
        .map_err(|e| format!("{path}: {e}"))?;
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (_, header) = lines.next().ok_or(format!("{path}: the file is empty"))?;
    let names: Vec<&str> = header
        .trim_start_matches('\u{feff}')
        .split(',')
        .map(str::trim)
        .collect();
    if names.first() != Some(&"time_s") {
        return Err(format!(
            "{path}:1: the first column must be `time_s` (header with units: time_s,ax_m_s2,ay_m_s2,az_m_s2), got `{}`",
            names.first().unwrap_or(&"")
        ));
    }
    let mut cols = Vec::new();
    for n in &names[1..] {
        let a = axis_of(n).ok_or(format!(
            "{path}:1: unknown column `{n}` (use ax_m_s2, ay_m_s2, az_m_s2 or ax_g, ay_g, az_g)"
        ))?;
        if cols.iter().any(|(b, _): &(Axis, f64)| *b == a.0) {
            return Err(format!("{path}:1: axis of `{n}` appears twice"));
        }
        cols.push(a);
    }
    if cols.is_empty() {
        return Err(format!("{path}:1: no acceleration column"));
    }
    let mut t = Vec::new();
    let mut data: Vec<Vec<f64>> = vec![Vec::new(); cols.len()];
    for (i, line) in lines {
        let v: Vec<&str> = line.split(',').map(str::trim).collect();
        if v.len() != names.len() {
            return Err(format!(
                "{path}:{}: expected {} columns, got {}",
                i + 1,
                names.len(),
                v.len()
            ));
        }
        let num = |s: &str, col: &str| -> Result<f64, String> {
            s.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or(format!(
                    "{path}:{}: `{s}` in column `{col}` is not a finite number",
                    i + 1
                ))
        };
        t.push(num(v[0], "time_s")?);
        for (k, d) in data.iter_mut().enumerate() {
            d.push(num(v[k + 1], names[k + 1])? * cols[k].1);
        }
    }
    if t.len() < 2 {
        return Err(format!("{path}: needs at least two samples"));
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    let uniform = t
        .windows(2)
        .all(|w| ((w[1] - w[0]) - dt).abs() <= 1e-6 * dt);
    if !(dt > 0.0) || !uniform {
        return Err(format!("{path}: `time_s` must increase in uniform steps"));
    }
    Ok(Record {
        fs_hz: 1.0 / dt,
        axes: cols.iter().map(|c| c.0).zip(data).collect(),
    })
}

fn axis_name(a: Axis) -> &'static str {
    match a {
        Axis::X => "x",
        Axis::Y => "y",
        _ => "z",
    }
}

fn axis_json(e: &AxisEvaluation) -> Value {
    json!({
        "weighting": e.weighting.name(),
        "k_comfort": e.k_comfort,
        "a_w_m_s2": e.summary.a_w,
        "vdv_m_s1_75": e.summary.vdv,
        "mtvv_m_s2": e.summary.mtvv,
        "crest_factor": e.summary.crest_factor,
        "additional_methods_needed": e.additional_methods_needed,
    })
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
        axes.insert(axis_name(e.axis).into(), axis_json(e));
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
        "crest_factor": pick.summary.crest_factor,
        "axes": axes,
        "vector_sum_m_s2": ev.vector_sum,
        "comfort": ev.comfort.primary.label(),
    });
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

fn text(r: &Request, rec: &Record, ev: &RecordEvaluation) -> String {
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
        s += &format!(
            "{:>4} {:>6} {:>10.4} {:>10.4} {:>10.4} {:>7.2}{}\n",
            axis_name(e.axis),
            e.weighting.name(),
            e.summary.a_w,
            e.summary.mtvv,
            e.summary.vdv,
            e.summary.crest_factor,
            if e.additional_methods_needed {
                "  (additional method advised, 6.3.3)"
            } else {
                ""
            }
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
        text(r, &rec, &ev)
    })
}
