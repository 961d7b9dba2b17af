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
        "gain": tf.gain,
    });
    if req.coefficients {
        out["numerator"] = json!(tf.numerator());
        out["denominator"] = json!(tf.denominator());
    }
    out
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
        "{}: H(s) = {} / {} = k prod(s - z) / prod(s - p), s in rad/s\ngain k = {:e}\n",
        l.desc.name, req.output, req.input, tf.gain
    );
    if tf.gain == 0.0 {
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
    if req.coefficients {
        let list = |c: &[f64]| c.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>();
        s.push_str(&format!(
            "\nnumerator (highest power first): {}\ndenominator (monic): {}\n",
            list(&tf.numerator()).join(" "),
            list(&tf.denominator()).join(" ")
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
    if req.json {
        let v = to_json(l, req, &tf);
        crate::validate::whole(&v)?;
        Ok(format!("{v}\n"))
    } else {
        Ok(text(l, req, &tf))
    }
}
