//! Issue 27 (hostile input, round two): one test per finding, over the binary.

use super::{refused, run, whole_json};
use std::f64::consts::PI;
use std::path::PathBuf;

/// A fresh folder under the target directory for this test's files.
fn scratch(tag: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("issue27-{tag}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A record `header` with 10 s at 400 Hz, each row from `row(t)`.
fn record(dir: &std::path::Path, name: &str, header: &str, row: impl Fn(f64) -> String) -> String {
    let mut s = format!("{header}\n");
    for i in 0..4000 {
        let t = i as f64 / 400.0;
        s += &format!("{t},{}\n", row(t));
    }
    let p = dir.join(name);
    std::fs::write(&p, s).unwrap();
    p.to_str().unwrap().to_string()
}

const G: f64 = 9.80665;

fn a_w(v: &serde_json::Value) -> f64 {
    v["a_w_m_s2"]["seat.z"].as_f64().unwrap()
}

/// Item 6: `ride --floor-accel` reads the header: a column in g is scaled, swapped columns
/// are read by name, unknown units and a non-header are refused (it read g as m/s² and
/// took the columns by position).
#[test]
fn i06_floor_records_are_read_by_their_header() {
    let d = scratch("i06");
    let sig = |t: f64| 0.8 * (2.0 * PI * 2.5 * t).sin();
    let fore = |t: f64| 0.2 * (2.0 * PI * 1.5 * t).sin();
    let si = record(&d, "si.csv", "time_s,ax_m_s2,az_m_s2", |t| {
        format!("{},{}", fore(t), sig(t))
    });
    let g = record(&d, "g.csv", "time_s,ax_g,az_g", |t| {
        format!("{},{}", fore(t) / G, sig(t) / G)
    });
    let swapped = record(&d, "sw.csv", "time_s,az_m_s2,ax_m_s2", |t| {
        format!("{},{}", sig(t), fore(t))
    });
    let ride = |p: &str| whole_json(&["ride", "case3-21", "--floor-accel", p, "--json"]);
    let base = a_w(&ride(&si));
    assert!(base > 0.1, "{base}");
    for p in [&g, &swapped] {
        let x = a_w(&ride(p));
        assert!((x - base).abs() < 1e-9 * base, "{p}: {x} vs {base}");
    }
    let bad = record(&d, "bad.csv", "time_s,ax_m_s2,az_furlongs", |t| {
        format!("0,{}", sig(t))
    });
    refused(
        &["ride", "case3-21", "--floor-accel", &bad],
        "unknown column `az_furlongs`",
    );
    let hello = record(&d, "hello.csv", "hello world", |_| "1".into());
    refused(
        &["ride", "case3-21", "--floor-accel", &hello],
        "the first column must be `time_s`, got `hello world`",
    );
    let bare = record(&d, "bare.csv", "0,0,0", |t| format!("0,{}", sig(t)));
    refused(
        &["ride", "case3-21", "--floor-accel", &bare],
        "the first line is data",
    );
    let ms = record(&d, "ms.csv", "t_ms,az_m_s2", |t| format!("{}", sig(t)));
    refused(
        &["iso2631", &ms, "--axis", "z"],
        "time in milliseconds is not read",
    );
    // Same reader for iso2631: a NaN row names its line and column.
    let nan = record(&d, "nan.csv", "time_s,az_m_s2", |t| {
        if t == 1.0 {
            "NaN".into()
        } else {
            "0".into()
        }
    });
    refused(
        &["iso2631", &nan, "--axis", "z"],
        "nan.csv:402: `NaN` in column `az_m_s2` is not a finite number",
    );
    let big = record(&d, "big.csv", "time_s,az_m_s2", |t| {
        if t == 1.0 {
            "1e300".into()
        } else {
            "0".into()
        }
    });
    refused(
        &["iso2631", &big, "--axis", "z"],
        "`1e300` in column `az_m_s2` is beyond any vibration record",
    );
}

/// Item 7: a static offset is removed and said (pure gravity gave MTVV 1.73, VDV 3.46; a
/// 4 Hz sine plus 1 g gave MTVV 1.86 instead of the sine's own 0.69).
#[test]
fn i07_a_static_offset_is_removed_and_reported() {
    let d = scratch("i07");
    let grav = record(&d, "grav.csv", "time_s,az_g", |_| "1".into());
    let v = whole_json(&["iso2631", &grav, "--axis", "z", "--json"]);
    for k in ["a_w_m_s2", "mtvv_m_s2", "vdv_m_s1_75"] {
        assert_eq!(v[k].as_f64().unwrap(), 0.0, "{k}: {v}");
    }
    assert_eq!(v["axes"]["z"]["mean_removed_m_s2"].as_f64().unwrap(), G);
    let sine = |t: f64| (2.0 * PI * 4.0 * t).sin();
    let pure = record(&d, "sine.csv", "time_s,az_m_s2", |t| format!("{}", sine(t)));
    let lifted = record(&d, "lifted.csv", "time_s,az_m_s2", |t| {
        format!("{}", sine(t) + G)
    });
    let (a, b) = (
        whole_json(&["iso2631", &pure, "--axis", "z", "--json"]),
        whole_json(&["iso2631", &lifted, "--axis", "z", "--json"]),
    );
    for k in ["a_w_m_s2", "mtvv_m_s2", "vdv_m_s1_75"] {
        let (x, y) = (a[k].as_f64().unwrap(), b[k].as_f64().unwrap());
        assert!(
            (x - y).abs() < 1e-9 * x,
            "{k}: {x} without the offset, {y} with it"
        );
    }
    // W_k at 4 Hz is about 1.0 (ISO 2631-1 Table 3: 1.036 at 4 Hz band centre... within 5 %):
    // a 1 m/s² amplitude sine weighs to about 0.7 m/s² r.m.s.
    let aw = a["a_w_m_s2"].as_f64().unwrap();
    assert!((aw - 1.0 / 2f64.sqrt()).abs() < 0.05, "{aw}");
    let (_, text, _) = run(&["iso2631", &lifted, "--axis", "z"]);
    assert!(text.contains("mean removed before weighting"), "{text}");
}

/// Items 13 and 14: an axis without motion gives no NaN and no refusal: `bio` on a seat
/// pan without x motion, `iso2631` with an all-zero axis.
#[test]
fn i13_i14_an_axis_without_motion_is_left_out_not_nan() {
    let ex = "model-spec/examples/half-car-seat.yaml";
    let v = whole_json(&["bio", ex, "--freq", "1:5:1", "--json"]);
    let dp = &v["driving_point"]["apparent_mass_kg"];
    assert!(dp.get("x").is_none() && dp["z"].is_array(), "{dp}");
    assert!(v["stht"].get("zx").is_none() && v["stht"]["zz"].is_array());
    let (code, csv, err) = run(&["bio", ex, "--freq", "1:5:1", "--csv"]);
    assert_eq!(code, 0, "{err}");
    assert!(!csv.contains("NaN") && csv.contains("apms_seat_z"), "{csv}");
    let d = scratch("i14");
    let still = record(&d, "still.csv", "time_s,ax_m_s2,az_m_s2", |t| {
        format!("0,{}", (2.0 * PI * 4.0 * t).sin())
    });
    let j = whole_json(&["iso2631", &still, "--axis", "z", "--json"]);
    assert_eq!(j["axes"]["x"]["a_w_m_s2"].as_f64().unwrap(), 0.0);
    assert!(j["axes"]["x"].get("crest_factor").is_none());
    let (code, text, err) = run(&["iso2631", &still, "--axis", "x"]);
    assert_eq!(code, 0, "{err}");
    assert!(!text.contains("NaN"), "{text}");
    let (code, csv, err) = run(&["iso2631", &still, "--axis", "z", "--csv"]);
    assert_eq!(code, 0, "{err}");
    assert!(!csv.contains("NaN"), "{csv}");
}

/// Item 16: `sweep --csv FILE` streams into a partial file renamed over FILE only when
/// complete; killed mid-sweep, the old FILE is whole (it was emptied first and left
/// partial). `--csv -` is refused rather than written as a file named `-`.
#[test]
fn i16_an_interrupted_sweep_leaves_the_old_csv_whole() {
    let d = scratch("i16");
    let csv = d.join("designs.csv");
    std::fs::write(&csv, "old,complete\n1,2\n").unwrap();
    let bin = std::env::var("SEATDYN_BIN").unwrap_or(env!("CARGO_BIN_EXE_seatdyn").into());
    let mut child = std::process::Command::new(bin)
        .args([
            "sweep",
            "case3-21",
            "--samples",
            "1000000",
            "--input",
            "acceleration:1",
            "--quiet",
            "--csv",
        ])
        .arg(&csv)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Wait until the sweep is writing (a partial file, or FILE itself touched), then kill.
    let started = std::time::Instant::now();
    let writing = || {
        std::fs::read_dir(&d).unwrap().flatten().any(|e| {
            e.file_name()
                .to_string_lossy()
                .starts_with(".designs.csv.partial-")
        }) || std::fs::read_to_string(&csv).map_or(true, |t| t != "old,complete\n1,2\n")
    };
    while !writing() && started.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(300));
    let finished = child.try_wait().unwrap().is_some();
    child.kill().ok();
    child.wait().unwrap();
    assert!(
        !finished,
        "the sweep finished before it could be interrupted; make it longer"
    );
    assert_eq!(
        std::fs::read_to_string(&csv).unwrap(),
        "old,complete\n1,2\n"
    );
    refused(
        &["sweep", "case3-21", "--samples", "10", "--csv", "-"],
        "`-` is not standard output here",
    );
}

/// Item 17: an export over a file the model was read from (its spec, a part file) is
/// refused before anything is written; an export elsewhere replaces its file whole.
#[test]
fn i17_export_never_overwrites_the_models_own_files() {
    let d = scratch("i17");
    let parts = d.join("parts");
    std::fs::create_dir_all(&parts).unwrap();
    let part = "part: box\nlength_unit: mm\nparameters:\n  m: {value: 2, unit: kg}\n  k: {value: 1000, unit: N/m}\n  c: {value: 10, unit: N*s/m}\nbodies:\n  - {name: box, mass: m, cg: [0, 0]}\nelements:\n  - contact: {name: mount, point: box, to: ground, axes: [{name: x, axis: x, k: k}, {name: z, axis: z, k: k, c: c}]}\n";
    let model = "model: box\nparts:\n  - file: parts/box.yaml\n";
    std::fs::write(parts.join("box.yaml"), part).unwrap();
    std::fs::write(d.join("m.yaml"), model).unwrap();
    let m = d.join("m.yaml");
    let m = m.to_str().unwrap();
    for out in [
        d.join("m.yaml"),
        parts.join("box.yaml"),
        parts.join("../parts/box.yaml"),
    ] {
        refused(
            &[
                "export",
                m,
                "--format",
                "json",
                "--out",
                out.to_str().unwrap(),
            ],
            "is a file the model was read from",
        );
    }
    assert_eq!(std::fs::read_to_string(d.join("m.yaml")).unwrap(), model);
    assert_eq!(
        std::fs::read_to_string(parts.join("box.yaml")).unwrap(),
        part
    );
    let py = d.join("box.py");
    std::fs::write(&py, "old").unwrap();
    let (code, _, err) = run(&[
        "export",
        m,
        "--format",
        "python",
        "--out",
        py.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::read_to_string(&py)
        .unwrap()
        .contains("def matrices"));
    let leftovers: Vec<_> = std::fs::read_dir(&d)
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().contains(".partial-"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

/// Item 8: under `--gravity`, `sweep` and `optimize` keep the starting parameters'
/// operating point for every design (6.301 W at K_sv1 = 10 against `power --gravity`'s
/// 6.533 W), and now say so in their output; without gravity they say nothing.
#[test]
fn i08_design_studies_under_gravity_say_what_they_linearise_about() {
    let sweep = [
        "sweep",
        "case3-21",
        "--samples",
        "20",
        "--input",
        "acceleration:1",
        "--quiet",
        "--json",
    ];
    let v = whole_json(&[&sweep[..], &["--gravity"]].concat());
    let note = v["linearised_about"].as_str().unwrap_or("");
    assert!(note.contains("starting parameters"), "{v}");
    assert!(whole_json(&sweep).get("linearised_about").is_none());
    let opt = [
        "optimize",
        "case3-21",
        "--input",
        "acceleration:1",
        "--generations",
        "2",
        "--population",
        "8",
        "--restarts",
        "1",
        "--quiet",
        "--json",
        "--gravity",
    ];
    let v = whole_json(&opt);
    assert!(
        v["linearised_about"]
            .as_str()
            .is_some_and(|n| n.contains("starting parameters")),
        "{v}"
    );
    let (_, text, _) = run(&[
        "sweep",
        "case3-21",
        "--samples",
        "20",
        "--input",
        "acceleration:1",
        "--quiet",
        "--gravity",
    ]);
    assert!(
        text.contains("note: under gravity, every design is linearised"),
        "{text}"
    );
}

/// A copy of `model-spec/` in a fresh folder (for specs that refer to its parts; the
/// copy has hostile.rs's stiffer K_sv1).
fn spec_copy(tag: &str) -> PathBuf {
    let d = scratch(tag);
    super::copy_specs(&super::root().join("model-spec"), &d.join("model-spec"));
    d.join("model-spec")
}

/// Item 5: a quarter car composed `as: car` left the seat on the road (a_w 3.69 instead of
/// 0.517) without a word: refused, naming the element and the fix. A model with its own
/// `dof_order` was refused for the added quarter car's DOFs: they now come first.
#[test]
fn i05_ride_keeps_the_seat_on_its_vehicle() {
    let specs = spec_copy("i05");
    let src = std::fs::read_to_string(specs.join("examples/case2-21-on-quarter-car.yaml")).unwrap();
    let as_car = src.replace(
        "  - file: ../vehicles/quarter-car.yaml\n",
        "  - file: ../vehicles/quarter-car.yaml\n    as: car\n",
    );
    assert_ne!(as_car, src);
    let p = specs.join("examples/as-car.yaml");
    std::fs::write(&p, as_car).unwrap();
    refused(
        &[
            "ride",
            p.to_str().unwrap(),
            "--road",
            "C",
            "--speed-kmh",
            "70",
            "--duration-s",
            "5",
        ],
        "is attached to `ground`, which the road moves, not to the vehicle",
    );
    let m = super::whole_json(&["matrices", "case3-21", "--json"]);
    let mut dofs: Vec<String> = m["dof"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d.as_str().unwrap().to_string())
        .collect();
    dofs.reverse();
    let plain = specs.join("models/case3-21.yaml");
    let model =
        std::fs::read_to_string(&plain).unwrap() + &format!("dof_order: [{}]\n", dofs.join(", "));
    let p = specs.join("models/case3-21-ordered.yaml");
    std::fs::write(&p, model).unwrap();
    let args = [
        "ride",
        "--road",
        "C",
        "--speed-kmh",
        "70",
        "--duration-s",
        "5",
        "--json",
    ];
    let ordered = whole_json(&[&args[..1], &[p.to_str().unwrap()], &args[1..]].concat());
    let natural = whole_json(&[&args[..1], &[plain.to_str().unwrap()], &args[1..]].concat());
    let (a, b) = (a_w(&ordered), a_w(&natural));
    assert!((a - b).abs() < 1e-6 * b, "{a} with dof_order, {b} without");
}

/// Item 5: `--vehicle FILE` under a model with its own vehicle failed with a duplicate
/// parameter naming neither; it is refused naming the option and the model.
#[test]
fn i05_a_second_vehicle_is_refused_naming_the_option() {
    refused(
        &["ride", "model-spec/examples/case2-21-on-quarter-car.yaml", "--vehicle", "model-spec/vehicles/quarter-car.yaml", "--duration-s", "5"],
        "--vehicle model-spec/vehicles/quarter-car.yaml: model `case2-21-on-quarter-car` has its own vehicle part",
    );
}

/// Item 12: names that break an export's files (a keyword as the module, DOF names equal
/// once spelled as identifiers, a comma in a CSV name) are refused, not written with exit 0.
#[test]
fn i12_export_refuses_names_its_targets_cannot_carry() {
    let d = scratch("i12");
    let part = |dofs: &str| {
        format!("part: box\nlength_unit: mm\nparameters:\n  m: {{value: 2, unit: kg}}\n  k: {{value: 1000, unit: N/m}}\n  c: {{value: 10, unit: N*s/m}}\nbodies:\n  - {{name: box, mass: m, cg: [0, 0], dof_names: [{dofs}]}}\nelements:\n  - contact: {{name: mount, point: box, to: ground, axes: [{{name: x, axis: x, k: k}}, {{name: z, axis: z, k: k, c: c}}]}}\n")
    };
    let write = |name: &str, model: &str, dofs: &str| {
        std::fs::write(d.join(format!("{name}-part.yaml")), part(dofs)).unwrap();
        let p = d.join(format!("{name}.yaml"));
        std::fs::write(
            &p,
            format!("model: {model}\nparts:\n  - file: {name}-part.yaml\n"),
        )
        .unwrap();
        p.to_str().unwrap().to_string()
    };
    let keyword = write("kw", "class", "bx, bz");
    refused(
        &["export", &keyword, "--format", "python", "--out", "-"],
        "is a keyword of Python, MATLAB or C",
    );
    let clash = write("clash", "box", "a.b, a_b");
    refused(
        &["export", &clash, "--format", "csv", "--out", "-"],
        "are both `a_b` as identifiers",
    );
    // FMI 2.0 structured names (docs/json.md, "Names"): `a.b` makes `a` a record, which a
    // scalar of the same name cannot also be.
    let record = write("record", "box", "a, a.b");
    refused(
        &["export", &record, "--format", "fmu", "--out", "-"],
        "`a` is a name and also the record of `a.b`",
    );
    let fine = write("fine", "box", "bx, bz");
    let (code, out, err) = run(&["export", &fine, "--format", "python", "--out", "-"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("def matrices"));
}

/// Item 19 (part): one speed range for `ride` and road cases (500 km/h against 400), and
/// numbers echoed as written (`--duration-s 1e-300` came back with 300 digits).
#[test]
fn i19_one_speed_range_and_short_echoes() {
    let ok = whole_json(&[
        "power",
        "case3-21",
        "--spectrum",
        "road:C:450",
        "--weighted",
        "--json",
    ]);
    assert!(ok["total_w"].as_f64().unwrap() > 0.0);
    refused(
        &["power", "case3-21", "--spectrum", "road:C:501"],
        "speed must be 1 to 500 km/h",
    );
    refused(
        &["ride", "case3-21", "--duration-s", "1e-300"],
        "--duration-s 1e-300: use 1 to",
    );
}

/// Item 19 (part): options accepted and ignored are refused naming the option they need.
#[test]
fn i19_options_that_need_another_are_refused_without_it() {
    let base = [
        "optimize",
        "case3-21",
        "--input",
        "acceleration:1",
        "--generations",
        "1",
        "--quiet",
    ];
    for (extra, want) in [
        (
            &["--robust", "foo"][..],
            "--robust `foo`: use worst or mean",
        ),
        (
            &["--weights", "1,2"][..],
            "--weights applies with --robust mean",
        ),
        (
            &["--pareto-levels", "2"][..],
            "--pareto-levels applies with --pareto",
        ),
        (
            &["--robust", "mean"][..],
            "--robust applies with --occupants",
        ),
    ] {
        refused(&[&base[..], extra].concat(), want);
    }
}

/// Item 19 (part): `--gravity` where no model is loaded is refused, not ignored.
#[test]
fn i19_gravity_without_a_model_is_refused() {
    refused(
        &["models", "--gravity"],
        "--gravity applies to commands that load a model",
    );
    refused(
        &["iso2631", "examples/records/cab-floor.csv", "--gravity"],
        "--gravity applies to commands that load a model",
    );
}

/// Item 19 (part): paths as written: a part path climbing out of the folder is printed
/// with every `..` (`../../etc/x.yaml` was shown as `etc/x.yaml`), `file: .` names `.`,
/// and a symbolic-link loop as the model path is called one, not an unknown model name.
#[test]
fn i19_paths_are_shown_as_written() {
    let d = scratch("i19-paths");
    std::fs::write(
        d.join("trav.yaml"),
        "model: x\nparts:\n  - file: ../../../../nowhere/x.yaml\n",
    )
    .unwrap();
    std::fs::write(d.join("dot.yaml"), "model: x\nparts:\n  - file: .\n").unwrap();
    let p = |n: &str| d.join(n).to_str().unwrap().to_string();
    let (_, _, err) = super::run_in(&d, &["modes", "trav.yaml"]);
    assert!(
        err.contains("../../../../nowhere/x.yaml: cannot read file"),
        "{err}"
    );
    let (code, _, err) = super::run_in(&d, &["modes", "dot.yaml"]);
    assert!(
        code == 1 && err.starts_with("error: .: cannot read file: not a regular file"),
        "{err}"
    );
    #[cfg(unix)]
    {
        let _ = std::fs::remove_file(d.join("loop1"));
        let _ = std::fs::remove_file(d.join("loop2"));
        std::os::unix::fs::symlink(d.join("loop2"), d.join("loop1")).unwrap();
        std::os::unix::fs::symlink(d.join("loop1"), d.join("loop2")).unwrap();
        refused(
            &["modes", &p("loop1")],
            "is a symbolic link that does not resolve to a spec file",
        );
    }
}

/// Item 19 (part): `report --out` through a symbolic link to a folder writes the folder it
/// points to (it was "not a folder"), and the link still points there.
#[cfg(unix)]
#[test]
fn i19_report_out_follows_a_link_to_a_folder() {
    let d = scratch("i19-link");
    std::fs::create_dir_all(d.join("real")).unwrap();
    std::os::unix::fs::symlink(d.join("real"), d.join("link")).unwrap();
    let link = d.join("link");
    let (code, _, err) = run(&[
        "report",
        "--model",
        "coermann1-hard",
        "--out",
        link.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(
        d.join("real/index.html").exists(),
        "the report is in the link's folder"
    );
}

/// Item 10, the command line's half: a `--param` value that underflows is refused, as a
/// spec literal is (`1e-400` was read as 0 without a word); a written zero stays zero.
#[test]
fn i10_param_values_that_underflow_are_refused() {
    refused(
        &["matrices", "case3-21", "--param", "C_sv1=1e-400"],
        "--param C_sv1=1e-400: below the smallest normal number",
    );
    refused(
        &["matrices", "case3-21", "--param", "C_sv1=5e-320"],
        "--param C_sv1=5e-320: below the smallest normal number",
    );
    let (code, _, err) = run(&["matrices", "case3-21", "--param", "C_sv1=0.0e5", "--json"]);
    assert_eq!(code, 0, "a written zero is zero: {err}");
}
