//! Random road input: the vehicle composes below the seat, and the time-domain simulation
//! agrees with the frequency-domain evaluation.

use seatdyn::ride::{random_grid, spectrum, weight_history, RandomInput, Simulator};
use seatdyn::road::{synthesize, RoadClass, RoadPsd};
use seatdyn_suite::*;
use std::path::{Path, PathBuf};

fn on_quarter_car(model: &str) -> seatdyn_core::ModelDescription {
    let read = |p: &Path| std::fs::read_to_string(root().join(p));
    let m = seatdyn_spec::load_model_composed(
        Path::new(&format!("model-spec/models/{model}.yaml")),
        &[PathBuf::from("model-spec/vehicles/quarter-car.yaml")],
        &read,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    seatdyn_derive::derive(&m)
        .unwrap_or_else(|e| panic!("{e}"))
        .description
}

#[test]
fn vehicle_composes_below_every_seat_and_carries_the_floor() {
    for m in ["case1-21", "case2-21", "case3-21", "case3-0"] {
        let d = on_quarter_car(m);
        let alone = seatdyn_models::by_name(m).unwrap();
        assert_eq!(d.n_dof(), alone.n_dof() + 4, "{m}: two point masses added");
        // Only the tyre touches the road now.
        let grounded: Vec<&str> = d
            .elements
            .iter()
            .filter(|e| e.input_row != [0.0, 0.0])
            .map(|e| e.group.as_str())
            .collect();
        assert!(grounded.iter().all(|g| *g == "tyre"), "{m}: {grounded:?}");
        // Energy balance on the composed model: the road's power is dissipated somewhere.
        let p = d.defaults();
        let all = seatdyn::power::PowerOptions {
            dampers: seatdyn::power::DamperSet::All,
            amplitude: seatdyn::power::Amplitude::Displacement(1.0),
            ..Default::default()
        };
        for f in [0.7, 3.3, 11.0] {
            let pin = seatdyn::power::floor_power(&d, &p, f, seatdyn::frf::Input::x0())
                + seatdyn::power::floor_power(&d, &p, f, seatdyn::frf::Input::z0());
            let diss = seatdyn::power::absorbed_power(&d, &p, &[f], &all).total();
            assert!(
                (pin - diss).abs() <= 1e-9 * pin,
                "{m} {f} Hz: {pin} vs {diss}"
            );
        }
        // The floor is the car body: the feet's support moves (not the ground).
        let ch = seatdyn::ride::channels(&d).unwrap();
        assert!(ch.iter().all(|c| c.motion != seatdyn::ride::Motion::Ground));
    }
}

#[test]
fn time_domain_weighted_rms_agrees_with_the_frequency_domain() {
    let d = on_quarter_car("case3-21");
    let p = d.defaults();
    let v = 60.0 / 3.6;
    let road = RoadPsd::class(RoadClass::C);
    let z = |f: f64| road.temporal(f, v);
    let zero = |_: f64| 0.0;
    let spec = spectrum(
        &d,
        &p,
        &RandomInput { x0: &zero, z0: &z },
        &random_grid(800),
    )
    .unwrap();
    let fs = 1000.0;
    // 2^18 samples: the synthetic record then carries exactly the PSD's variance.
    let n = 1 << 18;
    let z0 = synthesize(&road, v, n as f64 / fs, 1.0 / fs, 7).unwrap();
    let x0 = vec![0.0; z0.len()];
    let sim = Simulator::new(&d, &p, 1.0 / fs).unwrap();
    let h = sim.run(&x0, &z0).unwrap();
    for (i, c) in sim.channels().iter().enumerate() {
        if c.name.ends_with(".x") {
            continue; // no fore-aft input: the x channels carry only pitch coupling
        }
        let w = weight_history(c, &h.accel[i], fs).unwrap();
        let a_time = seatdyn::metrics::rms(&w[(2.0 * fs) as usize..]); // skip the start-up transient
        let a_freq = spec.a_w[i];
        // Random phases over 262 s of a broadband response: a few per cent.
        assert!(
            (a_time - a_freq).abs() <= 0.05 * a_freq,
            "{}: time {a_time} vs frequency {a_freq}",
            c.name
        );
    }
    let rel = (h.absorbed_power_w - spec.absorbed_power_w).abs() / spec.absorbed_power_w;
    assert!(
        rel <= 0.05,
        "absorbed power: time {} vs frequency {}",
        h.absorbed_power_w,
        spec.absorbed_power_w
    );
}

#[test]
fn hold_discretisation_is_exact_for_a_step() {
    // A constant floor height is held exactly by the first-order hold (its slope is zero
    // over every step): after the transient the
    // whole model sits 1 cm higher with no acceleration, and the stiff poles (≈ −3300 1/s)
    // stay stable at dt = 1 ms.
    let d = seatdyn_models::by_name("case1-21").unwrap();
    let sim = Simulator::new(&d, &d.defaults(), 1e-3).unwrap();
    let n = 20_000;
    let z0 = vec![0.01; n];
    let x0 = vec![0.0; n];
    let h = sim.run(&x0, &z0).unwrap();
    for (c, a) in sim.channels().iter().zip(&h.accel) {
        assert!(a.iter().all(|v| v.is_finite()), "{}", c.name);
        assert!(
            a[n - 1].abs() < 1e-6,
            "{} still accelerating: {}",
            c.name,
            a[n - 1]
        );
    }
}

#[test]
fn four_hundred_point_grid_is_converged() {
    let d = on_quarter_car("case2-21");
    let p = d.defaults();
    let road = RoadPsd::class(RoadClass::D);
    let v = 100.0 / 3.6;
    let z = |f: f64| road.temporal(f, v);
    let x = |f: f64| 0.1 * road.temporal(f, v);
    let coarse = spectrum(&d, &p, &RandomInput { x0: &x, z0: &z }, &random_grid(400)).unwrap();
    let fine = spectrum(&d, &p, &RandomInput { x0: &x, z0: &z }, &random_grid(6400)).unwrap();
    for i in 0..coarse.a_w.len() {
        assert!(
            (coarse.a_w[i] - fine.a_w[i]).abs() <= 5e-3 * fine.a_w[i],
            "{}",
            coarse.channels[i].name
        );
    }
    assert!(
        (coarse.absorbed_power_w - fine.absorbed_power_w).abs() <= 5e-3 * fine.absorbed_power_w
    );
}

#[test]
fn simulated_sinusoid_settles_to_the_frequency_response() {
    // Floor z0 = A sin(ωt): in steady state the cushion's acceleration has amplitude
    // A ω² |H_cushion,z(ω)| from the (independent) frequency-domain solve.
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let p = d.defaults();
    let fs = 1000.0;
    let (f, amp) = (3.0, 0.01);
    let w = 2.0 * std::f64::consts::PI * f;
    let n = (30.0 * fs) as usize;
    let z0: Vec<f64> = (0..n).map(|k| amp * (w * k as f64 / fs).sin()).collect();
    let x0 = vec![0.0; n];
    let sim = Simulator::new(&d, &p, 1.0 / fs).unwrap();
    let h = sim.run(&x0, &z0).unwrap();
    let ci = sim
        .channels()
        .iter()
        .position(|c| c.name == "seat.z")
        .unwrap();
    let tail = &h.accel[ci][n - (5.0 * fs) as usize..];
    let peak = tail.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let sys = seatdyn::system::LinearSystem::new(&d, &p);
    let q = seatdyn::frf::FrfSolver::direct(&sys).response(f, &seatdyn::frf::Input::z0());
    let want = amp * w * w * q[d.dof_index("z_c").unwrap()].norm();
    // First-order hold is exact for piecewise-linear floor motion; a sine differs from its
    // interpolant by O((ω dt)²), which the stiff floor dampers (C_sh1 = 8000 N s/m on the
    // 4 kg seat) pass on: 0.2 % at 3 Hz and 1 kHz, below 0.1 % at 4 kHz.
    assert!((peak - want).abs() <= 5e-3 * want, "peak {peak} vs {want}");
}
