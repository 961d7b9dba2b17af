//! Batch entry points: a table of designs (a numpy array, cases × parameter names) through
//! one analysis, the GIL released for the whole table. Each row's parameter vector is built
//! and checked exactly as a single call builds it from keywords, and goes through the same
//! runtime function, so every number equals the per-call one bit for bit.

use crate::{analyses, app_msg, err, excite, param_index, ride, Model};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seatdyn_core::ModelDescription;

/// A design table with its columns resolved to parameter indices.
pub struct Designs {
    /// Row-major values, `n` rows of `cols.len()`.
    x: Vec<f64>,
    n: usize,
    cols: Vec<(String, usize)>,
    /// The number errors give the first row (a chunk's place in a larger table).
    pub row_offset: usize,
}

impl Designs {
    /// `x` (anything numpy turns into a 2-D float array) with one column per name of
    /// `names`, each a parameter of `desc`.
    pub fn new(
        py: Python<'_>,
        desc: &ModelDescription,
        x: &Bound<'_, PyAny>,
        names: Option<Vec<String>>,
    ) -> PyResult<Designs> {
        let names = match names {
            Some(n) => n,
            None if x.hasattr("columns")? => x
                .getattr("columns")?
                .try_iter()?
                .map(|c| c.and_then(|c| c.str()).map(|c| c.to_string()))
                .collect::<PyResult<_>>()?,
            None => return Err(err("names: needed unless X is a DataFrame (its columns)")),
        };
        let np = py.import("numpy")?;
        let a = np
            .call_method1("ascontiguousarray", (x, "float64"))
            .map_err(|e| err(format!("X: not an array of numbers ({e})")))?;
        let a = a
            .cast_into::<PyArray2<f64>>()
            .map_err(|_| err("X: expected a 2-D array (cases × parameters)"))?;
        let (n, k) = (a.shape()[0], a.shape()[1]);
        if k != names.len() {
            return Err(err(format!(
                "X has {k} columns but names has {} entries: one name per column",
                names.len()
            )));
        }
        let mut cols = Vec::new();
        for name in names {
            if cols.iter().any(|(c, _)| *c == name) {
                return Err(err(format!("names: `{name}` appears twice")));
            }
            let i = param_index(desc, &name).map_err(|e| err(format!("names: {e}")))?;
            cols.push((name, i));
        }
        let x = a.readonly().as_slice()?.to_vec();
        Ok(Designs {
            x,
            n,
            cols,
            row_offset: 0,
        })
    }

    /// Row `r`'s parameter vector: `base` with the row's values, checked as keyword
    /// overrides are.
    fn row(&self, desc: &ModelDescription, base: &[f64], r: usize) -> Result<Vec<f64>, String> {
        let k = self.cols.len();
        let mut p = base.to_vec();
        for ((name, _), x) in self.cols.iter().zip(&self.x[r * k..(r + 1) * k]) {
            seatdyn_app::session::set_param(desc, &mut p, name, *x, &x.to_string())
                .map_err(app_msg)?;
        }
        seatdyn_app::session::well_posed(desc, &p).map_err(app_msg)?;
        Ok(p)
    }

    /// `f` of every row, in order, with the GIL released; the first bad row is the error.
    pub fn map<T: Send>(
        &self,
        py: Python<'_>,
        desc: &ModelDescription,
        base: &[f64],
        f: impl Fn(&[f64]) -> Result<T, String> + Send + Sync,
    ) -> PyResult<Vec<T>> {
        py.detach(|| {
            (0..self.n)
                .map(|r| {
                    self.row(desc, base, r)
                        .and_then(|p| f(&p))
                        .map_err(|e| format!("X row {}: {e}", self.row_offset + r))
                })
                .collect::<Result<Vec<T>, String>>()
        })
        .map_err(err)
    }
}

/// `total_w` of every design: `Model.power(...)["total_w"]` per row.
pub fn power_totals(
    py: Python<'_>,
    desc: &ModelDescription,
    base: &[f64],
    d: &Designs,
    req: &seatdyn_app::power::Request,
) -> PyResult<Vec<f64>> {
    d.map(py, desc, base, |p| {
        Ok(seatdyn_app::power::total(desc, p, req))
    })
}

/// The ride's scalars of every design, by column: `a_w_m_s2.<channel>` per ISO 2631-1
/// channel, `vtv_m_s2`, `health_a_w_m_s2`, `absorbed_power_w` (`Model.ride`'s numbers).
pub fn ride_columns<'py>(
    py: Python<'py>,
    desc: &ModelDescription,
    base: &[f64],
    d: &Designs,
    road: &seatdyn_app::ride::Request,
) -> PyResult<Bound<'py, PyDict>> {
    let rows = d.map(py, desc, base, |p| {
        ride::spectrum(&seatdyn_app::Session::of(desc.clone(), p.to_vec()), road)
    })?;
    let out = PyDict::new(py);
    type Row = (seatdyn::ride::RideSpectrum, f64, f64);
    let col = |f: &dyn Fn(&Row) -> f64| -> Vec<f64> { rows.iter().map(f).collect() };
    if let Some(first) = rows.first() {
        for (i, c) in first.0.channels.iter().enumerate() {
            let v = col(&|s| s.0.a_w[i]);
            out.set_item(format!("a_w_m_s2.{}", c.name), v.into_pyarray(py))?;
        }
    }
    out.set_item("vtv_m_s2", col(&|s| s.1).into_pyarray(py))?;
    out.set_item("health_a_w_m_s2", col(&|s| s.2).into_pyarray(py))?;
    out.set_item(
        "absorbed_power_w",
        col(&|s| s.0.absorbed_power_w).into_pyarray(py),
    )?;
    Ok(out)
}

/// A batch's design table as given: `X`, its column names and the number of its first row.
pub struct Rows<'a, 'py> {
    pub x: &'a Bound<'py, PyAny>,
    pub names: Option<Vec<String>>,
    pub row_offset: usize,
}

impl Model {
    fn designs(&self, py: Python<'_>, rows: Rows<'_, '_>) -> PyResult<Designs> {
        let mut d = Designs::new(py, &self.desc, rows.x, rows.names)?;
        d.row_offset = rows.row_offset;
        Ok(d)
    }

    pub fn power_rows<'py>(
        &self,
        py: Python<'py>,
        rows: Rows<'_, 'py>,
        input: &str,
        freq_hz: Option<&Bound<'py, PyAny>>,
        weighted: bool,
        dampers: &str,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let d = self.designs(py, rows)?;
        let req = analyses::power_request(&self.desc, input, freq_hz, weighted, dampers)?;
        let t = power_totals(py, &self.desc, &self.values, &d, &req)?;
        Ok(t.into_pyarray(py))
    }

    pub fn ride_rows<'py>(
        &self,
        py: Python<'py>,
        rows: Rows<'_, 'py>,
        road: &str,
        speed_kmh: f64,
        vehicle: bool,
    ) -> PyResult<Bound<'py, PyDict>> {
        let road = ride::request(road, speed_kmh, 1.0, 1)?;
        let on;
        let m = if vehicle {
            on = self.on_quarter_car(py)?;
            &on
        } else {
            self
        };
        let d = m.designs(py, rows)?;
        ride_columns(py, &m.desc, &m.values, &d, &road)
    }
    /// `Model.sweep`'s analysis `fn` ("power" or "ride", its options taken from `o`) of
    /// every row: a dict of numpy arrays, one per scalar of the result.
    pub fn sweep_rows<'py>(
        &self,
        py: Python<'py>,
        rows: Rows<'_, 'py>,
        r#fn: &str,
        o: &Options<'_, 'py>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let out = PyDict::new(py);
        match r#fn {
            "power" => {
                let excitation: Option<String> = o.take("excitation", None)?;
                let input: Option<String> = o.take("input", None)?;
                let input = excite::tone(py, "sweep", excitation.as_deref(), input.as_deref())?;
                let freq = o.take_any("freq_hz")?;
                let weighted = o.take("weighted", false)?;
                let dampers: String = o.take("dampers", "thesis".to_string())?;
                o.finish()?;
                let t = self.power_rows(py, rows, &input, freq.as_ref(), weighted, &dampers)?;
                out.set_item("total_w", t)?;
            }
            "ride" => {
                let excitation: Option<String> = o.take("excitation", None)?;
                let road: Option<String> = o.take("road", None)?;
                let speed: Option<f64> = o.take("speed_kmh", None)?;
                let (road, speed) =
                    excite::road(py, excitation.as_deref(), road.as_deref(), speed)?;
                let vehicle = o.take("vehicle", true)?;
                o.finish()?;
                return self.ride_rows(py, rows, &road, speed, vehicle);
            }
            other => return Err(err(format!("fn `{other}`: expected \"power\" or \"ride\""))),
        }
        Ok(out)
    }
}

/// `sweep`'s keyword options: each taken once, any other a `TypeError` naming it (as
/// Python says for an unexpected keyword argument).
pub struct Options<'a, 'py> {
    fn_name: &'a str,
    kw: Option<&'a Bound<'py, PyDict>>,
}

impl<'a, 'py> Options<'a, 'py> {
    pub fn new(fn_name: &'a str, kw: Option<&'a Bound<'py, PyDict>>) -> Self {
        Options { fn_name, kw }
    }

    /// Option `key` (removed from the keywords), or `default` when not given.
    pub fn take<T: for<'b> FromPyObject<'b, 'py>>(&self, key: &str, default: T) -> PyResult<T> {
        let Some(kw) = self.kw else {
            return Ok(default);
        };
        match kw.get_item(key)? {
            Some(v) => {
                kw.del_item(key)?;
                v.extract().map_err(|_| {
                    err(format!(
                        "{key}: wrong type for sweep(fn=\"{}\")",
                        self.fn_name
                    ))
                })
            }
            None => Ok(default),
        }
    }

    /// The raw option `key`, if given (removed from the keywords).
    pub fn take_any(&self, key: &str) -> PyResult<Option<Bound<'py, PyAny>>> {
        let Some(kw) = self.kw else {
            return Ok(None);
        };
        let v = kw.get_item(key)?;
        if v.is_some() {
            kw.del_item(key)?;
        }
        Ok(v)
    }

    /// An error for the first keyword not taken.
    pub fn finish(&self) -> PyResult<()> {
        if let Some((k, _)) = self.kw.and_then(|kw| kw.iter().next()) {
            return Err(PyTypeError::new_err(format!(
                "sweep(fn=\"{}\") got an unexpected keyword argument '{k}'",
                self.fn_name
            )));
        }
        Ok(())
    }
}
