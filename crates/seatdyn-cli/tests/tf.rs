//! `seatdyn tf` against python-control (PyPI `control`, installed by `.ci/run`): the
//! transmission zeros of the same realization built independently in numpy from
//! `seatdyn matrices --json`, and the frequency response `H(iω)` of that state space. The
//! test fails (never skips) when python3 or control is missing.

use crate::common;
use common::{json, seatdyn};
use serde_json::Value;
use std::io::Write;
use std::process::{Command, Stdio};

/// Builds `x = [q; q̇ − M⁻¹ f_v u]`, `A = [[0, I], [−M⁻¹K, −M⁻¹C]]`,
/// `B = [[M⁻¹ f_v], [M⁻¹(f_k − C M⁻¹ f_v)]]`, `C = e_dof`, `D = 0` and prints the zeros
/// (python-control's `zeros()`) and `H(iω)` on the given frequencies.
const SCRIPT: &str = r#"
import json, sys
import numpy as np
import control
req = json.load(sys.stdin)
m = req["matrices"]
M, C, K, F = (np.array(m[k], dtype=float) for k in ("M", "C", "K", "f_c"))
n = len(m["dof"])
i = m["dof"].index(req["output"])
u = req["input"]
Mi = np.linalg.inv(M)
fk, fv = F[:, u], F[:, u + 2]
top = Mi @ fv
A = np.block([[np.zeros((n, n)), np.eye(n)], [-Mi @ K, -Mi @ C]])
B = np.concatenate([top, Mi @ (fk - C @ top)]).reshape(-1, 1)
Cm = np.zeros((1, 2 * n)); Cm[0, i] = 1.0
ss = control.ss(A, B, Cm, np.zeros((1, 1)))
z = ss.zeros()
h = [complex(np.squeeze(ss(2j * np.pi * f))) for f in req["freq_hz"]]
print(json.dumps({"zeros": [[x.real, x.imag] for x in z], "h": [[x.real, x.imag] for x in h],
                  "version": control.__version__}))
"#;

fn python_control(matrices: &Value, input: usize, output: &str, freq: &[f64]) -> Value {
    let mut child = Command::new("python3")
        .args(["-c", SCRIPT])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("python3 must be installed (.ci/run installs it with numpy and control)");
    let req = serde_json::json!({"matrices": matrices, "input": input, "output": output, "freq_hz": freq});
    child
        .stdin
        .take()
        .unwrap()
        .write_all(req.to_string().as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "python-control failed (pip install numpy control): {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn complex(v: &Value) -> (f64, f64) {
    (v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
}

fn roots(v: &Value) -> Vec<(f64, f64)> {
    v.as_array().unwrap().iter().map(complex).collect()
}

/// `k ∏(s − z) / ∏(s − p)` at `s = iω`.
fn eval(tf: &Value, w: f64) -> (f64, f64) {
    let mul = |a: (f64, f64), b: (f64, f64)| (a.0 * b.0 - a.1 * b.1, a.0 * b.1 + a.1 * b.0);
    let mut num = (tf["gain"].as_f64().unwrap(), 0.0);
    for (re, im) in roots(&tf["zeros"]) {
        num = mul(num, (-re, w - im));
    }
    let mut den = (1.0, 0.0);
    for (re, im) in roots(&tf["poles"]) {
        den = mul(den, (-re, w - im));
    }
    let d2 = den.0 * den.0 + den.1 * den.1;
    (
        (num.0 * den.0 + num.1 * den.1) / d2,
        (num.1 * den.0 - num.0 * den.1) / d2,
    )
}

fn check(model: &str, input: &str, output: &str) {
    let tf = json(&["tf", model, "--input", input, "--output", output, "--json"]);
    let m = json(&["matrices", model, "--json"]);
    let freq: Vec<f64> = (0..40).map(|j| 0.5 * 1.15f64.powi(j)).collect();
    let u = if input == "x0" { 0 } else { 1 };
    let pc = python_control(&m, u, output, &freq);
    let ours = roots(&tf["zeros"]);
    let theirs = roots(&pc["zeros"]);
    assert_eq!(
        ours.len(),
        theirs.len(),
        "{model} {input}->{output}: zero count"
    );
    assert_eq!(
        roots(&tf["poles"]).len(),
        2 * m["dof"].as_array().unwrap().len()
    );
    for z in &ours {
        let best = theirs
            .iter()
            .map(|t| ((t.0 - z.0).powi(2) + (t.1 - z.1).powi(2)).sqrt())
            .fold(f64::INFINITY, f64::min);
        let size = (z.0 * z.0 + z.1 * z.1).sqrt().max(1.0);
        assert!(
            best <= 1e-6 * size,
            "{model} {input}->{output}: zero {z:?} is {best:e} from python-control's nearest"
        );
    }
    for (f, h) in freq.iter().zip(pc["h"].as_array().unwrap()) {
        let (hr, hi) = complex(h);
        let (tr, ti) = eval(&tf, 2.0 * std::f64::consts::PI * f);
        let err = ((tr - hr).powi(2) + (ti - hi).powi(2)).sqrt() / (hr * hr + hi * hi).sqrt();
        assert!(err < 1e-6, "{model} {input}->{output} at {f} Hz: {err:e}");
    }
}

#[test]
fn zeros_and_response_agree_with_python_control() {
    check("case3-21", "z0", "z4");
    check("case1-21", "z0", "z1");
    check("case2-21", "x0", "x3");
    check("boileau-rakheja4-suspension", "z0", "z1");
}

#[test]
fn the_json_has_the_contract_keys_and_real_coefficients() {
    let tf = json(&[
        "tf", "case3-21", "--input", "z0", "--output", "z4", "--json",
    ]);
    for k in ["poles", "zeros", "gain"] {
        assert!(tf.get(k).is_some(), "no `{k}`");
    }
    assert!(tf.get("numerator").is_none());
    let c = json(&[
        "tf",
        "case3-21",
        "--input",
        "z0",
        "--output",
        "z4",
        "--json",
        "--coefficients",
    ]);
    let num = c["numerator"].as_array().unwrap();
    let den = c["denominator"].as_array().unwrap();
    assert_eq!(num.len(), roots(&c["zeros"]).len() + 1);
    assert_eq!(den.len(), roots(&c["poles"]).len() + 1);
    assert_eq!(den[0].as_f64(), Some(1.0));
    assert_eq!(num[0].as_f64(), c["gain"].as_f64());
}

#[test]
fn bad_input_and_output_are_named() {
    let (ok, _, err) = seatdyn(&["tf", "case3-21", "--input", "y0", "--output", "z4"]);
    assert!(!ok && err.contains("--input `y0`"), "{err}");
    let (ok, _, err) = seatdyn(&["tf", "case3-21", "--output", "z99"]);
    assert!(
        !ok && err.contains("--output") && err.contains("z99"),
        "{err}"
    );
    let (ok, _, err) = seatdyn(&["tf", "case3-21", "--output", "seat_pan.y"]);
    assert!(!ok && err.contains("seat_pan.x"), "{err}");
}
