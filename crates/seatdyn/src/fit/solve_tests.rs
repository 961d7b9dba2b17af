//! The fit on synthetic truth: curves computed from a model with known parameters (the
//! forward model is checked against `biodynamic` and finite differences in `response`),
//! exact or with seeded Gaussian noise.

use super::*;
use crate::fit::{Quantity, Target};
use crate::optimize::Rng;
use crate::C64;

/// A standard normal deviate (Box–Muller) from the seeded generator.
fn normal(rng: &mut Rng) -> f64 {
    let u1 = rng.uniform().max(1e-300);
    let u2 = rng.uniform();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

fn grid(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 0.5 * (40.0_f64).powf(i as f64 / (n - 1) as f64))
        .collect()
}

/// The curve of `q` at `p`, with complex noise of relative standard deviation `noise`
/// on each of the real and imaginary parts (and that deviation as the target's `sd`).
fn synthetic(d: &ModelDescription, p: &[f64], q: Quantity, noise: f64, seed: u64) -> Weighted {
    let f = grid(200);
    let h = Probe::new(d, q).unwrap().response(p, &f).unwrap();
    let mut rng = Rng::new(seed);
    let value: Vec<C64> = h
        .iter()
        .map(|z| z + C64::new(normal(&mut rng), normal(&mut rng)) * (noise * z.norm()))
        .collect();
    let sd = (noise > 0.0).then(|| h.iter().map(|z| noise * z.norm()).collect());
    Weighted {
        target: Target {
            name: format!("{q:?}"),
            quantity: q,
            freq_hz: f,
            value,
            has_phase: true,
            sd,
        },
        weight: 1.0,
    }
}

pub(crate) const TWELVE: [&str; 12] = [
    "K_v1", "K_v2", "K_2", "K_3", "K_4", "K_v5", "C_v1", "C_v2", "C_2", "C_3", "C_4", "C_v5",
];

/// The truth: the model's values of `names` scaled by alternating 1.4 and 0.7.
fn truth(d: &ModelDescription, names: &[&str]) -> (Vec<f64>, Vec<Variable>) {
    let mut p = d.defaults();
    let vars = names
        .iter()
        .enumerate()
        .map(|(k, n)| {
            let i = d.param_index(n).unwrap();
            let v0 = p[i];
            p[i] *= if k % 2 == 0 { 1.4 } else { 0.7 };
            Variable {
                param: n.to_string(),
                lower: v0 / 10.0,
                upper: v0 * 10.0,
            }
        })
        .collect();
    (p, vars)
}

fn both(d: &ModelDescription, p: &[f64], noise: f64, seed: u64) -> [Weighted; 2] {
    [
        synthetic(d, p, Quantity::Stht { head_axis: 1 }, noise, seed),
        synthetic(d, p, Quantity::ApparentMass, noise, seed + 1),
    ]
}

fn run(d: &ModelDescription, t: &[Weighted], vars: &[Variable]) -> Fit {
    fit(d, &d.defaults(), t, vars, &Settings::default()).unwrap()
}

/// Student's t quantiles from the tables (e.g. Abramowitz & Stegun Table 26.10).
#[test]
fn t975_matches_tabulated_quantiles() {
    for (nu, t, tol) in [
        (5, 2.570_582, 3e-3),
        (10, 2.228_139, 2e-4),
        (30, 2.042_272, 1e-5),
        (120, 1.979_930, 1e-6),
    ] {
        assert!((t975(nu) - t).abs() < tol, "nu {nu}: {} vs {t}", t975(nu));
    }
}

/// Fitted to its own exact curves from the model's (wrong) values, the 14-DOF occupant
/// returns the twelve parameters that made them.
#[test]
fn a_model_fitted_to_its_own_exact_curve_returns_its_parameters() {
    let d = seatdyn_models::case1_21::description();
    let (p, vars) = truth(&d, &TWELVE);
    let f = run(&d, &both(&d, &p, 0.0, 1), &vars);
    for e in &f.estimates {
        let want = p[d.param_index(&e.name).unwrap()];
        assert!(
            (e.value / want - 1.0).abs() < 1e-6,
            "{}: {} vs {want}",
            e.name,
            e.value
        );
    }
    assert!(
        f.residual < 1e-20 && f.residual_before > 1e-3,
        "{} {}",
        f.residual,
        f.residual_before
    );
}

/// With 2 % noise every true value lies inside its 95 % interval, and the one the data
/// cannot see is flagged: the torso–pelvis spring K_3 (209 N/m here) sits in parallel
/// with C_3, whose impedance ω C_3 is 3.9 kN/m already at 0.5 Hz — twenty times more.
#[test]
fn two_percent_noise_is_recovered_inside_the_95_percent_intervals() {
    let d = seatdyn_models::case1_21::description();
    let (p, vars) = truth(&d, &TWELVE);
    let f = run(&d, &both(&d, &p, 0.02, 7), &vars);
    for e in &f.estimates {
        let want = p[d.param_index(&e.name).unwrap()];
        assert!(
            e.ci95[0] <= want && want <= e.ci95[1],
            "{}: {want} outside {:?}",
            e.name,
            e.ci95
        );
        assert_eq!(
            e.determined,
            e.name != "K_3",
            "{}: log sd {}",
            e.name,
            e.log_sd
        );
    }
    assert!(
        f.warnings
            .iter()
            .any(|w| w.starts_with("`K_3` is not determined")),
        "{:?}",
        f.warnings
    );
    // The residual is chi-square with m − n degrees of freedom: s² ≈ 1 within its spread.
    let s2 = f.residual / f.dof as f64;
    assert!(
        (s2 - 1.0).abs() < 4.0 * (2.0 / f.dof as f64).sqrt(),
        "s² = {s2}"
    );
    // Correlations are a correlation matrix.
    for (i, row) in f.correlation.iter().enumerate() {
        assert_eq!(row[i], 1.0);
        assert!(row.iter().all(|c| c.abs() <= 1.0));
    }
}

/// The interval of a determined parameter is proportional to the noise (s scales with it,
/// the Jacobian does not): four times the noise, four times the log-width.
#[test]
fn interval_width_scales_with_the_noise() {
    let d = seatdyn_models::case1_21::description();
    let (p, vars) = truth(&d, &TWELVE);
    let small = run(&d, &both(&d, &p, 0.0025, 11), &vars);
    let large = run(&d, &both(&d, &p, 0.01, 11), &vars);
    for (a, b) in small
        .estimates
        .iter()
        .zip(&large.estimates)
        .filter(|(a, b)| a.determined && b.determined)
    {
        let ratio = b.log_sd / a.log_sd;
        assert!((3.4..4.6).contains(&ratio), "{}: {ratio}", a.name);
    }
}

#[test]
fn the_same_seed_gives_the_same_fit() {
    let d = seatdyn_models::case1_21::description();
    let (p, vars) = truth(&d, &TWELVE[..4]);
    let t = both(&d, &p, 0.02, 3);
    let a = run(&d, &t, &vars);
    let b = run(&d, &t, &vars);
    assert_eq!(a.params, b.params);
    assert_eq!(a.evaluations, b.evaluations);
}

#[test]
fn bad_requests_are_refused_with_the_reason() {
    let d = seatdyn_models::case1_21::description();
    let (p, vars) = truth(&d, &TWELVE[..2]);
    let t = both(&d, &p, 0.0, 1);
    let err = |t: &[Weighted], v: &[Variable]| {
        fit(&d, &d.defaults(), t, v, &Settings::default())
            .unwrap_err()
            .to_string()
    };
    assert!(err(&t, &[]).contains("no parameter to vary"));
    let twice = [vars[0].clone(), vars[0].clone()];
    assert!(err(&t, &twice).contains("`K_v1` is given twice"));
    let bad = [Variable {
        upper: 1.0,
        ..vars[0].clone()
    }];
    assert!(err(&t, &bad).contains("0 < LO < HI"));
    let none = [Variable {
        param: "nope".into(),
        ..vars[0].clone()
    }];
    assert!(err(&t, &none).contains("has no parameter `nope`"));
    assert!(err(&[], &vars).contains("at least one target"));
    let mut short = t[0].clone();
    short.target.freq_hz.truncate(1);
    short.target.value.truncate(1);
    short.target.sd = None;
    let many: Vec<Variable> = truth(&d, &TWELVE[..3]).1;
    assert!(err(&[short], &many).contains("residuals for 3 parameters"));
}

/// A weight is a multiplicity: a target of weight 2 fits as the same target given twice.
#[test]
fn a_weight_of_two_is_the_target_counted_twice() {
    let d = seatdyn_models::case1_21::description();
    let (p, vars) = truth(&d, &TWELVE[..3]);
    let [stht, apms] = both(&d, &p, 0.02, 5);
    let s = Settings {
        generations: 0,
        ..Settings::default()
    };
    let heavy = Weighted {
        weight: 2.0,
        ..apms.clone()
    };
    let a = fit(&d, &d.defaults(), &[stht.clone(), heavy], &vars, &s).unwrap();
    let b = fit(&d, &d.defaults(), &[stht, apms.clone(), apms], &vars, &s).unwrap();
    assert!(
        (a.residual / b.residual - 1.0).abs() < 1e-9,
        "{} {}",
        a.residual,
        b.residual
    );
    for (x, y) in a.estimates.iter().zip(&b.estimates) {
        assert!(
            (x.value / y.value - 1.0).abs() < 1e-6,
            "{}: {} {}",
            x.name,
            x.value,
            y.value
        );
    }
}

/// The intervals are calibrated, not merely wide: over 20 seeded noise draws the 95 %
/// intervals of three well-determined parameters hold the truth about 95 % of the time
/// (binomial: 57 of 60 expected, fewer than 52 has probability below 1 %; these seeds: 58).
#[test]
fn the_95_percent_intervals_cover_the_truth_about_95_percent_of_the_time() {
    let d = seatdyn_models::case1_21::description();
    let (p, vars) = truth(&d, &["K_v2", "K_v5", "C_v5"]);
    let s = Settings {
        generations: 0,
        ..Settings::default()
    };
    let mut inside = 0;
    for seed in 0..20 {
        let f = fit(
            &d,
            &d.defaults(),
            &both(&d, &p, 0.02, 100 + 2 * seed),
            &vars,
            &s,
        )
        .unwrap();
        for e in &f.estimates {
            let want = p[d.param_index(&e.name).unwrap()];
            assert!(e.determined, "{}", e.name);
            inside += usize::from(e.ci95[0] <= want && want <= e.ci95[1]);
        }
    }
    assert!((52..=60).contains(&inside), "{inside} of 60 inside");
}

/// Strong correlations are named only between parameters the data determine (an
/// undetermined one is already warned about) and only beyond ±0.95.
#[test]
fn strongly_correlated_pairs_are_named() {
    let e = |name: &str, determined| Estimate {
        name: name.into(),
        value: 1.0,
        ci95: [0.5, 2.0],
        log_sd: 0.1,
        determined,
        at_bound: false,
    };
    let est = [e("a", true), e("b", true), e("c", false)];
    let rho = vec![
        vec![1.0, -0.97, 0.99],
        vec![-0.97, 1.0, 0.2],
        vec![0.99, 0.2, 1.0],
    ];
    let w = correlated(&est, &rho);
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(
        w[0].starts_with("`a` and `b` are correlated at -0.970"),
        "{w:?}"
    );
    let weak = vec![
        vec![1.0, 0.95, 0.0],
        vec![0.95, 1.0, 0.0],
        vec![0.0, 0.0, 1.0],
    ];
    assert!(correlated(&est, &weak).is_empty());
}
