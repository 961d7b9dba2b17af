//! The excitation keywords of the package, in the CLI's grammar (docs/cli.md) and parsed
//! by the same code (`seatdyn_app::excitation`): `excitation="acceleration:1"` for
//! `power`/`optimize`, `excitation="road:C:60"` for `ride`. The old keywords (`input=` as
//! an amplitude, `road=`, `speed_kmh=`, a bare class as `ride`'s first argument) still work
//! with a `DeprecationWarning` naming the new spelling.

use crate::app_err;
use pyo3::exceptions::PyDeprecationWarning;
use pyo3::prelude::*;
use seatdyn_app::excitation::{Excitation, RoadProfile};
use std::ffi::CString;

/// One `DeprecationWarning` naming the new spelling (`stacklevel=1`: the caller's line).
fn warn(py: Python<'_>, old: &str, new: &str) -> PyResult<()> {
    deprecation(
        py,
        &format!("{old} is deprecated and goes in the next release; write {new}"),
    )
}

/// One `DeprecationWarning` with `msg` as written (the app's notes say it whole).
fn deprecation(py: Python<'_>, msg: &str) -> PyResult<()> {
    let msg = CString::new(msg).map_err(|e| crate::err(e.to_string()))?;
    PyErr::warn(py, py.get_type::<PyDeprecationWarning>().as_any(), &msg, 1)
}

/// `limits=` as `--limit` reads them: metres (`static_m=`), the deprecated millimetre
/// spelling with a `DeprecationWarning` naming the new one.
pub fn limits(py: Python<'_>, limits: &[String]) -> PyResult<()> {
    let mut notes = Vec::new();
    for l in limits {
        seatdyn_app::options::limit(l, &mut notes).map_err(app_err)?;
    }
    notes.iter().try_for_each(|n| deprecation(py, n))
}

/// The tone amplitude of `power`/`optimize`: `excitation=` or the deprecated `input=`.
pub fn tone(
    py: Python<'_>,
    command: &'static str,
    excitation: Option<&str>,
    input: Option<&str>,
) -> PyResult<String> {
    if let Some(i) = input {
        if excitation.is_some() {
            return Err(crate::err(format!(
                "input={i:?}: give the amplitude as excitation= alone"
            )));
        }
        warn(py, &format!("input={i:?}"), &format!("excitation={i:?}"))?;
    }
    let written: Vec<String> = excitation.or(input).into_iter().map(String::from).collect();
    let mut notes = Vec::new();
    seatdyn_app::options::tone_and_limits(command, &[], &written, &[], &mut notes).map_err(app_err)
}

/// The road and speed of `ride`: `excitation="road:CLASS:KMH"`, or the deprecated
/// `road=`/`speed_kmh=` (a bare class as the first argument is the old `road`).
pub fn road(
    py: Python<'_>,
    excitation: Option<&str>,
    road: Option<&str>,
    speed_kmh: Option<f64>,
) -> PyResult<(String, f64)> {
    let (excitation, road) = match excitation {
        Some(e) if !e.contains(':') && road.is_none() => (None, Some(e)),
        _ => (excitation, road),
    };
    let old = seatdyn_app::ride::drive::Old {
        road,
        speed_kmh,
        ..Default::default()
    };
    let written: Vec<String> = excitation.into_iter().map(String::from).collect();
    let mut notes = Vec::new();
    let e = seatdyn_app::ride::drive::parse(&written, &old, &mut notes).map_err(app_err)?;
    let Excitation::Road {
        profile: RoadProfile::Class(c),
        speed_kmh: kmh,
    } = e
    else {
        return Err(crate::err(format!(
            "excitation={:?}: the package's ride takes an ISO 8608 class road, road:CLASS:KMH (a record or a road file: `seatdyn ride --excitation`)",
            e.text()
        )));
    };
    if !notes.is_empty() {
        let mut was = Vec::new();
        if let Some(r) = road {
            was.push(format!("road={r:?}"));
        }
        if let Some(v) = speed_kmh {
            was.push(format!("speed_kmh={v}"));
        }
        warn(
            py,
            &was.join(", "),
            &format!("excitation=\"road:{c}:{kmh}\""),
        )?;
    }
    Ok((c.to_string(), kmh))
}

/// What `power(excitation=…)` asks: the thesis's tone sum of an amplitude, or the mean
/// power for a random excitation (`white:S`, `road:CLASS:KMH`, `NAME=white:S`, …).
pub enum PowerAsk {
    Tone(String),
    Mean(Vec<seatdyn_app::excitation::Targeted>),
}

/// `power`'s excitation: one string (`"acceleration:1"`, `"white:0.1"`, `"road:C:60"`) or a
/// list of `NAME=KIND:ARGS`, or the deprecated `input=` amplitude.
pub fn power(
    py: Python<'_>,
    excitation: Option<&Bound<'_, PyAny>>,
    input: Option<&str>,
) -> PyResult<PowerAsk> {
    let written: Vec<String> = match excitation {
        None => Vec::new(),
        Some(e) => match e.extract::<String>() {
            Ok(s) => vec![s],
            Err(_) => e.extract::<Vec<String>>().map_err(|_| {
                crate::err("excitation: a string KIND:ARGS or a list of NAME=KIND:ARGS")
            })?,
        },
    };
    if input.is_some() || written.is_empty() {
        let one = written.first().map(String::as_str);
        return tone(py, "power", one, input).map(PowerAsk::Tone);
    }
    let mut notes = Vec::new();
    let d =
        seatdyn_app::power::drive::parse(&[], &written, None, None, &mut notes).map_err(app_err)?;
    if let Some(p) = seatdyn_app::power::drive::files(&d).first() {
        return Err(crate::err(format!(
            "excitation: {p} is a file; the package reads none (white:S or road:CLASS:KMH here, files with `seatdyn power --excitation`)"
        )));
    }
    if d.random.is_empty() {
        Ok(PowerAsk::Tone(d.amplitude))
    } else {
        Ok(PowerAsk::Mean(d.random))
    }
}

/// `seatdyn power --excitation RANDOM --json`'s numbers (docs/json.md), over 0.5–80 Hz.
pub fn mean_power<'py>(
    py: Python<'py>,
    s: &seatdyn_app::Session,
    (weighted, dampers): (bool, &str),
    excitations: Vec<seatdyn_app::excitation::Targeted>,
) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
    use seatdyn_app::power::mean;
    let req = crate::analyses::power_request(&s.desc, "displacement:1", None, weighted, dampers)?;
    let req = mean::MeanRequest {
        options: req.options,
        excitations,
        files: Vec::new(),
        band: mean::band("0.5:80").map_err(app_err)?,
    };
    let r = py.detach(|| mean::run(s, &req)).map_err(app_err)?;
    // Every key of `seatdyn power --excitation RANDOM --json`, in its order.
    let d = pyo3::types::PyDict::new(py);
    d.set_item("model", &r.model)?;
    d.set_item("weighted", r.weighted)?;
    d.set_item("spectrum", &r.spectrum)?;
    d.set_item("band_hz", r.band_hz.to_vec())?;
    d.set_item("mean_power_w", r.mean_power_w)?;
    d.set_item("total_w", r.total_w)?;
    let axes = pyo3::types::PyDict::new(py);
    axes.set_item("x", r.per_axis_w.x)?;
    axes.set_item("z", r.per_axis_w.z)?;
    d.set_item("per_axis_w", axes)?;
    let named = |m: &seatdyn_app::Named<f64>| -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        let d = pyo3::types::PyDict::new(py);
        for (k, v) in m.iter() {
            d.set_item(k, *v)?;
        }
        Ok(d)
    };
    d.set_item("per_source_w", named(&r.per_source_w)?)?;
    d.set_item("per_damper_w", named(&r.per_damper_w)?)?;
    d.set_item("per_body_w", named(&r.per_body_w)?)?;
    d.set_item("definition", r.definition)?;
    d.set_item("grid_points", r.grid_points)?;
    d.set_item("relative_change", r.relative_change)?;
    Ok(d)
}
