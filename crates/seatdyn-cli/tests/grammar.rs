//! One excitation grammar (issue 26 item 1): `--input NAME,…` says what moves,
//! `--excitation KIND:ARGS` how, in SI, in every command that drives a model. A command
//! refuses a kind it cannot use and names the ones it takes; a mistyped kind gets the
//! nearest; limits are metres; every old spelling gives the same numbers as the new one,
//! with one deprecation line on stderr and nothing but JSON on stdout.

use crate::common;
use common::{json, seatdyn};
use serde_json::Value;
use std::path::{Path, PathBuf};

const HALF_CAR: &str = "model-spec/examples/half-car-seat.yaml";
const RECORD: &str = "examples/records/cab-floor.csv";

/// A scratch folder for the files the tests write (under the target dir, per test).
fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("grammar-{name}"));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the binary, expecting success: (stdout as JSON, stderr).
fn run(args: &[&str]) -> (Value, String) {
    let (ok, out, err) = seatdyn(args);
    assert!(ok, "seatdyn {args:?} failed: {err}");
    let v =
        serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}): {out}"));
    (v, err)
}

/// Every number of `v` by its JSON path (strings, such as labels, left out).
fn numbers(v: &Value, path: String, out: &mut Vec<(String, f64)>) {
    match v {
        Value::Number(n) => out.push((path, n.as_f64().unwrap())),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| numbers(x, format!("{path}[{i}]"), out)),
        // The run's own wall time (and rate) is not a result.
        Value::Object(m) => m
            .iter()
            .filter(|(k, _)| !["wall_s", "designs_per_s"].contains(&k.as_str()))
            .for_each(|(k, x)| numbers(x, format!("{path}.{k}"), out)),
        _ => {}
    }
}

/// The old spelling gives exactly the new one's numbers, one note naming the new
/// spelling on stderr, and the new one no note.
fn same_numbers(old: &[&str], new: &[&str], says: &str) {
    let (a, old_err) = run(old);
    let (b, new_err) = run(new);
    let (mut x, mut y) = (Vec::new(), Vec::new());
    numbers(&a, String::new(), &mut x);
    numbers(&b, String::new(), &mut y);
    assert!(!x.is_empty());
    assert_eq!(x, y, "{old:?} vs {new:?}");
    let notes: Vec<&str> = old_err
        .lines()
        .filter(|l| l.contains("deprecated"))
        .collect();
    assert!(
        !notes.is_empty(),
        "{old:?}: no deprecation note in `{old_err}`"
    );
    assert!(
        notes.iter().all(|n| n.starts_with("warning: `")),
        "{notes:?}"
    );
    assert!(
        old_err.contains(says),
        "{old:?}: `{old_err}` lacks `{says}`"
    );
    assert!(!new_err.contains("deprecated"), "{new:?}: {new_err}");
}

fn fails(args: &[&str], wants: &[&str]) {
    let (ok, _, err) = seatdyn(args);
    assert!(!ok, "{args:?} succeeded");
    for w in wants {
        assert!(err.contains(w), "{args:?}: `{err}` lacks `{w}`");
    }
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

#[test]
fn a_command_refuses_a_kind_it_cannot_use_naming_what_it_takes() {
    fails(
        &["power", "case3-21", "--excitation", "sine:2:1.5"],
        &[
            "`power` cannot use a sine excitation",
            "white:S_M2_S4_PER_HZ",
            "road:CLASS:KMH",
        ],
    );
    fails(
        &["ride", "case3-21", "--excitation", "white:0.1"],
        &[
            "`ride` cannot use a white excitation",
            "it accepts road:CLASS:KMH, record:FILE.csv",
        ],
    );
    fails(
        &["optimize", "case3-21", "--excitation", "road:C:60"],
        &[
            "`optimize` cannot use a road excitation",
            "displacement:M, acceleration:M_S2",
        ],
    );
    for cmd in ["frf", "tf"] {
        let mut a = vec![cmd, "case3-21", "--input", "acceleration:1"];
        if cmd == "tf" {
            a.extend(["--output", "z4"]);
        }
        fails(
            &a,
            &[
                &format!("`{cmd}` is the response to a unit input"),
                "takes no excitation",
            ],
        );
    }
    fails(
        &["frf", "case3-21", "--input", "x0,z0"],
        &["`frf` takes one input"],
    );
    fails(
        &["seat-test", "case3-21", "--excitation", "record:x.csv"],
        &["`seat-test` cannot use a record excitation", "class:NAME"],
    );
}

#[test]
fn a_mistyped_kind_gets_the_nearest_and_bad_arguments_name_the_option() {
    fails(
        &["power", "case3-21", "--excitation", "acceleraton:1"],
        &[
            "--excitation",
            "unknown kind `acceleraton`",
            "did you mean `acceleration`?",
        ],
    );
    fails(
        &["ride", "case3-21", "--excitation", "raod:C:60"],
        &["did you mean `road`?"],
    );
    fails(
        &["ride", "case3-21", "--excitation", "road:C:900"],
        &["--excitation `road:C:900`", "1 to 500 km/h"],
    );
    fails(
        &[
            "power",
            "case3-21",
            "--input",
            "z9",
            "--excitation",
            "white:1",
        ],
        &["no input `z9`", "did you mean `z0`?"],
    );
    fails(
        &["power", "case3-21", "--input", "z9"],
        &["--input z9 (did you mean `z0`?)"],
    );
    fails(
        &["power", HALF_CAR, "--excitation", "z_frnt=white:0.1"],
        &["has no input `z_frnt`", "did you mean `z_front`?"],
    );
    // A file the excitation names that is not there: the option and the file.
    for args in [
        &["ride", "case3-21", "--excitation", "record:no-such.csv"][..],
        &["power", "case3-21", "--excitation", "psd:no-such.csv"][..],
    ] {
        fails(args, &["--excitation: no-such.csv: "]);
    }
    // The old and the new spelling together are ambiguous, not merged.
    fails(
        &[
            "ride",
            "case3-21",
            "--road",
            "D",
            "--excitation",
            "road:C:60",
        ],
        &["drop the old `--road D`"],
    );
}

#[test]
fn every_kind_power_takes_is_in_its_help_with_an_example() {
    for cmd in ["power", "ride", "optimize", "frf", "tf", "seat-test"] {
        let (ok, out, _) = seatdyn(&[cmd, "--help"]);
        assert!(ok);
        for example in [
            "displacement:0.005",
            "acceleration:1",
            "sine:2:1.5",
            "white:0.1",
            "road:C:60",
            "record:floor.csv",
            "psd:floor-psd.csv",
            "class:EM6",
            "z_front=white:0.1",
        ] {
            assert!(out.contains(example), "{cmd} --help lacks {example}");
        }
        // The help's own examples use the new spellings.
        let examples = out.split("Examples:").nth(1).unwrap_or_default();
        let examples = examples.split("What moves is").next().unwrap_or_default();
        for old in [
            "--spectrum",
            "--road ",
            "--speed-kmh",
            "--floor-accel",
            "--input-record",
            "--input displacement",
            "--input acceleration",
            ":static=",
        ] {
            assert!(!examples.contains(old), "{cmd} --help still shows {old}");
        }
    }
}

#[test]
fn power_old_spellings_equal_the_new() {
    let p = |rest: &[&'static str]| {
        let mut a = vec!["power", "case3-21", "--weighted", "--json"];
        a.extend_from_slice(rest);
        a
    };
    same_numbers(
        &p(&["--input", "acceleration:1"]),
        &p(&["--excitation", "acceleration:1"]),
        "write `--excitation acceleration:1`",
    );
    same_numbers(
        &p(&["--input", "acceleration:0,1"]),
        &p(&["--excitation", "acceleration:0,1"]),
        "--excitation acceleration:0,1",
    );
    same_numbers(
        &p(&["--spectrum", "white:0.1", "--axis", "z"]),
        &p(&["--excitation", "white:0.1", "--input", "z0"]),
        "write `--input z0`",
    );
    same_numbers(
        &p(&["--spectrum", "road:C:60"]),
        &p(&["--excitation", "road:C:60"]),
        "write `--excitation road:C:60`",
    );
    let named = |rest: &[&'static str]| {
        let mut a = vec!["power", HALF_CAR, "--weighted", "--json"];
        a.extend_from_slice(rest);
        a
    };
    same_numbers(
        &named(&["--spectrum", "z_front=white:0.1,z_rear=white:0.2"]),
        &named(&[
            "--excitation",
            "z_front=white:0.1",
            "--excitation",
            "z_rear=white:0.2",
        ]),
        "--excitation z_front=white:0.1 --excitation z_rear=white:0.2",
    );
}

/// `--input A,B --excitation white:S` is each named input its own white spectrum, the
/// same numbers as one `--excitation NAME=white:S` per input.
#[test]
fn named_inputs_and_one_spectrum_are_one_spectrum_per_input() {
    let p = |rest: &[&'static str]| {
        let mut a = vec!["power", HALF_CAR, "--weighted", "--json"];
        a.extend_from_slice(rest);
        a
    };
    let (a, _) = run(&p(&[
        "--input",
        "z_front,z_rear",
        "--excitation",
        "white:0.1",
    ]));
    let (b, _) = run(&p(&[
        "--excitation",
        "z_front=white:0.1",
        "--excitation",
        "z_rear=white:0.1",
    ]));
    assert_eq!(a, b);
    fails(
        &p(&["--input", "z_front", "--excitation", "acceleration:1"]),
        &["the tone sum moves x0 and z0"],
    );
}

/// A flat floor-acceleration PSD read from a file is white noise: `psd:FILE` of a
/// constant 0.1 (m/s²)²/Hz table is `white:0.1` (log-log interpolation of a constant is
/// exact, so only the integral's convergence separates them); the old bare-file
/// `--spectrum FILE` is `psd:FILE`.
#[test]
fn a_flat_psd_file_is_white_noise_and_the_old_bare_file_is_psd() {
    let d = scratch("psd");
    let f = d.join("flat.csv");
    let mut s = String::from("f_hz,psd_m2_s4_per_hz\n");
    for k in 0..=50 {
        s += &format!("{},0.1\n", 0.01 * 10f64.powf(k as f64 * 0.1));
    }
    std::fs::write(&f, s).unwrap();
    let file = f.to_str().unwrap();
    let psd = format!("psd:{file}");
    let base = ["power", "case3-21", "--weighted", "--json", "--excitation"];
    let a = json(&[&base[..], &[psd.as_str()]].concat());
    let w = json(&[&base[..], &["white:0.1"]].concat());
    let (a, w) = (
        a["total_w"].as_f64().unwrap(),
        w["total_w"].as_f64().unwrap(),
    );
    assert!(((a - w) / w).abs() < 1e-4, "{a} vs {w}");
    same_numbers(
        &[
            "power",
            "case3-21",
            "--weighted",
            "--json",
            "--spectrum",
            file,
        ],
        &[&base[..], &[psd.as_str()]].concat(),
        &format!("write `--excitation psd:{file}`"),
    );
}

#[test]
fn ride_old_spellings_equal_the_new() {
    let r = |rest: &[&'static str]| {
        let mut a = vec!["ride", "case3-21", "--duration-s", "8", "--json"];
        a.extend_from_slice(rest);
        a
    };
    same_numbers(
        &r(&["--road", "D", "--speed-kmh", "40"]),
        &r(&["--excitation", "road:D:40"]),
        "write `--excitation road:D:40`",
    );
    same_numbers(
        &r(&["--speed-kmh", "80"]),
        &r(&["--excitation", "road:C:80"]),
        "write `--excitation road:C:80`",
    );
    // A record keeps its own length (`--duration-s` with one is refused).
    same_numbers(
        &["ride", "case3-21", "--json", "--floor-accel", RECORD],
        &[
            "ride",
            "case3-21",
            "--json",
            "--excitation",
            "record:examples/records/cab-floor.csv",
        ],
        "write `--excitation record:examples/records/cab-floor.csv`",
    );
    // A road-profile PSD file: ISO 8608's class C line G_d(n) = 256e-6 (n/0.1)^-2 m³
    // tabulated over the class's band gives the class's numbers (to the interpolation).
    let d = scratch("road");
    let f = d.join("class-c.csv");
    let mut s = String::from("n_cycles_per_m,G_d_m3\n");
    let (lo, hi) = (0.011f64, 2.83f64);
    for k in 0..=40 {
        let n = lo * (hi / lo).powf(k as f64 / 40.0);
        s += &format!("{n},{}\n", 256e-6 * (n / 0.1).powi(-2));
    }
    std::fs::write(&f, s).unwrap();
    let file = f.to_str().unwrap();
    let new = format!("road:{file}:50");
    let leak: &'static str = Box::leak(new.into_boxed_str());
    let leak_file: &'static str = Box::leak(file.to_string().into_boxed_str());
    same_numbers(
        &r(&["--road-psd", leak_file, "--speed-kmh", "50"]),
        &r(&["--excitation", leak]),
        &format!("write `--excitation road:{file}:50`"),
    );
    let (from_file, _) = run(&r(&["--excitation", leak]));
    let (class, _) = run(&r(&["--excitation", "road:C:50"]));
    let aw = |v: &Value| v["a_w_m_s2"]["seat.z"].as_f64().unwrap();
    let (a, b) = (aw(&from_file), aw(&class));
    assert!(((a - b) / b).abs() < 1e-3, "{a} vs {b}");
}

#[test]
fn optimize_old_spellings_equal_the_new_and_limits_are_metres() {
    let o = |rest: &[&'static str]| {
        let mut a = vec![
            "optimize",
            "case3-21",
            "--generations",
            "3",
            "--population",
            "8",
            "--json",
            "--quiet",
        ];
        a.extend_from_slice(rest);
        a
    };
    same_numbers(
        &o(&["--input", "acceleration:1"]),
        &o(&["--excitation", "acceleration:1"]),
        "write `--excitation acceleration:1`",
    );
    same_numbers(
        &o(&["--limit", "suspension.sv1:static=60"]),
        &o(&["--limit", "suspension.sv1:static_m=0.06"]),
        "write `--limit suspension.sv1:static_m=0.06`",
    );
    same_numbers(
        &o(&["--also-input", "displacement:0.005", "--robust", "mean"]),
        &o(&[
            "--also-excitation",
            "displacement:0.005",
            "--robust",
            "mean",
        ]),
        "write `--also-excitation displacement:0.005`",
    );
    let q = |rest: &[&'static str]| {
        let mut a = vec![
            "optimize",
            "model-spec/examples/case2-21-on-quarter-car.yaml",
            "--generations",
            "2",
            "--population",
            "8",
            "--json",
            "--quiet",
            "--robust",
            "mean",
        ];
        a.extend_from_slice(rest);
        a
    };
    same_numbers(
        &q(&["--also-road", "C:60"]),
        &q(&["--also-excitation", "road:C:60"]),
        "write `--also-excitation road:C:60`",
    );
    fails(
        &q(&["--also-excitation", "white:0.1"]),
        &["`optimize --also-excitation` cannot use a white excitation"],
    );
    let (v, _) = run(&o(&["--limit", "suspension.sv1:travel_m=0.035"]));
    let lim = v["limits"].as_array().unwrap();
    let travel = lim
        .iter()
        .find(|l| l["element"] == "suspension.sv1" && l["kind"] == "travel")
        .unwrap_or_else(|| panic!("{lim:?}"));
    assert_eq!(travel["max_m"].as_f64(), Some(0.035));
    // A millimetre number under the metre key is refused, never read as mm.
    fails(
        &o(&["--limit", "suspension.sv1:static_m=60"]),
        &["--limit", "[0, 1) m"],
    );
    fails(
        &o(&["--limit", "suspension.sv1:statc_m=0.06"]),
        &["did you mean `static_m`?"],
    );
}

#[test]
fn seat_test_class_and_record_spellings_agree() {
    let d = scratch("seat");
    let (a, b) = (d.join("old.csv"), d.join("new.csv"));
    let t = |class: [&'static str; 2], write: [&'static str; 2]| {
        let mut v = vec![
            "seat-test",
            "case3-21",
            "--runs",
            "1",
            "--duration-s",
            "8",
            "--json",
        ];
        v.extend(class);
        v.extend(write);
        v
    };
    let old_path: &'static str = Box::leak(a.to_str().unwrap().to_string().into_boxed_str());
    let new_path: &'static str = Box::leak(b.to_str().unwrap().to_string().into_boxed_str());
    same_numbers(
        &t(["--class", "EM6"], ["--input-record", old_path]),
        &t(["--excitation", "class:EM6"], ["--write-input", new_path]),
        &format!("write `--write-input {old_path}`"),
    );
    let (x, y) = (std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    assert!(x.len() > 100 && x == y);
}

#[test]
fn simulate_and_sweep_old_spellings_equal_the_new() {
    // Issue 22's contract `simulate --input KIND:…` stays an alias of `--excitation`.
    let ex = "model-spec/examples/suspension-endstops.yaml";
    let sim = |e: &[&'static str]| {
        let mut v = vec!["simulate", ex, "--duration-s", "1", "--json"];
        v.extend_from_slice(e);
        v
    };
    same_numbers(
        &sim(&["--input", "sine:1.5:4"]),
        &sim(&["--excitation", "sine:1.5:4"]),
        "write `--excitation sine:1.5:4`",
    );
    same_numbers(
        &sim(&["--input", "record:examples/records/cab-floor.csv"]),
        &sim(&["--excitation", "record:examples/records/cab-floor.csv"]),
        "write `--excitation record:examples/records/cab-floor.csv`",
    );
    let sweep = |e: &[&'static str]| {
        let mut v = vec!["sweep", "case2-21", "--samples", "64", "--json", "--quiet"];
        v.extend_from_slice(e);
        v
    };
    same_numbers(
        &sweep(&[
            "--input",
            "acceleration:1",
            "--limit",
            "cushion.cv1:static=60",
        ]),
        &sweep(&[
            "--excitation",
            "acceleration:1",
            "--limit",
            "cushion.cv1:static_m=0.06",
        ]),
        "write `--excitation acceleration:1`",
    );
    // A tone faster than the ISO band would alias in simulate's 1 kHz input history.
    fails(
        &sim(&["--excitation", "sine:81:1"]),
        &["--excitation", "at most 80 Hz"],
    );
    // A one-letter road is a class; anything longer names a road-profile file (read as one,
    // not judged as a class name): `road:cc:60` is the file `cc`.
    fails(
        &["power", "case3-21", "--excitation", "road:cc:60"],
        &["cc: No such file"],
    );
}
