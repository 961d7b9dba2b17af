//! `optimize` and `design_sweep` as Python dicts: `seatdyn_app::optimize` and
//! `seatdyn_app::sweep`, the functions the CLI's `seatdyn optimize` and `seatdyn sweep`
//! call, with the keys of their `--json` (docs/json.md).

use crate::app_err;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use seatdyn_app::optimize::{self, LimitOut};
use seatdyn_app::{sweep, Named};

fn named<'py, T: IntoPyObject<'py> + Copy>(
    py: Python<'py>,
    m: &Named<T>,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in m.iter() {
        d.set_item(k, *v)?;
    }
    Ok(d)
}

fn limits<'py>(py: Python<'py>, l: &[LimitOut]) -> PyResult<Bound<'py, PyList>> {
    let out = PyList::empty(py);
    for x in l {
        let d = PyDict::new(py);
        d.set_item("element", &x.element)?;
        d.set_item("kind", x.kind)?;
        d.set_item("max_m", x.max_m)?;
        out.append(d)?;
    }
    Ok(out)
}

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
    let d = PyDict::new(py);
    d.set_item("model", &o.model)?;
    d.set_item("input", &o.input)?;
    d.set_item("constrained", o.constrained)?;
    d.set_item("params", named(py, &o.params)?)?;
    d.set_item("objective_w", o.objective_w)?;
    d.set_item("baseline_w", o.baseline_w)?;
    d.set_item("optimizer_objective_w", o.optimizer_objective_w)?;
    d.set_item("feasible", o.feasible)?;
    d.set_item("violation", o.violation)?;
    d.set_item("evaluations", o.evaluations)?;
    d.set_item("restarts", o.restarts)?;
    d.set_item("generations", o.generations)?;
    d.set_item("wall_s", o.wall_s)?;
    d.set_item("seed", o.seed)?;
    d.set_item("limits", limits(py, &o.limits)?)?;
    d.set_item("static_deflection_m", named(py, &o.static_deflection_m)?)?;
    d.set_item("peak_travel_m", named(py, &o.peak_travel_m)?)?;
    let base_sag = named(py, &o.baseline_static_deflection_m)?;
    d.set_item("baseline_static_deflection_m", base_sag)?;
    d.set_item(
        "baseline_peak_travel_m",
        named(py, &o.baseline_peak_travel_m)?,
    )?;
    d.set_item("baseline_feasible", o.baseline_feasible)?;
    for (key, list) in [
        ("sensitivity_baseline", &o.sensitivity_baseline),
        ("sensitivity_optimum", &o.sensitivity_optimum),
    ] {
        let l = PyList::empty(py);
        for x in list {
            let e = PyDict::new(py);
            e.set_item("param", &x.param)?;
            e.set_item("dP_dlnx_w", x.dp_dlnx_w)?;
            l.append(e)?;
        }
        d.set_item(key, l)?;
    }
    d.set_item("units", named(py, &o.units)?)?;
    d.set_item("at_bound", named(py, &o.at_bound)?)?;
    if let Some(note) = o.linearised_about {
        d.set_item("linearised_about", note)?;
    }
    Ok(d)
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
    let d = PyDict::new(py);
    d.set_item("model", &o.model)?;
    d.set_item("input", &o.input)?;
    d.set_item("weighted", o.weighted)?;
    d.set_item("objective", o.objective)?;
    d.set_item("design", o.design)?;
    d.set_item("seed", o.seed)?;
    d.set_item("evaluations", o.evaluations)?;
    d.set_item("wall_s", o.wall_s)?;
    d.set_item("designs_per_s", o.designs_per_s)?;
    d.set_item("constrained", o.constrained)?;
    d.set_item("limits", limits(py, &o.limits)?)?;
    d.set_item("non_finite", o.non_finite)?;
    let vars = PyList::empty(py);
    for v in &o.variables {
        let e = PyDict::new(py);
        e.set_item("param", &v.param)?;
        e.set_item("lower", v.lower)?;
        e.set_item("upper", v.upper)?;
        e.set_item("spacing", v.spacing)?;
        if let Some(n) = v.levels {
            e.set_item("levels", n)?;
        }
        vars.append(e)?;
    }
    d.set_item("variables", vars)?;
    let b = &o.best;
    let best = PyDict::new(py);
    best.set_item("index", b.index)?;
    best.set_item("params", named(py, &b.params)?)?;
    best.set_item("objective_w", b.objective_w)?;
    best.set_item("sweep_objective_w", b.sweep_objective_w)?;
    if let (Some(f), Some(v)) = (b.feasible, b.violation) {
        best.set_item("feasible", f)?;
        best.set_item("violation", v)?;
    }
    if let (Some(sag), Some(travel)) = (&b.static_deflection_m, &b.travel_m) {
        best.set_item("static_deflection_m", named(py, sag)?)?;
        best.set_item("travel_m", named(py, travel)?)?;
    }
    d.set_item("best", best)?;
    if let Some(n) = o.feasible {
        d.set_item("feasible", n)?;
    }
    if let Some(note) = o.linearised_about {
        d.set_item("linearised_about", note)?;
    }
    Ok(d)
}
