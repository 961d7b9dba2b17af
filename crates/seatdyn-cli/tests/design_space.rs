//! `seatdyn optimize --pareto` and the robust optimisation over occupants and inputs:
//! every reported number re-evaluated by `seatdyn power --param`, the front checked for
//! non-dominance and the limits, and the occupant scaling checked against statics.

use crate::common;
use common::{json, seatdyn};
use serde_json::Value;

fn power_of(model: &str, params: &[(String, f64)], input: &str) -> f64 {
    power_json(model, params, &["--input", input])["total_w"]
        .as_f64()
        .unwrap()
}

/// `seatdyn power MODEL --param … ARGS --weighted --json`.
fn power_json(model: &str, params: &[(String, f64)], extra: &[&str]) -> Value {
    let mut args: Vec<String> = vec!["power".into(), model.into()];
    for (k, v) in params {
        args.push("--param".into());
        args.push(format!("{k}={v}"));
    }
    args.extend(extra.iter().map(|s| s.to_string()));
    args.extend(["--weighted", "--json"].map(String::from));
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    json(&a)
}

fn pairs(v: &Value) -> Vec<(String, f64)> {
    v.as_object()
        .unwrap()
        .iter()
        .map(|(k, x)| (k.clone(), x.as_f64().unwrap()))
        .collect()
}

/// The largest |deflection| / limit over the limits of one kind.
fn use_of(point: &Value, limits: &[Value], kind: &str, key: &str) -> f64 {
    limits
        .iter()
        .filter(|l| l["kind"] == kind)
        .map(|l| {
            point[key][l["element"].as_str().unwrap()]
                .as_f64()
                .unwrap()
                .abs()
                / l["max_m"].as_f64().unwrap()
        })
        .fold(0.0, f64::max)
}

#[test]
fn pareto_front_is_honest_non_dominated_and_within_limits() {
    let out = json(&[
        "optimize",
        "case3-21",
        "--input",
        "acceleration:1",
        "--pareto",
        "--pareto-levels",
        "2",
        "--json",
        "--quiet",
    ]);
    let front = out["front"].as_array().unwrap();
    let limits = out["limits"].as_array().unwrap();
    assert!(front.len() >= 2, "a trade-off, not one point: {front:?}");
    let mut objs = Vec::new();
    for p in front {
        let params = pairs(&p["params"]);
        assert_eq!(params.len(), 12);
        let w = p["objective_w"].as_f64().unwrap();
        assert_eq!(power_of("case3-21", &params, "acceleration:1"), w);
        // Uses recomputed from the reported deflections and limits.
        let s = use_of(p, limits, "static", "static_deflection_m");
        let t = use_of(p, limits, "travel", "travel_m");
        assert!((s - p["sag_use"].as_f64().unwrap()).abs() < 1e-12);
        assert!((t - p["travel_use"].as_f64().unwrap()).abs() < 1e-12);
        assert!(s <= 1.0 + 1e-6 && t <= 1.0 + 1e-6, "within the full limits");
        objs.push([w, s, t]);
    }
    for a in &objs {
        for b in &objs {
            let dominates =
                b.iter().zip(a).all(|(x, y)| x <= y) && b.iter().zip(a).any(|(x, y)| x < y);
            assert!(!dominates, "{b:?} dominates {a:?}");
        }
    }
    // The front's cheapest seat is the optimum within the full limits: the same as plain
    // `optimize` within the optimiser's reproducibility (0.1 %, docs/optimisation.md; the
    // front's runs evaluate by the fixed-size kernel, whose last bits differ).
    let single = json(&[
        "optimize",
        "case3-21",
        "--input",
        "acceleration:1",
        "--json",
        "--quiet",
    ]);
    let best = objs.iter().map(|o| o[0]).fold(f64::INFINITY, f64::min);
    let single = single["objective_w"].as_f64().unwrap();
    assert!(best <= single * (1.0 + 1e-3), "{best} vs {single}");
}

#[test]
fn pareto_needs_limits() {
    let (ok, _, err) = seatdyn(&[
        "optimize",
        "case3-21",
        "--input",
        "acceleration:1",
        "--pareto",
        "--unconstrained",
        "--quiet",
    ]);
    assert!(!ok && err.contains("--pareto"), "{err}");
    let (ok, _, err) = seatdyn(&["optimize", "case3-21", "--pareto", "--pareto-levels", "0"]);
    assert!(!ok && err.contains("--pareto-levels"), "{err}");
}

#[test]
fn robust_over_occupants_is_honest_and_scales_the_occupant() {
    let out = json(&[
        "optimize",
        "case3-21",
        "--input",
        "acceleration:1",
        "--occupants",
        "p5,p50,p95",
        "--generations",
        "60",
        "--json",
        "--quiet",
    ]);
    let cases = out["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 3);
    // ISO 7096 light and heavy test persons' midpoints; p50 is the thesis occupant, whose
    // five masses (model-spec/parts/human.yaml) add to 20.3 + 11 + 19.87 + 7.25 + 12.9 kg.
    let kg: Vec<f64> = cases
        .iter()
        .map(|c| c["occupant_mass_kg"].as_f64().unwrap())
        .collect();
    assert!((kg[0] - 53.5).abs() < 1e-9 && (kg[2] - 100.5).abs() < 1e-9);
    assert!((kg[1] - 71.32).abs() < 1e-9);
    let design = pairs(&out["params"]);
    let mut powers = Vec::new();
    for c in cases {
        let mut params = pairs(&c["param_overrides"]);
        params.extend(design.iter().cloned());
        let w = c["objective_w"].as_f64().unwrap();
        assert_eq!(power_of("case3-21", &params, "acceleration:1"), w);
        assert_eq!(c["feasible"], true);
        powers.push(w);
    }
    assert_eq!(
        out["objective_w"].as_f64().unwrap(),
        powers.iter().copied().fold(0.0, f64::max)
    );
    // Statics are linear in the load: with the seat's masses fixed and the occupant's
    // scaled by s, every element's sag is affine in s.
    let s: Vec<f64> = cases
        .iter()
        .map(|c| c["mass_factor"].as_f64().unwrap())
        .collect();
    for (el, _) in pairs(&cases[0]["static_deflection_m"]) {
        let d: Vec<f64> = cases
            .iter()
            .map(|c| c["static_deflection_m"][&el].as_f64().unwrap())
            .collect();
        let (k1, k2) = ((d[1] - d[0]) / (s[1] - s[0]), (d[2] - d[1]) / (s[2] - s[1]));
        assert!(
            (k1 - k2).abs() <= 1e-9 * k1.abs().max(1e-6),
            "{el}: {k1} vs {k2}"
        );
    }
}

#[test]
fn robust_mean_over_inputs_is_the_weighted_mean() {
    let out = json(&[
        "optimize",
        "case2-21",
        "--input",
        "acceleration:1",
        "--also-input",
        "displacement:0.005",
        "--robust",
        "mean",
        "--weights",
        "1,3",
        "--generations",
        "40",
        "--json",
        "--quiet",
    ]);
    let cases = out["cases"].as_array().unwrap();
    assert_eq!(cases.len(), 2);
    let design = pairs(&out["params"]);
    let w: Vec<f64> = cases
        .iter()
        .map(|c| {
            let v = c["objective_w"].as_f64().unwrap();
            assert_eq!(
                power_of("case2-21", &design, c["input"].as_str().unwrap()),
                v
            );
            v
        })
        .collect();
    let mean = (w[0] + 3.0 * w[1]) / 4.0;
    assert!((out["objective_w"].as_f64().unwrap() - mean).abs() <= 1e-12 * mean);
    for (args, needle) in [
        (vec!["--occupants", "p7"], "--occupants"),
        (vec!["--occupants", "p5", "--robust", "median"], "--robust"),
        (
            vec!["--also-input", "x", "--robust", "mean", "--weights", "1"],
            "--also-input",
        ),
        (
            vec![
                "--occupants",
                "p5,p95",
                "--robust",
                "mean",
                "--weights",
                "1",
            ],
            "--weights",
        ),
    ] {
        let mut a = vec!["optimize", "case2-21", "--quiet"];
        a.extend(args.iter());
        let (ok, _, err) = seatdyn(&a);
        assert!(!ok && err.contains(needle), "{a:?}: {err}");
    }
}

#[test]
fn robust_over_a_road_is_honest_and_limits_its_three_sigma_travel() {
    let robust_on_road = |travel_mm: &str, generations: &str| {
        json(&[
            "optimize",
            "case2-21",
            "--input",
            "acceleration:1",
            "--also-road",
            "C:60",
            "--occupants",
            "p5,p95",
            "--limit",
            &format!("cushion.cv1:travel={travel_mm}"),
            "--generations",
            generations,
            "--json",
            "--quiet",
        ])
    };
    let out = robust_on_road("6", "40");
    let cases = out["cases"].as_array().unwrap();
    // occupants × (input, road), the excitations varying fastest.
    let inputs: Vec<&str> = cases.iter().map(|c| c["input"].as_str().unwrap()).collect();
    assert_eq!(
        inputs,
        ["acceleration:1", "road:C:60", "acceleration:1", "road:C:60"]
    );
    let design = pairs(&out["params"]);
    let mut powers = Vec::new();
    for c in cases {
        let mut params = pairs(&c["param_overrides"]);
        params.extend(design.iter().cloned());
        let w = c["objective_w"].as_f64().unwrap();
        let road = c["input"] == "road:C:60";
        let again = if road {
            // The road case's number is `power --spectrum`'s, re-evaluated.
            power_json(
                "case2-21",
                &params,
                &["--spectrum", "road:C:60", "--axis", "z"],
            )["mean_power_w"]
                .as_f64()
                .unwrap()
        } else {
            power_of("case2-21", &params, "acceleration:1")
        };
        assert_eq!(again, w, "{}", c["input"]);
        let stat = c["travel_statistic"].as_str().unwrap();
        assert_eq!(stat, if road { "3 sigma" } else { "peak" });
        let t = c["travel_m"]["cushion.cv1"].as_f64().unwrap();
        // Within the limit to the optimiser's feasibility tolerance (FEASIBLE = 1e-6 relative).
        assert!(t > 0.0 && t <= 0.006 * (1.0 + 1e-6), "{t}");
        assert_eq!(c["feasible"], true);
        powers.push(w);
    }
    assert_eq!(
        out["objective_w"].as_f64().unwrap(),
        powers.iter().copied().fold(0.0, f64::max)
    );
    // A road's 3σ cushion travel (about 3.6 and 5.2 mm here) cannot be kept within 2 mm by
    // these bounds: said, not hidden.
    let tight = robust_on_road("2", "20");
    assert_eq!(tight["feasible"], false);
    assert!(tight["cases"]
        .as_array()
        .unwrap()
        .iter()
        .any(|c| c["input"] == "road:C:60"
            && c["feasible"] == false
            && c["travel_m"]["cushion.cv1"].as_f64().unwrap() > 0.002));
    for (args, needle) in [
        (vec!["case2-21", "--also-road", "Q:60"], "--also-road Q:60"),
        (vec!["case2-21", "--also-road", "C:900"], "speed"),
        (
            vec![
                "model-spec/examples/half-car-seat.yaml",
                "--also-road",
                "C:60",
            ],
            "declares its own inputs",
        ),
        (
            vec![
                "case2-21",
                "--also-road",
                "C:60",
                "--robust",
                "mean",
                "--weights",
                "1",
            ],
            "occupants × inputs and roads",
        ),
    ] {
        let mut a = vec!["optimize"];
        a.extend(args.iter());
        a.push("--quiet");
        let (ok, _, err) = seatdyn(&a);
        assert!(!ok && err.contains(needle), "{a:?}: {err}");
    }
}
