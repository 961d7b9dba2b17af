//! `seatdyn tf`: poles, transmission zeros and gain of one floor input to one output,
//! `H(s) = k ∏(s − z) / ∏(s − p)` (SI: m/m, rad/m for rotations; s in rad/s).

use crate::model::Loaded;
use seatdyn::transfer::TransferFunction;
use seatdyn::C64;
use serde_json::{json, Value};

/// The options of `seatdyn tf`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: crate::ModelArgs,
    /// Input: one of the model's inputs by name, or x0 (fore-aft floor displacement) / z0
    /// (vertical), every ground moving rigidly.
    #[arg(long, default_value = "z0")]
    input: String,
    /// A DOF (`seatdyn matrices` lists them), a tagged site's motion SITE.x or SITE.z
    /// (seat_pan.z, head.x, ...) or a named point's (BODY.POINT.z).
    #[arg(long)]
    output: String,
    /// Also the numerator and denominator coefficients (highest power first).
    #[arg(long)]
    coefficients: bool,
    #[arg(long)]
    json: bool,
}

/// `seatdyn tf`: load the model, print the transfer function.
pub fn main(a: &Args) -> Result<(), String> {
    let l = crate::model::load(&a.model.model, &a.model.params)?;
    let req = Request {
        input: &a.input,
        output: &a.output,
        coefficients: a.coefficients,
        json: a.json,
    };
    print!("{}", run(&l, &req)?);
    Ok(())
}

/// What `seatdyn tf` was asked.
pub struct Request<'a> {
    pub input: &'a str,
    pub output: &'a str,
    pub coefficients: bool,
    pub json: bool,
}

fn pairs(v: &[C64]) -> Value {
    v.iter().map(|z| json!([z.re, z.im])).collect()
}

fn to_json(l: &Loaded, req: &Request, tf: &TransferFunction) -> Value {
    let mut out = json!({
        "model": l.desc.name,
        "input": req.input,
        "output": req.output,
        "poles": pairs(&tf.poles),
        "zeros": pairs(&tf.zeros),
        "gain_sign": tf.gain.sign(),
    });
    // A gain beyond double precision (a long chain's) is given by its logarithm alone.
    if tf.gain.representable() {
        out["gain"] = json!(tf.gain.value());
    }
    if let Some(l) = tf.gain.log10() {
        out["gain_log10"] = json!(l);
    }
    if let Some((num, den)) = coefficients(req, tf) {
        out["numerator"] = json!(num);
        out["denominator"] = json!(den);
    }
    out
}

/// The polynomial coefficients when asked for (checked representable by [`run`]).
fn coefficients(req: &Request, tf: &TransferFunction) -> Option<(Vec<f64>, Vec<f64>)> {
    if !req.coefficients {
        return None;
    }
    Some((tf.numerator()?, tf.denominator()?))
}

/// `k` as printed: `f64`'s own `e` notation, or from its logarithm beyond double precision.
fn gain_text(tf: &TransferFunction) -> String {
    if tf.gain.representable() {
        return format!("{:e}", tf.gain.value());
    }
    let (m, e) = tf.gain.decimal();
    let sign = if tf.gain.sign() < 0.0 { "-" } else { "" };
    format!(
        "{sign}{m:.15}e{e} (beyond double precision: log10|k| = {:.12})",
        tf.gain.log10().unwrap_or(0.0)
    )
}

/// A root as people read it: natural frequency and damping ratio of a pair, or a real root.
fn describe(z: C64) -> String {
    let wn = z.norm();
    if z.im == 0.0 {
        format!("{:>14.6e}{:>14}{:>12}{:>10}", z.re, "0", "real", "")
    } else {
        format!(
            "{:>14.6e}{:>14.6e}{:>12.4}{:>10.4}",
            z.re,
            z.im,
            wn / (2.0 * std::f64::consts::PI),
            -z.re / wn
        )
    }
}

fn text(l: &Loaded, req: &Request, tf: &TransferFunction) -> String {
    let mut s = format!(
        "{}: H(s) = {} / {} = k prod(s - z) / prod(s - p), s in rad/s\ngain k = {}\n",
        l.desc.name,
        req.output,
        req.input,
        gain_text(tf)
    );
    if tf.gain.sign() == 0.0 {
        s.push_str("the response is identically zero: no DOF it reads is coupled to this input\n");
    }
    let head = format!(
        "{:>4}{:>14}{:>14}{:>12}{:>10}\n",
        "#", "re [1/s]", "im [rad/s]", "f_n [Hz]", "zeta"
    );
    for (what, roots) in [("zeros", &tf.zeros), ("poles", &tf.poles)] {
        s.push_str(&format!("\n{what} ({}):\n{head}", roots.len()));
        for (k, z) in roots.iter().enumerate() {
            s.push_str(&format!("{:>4}{}\n", k + 1, describe(*z)));
        }
    }
    if let Some((num, den)) = coefficients(req, tf) {
        let list = |c: &[f64]| c.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>();
        s.push_str(&format!(
            "\nnumerator (highest power first): {}\ndenominator (monic): {}\n",
            list(&num).join(" "),
            list(&den).join(" ")
        ));
    }
    s
}

pub fn run(l: &Loaded, req: &Request) -> Result<String, String> {
    // A declared input by name; x0 / z0 move every ground rigidly (as `frf --input`).
    let (desc, input) =
        seatdyn::transfer::input_view(&l.desc, req.input).map_err(|e| format!("--input {e}"))?;
    let out =
        seatdyn::transfer::output_row(&desc, req.output).map_err(|e| format!("--output: {e}"))?;
    let sys = seatdyn::system::LinearSystem::new(&desc, &l.params);
    let tf = seatdyn::transfer::transfer_function(&sys, input, &out)?;
    if req.coefficients && (tf.numerator().is_none() || tf.denominator().is_none()) {
        return Err(format!(
            "--coefficients: the polynomial coefficients of {} / {} are beyond double \
             precision ({} poles); the poles, zeros and gain_log10 give H(s) without them",
            req.output,
            req.input,
            tf.poles.len()
        ));
    }
    if req.json {
        let v = to_json(l, req, &tf);
        crate::validate::whole(&v)?;
        Ok(format!("{v}\n"))
    } else {
        Ok(text(l, req, &tf))
    }
}
