//! Tests of the evaluator kernels: the lane kernel against direct solves of the whole model, the fast path against the general one.

use super::*;
use crate::power::{thesis_grid, Amplitude};
use crate::system::C64;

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

/// The reference the lane kernel is held to, computed differently: no condensation and no
/// lanes, one dense complex LU of the whole model's `K − ω²M + iωC` per frequency and input
/// (`LinearSystem::solve`), each counted damper's `½ c ω² |Δ|² |W|² A²` summed, and the
/// travel `max |Δ| A` of every varying element. Returns (power, travel).
fn direct_reference(
    d: &ModelDescription,
    p: &[f64],
    vars: &[usize],
    grid: &[f64],
    opts: &PowerOptions,
) -> (f64, Vec<f64>) {
    let rigid = d.rigid_axes();
    let sys = LinearSystem::new(&rigid, p);
    let varies = |e: &Element| {
        [e.stiffness(), e.damping()]
            .iter()
            .flatten()
            .any(|i| vars.contains(i))
    };
    let varying: Vec<&Element> = rigid.elements.iter().filter(|e| varies(e)).collect();
    let mut travel = vec![0.0f64; varying.len()];
    let mut power = 0.0;
    for &f in grid {
        let w = 2.0 * PI * f;
        let amp = opts.amplitude.displacement(w);
        for u in unit_inputs(opts) {
            let q = sys.solve(w, &u).expect("a regular system");
            for e in rigid.elements.iter().filter(|e| opts.dampers.selects(e)) {
                let c = p[e.damping().unwrap()];
                let delta = crate::power::element_delta(e, q.as_slice(), &u);
                let wsq = weight_squared(class_of(opts, e), f);
                power += 0.5 * c * w * w * delta.norm_sqr() * wsq * amp * amp;
            }
            for (t, e) in travel.iter_mut().zip(&varying) {
                let delta = crate::power::element_delta(e, q.as_slice(), &u);
                *t = t.max(delta.norm() * amp);
            }
        }
    }
    (power, travel)
}

/// A small deterministic generator (xorshift64*) for random designs.
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Every lane kernel this processor can run, by name.
fn lane_kernels(ev: &PowerEvaluator, p: &[f64]) -> Vec<(&'static str, f64, Vec<f64>)> {
    let nt = ev.var_elems.len();
    let mut out = Vec::new();
    let mut t = vec![0.0; nt];
    out.push(("portable", ev.total_lanes_portable(p, Some(&mut t)), t));
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx512f") {
        let mut t = vec![0.0; nt];
        // SAFETY: AVX-512F is present (checked just above).
        let pw = unsafe { ev.total_lanes_avx512(p, Some(&mut t)) };
        out.push(("avx512", pw, t));
    }
    #[cfg(target_arch = "x86_64")]
    if std::is_x86_feature_detected!("avx2") {
        let mut t = vec![0.0; nt];
        // SAFETY: AVX2 is present (checked just above).
        let pw = unsafe { ev.total_lanes_avx2(p, Some(&mut t)) };
        out.push(("avx2", pw, t));
    }
    let mut t = vec![0.0; nt];
    out.push(("dispatch", ev.dispatch(p, Some(&mut t)), t));
    out
}

/// Asserts that every lane kernel's power and travel agree with [`direct_reference`] to
/// 1e-9 relative; returns the largest relative difference seen.
fn check_lanes(ev: &PowerEvaluator, reference: &(f64, Vec<f64>), p: &[f64], what: &str) -> f64 {
    let (power, travel) = reference;
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
    let mut worst = rel(ev.total_lanes(p, None), *power);
    for (name, pw, t) in lane_kernels(ev, p) {
        worst = worst.max(rel(pw, *power));
        assert!(
            rel(pw, *power) <= 1e-9,
            "{what} {name}: {pw:e} vs {power:e}"
        );
        assert_eq!(t.len(), travel.len());
        for (a, b) in t.iter().zip(travel) {
            worst = worst.max(rel(*a, *b));
            assert!(rel(*a, *b) <= 1e-9, "{what} {name} travel: {a:e} vs {b:e}");
        }
    }
    worst
}

/// The lane kernel agrees with the direct full-model reference over many random designs
/// (parameters log-uniform over two decades either side of the defaults, so the pivots
/// differ between frequencies), several condensed sizes (prefixes of the seat parameters
/// of several models), grids whose length is not a multiple of the lane count, one and
/// two inputs, weighted and unweighted.
#[test]
fn lane_kernel_agrees_with_direct_solves_of_the_whole_model() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut sizes = std::collections::BTreeSet::new();
    let mut worst = 0.0f64;
    let grids: [Vec<f64>; 3] = [
        thesis_grid(),
        (1..=7).map(|i| 0.7 * f64::from(i)).collect(),
        (0..23).map(|i| 0.5 + 1.3 * f64::from(i)).collect(),
    ];
    let options = [
        PowerOptions {
            amplitude: Amplitude::Acceleration(1.0),
            weighted: true,
            ..Default::default()
        },
        PowerOptions {
            combination: crate::power::Combination::Coherent { phase_rad: 0.3 },
            ..Default::default()
        },
    ];
    use seatdyn_models as models;
    let shipped = [
        models::case3_21::description(),
        models::case2_0::description(),
        models::allen2_suspension::description(),
        models::suggs3_cushions::description(),
    ];
    for (name, d) in shipped.into_iter().enumerate() {
        let base = d.defaults();
        let seat = crate::design::seat_parameters(&d);
        for len in 1..=seat.len() {
            let vars = &seat[..len];
            for (g, grid) in grids.iter().enumerate() {
                let opts = &options[(len + g) % 2];
                let ev = PowerEvaluator::new(&d, &base, vars, grid, opts);
                sizes.insert(ev.condensed_dofs());
                for trial in 0..8 {
                    let mut p = base.clone();
                    for &i in vars {
                        p[i] = base[i] * 10f64.powf(4.0 * rng.unit() - 2.0);
                    }
                    let reference = direct_reference(&d, &p, vars, grid, opts);
                    let what = format!("{name} {len} vars grid {g} trial {trial}");
                    worst = worst.max(check_lanes(&ev, &reference, &p, &what));
                }
            }
        }
    }
    assert!(sizes.len() >= 4, "condensed sizes covered: {sizes:?}");
    assert!(worst > 0.0, "the comparison compared something");
}

/// A singular system at one frequency (a zero pivot) gives NaN power (which the optimiser
/// ranks last), never a panic, without spoiling the peak travel of the other lanes (`max`
/// skips NaN).
#[test]
fn lane_kernel_keeps_the_scalar_nan_path() {
    let d = seatdyn_models::case2_0::description();
    let base = d.defaults();
    let seat = crate::design::seat_parameters(&d);
    let opts = PowerOptions::default();
    let mut ev = PowerEvaluator::new(&d, &base, &seat, &thesis_grid(), &opts);
    // With the varying parameters at zero, frequency 6 Hz (lane 1 of block 1) sees only
    // its condensed fixed part, now zero: every pivot of its column 0 vanishes.
    for z in &mut ev.freqs[5].zred {
        *z = C64::new(0.0, 0.0);
    }
    ev.blocks = lanes::blocks(&ev.freqs);
    let mut p = base.clone();
    for &i in &seat {
        p[i] = 0.0;
    }
    for (name, pw, t) in lane_kernels(&ev, &p) {
        assert!(pw.is_nan(), "{name}: {pw}");
        assert!(t.iter().all(|t| t.is_finite() && *t > 0.0), "{name}: {t:?}");
    }
    assert!(ev.total_lanes(&p, None).is_nan());
}
