//! Hostile input over the command line (issue #16): every abuse gets a clean error (exit
//! code 1, the option or the file:line:column named, no panic, within seconds) or a whole
//! result (no `null` anywhere in the JSON). One test per finding of the issue.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

#[path = "hostile/issue27.rs"]
mod issue27;
#[path = "hostile/session8.rs"]
mod session8;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Run seatdyn in `dir`; (exit code, stdout, stderr). A hang is a failure, not a stuck CI.
fn run_in(dir: &Path, args: &[&str]) -> (i32, String, String) {
    // SEATDYN_BIN runs the suite against another binary (e.g. an older release).
    let bin = std::env::var("SEATDYN_BIN").unwrap_or(env!("CARGO_BIN_EXE_seatdyn").into());
    let child = Command::new(bin)
        .args(args)
        .current_dir(dir)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("runs");
    let id = child.id();
    // Read the pipes while waiting (a full pipe would block the child).
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait_with_output());
    });
    let out = match rx.recv_timeout(Duration::from_secs(120)) {
        Ok(o) => o.expect("output"),
        Err(_) => {
            let _ = Command::new("kill").arg(id.to_string()).status();
            panic!("seatdyn {args:?} hangs");
        }
    };
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn run(args: &[&str]) -> (i32, String, String) {
    run_in(&root(), args)
}

/// The command must fail cleanly with `want` in its message.
fn refused(args: &[&str], want: &str) {
    let (code, out, err) = run(args);
    assert_eq!(
        code, 1,
        "seatdyn {args:?}: exit {code}, stdout {out:.300}, stderr {err}"
    );
    assert!(
        err.contains(want),
        "seatdyn {args:?}: `{err}` lacks `{want}`"
    );
    assert!(
        !err.contains("panicked"),
        "seatdyn {args:?} panicked: {err}"
    );
    assert!(
        out.is_empty(),
        "seatdyn {args:?} printed a partial result: {out:.300}"
    );
}

/// The command must succeed with JSON that holds no `null`.
fn whole_json(args: &[&str]) -> serde_json::Value {
    let (code, out, err) = run(args);
    assert_eq!(code, 0, "seatdyn {args:?} failed: {err}");
    let v: serde_json::Value =
        serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: not JSON ({e})"));
    assert!(
        !out.contains("null"),
        "seatdyn {args:?} printed a null: {out:.500}"
    );
    v
}

#[test]
fn f01_f02_population_out_of_range_is_refused_at_once() {
    for p in ["1", "2", "3", "10001", "100000000", "18446744073709551615"] {
        refused(&["optimize", "case3-21", "--population", p], "--population");
    }
    refused(
        &["optimize", "case3-21", "--generations", "0"],
        "--generations",
    );
    refused(
        &["optimize", "case3-21", "--restarts", "1000000"],
        "--restarts",
    );
    // The largest seed with restarts wraps around instead of overflowing.
    whole_json(&[
        "optimize",
        "case3-21",
        "--seed",
        "18446744073709551615",
        "--restarts",
        "2",
        "--generations",
        "1",
        "--population",
        "4",
        "--quiet",
        "--json",
    ]);
}

#[test]
fn f03_huge_or_absurd_grids_are_refused_before_allocation() {
    for g in [
        "1:1000001:1",
        "1:10000:0.0001",
        "1e308:1.7e308:1e302",
        "1e154:1e154:1",
        "1e-50:1:1",
        "nan:1:1",
    ] {
        let t = Instant::now();
        refused(&["frf", "case3-21", "--freq", g, "--json"], "--freq");
        refused(&["power", "case3-21", "--freq", g, "--json"], "--freq");
        assert!(
            t.elapsed() < Duration::from_secs(10),
            "{g} took {:?}",
            t.elapsed()
        );
    }
}

#[test]
fn f04_damping_beyond_resolution_is_refused_naming_it() {
    refused(&["power", "case3-21", "--param", "C_v3=1e20"], "C_v3");
    refused(
        &["power", "case3-21", "--param", "C_v3=1e50", "--json"],
        "damping beyond resolution",
    );
    refused(
        &["power", "case3-21", "--param", "C_v1=1e308", "--json"],
        "C_v1",
    );
    refused(
        &["modes", "case3-21", "--param", "C_2=1e300", "--json"],
        "C_2",
    );
    // Large but resolvable damping converges to the rigid-damper limit (the runtime test
    // `rigid_damper_limit` checks the value); here: it is accepted and whole.
    whole_json(&[
        "power",
        "case3-21",
        "--param",
        "C_v3=1e8",
        "--input",
        "acceleration:1",
        "--weighted",
        "--json",
    ]);
}

#[test]
fn f05_subnormal_mass_is_refused() {
    refused(&["power", "case3-21", "--param", "m_bc=4.9e-324"], "m_bc");
    refused(&["modes", "case3-21", "--param", "m_bc=1e-310"], "m_bc");
    refused(
        &["modes", "tests/specs-invalid/hostile/subnormal-pair.yaml"],
        // Since issue 27 the literal itself is refused, before any role check.
        "`4.9e-324` is below the smallest normal double",
    );
    refused(
        &["modes", "tests/specs-invalid/hostile/floating-pair.yaml"],
        "free (zero-stiffness) mode",
    );
}

#[test]
fn f06_ill_conditioning_is_not_called_a_free_mode() {
    let (_, _, err) = run(&["power", "case3-21", "--param", "K_sv1=1e16"]);
    assert!(
        err.contains("ill-conditioned") && err.contains("K_sv1"),
        "{err}"
    );
    assert!(!err.contains("free"), "{err}");
    let (_, _, err) = run(&["power", "case3-21", "--param", "m_st=1e-30"]);
    assert!(
        err.contains("ill-conditioned") && err.contains("m_st"),
        "{err}"
    );
    let (_, _, err) = run(&["power", "case3-21", "--param", "m_st=1e-300"]);
    assert!(err.contains("m_st") && !err.contains("free"), "{err}");
    // A true free mode is still called one.
    refused(
        &[
            "matrices", "case3-21", "--param", "K_sh1=0", "--param", "K_ch1=0", "--param",
            "K_ch2=0", "--param", "K_cv2=0",
        ],
        "free (zero-stiffness) mode moving x_st",
    );
}

/// A copy of `model-spec/` in a fresh folder, with `K_sv1` changed in the suspension part.
fn edited_copy(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("seatdyn-hostile-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    copy_specs(&root().join("model-spec"), &dir.join("model-spec"));
    dir
}

/// Copies a spec folder recursively (parts have subfolders, e.g. `parts/occupants`).
fn copy_specs(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap().flatten() {
        if e.path().is_dir() {
            copy_specs(&e.path(), &to.join(e.file_name()));
            continue;
        }
        let mut text = std::fs::read_to_string(e.path()).unwrap();
        if e.file_name() == "seat-suspension.yaml" {
            let old = "K_sv1: {value: 8000,";
            assert!(
                text.contains(old),
                "seat-suspension.yaml changed; update this test"
            );
            text = text.replace(old, "K_sv1: {value: 16000,");
        }
        std::fs::write(to.join(e.file_name()), text).unwrap();
    }
}

#[test]
fn f07_a_relative_spec_path_reads_the_file_on_disk() {
    let dir = edited_copy("ride");
    let rel = "model-spec/models/case3-21.yaml";
    let abs = dir.join(rel);
    let args = |m: &str| -> Vec<String> {
        ["ride", m, "--duration-s", "5", "--json"]
            .iter()
            .map(|s| s.to_string())
            .collect()
    };
    let power = |dir: &Path, m: &str| -> f64 {
        let a = args(m);
        let a: Vec<&str> = a.iter().map(String::as_str).collect();
        let (code, out, err) = run_in(dir, &a);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        v["absorbed_power_w"].as_f64().unwrap()
    };
    let edited_rel = power(&dir, rel);
    let edited_abs = power(&dir, abs.to_str().unwrap());
    let shipped = power(&root(), rel);
    assert_eq!(
        edited_rel, edited_abs,
        "relative and absolute paths read different files"
    );
    // Doubling the suspension stiffness changes the ride: the edit was read.
    assert!(
        (edited_rel - shipped).abs() > 1e-6 * shipped,
        "{edited_rel} vs {shipped}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn f09_no_null_for_edge_numbers() {
    refused(
        &["power", "case3-21", "--combine", "coherent:nan", "--json"],
        "--combine",
    );
    refused(
        &["power", "case3-21", "--combine", "coherent:inf", "--json"],
        "--combine",
    );
    refused(
        &[
            "power",
            "case3-21",
            "--input",
            "acceleration:1e200",
            "--json",
        ],
        "--input",
    );
    refused(
        &["power", "case3-21", "--input", "displacement:inf", "--json"],
        "--input",
    );
    refused(
        &["optimize", "case3-21", "--input", "acceleration:1e200"],
        "--input",
    );
    refused(
        &["frf", "case3-21", "--freq", "1e154:1e154:1", "--json"],
        "--freq",
    );
    refused(
        &[
            "optimize",
            "case3-21",
            "--limit",
            "suspension.sv1:static=inf",
        ],
        "--limit",
    );
    refused(
        &["optimize", "case3-21", "--vary", "K_sv1=1e300:1e308"],
        "--vary",
    );
    refused(
        &[
            "power",
            "case3-21",
            "--freq",
            "1e-50:1:1",
            "--input",
            "acceleration:1",
        ],
        "--freq",
    );
    // No vehicle: the feet do not move fore-aft; the crest factor of a still channel is
    // left out and the channel listed, not printed as null.
    let v = whole_json(&[
        "ride",
        "case3-21",
        "--no-vehicle",
        "--duration-s",
        "20",
        "--json",
    ]);
    let still = v["channels_without_motion"].as_array().unwrap();
    // Without a vehicle the seat has no fore-aft floor input, so some channel is still.
    assert!(!still.is_empty(), "{v}");
    for c in still {
        assert!(v["crest_factor_per_channel"]
            .get(c.as_str().unwrap())
            .is_none());
    }
}

#[test]
fn f10_a_bad_limit_is_refused_not_dropped() {
    for mm in ["-5", "nan", "inf", "1e9", "five"] {
        refused(
            &[
                "optimize",
                "case3-21",
                "--limit",
                &format!("suspension.sv1:static={mm}"),
            ],
            "--limit",
        );
    }
}

#[test]
fn f11_the_design_box_must_be_solvable_everywhere() {
    refused(
        &["optimize", "case3-21", "--vary", "K_h5=1e-12:1e-11"],
        "--vary",
    );
    refused(&["optimize", "case3-21", "--vary", "K_sv1=5:nan"], "--vary");
    refused(
        &["optimize", "case3-21", "--vary", "K_sv1=5e-324:1"],
        "--vary",
    );
}

#[test]
fn f12_errors_speak_the_users_words() {
    // A byte-order mark is ignored.
    whole_json(&["matrices", "tests/specs-invalid/hostile/bom.yaml", "--json"]);
    for (spec, want) in [
        (
            "missing-to",
            "parts/missing-to.yaml:9:12: missing key `to` (in `elements[0].bushing`)",
        ),
        (
            "two-kinds",
            "parts/two-kinds.yaml:9:12: expected a mapping with exactly one key",
        ),
        (
            "scalar-body",
            "parts/scalar-body.yaml:7:5: invalid type: string \"box\", expected a body",
        ),
    ] {
        let path = format!("tests/specs-invalid/hostile/{spec}.yaml");
        let (code, _, err) = run(&["matrices", &path]);
        assert_eq!(code, 1);
        assert!(err.contains(want), "{spec}: `{err}` lacks `{want}`");
        assert!(
            !err.contains("Decl") && !err.contains("Expected map"),
            "{err}"
        );
    }
    refused(&["ride", "case3-21", "--speed-kmh", "0.001"], "--speed-kmh");
}

#[test]
fn f13_documented_ride_ranges_hold() {
    let (_, help, _) = run(&["ride", "--help"]);
    assert!(
        help.contains("16777216") && help.contains("above 200"),
        "{help}"
    );
    refused(
        &["ride", "case3-21", "--duration-s", "86400"],
        "--duration-s",
    );
    refused(&["ride", "case3-21", "--fs", "150"], "--fs");
    // Inside the documented range, the run succeeds: the lowest rates and a long record.
    whole_json(&[
        "ride",
        "case3-21",
        "--fs",
        "201",
        "--duration-s",
        "5",
        "--json",
    ]);
    whole_json(&[
        "ride",
        "case3-21",
        "--fs",
        "250",
        "--duration-s",
        "5",
        "--json",
    ]);
    whole_json(&[
        "ride",
        "case3-21",
        "--fs",
        "200.5",
        "--duration-s",
        "40000",
        "--json",
    ]);
}

#[test]
fn f14_spec_files_are_checked_before_reading() {
    for p in ["/dev/zero", "/dev/urandom", "tests", "/dev/null"] {
        if Path::new(p).exists() {
            refused(&["matrices", p], "not a regular file");
            refused(&["ride", "case3-21", "--vehicle", p], "not a regular file");
            refused(&["ride", "case3-21", "--road-psd", p], "not a regular file");
            refused(
                &["ride", "case3-21", "--floor-accel", p],
                "not a regular file",
            );
        }
    }
    let big = std::env::temp_dir().join(format!("seatdyn-big-{}.yaml", std::process::id()));
    std::fs::write(&big, "#".repeat(5 << 20)).unwrap();
    refused(&["matrices", big.to_str().unwrap()], "larger than 4 MiB");
    let _ = std::fs::remove_file(&big);
}

#[test]
fn f15_report_out_is_checked_before_computing() {
    let t = Instant::now();
    refused(
        &["report", "--out", "/dev/null", "--quiet"],
        "--out /dev/null",
    );
    refused(&["report", "--out", "README.md", "--quiet"], "not a folder");
    let foreign = std::env::temp_dir().join(format!("seatdyn-foreign-{}", std::process::id()));
    std::fs::create_dir_all(&foreign).unwrap();
    std::fs::write(foreign.join("thesis.docx"), "mine").unwrap();
    refused(
        &["report", "--out", foreign.to_str().unwrap(), "--quiet"],
        "thesis.docx",
    );
    assert!(foreign.join("thesis.docx").exists());
    let _ = std::fs::remove_dir_all(&foreign);
    // Refusals come before the minutes-long computation.
    assert!(t.elapsed() < Duration::from_secs(20), "{:?}", t.elapsed());
}

#[test]
fn f16_a_large_model_warns() {
    let dir = std::env::temp_dir().join(format!("seatdyn-chain-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let n = 110; // 220 DOF
    let mut s = String::from(
        "part: chain\nlength_unit: m\nparameters:\n  m: {value: 1, unit: kg}\n  k: {value: 10000, unit: N/m}\n  c: {value: 10, unit: N*s/m}\nbodies:\n",
    );
    for i in 0..n {
        s += &format!("  - {{name: b{i}, mass: m, cg: [{}, 0]}}\n", i as f64 * 0.5);
    }
    s += "elements:\n";
    for i in 0..n {
        let to = if i == 0 {
            "ground".to_string()
        } else {
            format!("b{}", i - 1)
        };
        s += &format!("  - bushing: {{name: j{i}, at: b{i}.cg, to: {to}, k: k, c: c}}\n");
    }
    std::fs::write(dir.join("chain-part.yaml"), s).unwrap();
    std::fs::write(
        dir.join("chain.yaml"),
        "model: chain\nparts:\n  - file: chain-part.yaml\n",
    )
    .unwrap();
    let (code, _, err) = run(&[
        "matrices",
        dir.join("chain.yaml").to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("warning") && err.contains("220 DOF"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every command's JSON, at defaults and at edges inside the bounds, holds no `null`.
#[test]
fn every_commands_json_is_whole() {
    let cases: &[&[&str]] = &[
        &["matrices", "case3-21", "--json"],
        &["frf", "case3-21", "--freq", "0.01:0.02:0.01", "--json"],
        &[
            "frf",
            "case1-0",
            "--freq",
            "9000:10000:500",
            "--input",
            "x0",
            "--json",
        ],
        &["modes", "case3-21", "--json"],
        &["modes", "case1-21", "--json"],
        &[
            "power",
            "case3-21",
            "--input",
            "acceleration:1000",
            "--freq",
            "0.01:20:0.5",
            "--json",
        ],
        &[
            "power",
            "case2-21",
            "--combine",
            "coherent:-360",
            "--weighted",
            "--dampers",
            "all",
            "--json",
        ],
        &[
            "optimize",
            "case3-21",
            "--generations",
            "2",
            "--population",
            "4",
            "--quiet",
            "--json",
        ],
        &["ride", "case3-21", "--duration-s", "10", "--json"],
        &[
            "ride",
            "case2-21",
            "--speed-kmh",
            "1",
            "--duration-s",
            "10",
            "--json",
        ],
        &[
            "ride",
            "case3-21",
            "--speed-kmh",
            "500",
            "--road",
            "H",
            "--duration-s",
            "10",
            "--json",
        ],
    ];
    for args in cases {
        whole_json(args);
    }
}
