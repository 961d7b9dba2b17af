//! The shipped named-inputs example (a seat and occupant on a pitch-plane half car with
//! front and rear axle inputs) through every command, `--input NAME`, per-input spectra and
//! the wheelbase delay of `ride`.

use crate::common;
use common::{json, seatdyn};

const EXAMPLE: &str = "model-spec/examples/half-car-seat.yaml";

#[test]
fn matrices_name_the_inputs_and_their_rates() {
    let m = json(&["matrices", EXAMPLE, "--json"]);
    let names: Vec<&str> = m["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(names, ["z_front", "z_rear", "z_front_dot", "z_rear_dot"]);
    assert!(m["f_c"]
        .as_array()
        .unwrap()
        .iter()
        .all(|r| r.as_array().unwrap().len() == 4));
    // A built-in model keeps x0, z0.
    let b = json(&["matrices", "case3-21", "--json"]);
    assert_eq!(
        b["inputs"],
        serde_json::json!(["x0", "z0", "x0_dot", "z0_dot"])
    );
}

#[test]
fn frf_by_input_name_superposes_to_the_tied_floor() {
    let get = |input: &str| {
        json(&[
            "frf", EXAMPLE, "--input", input, "--freq", "1:5:2", "--json",
        ])
    };
    let (f, r, z) = (get("z_front"), get("z_rear"), get("z0"));
    // z0 on a model with named inputs: every ground moving together, the sum of the two.
    for dof in ["z_cab", "th_cab", "z_st", "z3"] {
        for j in 0..3 {
            let c = |v: &serde_json::Value, k: usize| v["response"][dof][j][k].as_f64().unwrap();
            for k in 0..2 {
                let sum = c(&f, k) + c(&r, k);
                assert!(
                    (sum - c(&z, k)).abs() < 1e-9 * (1.0 + c(&z, k).abs()),
                    "{dof}"
                );
            }
        }
    }
    let (ok, _, err) = seatdyn(&["frf", EXAMPLE, "--input", "z_middle"]);
    assert!(!ok);
    assert!(err.contains("z_front, z_rear"), "{err}");
}

#[test]
fn every_command_runs_on_the_example() {
    for args in [
        vec!["modes", EXAMPLE],
        vec!["bio", EXAMPLE, "--freq", "1:4:1"],
        vec!["power", EXAMPLE, "--input", "acceleration:1", "--weighted"],
        vec!["optimize", EXAMPLE, "--input", "acceleration:1"],
        vec![
            "ride",
            EXAMPLE,
            "--floor-accel",
            "examples/records/cab-floor.csv",
        ],
    ] {
        let (ok, out, err) = seatdyn(&args);
        assert!(ok && !out.is_empty(), "{args:?}: {err}");
    }
    let dir = std::env::temp_dir().join(format!("seatdyn-named-{}", std::process::id()));
    let d = dir.to_string_lossy().into_owned();
    let (ok, _, err) = seatdyn(&["report", "--model", EXAMPLE, "--out", &d]);
    assert!(ok, "{err}");
    assert!(dir.join("index.html").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn power_takes_one_spectrum_per_input_or_the_delayed_road() {
    let p = |spec: &str| json(&["power", EXAMPLE, "--spectrum", spec, "--weighted", "--json"]);
    let ind = p("z_front=white:0.1,z_rear=white:0.1");
    let (f, r) = (
        ind["per_source_w"]["z_front"].as_f64().unwrap(),
        ind["per_source_w"]["z_rear"].as_f64().unwrap(),
    );
    assert!((f + r - ind["total_w"].as_f64().unwrap()).abs() < 1e-12);
    // Both axles moved together by the same white acceleration: in phase, so more power
    // than the two independent inputs (whose powers add).
    let tied = p("white:0.1")["total_w"].as_f64().unwrap();
    assert!(tied > f + r, "{tied} vs {}", f + r);
    let road = p("road:C:70");
    assert!(road["per_source_w"]["road"].as_f64().unwrap() > 0.0);
    let (ok, _, err) = seatdyn(&["power", EXAMPLE, "--spectrum", "z_mid=white:0.1"]);
    assert!(!ok && err.contains("has no input `z_mid`"), "{err}");
}

#[test]
fn ride_delays_the_rear_axle_and_the_record_agrees_with_the_spectrum() {
    // The frequency-domain a_w comes from the cross-spectra of the delayed inputs; the
    // time-domain one from simulating the synthetic road under the front axle and the same
    // profile 2.8 m / v later under the rear: independent computations of the same thing.
    let r = json(&[
        "ride",
        EXAMPLE,
        "--road",
        "C",
        "--speed-kmh",
        "70",
        "--duration-s",
        "300",
        "--json",
    ]);
    for ch in ["seat.z", "seat.x", "feet.z"] {
        let f = r["a_w_m_s2"][ch].as_f64().unwrap();
        let t = r["a_w_time_domain_m_s2"][ch].as_f64().unwrap();
        assert!((f - t).abs() < 0.05 * f, "{ch}: {f} vs {t}");
    }
    // 2.8 m of wheelbase at 70 km/h.
    let tau = r["wheel_delays_s"]["z_rear"].as_f64().unwrap();
    assert!((tau - 2.8 / (70.0 / 3.6)).abs() < 1e-12, "{tau}");
    assert_eq!(r["wheel_delays_s"]["z_front"].as_f64(), Some(0.0));
    // The same vehicle composed below a built-in seat gives the same ride.
    let v = json(&[
        "ride",
        "case3-21",
        "--vehicle",
        "model-spec/examples/parts/half-car.yaml",
        "--road",
        "C",
        "--speed-kmh",
        "70",
        "--duration-s",
        "300",
        "--json",
    ]);
    assert_eq!(v["a_w_m_s2"], r["a_w_m_s2"]);
}
