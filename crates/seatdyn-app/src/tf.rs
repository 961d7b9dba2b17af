//! `tf`: poles, transmission zeros and gain of one input to one output,
//! `H(s) = k ∏(s − z) / ∏(s − p)` (SI: m/m, rad/m for rotations; s in rad/s).

use crate::error::{analysis, Error, Result};
use crate::Session;
use seatdyn::transfer::TransferFunction;
use serde::Serialize;

#[derive(Clone, Debug)]
pub struct Request {
    /// One of the model's inputs by name; x0 / z0 move every ground rigidly.
    pub input: String,
    /// A DOF, a site's motion `SITE.x|z`, or a named point's `BODY.POINT.z`.
    pub output: String,
    /// Also the polynomial coefficients (refused when beyond double precision).
    pub coefficients: bool,
}

#[derive(Clone, Debug, Serialize)]
pub struct Transfer {
    pub model: String,
    pub input: String,
    pub output: String,
    pub poles: Vec<(f64, f64)>,
    pub zeros: Vec<(f64, f64)>,
    pub gain_sign: f64,
    /// Absent when beyond double precision (a long chain's); `gain_log10` still gives it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gain: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gain_log10: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub numerator: Option<Vec<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub denominator: Option<Vec<f64>>,
    /// The runtime's transfer function, for the text form.
    #[serde(skip)]
    pub tf: TransferFunction,
}

pub fn run(s: &Session, req: &Request) -> Result<Transfer> {
    let (desc, input) = seatdyn::transfer::input_view(&s.desc, &req.input)
        .map_err(|e| Error::option("--input", format!("--input {e}")))?;
    let out = seatdyn::transfer::output_row(&desc, &req.output)
        .map_err(|e| Error::option("--output", format!("--output: {e}")))?;
    let sys = seatdyn::system::LinearSystem::new(&desc, &s.params);
    let tf = seatdyn::transfer::transfer_function(&sys, input, &out).map_err(analysis)?;
    let coefficients = match (tf.numerator(), tf.denominator()) {
        (Some(n), Some(d)) => Some((n, d)),
        _ => None,
    };
    if req.coefficients && coefficients.is_none() {
        return Err(Error::option(
            "--coefficients",
            format!(
                "--coefficients: the polynomial coefficients of {} / {} are beyond double \
                 precision ({} poles); the poles, zeros and gain_log10 give H(s) without them",
                req.output,
                req.input,
                tf.poles.len()
            ),
        ));
    }
    let pairs = |v: &[seatdyn::C64]| v.iter().map(|z| (z.re, z.im)).collect();
    let (numerator, denominator) = match coefficients.filter(|_| req.coefficients) {
        Some((n, d)) => (Some(n), Some(d)),
        None => (None, None),
    };
    Ok(Transfer {
        model: s.desc.name.clone(),
        input: req.input.clone(),
        output: req.output.clone(),
        poles: pairs(&tf.poles),
        zeros: pairs(&tf.zeros),
        gain_sign: tf.gain.sign(),
        gain: tf.gain.representable().then(|| tf.gain.value()),
        gain_log10: tf.gain.log10(),
        numerator,
        denominator,
        tf,
    })
}
