//! `optimize` and `design_sweep` as Python dicts: `seatdyn_app::optimize` and
//! `seatdyn_app::sweep`, the functions the CLI's `seatdyn optimize` and `seatdyn sweep`
//! call, their results turned into Python by the same `Serialize` that writes the CLI's
//! `--json` (docs/json.md), so the keys cannot drift from it.

use crate::{app_err, to_py};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seatdyn_app::{optimize, sweep};

/// `seatdyn optimize --json`'s document (one occupant, `--input`): the same request checks,
/// search and evaluation.
pub fn optimize<'py>(
    py: Python<'py>,
    s: &seatdyn_app::Session,
    req: &optimize::Request,
) -> PyResult<Bound<'py, PyDict>> {
    let prepared = optimize::prepare(s, req).map_err(app_err)?;
    let o = py
        .detach(|| optimize::optimum::run(s, req, &prepared, &mut |_| {}))
        .map_err(app_err)?;
    to_py(py, &o)
}

/// `seatdyn sweep --json`'s document: the same plan, evaluations and best design.
pub fn design_sweep<'py>(
    py: Python<'py>,
    s: &seatdyn_app::Session,
    req: &sweep::Request,
) -> PyResult<Bound<'py, PyDict>> {
    let prepared = sweep::prepare(s, req).map_err(app_err)?;
    let o = py
        .detach(|| sweep::run(s, req, &prepared, false, &mut |_, _, _| {}))
        .map_err(app_err)?;
    to_py(py, &o)
}
