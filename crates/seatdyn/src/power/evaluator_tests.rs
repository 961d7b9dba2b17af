//! Tests of the fixed-size evaluator kernels against the general path.

use super::*;
use crate::power::{thesis_grid, Amplitude};

/// The fixed-size kernel's travel and power agree with the general path (the
/// reference: one dense factorisation per frequency) on a Case 3 seat away from the
/// defaults.
#[test]
fn fast_evaluation_matches_the_general_path() {
    let d = seatdyn_models::case3_21::description();
    let opts = PowerOptions {
        amplitude: Amplitude::Acceleration(1.0),
        weighted: true,
        ..Default::default()
    };
    let vars: Vec<usize> = d
        .design
        .iter()
        .map(|b| d.param_index(&b.param).unwrap())
        .collect();
    let ev = PowerEvaluator::new(&d, &d.defaults(), &vars, &thesis_grid(), &opts);
    assert!(ev.condensed_dofs() <= 8, "the fixed-size kernel applies");
    let x: Vec<f64> = d
        .design
        .iter()
        .map(|b| (b.lower * b.upper).sqrt())
        .collect();
    let (a, b) = (ev.evaluate(&x), ev.evaluate_fast(&x));
    assert!((a.power - b.power).abs() <= 1e-12 * a.power);
    for (s, t) in a.static_deflection.iter().zip(&b.static_deflection) {
        assert!((s - t).abs() <= 1e-12 * s.abs().max(1e-12), "{s} vs {t}");
    }
    for (s, t) in a.peak_travel.iter().zip(&b.peak_travel) {
        assert!((s - t).abs() <= 1e-12 * s.abs().max(1e-12), "{s} vs {t}");
    }
}
