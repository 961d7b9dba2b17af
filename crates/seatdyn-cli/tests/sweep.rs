//! `seatdyn sweep`: the contract's JSON, every reported number re-evaluated by
//! `seatdyn power --param`, the CSV's order and completeness, thread independence, the
//! plans' geometry and clear errors.

use crate::common;
use common::{json, seatdyn};
use serde_json::Value;

/// `seatdyn power` of the model with `params` overridden: its total (W).
fn power_of(model: &str, params: &[(String, f64)], input: &str) -> f64 {
    let mut args: Vec<String> = vec!["power".into(), model.into()];
    for (k, v) in params {
        args.push("--param".into());
        args.push(format!("{k}={v}"));
    }
    args.extend(["--input", input, "--weighted", "--json"].map(String::from));
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    json(&a)["total_w"].as_f64().unwrap()
}

fn params_of(v: &Value) -> Vec<(String, f64)> {
    v.as_object()
        .unwrap()
        .iter()
        .map(|(k, x)| (k.clone(), x.as_f64().unwrap()))
        .collect()
}

fn tmp(name: &str) -> String {
    let d = std::env::temp_dir().join(format!("seatdyn-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name).to_string_lossy().into_owned()
}

#[test]
fn contract_and_best_reevaluates_exactly() {
    let out = json(&[
        "sweep",
        "case3-21",
        "--samples",
        "3000",
        "--seed",
        "5",
        "--input",
        "acceleration:1",
        "--weighted",
        "--json",
        "--quiet",
    ]);
    assert_eq!(out["evaluations"], 3000);
    assert!(out["wall_s"].as_f64().unwrap() > 0.0);
    let best = &out["best"];
    let params = params_of(&best["params"]);
    // The declared design variables of case3-21 (thesis Table 5.2), every one of them.
    let vars: Vec<&str> = out["variables"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v["param"].as_str().unwrap())
        .collect();
    let names: Vec<&str> = params.iter().map(|(k, _)| k.as_str()).collect();
    assert_eq!(vars, names);
    assert_eq!(params.len(), 12);
    let reported = best["objective_w"].as_f64().unwrap();
    assert_eq!(power_of("case3-21", &params, "acceleration:1"), reported);
    // The fast evaluator and the reference agree.
    let fast = best["sweep_objective_w"].as_f64().unwrap();
    assert!((fast - reported).abs() <= 1e-9 * reported);
    // The best of a Sobol prefix cannot beat the best of the longer sequence containing it.
    let sob = |n: &str| {
        json(&[
            "sweep",
            "case3-21",
            "--design",
            "sobol",
            "--samples",
            n,
            "--input",
            "acceleration:1",
            "--weighted",
            "--json",
            "--quiet",
        ])["best"]["objective_w"]
            .as_f64()
            .unwrap()
    };
    assert!(sob("2048") <= sob("256"));
}

#[test]
fn csv_holds_every_design_in_order_and_each_row_reevaluates() {
    let path = tmp("every.csv");
    let out = json(&[
        "sweep",
        "case3-21",
        "--design",
        "sobol",
        "--samples",
        "5000",
        "--input",
        "acceleration:1",
        "--weighted",
        "--constrained",
        "--csv",
        &path,
        "--json",
        "--quiet",
    ]);
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 5000);
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r[0], i.to_string(), "rows in design order");
        assert_eq!(r.len(), header.len());
    }
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (obj, feas) = (col("objective_w"), col("feasible"));
    // The reported best is the lowest objective among the feasible rows.
    let (imin, _) = rows
        .iter()
        .enumerate()
        .filter(|(_, r)| r[feas] == "true")
        .map(|(i, r)| (i, r[obj].parse::<f64>().unwrap()))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    assert_eq!(out["best"]["index"], imin);
    let feasible = rows.iter().filter(|r| r[feas] == "true").count();
    assert_eq!(out["feasible"], feasible);
    // Rows re-evaluate through `seatdyn power` (a few, spread over the file).
    let names: Vec<&str> = header[1..obj].to_vec();
    for i in [0usize, 1, 777, 4999, imin] {
        let params: Vec<(String, f64)> = names
            .iter()
            .zip(&rows[i][1..obj])
            .map(|(n, v)| (n.to_string(), v.parse().unwrap()))
            .collect();
        let want: f64 = rows[i][obj].parse().unwrap();
        let got = power_of("case3-21", &params, "acceleration:1");
        assert!(
            (got - want).abs() <= 1e-9 * want,
            "row {i}: {got} vs {want}"
        );
    }
    // Every feasible row's deflections are within the reported limits.
    for l in out["limits"].as_array().unwrap() {
        let kind = if l["kind"] == "static" {
            "static_m"
        } else {
            "travel_m"
        };
        let c = col(&format!("{kind}:{}", l["element"].as_str().unwrap()));
        let max = l["max_m"].as_f64().unwrap();
        for r in rows.iter().filter(|r| r[feas] == "true") {
            assert!(r[c].parse::<f64>().unwrap().abs() <= max * (1.0 + 1e-6));
        }
    }
}

#[test]
fn result_does_not_depend_on_threads() {
    let run = |threads: &str| {
        let path = tmp(&format!("threads{threads}.csv"));
        json(&[
            "sweep",
            "case2-21",
            "--samples",
            "5000",
            "--seed",
            "9",
            "--input",
            "displacement:0.005",
            "--threads",
            threads,
            "--csv",
            &path,
            "--json",
            "--quiet",
        ]);
        std::fs::read_to_string(&path).unwrap()
    };
    let one = run("1");
    assert_eq!(one, run("2"));
    assert_eq!(one, run("3"));
}

#[test]
fn grid_reaches_the_bounds_and_multiplies_levels() {
    let path = tmp("grid.csv");
    let out = json(&[
        "sweep",
        "case2-21",
        "--vary",
        "K_cv1=5000:50000:4",
        "--vary",
        "C_cv1=100:1000:3",
        "--unconstrained",
        "--csv",
        &path,
        "--json",
        "--quiet",
    ]);
    assert_eq!(out["design"], "grid");
    assert_eq!(out["evaluations"], 12);
    let text = std::fs::read_to_string(&path).unwrap();
    let vals: Vec<(f64, f64)> = text
        .lines()
        .skip(1)
        .map(|l| {
            let c: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (c[1], c[2])
        })
        .collect();
    assert_eq!(vals[0], (5000.0, 100.0));
    assert_eq!(vals[11], (50000.0, 1000.0));
    // Log spacing: the ratio between neighbouring levels is constant, (50000/5000)^(1/3).
    let r = (vals[1].0 / vals[0].0, 10f64.powf(1.0 / 3.0));
    assert!((r.0 - r.1).abs() < 1e-12);
    assert!((vals[4].1 / vals[0].1 - 10f64.sqrt()).abs() < 1e-12);
}

#[test]
fn seeded_lhs_repeats_and_differs_by_seed() {
    let best = |seed: &str| {
        json(&[
            "sweep",
            "case2-21",
            "--samples",
            "400",
            "--seed",
            seed,
            "--json",
            "--quiet",
        ])["best"]["objective_w"]
            .clone()
    };
    assert_eq!(best("4"), best("4"));
    assert_ne!(best("4"), best("5"));
}

/// The contract of issue 26: a sweep is constrained by default (its best design meets the
/// spec's sag and travel limits, `feasible` counts the designs that do); `--unconstrained`
/// checks no limit and then says so, never "feasible".
#[test]
fn constrained_by_default_and_unconstrained_says_so() {
    fn run<'a>(extra: &[&'a str]) -> Vec<&'a str> {
        let mut a = vec![
            "sweep",
            "case3-21",
            "--samples",
            "400",
            "--input",
            "acceleration:1",
            "--weighted",
            "--quiet",
        ];
        a.extend(extra);
        a
    }
    let c = json(&run(&["--json"]));
    assert_eq!(c["constrained"], true);
    let feasible = c["feasible"].as_u64().unwrap();
    assert!(
        feasible > 0 && feasible < 400,
        "{feasible} of 400 within the limits"
    );
    assert_eq!(c["best"]["feasible"], true);
    assert_eq!(json(&run(&["--constrained", "--json"]))["best"], c["best"]);
    let u = json(&run(&["--unconstrained", "--json"]));
    assert_eq!(u["constrained"], false);
    assert!(u.get("feasible").is_none(), "{u}");
    assert!(u["best"]["objective_w"].as_f64() <= c["best"]["objective_w"].as_f64());
    let (ok, text, _) = seatdyn(&run(&["--unconstrained"]));
    assert!(
        ok && text.contains("unconstrained") && !text.contains("feasible"),
        "{text}"
    );
    let (ok, text, _) = seatdyn(&run(&[]));
    assert!(
        ok && text.contains("within the sag and travel limits"),
        "{text}"
    );
}

#[test]
fn bad_options_get_clear_errors() {
    for (args, needle) in [
        (vec!["--samples", "0"], "--samples"),
        (vec!["--design", "halton"], "--design"),
        (
            vec!["--design", "lhs", "--vary", "K_cv1=5000:50000:4"],
            "grid levels",
        ),
        (vec!["--vary", "K_cv1=5000:50000:0"], "--vary K_cv1"),
        (vec!["--objective", "travel"], "--objective"),
        (vec!["--vary", "K_cv1=50000:5000"], "--vary"),
        (
            vec!["--unconstrained", "--limit", "cushion.cv1:static=10"],
            "--unconstrained",
        ),
        (vec!["--input", "acceleration:-1"], "--input"),
        (vec!["--samples", "4294967296"], "Latin hypercube"),
        (
            vec!["--samples", "4294967297", "--design", "sobol"],
            "--samples",
        ),
        (vec!["--threads", "100000"], "--threads"),
        (vec!["--vary", "m1=10:100"], "stiffness and damping"),
        (vec!["--csv", "/nonexistent-dir/x.csv"], "--csv"),
    ] {
        let mut a = vec!["sweep", "case2-21", "--quiet"];
        a.extend(args.iter());
        let (ok, _, err) = seatdyn(&a);
        assert!(!ok, "{a:?} should fail");
        assert!(err.contains(needle), "{a:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

/// Issue 26: `--csv` is a flag here as everywhere (every design on stdout), the file is
/// `--out FILE` (written whole), and the old `--csv FILE` still writes the file with a
/// one-line deprecation note. All three spellings give the same rows.
#[test]
fn csv_is_a_flag_out_is_the_file_and_the_old_spelling_still_works() {
    let base = ["sweep", "case2-21", "--samples", "300", "--quiet"];
    let with = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        seatdyn(&a)
    };
    // The flag: the CSV alone on stdout, a header and one row per design.
    let (ok, stdout, err) = with(&["--csv"]);
    assert!(ok, "{err}");
    let lines: Vec<&str> = stdout.lines().collect();
    assert!(lines[0].starts_with("index,"), "{}", lines[0]);
    assert_eq!(lines.len(), 301, "a header and 300 designs");
    assert!(lines[1..]
        .iter()
        .enumerate()
        .all(|(i, l)| l.starts_with(&format!("{i},"))));
    // --out FILE: the same rows in the file, the summary (JSON) on stdout naming it.
    let path = tmp("out.csv");
    let (ok, js, err) = with(&["--out", &path, "--json"]);
    assert!(ok, "{err}");
    assert!(!err.contains("deprecated"), "{err}");
    let doc: Value = serde_json::from_str(&js).unwrap();
    assert_eq!(doc["csv"], path.as_str());
    assert_eq!(std::fs::read_to_string(&path).unwrap(), stdout);
    // The old spelling: the same file, and a one-line note on stderr.
    let old = tmp("old.csv");
    let (ok, _, err) = with(&["--csv", &old, "--json"]);
    assert!(ok, "{err}");
    assert_eq!(
        err.lines().filter(|l| l.contains("deprecated")).count(),
        1,
        "{err}"
    );
    assert!(err.contains(&format!("--out {old}")), "{err}");
    assert_eq!(std::fs::read_to_string(&old).unwrap(), stdout);
    // Both at once, or the CSV and the JSON both on stdout, are refused by name.
    for bad in [vec!["--csv", "--json"], vec!["--csv", "--out", &path]] {
        let (ok, _, err) = with(&bad);
        assert!(!ok, "{bad:?}");
        assert!(err.contains("--csv"), "{bad:?}: {err}");
    }
    // A file that cannot be written is named by the option that named it.
    let (ok, _, err) = with(&["--out", "/nonexistent-dir/x.csv"]);
    assert!(!ok && err.contains("--out"), "{err}");
}
