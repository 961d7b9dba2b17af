//! The seat engineer's quantities from the command line: `bio`, SEAT in `ride`, and
//! `iso2631` on a measured record — their documented JSON shapes (outside scripts use them),
//! CSV headers in ASCII with units, and values against independent expectations.

use crate::common;
use common::{json, seatdyn};

#[test]
fn bio_json_has_the_contract_shape() {
    let v = json(&["bio", "case2-21", "--freq", "1:10:1", "--json"]);
    let n = v["freq_hz"].as_array().unwrap().len();
    assert_eq!(n, 10);
    for key in ["apparent_mass_kg", "impedance_n_s_m"] {
        for ax in ["x", "z"] {
            let a = v[key][ax].as_array().unwrap();
            assert_eq!(a.len(), n);
            assert_eq!(a[0].as_array().unwrap().len(), 2, "[re, im]");
        }
    }
    for k in ["zz", "xx", "xz", "zx"] {
        assert_eq!(v["stht"][k].as_array().unwrap().len(), n, "{k}");
    }
    // Coermann's one mass on the hard seat (m = 56.8 kg, k = 75000 N/m, C = 3840 N s/m as
    // printed): the closed form M(ω) = m (k + iωC) / (k − mω² + iωC).
    let c = json(&["bio", "coermann1-hard", "--freq", "0.1:20:0.1", "--json"]);
    for (i, f) in c["freq_hz"].as_array().unwrap().iter().enumerate() {
        let w = 2.0 * std::f64::consts::PI * f.as_f64().unwrap();
        let (m, k, cc) = (56.8, 75000.0, 3840.0);
        let (nr, ni) = (m * k, m * w * cc);
        let (dr, di) = (k - m * w * w, w * cc);
        let d2 = dr * dr + di * di;
        let (re, im) = ((nr * dr + ni * di) / d2, (ni * dr - nr * di) / d2);
        let p = &c["apparent_mass_kg"]["z"][i];
        let (gr, gi) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
        assert!(
            ((gr - re).powi(2) + (gi - im).powi(2)).sqrt() < 1e-9 * 56.8,
            "{f} Hz"
        );
    }
}

#[test]
fn bio_csv_has_ascii_headers_with_units() {
    let (ok, out, err) = seatdyn(&["bio", "case1-21", "--freq", "1:3:1", "--csv"]);
    assert!(ok, "{err}");
    let head = out.lines().next().unwrap();
    assert!(head.is_ascii());
    assert!(head.starts_with("freq_hz,apms_x_mag_kg,apms_x_phase_deg"));
    assert!(head.contains("stht_zz_mag,stht_zz_phase_deg"));
    assert_eq!(out.lines().count(), 4);
    for line in out.lines().skip(1) {
        assert!(line.split(',').all(|x| x.parse::<f64>().is_ok()), "{line}");
    }
}

fn write_record(name: &str, header: &str, rows: impl Iterator<Item = String>) -> String {
    let p = std::env::temp_dir().join(format!("seatdyn-{name}-{}.csv", std::process::id()));
    let mut s = String::from(header);
    s.push('\n');
    for r in rows {
        s += &r;
        s.push('\n');
    }
    std::fs::write(&p, s).unwrap();
    p.to_str().unwrap().to_string()
}

/// Sines of known amplitude through ISO 2631-1's weightings: a_w = A |W(f)| / √2 with
/// |W| from ISO 2631-1 Table 3 (thesis Table 1.3): W_k(8 Hz) = 1.036, W_d(2 Hz) = 0.890;
/// VDV of a sine over T = A |W| (3T/8)^¼.
#[test]
fn iso2631_on_a_measured_record_matches_closed_forms() {
    let (az, ax, fs, t) = (1.0, 0.3, 1000.0, 60.0);
    let n = (fs * t) as usize;
    let path = write_record(
        "record",
        "time_s,ax_m_s2,az_m_s2",
        (0..n).map(|i| {
            let s = i as f64 / fs;
            let w = 2.0 * std::f64::consts::PI;
            format!(
                "{s},{},{}",
                ax * (w * 2.0 * s).sin(),
                az * (w * 8.0 * s).sin()
            )
        }),
    );
    let v = json(&["iso2631", &path, "--axis", "z", "--json"]);
    for k in [
        "a_w_m_s2",
        "vdv_m_s1_75",
        "mtvv_m_s2",
        "crest_factor",
        "msdv_m_s1_5",
    ] {
        assert!(v[k].as_f64().unwrap().is_finite(), "{k}");
    }
    let aw_z = az * 1.036 / 2f64.sqrt();
    let got = v["a_w_m_s2"].as_f64().unwrap();
    assert!((got / aw_z - 1.0).abs() < 5e-3, "{got} vs {aw_z}");
    let vdv = az * 1.036 * (3.0 * t / 8.0).powf(0.25);
    let got = v["vdv_m_s1_75"].as_f64().unwrap();
    assert!((got / vdv - 1.0).abs() < 5e-3, "{got} vs {vdv}");
    let aw_x = ax * 0.890 / 2f64.sqrt();
    let gx = v["axes"]["x"]["a_w_m_s2"].as_f64().unwrap();
    assert!((gx / aw_x - 1.0).abs() < 5e-3, "{gx} vs {aw_x}");
    // Health: the larger of 1.4 a_wx and a_wz; the vector sum √(a_wx² + a_wz²) on the seat.
    let h = v["health"]["a_w_m_s2"].as_f64().unwrap();
    assert_eq!(h, (1.4 * gx).max(v["a_w_m_s2"].as_f64().unwrap()));
    let vs = v["vector_sum_m_s2"].as_f64().unwrap();
    let aw = v["a_w_m_s2"].as_f64().unwrap();
    assert!((vs - (gx * gx + aw * aw).sqrt()).abs() < 1e-12);
    // The same record in g gives the same numbers.
    let path_g = write_record(
        "record-g",
        "time_s,az_g",
        (0..n).map(|i| {
            let s = i as f64 / fs;
            let a = az * (2.0 * std::f64::consts::PI * 8.0 * s).sin();
            format!("{s},{}", a / 9.80665)
        }),
    );
    let g = json(&["iso2631", &path_g, "--json"]);
    assert!((g["a_w_m_s2"].as_f64().unwrap() / aw - 1.0).abs() < 1e-9);
    // Bad records are refused with the place.
    let bad = write_record("bad", "t,az", std::iter::once("0,1".to_string()));
    let (ok, _, err) = seatdyn(&["iso2631", &bad]);
    assert!(
        !ok && err.contains(":1:") && err.contains("time_s"),
        "{err}"
    );
    for p in [path, path_g, bad] {
        std::fs::remove_file(p).ok();
    }
}

#[test]
fn seat_value_of_a_hard_seat_is_100_percent_and_json_has_it() {
    // The hard seat's pan is the floor: seat and floor accelerations are the same signal.
    let v = json(&["ride", "case1-21", "--duration-s", "20", "--json"]);
    for ax in ["x", "z"] {
        let s = v["seat_value_percent"][ax].as_f64().unwrap();
        assert!((s - 100.0).abs() < 1e-9, "{ax}: {s}");
    }
    let v = json(&["ride", "case3-21", "--duration-s", "20", "--json"]);
    let z = v["seat_value_percent"]["z"].as_f64().unwrap();
    assert!(z > 0.0 && z < 100.0, "an isolating seat: {z}");
}

#[test]
fn seat_value_of_a_measured_sine_is_the_seat_transmissibility() {
    // A vertical floor sine at 3 Hz into the suspended seat without a vehicle: SEAT_z is
    // the steady-state ratio of seat-surface to floor motion, which `frf` gives directly as
    // |z_c / z0| (the seat surface is the cushion, a point mass).
    let (fs, t, f) = (1000.0, 60.0, 3.0);
    let n = (fs * t) as usize;
    let path = write_record(
        "floor",
        "t_s,ax_m_s2,az_m_s2",
        (0..n).map(|i| {
            let s = i as f64 / fs;
            format!("{s},0,{}", (2.0 * std::f64::consts::PI * f * s).sin())
        }),
    );
    let v = json(&["ride", "case3-21", "--floor-accel", &path, "--json"]);
    // The output records what it was given, not a road it did not drive.
    assert_eq!(v["input"]["kind"], "measured floor acceleration");
    assert_eq!(v["input"]["samples"], n);
    assert!(v.get("road").is_none() && v.get("speed_kmh").is_none());
    let seat = v["seat_value_percent"]["z"].as_f64().unwrap();
    let r = json(&[
        "frf", "case3-21", "--input", "z0", "--freq", "3:3:1", "--json",
    ]);
    let h = &r["response"]["z_c"][0];
    let mag = (h[0].as_f64().unwrap().powi(2) + h[1].as_f64().unwrap().powi(2)).sqrt();
    assert!(
        (seat / (100.0 * mag) - 1.0).abs() < 0.01,
        "SEAT {seat}% vs 100 |T| = {}",
        100.0 * mag
    );
    std::fs::remove_file(path).ok();
}

#[test]
fn optimize_says_units_and_which_values_sit_on_their_bounds() {
    let v = json(&[
        "optimize",
        "case2-21",
        "--input",
        "acceleration:1",
        "--json",
        "--quiet",
    ]);
    let d = json(&["models", "--json"]);
    let m = d
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "case2-21")
        .unwrap();
    assert_eq!(m["design_variables"].as_array().unwrap().len(), 8);
    // Table 5.1's bounds, as printed (SI).
    let bounds = [
        ("K_ch1", 1000.0, 50000.0),
        ("C_ch1", 100.0, 2500.0),
        ("K_cv1", 1000.0, 30000.0),
        ("C_cv1", 100.0, 5000.0),
        ("K_ch2", 1000.0, 25000.0),
        ("C_ch2", 100.0, 3000.0),
        ("K_cv2", 1000.0, 50000.0),
        ("C_cv2", 100.0, 3000.0),
    ];
    for (name, lo, hi) in bounds {
        let x = v["params"][name].as_f64().unwrap();
        let unit = v["units"][name].as_str().unwrap();
        assert_eq!(
            unit,
            if name.starts_with('K') {
                "N/m"
            } else {
                "N s/m"
            }
        );
        let flag = v["at_bound"].get(name).and_then(|b| b.as_str());
        let near = |b: f64| (x / b).ln().abs() < 1e-3;
        match flag {
            Some("lower") => assert!(near(lo), "{name} {x}"),
            Some("upper") => assert!(near(hi), "{name} {x}"),
            _ => assert!(
                !near(lo) && !near(hi),
                "{name} {x} sits on a bound unflagged"
            ),
        }
    }
}

#[test]
fn spectral_power_refuses_bands_it_cannot_integrate() {
    // A band over hundreds of decades once never finished; it is refused at once, naming
    // the option and the range.
    let (ok, _, err) = seatdyn(&[
        "power",
        "case3-21",
        "--spectrum",
        "white:1",
        "--band",
        "1e-300:1e300",
    ]);
    assert!(
        !ok && err.contains("--band") && err.contains("1e7"),
        "{err}"
    );
    let v = json(&["power", "case3-21", "--spectrum", "white:0.1", "--json"]);
    assert!(v["mean_power_w"].as_f64().unwrap() > 0.0);
    assert!(v["relative_change"].as_f64().unwrap() < 1e-5);
}

/// Outputs that misled (issue 26 item 6): `statics` says each warning once, `optimize` says
/// its sag is the linear one the limits are defined on, and `report --model` names the
/// folder the report ends up in, not the hidden one it was written into.
#[test]
fn outputs_say_what_they_are_once() {
    let (ok, out, err) = seatdyn(&["statics", "case3-21"]);
    assert!(ok, "{err}");
    let all = format!("{out}{err}");
    assert_eq!(all.matches("J3.x` deflects").count(), 1, "{all}");
    let (ok, out, _) = seatdyn(&[
        "optimize",
        "case2-21",
        "--input",
        "acceleration:1",
        "--generations",
        "3",
        "--restarts",
        "1",
    ]);
    assert!(ok && out.contains("sag: linear statics"), "{out}");
    let dir = std::env::temp_dir().join(format!("seatdyn-model-report-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    let (ok, _, err) = seatdyn(&["report", "--model", "coermann1-hard", "--out", d]);
    assert!(ok, "{err}");
    assert!(!err.contains(".partial") && err.contains(d), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Coermann's one mass on the hard seat, closed form: M(ω) = m (k + iωc) / (k − mω² + iωc).
fn coermann_apms(m: f64, k: f64, c: f64, f_hz: f64) -> (f64, f64) {
    let w = 2.0 * std::f64::consts::PI * f_hz;
    let (nr, ni) = (m * k, m * w * c);
    let (dr, di) = (k - m * w * w, w * c);
    let d = dr * dr + di * di;
    ((nr * dr + ni * di) / d, (ni * dr - nr * di) / d)
}

/// A target CSV of Coermann's closed-form apparent mass on 60 log-spaced frequencies.
fn coermann_target(name: &str, m: f64, k: f64, c: f64) -> std::path::PathBuf {
    let mut s = String::from("freq_hz,apparent_mass_kg_re,apparent_mass_kg_im\n");
    for i in 0..60 {
        let f = 0.5 * 40f64.powf(i as f64 / 59.0);
        let (re, im) = coermann_apms(m, k, c, f);
        s += &format!("{f},{re},{im}\n");
    }
    let p = std::env::temp_dir().join(format!("seatdyn-{name}-{}.csv", std::process::id()));
    std::fs::write(&p, s).unwrap();
    p
}

/// Mass, stiffness and damping all 10 % higher: the apparent mass is 1.1 times the model's
/// at every frequency, so both normalised errors are 1 − 1/1.1 and the resonance stays.
#[test]
fn compare_measures_coermann_against_its_closed_form() {
    let t = coermann_target("compare", 56.8 * 1.1, 75000.0 * 1.1, 3840.0 * 1.1);
    let v = json(&[
        "compare",
        "coermann1-hard",
        "--target",
        t.to_str().unwrap(),
        "--json",
    ]);
    let c = &v["targets"][0];
    for key in ["nrmse", "nrmse_magnitude", "nrmse_complex"] {
        let x = c[key].as_f64().unwrap();
        assert!((x - (1.0 - 1.0 / 1.1)).abs() < 1e-9, "{key} {x}");
    }
    let (pm, pt) = (
        c["peak_model"].as_f64().unwrap(),
        c["peak_target"].as_f64().unwrap(),
    );
    assert!((pt / pm - 1.1).abs() < 1e-3, "{pm} {pt}");
    let (fm, ft) = (
        c["peak_hz_model"].as_f64().unwrap(),
        c["peak_hz_target"].as_f64().unwrap(),
    );
    assert!((fm - ft).abs() < 1e-9, "{fm} {ft}");
    let _ = std::fs::remove_file(t);
}

/// Fitted to the closed form of other k and c, Coermann's model returns them; the written
/// edit reloads as a model whose curve is the fitted one.
#[test]
fn fit_recovers_coermann_and_its_written_edit_reloads() {
    let (k, c) = (52000.0, 2600.0);
    let t = coermann_target("fit", 56.8, k, c);
    let edit = std::env::temp_dir().join(format!("seatdyn-fit-{}.yaml", std::process::id()));
    let (ts, es) = (t.to_str().unwrap(), edit.to_str().unwrap());
    let v = json(&[
        "fit",
        "coermann1-hard",
        "--target",
        ts,
        "--vary",
        "k1",
        "--vary",
        "C1=100:20000",
        "--json",
        "--write-edit",
        es,
    ]);
    assert!(
        (v["params"]["k1"].as_f64().unwrap() / k - 1.0).abs() < 1e-6,
        "{v}"
    );
    assert!(
        (v["params"]["C1"].as_f64().unwrap() / c - 1.0).abs() < 1e-6,
        "{v}"
    );
    assert!(v["targets"][0]["nrmse"].as_f64().unwrap() < 1e-8);
    let ci = v["ci95"]["k1"].as_array().unwrap();
    assert!(ci[0].as_f64().unwrap() <= k && k <= ci[1].as_f64().unwrap());
    assert_eq!(v["correlation"].as_array().unwrap().len(), 2);
    // The written model: the fitted curve, as every command sees it.
    let r = json(&["compare", es, "--target", ts, "--json"]);
    assert!(r["targets"][0]["nrmse"].as_f64().unwrap() < 1e-8, "{r}");
    let b = json(&["bio", es, "--freq", "2,5", "--json"]);
    for (j, f) in [2.0, 5.0].iter().enumerate() {
        let (re, im) = coermann_apms(56.8, k, c, *f);
        let got = &b["driving_point"]["apparent_mass_kg"]["z"][j];
        assert!(
            (got[0].as_f64().unwrap() - re).abs() < 1e-6 * re.hypot(im),
            "{got}"
        );
        assert!(
            (got[1].as_f64().unwrap() - im).abs() < 1e-6 * re.hypot(im),
            "{got}"
        );
    }
    let _ = (std::fs::remove_file(t), std::fs::remove_file(edit));
}

/// A built-in model's edit written outside the repository names its parts by their
/// shipped paths, and reloads there from the embedded copies.
#[test]
fn a_built_in_models_edit_reloads_outside_the_repository() {
    let dir = std::env::temp_dir().join(format!("seatdyn-edit-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let run = |args: &[&str]| {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_seatdyn"))
            .args(args)
            .current_dir(&dir)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        serde_json::from_slice::<serde_json::Value>(&out.stdout).unwrap()
    };
    let v = run(&[
        "fit",
        "case1-21",
        "--target",
        "iso5982-stht",
        "--vary",
        "K_v2",
        "--vary",
        "C_v5",
        "--generations",
        "5",
        "--json",
        "--write-edit",
        "fitted.yaml",
    ]);
    let text = std::fs::read_to_string(dir.join("fitted.yaml")).unwrap();
    assert!(text.contains("file: model-spec/parts/human.yaml"), "{text}");
    let r = run(&[
        "compare",
        "fitted.yaml",
        "--target",
        "iso5982-stht",
        "--json",
    ]);
    let (a, b) = (&v["targets"][0]["nrmse"], &r["targets"][0]["nrmse"]);
    assert!(
        (a.as_f64().unwrap() - b.as_f64().unwrap()).abs() < 1e-12,
        "{a} {b}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn bad_targets_and_options_are_refused_with_their_place() {
    let p = std::env::temp_dir().join(format!("seatdyn-dup-{}.csv", std::process::id()));
    std::fs::write(&p, "freq_hz,stht_zz_mag\n1,1\n2,1.1\n2,1.2\n").unwrap();
    let ps = p.to_str().unwrap();
    let (ok, _, err) = seatdyn(&["compare", "case1-21", "--target", ps]);
    assert!(
        !ok && err.contains(&format!("{ps}:4: duplicate frequency 2 Hz")),
        "{err}"
    );
    let (ok, _, err) = seatdyn(&["compare", "case1-21", "--target", "iso9999"]);
    assert!(
        !ok && err.contains("neither a built-in curve (iso5982-stht) nor a file"),
        "{err}"
    );
    let (ok, _, err) = seatdyn(&[
        "fit",
        "case1-21",
        "--target",
        "iso5982-stht",
        "--weight",
        "1",
        "--weight",
        "2",
    ]);
    assert!(
        !ok && err.contains("--weight: 2 weights for 1 targets"),
        "{err}"
    );
    let (ok, _, err) = seatdyn(&[
        "fit",
        "case1-21",
        "--target",
        "iso5982-stht",
        "--vary",
        "K_v1=5:1",
    ]);
    assert!(
        !ok && err.contains("--vary K_v1: bounds must satisfy 0 < LO < HI"),
        "{err}"
    );
    let (ok, _, err) = seatdyn(&[
        "compare",
        "case1-21",
        "--target",
        "iso5982-stht",
        "--freq",
        "log:0.1:20:50",
    ]);
    assert!(!ok && err.contains("0.5-20 Hz only"), "{err}");
    let (ok, _, err) = seatdyn(&["compare", "coermann1-hard", "--target", "iso5982-stht"]);
    assert!(!ok && err.contains("tags no head"), "{err}");
    // Curves nothing can be normalised or weighted by.
    for (body, why) in [
        (
            "apparent_mass_kg_re,apparent_mass_kg_im\n1,0,0\n2,0,0\n",
            "zero at every frequency",
        ),
        (
            "stht_zz_mag\n1,1e308\n2,1e308\n",
            "values too large to square",
        ),
        (
            "stht_zz_mag,stht_zz_sd\n1,1,1e-320\n2,1,1\n",
            "at 1 Hz (1e-320) is not a positive normal",
        ),
    ] {
        std::fs::write(&p, format!("freq_hz,{body}")).unwrap();
        for cmd in ["compare", "fit"] {
            let (ok, out, err) = seatdyn(
                &[cmd, "case1-21", "--target", ps, "--vary", "K_v1", "--json"]
                    [..if cmd == "fit" { 7 } else { 4 }],
            );
            assert!(
                !ok && out.is_empty() && err.contains(why),
                "{cmd} {body}: {err}"
            );
        }
    }
    let _ = std::fs::remove_file(p);
}

/// `--figure` overlays target and model, one panel per target, as one SVG.
#[test]
fn compare_draws_the_overlay() {
    let svg = std::env::temp_dir().join(format!("seatdyn-overlay-{}.svg", std::process::id()));
    let (ok, out, err) = seatdyn(&[
        "compare",
        "case1-21",
        "--target",
        "iso5982-stht",
        "--target",
        "examples/targets/stht-magnitude.csv",
        "--figure",
        svg.to_str().unwrap(),
    ]);
    assert!(ok, "{err}");
    assert!(
        out.contains("iso5982-stht") && out.contains("stht-magnitude.csv"),
        "{out}"
    );
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.starts_with("<svg") && text.matches("<svg").count() == 3,
        "two panels"
    );
    assert!(text.contains("case1-21 against iso5982-stht"));
    let _ = std::fs::remove_file(svg);
}

/// `seatdyn simulate` (issue 22) on the shipped nonlinear seat: the documented history
/// header, friction events, both kinematics (`--large-motion` named in the JSON), the
/// refusals that name the option, and the other commands on the same model saying how
/// they linearised it.
#[test]
fn simulate_writes_its_history_runs_both_kinematics_and_refuses_what_is_not_there() {
    let ex = "model-spec/examples/suspension-endstops.yaml";
    let dir = std::env::temp_dir().join(format!("seatdyn-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let hist = dir.join("h.csv");
    let h = hist.to_str().unwrap();
    let (ok, out, err) = seatdyn(&[
        "simulate",
        ex,
        "--excitation",
        "sine:1.5:4",
        "--duration-s",
        "2",
        "--history",
        h,
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let kinds: Vec<&str> = v["events"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["kind"].as_str().unwrap())
        .collect();
    assert!(
        kinds.contains(&"stick") && kinds.contains(&"slip"),
        "{kinds:?}"
    );
    assert!(v["seat_value_percent"]["seat.z"].as_f64().unwrap() > 0.0);
    let csv = std::fs::read_to_string(&hist).unwrap();
    let head: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    assert_eq!(head[0], "time_s");
    for col in [
        "z_st_m",
        "th1_rad",
        "suspension.sv1_deflection_m",
        "suspension.sv1_force_n",
        "seat_pan.z_m_s2",
    ] {
        assert!(head.contains(&col), "{col} in {head:?}");
    }
    assert_eq!(csv.lines().count(), 1 + 2001, "1 kHz over 2 s");
    for (args, want) in [
        (
            vec![
                "simulate",
                ex,
                "--excitation",
                "sine:2:1",
                "--large-motion",
                "--equations",
                h,
            ],
            "--equations: the equations written are the linear kinematics'",
        ),
        (
            vec![
                "simulate",
                ex,
                "--excitation",
                "sine:2:1",
                "--duration-s",
                "0",
            ],
            "--duration-s 0: must be in [1, 3600] s",
        ),
        (
            vec!["simulate", ex, "--excitation", "sine:0:1"],
            "frequency (Hz) must be finite and positive, got 0",
        ),
        (
            vec!["export", ex, "--format", "json", "--out", "-"],
            "`suspension.sv1` has a nonlinear force law",
        ),
    ] {
        let (ok, _, err) = seatdyn(&args);
        assert!(!ok && err.contains(want), "{args:?}: {err}");
    }
    // --large-motion runs the exact kinematics, says so, and with --quiet prints nothing
    // on stderr (the linear run notes nothing here either; the stops and friction act).
    let (ok, out, err) = seatdyn(&[
        "simulate",
        ex,
        "--excitation",
        "sine:1.5:4",
        "--duration-s",
        "1",
        "--large-motion",
        "--quiet",
        "--json",
    ]);
    assert!(ok && err.is_empty(), "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["kinematics"], "large_motion");
    assert!(!v["events"].as_array().unwrap().is_empty());
    let (ok, out, _) = seatdyn(&[
        "simulate",
        ex,
        "--excitation",
        "sine:2:1",
        "--duration-s",
        "1",
    ]);
    assert!(
        ok && out.contains("linear kinematics about the drawn reference"),
        "{out}"
    );
    let (ok, _, err) = seatdyn(&["modes", ex]);
    assert!(ok, "{err}");
    assert!(
        err.contains(
            "`cushion.cv1` linearised at the drawn reference: curve: its slope 1.800000e4"
        ),
        "{err}"
    );
    assert!(err.contains("friction: no tangent"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

/// `bio`'s text shows the impedance (|Z| = |M| ω, the definition, checked on each row) and
/// `iso2631`'s text marks the `--axis` axis it reports on (both were silent, issue 26).
#[test]
fn bio_text_has_the_impedance_and_iso2631_text_marks_its_axis() {
    let (ok, out, err) = seatdyn(&["bio", "case1-21", "--freq", "2:6:2"]);
    assert!(ok, "{err}");
    assert!(out.contains("|Z| [N s/m]"), "{out}");
    for line in out.lines().skip(2) {
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|x| x.parse().unwrap())
            .collect();
        let w = 2.0 * std::f64::consts::PI * v[0];
        assert!((v[4] - v[1] * w).abs() <= 0.1, "{line}: |Z| = |M| w");
    }
    for axis in ["x", "z"] {
        let (ok, out, err) =
            seatdyn(&["iso2631", "examples/records/cab-floor.csv", "--axis", axis]);
        assert!(ok, "{err}");
        let marked: Vec<&str> = out.lines().filter(|l| l.starts_with(">  ")).collect();
        assert_eq!(marked.len(), 1, "{out}");
        assert!(
            marked[0].trim_start_matches('>').trim().starts_with(axis),
            "{out}"
        );
    }
}
