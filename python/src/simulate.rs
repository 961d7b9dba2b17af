//! `Model.simulate`: `seatdyn simulate` computed by `seatdyn_app::simulate` — the CLI's
//! code, so the same input grammar, bounds and numbers. The model is reloaded about its
//! drawn reference with its laws kept (the `Model` itself holds the tangent linear model
//! the frequency-domain methods use), with the same overrides.

use crate::source::{read_disk, Source};
use crate::{app_err, app_msg, err};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use seatdyn_app::simulate::{self, Parsed, SimulateRequest, Simulation};
use seatdyn_app::{Named, Session};

/// The request of `input` (the CLI's `--input` grammar; `record:FILE` read here).
pub fn request(
    input: &str,
    duration_s: f64,
    seed: u64,
    large_motion: bool,
) -> PyResult<SimulateRequest> {
    // The one excitation grammar (docs/cli.md), as `seatdyn simulate --excitation`.
    let e = seatdyn_app::excitation::Excitation::parse_as("excitation", input).map_err(app_err)?;
    let parsed = simulate::from_excitation(&e).map_err(app_err)?;
    let inp = match parsed {
        Parsed::Ready(i) => i,
        Parsed::RecordFile(path) => {
            let text = read_disk(std::path::Path::new(&path))
                .map_err(|e| err(format!("excitation record:{path}: {e}")))?;
            let file = seatdyn_app::ride::Text { name: path, text };
            let rec = seatdyn_app::iso2631::record(&file).map_err(app_err)?;
            simulate::record_input(&rec).map_err(app_err)?
        }
    };
    let mut req = SimulateRequest::new(inp, input, duration_s, seed).map_err(app_err)?;
    req.large_motion = large_motion;
    Ok(req)
}

/// Load `source` as the request needs it, with `overrides` (checked as `--param`).
pub fn session(
    source: &Source,
    req: &SimulateRequest,
    overrides: &[(String, f64)],
) -> PyResult<Session> {
    let params: Vec<String> = overrides
        .iter()
        .map(|(k, v)| format!("{k}={v:e}"))
        .collect();
    let load = req.load(source.given(), &params);
    Session::load(&load, &|p| source.read(p)).map_err(|e| err(app_msg(e)))
}

fn named<'py>(py: Python<'py>, m: &Named<f64>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in m.iter() {
        d.set_item(k, *v)?;
    }
    Ok(d)
}

/// The result as `seatdyn simulate --json`'s keys.
pub fn dict<'py>(py: Python<'py>, r: &Simulation) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("duration_s", r.duration_s)?;
    d.set_item("kinematics", r.kinematics)?;
    d.set_item("a_w_m_s2", named(py, &r.a_w_m_s2)?)?;
    d.set_item("vdv_m_s1_75", named(py, &r.vdv_m_s1_75)?)?;
    d.set_item("mtvv_m_s2", named(py, &r.mtvv_m_s2)?)?;
    d.set_item("crest_factor", named(py, &r.crest_factor)?)?;
    d.set_item("seat_value_percent", named(py, &r.seat_value_percent)?)?;
    d.set_item("peak_travel_m", named(py, &r.peak_travel_m)?)?;
    d.set_item("absorbed_power_w", r.absorbed_power_w)?;
    let events = PyList::empty(py);
    for e in &r.events {
        let x = PyDict::new(py);
        x.set_item("t_s", e.t_s)?;
        x.set_item("element", &e.element)?;
        x.set_item("kind", e.kind)?;
        events.append(x)?;
    }
    d.set_item("events", events)?;
    d.set_item("wall_s", r.wall_s)?;
    Ok(d)
}
