//! The `Model`'s own steps behind its Python methods: parameter overrides checked as
//! `seatdyn --param` checks them, the application layer's session at a parameter vector,
//! and the model composed with the quarter car.

use crate::source::Source;
use crate::{app_err, err, Model};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seatdyn_core::ModelDescription;

/// The index of parameter `name` of `desc`, or the error `seatdyn --param` gives.
pub(crate) fn param_index(desc: &ModelDescription, name: &str) -> Result<usize, String> {
    desc.param_index(name)
        .ok_or_else(|| format!("model `{}` has no parameter `{name}`", desc.name))
}

/// Parameter values with overrides, each checked as `seatdyn --param` checks it (the
/// application layer's one check), and the model well posed at them.
fn with_overrides(
    desc: &ModelDescription,
    base: &[f64],
    ov: &[(String, f64)],
) -> PyResult<Vec<f64>> {
    let mut p = base.to_vec();
    for (name, x) in ov {
        seatdyn_app::session::set_param(desc, &mut p, name, *x, &x.to_string()).map_err(app_err)?;
    }
    seatdyn_app::session::well_posed(desc, &p).map_err(app_err)?;
    Ok(p)
}

impl Model {
    pub(crate) fn new(
        desc: ModelDescription,
        source: Source,
        overrides: Vec<(String, f64)>,
    ) -> PyResult<Self> {
        let values = with_overrides(&desc, &desc.defaults(), &overrides)?;
        Ok(Model {
            desc,
            source,
            overrides,
            values,
        })
    }

    /// Keyword overrides as (name, value) pairs, each checked as `seatdyn --param` checks it.
    pub(crate) fn overrides(&self, kw: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, f64)>> {
        let mut out = Vec::new();
        for (k, v) in kw.into_iter().flat_map(|kw| kw.iter()) {
            let name: String = k.extract()?;
            let x: f64 = v
                .extract()
                .map_err(|_| err(format!("parameter {name}: not a number")))?;
            out.push((name, x));
        }
        Ok(out)
    }

    /// The parameter vector: the model's values with keyword overrides (SI), checked as
    /// `seatdyn --param` checks them.
    pub(crate) fn params(&self, kw: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<f64>> {
        with_overrides(&self.desc, &self.values, &self.overrides(kw)?)
    }

    /// The application layer's view of this model at `p`.
    pub(crate) fn session(&self, p: Vec<f64>) -> seatdyn_app::Session {
        seatdyn_app::Session::of(self.desc.clone(), p)
    }
}

impl Model {
    /// This model composed with the built-in quarter car, with the same overrides (those
    /// the composed model has: the seat's).
    pub(crate) fn on_quarter_car(&self, py: Python<'_>) -> PyResult<Model> {
        let desc = py
            .detach(|| self.source.on_quarter_car())
            .map_err(err)?
            .desc;
        let ov = self.overrides.clone();
        Model::new(desc, self.source.clone(), ov)
    }
}
