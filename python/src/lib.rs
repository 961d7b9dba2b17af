//! `import seatdyn`: the seatdyn models and analyses from Python, returning numpy arrays
//! and dicts with the same numbers as the `seatdyn` CLI's `--json` (same runtime calls).
//!
//! Like the CLI, this is an outer layer: it reads spec files (through `seatdyn-spec`), the
//! runtime crates stay free of I/O.

use nalgebra::DMatrix;
use numpy::ndarray::Array2;
use numpy::{Complex64, IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use seatdyn_core::ModelDescription;

mod analyses;
mod ride;

fn err(msg: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(msg.to_string())
}

fn array2<'py>(py: Python<'py>, m: &DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((m.nrows(), m.ncols()), |(i, j)| m[(i, j)]).into_pyarray(py)
}

/// A model: its description, ready for any analysis at any parameters.
#[pyclass(module = "seatdyn", frozen)]
struct Model {
    desc: ModelDescription,
    /// What `load` was given: built-in name or spec path (for composing a vehicle).
    source: String,
}

impl Model {
    /// The parameter vector: the spec's defaults with keyword overrides (SI), checked as
    /// `seatdyn --param` checks them.
    fn params(&self, kw: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<f64>> {
        let mut p = self.desc.defaults();
        if let Some(kw) = kw {
            for (k, v) in kw.iter() {
                let name: String = k.extract()?;
                let i = self.desc.param_index(&name).ok_or_else(|| {
                    err(format!(
                        "model `{}` has no parameter `{name}`",
                        self.desc.name
                    ))
                })?;
                let x: f64 = v
                    .extract()
                    .map_err(|_| err(format!("parameter {name}: not a number")))?;
                if !x.is_finite() || x < 0.0 {
                    return Err(err(format!(
                        "parameter {name}={x}: must be finite and not negative"
                    )));
                }
                p[i] = x;
            }
        }
        if let Some(msg) = seatdyn_derive::ill_posed(&self.desc, &p) {
            return Err(err(format!(
                "model `{}` with these parameters: {msg}",
                self.desc.name
            )));
        }
        Ok(p)
    }
}

/// `--freq`-style grid: a `START:STOP:STEP` string or a sequence of frequencies (Hz).
fn grid(freq: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let f: Vec<f64> = if let Ok(s) = freq.extract::<String>() {
        let parts: Vec<f64> = s
            .split(':')
            .map(|x| x.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| err(format!("freq `{s}`: expected START:STOP:STEP in Hz")))?;
        match parts[..] {
            [a, b, c] => seatdyn::frf::grid(a, b, c),
            _ => return Err(err(format!("freq `{s}`: expected START:STOP:STEP in Hz"))),
        }
    } else {
        freq.extract()?
    };
    if f.is_empty() || f.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
        return Err(err("freq: frequencies must be positive and finite"));
    }
    Ok(f)
}

#[pymethods]
impl Model {
    #[getter]
    fn name(&self) -> String {
        self.desc.name.clone()
    }

    /// DOF names, in the order of the matrices' rows.
    #[getter]
    fn dof_names(&self) -> Vec<String> {
        self.desc.dofs.iter().map(|d| d.name.clone()).collect()
    }

    /// Parameter name → default (SI).
    #[getter]
    fn params_default<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for p in &self.desc.params {
            d.set_item(&p.name, p.default)?;
        }
        Ok(d)
    }

    /// Inputs of `f_c`'s columns: x0, z0, xd0, zd0.
    #[getter]
    fn inputs(&self) -> Vec<&'static str> {
        seatdyn_core::INPUTS.to_vec()
    }

    /// `{"M", "C", "K", "f_c"}` as numpy arrays (SI), as `seatdyn matrices --json`.
    #[pyo3(signature = (**params))]
    fn matrices<'py>(
        &self,
        py: Python<'py>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let m = self.desc.matrices(&self.params(params)?);
        let d = PyDict::new(py);
        d.set_item("M", array2(py, &m.m))?;
        d.set_item("C", array2(py, &m.c))?;
        d.set_item("K", array2(py, &m.k))?;
        d.set_item("f_c", array2(py, &m.f_c))?;
        Ok(d)
    }

    /// `(A, B, C, D)`: state `[q; q̇]`, inputs `[x0, z0, ẋ0, ż0]`, outputs `q`, `D = 0`
    /// (`seatdyn::system::LinearSystem::state_space`).
    #[pyo3(signature = (**params))]
    fn state_space<'py>(
        &self,
        py: Python<'py>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let sys = seatdyn::system::LinearSystem::new(&self.desc, &self.params(params)?);
        let ss = sys.state_space();
        let n = sys.n;
        let mut c = DMatrix::zeros(n, 2 * n);
        c.view_mut((0, 0), (n, n)).fill_with_identity();
        let d = DMatrix::zeros(n, 4);
        PyTuple::new(
            py,
            [
                array2(py, &ss.a),
                array2(py, &ss.b),
                array2(py, &c),
                array2(py, &d),
            ],
        )
    }

    /// Complex displacement response (frequencies × DOFs, m/m or rad/m) to unit floor
    /// motion `input` ("x0" or "z0"), as `seatdyn frf --json`.
    #[pyo3(signature = (freq_hz, input = "z0", **params))]
    fn frf<'py>(
        &self,
        py: Python<'py>,
        freq_hz: &Bound<'py, PyAny>,
        input: &str,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyArray2<Complex64>>> {
        let u = seatdyn::frf::Input::named(&self.desc, input)
            .map_err(|e| err(format!("input {e}")))?;
        let f = grid(freq_hz)?;
        let r = seatdyn::frf::FrequencyResponse::compute(&self.desc, &self.params(params)?, &f, u);
        let out = Array2::from_shape_fn((f.len(), self.desc.n_dof()), |(j, i)| {
            let z = r.q[(i, j)];
            Complex64::new(z.re, z.im)
        });
        if out.iter().any(|z| !(z.re.is_finite() && z.im.is_finite())) {
            return Err(err("the response is not finite for these parameters"));
        }
        Ok(out.into_pyarray(py))
    }

    /// Frequencies (Hz) of a grid, as the analyses take it.
    #[staticmethod]
    fn grid<'py>(
        py: Python<'py>,
        freq_hz: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(grid(freq_hz)?.into_pyarray(py))
    }

    /// Undamped modes and damped poles, as `seatdyn modes --json`.
    #[pyo3(signature = (**params))]
    fn modes<'py>(
        &self,
        py: Python<'py>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        analyses::modes(py, &self.desc, &self.params(params)?)
    }

    /// The thesis's tone sum of absorbed power, as `seatdyn power --json`.
    #[pyo3(signature = (input = "displacement:0.005", freq_hz = None, weighted = false, dampers = "thesis", **params))]
    fn power<'py>(
        &self,
        py: Python<'py>,
        input: &str,
        freq_hz: Option<&Bound<'py, PyAny>>,
        weighted: bool,
        dampers: &str,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let f = match freq_hz {
            Some(f) => grid(f)?,
            None => seatdyn::power::thesis_grid(),
        };
        let opts = analyses::power_options(&self.desc, input, weighted, dampers)?;
        analyses::power(py, &self.desc, &self.params(params)?, &f, &opts)
    }

    /// The seat minimising the weighted absorbed power over the spec's design variables,
    /// within its default sag and travel limits, as `seatdyn optimize --json`.
    #[pyo3(signature = (input = "displacement:0.005", unconstrained = false, seed = 1, generations = 300, population = 0, **params))]
    #[allow(clippy::too_many_arguments)]
    fn optimize<'py>(
        &self,
        py: Python<'py>,
        input: &str,
        unconstrained: bool,
        seed: u64,
        generations: usize,
        population: usize,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let p = self.params(params)?;
        let req = analyses::OptimizeRequest {
            input,
            unconstrained,
            seed,
            generations,
            population,
        };
        analyses::optimize(py, &self.desc, &p, &req)
    }

    /// Poles, transmission zeros and gain of `input` to `output` (a DOF or `SITE.x|z`),
    /// as `seatdyn tf --json`: `H(s) = gain ∏(s − z) / ∏(s − p)`.
    #[pyo3(signature = (input, output, **params))]
    fn tf<'py>(
        &self,
        py: Python<'py>,
        input: &str,
        output: &str,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let tf = seatdyn::transfer::of_model(
            &self.desc,
            &self.params(params)?,
            input,
            output,
        )
        .map_err(err)?;
        let c = |v: &[seatdyn::C64]| -> Vec<Complex64> {
            v.iter().map(|z| Complex64::new(z.re, z.im)).collect()
        };
        let d = PyDict::new(py);
        d.set_item("poles", c(&tf.poles).into_pyarray(py))?;
        d.set_item("zeros", c(&tf.zeros).into_pyarray(py))?;
        // A gain beyond double precision is inf here; gain_log10 is always its size.
        d.set_item("gain", tf.gain.value())?;
        d.set_item("gain_log10", tf.gain.log10())?;
        if let (Some(num), Some(den)) = (tf.numerator(), tf.denominator()) {
            d.set_item("numerator", num.into_pyarray(py))?;
            d.set_item("denominator", den.into_pyarray(py))?;
        }
        Ok(d)
    }

    /// The ride on an ISO 8608 road (`seatdyn ride --road R --speed-kmh V`, its
    /// frequency-domain numbers); `vehicle=False` is `--no-vehicle`. Parameters apply to
    /// the seat model (not the vehicle's).
    #[pyo3(signature = (road = "C", speed_kmh = 60.0, vehicle = true, **params))]
    fn ride<'py>(
        &self,
        py: Python<'py>,
        road: &str,
        speed_kmh: f64,
        vehicle: bool,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        if !vehicle {
            return ride::ride(py, &self.desc, &self.params(params)?, road, speed_kmh);
        }
        let on = Model {
            desc: ride::on_quarter_car(&self.source)?,
            source: self.source.clone(),
        };
        let p = on.params(params)?;
        ride::ride(py, &on.desc, &p, road, speed_kmh)
    }

    fn __repr__(&self) -> String {
        format!(
            "<seatdyn.Model {} ({} DOF)>",
            self.desc.name,
            self.desc.n_dof()
        )
    }
}

/// A built-in model by name (`seatdyn.models()`), or a model spec file (YAML) by path.
#[pyfunction]
fn load(name_or_path: &str) -> PyResult<Model> {
    if let Some(desc) = seatdyn_models::by_name(name_or_path) {
        return Ok(Model {
            desc,
            source: name_or_path.to_string(),
        });
    }
    let path = std::path::Path::new(name_or_path);
    if !path.exists() {
        return Err(err(format!(
            "`{name_or_path}` is neither a built-in model ({}) nor a spec file",
            seatdyn_models::names().join(", ")
        )));
    }
    let model = seatdyn_spec::load_model(path).map_err(err)?;
    let desc = seatdyn_derive::derive(&model).map_err(err)?.description;
    Ok(Model {
        desc,
        source: name_or_path.to_string(),
    })
}

/// The built-in model names.
#[pyfunction]
fn models() -> Vec<&'static str> {
    seatdyn_models::names()
}

#[pymodule]
#[pyo3(name = "seatdyn")]
fn seatdyn_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Model>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    Ok(())
}
