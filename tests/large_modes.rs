//! `modes` of large models: the classical-damping path (poles mode by mode from the
//! undamped modes) against the general path (eigen-decomposition of the 2n state matrix),
//! its refusal of non-classical damping and of a repeated-frequency basis that does not
//! diagonalise C, and an overdamped classical chain against the roots' closed form.

use seatdyn::modes::{
    classical_poles, general_poles, modes, undamped_modes, DampedPole, UndampedMode,
};
use seatdyn::system::{LinearSystem, C64};
use seatdyn_core::ModelDescription;
use std::f64::consts::PI;

/// A chain spec as in tests/large_chain.rs: `chains` separate chains of `bodies` rigid
/// bodies, each body on a bushing to the previous one (the first to the floor), with
/// c/k = cr/kr = `ratio`; `odd` = (body, factor) scales the translational damping of that
/// one bushing (a non-classical C); the second chain's dampers are `second` times the
/// first's (C stays classical, chain by chain).
struct Chain {
    bodies: usize,
    chains: usize,
    ratio: f64,
    odd: Option<(usize, f64)>,
    second: f64,
}

impl Chain {
    fn spec(&self) -> String {
        let (k, kr) = (50_000.0, 500.0);
        let mut part = format!(
            "part: chain\nrole: occupant\nlength_unit: mm\nparameters:\n  m: {{value: 2, unit: kg}}\n  I: {{value: 0.01, unit: kg*m^2}}\n  k: {{value: {k}, unit: N/m}}\n  c: {{value: {}, unit: N*s/m}}\n  kr: {{value: {kr}, unit: N*m/rad}}\n  cr: {{value: {}, unit: N*m*s/rad}}\n",
            k * self.ratio,
            kr * self.ratio,
        );
        if let Some((_, factor)) = self.odd {
            part += &format!(
                "  c_odd: {{value: {}, unit: N*s/m}}\n",
                k * self.ratio * factor
            );
        }
        if self.chains > 1 {
            part += &format!(
                "  c2: {{value: {}, unit: N*s/m}}\n  cr2: {{value: {}, unit: N*m*s/rad}}\n",
                k * self.ratio * self.second,
                kr * self.ratio * self.second
            );
        }
        part += "bodies:\n";
        for ch in 0..self.chains {
            for i in 0..self.bodies {
                let z = 1000 * ch;
                part += &format!(
                    "  - {{name: b{ch}_{i}, mass: m, inertia: I, cg: [{}, {z}], points: {{j: [{}, {z}]}}}}\n",
                    100 * i,
                    100 * i as i64 - 50
                );
            }
        }
        part += "elements:\n";
        for ch in 0..self.chains {
            for i in 0..self.bodies {
                let to = if i == 0 {
                    "ground".to_string()
                } else {
                    format!("b{ch}_{}", i - 1)
                };
                let (c, cr) = if ch == 0 && self.odd.is_some_and(|o| o.0 == i) {
                    ("c_odd", "cr")
                } else if ch == 0 {
                    ("c", "cr")
                } else {
                    ("c2", "cr2")
                };
                part += &format!(
                    "  - bushing: {{name: e{ch}_{i}, at: b{ch}_{i}.j, to: {to}, k: k, c: {c}, kr: kr, cr: {cr}}}\n"
                );
            }
        }
        part
    }

    fn description(&self) -> ModelDescription {
        let part = self.spec();
        let model = "model: chain\ndescription: chain\nparts:\n  - file: chain-part.yaml\n";
        let read = |p: &std::path::Path| -> std::io::Result<String> {
            Ok(if p.ends_with("chain-part.yaml") {
                part.clone()
            } else {
                model.to_string()
            })
        };
        let m = seatdyn_spec::load_model_with(std::path::Path::new("chain.yaml"), &read)
            .expect("the chain loads");
        seatdyn_derive::derive(&m).expect("derives").description
    }
}

/// Largest pole modulus (the scale of the state matrix).
fn scale(p: &[DampedPole]) -> f64 {
    p.iter().map(|x| x.lambda.norm()).fold(0.0, f64::max)
}

/// All 2n poles: each reported pair as λ and λ̄, each real pole once.
fn all_poles(p: &[DampedPole]) -> Vec<C64> {
    p.iter()
        .flat_map(|x| {
            if x.real {
                vec![x.lambda]
            } else {
                vec![x.lambda, x.lambda.conj()]
            }
        })
        .collect()
}

/// Each pole of `a` against the nearest unused pole of `b`: the largest distance relative
/// to the bound `1e-9|λ| + 10 ε s²/|λ|` (s the largest pole modulus), ≤ 1 when the paths
/// agree. The second term is the rounding both paths share: ω² is an eigenvalue of a
/// matrix of norm ≈ s² and comes out of any backward-stable solver (symmetric or Schur)
/// with an absolute error of a few ε s², so `δλ ≈ δ(ω²)/(2ω)`, which dominates for the
/// slowest poles. Real poles (ζ = 1 or more) may belong to a near-critical mode, a nearly
/// double root that a perturbation δ of ω² splits by `2√δ` (into a pair or two real
/// roots): they get `2√(10 ε s²)` on top.
fn worst_mismatch(a: &[DampedPole], b: &[DampedPole]) -> f64 {
    worst_mismatch_values(&all_poles(a), &all_poles(b))
}

/// [`worst_mismatch`] on the full lists of 2n poles.
fn worst_mismatch_values(a: &[C64], b: &[C64]) -> f64 {
    assert_eq!(a.len(), b.len(), "pole counts");
    let s = b.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let mut used = vec![false; b.len()];
    let mut worst = 0.0_f64;
    for p in a {
        let (j, d) = b
            .iter()
            .enumerate()
            .filter(|(j, _)| !used[*j])
            .map(|(j, q)| (j, (q - p).norm()))
            .min_by(|x, y| x.1.total_cmp(&y.1))
            .unwrap();
        used[j] = true;
        let rounding = 10.0 * f64::EPSILON * s * s;
        let split = if p.im.abs() <= 2.0 * rounding.sqrt() {
            2.0 * rounding.sqrt()
        } else {
            0.0
        };
        let bound = 1e-9 * p.norm() + rounding / p.norm() + split;
        worst = worst.max(d / bound);
    }
    worst
}

/// The 600-DOF chain of the issue (C = 0.002 K): the classical path is taken and its poles
/// equal the general path's to 1e-9 relative; every mode has a pair (no overdamping at
/// c/k = 0.002 below ω = 1000 rad/s).
#[test]
fn classical_chain_matches_the_general_path() {
    let d = Chain {
        bodies: 200,
        chains: 1,
        ratio: 0.002,
        odd: None,
        second: 1.0,
    }
    .description();
    let sys = LinearSystem::new(&d, &d.defaults());
    let undamped = undamped_modes(&sys);
    let fast = classical_poles(&sys, &undamped).expect("C = 0.002 K is classical");
    assert_eq!(fast.len(), 600);
    assert!(fast.iter().all(|p| !p.real));
    let reference = general_poles(&sys);
    let worst = worst_mismatch(&fast, &reference);
    assert!(worst <= 1.0, "worst relative pole difference {worst:e}");
    // ζ = c̃/(2ω) = 0.001 ω for C = 0.002 K, mode by mode, up to the rounding of
    // c̃ = φᵀCφ (a few ε‖C̃‖, ‖C̃‖ ≈ 0.002 s²) over 2ω.
    let s = scale(&fast);
    for p in &fast {
        let w = 2.0 * PI * p.freq_hz;
        let rounding = 10.0 * f64::EPSILON * 0.002 * s * s / (2.0 * w);
        assert!(
            (p.zeta - 0.001 * w).abs() <= 1e-9 * p.zeta + rounding,
            "{p:?}"
        );
    }
    // `modes` takes the same poles.
    let m = modes(&d, &d.defaults());
    assert_eq!(m.damped.len(), fast.len());
    assert!(m
        .damped
        .iter()
        .zip(&fast)
        .all(|(a, b)| a.lambda == b.lambda));
}

/// One bushing's damping doubled: Φ no longer diagonalises C, the classical path refuses,
/// and `modes` (general path) still satisfies the quadratic eigenproblem.
#[test]
fn non_classical_chain_takes_the_general_path() {
    let d = Chain {
        bodies: 200,
        chains: 1,
        ratio: 0.002,
        odd: Some((37, 2.0)),
        second: 1.0,
    }
    .description();
    let sys = LinearSystem::new(&d, &d.defaults());
    let undamped = undamped_modes(&sys);
    assert!(classical_poles(&sys, &undamped).is_none());
    let m = modes(&d, &d.defaults());
    assert_eq!(m.damped.len(), 600);
    // The banded route (eigenvalues alone, shapes by inverse iteration) against the dense
    // route's poles (the Schur form with vectors of the same state matrix).
    let (reference, _) =
        seatdyn::schur_eigenvectors(&sys.state_space().a).expect("the QR iteration converges");
    let ours: Vec<C64> = all_poles(&m.damped);
    let worst = worst_mismatch_values(&ours, &reference);
    assert!(worst <= 1.0, "worst relative pole difference {worst:e}");
    // Each pole makes λ²M + λC + K singular: its smallest singular value relative to
    // the largest is at the rounding level.
    let s = scale(&m.damped);
    for p in m.damped.iter().step_by(37) {
        let l = p.lambda;
        let q = nalgebra::DMatrix::<C64>::from_fn(sys.n, sys.n, |i, j| {
            l * l * sys.m[(i, j)] + l * sys.c[(i, j)] + C64::new(sys.k[(i, j)], 0.0)
        });
        let sv = q.singular_values();
        let (smin, smax) = (sv.min(), sv.max());
        assert!(
            smin <= 1e-9 * smax * (1.0 + s / l.norm()),
            "{p:?}: {smin:e} / {smax:e}"
        );
    }
}

/// c/k = 10 (ζ = 5 ω): every mode above ω = 0.2 rad/s is overdamped; the two real poles
/// of each mode satisfy Vieta's relations (product ω², sum −c̃) to rounding, the slow one
/// included (a naive `(−b + √(b² − 4c))/2` would lose it), and they match the general path.
#[test]
fn overdamped_classical_chain_has_exact_real_poles() {
    let d = Chain {
        bodies: 40,
        chains: 1,
        ratio: 10.0,
        odd: None,
        second: 1.0,
    }
    .description();
    let sys = LinearSystem::new(&d, &d.defaults());
    assert!(sys.n >= seatdyn::frf::COST_AWARE_DOF);
    let undamped = undamped_modes(&sys);
    let fast = classical_poles(&sys, &undamped).expect("C = 10 K is classical");
    for u in &undamped {
        let w = 2.0 * PI * u.freq_hz;
        // The two real roots of λ² + 10 ω² λ + ω² (c̃ = 10 ω² for C = 10 K).
        let mine: Vec<f64> = fast
            .iter()
            .filter(|p| p.real)
            .map(|p| p.lambda.re)
            .collect();
        let (b, c) = (10.0 * w * w, w * w);
        if b * b <= 4.0 * c {
            continue;
        }
        let fast_root = -0.5 * (b + (b * b - 4.0 * c).sqrt());
        let slow_root = c / fast_root;
        for r in [fast_root, slow_root] {
            assert!(
                mine.iter().any(|x| (x - r).abs() <= 1e-9 * r.abs()),
                "{} Hz: {r} not among {mine:?}",
                u.freq_hz
            );
        }
        assert!(((fast_root * slow_root - c) / c).abs() < 1e-14);
    }
    assert!(fast.iter().filter(|p| p.real).count() > sys.n);
    // The general path (the large-matrix eigen path at this size; nalgebra's Schur does not
    // converge on this stiff state matrix) agrees.
    let worst = worst_mismatch(&fast, &general_poles(&sys));
    assert!(worst <= 1.0, "worst relative pole difference {worst:e}");
}

/// Two identical, uncoupled chains: every ω is double, and Φ is any basis of each
/// two-dimensional eigenspace. With the same c/k in both, C = αK and every basis
/// diagonalises it (the classical path must be taken and exact); with the second chain
/// damped twice as much, C is still classical chain by chain but a basis that mixes the
/// chains does not diagonalise it: the classical path either refuses or, having got the
/// separated basis, is exact. Never a wrong pole.
#[test]
fn repeated_frequencies_fall_back_or_stay_exact() {
    for second in [1.0, 2.0] {
        let d = Chain {
            bodies: 20,
            chains: 2,
            ratio: 0.01,
            odd: None,
            second,
        }
        .description();
        let sys = LinearSystem::new(&d, &d.defaults());
        assert_eq!(sys.n, 120);
        let undamped = undamped_modes(&sys);
        let reference = general_poles(&sys);
        let fast = classical_poles(&sys, &undamped);
        if second == 1.0 {
            assert!(fast.is_some(), "C = αK is classical in any basis");
        }
        if let Some(fast) = fast {
            let worst = worst_mismatch(&fast, &reference);
            assert!(worst <= 1.0, "second chain ×{second}: {worst:e}");
        }
        let m = modes(&d, &d.defaults());
        let worst = worst_mismatch(&m.damped, &reference);
        assert!(worst <= 1.0, "second chain ×{second}: {worst:e}");
    }
}

/// A double ω with a mode basis that mixes the two DOFs: M = I, K = I, C = diag(1, 2) is
/// classical in the basis e₁, e₂ but not in the 45° one (Φᵀ C Φ has off-diagonal −½), and
/// the classical path must refuse that basis rather than drop the coupling.
#[test]
fn a_mixed_basis_of_a_double_frequency_is_refused() {
    let eye = nalgebra::DMatrix::<f64>::identity(2, 2);
    let sys = LinearSystem {
        n: 2,
        m: eye.clone(),
        c: nalgebra::DMatrix::from_diagonal(&nalgebra::DVector::from_vec(vec![1.0, 2.0])),
        k: eye,
        fk: nalgebra::DMatrix::zeros(2, 1),
        fc: nalgebra::DMatrix::zeros(2, 1),
    };
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let mode = |a: f64, b: f64| UndampedMode {
        freq_hz: 1.0 / (2.0 * PI),
        shape: nalgebra::DVector::from_vec(vec![a, b]),
        dominant: 0,
        share: 0.5,
    };
    assert!(classical_poles(&sys, &[mode(h, h), mode(h, -h)]).is_none());
    // The separated basis is accepted, with the poles of λ² + c λ + 1 for c = 1 and 2
    // (c = 2: the critical double root −1).
    let p = classical_poles(&sys, &[mode(1.0, 0.0), mode(0.0, 1.0)]).unwrap();
    let under = C64::new(-0.5, 0.75_f64.sqrt());
    assert!(p.iter().any(|x| (x.lambda - under).norm() < 1e-15));
    assert_eq!(
        p.iter().filter(|x| x.real && x.lambda.re == -1.0).count(),
        2
    );
}
