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
    (0..n).map(|i| 0.5 * (40.0_f64).powf(i as f64 / (n - 1) as f64)).collect()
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
            Variable { param: n.to_string(), lower: v0 / 10.0, upper: v0 * 10.0 }
        })
        .collect();
    (p, vars)
}

#[test]
fn explore() {
    let d = seatdyn_models::case1_21::description();
    let (p, vars) = truth(&d, &TWELVE);
    for noise in [0.0, 0.02] {
        let t = [
            synthetic(&d, &p, Quantity::Stht { head_axis: 1 }, noise, 7),
        ];
        let t0 = std::time::Instant::now();
        let mut f = fit(&d, &d.defaults(), &t, &vars, &Settings { generations: 0, ..Settings::default() }).unwrap();
        eprintln!("no DE {:?} {} {}", t0.elapsed(), f.residual, f.evaluations);
        let t0 = std::time::Instant::now();
        for g in [10, 20, 40] { let t0 = std::time::Instant::now(); f = fit(&d, &d.defaults(), &t, &vars, &Settings { generations: g, ..Settings::default() }).unwrap();
        eprintln!("DE {g} {:?} {} {}", t0.elapsed(), f.residual, f.evaluations); }
        eprintln!("noise {noise}: {:?} evals {} jac {} res {} before {}", t0.elapsed(), f.evaluations, f.jacobians, f.residual, f.residual_before);
        for e in &f.estimates {
            let i = d.param_index(&e.name).unwrap();
            eprintln!("  {} true {} fit {} ci {:?} sd {} det {} bound {}", e.name, p[i], e.value, e.ci95, e.log_sd, e.determined, e.at_bound);
        }
        for w in &f.warnings { eprintln!("  w: {w}"); }
    }
}
