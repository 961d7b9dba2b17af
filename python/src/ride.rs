//! `Model.ride`: `seatdyn ride` on an ISO 8608 road (the built-in quarter car under the seat
//! unless `vehicle=False`), computed by `seatdyn_app::ride` — the CLI's code, so Python's
//! ride has the same VDV, MTVV and crest factors and the same frequency-domain numbers.
//! `ride_batch` takes the frequency-domain part alone (`seatdyn_app::ride::spectrum_only`).

use crate::app_err;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seatdyn::ride::RideSpectrum;
use seatdyn_app::ride::{Request, Ride, Value};
use seatdyn_app::{Named, Session};

/// A road ride's request: class, speed and the simulation's length, seed and rate.
pub fn request(road: &str, speed_kmh: f64, duration_s: f64, seed: u64) -> PyResult<Request> {
    let r = Request {
        road: road.to_string(),
        speed_kmh,
        duration_s,
        seed,
        ..Default::default()
    };
    r.check().map_err(app_err)?;
    Ok(r)
}

fn named<'py>(py: Python<'py>, m: &Named<f64>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in m.iter() {
        d.set_item(k, *v)?;
    }
    Ok(d)
}

/// The ride's numbers as the package's dict: `seatdyn ride --json`'s keys (numbers only),
/// plus the spectrum's `a_rms_m_s2` and `freq_hz`.
pub fn dict<'py>(py: Python<'py>, r: &Ride) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("model", &r.model)?;
    d.set_item("duration_s", r.duration_s)?;
    d.set_item("a_w_m_s2", named(py, &r.a_w_m_s2)?)?;
    d.set_item("a_w_time_domain_m_s2", named(py, &r.a_w_time_domain_m_s2)?)?;
    d.set_item("vtv_m_s2", r.vtv_m_s2)?;
    d.set_item("health_a_w_m_s2", r.health_a_w_m_s2)?;
    d.set_item("vdv_m_s1_75", named(py, &r.vdv_m_s1_75)?)?;
    d.set_item("mtvv_m_s2", r.mtvv_m_s2)?;
    d.set_item(
        "mtvv_per_channel_m_s2",
        named(py, &r.mtvv_per_channel_m_s2)?,
    )?;
    d.set_item("crest_factor", r.crest_factor)?;
    d.set_item(
        "crest_factor_per_channel",
        named(py, &r.crest_factor_per_channel)?,
    )?;
    d.set_item("comfort", r.comfort)?;
    d.set_item("absorbed_power_w", r.absorbed_power_w)?;
    d.set_item(
        "absorbed_power_time_domain_w",
        r.absorbed_power_time_domain_w,
    )?;
    let dof = PyDict::new(py);
    for (name, x) in r.dof_rms.iter() {
        let e = PyDict::new(py);
        e.set_item("displacement", x.displacement)?;
        e.set_item("acceleration", x.acceleration)?;
        dof.set_item(name, e)?;
    }
    d.set_item("dof_rms", dof)?;
    let seat = PyDict::new(py);
    for (ax, v) in [
        ("x", &r.seat_value_percent.x),
        ("z", &r.seat_value_percent.z),
    ] {
        if let Value::Number(v) = v {
            seat.set_item(ax, *v)?;
        }
    }
    d.set_item("seat_value_percent", seat)?;
    if let Some(s) = &r.spectrum {
        let a_rms = PyDict::new(py);
        for (i, c) in s.channels.iter().enumerate() {
            a_rms.set_item(&c.name, s.a_rms[i])?;
        }
        d.set_item("a_rms_m_s2", a_rms)?;
        d.set_item("freq_hz", s.freq_hz.clone().into_pyarray(py))?;
    }
    Ok(d)
}

/// The frequency-domain ride of one design (a batch row): the application layer's exact
/// spectrum and its combined values, as `ride`'s.
pub fn spectrum(s: &Session, r: &Request) -> Result<(RideSpectrum, f64, f64), String> {
    let sp = seatdyn_app::ride::spectrum_only(s, r).map_err(|e| e.to_string())?;
    let (vtv, health) = seatdyn_app::ride::combined(sp.channels.iter().zip(sp.a_w.iter().copied()));
    Ok((sp, vtv, health))
}
