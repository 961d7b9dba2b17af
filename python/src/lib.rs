//! `import seatdyn`: the seatdyn models and analyses from Python, returning numpy arrays
//! and dicts with the same numbers as the `seatdyn` CLI's `--json` (same runtime calls).
//!
//! Like the CLI, this is an outer layer over the application layer (`seatdyn-app`): every
//! method builds the app's request and renders its result as numpy arrays and dicts; no
//! analysis, option grammar or bound is written here. It reads spec files (the `read`
//! callback it gives `seatdyn_app::Session::load`); the library crates stay free of I/O.

use numpy::ndarray::Array2;
use numpy::{Complex64, IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use seatdyn_core::ModelDescription;

mod analyses;
mod batch;
mod design;
mod document;
mod errors;
mod excite;
mod model;
mod ride;
mod simulate;
mod source;

use document::to_py;
use errors::{app_err, app_msg, err};
use model::param_index;
use source::Source;

/// A matrix the application layer gives as rows, as a 2-D numpy array.
fn rows<'py>(py: Python<'py>, m: &[Vec<f64>]) -> Bound<'py, PyArray2<f64>> {
    let ncols = m.first().map_or(0, Vec::len);
    Array2::from_shape_fn((m.len(), ncols), |(i, j)| m[i][j]).into_pyarray(py)
}

/// A model: its description, ready for any analysis at any parameters. Pickles as its
/// source (built-in name, or spec path with the recorded files) and parameter overrides.
#[pyclass(module = "seatdyn", frozen)]
struct Model {
    desc: ModelDescription,
    /// What `load` was given, with the files read (for pickling and composing a vehicle).
    source: Source,
    /// Parameter overrides of `with_params` (spec names, SI), in the order set.
    overrides: Vec<(String, f64)>,
    /// The spec's defaults with the overrides: the values every call starts from.
    values: Vec<f64>,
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

    /// Names of `f_c`'s columns: x0, z0, x0_dot, z0_dot (a model's named inputs, then
    /// `NAME_dot`), as `seatdyn matrices --json`'s `inputs`.
    #[getter]
    fn inputs(&self) -> Vec<String> {
        self.desc.input_columns()
    }

    /// `{"M", "C", "K", "f_c"}` as numpy arrays (SI), as `seatdyn matrices --json`.
    #[pyo3(signature = (**params))]
    fn matrices<'py>(
        &self,
        py: Python<'py>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let s = self.session(self.params(params)?);
        let m = py
            .detach(|| seatdyn_app::matrices::run(&s))
            .map_err(app_err)?;
        let d = PyDict::new(py);
        d.set_item("M", rows(py, &m.m.to_rows()))?;
        d.set_item("C", rows(py, &m.c.to_rows()))?;
        d.set_item("K", rows(py, &m.k.to_rows()))?;
        d.set_item("f_c", rows(py, &m.f_c.to_rows()))?;
        Ok(d)
    }

    /// `(A, B, C, D)` with the floor displacements (or the model's named inputs) as the only
    /// inputs, the floor's velocity absorbed into the state: `x = [q; v]`, `v = q̇ − G u`,
    /// `G = M⁻¹ f_c,rate`; outputs `q`, `D = 0` (`matrices --json`'s `state_space`, from
    /// `seatdyn_app::matrices::state_space`). Driving `z0` alone (as `control.ss` does)
    /// gives the frequency response.
    #[pyo3(signature = (**params))]
    fn state_space<'py>(
        &self,
        py: Python<'py>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let p = self.params(params)?;
        let ss = py.detach(|| seatdyn_app::matrices::state_space(&self.desc, &p));
        PyTuple::new(
            py,
            [
                rows(py, &ss.a.to_rows()),
                rows(py, &ss.b.to_rows()),
                rows(py, &ss.c.to_rows()),
                rows(py, &ss.d.to_rows()),
            ],
        )
    }

    /// Complex displacement response (frequencies × DOFs, m/m or rad/m) to unit motion of
    /// `input` (one of the model's inputs; x0 or z0 move every ground), as `seatdyn frf --json`.
    #[pyo3(signature = (freq_hz, input = "z0", **params))]
    fn frf<'py>(
        &self,
        py: Python<'py>,
        freq_hz: &Bound<'py, PyAny>,
        input: &str,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyArray2<Complex64>>> {
        let req = seatdyn_app::frf::Request {
            input: input.to_string(),
            freq_hz: analyses::grid(freq_hz)?,
        };
        let s = self.session(self.params(params)?);
        let r = py
            .detach(|| seatdyn_app::frf::run(&s, &req))
            .map_err(app_err)?;
        let out = Array2::from_shape_fn((r.freq_hz.len(), r.dof.len()), |(j, i)| {
            let (re, im) = r.response.0[i].1[j];
            Complex64::new(re, im)
        });
        Ok(out.into_pyarray(py))
    }

    /// Frequencies (Hz) of a grid, as the analyses take it.
    #[staticmethod]
    fn grid<'py>(
        py: Python<'py>,
        freq_hz: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        Ok(analyses::grid(freq_hz)?.into_pyarray(py))
    }

    /// Undamped modes and damped poles, as `seatdyn modes --json`.
    #[pyo3(signature = (**params))]
    fn modes<'py>(
        &self,
        py: Python<'py>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        analyses::modes(py, &self.session(self.params(params)?))
    }

    /// The thesis's tone sum of absorbed power, as `seatdyn power --excitation … --json`:
    /// `excitation` a tone amplitude, `displacement:M` or `acceleration:M_S2` (per axis
    /// `acceleration:AX,AZ`; default `displacement:0.005`); `input=` as the amplitude is
    /// deprecated.
    /// A random excitation (`white:S`, `road:CLASS:KMH`, a list of `NAME=white:S`) gives the
    /// mean power instead, as `seatdyn power --excitation RANDOM --json`.
    #[pyo3(signature = (excitation = None, freq_hz = None, weighted = false, dampers = "thesis", input = None, **params))]
    #[allow(clippy::too_many_arguments)]
    fn power<'py>(
        &self,
        py: Python<'py>,
        excitation: Option<&Bound<'py, PyAny>>,
        freq_hz: Option<&Bound<'py, PyAny>>,
        weighted: bool,
        dampers: &str,
        input: Option<&str>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let input = match excite::power(py, excitation, input)? {
            excite::PowerAsk::Tone(a) => a,
            excite::PowerAsk::Mean(random) => {
                let s = self.session(self.params(params)?);
                return excite::mean_power(py, &s, (weighted, dampers), random);
            }
        };
        let req = analyses::power_request(&self.desc, &input, freq_hz, weighted, dampers)?;
        analyses::power(py, &self.session(self.params(params)?), &req)
    }

    /// The seat minimising the weighted absorbed power over the spec's design variables,
    /// within its default sag and travel limits, as `seatdyn optimize --json`.
    /// `excitation` as `power`'s (`input=` as the amplitude is deprecated).
    #[pyo3(signature = (excitation = None, unconstrained = false, seed = 1, generations = 300, population = 0, input = None, **params))]
    #[allow(clippy::too_many_arguments)]
    fn optimize<'py>(
        &self,
        py: Python<'py>,
        excitation: Option<&str>,
        unconstrained: bool,
        seed: u64,
        generations: usize,
        population: usize,
        input: Option<&str>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let input = excite::tone(py, "optimize", excitation, input)?;
        let s = self.session(self.params(params)?);
        let req = seatdyn_app::optimize::Request {
            input: input.to_string(),
            unconstrained,
            search: seatdyn_app::optimize::Search {
                seed,
                restarts: 1,
                population,
                generations,
            },
            ..Default::default()
        };
        design::optimize(py, &s, &req)
    }

    /// Every design of a Latin-hypercube, Sobol or grid plan over the spec's design
    /// variables (or `vary`, `["NAME=LO:HI[:LEVELS]", …]`), and the best one within the sag
    /// and travel limits unless `unconstrained`, as `seatdyn sweep --json`.
    /// `excitation` as `power`'s (`input=` as the amplitude is deprecated).
    #[pyo3(signature = (samples = 10000, design = None, seed = 1, excitation = None, weighted = false, freq_hz = "1:20:1", vary = Vec::new(), unconstrained = false, limits = Vec::new(), threads = 0, input = None, **params))]
    #[allow(clippy::too_many_arguments)]
    fn design_sweep<'py>(
        &self,
        py: Python<'py>,
        samples: u64,
        design: Option<String>,
        seed: u64,
        excitation: Option<&str>,
        weighted: bool,
        freq_hz: &str,
        vary: Vec<String>,
        unconstrained: bool,
        limits: Vec<String>,
        threads: usize,
        input: Option<&str>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let input = excite::tone(py, "sweep", excitation, input)?;
        excite::limits(py, &limits)?;
        let s = self.session(self.params(params)?);
        let req = seatdyn_app::sweep::Request {
            input,
            weighted,
            freq: freq_hz.to_string(),
            vary,
            samples,
            design,
            seed,
            unconstrained,
            limits,
            threads,
            ..Default::default()
        };
        design::design_sweep(py, &s, &req)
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
        let req = seatdyn_app::tf::Request {
            input: input.to_string(),
            output: output.to_string(),
            coefficients: false,
        };
        analyses::tf(py, &self.session(self.params(params)?), &req)
    }

    /// The ride on an ISO 8608 road (`seatdyn ride --excitation road:CLASS:KMH
    /// --duration-s T --seed N --json`; default `road:C:60`); `vehicle=False` is
    /// `--no-vehicle`. Parameters apply to the seat model (not the vehicle's). `road=` and
    /// `speed_kmh=` (or a bare class first) are deprecated.
    #[pyo3(signature = (excitation = None, speed_kmh = None, vehicle = true, duration_s = 600.0, seed = 1, road = None, **params))]
    #[allow(clippy::too_many_arguments)]
    fn ride<'py>(
        &self,
        py: Python<'py>,
        excitation: Option<&str>,
        speed_kmh: Option<f64>,
        vehicle: bool,
        duration_s: f64,
        seed: u64,
        road: Option<&str>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (road, speed_kmh) = excite::road(py, excitation, road, speed_kmh)?;
        let req = ride::request(&road, speed_kmh, duration_s, seed)?;
        let on;
        let m = if vehicle {
            on = self.on_quarter_car(py)?;
            &on
        } else {
            self
        };
        let s = m.session(m.params(params)?);
        if vehicle {
            seatdyn_app::ride::check_on_vehicle(&s).map_err(app_err)?;
        }
        let r = py
            .detach(|| seatdyn_app::ride::run(&s, &req))
            .map_err(app_err)?;
        ride::dict(py, &r)
    }

    /// `seatdyn simulate`: the model with its nonlinear laws in time from its static
    /// equilibrium under gravity (`excitation` in the CLI's `--excitation` grammar:
    /// `sine:F_HZ:A_M_S2`, `road:CLASS:KMH`, `record:FILE`, `class:NAME`), as a dict of the
    /// CLI's `--json` keys.
    #[pyo3(signature = (excitation, duration_s = 10.0, seed = 1, large_motion = false, **params))]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        excitation: &str,
        duration_s: f64,
        seed: u64,
        large_motion: bool,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let req = simulate::request(excitation, duration_s, seed, large_motion)?;
        let mut ov = self.overrides.clone();
        ov.extend(self.overrides(params)?);
        let s = simulate::session(&self.source, &req, &ov)?;
        let r = py
            .detach(|| seatdyn_app::simulate::run(&s, &req))
            .map_err(app_err)?;
        simulate::dict(py, &r)
    }

    /// `total_w` of `power(...)` for every row of `X` (cases × `names`, SI; `names` may
    /// be left out when `X` is a DataFrame: its columns), as a numpy array: the same
    /// numbers as one `power(..., **row)` per row, the GIL released.
    #[pyo3(signature = (x, names = None, excitation = None, freq_hz = None, weighted = false, dampers = "thesis", input = None))]
    #[allow(clippy::too_many_arguments)]
    fn power_batch<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        names: Option<Vec<String>>,
        excitation: Option<&str>,
        freq_hz: Option<&Bound<'py, PyAny>>,
        weighted: bool,
        dampers: &str,
        input: Option<&str>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let input = excite::tone(py, "power_batch", excitation, input)?;
        let input = input.as_str();
        let rows = batch::Rows {
            x,
            names,
            row_offset: 0,
        };
        self.power_rows(py, rows, input, freq_hz, weighted, dampers)
    }

    /// `ride(...)`'s scalars for every row of `X` (cases × `names`): a dict of numpy
    /// arrays `a_w_m_s2.<channel>`, `vtv_m_s2`, `health_a_w_m_s2`, `absorbed_power_w`.
    #[pyo3(signature = (x, names = None, excitation = None, speed_kmh = None, vehicle = true, road = None))]
    #[allow(clippy::too_many_arguments)]
    fn ride_batch<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        names: Option<Vec<String>>,
        excitation: Option<&str>,
        speed_kmh: Option<f64>,
        vehicle: bool,
        road: Option<&str>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (road, speed_kmh) = excite::road(py, excitation, road, speed_kmh)?;
        let road = road.as_str();
        let rows = batch::Rows {
            x,
            names,
            row_offset: 0,
        };
        self.ride_rows(py, rows, road, speed_kmh, vehicle)
    }

    /// One analysis (`fn`: "power" or "ride", with that call's options as keywords) for
    /// every row of `X` (cases × `names`): a dict of numpy arrays, one per scalar of the
    /// result (`total_w` for power; `ride_batch`'s columns for ride). Errors number the
    /// rows from `row_offset` (a chunk's place in its table).
    #[pyo3(signature = (x, names = None, r#fn = "power", *, row_offset = 0, **options))]
    #[allow(clippy::too_many_arguments)]
    fn sweep<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
        names: Option<Vec<String>>,
        r#fn: &str,
        row_offset: usize,
        options: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let o = batch::Options::new(r#fn, options);
        let rows = batch::Rows {
            x,
            names,
            row_offset,
        };
        self.sweep_rows(py, rows, r#fn, &o)
    }

    /// The current parameter values (the spec's defaults with `with_params` overrides).
    #[getter(params)]
    fn current_params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (p, v) in self.desc.params.iter().zip(&self.values) {
            d.set_item(&p.name, *v)?;
        }
        Ok(d)
    }

    /// The same model with these parameter values as its own (every call starts from
    /// them, and they travel with it when pickled).
    #[pyo3(signature = (**params))]
    fn with_params(&self, params: Option<&Bound<'_, PyDict>>) -> PyResult<Model> {
        let mut ov = self.overrides.clone();
        ov.extend(self.overrides(params)?);
        Model::new(self.desc.clone(), self.source.clone(), ov)
    }

    /// Pickling: the source (built-in name, or spec path with every file the loader read)
    /// and the parameter overrides; a worker rebuilds the model from them.
    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyTuple>,))> {
        let restore = py.import("seatdyn")?.getattr("_restore")?;
        let (kind, files) = match &self.source {
            Source::Builtin(_) => ("builtin", Vec::new()),
            Source::Spec { files, .. } => ("spec", files.clone()),
        };
        let state = (
            1u32,
            kind,
            self.source.given(),
            files,
            self.overrides.clone(),
        );
        Ok((restore, (state.into_pyobject(py)?,)))
    }

    /// The inverse of `__reduce__`'s state (called by `seatdyn._restore`).
    #[staticmethod]
    #[allow(clippy::type_complexity)]
    fn _from_state(
        py: Python<'_>,
        state: (
            u32,
            String,
            String,
            Vec<(String, String)>,
            Vec<(String, f64)>,
        ),
    ) -> PyResult<Model> {
        let (version, kind, given, files, overrides) = state;
        if version != 1 {
            return Err(err(format!(
                "pickled model: unknown state version {version}"
            )));
        }
        let (desc, source) = py.detach(|| source::source_from_state(&kind, given, files))?;
        Model::new(desc, source, overrides)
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
fn load(py: Python<'_>, name_or_path: &str) -> PyResult<Model> {
    let (desc, source) = if seatdyn_app::specs::model_path(name_or_path).is_some() {
        let s = py
            .detach(|| {
                source::session(name_or_path, seatdyn_app::Vehicle::None, &source::read_disk)
            })
            .map_err(err)?;
        (s.desc, Source::Builtin(name_or_path.to_string()))
    } else {
        py.detach(|| source::load_spec(name_or_path)).map_err(err)?
    };
    Model::new(desc, source, Vec::new())
}

/// The built-in model names.
#[pyfunction]
fn models() -> Vec<&'static str> {
    seatdyn_models::names()
}

#[pymodule]
#[pyo3(name = "_native")]
fn seatdyn_module(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Model>()?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(models, m)?)?;
    Ok(())
}
