//! `Model.ride`: the frequency-domain part of `seatdyn ride` (ISO 8608 road at a speed,
//! the built-in quarter car under the seat unless `vehicle=False`): weighted r.m.s. per
//! ISO 2631-1 channel, vibration total value, health value, absorbed power, DOF r.m.s. and
//! SEAT, with the CLI's grid and road PSD. The time-domain metrics (VDV, MTVV, crest
//! factor) need the seeded simulation and stay with the CLI.

use crate::err;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seatdyn::ride::{random_grid, spectrum, RandomInput, RideSpectrum};
use seatdyn::road::{RoadClass, RoadPsd};
use seatdyn_core::ModelDescription;

/// An ISO 8608 road class driven at a speed: the vertical floor input of `seatdyn ride`.
pub struct Road {
    psd: RoadPsd,
    speed_m_s: f64,
}

impl Road {
    pub fn new(road: &str, speed_kmh: f64) -> PyResult<Road> {
        if !(1.0..=500.0).contains(&speed_kmh) {
            return Err(err("speed_kmh must be in [1, 500]"));
        }
        Ok(Road {
            psd: RoadPsd::class(RoadClass::parse(road).map_err(err)?),
            speed_m_s: speed_kmh / 3.6,
        })
    }

    /// The frequency-domain ride of the model at `p` on this road (the CLI's grid).
    pub fn spectrum(&self, desc: &ModelDescription, p: &[f64]) -> Result<RideSpectrum, String> {
        let zero = |_: f64| 0.0;
        let z_fn = |f: f64| self.psd.temporal(f, self.speed_m_s);
        let input = RandomInput {
            x0: &zero,
            z0: &z_fn,
        };
        spectrum(desc, p, &input, &random_grid(400)).map_err(|e| e.to_string())
    }
}

/// The ride's numbers as the package's dict.
pub fn dict<'py>(
    py: Python<'py>,
    desc: &ModelDescription,
    s: &RideSpectrum,
) -> PyResult<Bound<'py, PyDict>> {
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
