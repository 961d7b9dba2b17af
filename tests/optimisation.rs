//! Seat optimisation (thesis chapter 5): reproducible, near the best a long multi-start
//! search finds, and physically constrained.

use seatdyn::design::{default_limits, optimize, SeatProblem};
use seatdyn::optimize::{Settings, FEASIBLE};
use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, PowerOptions};

fn problem(
    name: &str,
    amp: Amplitude,
    constrained: bool,
) -> (seatdyn_core::ModelDescription, SeatProblem) {
    let d = seatdyn_models::by_name(name).unwrap();
    let vars = seatdyn::design::declared_variables(&d);
    let opts = PowerOptions {
        weighted: true,
        amplitude: amp,
        ..Default::default()
    };
    let lim = if constrained {
        default_limits(&d, &vars)
    } else {
        vec![]
    };
    let p = SeatProblem::new(&d, &d.defaults(), vars, &thesis_grid(), &opts, lim).unwrap();
    (d, p)
}

const PROBLEMS: [(&str, Amplitude); 4] = [
    ("case2-21", Amplitude::Displacement(0.005)),
    ("case2-21", Amplitude::Acceleration(1.0)),
    ("case3-21", Amplitude::Displacement(0.005)),
    ("case3-21", Amplitude::Acceleration(1.0)),
];

#[test]
fn same_seed_same_result_bit_for_bit_whatever_the_threads() {
    let (_, p) = problem("case3-21", Amplitude::Acceleration(1.0), true);
    let a = optimize(
        &p,
        &Settings {
            seed: 42,
            threads: 1,
            ..Default::default()
        },
        &mut |_, _, _| {},
    );
    let b = optimize(
        &p,
        &Settings {
            seed: 42,
            threads: 2,
            ..Default::default()
        },
        &mut |_, _, _| {},
    );
    assert_eq!(a.values, b.values);
    assert_eq!(a.evaluation.power.to_bits(), b.evaluation.power.to_bits());
    let c = optimize(
        &p,
        &Settings {
            seed: 43,
            ..Default::default()
        },
        &mut |_, _, _| {},
    );
    assert_ne!(a.values, c.values, "a different seed explores differently");
}

#[test]
fn default_run_is_within_a_tenth_of_a_percent_of_a_multistart_reference() {
    for (name, amp) in PROBLEMS {
        for constrained in [true, false] {
            let (d, p) = problem(name, amp, constrained);
            let run = optimize(&p, &Settings::default(), &mut |_, _, _| {});
            assert!(run.violation <= FEASIBLE);
            // Reference: independent seeds, larger populations, longer runs.
            let mut best = f64::INFINITY;
            for seed in [101, 202] {
                let s = Settings {
                    seed,
                    population: 150,
                    max_generations: 1500,
                    tol: 1e-10,
                    ..Default::default()
                };
                let r = optimize(&p, &s, &mut |_, _, _| {});
                if r.violation <= FEASIBLE {
                    best = best.min(r.evaluation.power);
                }
            }
            let gap = (run.evaluation.power - best) / best;
            assert!(
                gap <= 1e-3,
                "{name} {amp:?} constrained={constrained}: {} vs reference {best}",
                run.evaluation.power
            );
            // Improves on the thesis's baseline seat, and the objective is the reference power.
            let mut params = d.defaults();
            for (v, x) in p.variables.iter().zip(&run.values) {
                params[d.param_index(&v.param).unwrap()] = *x;
            }
            let opts = PowerOptions {
                weighted: true,
                amplitude: amp,
                ..Default::default()
            };
            let reference = absorbed_power(&d, &params, &thesis_grid(), &opts).total();
            assert!((reference - run.evaluation.power).abs() <= 1e-9 * reference);
            let baseline = absorbed_power(&d, &d.defaults(), &thesis_grid(), &opts).total();
            assert!(reference < baseline);
        }
    }
}

#[test]
fn unconstrained_optimum_sags_beyond_the_limits_constrained_one_does_not() {
    for (name, amp) in PROBLEMS {
        let (_, free) = problem(name, amp, false);
        let (_, limited) = problem(name, amp, true);
        let u = optimize(&free, &Settings::default(), &mut |_, _, _| {});
        let c = optimize(&limited, &Settings::default(), &mut |_, _, _| {});
        // Judge the unconstrained design by the limits it ignored.
        let (_, v_u) = limited.assess(&u.values);
        let (_, v_c) = limited.assess(&c.values);
        assert!(
            v_u > 0.01,
            "{name} {amp:?}: unconstrained optimum meets every limit ({v_u})"
        );
        assert!(v_c <= FEASIBLE);
        assert!(
            u.evaluation.power <= c.evaluation.power * (1.0 + 1e-9),
            "limits cannot lower the optimum"
        );
    }
}

/// The design variables declared in the thesis model specs are the thesis's Tables 5.1
/// (Case 2) and 5.2 (Case 3), in the printed order, with the printed bounds — checked
/// against the independent transcription in `tests/fixtures/tables.yaml`.
#[test]
fn thesis_models_declare_the_printed_search_bounds() {
    let tables: serde_json::Value = {
        let node = marked_yaml::parse_yaml(0, seatdyn_suite::fixture("tables.yaml")).unwrap();
        yaml_to_json(&node)
    };
    for (table, models) in [
        ("table_5_1", ["case2-21", "case2-0"]),
        ("table_5_2", ["case3-21", "case3-0"]),
    ] {
        let rows = tables[table]["rows"].as_array().unwrap();
        for m in models {
            let d = seatdyn_models::by_name(m).unwrap();
            assert_eq!(d.design.len(), rows.len(), "{m}");
            for (b, r) in d.design.iter().zip(rows) {
                // The print writes stiffnesses with a lower-case k (k_ch1 = K_ch1).
                let printed = r["parameter"].as_str().unwrap().replacen('k', "K", 1);
                assert_eq!(b.param, printed, "{m}");
                assert_eq!(b.lower, r["lower_bound"].as_f64().unwrap(), "{m} {printed}");
                assert_eq!(b.upper, r["upper_bound"].as_f64().unwrap(), "{m} {printed}");
            }
        }
    }
    for m in ["case1-21", "case1-0"] {
        assert!(seatdyn_models::by_name(m).unwrap().design.is_empty());
    }
}

fn yaml_to_json(n: &marked_yaml::Node) -> serde_json::Value {
    use marked_yaml::Node;
    match n {
        Node::Scalar(s) => {
            let t = s.as_str();
            t.parse::<f64>()
                .map(serde_json::Value::from)
                .unwrap_or_else(|_| serde_json::Value::from(t))
        }
        Node::Sequence(v) => v.iter().map(yaml_to_json).collect(),
        Node::Mapping(m) => m
            .iter()
            .map(|(k, v)| (k.as_str().to_string(), yaml_to_json(v)))
            .collect::<serde_json::Map<_, _>>()
            .into(),
    }
}
