//! `Model.ride`: the frequency-domain part of `seatdyn ride` (ISO 8608 road at a speed,
//! the built-in quarter car under the seat unless `vehicle=False`): weighted r.m.s. per
//! ISO 2631-1 channel, vibration total value, health value, absorbed power, DOF r.m.s. and
//! SEAT, with the CLI's grid and road PSD. The time-domain metrics (VDV, MTVV, crest
//! factor) need the seeded simulation and stay with the CLI.

use crate::err;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seatdyn::ride::{random_grid, spectrum, RandomInput};
use seatdyn::road::{RoadClass, RoadPsd};
use seatdyn_core::ModelDescription;
use std::path::{Path, PathBuf};

// The CLI's embedded specs, compiled here from the same file (so built-in names compose
// with the same quarter car the CLI uses).
#[path = "../../crates/seatdyn-cli/src/specs.rs"]
#[allow(dead_code)]
mod specs;

/// The model composed with the built-in quarter car below the seat.
pub fn on_quarter_car(name_or_path: &str) -> PyResult<ModelDescription> {
    let builtin = specs::model_path(name_or_path);
    let path = builtin.clone().unwrap_or_else(|| name_or_path.to_string());
    let reader: &dyn Fn(&Path) -> std::io::Result<String> = if builtin.is_some() {
        &specs::read
    } else {
        &specs::read_disk_first
    };
    let model = seatdyn_spec::load_model_composed(
        Path::new(&path),
        &[PathBuf::from(specs::QUARTER_CAR)],
        reader,
    )
    .map_err(err)?;
    Ok(seatdyn_derive::derive(&model).map_err(err)?.description)
}

pub fn ride<'py>(
    py: Python<'py>,
    desc: &ModelDescription,
    p: &[f64],
    road: &str,
    speed_kmh: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let v = speed_kmh / 3.6;
    if !(1.0..=500.0).contains(&speed_kmh) {
        return Err(err("speed_kmh must be in [1, 500]"));
    }
    let psd = RoadPsd::class(RoadClass::parse(road).map_err(err)?);
    let zero = |_: f64| 0.0;
    let z_fn = |f: f64| psd.temporal(f, v);
    let s = spectrum(
        desc,
        p,
        &RandomInput {
            x0: &zero,
            z0: &z_fn,
        },
        &random_grid(400),
    )
    .map_err(err)?;
    let d = PyDict::new(py);
    let a_w = PyDict::new(py);
    let a_rms = PyDict::new(py);
    for (i, c) in s.channels.iter().enumerate() {
        a_w.set_item(&c.name, s.a_w[i])?;
        a_rms.set_item(&c.name, s.a_rms[i])?;
    }
    d.set_item("a_w_m_s2", a_w)?;
    d.set_item("a_rms_m_s2", a_rms)?;
    d.set_item("vtv_m_s2", s.vtv)?;
    d.set_item("health_a_w_m_s2", s.health_a_w)?;
    d.set_item("absorbed_power_w", s.absorbed_power_w)?;
    let dof = PyDict::new(py);
    for (dd, (x, a)) in desc.dofs.iter().zip(&s.dof_rms) {
        let e = PyDict::new(py);
        e.set_item("displacement", *x)?;
        e.set_item("acceleration", *a)?;
        dof.set_item(&dd.name, e)?;
    }
    d.set_item("dof_rms", dof)?;
    let seat = PyDict::new(py);
    for (ax, v) in ["x", "z"].iter().zip(s.seat_value_percent()) {
        if let Some(v) = v {
            seat.set_item(*ax, v)?;
        }
    }
    d.set_item("seat_value_percent", seat)?;
    d.set_item("freq_hz", s.freq_hz.clone().into_pyarray(py))?;
    Ok(d)
}
