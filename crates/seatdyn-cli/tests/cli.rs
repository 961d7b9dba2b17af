//! The `seatdyn` binary: JSON shapes, agreement between commands, clear errors.

use crate::common;
#[path = "cli/large_model.rs"]
mod large_model;
use common::{json, seatdyn};
use serde_json::Value;
use std::path::Path;

#[test]
fn matrices_json_has_the_documented_shape() {
    let v = json(&["matrices", "case3-21", "--json"]);
    let dof = v["dof"].as_array().unwrap();
    assert_eq!(dof.len(), 20);
    assert_eq!(
        v["inputs"],
        serde_json::json!(["x0", "z0", "x0_dot", "z0_dot"])
    );
    for m in ["M", "C", "K"] {
        assert_eq!(v[m].as_array().unwrap().len(), 20);
        assert_eq!(v[m][0].as_array().unwrap().len(), 20);
    }
    assert_eq!(v["f_c"][0].as_array().unwrap().len(), 4);
    // A spec path gives the same matrices as the built-in name.
    let w = json(&["matrices", "model-spec/models/case3-21.yaml", "--json"]);
    assert_eq!(v["K"], w["K"]);
    // A parameter override is applied in SI.
    let o = json(&["matrices", "case3-21", "--param", "K_sh1=1000", "--json"]);
    let k00 = |x: &Value| x["K"][0][0].as_f64().unwrap();
    assert!((k00(&v) - k00(&o) - 79000.0).abs() < 1e-6);
}

#[test]
fn frf_modes_power_json() {
    let v = json(&[
        "frf", "case2-21", "--input", "x0", "--freq", "1:3:1", "--json",
    ]);
    assert_eq!(v["freq_hz"], serde_json::json!([1.0, 2.0, 3.0]));
    assert_eq!(v["response"]["x1"].as_array().unwrap().len(), 3);
    assert_eq!(v["response"]["x1"][0].as_array().unwrap().len(), 2);
    let m = json(&["modes", "case1-0", "--json"]);
    assert_eq!(m["undamped_hz"].as_array().unwrap().len(), 14);
    assert!(m["damped"][0]["zeta"].as_f64().unwrap() > 0.0);
    let p = json(&[
        "power",
        "case3-21",
        "--input",
        "acceleration:1",
        "--weighted",
        "--json",
    ]);
    let per_freq: f64 = p["per_freq_w"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .sum();
    let per_damper: f64 = p["per_damper_w"]
        .as_object()
        .unwrap()
        .values()
        .map(|x| x.as_f64().unwrap())
        .sum();
    let total = p["total_w"].as_f64().unwrap();
    assert!((per_freq - total).abs() <= 1e-9 * total && (per_damper - total).abs() <= 1e-9 * total);
}

#[test]
fn optimize_objective_equals_power_for_the_reported_params() {
    let o = json(&[
        "optimize",
        "case2-21",
        "--input",
        "acceleration:1",
        "--quiet",
        "--json",
    ]);
    let mut args: Vec<String> = vec![
        "power".into(),
        "case2-21".into(),
        "--input".into(),
        "acceleration:1".into(),
        "--weighted".into(),
        "--json".into(),
    ];
    for (k, v) in o["params"].as_object().unwrap() {
        args.push("--param".into());
        args.push(format!("{k}={}", v.as_f64().unwrap()));
    }
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    let p = json(&a);
    assert_eq!(
        o["objective_w"].as_f64().unwrap(),
        p["total_w"].as_f64().unwrap()
    );
    assert!(o["objective_w"].as_f64().unwrap() < o["baseline_w"].as_f64().unwrap());
    assert_eq!(o["feasible"], Value::Bool(true));
    for key in [
        "evaluations",
        "wall_s",
        "static_deflection_m",
        "sensitivity_optimum",
    ] {
        assert!(!o[key].is_null(), "{key}");
    }
}

#[test]
fn ride_json_has_the_documented_keys() {
    let v = json(&[
        "ride",
        "case3-21",
        "--road",
        "C",
        "--speed-kmh",
        "60",
        "--duration-s",
        "20",
        "--json",
    ]);
    for key in [
        "a_w_m_s2",
        "vtv_m_s2",
        "vdv_m_s1_75",
        "mtvv_m_s2",
        "crest_factor",
        "comfort",
        "hgcz_hours",
        "absorbed_power_w",
    ] {
        assert!(!v[key].is_null(), "missing {key}");
    }
    assert!(v["hgcz_hours"]["lower"].is_number() || v["hgcz_hours"]["lower"].is_string());
}

#[test]
fn bad_input_is_a_clear_error_not_a_panic() {
    for (args, want) in [
        (vec!["matrices", "case9-99"], "neither a built-in model"),
        (
            vec!["matrices", "case3-21", "--param", "K_zz=1"],
            "has no parameter `K_zz`",
        ),
        (
            vec!["matrices", "case3-21", "--param", "K_sh1=-5"],
            "must be finite and not negative",
        ),
        (
            vec![
                "matrices", "case3-21", "--param", "K_sh1=0", "--param", "K_ch1=0", "--param",
                "K_ch2=0", "--param", "K_cv2=0",
            ],
            "singular system",
        ),
        (vec!["frf", "case3-21", "--freq", "5:1:1"], "--freq"),
        (
            vec!["power", "case3-21", "--input", "velocity:3"],
            "unknown kind `velocity`",
        ),
        (vec!["ride", "case3-21", "--road", "Z"], "road class"),
        (
            vec!["matrices", "tests/specs-invalid/unknown-body.yaml"],
            "tests/specs-invalid/parts/unknown-body.yaml:9:44",
        ),
    ] {
        let (ok, _, err) = seatdyn(&args);
        assert!(!ok, "{args:?} succeeded");
        assert!(err.contains(want), "{args:?}: `{err}` lacks `{want}`");
        assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    }
}

/// A mistyped name gets the nearest right one (issue 26 item 5): models, subcommands,
/// flags, parameters, DOFs and inputs; a name far from every candidate gets no guess.
#[test]
fn mistyped_names_get_a_did_you_mean() {
    for (args, want) in [
        (vec!["modes", "case3-12"], "did you mean `case3-21`?"),
        (vec!["mdoes", "case3-21"], "'modes'"),
        (vec!["frf", "case3-21", "--frq", "1:2:1"], "'--freq'"),
        (
            vec!["matrices", "case3-21", "--param", "K_vs1=1"],
            "did you mean `K_sv1`?",
        ),
        (
            vec!["frf", "case3-21", "--input", "zo", "--freq", "1:2:1"],
            "did you mean `z0`?",
        ),
        (
            vec![
                "frf", "case3-21", "--freq", "1:2:1", "--csv", "--dofs", "z_sr",
            ],
            "did you mean `z_st`?",
        ),
    ] {
        let (ok, _, err) = seatdyn(&args);
        assert!(!ok, "{args:?} succeeded");
        assert!(err.contains(want), "{args:?}: `{err}` lacks `{want}`");
    }
    let (_, _, err) = seatdyn(&["modes", "quarter-car-xyz"]);
    assert!(!err.contains("did you mean"), "{err}");
}

#[test]
fn every_spec_file_is_embedded() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let src = std::fs::read_to_string(root.join("crates/seatdyn-app/src/specs.rs")).unwrap();
    for dir in ["parts", "models", "vehicles"] {
        for e in std::fs::read_dir(root.join("model-spec").join(dir))
            .unwrap()
            .flatten()
        {
            let name = format!("model-spec/{dir}/{}", e.file_name().to_string_lossy());
            if name.ends_with(".yaml") {
                assert!(
                    src.contains(&format!("include_str!(\"../../../{name}\")")),
                    "{name} is not embedded in specs.rs"
                );
            }
        }
    }
}

#[test]
fn report_lists_its_files_one_per_line() {
    let (ok, out, err) = seatdyn(&["report", "--list-files"]);
    assert!(ok, "{err}");
    let files: Vec<&str> = out.lines().collect();
    assert!(files.contains(&"index.html"));
    assert!(files.contains(&"figures/fig-3-01.svg"));
    assert!(files.contains(&"tables/table-4-1.csv"));
    assert_eq!(
        files.iter().any(|f| f.ends_with(".png")),
        cfg!(feature = "png"),
        "PNGs are listed exactly when the png feature is on"
    );
    assert!(files.iter().all(|f| !f.is_empty() && !f.starts_with('/')));
}

#[test]
fn matrices_of_a_jointed_model_give_the_coordinate_map() {
    let m = json(&[
        "matrices",
        "model-spec/examples/scissor-pinned.yaml",
        "--json",
    ]);
    let dof: Vec<&str> = m["dof"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d.as_str().unwrap())
        .collect();
    let coords: Vec<&str> = m["coordinates"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d.as_str().unwrap())
        .collect();
    let t: Vec<Vec<f64>> = m["T"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect();
    // Five bodies' x, z, θ; the joints leave 7 DOFs (docs/spec.md §2.10).
    assert_eq!((coords.len(), dof.len(), t.len()), (15, 7, 15));
    // A DOF is one of the coordinates: its row of T is the unit vector.
    for (j, d) in dof.iter().enumerate() {
        let i = coords.iter().position(|c| c == d).unwrap();
        for (k, x) in t[i].iter().enumerate() {
            assert_eq!(*x, if k == j { 1.0 } else { 0.0 }, "{d}");
        }
    }
    // The two scissor arms cross at their centres: those move together in x and z.
    let row = |n: &str| &t[coords.iter().position(|c| *c == n).unwrap()];
    for ax in ["x", "z"] {
        let (a, b) = (row(&format!("{ax}_a")), row(&format!("{ax}_b")));
        assert!(a.iter().zip(b).all(|(p, q)| (p - q).abs() < 1e-12), "{ax}");
    }
    // A model without joints has no map.
    assert!(json(&["matrices", "case1-21", "--json"]).get("T").is_none());
}

/// Issue 26 item 5: every long command takes `--quiet` (progress on stderr only when it is a
/// terminal, and never with `--quiet`), and its `--json` on stdout is the same with it.
#[test]
fn every_long_command_takes_quiet() {
    for cmd in ["report", "optimize", "sweep", "ride", "fit"] {
        let (ok, out, err) = seatdyn(&[cmd, "--help"]);
        assert!(ok, "{cmd}: {err}");
        assert!(out.contains("--quiet"), "`seatdyn {cmd}` has no --quiet");
    }
    let ride = ["ride", "case2-21", "--duration-s", "2", "--json"];
    let (ok, loud, _) = seatdyn(&ride);
    assert!(ok);
    let (ok, quiet, err) = seatdyn(&[&ride[..], &["--quiet"]].concat());
    assert!(ok, "{err}");
    assert_eq!(loud, quiet);
    // Not a terminal here: nothing on stderr either way.
    assert!(err.is_empty(), "{err}");
}
