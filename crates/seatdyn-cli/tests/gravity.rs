//! `seatdyn statics`, `--gravity` on every command and `gravity: true` in a model file
//! (issue 14): closed forms for a mass on a spring, the thesis models' known softening, the
//! errors and warnings.

use crate::common;
use common::{json, seatdyn};
use serde_json::Value;
use std::path::PathBuf;

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("seatdyn-gravity-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A model file and its one part, written to a temporary folder; returns the model path.
fn spec(tag: &str, model_extra: &str, part: &str) -> String {
    let d = temp_dir(tag);
    std::fs::write(d.join("part.yaml"), part).unwrap();
    let m = d.join("model.yaml");
    std::fs::write(
        &m,
        format!("model: {tag}\n{model_extra}parts:\n  - file: part.yaml\n"),
    )
    .unwrap();
    m.to_string_lossy().into_owned()
}

const MASS_ON_SPRING: &str = "part: box\nlength_unit: m\nparameters:\n  m: {value: 50, unit: kg}\n  k: {value: 25000, unit: N/m}\n  kx: {value: 10000, unit: N/m}\nbodies:\n  - {name: box, mass: m, cg: [0, 0.5]}\nelements:\n  - contact:\n      name: c\n      point: box\n      to: ground\n      axes:\n        - {name: x, axis: x, k: kx}\n        - {name: z, axis: z, k: k, normal: true}\n";

#[test]
fn a_mass_on_a_spring_sags_by_m_g_over_k() {
    let m = spec("box", "", MASS_ON_SPRING);
    let s = json(&["statics", &m, "--json"]);
    let sag = 50.0 * 9.80665 / 25000.0;
    let z = s["q_static"]["box.z"].as_f64().unwrap();
    assert!((z + sag).abs() < 1e-12, "{z} vs −{sag}");
    let el = s["elements"].as_array().unwrap();
    let cz = el.iter().find(|e| e["name"] == "c.z").unwrap();
    assert!((cz["force"].as_f64().unwrap() + 50.0 * 9.80665).abs() < 1e-9);
    assert_eq!(cz["pulling"], Value::Bool(false));
    assert!(s["warnings"].as_array().unwrap().is_empty());
    // The same through `matrices --gravity`; a linear model has no geometric stiffness.
    let a = json(&["matrices", &m, "--gravity", "--json"]);
    assert_eq!(a["q_static"]["box.z"], s["q_static"]["box.z"]);
    assert_eq!(a["K"], json(&["matrices", &m, "--json"])["K"]);
    // `gravity: true` in the model file does what the flag does.
    let g = spec("box-g", "gravity: true\n", MASS_ON_SPRING);
    assert_eq!(json(&["matrices", &g, "--json"])["q_static"], a["q_static"]);
    assert!(json(&["matrices", &m, "--json"]).get("q_static").is_none());
}

/// Lowest undamped natural frequency (Hz) from `modes --json`.
fn lowest(args: &[&str]) -> f64 {
    let m = json(args);
    m["undamped_hz"][0].as_f64().unwrap()
}

#[test]
fn the_torso_pitch_mode_of_case_3_softens_under_its_weight() {
    // docs/decisions.md's estimate: the torso's weight over J3 is an inverted pendulum of
    // order −90 N m/rad against K_r3 = 328 N m/rad; the issue's independent estimate moves
    // Case 3's lowest mode from about 0.8 Hz to about 0.5 Hz.
    let f0 = lowest(&["modes", "case3-21", "--json"]);
    let f1 = lowest(&["modes", "case3-21", "--gravity", "--json"]);
    assert!(f0 > 0.8 && f1 < 0.6 && f1 > 0.4, "{f0} Hz → {f1} Hz");
    let (ok, _, err) = seatdyn(&["modes", "case3-21", "--gravity"]);
    assert!(ok);
    assert!(
        err.contains("`c1.v1` pulls"),
        "the pulling contact is named: {err}"
    );
}

#[test]
fn every_analysis_command_takes_gravity() {
    for args in [
        vec![
            "frf", "case2-21", "--input", "z0", "--freq", "1:5:1", "--json",
        ],
        vec![
            "power",
            "case2-21",
            "--input",
            "acceleration:1",
            "--weighted",
            "--json",
        ],
        vec!["bio", "case2-21", "--freq", "1:5:1", "--json"],
        vec![
            "ride",
            "case2-21",
            "--road",
            "C",
            "--duration-s",
            "5",
            "--json",
        ],
        vec!["matrices", "coermann1-suspension", "--json"],
    ] {
        let mut a = args.clone();
        a.push("--gravity");
        let with = json(&a);
        let without = json(&args);
        assert_ne!(with, without, "{a:?} changes the answer");
    }
    let (ok, _, err) = seatdyn(&[
        "optimize",
        "case2-21",
        "--input",
        "acceleration:1",
        "--gravity",
        "--generations",
        "5",
    ]);
    assert!(ok, "{err}");
    assert!(
        err.contains("linearised about the static equilibrium of the starting parameters"),
        "{err}"
    );
    // One model's report about its loaded equilibrium.
    let out = temp_dir("report").join("r");
    let out_s = out.to_string_lossy().into_owned();
    let (ok, _, err) = seatdyn(&[
        "report",
        "--model",
        "case2-21",
        "--gravity",
        "--out",
        &out_s,
        "--quiet",
    ]);
    assert!(ok && out.join("index.html").exists(), "{err}");
    std::fs::remove_dir_all(out.parent().unwrap()).ok();
}

#[test]
fn bad_gravity_input_gets_a_clear_error() {
    let m = spec("box-bad", "gravity: maybe\n", MASS_ON_SPRING);
    let (ok, _, err) = seatdyn(&["statics", &m]);
    assert!(!ok);
    assert!(
        err.contains("model.yaml:2:10") && err.contains("`maybe` is not `true` or `false`"),
        "{err}"
    );
    let (ok, _, err) = seatdyn(&["report", "--gravity", "--out", "/nonexistent/x"]);
    assert!(!ok && err.contains("thesis's unloaded convention"), "{err}");
    // An inverted pendulum whose spring is weaker than m g L buckles: an error, no panic.
    let part = "part: stick\nlength_unit: m\nparameters:\n  m: {value: 10, unit: kg}\n  I: {value: 0.4, unit: kg*m^2}\n  k: {value: 1e7, unit: N/m}\n  kr: {value: 30, unit: N*m/rad}\nbodies:\n  - {name: stick, mass: m, inertia: I, cg: [0, 0.5], points: {foot: [0, 0]}}\nelements:\n  - bushing: {name: P, at: stick.foot, to: ground, k: k, kr: kr}\n";
    let m = spec("stick", "", part);
    let (ok, _, err) = seatdyn(&["statics", &m]);
    assert!(
        !ok && err.contains("buckles") && err.contains("stick.theta"),
        "{err}"
    );
    let (ok, _, err) = seatdyn(&["modes", &m, "--gravity"]);
    assert!(!ok && err.contains("buckles"), "{err}");
}
