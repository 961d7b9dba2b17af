//! Modes and absorbed power as Python dicts, from the application layer's results (the
//! CLI's `modes` and `power`).

use crate::app_err;
use numpy::{Complex64, IntoPyArray};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seatdyn_app::optimize::thesis_grid;
use seatdyn_core::ModelDescription;

/// `seatdyn modes --json`'s numbers as columns: `undamped_hz`, `undamped_dominant_dof`,
/// `undamped_energy_share`, and `damped` (one array per pole field).
pub fn modes<'py>(py: Python<'py>, s: &seatdyn_app::Session) -> PyResult<Bound<'py, PyDict>> {
    let m = py.detach(|| seatdyn_app::modes::run(s)).map_err(app_err)?;
    let d = PyDict::new(py);
    d.set_item("undamped_hz", m.undamped_hz.clone().into_pyarray(py))?;
    let dom: Vec<String> = m.undamped.iter().map(|x| x.dominant_dof.clone()).collect();
    d.set_item("undamped_dominant_dof", dom)?;
    let share: Vec<f64> = m.undamped.iter().map(|x| x.energy_share).collect();
    d.set_item("undamped_energy_share", share.into_pyarray(py))?;
    let damped = PyDict::new(py);
    let col = |f: &dyn Fn(&seatdyn_app::modes::Pole) -> f64| -> Vec<f64> {
        m.damped.iter().map(f).collect()
    };
    damped.set_item("freq_hz", col(&|x| x.freq_hz).into_pyarray(py))?;
    damped.set_item("zeta", col(&|x| x.zeta).into_pyarray(py))?;
    damped.set_item("damped_hz", col(&|x| x.damped_hz).into_pyarray(py))?;
    damped.set_item("re", col(&|x| x.re).into_pyarray(py))?;
    damped.set_item("im", col(&|x| x.im).into_pyarray(py))?;
    let real: Vec<bool> = m.damped.iter().map(|x| x.real).collect();
    damped.set_item("real", real)?;
    let dd: Vec<Option<String>> = m.damped.iter().map(|x| x.dominant_dof.clone()).collect();
    damped.set_item("dominant_dof", dd)?;
    d.set_item("damped", damped)?;
    Ok(d)
}

/// `--freq`-style grid: a string in the CLI's grammar (`START:STOP:STEP`,
/// `log:START:STOP:N`, `F1,F2,…`) or a sequence of frequencies (Hz), within its bounds.
pub(crate) fn grid(freq: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    match freq.extract::<String>() {
        Ok(s) => seatdyn_app::grid::parse("--freq", &s),
        Err(_) => seatdyn_app::grid::from_values("--freq", &freq.extract::<Vec<f64>>()?),
    }
    .map_err(app_err)
}

/// The request of `power(...)`: the CLI's grammar for the amplitude and the damper set
/// (`thesis`, `occupant`, `all` or element names), the thesis grid by default.
pub fn power_request(
    desc: &ModelDescription,
    input: &str,
    freq_hz: Option<&Bound<'_, PyAny>>,
    weighted: bool,
    dampers: &str,
) -> PyResult<seatdyn_app::power::Request> {
    let spec = seatdyn_app::options::PowerSpec {
        input,
        weighted,
        dampers,
        ..Default::default()
    };
    Ok(seatdyn_app::power::Request {
        options: seatdyn_app::options::power(desc, &spec).map_err(app_err)?,
        input: input.to_string(),
        freq_hz: match freq_hz {
            Some(f) => grid(f)?,
            None => thesis_grid(),
        },
    })
}

/// `seatdyn power --json`'s numbers.
pub fn power<'py>(
    py: Python<'py>,
    s: &seatdyn_app::Session,
    req: &seatdyn_app::power::Request,
) -> PyResult<Bound<'py, PyDict>> {
    let ap = py
        .detach(|| seatdyn_app::power::run(s, req))
        .map_err(app_err)?;
    let d = PyDict::new(py);
    d.set_item("freq_hz", ap.freq_hz.clone().into_pyarray(py))?;
    d.set_item("total_w", ap.total_w)?;
    d.set_item("per_freq_w", ap.per_freq_w.clone().into_pyarray(py))?;
    let per = PyDict::new(py);
    for (n, v) in ap.per_damper_w.iter() {
        per.set_item(n, v)?;
    }
    d.set_item("per_damper_w", per)?;
    let body = PyDict::new(py);
    for (n, v) in ap.per_body_w.iter() {
        body.set_item(n, v)?;
    }
    d.set_item("per_body_w", body)?;
    Ok(d)
}

/// Poles, transmission zeros and gain, as `seatdyn tf --json`: `poles`, `zeros` (complex
/// arrays), `gain`, `gain_log10`, and `numerator`/`denominator` when the result has them.
pub fn tf<'py>(
    py: Python<'py>,
    s: &seatdyn_app::Session,
    req: &seatdyn_app::tf::Request,
) -> PyResult<Bound<'py, PyDict>> {
    let t = py
        .detach(|| seatdyn_app::tf::run(s, req))
        .map_err(app_err)?;
    let c = |v: &[(f64, f64)]| -> Vec<Complex64> {
        v.iter().map(|&(re, im)| Complex64::new(re, im)).collect()
    };
    let d = PyDict::new(py);
    d.set_item("poles", c(&t.poles).into_pyarray(py))?;
    d.set_item("zeros", c(&t.zeros).into_pyarray(py))?;
    // A gain beyond double precision is inf here; gain_log10 is always its size.
    d.set_item("gain", t.tf.gain.value())?;
    d.set_item("gain_log10", t.gain_log10)?;
    if let (Some(num), Some(den)) = (t.tf.numerator(), t.tf.denominator()) {
        d.set_item("numerator", num.into_pyarray(py))?;
        d.set_item("denominator", den.into_pyarray(py))?;
    }
    Ok(d)
}
