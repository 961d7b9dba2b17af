//! `seatdyn tf`: poles, transmission zeros and gain of one floor input to one output,
//! `H(s) = k ∏(s − z) / ∏(s − p)` (SI: m/m, rad/m for rotations; s in rad/s).

use seatdyn::transfer::TransferFunction;
use seatdyn::C64;
use seatdyn_app::tf::Transfer;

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
    /// The transfer function as JSON (docs/json.md, `tf`): poles, zeros and gain.
    #[arg(long)]
    json: bool,
}

/// `seatdyn tf`: load the model, print the transfer function.
pub fn main(a: &Args) -> Result<(), String> {
    seatdyn_app::excitation::one_input("tf", &a.input)?;
    let l = crate::model::load(&a.model.model, &a.model.params)?;
    let req = seatdyn_app::tf::Request {
        input: a.input.clone(),
        output: a.output.clone(),
        coefficients: a.coefficients,
    };
    let t = seatdyn_app::tf::run(&l, &req)?;
    if a.json {
        crate::validate::print_json(&crate::csv_out::value(&t)?, false)
    } else {
        print!("{}", text(&t));
        Ok(())
    }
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

fn text(t: &Transfer) -> String {
    let tf = &t.tf;
    let mut s = format!(
        "{}: H(s) = {} / {} = k prod(s - z) / prod(s - p), s in rad/s\ngain k = {}\n",
        t.model,
        t.output,
        t.input,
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
    if let (Some(num), Some(den)) = (&t.numerator, &t.denominator) {
        let list = |c: &[f64]| c.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>();
        s.push_str(&format!(
            "\nnumerator (highest power first): {}\ndenominator (monic): {}\n",
            list(num).join(" "),
            list(den).join(" ")
        ));
    }
    s
}
