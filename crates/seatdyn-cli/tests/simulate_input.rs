//! What `simulate` is driven by, against what it must be (hostile-input round, session 8).
//!
//! `simulate --excitation sine:F:A` starts the floor from rest (a smooth two-period ramp):
//! on a linear seat SEAT is then the seat-to-floor transmissibility |H(F)| of the same
//! model's transfer function, at every frequency. The bare sine's floor started at a
//! velocity of −A/ω, a step that gave SEAT 3834 % at 0.1 Hz on case3-21.

use crate::common::{json, seatdyn};
use serde_json::Value;
use std::f64::consts::PI;

/// |H(j 2π f)| from `tf --json`'s poles, zeros and gain.
fn magnitude(tf: &Value, f: f64) -> f64 {
    let pair = |v: &Value| (v[0].as_f64().unwrap(), v[1].as_f64().unwrap());
    let s = (0.0, 2.0 * PI * f);
    let dist = |(re, im): (f64, f64)| (s.0 - re).hypot(s.1 - im);
    let zeros: f64 = tf["zeros"]
        .as_array()
        .unwrap()
        .iter()
        .map(|z| dist(pair(z)))
        .product();
    let poles: f64 = tf["poles"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| dist(pair(p)))
        .product();
    tf["gain"].as_f64().unwrap().abs() * zeros / poles
}

#[test]
fn a_sine_on_a_linear_seat_gives_seat_equal_to_its_transmissibility() {
    let tf = json(&[
        "tf",
        "case3-21",
        "--input",
        "z0",
        "--output",
        "seat_pan.z",
        "--json",
    ]);
    for f in [0.1, 0.5, 2.0, 8.0] {
        let s = json(&[
            "simulate",
            "case3-21",
            "--excitation",
            &format!("sine:{f}:1"),
            "--duration-s",
            "20",
            "--quiet",
            "--json",
        ]);
        let seat = s["seat_value_percent"]["seat.z"].as_f64().unwrap() / 100.0;
        let h = magnitude(&tf, f);
        // The 1 kHz integration and the floor's second differences: 0.4 % measured.
        assert!(
            (seat / h - 1.0).abs() < 0.01,
            "{f} Hz: SEAT {:.2} % against |H| {:.2} %",
            100.0 * seat,
            100.0 * h
        );
    }
}

/// A record's lateral column is refused, as `ride` refuses it: the model is planar, and the
/// column was dropped without a word (a record of lateral motion alone ran as a still floor).
#[test]
fn a_record_with_lateral_motion_is_refused_not_dropped() {
    let dir = std::env::temp_dir().join(format!("seatdyn-sim-input-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let rows: String = (0..200)
        .map(|k| {
            let t = k as f64 / 1000.0;
            let a = (2.0 * PI * 5.0 * t).sin();
            format!("{t},{a},{a}\n")
        })
        .collect();
    for (name, head) in [
        ("ay", "time_s,ay_m_s2,ax_m_s2"),
        ("ayz", "time_s,ay_m_s2,az_m_s2"),
    ] {
        let path = dir.join(format!("{name}.csv"));
        std::fs::write(&path, format!("{head}\n{rows}")).unwrap();
        let exc = format!("record:{}", path.display());
        let (ok, _, err) = seatdyn(&["simulate", "case3-21", "--excitation", &exc, "--json"]);
        assert!(
            !ok && err.contains("the model is planar (x, z)"),
            "{head}: {err}"
        );
    }
    // A record too slow for the weightings says its rate and the rate needed.
    let slow: String = (0..500)
        .map(|k| format!("{},{}\n", k as f64 / 100.0, (k as f64 / 10.0).sin()))
        .collect();
    let path = dir.join("slow.csv");
    std::fs::write(&path, format!("time_s,az_m_s2\n{slow}")).unwrap();
    let exc = format!("record:{}", path.display());
    let (ok, _, err) = seatdyn(&["simulate", "case3-21", "--excitation", &exc]);
    assert!(
        !ok && err.contains("sampled at 100 Hz") && err.contains("more than 200 Hz"),
        "{err}"
    );
    // A still floor (a constant is removed as the axis's mean) is refused by both commands,
    // not evaluated into crest factors of rounding noise or a message about NaN metrics.
    let still: String = (0..2000)
        .map(|k| format!("{},0.5\n", k as f64 / 1000.0))
        .collect();
    let path = dir.join("still.csv");
    std::fs::write(&path, format!("time_s,az_m_s2\n{still}")).unwrap();
    let exc = format!("record:{}", path.display());
    for cmd in ["simulate", "ride"] {
        let (ok, _, err) = seatdyn(&[cmd, "case3-21", "--excitation", &exc]);
        assert!(
            !ok && err.contains("the floor does not move"),
            "{cmd}: {err}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Options the run would ignore are refused with the reason, and an output never goes over
/// the record it reads or over another output (the record was destroyed).
#[test]
fn ignored_options_and_overwrites_are_refused() {
    let dir = std::env::temp_dir().join(format!("seatdyn-sim-over-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let rec = dir.join("rec.csv");
    let shipped = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/records/cab-floor.csv");
    std::fs::copy(shipped, &rec).unwrap();
    let before = std::fs::read(&rec).unwrap();
    let r = rec.display().to_string();
    let exc = format!("record:{r}");
    let other = dir.join("eq.json").display().to_string();
    let ex = "model-spec/examples/suspension-endstops.yaml";
    for (args, want) in [
        (
            vec![
                "simulate",
                "case3-21",
                "--excitation",
                &exc,
                "--history",
                &r,
            ],
            "is the record this run reads",
        ),
        (
            vec!["ride", "case3-21", "--excitation", &exc, "--history", &r],
            "is the record this run reads",
        ),
        (
            vec![
                "simulate",
                ex,
                "--excitation",
                "sine:2:1",
                "--history",
                &other,
                "--equations",
                &other,
            ],
            "writes the same file",
        ),
        (
            vec![
                "simulate",
                "case3-21",
                "--excitation",
                "sine:2:1",
                "--gravity",
            ],
            "simulate always runs under gravity",
        ),
        (
            vec![
                "ride",
                "case3-21",
                "--excitation",
                &exc,
                "--duration-s",
                "5",
            ],
            "--duration-s: the excitation is a record",
        ),
        (
            vec!["ride", "case3-21", "--excitation", &exc, "--seed", "7"],
            "--seed: the excitation is a record",
        ),
        (
            vec!["ride", "case3-21", "--no-vehicle", "--vehicle", "v.yaml"],
            "cannot be used with",
        ),
    ] {
        let (ok, _, err) = seatdyn(&args);
        assert!(!ok && err.contains(want), "{args:?}: {err}");
    }
    assert_eq!(
        std::fs::read(&rec).unwrap(),
        before,
        "the record is as it was"
    );
    assert!(!std::path::Path::new(&other).exists());
    let _ = std::fs::remove_dir_all(&dir);
}
