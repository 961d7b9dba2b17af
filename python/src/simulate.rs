//! `Model.simulate`: `seatdyn simulate` computed by `seatdyn_app::simulate` — the CLI's
//! code, so the same input grammar, bounds and numbers. The model is reloaded about its
//! drawn reference with its laws kept (the `Model` itself holds the tangent linear model
//! the frequency-domain methods use), with the same overrides.

use crate::source::{read_disk, Source};
use crate::{app_err, app_msg, err};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seatdyn_app::simulate::{self, Parsed, SimulateRequest, Simulation};
use seatdyn_app::Session;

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

/// The result as `seatdyn simulate --json`'s keys (its `Serialize`).
pub fn dict<'py>(py: Python<'py>, r: &Simulation) -> PyResult<Bound<'py, PyDict>> {
    crate::to_py(py, r)
}
