//! `seatdyn seat-test` end to end (issue 23): the contract's JSON, the record it writes,
//! limits with pass/fail and margin, and bad input refused with the reason; and `simulate
//! --excitation class:NAME`.

use crate::common;

use common::{json, seatdyn};
use std::path::PathBuf;

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("seatdyn-seat-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn the_contract_with_limits_and_the_input_record() {
    let dir = temp("contract");
    let limits = dir.join("limits.yaml");
    std::fs::write(
        &limits,
        "EM6: {seat_value: 0.34, damping_transmissibility: 1.5}\n",
    )
    .unwrap();
    let rec = dir.join("em6.csv");
    let v = json(&[
        "seat-test",
        "case3-21",
        "--class",
        "EM6",
        "--persons",
        "55,98",
        "--runs",
        "3",
        "--seed",
        "1",
        "--limits",
        limits.to_str().unwrap(),
        "--input-record",
        rec.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["class"], "EM6");
    assert_eq!(v["input"]["psd_within_tolerance"], true);
    let rms = v["input"]["rms_m_s2"].as_f64().unwrap();
    assert!((rms / 1.65 - 1.0).abs() < 0.05);
    let persons = v["persons"].as_array().unwrap();
    assert_eq!(persons.len(), 2);
    for (p, mass) in persons.iter().zip([55.0, 98.0]) {
        assert_eq!(p["mass_kg"].as_f64(), Some(mass));
        let seat = p["seat_value"].as_f64().unwrap();
        // A ratio: the suspended seat isolates (well below 1.0 = 100 %).
        assert!(seat > 0.05 && seat < 1.0, "{seat}");
        let runs: Vec<f64> = p["seat_value_runs"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| r.as_f64().unwrap())
            .collect();
        assert_eq!(runs.len(), 3);
        let mean = runs.iter().sum::<f64>() / 3.0;
        assert!(runs.iter().all(|r| (r / mean - 1.0).abs() <= 0.05));
        assert!((mean / seat - 1.0).abs() < 1e-12);
        // a*_wS = SEAT · a*_wP.
        let a_wp = v["input"]["a_w_target_m_s2"].as_f64().unwrap();
        assert!((p["a_w_seat_m_s2"].as_f64().unwrap() / (seat * a_wp) - 1.0).abs() < 1e-12);
        assert!(p["vdv_seat_m_s1_75"].as_f64().unwrap() > 0.0);
        assert!(p["spinal_dose"]["d_z_m_s2"].as_f64().unwrap() > 0.0);
        assert!(p["spinal_dose"]["r_factor"].as_f64().unwrap() > 0.0);
        // Pass against the user's 0.34, by the margin limit − value.
        assert_eq!(p["pass"].as_bool(), Some(seat <= 0.34));
        assert!((p["margin"].as_f64().unwrap() - (0.34 - seat)).abs() < 1e-12);
    }
    // The heavier person sits better isolated on a linear suspension.
    assert!(persons[1]["seat_value"].as_f64() < persons[0]["seat_value"].as_f64());
    let d = &v["damping_test"];
    let (f, t) = (
        d["resonance_hz"].as_f64().unwrap(),
        d["transmissibility"].as_f64().unwrap(),
    );
    // case3-21's suspension (8 kN/m) in series with its cushion (20 kN/m) under 75 kg plus
    // the cushion's 3 kg: √(5714 / 78) / 2π = 1.36 Hz undamped; damped, the peak is lower.
    assert!(f > 0.9 && f < 1.4 && t > 1.0, "{f} Hz, {t}");
    assert_eq!(d["pass"].as_bool(), Some(t <= 1.5));
    // The record: time_s,az_m_s2 of the first run, 64 s at 1024 Hz, its r.m.s. the input's.
    let text = std::fs::read_to_string(&rec).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("time_s,az_m_s2"));
    let a: Vec<f64> = lines
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(a.len(), 65_536);
    let r = (a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64).sqrt();
    assert!((r / rms - 1.0).abs() < 1e-9);
    // Without limits, pass is null.
    let v = json(&[
        "seat-test",
        "case3-21",
        "--class",
        "EM6",
        "--runs",
        "1",
        "--duration-s",
        "16",
        "--json",
    ]);
    assert!(v["persons"][0]["pass"].is_null() && v["damping_test"]["pass"].is_null());
}

#[test]
fn a_hard_seat_has_seat_100_percent_and_no_damping_test() {
    let v = json(&[
        "seat-test",
        "case1-21",
        "--class",
        "EM3",
        "--runs",
        "1",
        "--duration-s",
        "16",
        "--json",
    ]);
    for p in v["persons"].as_array().unwrap() {
        assert!((p["seat_value"].as_f64().unwrap() - 1.0).abs() < 1e-3);
    }
    assert!(v["damping_test"]["resonance_hz"].is_null());
    assert!(v["damping_test"]["reason"]
        .as_str()
        .unwrap()
        .contains("hard seat"));
}

#[test]
fn another_occupant_in_the_seat() {
    let v = json(&[
        "seat-test",
        "case3-21",
        "--class",
        "EM6",
        "--occupant",
        "coermann1",
        "--runs",
        "1",
        "--duration-s",
        "16",
        "--json",
    ]);
    let own = json(&[
        "seat-test",
        "coermann1-suspension",
        "--class",
        "EM6",
        "--runs",
        "1",
        "--duration-s",
        "16",
        "--json",
    ]);
    // case3-21's seat with Coermann's occupant is coermann1-suspension (the same seat parts).
    for (a, b) in v["persons"]
        .as_array()
        .unwrap()
        .iter()
        .zip(own["persons"].as_array().unwrap())
    {
        let (a, b) = (
            a["seat_value"].as_f64().unwrap(),
            b["seat_value"].as_f64().unwrap(),
        );
        assert!((a / b - 1.0).abs() < 1e-9, "{a} against {b}");
    }
}

fn refused(args: &[&str], needles: &[&str]) {
    let (ok, out, err) = seatdyn(args);
    assert!(!ok, "{args:?} should fail: {out}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: `{n}` not in: {err}");
    }
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn bad_input_is_refused_with_the_reason() {
    refused(
        &["seat-test", "case3-21", "--class", "EM66"],
        &["EM66", "did you mean `EM6`"],
    );
    refused(
        &[
            "seat-test",
            "case3-21",
            "--class",
            "EM6",
            "--persons",
            "20,98",
        ],
        &["--persons 20", "40-150 kg"],
    );
    refused(
        &[
            "seat-test",
            "case3-21",
            "--class",
            "EM6",
            "--persons",
            "55,heavy",
        ],
        &["--persons", "`heavy`"],
    );
    refused(
        &["seat-test", "case3-21", "--class", "EM6", "--runs", "0"],
        &["--runs 0"],
    );
    refused(
        &[
            "seat-test",
            "case3-21",
            "--class",
            "EM6",
            "--occupant",
            "cormann1",
        ],
        &["did you mean `coermann1`"],
    );
    refused(
        &[
            "seat-test",
            "case3-21",
            "--class",
            "EM6",
            "--duration-s",
            "1",
        ],
        &["duration"],
    );
    let dir = temp("bad");
    let bad = dir.join("limits.yaml");
    std::fs::write(&bad, "EM6:\n  seat_valu: 0.9\n").unwrap();
    let b = bad.to_str().unwrap();
    refused(
        &["seat-test", "case3-21", "--class", "EM6", "--limits", b],
        &[&format!("{b}:2:"), "did you mean `seat_value`"],
    );
    std::fs::write(&bad, "EM3: {seat_value: 0.9}\n").unwrap();
    refused(
        &["seat-test", "case3-21", "--class", "EM6", "--limits", b],
        &["no limits for class EM6", "EM3"],
    );
    std::fs::write(&bad, "EM6: {seat_value: -1}\n").unwrap();
    refused(
        &["seat-test", "case3-21", "--class", "EM6", "--limits", b],
        &[&format!("{b}:1:"), "positive"],
    );
    let classes = dir.join("classes.yaml");
    std::fs::write(&classes, "classes:\n  X1: {high_pass: {order: 4, hz: 1.5}, low_pass: {order: 4, hz: 2.5}, g0: 2.82, rms: 1.71}\n").unwrap();
    refused(
        &[
            "seat-test",
            "case3-21",
            "--class",
            "X1",
            "--classes",
            classes.to_str().unwrap(),
        ],
        &["classes.yaml:2:", "band_hz"],
    );
    // A seat pan on a body of no `role: seat` part: nothing to call the seat.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let occupant = root.join("model-spec/parts/occupants/coermann1.yaml");
    std::fs::write(
        dir.join("block.yaml"),
        "part: block\nlength_unit: mm\nparameters:\n  m_b: {value: 5, unit: kg}\n  k_b: {value: 20000, unit: N/m}\n\
bodies:\n  - {name: block, mass: m_b, dof_names: [x_b, z_b], cg: [0, 0]}\ninterfaces:\n  seat_pan: {body: block}\n\
elements:\n  - contact: {name: mount, point: block, to: ground, axes: [{name: v, axis: z, k: k_b}, {name: h, axis: x, k: k_b}]}\n",
    )
    .unwrap();
    let model = dir.join("no-seat.yaml");
    std::fs::write(
        &model,
        format!(
            "model: no-seat\nparts:\n  - file: block.yaml\n  - file: {}\n",
            occupant.display()
        ),
    )
    .unwrap();
    refused(
        &["seat-test", model.to_str().unwrap(), "--class", "EM6"],
        &["no part with `role: seat`"],
    );
}

#[test]
fn simulate_takes_a_seat_test_class_as_its_floor() {
    let v = json(&[
        "simulate",
        "case3-21",
        "--excitation",
        "class:EM6",
        "--duration-s",
        "16",
        "--seed",
        "3",
        "--json",
    ]);
    // The floor's W_k r.m.s. is the class's intended a*_wP (1.61 m/s² for EM6) to the
    // record's length.
    let floor = v["a_w_m_s2"]["floor.z"].as_f64().unwrap();
    assert!((floor / 1.6126 - 1.0).abs() < 0.02, "{floor}");
    refused(
        &["simulate", "case3-21", "--excitation", "class:EM66"],
        &["did you mean `EM6`"],
    );
}

#[test]
fn the_test_sheet_holds_every_part_of_the_test() {
    let dir = temp("sheet").join("sheet");
    let (ok, _, err) = seatdyn(&[
        "seat-test",
        "case3-21",
        "--class",
        "EM6",
        "--runs",
        "1",
        "--duration-s",
        "16",
        "--limits",
        "examples/seat-test/limits-example.yaml",
        "--report",
        dir.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for part in [
        "sheet-input",
        "sheet-seat",
        "sheet-damping",
        "sheet-spinal",
        "sheet-input-psd",
        "sheet-seat-psd",
        "sheet-damping-curve",
    ] {
        assert!(html.contains(&format!("id=\"{part}\"")), "{part} missing");
    }
    // Every CSV header names its unit; the verdict against the example limit is there.
    let seat = std::fs::read_to_string(dir.join("tables/sheet-seat.csv")).unwrap();
    assert!(
        seat.starts_with("person mass (kg),SEAT per run (%)"),
        "{seat}"
    );
    assert!(seat.contains("pass") || seat.contains("FAIL"));
    let psd = std::fs::read_to_string(dir.join("figures/sheet-input-psd.csv")).unwrap();
    assert!(psd.starts_with("series,freq_hz,psd_m2_s4_per_hz\n"));
    // Run again into the same folder: a previous sheet is replaced whole.
    let (ok, _, err) = seatdyn(&[
        "seat-test",
        "case1-21",
        "--class",
        "EM6",
        "--runs",
        "1",
        "--duration-s",
        "16",
        "--report",
        dir.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(
        !dir.join("figures/sheet-damping-curve.svg").exists(),
        "a hard seat has no damping curve"
    );
}

#[test]
fn a_seat_with_end_stops_and_friction_runs_the_same_procedure() {
    let v = json(&[
        "seat-test",
        "model-spec/examples/suspension-endstops.yaml",
        "--class",
        "EM6",
        "--persons",
        "98",
        "--duration-s",
        "16",
        "--json",
    ]);
    let p = &v["persons"][0];
    let runs: Vec<f64> = p["seat_value_runs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_f64().unwrap())
        .collect();
    let mean = runs.iter().sum::<f64>() / runs.len() as f64;
    // The runs agree within the rule, but not to rounding as a linear seat's do: where the
    // friction sticks depends on the record's phases.
    assert!(runs.iter().all(|r| (r / mean - 1.0).abs() <= 0.05));
    assert!(
        runs.iter().any(|r| (r / mean - 1.0).abs() > 1e-6),
        "{runs:?}"
    );
    let d = &v["damping_test"];
    assert!(d["transmissibility"].as_f64().unwrap() > 1.0);
    // The stroke is the suspension's declared ±50 mm travel: 40 % of 100 mm peak to peak.
    assert!((d["amplitude_m"].as_f64().unwrap() - 0.02).abs() < 1e-12);
}
