//! Runtime analysis checked against physics: direct vs modal solves, energy balance,
//! static limits, the fast evaluator against the reference computation.

use seatdyn::frf::{FrequencyResponse, FrfSolver, Input};
use seatdyn::power::{
    absorbed_power, floor_power, Amplitude, Combination, DamperSet, PowerEvaluator, PowerOptions,
};
use seatdyn::system::{LinearSystem, C64};
use seatdyn_core::ModelDescription;

fn models() -> Vec<ModelDescription> {
    seatdyn_models::MODELS.iter().map(|(_, f)| f()).collect()
}

/// Deterministic pseudo-random numbers in [0, 1).
fn rand_seq(seed: u64, n: usize) -> Vec<f64> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        })
        .collect()
}

#[test]
fn modal_frf_equals_direct_solve() {
    for d in models() {
        let sys = LinearSystem::new(&d, &d.defaults());
        let fast = FrfSolver::new(&sys);
        assert!(fast.is_modal(), "{}: modal decomposition refused", d.name);
        let direct = FrfSolver::direct(&sys);
        for f in rand_seq(1, 30).iter().map(|x| 0.05 + 60.0 * x) {
            for u in [Input::x0(), Input::z0(), Input::both(1.0, 0.5, 0.7)] {
                let a = fast.response(f, &u);
                let b = direct.response(f, &u);
                // A vertical-only model does not move under x0: both responses are zero.
                let err = (&a - &b).norm() / b.norm().max(1e-12);
                assert!(err < 1e-9, "{} at {f} Hz: modal vs direct {err}", d.name);
                // and the direct solution satisfies Z q = F
                let w = 2.0 * std::f64::consts::PI * f;
                let r = sys.dynamic_stiffness(w) * &b - sys.load(w, u.as_array());
                assert!(r.norm() <= 1e-9 * sys.load(w, u.as_array()).norm());
            }
        }
    }
}

#[test]
fn quasi_static_transmissibility_is_one() {
    // Far below every resonance the whole body follows the floor.
    for d in models() {
        let r = FrequencyResponse::compute(&d, &d.defaults(), &[1e-3], Input::z0());
        for (i, dof) in d.dofs.iter().enumerate() {
            let v = r.q[(i, 0)];
            let expect = if dof.kind == seatdyn_core::DofKind::Z {
                1.0
            } else {
                0.0
            };
            assert!(
                (v - C64::new(expect, 0.0)).norm() < 1e-4,
                "{} {}: {v}",
                d.name,
                dof.name
            );
        }
    }
}

#[test]
fn floor_power_equals_power_dissipated_in_all_dampers() {
    for d in models() {
        let p = d.defaults();
        let all = PowerOptions {
            dampers: DamperSet::All,
            ..Default::default()
        };
        for (k, f) in rand_seq(7, 8).iter().map(|x| 0.3 + 40.0 * x).enumerate() {
            for (u, comb) in [
                (Input::x0(), None),
                (Input::z0(), None),
                (Input::both(1.0, 1.0, 0.3 * k as f64), Some(0.3 * k as f64)),
            ] {
                let input_power = floor_power(&d, &p, f, u.clone());
                // absorbed_power with a unit displacement amplitude and the same input
                let opts = match comb {
                    Some(ph) => PowerOptions {
                        combination: Combination::Coherent { phase_rad: ph },
                        amplitude: Amplitude::Displacement(1.0),
                        ..all.clone()
                    },
                    None => PowerOptions {
                        amplitude: Amplitude::Displacement(1.0),
                        ..all.clone()
                    },
                };
                let dissipated = if comb.is_some() {
                    absorbed_power(&d, &p, &[f], &opts).total()
                } else {
                    // independent: take the matching single input
                    let both = absorbed_power(&d, &p, &[f], &opts);
                    let only_x = floor_power(&d, &p, f, Input::x0());
                    let only_z = floor_power(&d, &p, f, Input::z0());
                    assert!(((only_x + only_z) - both.total()).abs() <= 1e-9 * both.total());
                    if u == Input::x0() {
                        only_x
                    } else {
                        only_z
                    }
                };
                // Zero only where nothing couples to that axis (vertical-only models, x0).
                assert!(input_power >= 0.0);
                assert!(
                    (input_power - dissipated).abs() <= 1e-9 * input_power,
                    "{} {f} Hz: in {input_power}, dissipated {dissipated}",
                    d.name
                );
            }
        }
    }
}

#[test]
fn acceleration_input_scales_displacement_input_by_frequency() {
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let p = d.defaults();
    let grid = seatdyn::power::thesis_grid();
    let disp = absorbed_power(&d, &p, &grid, &PowerOptions::default());
    let acc = absorbed_power(
        &d,
        &p,
        &grid,
        &PowerOptions {
            amplitude: Amplitude::Acceleration(1.0),
            ..Default::default()
        },
    );
    for (j, f) in grid.iter().enumerate() {
        let w = 2.0 * std::f64::consts::PI * f;
        let ratio = (1.0 / (w * w) / 0.005_f64).powi(2);
        let a = acc.per_freq()[j];
        let b = disp.per_freq()[j] * ratio;
        assert!((a - b).abs() <= 1e-10 * a);
    }
}

#[test]
fn fast_evaluator_matches_reference_absorbed_power() {
    for name in ["case2-21", "case3-21", "case3-0"] {
        let d = seatdyn_models::by_name(name).unwrap();
        let base = d.defaults();
        let seat = seatdyn::design::seat_parameters(&d);
        assert!(seat.len() >= 8);
        for (weighted, amp) in [
            (false, Amplitude::Displacement(0.005)),
            (true, Amplitude::Acceleration(1.0)),
        ] {
            let opts = PowerOptions {
                weighted,
                amplitude: amp,
                ..Default::default()
            };
            let grid = seatdyn::power::thesis_grid();
            let ev = PowerEvaluator::new(&d, &base, &seat, &grid, &opts);
            assert!(ev.condensed_dofs() < d.n_dof());
            for trial in 0..5 {
                let r = rand_seq(100 + trial, seat.len());
                let vals: Vec<f64> = seat
                    .iter()
                    .zip(&r)
                    .map(|(i, x)| base[*i] * (0.05 + 2.0 * x))
                    .collect();
                let mut p = base.clone();
                for (i, v) in seat.iter().zip(&vals) {
                    p[*i] = *v;
                }
                let fast = ev.total(&vals);
                let reference = absorbed_power(&d, &p, &grid, &opts).total();
                assert!(
                    (fast - reference).abs() <= 1e-9 * reference,
                    "{name}: fast {fast} vs reference {reference}"
                );
            }
        }
    }
}

#[test]
fn low_frequency_apparent_mass_of_all_supports_is_the_body_mass() {
    // Every element to the floor together carries the whole occupant (and seat) at 0 Hz.
    for d in models() {
        let p = d.defaults();
        let grounded: Vec<&str> = d
            .elements
            .iter()
            .filter(|e| e.input_row != [0.0, 0.0])
            .map(|e| e.group.as_str())
            .collect();
        let m = seatdyn::biodynamic::apparent_mass(&d, &p, &grounded, 1, &[1e-3])[0];
        // Masses carried by a body weigh on the supports too; those the floor carries do not.
        let carried: f64 = d
            .carried
            .iter()
            .filter(|c| c.carrier.is_some())
            .map(|c| p[c.mass])
            .sum();
        let total: f64 = d.bodies.iter().map(|b| p[b.mass]).sum::<f64>() + carried;
        assert!(
            (m.re - total).abs() < 1e-3 * total && m.im.abs() < 1e-2 * total,
            "{}: {m} vs {total}",
            d.name
        );
    }
    // The human of Table 2.1 weighs 20.3 + 11 + 19.87 + 7.25 + 12.9 = 71.32 kg.
    let d = seatdyn_models::by_name("case1-21").unwrap();
    let total: f64 = d.bodies.iter().map(|b| d.defaults()[b.mass]).sum();
    approx::assert_relative_eq!(total, 71.32, max_relative = 1e-12);
}

#[test]
fn modes_are_physical() {
    for d in models() {
        let m = seatdyn::modes::modes(&d, &d.defaults());
        assert_eq!(m.undamped.len(), d.n_dof());
        assert!(m.undamped.iter().all(|x| x.freq_hz > 0.0));
        let sys = LinearSystem::new(&d, &d.defaults());
        for mode in &m.undamped {
            let w2 = (2.0 * std::f64::consts::PI * mode.freq_hz).powi(2);
            let r = &sys.k * &mode.shape - &sys.m * &mode.shape * w2;
            assert!(r.norm() <= 1e-8 * (&sys.k * &mode.shape).norm().max(1.0));
        }
        assert!(m
            .damped
            .iter()
            .all(|p| p.lambda.re < 0.0 && p.zeta > 0.0 && p.zeta <= 1.0 + 1e-12));
    }
}

#[test]
fn thesis_conclusion_case1_absorbs_most_case3_least() {
    for (input, weighted) in [
        ("displacement", false),
        ("displacement", true),
        ("acceleration", false),
        ("acceleration", true),
    ] {
        let amp = if input == "displacement" {
            Amplitude::Displacement(0.005)
        } else {
            Amplitude::Acceleration(1.0)
        };
        let opts = PowerOptions {
            amplitude: amp,
            weighted,
            ..Default::default()
        };
        let t: Vec<f64> = ["case1-21", "case2-21", "case3-21"]
            .iter()
            .map(|n| {
                let d = seatdyn_models::by_name(n).unwrap();
                absorbed_power(&d, &d.defaults(), &seatdyn::power::thesis_grid(), &opts).total()
            })
            .collect();
        assert!(
            t[0] > t[1] && t[1] > t[2],
            "{input} weighted={weighted}: {t:?}"
        );
    }
}

#[test]
fn evaluator_gradient_static_deflection_and_travel_are_exact() {
    use nalgebra::DVector;
    for name in ["case2-21", "case3-21", "case3-0"] {
        let d = seatdyn_models::by_name(name).unwrap();
        let base = d.defaults();
        let seat = seatdyn::design::seat_parameters(&d);
        for dampers in [DamperSet::Thesis, DamperSet::All] {
            let opts = PowerOptions {
                weighted: true,
                dampers,
                ..Default::default()
            };
            let grid = seatdyn::power::thesis_grid();
            let ev = PowerEvaluator::new(&d, &base, &seat, &grid, &opts);
            let r = rand_seq(5, seat.len());
            let vals: Vec<f64> = seat
                .iter()
                .zip(&r)
                .map(|(i, x)| base[*i] * (0.2 + 1.5 * x))
                .collect();
            let (f, g) = ev.gradient(&vals);
            assert!((f - ev.total(&vals)).abs() <= 1e-10 * f);
            let e = ev.evaluate(&vals);
            assert!((e.power - f).abs() <= 1e-10 * f);
            for k in 0..seat.len() {
                let h = 1e-5 * vals[k];
                let mut up = vals.clone();
                let mut dn = vals.clone();
                up[k] += h;
                dn[k] -= h;
                let fd = (ev.total(&up) - ev.total(&dn)) / (2.0 * h);
                let tol = 1e-6 * f / vals[k] + 1e-5 * fd.abs();
                assert!(
                    (g[k] - fd).abs() <= tol,
                    "{name} d/d{}: adjoint {} vs FD {fd}",
                    d.params[seat[k]].name,
                    g[k]
                );
            }
            // Static deflection against the full K q = F_gravity.
            let mut p = base.clone();
            for (i, v) in seat.iter().zip(&vals) {
                p[*i] = *v;
            }
            let sys = LinearSystem::new(&d, &p);
            let fg = DVector::from_vec(d.gravity_load(&p, seatdyn::power::G));
            let q = sys.k.clone().lu().solve(&fg).unwrap();
            for (name_e, defl) in ev.varying_elements().iter().zip(&e.static_deflection) {
                let el = &d.elements[d.element_index(name_e).unwrap()];
                let want: f64 = el.dof_row.iter().map(|(i, c)| q[*i] * c).sum();
                assert!(
                    (want - defl).abs() <= 1e-9 * want.abs().max(1e-6),
                    "{name} {name_e}: {defl} vs {want}"
                );
            }
            // Peak travel against the reference frequency response.
            let solver = FrfSolver::direct(&sys);
            for (name_e, travel) in ev.varying_elements().iter().zip(&e.peak_travel) {
                let el = &d.elements[d.element_index(name_e).unwrap()];
                let mut peak: f64 = 0.0;
                for f in &grid {
                    for u in [Input::x0(), Input::z0()] {
                        let a = opts.amplitude.displacement(2.0 * std::f64::consts::PI * f);
                        let q = solver.response(*f, &u);
                        peak = peak.max(
                            seatdyn::power::element_delta(el, q.as_slice(), u.as_array()).norm()
                                * a,
                        );
                    }
                }
                assert!(
                    (peak - travel).abs() <= 1e-9 * peak.max(1e-9),
                    "{name} {name_e}: travel {travel} vs {peak}"
                );
            }
        }
    }
}

#[test]
fn evaluator_with_many_condensed_dofs_uses_the_general_path_exactly() {
    // Varying human parameters too widens the condensed set beyond the fixed-size kernels.
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let base = d.defaults();
    let names = [
        "K_sh1", "K_sv1", "K_cv1", "K_ch2", "K_v1", "C_v1", "K_2", "C_3", "K_4", "K_v5",
    ];
    let vary: Vec<usize> = names.iter().map(|n| d.param_index(n).unwrap()).collect();
    let opts = PowerOptions {
        weighted: true,
        ..Default::default()
    };
    let grid = seatdyn::power::thesis_grid();
    let ev = PowerEvaluator::new(&d, &base, &vary, &grid, &opts);
    assert!(ev.condensed_dofs() > 8, "{}", ev.condensed_dofs());
    let vals: Vec<f64> = vary
        .iter()
        .enumerate()
        .map(|(k, i)| base[*i] * (0.6 + 0.1 * k as f64))
        .collect();
    let mut p = base.clone();
    for (i, v) in vary.iter().zip(&vals) {
        p[*i] = *v;
    }
    let reference = absorbed_power(&d, &p, &grid, &opts).total();
    assert!((ev.total(&vals) - reference).abs() <= 1e-9 * reference);
}

#[test]
fn repeated_poles_do_not_fool_the_fast_solver() {
    let d = seatdyn_suite::derive_spec(std::path::Path::new("tests/specs-valid/twin-boxes.yaml"))
        .description;
    let p = d.defaults();
    let sys = LinearSystem::new(&d, &p);
    let fast = FrfSolver::new(&sys);
    let direct = FrfSolver::direct(&sys);
    for f in [0.3, 1.0, 5.03, 12.0] {
        for u in [Input::x0(), Input::z0()] {
            let a = fast.response(f, &u);
            let b = direct.response(f, &u);
            assert!((&a - &b).norm() <= 1e-9 * b.norm(), "{f} Hz: {a} vs {b}");
        }
    }
    // A single box on k, c: |z/z0| = |k + iωc| / |k − ω²m + iωc| (independent closed form).
    let w = 2.0 * std::f64::consts::PI * 1.0;
    let (m, k, c) = (10.0, 1e4, 100.0);
    let exact = (C64::new(k, w * c) / C64::new(k - w * w * m, w * c)).norm();
    let z = fast.response(1.0, &Input::z0());
    let iz = d.dof_index("a.z").unwrap();
    assert!((z[iz].norm() - exact).abs() < 1e-9 * exact);
}

#[test]
fn modal_and_direct_agree_away_from_the_defaults() {
    for d in models() {
        let base = d.defaults();
        let r = rand_seq(77, base.len());
        let p: Vec<f64> = base
            .iter()
            .zip(&r)
            .map(|(x, f)| x * (0.3 + 2.0 * f))
            .collect();
        let sys = LinearSystem::new(&d, &p);
        let fast = FrfSolver::new(&sys);
        let direct = FrfSolver::direct(&sys);
        for f in [0.2, 2.5, 9.0, 40.0] {
            for u in [Input::x0(), Input::z0()] {
                let a = fast.response(f, &u);
                let b = direct.response(f, &u);
                assert!((&a - &b).norm() <= 1e-8 * b.norm(), "{} {f} Hz", d.name);
            }
        }
    }
}

#[test]
fn evaluator_handles_varying_masses() {
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let base = d.defaults();
    let names = ["m_st", "m_c", "K_sv1", "C_cv1"];
    let vary: Vec<usize> = names.iter().map(|n| d.param_index(n).unwrap()).collect();
    let opts = PowerOptions {
        weighted: true,
        ..Default::default()
    };
    let grid = seatdyn::power::thesis_grid();
    let ev = PowerEvaluator::new(&d, &base, &vary, &grid, &opts);
    let vals = [9.0, 5.5, 6000.0, 1200.0];
    let mut p = base.clone();
    for (i, v) in vary.iter().zip(&vals) {
        p[*i] = *v;
    }
    let reference = absorbed_power(&d, &p, &grid, &opts).total();
    assert!((ev.total(&vals) - reference).abs() <= 1e-9 * reference);
    // Static sag with the heavier seat parts matches the full solve.
    let sys = LinearSystem::new(&d, &p);
    let fg = nalgebra::DVector::from_vec(d.gravity_load(&p, seatdyn::power::G));
    let q = sys.k.clone().lu().solve(&fg).unwrap();
    for (name, defl) in ev
        .varying_elements()
        .iter()
        .zip(ev.static_deflection(&vals))
    {
        let el = &d.elements[d.element_index(name).unwrap()];
        let want: f64 = el.dof_row.iter().map(|(i, c)| q[*i] * c).sum();
        assert!((want - defl).abs() <= 1e-9 * want.abs().max(1e-6), "{name}");
    }
}

#[test]
fn state_space_outputs_reproduce_the_frequency_response() {
    // Output rows for the head's CG (a named point): at steady state y = [q; iωq], and
    // C y + D X0 must give the point's displacement, velocity and acceleration.
    use nalgebra::{DMatrix, DVector};
    use seatdyn::system::Quantity;
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let sys = LinearSystem::new(&d, &d.defaults());
    let ss = sys.state_space();
    let pt = d.point("head.cg").unwrap();
    let row = DVector::from_fn(d.n_dof(), |i, _| {
        pt.z_row
            .iter()
            .filter(|(j, _)| *j == i)
            .map(|(_, c)| c)
            .sum()
    });
    let f = 4.0;
    let w = 2.0 * std::f64::consts::PI * f;
    let q = FrfSolver::direct(&sys).response(f, &Input::z0());
    let iw = C64::new(0.0, w);
    let y = DVector::from_fn(2 * d.n_dof(), |i, _| {
        if i < d.n_dof() {
            q[i]
        } else {
            q[i - d.n_dof()] * iw
        }
    });
    let x0 = DVector::from_vec(vec![
        C64::new(0.0, 0.0),
        C64::new(1.0, 0.0),
        C64::new(0.0, 0.0),
        iw,
    ]);
    let disp: C64 = pt.z_row.iter().map(|(i, c)| q[*i] * *c).sum();
    for (quantity, want) in [
        (Quantity::Displacement, disp),
        (Quantity::Velocity, disp * iw),
        (Quantity::Acceleration, disp * iw * iw),
    ] {
        let (c, dm) = ss.outputs(&sys, std::slice::from_ref(&row), quantity);
        let cc: DMatrix<C64> = c.map(|x| C64::new(x, 0.0));
        let dd: DMatrix<C64> = dm.map(|x| C64::new(x, 0.0));
        let got = (cc * &y + dd * &x0)[0];
        assert!(
            (got - want).norm() <= 1e-9 * want.norm(),
            "{quantity:?}: {got} vs {want}"
        );
    }
}

#[test]
fn floor_state_space_driven_by_z0_alone_gives_the_frequency_response() {
    // u = [x0, z0] only: H(jω) = C (jωI − A)⁻¹ B[:, z0] equals the direct solve, for the
    // DOFs (displacement outputs) and their rates (velocity outputs with D = r G), on a
    // model with dampers to the floor (Case 3's suspension and backrest) and on a hard seat.
    use nalgebra::{DMatrix, DVector};
    use seatdyn::system::Quantity;
    for name in ["case3-21", "case1-0"] {
        let d = seatdyn_models::by_name(name).unwrap();
        let sys = LinearSystem::new(&d, &d.defaults());
        let ss = sys.floor_state_space();
        let n = d.n_dof();
        assert_eq!(ss.b.ncols(), 2);
        let rows: Vec<DVector<f64>> = (0..n)
            .map(|i| DVector::from_fn(n, |j, _| if i == j { 1.0 } else { 0.0 }))
            .collect();
        for f in [0.7, 4.0, 13.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            let iw = C64::new(0.0, w);
            let q = FrfSolver::direct(&sys).response(f, &Input::z0());
            let a: DMatrix<C64> =
                ss.a.map(|x| C64::new(-x, 0.0)) + DMatrix::from_diagonal_element(2 * n, 2 * n, iw);
            let b: DVector<C64> = ss.b.column(1).map(|x| C64::new(x, 0.0));
            let x = a.lu().solve(&b).expect("jω is not a pole");
            for (quantity, factor) in [
                (Quantity::Displacement, C64::new(1.0, 0.0)),
                (Quantity::Velocity, iw),
            ] {
                let (c, dm) = ss.outputs(&rows, quantity).unwrap();
                let got = c.map(|v| C64::new(v, 0.0)) * &x + dm.column(1).map(|v| C64::new(v, 0.0));
                let scale = q.iter().fold(0.0_f64, |m, v| m.max(v.norm())) * factor.norm();
                for i in 0..n {
                    let want = q[i] * factor;
                    assert!(
                        (got[i] - want).norm() <= 1e-10 * scale,
                        "{name} {quantity:?} {f} Hz DOF {i}: {} vs {want}",
                        got[i]
                    );
                }
            }
        }
        assert!(ss.outputs(&rows, Quantity::Acceleration).is_none());
    }
}

#[test]
fn impedance_and_seat_to_head_follow_their_definitions() {
    let d = seatdyn_models::by_name("case1-21").unwrap();
    let p = d.defaults();
    let f = [0.5, 3.0, 8.0];
    let m = seatdyn::biodynamic::apparent_mass(&d, &p, &["c1", "c2"], 1, &f);
    let z = seatdyn::biodynamic::impedance(&d, &p, &["c1", "c2"], 1, &f);
    for ((mi, zi), hz) in m.iter().zip(&z).zip(&f) {
        // F/v = (F/a)·(a/v) = M · iω
        let iw = C64::new(0.0, 2.0 * std::f64::consts::PI * hz);
        assert!((zi - mi * iw).norm() <= 1e-9 * zi.norm());
    }
    // On the hard seat the seat pan is the floor: STHT is the head's V(f), → 1 at 0 Hz.
    let s = seatdyn::biodynamic::seat_to_head(&d, &p, "head.cg", None, &[1e-3]).unwrap();
    assert!((s[0] - C64::new(1.0, 0.0)).norm() < 1e-4);
}
