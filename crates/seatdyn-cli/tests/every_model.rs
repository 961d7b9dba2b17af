//! Every command on every shipped model, and on a seat and an occupant written only in YAML
//! in a temporary folder: roles and tags drive the analysis, so none of them may fail for a
//! model the spec language can state. Failures the spec can cure (no design variables, no
//! seat-pan site) must say what to add.

use crate::common;
use common::{json, seatdyn};
use serde_json::Value;
use std::path::PathBuf;

fn finite(v: &Value) -> f64 {
    let x = v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"));
    assert!(x.is_finite());
    x
}

/// `report --model`: writes exactly the files `--list-files --model` names, the optimum
/// table where the spec declares design variables, and a page naming the model.
fn model_report(model: &str, n_design: usize) {
    let (ok, list, err) = seatdyn(&["report", "--model", model, "--list-files"]);
    assert!(ok, "{model}: {err}");
    let want: std::collections::BTreeSet<String> = list.lines().map(String::from).collect();
    let out = std::env::temp_dir().join(format!(
        "seatdyn-model-report-{}-{}",
        std::process::id(),
        model.replace(['/', '.'], "_")
    ));
    let _ = std::fs::remove_dir_all(&out);
    let (ok, _, err) = seatdyn(&[
        "report",
        "--model",
        model,
        "--out",
        out.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(ok, "{model}: {err}");
    let mut got = std::collections::BTreeSet::new();
    for sub in ["", "figures", "tables"] {
        for e in std::fs::read_dir(out.join(sub)).unwrap().flatten() {
            if e.path().is_file() {
                let rel = if sub.is_empty() {
                    e.file_name().to_string_lossy().into_owned()
                } else {
                    format!("{sub}/{}", e.file_name().to_string_lossy())
                };
                got.insert(rel);
            }
        }
    }
    assert_eq!(got, want, "{model}");
    assert_eq!(
        want.contains("tables/model-optimum.csv"),
        n_design > 0,
        "{model}"
    );
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(
        html.contains("model-power") && html.contains("model-modes"),
        "{model}"
    );
    std::fs::remove_dir_all(&out).ok();
}

/// The analysis commands that need nothing but the model.
fn run_every_command(model: &str, n_design: usize) {
    model_report(model, n_design);
    let m = json(&["matrices", model, "--json"]);
    let n = m["dof"].as_array().unwrap().len();
    assert!(n > 0, "{model}");
    // The statics move the ground only by x0, z0, so the model with named inputs is
    // refused with that reason; every other model solves, the ones with ideal joints with
    // the joints held exactly (tests/joints_finite_motion.rs).
    if model.ends_with("half-car-seat.yaml") {
        let (ok, _, err) = seatdyn(&["statics", model, "--json"]);
        assert!(!ok && err.contains("named inputs"), "{model}: {err}");
    } else {
        let s = json(&["statics", model, "--json"]);
        assert_eq!(s["q_static"].as_object().unwrap().len(), n, "{model}");
    }
    let f = json(&["frf", model, "--input", "z0", "--freq", "1:20:1", "--json"]);
    assert!(f.is_object(), "{model}: {f}");
    let (ok, out, err) = seatdyn(&["modes", model]);
    assert!(ok && out.contains("Hz"), "{model}: {err}");
    let t = json(&["tf", model, "--output", "seat_pan.z", "--json"]);
    assert_eq!(t["poles"].as_array().unwrap().len(), 2 * n, "{model}: {t}");
    assert!(
        finite(&t["gain"]) != 0.0,
        "{model}: the seat pan moves with z0"
    );
    // Against the ISO 5982 curve: every model with a head site; the others say why.
    let (ok, out, err) = seatdyn(&["compare", model, "--target", "iso5982-stht", "--json"]);
    if ok {
        let c: Value = serde_json::from_str(&out).unwrap();
        assert!(finite(&c["targets"][0]["nrmse"]) > 0.0, "{model}: {c}");
    } else {
        assert!(err.contains("tags no head"), "{model}: {err}");
    }
    let p = json(&[
        "power",
        model,
        "--input",
        "acceleration:1",
        "--weighted",
        "--json",
    ]);
    assert!(
        finite(&p["total_w"]) > 0.0,
        "{model}: occupant absorbs power"
    );
    let r = json(&[
        "ride",
        model,
        "--road",
        "C",
        "--speed-kmh",
        "60",
        "--duration-s",
        "20",
        "--json",
    ]);
    assert!(finite(&r["a_w_m_s2"]["seat.z"]) > 0.0, "{model}: {r}");
    let (ok, out, err) = seatdyn(&[
        "optimize",
        model,
        "--input",
        "acceleration:1",
        "--json",
        "--quiet",
    ]);
    if n_design == 0 {
        assert!(!ok, "{model}: optimize without design variables must fail");
        assert!(
            err.contains("design:"),
            "{model}: the error names what to add: {err}"
        );
    } else {
        assert!(ok, "{model}: {err}");
        let o: Value = serde_json::from_str(&out).unwrap();
        let params = o["params"].as_object().unwrap();
        assert_eq!(params.len(), n_design, "{model}");
        // Honest: the optimum re-evaluates to its objective and beats the baseline.
        let mut args = vec![
            "power".to_string(),
            model.to_string(),
            "--input".into(),
            "acceleration:1".into(),
            "--weighted".into(),
            "--json".into(),
        ];
        for (k, v) in params {
            args.push("--param".into());
            args.push(format!("{k}={}", v.as_f64().unwrap()));
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let again = finite(&json(&args)["total_w"]);
        let obj = finite(&o["objective_w"]);
        assert!(
            (again - obj).abs() <= 1e-9 * obj,
            "{model}: optimum {obj} W re-evaluates to {again} W"
        );
        assert!(obj <= finite(&o["baseline_w"]) * (1.0 + 1e-12), "{model}");
    }
}

#[test]
fn every_command_on_every_built_in_model() {
    let list = json(&["models", "--json"]);
    let models = list.as_array().unwrap();
    assert!(models.len() >= 27, "6 thesis models and 21 literature ones");
    for m in models {
        let name = m["name"].as_str().unwrap();
        let n_design = m["design_variables"].as_array().unwrap().len();
        run_every_command(name, n_design);
    }
}

#[test]
fn the_issue_examples_work_and_are_honest() {
    let r = json(&[
        "ride",
        "boileau-rakheja4-suspension",
        "--road",
        "C",
        "--speed-kmh",
        "60",
        "--json",
    ]);
    assert!(finite(&r["a_w_m_s2"]["seat.z"]) > 0.0);
    // A vertical occupant on a seat: no backrest or feet channels are invented.
    assert!(r["a_w_m_s2"].get("backrest.x").is_none());
    run_every_command("boileau-rakheja4-suspension", 4);
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("seatdyn-every-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A seat and an occupant that no shipped file knows, written from docs/spec.md alone.
const SEAT: &str = "\
part: bench
role: seat
length_unit: m
parameters:
  m_pan: {value: 6, unit: kg}
  K_leg: {value: 30, unit: kN/m}
  C_leg: {value: 900, unit: N*s/m}
  K_fa: {value: 50, unit: kN/m}
  C_fa: {value: 2000, unit: N*s/m}
bodies:
  - {name: pan, mass: m_pan, cg: [0, 0.45]}
interfaces:
  pan_top: {body: pan}
elements:
  - contact:
      name: legs
      point: pan
      to: floor
      axes:
        - {name: v, axis: z, k: K_leg, c: C_leg}
        - {name: h, axis: x, k: K_fa, c: C_fa}
limits:
  legs.v: {static_mm: 60, travel_mm: 30}
design:
  K_leg: {min: 5000, max: 100000}
  C_leg: {min: 100, max: 5000}
";

const RIDER: &str = "\
part: rider
role: occupant
length_unit: m
parameters:
  m_hip: {value: 30, unit: kg}
  m_top: {value: 40, unit: kg}
  K_hip: {value: 60000, unit: N/m}
  C_hip: {value: 1500, unit: N*s/m}
  K_top: {value: 50000, unit: N/m}
  C_top: {value: 800, unit: N*s/m}
bodies:
  - {name: hip, mass: m_hip, dofs: [z], cg: [0, 0.55]}
  - {name: top, mass: m_top, dofs: [z], cg: [0, 0.9]}
elements:
  - contact:
      name: seat_contact
      point: hip
      to: pan_top
      axes:
        - {name: z, axis: z, k: K_hip, c: C_hip}
  - contact:
      name: spine
      point: top
      to: hip
      axes:
        - {name: z, axis: z, k: K_top, c: C_top}
sites:
  seat_pan: {support_of: seat_contact}
  head: {point: top}
";

#[test]
fn every_command_on_a_model_written_only_in_yaml() {
    let dir = temp_dir("yaml");
    std::fs::write(dir.join("bench.yaml"), SEAT).unwrap();
    std::fs::write(dir.join("rider.yaml"), RIDER).unwrap();
    std::fs::write(
        dir.join("bench-rider.yaml"),
        "model: bench-rider\nparts:\n  - file: bench.yaml\n  - file: rider.yaml\n",
    )
    .unwrap();
    let model = dir.join("bench-rider.yaml");
    run_every_command(model.to_str().unwrap(), 2);

    // The same occupant without its sites: ride says which tag to add.
    let bare = RIDER.split("sites:").next().unwrap();
    std::fs::write(dir.join("rider.yaml"), bare).unwrap();
    let (ok, _, err) = seatdyn(&["ride", model.to_str().unwrap(), "--json"]);
    assert!(!ok);
    assert!(err.contains("seat_pan"), "{err}");
    // ... and without a role, power says which role to declare.
    std::fs::write(dir.join("rider.yaml"), bare.replace("role: occupant\n", "")).unwrap();
    let (ok, _, err) = seatdyn(&["power", model.to_str().unwrap(), "--json"]);
    assert!(!ok);
    assert!(err.contains("role: occupant"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The spec-language examples in `model-spec/examples/` (not built in: run by path), with
/// the number of design variables each declares.
const EXAMPLES: &[(&str, usize)] = &[
    ("scissor-pinned.yaml", 2),
    ("scissor-bushed.yaml", 2),
    ("bench-two-occupants.yaml", 2),
    ("case3-21-shoes.yaml", 12),
    ("half-car-seat.yaml", 4),
    ("case2-21-on-quarter-car.yaml", 8),
    // Nonlinear laws (issue 22): every linear command runs on its tangent.
    ("suspension-endstops.yaml", 0),
];

#[test]
fn every_command_on_every_example() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../model-spec/examples");
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .flatten()
        .filter(|e| e.path().is_file())
        .filter_map(|e| e.file_name().to_str().map(String::from))
        .filter(|n| n.ends_with(".yaml"))
        .collect();
    files.sort();
    let mut listed: Vec<String> = EXAMPLES.iter().map(|e| e.0.to_string()).collect();
    listed.sort();
    assert_eq!(
        files, listed,
        "every example is run (and only those that exist)"
    );
    for (file, n_design) in EXAMPLES {
        run_every_command(&format!("model-spec/examples/{file}"), *n_design);
    }
}
