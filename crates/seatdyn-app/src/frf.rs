//! `frf`: the complex displacement response of every DOF to unit motion of one input.

use crate::error::{Error, Result};
use crate::{Named, Session};
use seatdyn::frf::{FrequencyResponse, Input};
use serde::Serialize;

/// What `frf` is asked: the input by name and the frequencies (Hz, from
/// [`crate::grid::parse`] or [`crate::grid::from_values`]).
#[derive(Clone, Debug)]
pub struct Request {
    pub input: String,
    pub freq_hz: Vec<f64>,
}

/// The response, per DOF `[re, im]` per frequency (m/m; rad/m for rotations; per N for a
/// force input).
#[derive(Clone, Debug, Serialize)]
pub struct Response {
    pub model: String,
    pub input: String,
    pub freq_hz: Vec<f64>,
    pub dof: Vec<String>,
    pub response: Named<Vec<(f64, f64)>>,
    /// The input's unit (`m`, `rad`, `N`), for the per-unit label.
    #[serde(skip)]
    pub input_unit: &'static str,
}

/// `--input NAME`: one of the model's inputs (`x0`, `z0` for a model that declares none);
/// on a model with named inputs `x0`/`z0` mean every ground moving rigidly along x or z.
pub fn input(desc: &seatdyn_core::ModelDescription, s: &str) -> Result<Input> {
    Input::named(desc, s).map_err(|e| Error::option("--input", format!("--input {e}")))
}

pub fn run(s: &Session, req: &Request) -> Result<Response> {
    let u = input(&s.desc, &req.input)?;
    let f = &req.freq_hz;
    let r = FrequencyResponse::compute(&s.desc, &s.params, f, u);
    if let Some(j) = (0..f.len()).find(|&j| r.q.column(j).iter().any(|z| !z.is_finite())) {
        return Err(Error::Analysis(format!(
            "the response at {} Hz is not finite for these parameters; nothing was printed",
            f[j]
        )));
    }
    let response = s
        .desc
        .dofs
        .iter()
        .enumerate()
        .map(|(i, d)| {
            (
                d.name.clone(),
                r.dof(i).iter().map(|z| (z.re, z.im)).collect(),
            )
        })
        .collect();
    Ok(Response {
        model: s.desc.name.clone(),
        input: req.input.clone(),
        freq_hz: f.clone(),
        dof: s.desc.dofs.iter().map(|d| d.name.clone()).collect(),
        response,
        input_unit: s
            .desc
            .input_index(&req.input)
            .map_or("m", |j| s.desc.inputs[j].unit()),
    })
}
