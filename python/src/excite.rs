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

/// One `DeprecationWarning` (`stacklevel=1`: the caller's line).
fn warn(py: Python<'_>, old: &str, new: &str) -> PyResult<()> {
    let msg = format!("{old} is deprecated and goes in the next release; write {new}");
    let msg = CString::new(msg).map_err(|e| crate::err(e.to_string()))?;
    PyErr::warn(py, py.get_type::<PyDeprecationWarning>().as_any(), &msg, 1)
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
    seatdyn_app::options::tone_and_limits(command, &[], &written, &[], &mut notes)
        .map_err(app_err)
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
        warn(py, &was.join(", "), &format!("excitation=\"road:{c}:{kmh}\""))?;
    }
    Ok((c.to_string(), kmh))
}
