//! Property-based tests over random topologies and parameters (proptest).
//!
//! A random chain-and-branch of 1–4 bodies (point masses or rigid bodies), each tied by a
//! bushing to the ground or to an earlier body, with random extra spring-dampers between
//! bodies, is written as YAML, loaded and derived like any user spec. For every such model
//! the physics the runtime relies on must hold, checked against independent computations:
//!
//! - K and C are symmetric positive semi-definite (M positive definite);
//! - moving every body and the floor together by the same translation strains no element;
//! - the power the dampers absorb equals the power the floor puts in (energy balance,
//!   computed from the element forces at the floor, not from the damper formula);
//! - the FRF equals a direct dense solve of `(K − ω²M + iωC) q = f_c u`;
//! - the well-posedness check accepts these ordinary models, and with hostile values
//!   (1e-320 to 1e308) it either refuses or every FRF, power and mode is finite;
//! - the statics under gravity reach an equilibrium with the exact tangent, or refuse.
//!
//! 256 seeded cases per property; the three properties take well under a second.

use nalgebra::{Complex, DMatrix, DVector, SymmetricEigen};
use proptest::prelude::*;
use seatdyn::frf::{FrequencyResponse, Input};
use seatdyn::power::{absorbed_power, Amplitude, DamperSet, PowerOptions};
use seatdyn_core::{DofKind, ModelDescription};
use std::path::Path;

type C64 = Complex<f64>;

/// One random model: per body (mass, inertia or none, x, z, parent or ground, k, c, kr, cr)
/// and extra spring-dampers (from, to, k, c).
#[derive(Debug, Clone)]
struct Topology {
    bodies: Vec<BodySpec>,
    extra: Vec<(usize, usize, f64, f64)>,
}

#[derive(Debug, Clone)]
struct BodySpec {
    mass: f64,
    inertia: Option<f64>,
    x: f64,
    z: f64,
    parent: Option<usize>,
    k: f64,
    c: f64,
    kr: f64,
    cr: f64,
}

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

fn body(i: usize) -> impl Strategy<Value = BodySpec> {
    (
        log_uniform(1.0, 100.0),
        prop::option::of(log_uniform(0.05, 5.0)),
        -0.2..0.2f64,
        -0.2..0.2f64,
        prop::option::weighted(0.6, 0..i.max(1)),
        log_uniform(1e3, 1e6),
        log_uniform(10.0, 1e4),
        log_uniform(1e2, 1e5),
        log_uniform(1.0, 1e3),
    )
        .prop_map(
            move |(mass, inertia, dx, dz, parent, k, c, kr, cr)| BodySpec {
                mass,
                inertia,
                // Bodies stand 0.5 m apart so every spring-damper has a well-defined axis.
                x: 0.5 * i as f64 + dx,
                z: dz,
                parent: if i == 0 { None } else { parent },
                k,
                c,
                kr,
                cr,
            },
        )
}

fn topology() -> impl Strategy<Value = Topology> {
    (1usize..=4)
        .prop_flat_map(|n| {
            let bodies: Vec<_> = (0..n).map(body).collect();
            let extra = prop::collection::vec(
                (0..n, 0..n, log_uniform(1e3, 1e5), log_uniform(10.0, 1e3)),
                0..3,
            );
            (bodies, extra)
        })
        .prop_map(|(bodies, extra)| Topology {
            bodies,
            extra: extra.into_iter().filter(|(a, b, _, _)| a != b).collect(),
        })
}

/// The part file of a topology (SI units, metres).
fn part_yaml(t: &Topology) -> String {
    let mut s = String::from("part: rnd\nlength_unit: m\nparameters:\n");
    for (i, b) in t.bodies.iter().enumerate() {
        s += &format!("  m{i}: {{value: {:e}, unit: kg}}\n", b.mass);
        if let Some(j) = b.inertia {
            s += &format!("  I{i}: {{value: {j:e}, unit: kg*m^2}}\n");
            s += &format!("  kr{i}: {{value: {:e}, unit: N*m/rad}}\n", b.kr);
            s += &format!("  cr{i}: {{value: {:e}, unit: N*m*s/rad}}\n", b.cr);
        }
        s += &format!("  k{i}: {{value: {:e}, unit: N/m}}\n", b.k);
        s += &format!("  c{i}: {{value: {:e}, unit: N*s/m}}\n", b.c);
    }
    for (e, (_, _, k, c)) in t.extra.iter().enumerate() {
        s += &format!("  ke{e}: {{value: {k:e}, unit: N/m}}\n");
        s += &format!("  ce{e}: {{value: {c:e}, unit: N*s/m}}\n");
    }
    s += "bodies:\n";
    for (i, b) in t.bodies.iter().enumerate() {
        let inertia = if b.inertia.is_some() {
            format!(", inertia: I{i}")
        } else {
            String::new()
        };
        s += &format!(
            "  - {{name: b{i}, mass: m{i}{inertia}, cg: [{}, {}]}}\n",
            b.x, b.z
        );
    }
    s += "elements:\n";
    for (i, b) in t.bodies.iter().enumerate() {
        let to = b.parent.map_or("ground".to_string(), |p| format!("b{p}"));
        let rot = if b.inertia.is_some() {
            format!(", kr: kr{i}, cr: cr{i}")
        } else {
            String::new()
        };
        s +=
            &format!("  - bushing: {{name: j{i}, at: b{i}.cg, to: {to}, k: k{i}, c: c{i}{rot}}}\n");
    }
    for (e, (a, b, _, _)) in t.extra.iter().enumerate() {
        s += &format!(
            "  - spring_damper: {{name: s{e}, from: b{a}.cg, to: b{b}.cg, k: ke{e}, c: ce{e}}}\n"
        );
    }
    s
}

fn derive(t: &Topology) -> Result<ModelDescription, String> {
    let part = part_yaml(t);
    let model = "model: rnd\ndescription: random topology\nparts:\n  - file: rnd-part.yaml\n";
    let read = |p: &Path| -> std::io::Result<String> {
        Ok(if p.ends_with("rnd-part.yaml") {
            part.clone()
        } else {
            model.to_string()
        })
    };
    let m = seatdyn_spec::load_model_with(Path::new("rnd.yaml"), &read)
        .map_err(|e| format!("{e}\n{part}"))?;
    seatdyn_derive::derive(&m)
        .map(|d| d.description)
        .map_err(|e| format!("{e}\n{part}"))
}

const FREQS: [f64; 4] = [0.7, 2.3, 6.1, 17.0];

fn psd_check(a: &DMatrix<f64>, what: &str) -> Result<(), TestCaseError> {
    let scale = a.iter().fold(0.0_f64, |m, x| m.max(x.abs())).max(1e-300);
    prop_assert!(
        (a - a.transpose()).iter().all(|x| x.abs() <= 1e-12 * scale),
        "{what} not symmetric"
    );
    let e = SymmetricEigen::new(a.clone()).eigenvalues;
    prop_assert!(e.min() >= -1e-10 * scale, "{what} not PSD: {}", e.min());
    Ok(())
}

/// Direct dense solve of the FRF for unit input `u = [x0, z0]`.
fn direct(d: &ModelDescription, p: &[f64], hz: f64, u: [f64; 2]) -> DVector<C64> {
    let m = d.matrices(p);
    let w = 2.0 * std::f64::consts::PI * hz;
    let n = d.n_dof();
    let z = DMatrix::from_fn(n, n, |i, j| {
        C64::new(m.k[(i, j)] - w * w * m.m[(i, j)], w * m.c[(i, j)])
    });
    let f = DVector::from_fn(n, |i, _| {
        C64::new(
            m.f_c[(i, 0)] * u[0] + m.f_c[(i, 1)] * u[1],
            w * (m.f_c[(i, 2)] * u[0] + m.f_c[(i, 3)] * u[1]),
        )
    });
    z.lu().solve(&f).expect("regular")
}

/// Time-averaged power the floor puts in for a floor displacement of amplitude `a` along
/// `u`: `½ Re Σ_e f_e · conj(iω s_e·u)`, with `f_e = (k + iωc) Δ_e` the element force.
fn floor_power(d: &ModelDescription, p: &[f64], hz: f64, u: [f64; 2], a: f64) -> f64 {
    let w = 2.0 * std::f64::consts::PI * hz;
    let q = direct(d, p, hz, u) * C64::new(a, 0.0);
    let mut total = 0.0;
    for e in &d.elements {
        let s = a * (e.input_row[0] * u[0] + e.input_row[1] * u[1]);
        let delta: C64 = e.dof_row.iter().map(|(i, r)| q[*i] * *r).sum::<C64>() + s;
        let k = e.stiffness().map_or(0.0, |i| p[i]);
        let c = e.damping().map_or(0.0, |i| p[i]);
        let f = C64::new(k, w * c) * delta;
        total += 0.5 * (f * C64::new(0.0, w * s).conj()).re;
    }
    total
}

proptest! {
    // Seeded: the same 256 topologies on every run, so CI cannot flake; change the seed
    // locally to explore more.
    #![proptest_config(ProptestConfig {
        cases: 256,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x5eed_0016),
        ..ProptestConfig::default()
    })]

    #[test]
    fn matrices_are_symmetric_psd_and_rigid_translation_strains_nothing(t in topology()) {
        let d = derive(&t).map_err(TestCaseError::fail)?;
        let p = d.defaults();
        prop_assert!(seatdyn_derive::ill_posed(&d, &p).is_none(), "{:?}", seatdyn_derive::ill_posed(&d, &p));
        let m = d.matrices(&p);
        psd_check(&m.k, "K")?;
        psd_check(&m.c, "C")?;
        prop_assert!(SymmetricEigen::new(m.m.clone()).eigenvalues.min() > 0.0);
        for (axis, kind) in [(0, DofKind::X), (1, DofKind::Z)] {
            let q: Vec<f64> = d.dofs.iter().map(|x| if x.kind == kind { 1.0 } else { 0.0 }).collect();
            for e in &d.elements {
                let strain: f64 = e.dof_row.iter().map(|(i, r)| q[*i] * r).sum::<f64>() + e.input_row[axis];
                prop_assert!(strain.abs() < 1e-12, "element {} strained by a rigid translation: {strain}", e.name);
            }
            // The same statement on the matrices: K·1 = f_c's displacement column.
            for i in 0..d.n_dof() {
                let kq: f64 = (0..d.n_dof()).map(|j| m.k[(i, j)] * q[j]).sum();
                let scale = m.k.row(i).iter().fold(0.0_f64, |a, x| a.max(x.abs()));
                prop_assert!((kq - m.f_c[(i, axis)]).abs() <= 1e-9 * scale);
            }
        }
    }

    #[test]
    fn frf_equals_a_direct_solve(t in topology()) {
        let d = derive(&t).map_err(TestCaseError::fail)?;
        let p = d.defaults();
        for (input, u) in [(Input::x0(), [1.0, 0.0]), (Input::z0(), [0.0, 1.0])] {
            let r = FrequencyResponse::compute(&d, &p, &FREQS, input);
            for (j, hz) in FREQS.iter().enumerate() {
                let q = direct(&d, &p, *hz, u);
                // The runtime keeps its modal path only where it agrees with its own direct
                // solve to 1e-6 (frf.rs); against this independent one, 1e-5 leaves room
                // for the conditioning of both.
                let err = (0..d.n_dof()).map(|i| (r.q[(i, j)] - q[i]).norm_sqr()).sum::<f64>().sqrt();
                prop_assert!(err <= 1e-5 * q.norm(), "{err:e} of {:e} at {hz} Hz", q.norm());
            }
        }
    }

    #[test]
    fn absorbed_power_equals_the_floor_input(t in topology(), a in log_uniform(1e-4, 1e-1)) {
        let d = derive(&t).map_err(TestCaseError::fail)?;
        let p = d.defaults();
        let opts = PowerOptions {
            amplitude: Amplitude::Displacement(a),
            dampers: DamperSet::All,
            ..Default::default()
        };
        let ap = absorbed_power(&d, &p, &FREQS, &opts);
        let per = ap.per_freq();
        for (j, hz) in FREQS.iter().enumerate() {
            let input = floor_power(&d, &p, *hz, [1.0, 0.0], a) + floor_power(&d, &p, *hz, [0.0, 1.0], a);
            prop_assert!(input >= 0.0);
            // Quadratic in a response resolved to 1e-5 (see above).
            prop_assert!((per[j] - input).abs() <= 3e-5 * input.abs().max(1e-300), "{} vs {input} at {hz} Hz", per[j]);
        }
    }

    /// Hostile values on a random topology: the check refuses them or every result is
    /// finite — never a panic, never a NaN passed on.
    #[test]
    fn hostile_values_are_refused_or_give_finite_results(
        t in topology(),
        // Most parameters keep their defaults; a few are set anywhere in the f64 range
        // (mostly refused) or scaled by up to 100× either way (mostly accepted), so that
        // both branches below are exercised, not only the refusal.
        exps in prop::collection::vec(prop_oneof![
            12 => Just(None),
            1 => (-320.0..308.0f64).prop_map(|e| Some((e, false))),
            2 => (-2.0..2.0f64).prop_map(|e| Some((e, true))),
        ], 40),
    ) {
        let d = derive(&t).map_err(TestCaseError::fail)?;
        let mut p = d.defaults();
        for (i, e) in exps.iter().enumerate().take(p.len()) {
            if let Some((e, relative)) = e {
                p[i] = if *relative { p[i] * 10f64.powf(*e) } else { 10f64.powf(*e) };
            }
        }
        if seatdyn_derive::ill_posed(&d, &p).is_none() {
            let r = FrequencyResponse::compute(&d, &p, &FREQS, Input::z0());
            prop_assert!(r.q.iter().all(|z| z.is_finite()), "FRF not finite at {p:?}");
            let opts = PowerOptions { dampers: DamperSet::All, ..Default::default() };
            let total = absorbed_power(&d, &p, &FREQS, &opts).total();
            prop_assert!(total.is_finite() && total >= 0.0, "power {total} at {p:?}");
            let m = seatdyn::modes::modes(&d, &p);
            prop_assert!(m.undamped.iter().all(|x| x.freq_hz.is_finite()), "modes at {p:?}");
            prop_assert!(m.damped.iter().all(|x| x.freq_hz.is_finite() && x.zeta.is_finite()), "poles at {p:?}");
            if let Ok(eq) = seatdyn::statics::solve(&d, &p, seatdyn::statics::STANDARD_GRAVITY) {
                prop_assert!(eq.q.iter().chain(&eq.force).all(|x| x.is_finite()), "statics at {p:?}");
            }
        }
    }

    /// Statics under gravity on a random topology: an equilibrium whose residual force is at
    /// rounding level and whose tangent matches differences of the nonlinear forces, or a
    /// clear refusal (buckling, no equilibrium) — never a panic; without gravity the linear
    /// model is the unloaded one bit for bit.
    #[test]
    fn statics_reach_an_equilibrium_or_refuse(t in topology()) {
        use seatdyn::statics;
        let d = derive(&t).map_err(TestCaseError::fail)?;
        let p = d.defaults();
        let g = statics::STANDARD_GRAVITY;
        let (lin0, _) = statics::linearise(&d, &p, 0.0).map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(d.matrices(&p), lin0.matrices(&p));
        let eq = match statics::solve(&d, &p, g) {
            Ok(eq) => eq,
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(msg.contains("buckles") || msg.contains("no static equilibrium"), "{msg}");
                return Ok(());
            }
        };
        let weight: f64 = d.gravity_load(&p, g).iter().map(|f| f.abs()).sum();
        let r = statics::residual(&d, &p, g, &eq.q);
        prop_assert!(r.iter().all(|x| x.abs() <= 1e-9 * weight), "residual {r:?}");
        let n = d.n_dof();
        let scale = eq.tangent.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        for j in 0..n {
            let h = 1e-7 * (1.0 + eq.q[j].abs());
            let (mut qp, mut qm) = (eq.q.clone(), eq.q.clone());
            qp[j] += h;
            qm[j] -= h;
            let (fp, fm) = (statics::residual(&d, &p, g, &qp), statics::residual(&d, &p, g, &qm));
            for i in 0..n {
                let fd = -(fp[i] - fm[i]) / (2.0 * h);
                prop_assert!((fd - eq.tangent[(i, j)]).abs() <= 1e-5 * scale, "K_T({i},{j}) {} vs {fd}", eq.tangent[(i, j)]);
            }
        }
    }
}

#[path = "properties/hostile_specs.rs"]
mod hostile_specs;
