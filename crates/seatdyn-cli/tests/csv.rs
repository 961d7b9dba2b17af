//! `--csv` on frf, modes, power and ride (and `ride --history`): ASCII headers with units,
//! every numeric cell a number, the values those of the same command's `--json`; log and
//! explicit frequency grids.

use crate::common;
use common::{json, seatdyn};
use serde_json::Value;

/// Header and rows of a CSV text, checking it is ASCII and rectangular.
fn parse(csv: &str) -> (Vec<String>, Vec<Vec<String>>) {
    assert!(csv.is_ascii(), "not ASCII: {csv}");
    let mut lines = csv.lines();
    let head: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows: Vec<Vec<String>> = lines
        .map(|l| l.split(',').map(String::from).collect::<Vec<_>>())
        .collect();
    for r in &rows {
        assert_eq!(r.len(), head.len(), "ragged row {r:?}");
    }
    (head, rows)
}

fn number(cell: &str) -> f64 {
    let x: f64 = cell
        .parse()
        .unwrap_or_else(|_| panic!("`{cell}` is not a number"));
    assert!(x.is_finite(), "{cell}");
    x
}

/// Equal but for serde_json's parsing, which (without its `float_roundtrip` feature) may
/// land one ulp from the shortest-round-trip text the CLI printed.
fn same(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 2.0 * f64::EPSILON * a.abs().max(b.abs())
}

#[track_caller]
fn assert_same(a: f64, b: f64, what: &str) {
    assert!(same(a, b), "{what}: {a} vs {b}");
}

fn csv(args: &[&str]) -> (Vec<String>, Vec<Vec<String>>) {
    let (ok, out, err) = seatdyn(args);
    assert!(ok, "{args:?}: {err}");
    parse(&out)
}

fn pair(v: &Value) -> (f64, f64) {
    (v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
}

#[test]
fn frf_csv_is_magnitude_and_phase_of_the_json_response() {
    let j = json(&[
        "frf",
        "case1-21",
        "--input",
        "x0",
        "--freq",
        "log:0.5:80:50",
        "--json",
    ]);
    let (head, rows) = csv(&[
        "frf",
        "case1-21",
        "--input",
        "x0",
        "--freq",
        "log:0.5:80:50",
        "--csv",
    ]);
    let dofs: Vec<&str> = j["dof"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d.as_str().unwrap())
        .collect();
    let mut expect = vec!["freq_hz".to_string()];
    for d in &dofs {
        let unit = if d.starts_with("th") { "_rad_m" } else { "" };
        expect.push(format!("{d}_mag{unit}"));
        expect.push(format!("{d}_phase_deg"));
    }
    assert_eq!(head, expect);
    assert_eq!(rows.len(), 50);
    for (k, r) in rows.iter().enumerate() {
        assert_same(number(&r[0]), j["freq_hz"][k].as_f64().unwrap(), "freq");
        for (i, d) in dofs.iter().enumerate() {
            let (re, im) = pair(&j["response"][d][k]);
            let (mag, ph) = (number(&r[1 + 2 * i]), number(&r[2 + 2 * i]));
            assert!((mag - re.hypot(im)).abs() <= 4e-16 * mag, "{d} {k}");
            assert!((ph - im.atan2(re).to_degrees()).abs() <= 1e-12, "{d} {k}");
        }
    }
    // The log grid: 50 points from 0.5 to 80 Hz exactly, a constant ratio between them.
    let f: Vec<f64> = rows.iter().map(|r| number(&r[0])).collect();
    assert_eq!((f[0], f[49]), (0.5, 80.0));
    let ratio = (80.0f64 / 0.5).powf(1.0 / 49.0);
    assert!(f.windows(2).all(|w| (w[1] / w[0] - ratio).abs() < 1e-12));
}

#[test]
fn frf_csv_complex_and_selected_dofs_on_an_explicit_grid() {
    let j = json(&["frf", "case3-21", "--freq", "1,2,4,8", "--json"]);
    let (head, rows) = csv(&[
        "frf",
        "case3-21",
        "--freq",
        "1,2,4,8",
        "--csv",
        "--complex",
        "--dofs",
        "z4,th1",
    ]);
    assert_eq!(
        head,
        ["freq_hz", "z4_re", "z4_im", "th1_re_rad_m", "th1_im_rad_m"]
    );
    let freq: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(freq, ["1.0", "2.0", "4.0", "8.0"]);
    for (k, r) in rows.iter().enumerate() {
        for (d, c) in [("z4", 1), ("th1", 3)] {
            let (re, im) = pair(&j["response"][d][k]);
            assert_same(number(&r[c]), re, d);
            assert_same(number(&r[c + 1]), im, d);
        }
    }
}

#[test]
fn linear_grids_print_their_decimals() {
    let (_, rows) = csv(&[
        "frf",
        "case1-21",
        "--freq",
        "0.05:0.3:0.05",
        "--csv",
        "--dofs",
        "z1",
    ]);
    let freq: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(freq, ["0.05", "0.1", "0.15", "0.2", "0.25", "0.3"]);
    let j = json(&["bio", "case1-21", "--freq", "log:1:10:3", "--json"]);
    assert_eq!(j["freq_hz"].as_array().unwrap().len(), 3);
}

#[test]
fn modes_csv_is_the_json_modes() {
    let j = json(&["modes", "case2-21", "--json"]);
    let (head, rows) = csv(&["modes", "case2-21", "--csv"]);
    assert_eq!(head, ["mode", "freq_hz", "dominant_dof", "energy_share"]);
    for (k, r) in rows.iter().enumerate() {
        let u = &j["undamped"][k];
        assert_eq!(number(&r[0]) as usize, k + 1);
        assert_same(number(&r[1]), u["freq_hz"].as_f64().unwrap(), "freq_hz");
        assert_eq!(r[2], u["dominant_dof"].as_str().unwrap());
        assert_same(number(&r[3]), u["energy_share"].as_f64().unwrap(), "share");
    }
    let (head, rows) = csv(&["modes", "case2-21", "--csv", "--damped"]);
    assert_eq!(
        head,
        [
            "pole",
            "re_1_s",
            "im_rad_s",
            "freq_hz",
            "damped_hz",
            "zeta",
            "real",
            "dominant_dof"
        ]
    );
    assert_eq!(rows.len(), j["damped"].as_array().unwrap().len());
    for (r, p) in rows.iter().zip(j["damped"].as_array().unwrap()) {
        for (c, key) in [
            (1, "re"),
            (2, "im"),
            (3, "freq_hz"),
            (4, "damped_hz"),
            (5, "zeta"),
        ] {
            assert_same(number(&r[c]), p[key].as_f64().unwrap(), key);
        }
        assert_eq!(number(&r[6]) == 1.0, p["real"].as_bool().unwrap());
    }
}

#[test]
fn power_csv_is_the_json_tone_sum_per_damper() {
    let args = [
        "power",
        "case3-21",
        "--input",
        "acceleration:1",
        "--weighted",
    ];
    let j = json(&[&args[..], &["--json"]].concat());
    let (head, rows) = csv(&[&args[..], &["--csv"]].concat());
    assert_eq!(&head[..2], ["freq_hz", "total_w"]);
    let per = j["per_damper_w"].as_object().unwrap();
    assert_eq!(head.len(), 2 + per.len());
    for (k, r) in rows.iter().enumerate() {
        assert_same(number(&r[0]), j["freq_hz"][k].as_f64().unwrap(), "freq");
        assert_same(number(&r[1]), j["per_freq_w"][k].as_f64().unwrap(), "total");
    }
    for (c, (name, total)) in per.iter().enumerate() {
        assert_eq!(head[2 + c], format!("{name}_w"));
        let sum: f64 = rows.iter().map(|r| number(&r[2 + c])).sum();
        let t = total.as_f64().unwrap();
        assert!((sum - t).abs() <= 1e-12 * t.abs(), "{name}: {sum} vs {t}");
    }
    let s = ["power", "case3-21", "--spectrum", "white:0.1", "--weighted"];
    let j = json(&[&s[..], &["--json"]].concat());
    let (head, rows) = csv(&[&s[..], &["--csv"]].concat());
    assert_eq!(head, ["damper", "body", "mean_power_w"]);
    for r in &rows {
        let key = j["per_damper_w"]
            .as_object()
            .unwrap()
            .keys()
            .find(|k| **k == r[0])
            .unwrap();
        assert_same(number(&r[2]), j["per_damper_w"][key].as_f64().unwrap(), key);
    }
}

/// Every numeric leaf of `v` with its path.
fn leaves(v: &Value, path: &str, out: &mut Vec<(String, f64)>) {
    let join = |k: &str| {
        if path.is_empty() {
            k.to_string()
        } else {
            format!("{path}.{k}")
        }
    };
    match v {
        Value::Number(n) => out.push((path.to_string(), n.as_f64().unwrap())),
        Value::Object(m) => m.iter().for_each(|(k, x)| leaves(x, &join(k), out)),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .for_each(|(i, x)| leaves(x, &join(&i.to_string()), out)),
        _ => {}
    }
}

#[test]
fn ride_csv_has_every_json_number_and_history_the_time_series() {
    let hist = std::env::temp_dir().join(format!("seatdyn-history-{}.csv", std::process::id()));
    let h = hist.to_str().unwrap();
    let args = ["ride", "case3-21", "--duration-s", "4", "--fs", "500"];
    let j = json(&[&args[..], &["--json"]].concat());
    let (head, rows) = csv(&[&args[..], &["--csv", "--history", h]].concat());
    assert_eq!(head, ["quantity", "value"]);
    let mut want = Vec::new();
    leaves(&j, "", &mut want);
    assert_eq!(rows.len(), want.len());
    for (r, (k, v)) in rows.iter().zip(&want) {
        assert_eq!(&r[0], k);
        assert_same(number(&r[1]), *v, k);
    }
    let text = std::fs::read_to_string(&hist).unwrap();
    std::fs::remove_file(&hist).ok();
    let (head, rows) = parse(&text);
    assert_eq!(&head[..3], ["time_s", "x0_m", "z0_m"]);
    assert!(head.contains(&"seat.z_m_s2".to_string()), "{head:?}");
    assert!(head[3..].iter().all(|h| h.ends_with("_m_s2")));
    assert_eq!(rows.len(), 2000, "4 s at 500 Hz");
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(number(&r[0]), k as f64 / 500.0);
        r.iter().for_each(|c| {
            number(c);
        });
    }
}

#[test]
fn bad_grids_and_csv_options_are_named() {
    for (args, what) in [
        (&["frf", "case1-21", "--freq", "log:0.5:80:1"][..], "--freq"),
        (&["frf", "case1-21", "--freq", "2,1"][..], "--freq"),
        (&["power", "case1-21", "--freq", "1,x"][..], "--freq"),
        (&["bio", "case1-21", "--freq", "log:0:8:3"][..], "--freq"),
        (
            &["frf", "case1-21", "--csv", "--dofs", "nope"][..],
            "--dofs",
        ),
        (&["frf", "case1-21", "--complex"][..], "--csv"),
        (&["modes", "case1-21", "--json", "--csv"][..], "--csv"),
    ] {
        let (ok, _, err) = seatdyn(args);
        assert!(!ok && err.contains(what), "{args:?}: {err}");
    }
}

#[test]
fn iso2631_csv_has_every_json_number() {
    let rec = "examples/records/cab-floor.csv";
    let j = json(&["iso2631", rec, "--json"]);
    let (head, rows) = csv(&["iso2631", rec, "--csv"]);
    assert_eq!(head, ["quantity", "value"]);
    let mut want = Vec::new();
    leaves(&j, "", &mut want);
    assert_eq!(rows.len(), want.len());
    for (r, (k, v)) in rows.iter().zip(&want) {
        assert_eq!(&r[0], k);
        assert_same(number(&r[1]), *v, k);
    }
    assert!(rows.iter().any(|r| r[0] == "axes.z.a_w_m_s2"));
}

#[test]
fn models_csv_lists_the_json_models() {
    let j = json(&["models", "--json"]);
    let (ok, out, err) = seatdyn(&["models", "--csv"]);
    assert!(ok && out.is_ascii(), "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("name,dof,roles,sites,design_variables,description")
    );
    let list = |v: &Value| {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_str().unwrap())
            .collect::<Vec<_>>()
            .join(";")
    };
    for (line, m) in lines.zip(j.as_array().unwrap()) {
        // The description is the last, quoted cell: split the five before it.
        let cells: Vec<&str> = line.splitn(6, ',').collect();
        assert_eq!(cells[0], m["name"].as_str().unwrap());
        assert_eq!(number(cells[1]), m["dof"].as_f64().unwrap());
        assert_eq!(cells[2], list(&m["roles"]));
        assert_eq!(cells[3], list(&m["sites"]));
        assert_eq!(cells[4], list(&m["design_variables"]));
        let d = m["description"].as_str().unwrap().replace('"', "\"\"");
        assert_eq!(cells[5], format!("\"{d}\""));
    }
}
