//! Nonlinear seats in the time domain (issue 22), against what does not share the
//! simulator's code:
//!
//! - with linear laws `simulate` equals the exact first-order-hold simulation
//!   (`ride::Simulator`, a matrix exponential) to 1e-6 of the response;
//! - a mass on a linear stop: contact duration and restitution from the closed forms of
//!   the harmonic contact (with the carrying spring) and of the linear Hunt–Crossley law
//!   (its energy integral);
//! - a Coulomb oscillator: successive extremes fall by 2F/k (4F/k a cycle), and it sticks
//!   for good inside the dead band |x| ≤ F/k;
//! - energy: input work = dissipation + stored energy to 1e-6 of the input work with stops
//!   and friction active, the stored energy recomputed here from closed-form potentials;
//! - spec errors for bad laws at their file:line:column;
//! - `--large-motion` on a mass along a fixed world axis (exact kinematics = linear rows):
//!   the default run's histories, events and energies.

use seatdyn::simulate::{self, EventKind, Request};
use seatdyn_core::ModelDescription;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// A one-file-part model held in memory: `part` is the part file's text.
fn model(part: &str) -> Result<ModelDescription, String> {
    let files: HashMap<PathBuf, String> = [
        (
            PathBuf::from("m.yaml"),
            "model: m\ndescription: test\nparts:\n  - file: p.yaml\n".to_string(),
        ),
        (PathBuf::from("p.yaml"), part.to_string()),
    ]
    .into_iter()
    .collect();
    let read = |p: &Path| {
        files
            .get(p)
            .cloned()
            .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"))
    };
    let m = seatdyn_spec::load_model_with(Path::new("m.yaml"), &read).map_err(|e| e.to_string())?;
    Ok(seatdyn_derive::derive(&m)
        .map_err(|e| e.to_string())?
        .description)
}

/// One vertical mass `m` on an axis to the ground with the given extra keys.
fn mass_on(m: f64, params: &str, axis: &str) -> String {
    format!(
        "part: p\ndescription: mass\nrole: seat\nlength_unit: mm\nparameters:\n  m: {{value: {m}, unit: kg}}\n{params}\
bodies:\n  - {{name: b, mass: m, dof_names: [z], dofs: [z], cg: [0, 100]}}\n\
elements:\n  - contact: {{name: s, point: b, to: ground, axes: [{{name: z, axis: z, {axis}}}]}}\n\
sites:\n  seat_pan: {{point: b.cg}}\n"
    )
}

fn run(
    desc: &ModelDescription,
    g: f64,
    z0: Vec<f64>,
    dt: f64,
    substeps: usize,
) -> simulate::Outcome {
    let p = desc.defaults();
    let x0 = vec![0.0; z0.len()];
    simulate::simulate(
        desc,
        &Request {
            params: &p,
            gravity: g,
            inputs: vec![x0, z0],
            dt,
            substeps,
        },
    )
    .unwrap()
}

/// Floor displacement of a floor acceleration `a sin ωt`.
fn sine(f: f64, a: f64, dt: f64, t: f64) -> Vec<f64> {
    let w = 2.0 * std::f64::consts::PI * f;
    (0..=(t / dt).round() as usize)
        .map(|k| -a / (w * w) * (w * k as f64 * dt).sin())
        .collect()
}

/// A floor moving up at a steady 0.5 m/s: in its (inertial) frame the mass, at rest
/// before, runs down at 0.5 m/s into the compression stop.
fn kick(n: usize, dt: f64) -> Vec<f64> {
    (0..n).map(|k| 0.5 * k as f64 * dt).collect()
}

#[test]
fn linear_laws_equal_the_exact_first_order_hold_simulation() {
    // A seat mass on a suspension and an occupant mass on a cushion: 1.2 and 5.6 Hz.
    let part = "part: p\ndescription: two masses\nrole: seat\nlength_unit: mm\nparameters:\n  m1: {value: 10, unit: kg}\n  m2: {value: 60, unit: kg}\n  k1: {value: 8000, unit: N/m}\n  c1: {value: 300, unit: N*s/m}\n  k2: {value: 60000, unit: N/m}\n  c2: {value: 900, unit: N*s/m}\n\
bodies:\n  - {name: s, mass: m1, dof_names: [zs], dofs: [z], cg: [0, 100]}\n  - {name: o, mass: m2, dof_names: [zo], dofs: [z], cg: [0, 200]}\n\
elements:\n  - contact: {name: sus, point: s, to: ground, axes: [{name: z, axis: z, k: k1, c: c1}]}\n  - contact: {name: cus, point: o, to: s, axes: [{name: z, axis: z, k: k2, c: c2}]}\n\
sites:\n  seat_pan: {point: o.cg}\n";
    let desc = model(part).unwrap();
    let dt = 1e-3;
    let z0 = sine(2.0, 1.0, dt, 1.5);
    let out = run(&desc, 9.81, z0.clone(), dt, 200);
    let p = desc.defaults();
    let foh = seatdyn::ride::Simulator::new(&desc, &p, dt).unwrap();
    let hist = foh.run(&vec![0.0; z0.len()], &z0).unwrap();
    let z = foh
        .channels()
        .iter()
        .position(|c| c.name == "seat.z")
        .unwrap();
    let site = desc
        .sites
        .iter()
        .position(|s| s.tag == seatdyn_core::SiteTag::SeatPan)
        .unwrap();
    let exact = &hist.accel[z];
    let ours = &out.site_accel[site][1];
    let peak = exact.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let err = exact
        .iter()
        .zip(ours)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(peak > 0.5, "the response is not trivial ({peak})");
    assert!(
        err <= 1e-6 * peak,
        "max difference {err:e} of a peak {peak}"
    );
    assert!(out.events.is_empty());
}

#[test]
fn a_mass_on_a_linear_stop_bounces_as_the_closed_forms_say() {
    // Soft carrying spring, stiff undamped stop 2 mm above (rebound) and below.
    let (m, ks, k) = (10.0, 1000.0, 4.0e5);
    let params = format!("  ks: {{value: {ks}, unit: N/m}}\n  kst: {{value: {k}, unit: N/m}}\n");
    let desc = model(&mass_on(
        m,
        &params,
        "k: ks, stop: {compression: 2, rebound: 2, k: kst}",
    ))
    .unwrap();
    // The floor moves at 0.5 m/s for 1 ms and stops: the mass leaves at 0.5 m/s relative
    // to it, 0.5 mm from the equilibrium, and runs into the stops.
    let dt = 1e-4;
    let z0 = kick(6000, dt);
    let out = run(&desc, 0.0, z0, dt, 10);
    let contact = out
        .events
        .iter()
        .find(|e| e.kind == EventKind::StopContact)
        .unwrap();
    let release = out
        .events
        .iter()
        .find(|e| e.kind == EventKind::StopRelease && e.t_s > contact.t_s)
        .unwrap();
    // Relative velocity at entry from the history just before contact (the deflection is
    // the floor-relative motion; the floor is at rest by then).
    let d = &out.deflection[0];
    let k0 = (contact.t_s / dt) as usize;
    let v_in = (d[k0] - d[k0 - 1]) / dt;
    // Contact: harmonic about x_c = k g/(k + k_s) at ω_c = √((k + k_s)/m), entering at the
    // gap g: duration (π − 2 atan(ω_c (g − x_c)/|v|))/ω_c.
    let g = 0.002;
    let wc = ((k + ks) / m).sqrt();
    let xc = k * g / (k + ks);
    let duration = (std::f64::consts::PI - 2.0 * (wc * (g - xc) / v_in.abs()).atan()) / wc;
    let measured = release.t_s - contact.t_s;
    assert!(
        (measured - duration).abs() < 2e-3 * duration,
        "contact {measured} s, closed form {duration} s (π√(m/k) = {} s)",
        std::f64::consts::PI * (m / k).sqrt()
    );
    let k1 = (release.t_s / dt).ceil() as usize;
    let v_out = (d[k1 + 1] - d[k1]) / dt;
    assert!(
        ((v_out.abs() / v_in.abs()) - 1.0).abs() < 5e-3,
        "undamped restitution {}",
        v_out / v_in
    );
}

#[test]
fn a_hunt_crossley_stop_restitutes_as_its_energy_integral() {
    // m ẍ + λ x ẋ + k x = 0 in contact (λ = c/p₀) gives m/λ [v − (k/λ) ln(1 + λ v/k)]
    // the same at entry and exit: the exit speed solves f(−v_out) = f(v_in).
    let (m, ks, k, c) = (10.0, 10.0, 4.0e5, 400.0);
    let params = format!(
        "  ks: {{value: {ks}, unit: N/m}}\n  kst: {{value: {k}, unit: N/m}}\n  cst: {{value: {c}, unit: N*s/m}}\n"
    );
    let desc = model(&mass_on(
        m,
        &params,
        "k: ks, stop: {compression: 1, k: kst, c: cst}",
    ))
    .unwrap();
    let dt = 1e-4;
    // The floor rises at 0.5 m/s for 1 ms: the mass runs down into the compression stop.
    let z0 = kick(4000, dt);
    let out = run(&desc, 0.0, z0, dt, 20);
    let contact = out
        .events
        .iter()
        .find(|e| e.kind == EventKind::StopContact)
        .unwrap();
    let release = out
        .events
        .iter()
        .find(|e| e.kind == EventKind::StopRelease)
        .unwrap();
    let d = &out.deflection[0];
    let k0 = (contact.t_s / dt) as usize;
    let v_in = ((d[k0] - d[k0 - 1]) / dt).abs();
    let k1 = (release.t_s / dt).ceil() as usize;
    let v_out = ((d[k1 + 1] - d[k1]) / dt).abs();
    let lam = c / seatdyn_core::STOP_REFERENCE;
    let f = |v: f64| v - (k / lam) * (1.0 + lam * v / k).ln();
    let target = f(v_in);
    // Bisection on f(−v) = target for v in (0, v_in).
    let (mut lo, mut hi) = (0.0, v_in);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(-mid) > target {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let e = v_out / v_in;
    let e_closed = lo / v_in;
    assert!(
        e_closed < 0.95 && e_closed > 0.3,
        "a damped impact ({e_closed})"
    );
    assert!(
        (e - e_closed).abs() < 5e-3,
        "restitution {e}, closed form {e_closed}"
    );
}

#[test]
fn a_coulomb_oscillator_loses_4f_over_k_a_cycle_and_sticks_in_the_dead_band() {
    let (m, k, f) = (10.0, 4000.0, 8.0);
    let params = format!("  k: {{value: {k}, unit: N/m}}\n  F: {{value: {f}, unit: N}}\n");
    let desc = model(&mass_on(m, &params, "k: k, friction: {force: F}")).unwrap();
    let dt = 1e-4;
    // A 25 mm floor step in 0.1 ms: the spring is stretched far beyond the dead band
    // (F/k = 2 mm) and the mass slides back and forth.
    let z0: Vec<f64> = (0..40000)
        .map(|i| if i == 0 { 0.0 } else { 0.025 })
        .collect();
    let out = run(&desc, 0.0, z0, dt, 5);
    let d = &out.deflection[0];
    // Turning points: sign changes of the rate, after the step.
    let mut extremes = Vec::new();
    for i in 2..d.len() - 1 {
        let (a, b) = (d[i] - d[i - 1], d[i + 1] - d[i]);
        if a * b < 0.0 || (a != 0.0 && b == 0.0) {
            extremes.push(d[i]);
        }
    }
    // Up to the one where it sticks, inside the dead band.
    let dead = f / k;
    let stuck = extremes
        .iter()
        .position(|x| x.abs() <= dead)
        .expect("it sticks");
    let extremes = &extremes[..=stuck];
    assert!(extremes.len() >= 6, "oscillates: {extremes:?}");
    let half = 2.0 * f / k;
    for w in extremes.windows(2) {
        let drop = w[0].abs() - w[1].abs();
        assert!(
            (drop - half).abs() < 1e-3 * half,
            "extremes {w:?} fall by {drop}, not 2F/k = {half}"
        );
    }
    let last = *d.last().unwrap();
    assert!(last.abs() <= f / k, "stops in the dead band: {last}");
    // Stuck for good: no creep over the last second beyond rounding (a friction law
    // regularised as F tanh(v/v_ε) would creep at v ≈ k x v_ε / F instead).
    let tail = &d[d.len() - 10000..];
    assert!(tail.iter().all(|x| (x - last).abs() < 1e-10), "no creep");
    assert!(out.qd[0][out.qd[0].len() - 1].abs() < 1e-9, "at rest");
    assert!(out.events.iter().any(|e| e.kind == EventKind::Stick));
}

/// The energy tests' oscillator: a mass on a spring and damper with end-stops 5 mm either
/// way (stiffness and damping) and Coulomb friction.
struct Stopped {
    m: f64,
    k: f64,
    c: f64,
    k_stop: f64,
    c_stop: f64,
    friction_n: f64,
}

const STOPPED: Stopped = Stopped {
    m: 40.0,
    k: 20000.0,
    c: 200.0,
    k_stop: 2.0e5,
    c_stop: 500.0,
    friction_n: 30.0,
};

fn stopped_mass() -> ModelDescription {
    let Stopped {
        m,
        k,
        c,
        k_stop,
        c_stop,
        friction_n,
    } = STOPPED;
    let params = format!(
        "  k: {{value: {k}, unit: N/m}}\n  c: {{value: {c}, unit: N*s/m}}\n  kst: {{value: {k_stop}, unit: N/m}}\n  cst: {{value: {c_stop}, unit: N*s/m}}\n  F: {{value: {friction_n}, unit: N}}\n"
    );
    model(&mass_on(
        m,
        &params,
        "k: k, c: c, stop: {compression: 5, rebound: 5, k: kst, c: cst}, friction: {force: F}",
    ))
    .unwrap()
}

#[test]
fn input_work_equals_dissipation_plus_stored_energy() {
    let (m, k, ks) = (STOPPED.m, STOPPED.k, STOPPED.k_stop);
    let desc = stopped_mass();
    let dt = 1e-3;
    let z0 = sine(3.0, 8.0, dt, 4.0);
    let out = run(&desc, 9.81, z0, dt, 4);
    let e = out.energy;
    assert!(out.events.iter().any(|e| e.kind == EventKind::StopContact));
    assert!(out.events.iter().any(|e| e.kind == EventKind::Slip));
    assert!(e.input_j > 1.0 && e.dissipated_j > 0.0);
    let imbalance = e.input_j - e.dissipated_j - e.stored_j;
    assert!(
        imbalance.abs() <= 1e-6 * e.input_j,
        "imbalance {imbalance:e} of {} J",
        e.input_j
    );
    // The stored energy from closed forms: ½ m v² + ½ k Δ² + ½ k_s p² (the stop is linear)
    // − weight × height, against the start.
    let potential = |delta: f64, q: f64, v: f64| {
        let rel = delta - out.deflection_static[0];
        let p = (rel.abs() - 0.005).max(0.0);
        0.5 * m * v * v + 0.5 * k * delta * delta + 0.5 * ks * p * p + m * 9.81 * q
    };
    let end = |h: &Vec<f64>| *h.last().unwrap();
    let start = potential(out.deflection_static[0], out.q_static[0], 0.0);
    let delta_end = out.deflection_static[0] + end(&out.deflection[0]);
    let q_end = out.q_static[0] + end(&out.q[0]);
    let stored = potential(delta_end, q_end, end(&out.qd[0])) - start;
    assert!(
        (stored - e.stored_j).abs() <= 1e-9 * e.input_j,
        "stored {stored} vs {}",
        e.stored_j
    );
}

#[test]
fn bad_laws_are_refused_at_their_location() {
    let p = "  kst: {value: 1e5, unit: N/m}\n  F: {value: 10, unit: N}\n";
    let cases = [
        (
            "k: kst, curve: {deflection: [0, 1], force: [0, 10]}",
            "replaces `k`",
        ),
        (
            "curve: {deflection: [0, 2, 1], force: [0, 1, 2]}",
            "increase strictly",
        ),
        (
            "curve: {deflection: [0, 1, 2], force: [0, 5, 2]}",
            "must not decrease",
        ),
        (
            "curve: {deflection: [0], force: [0]}",
            "at least two points",
        ),
        ("curve: {deflection: [0, .nan], force: [0, 1]}", "not"),
        (
            "damper_curve: {velocity: [0.1, 0.2], force: [1, 2]}",
            "velocity 0, force 0",
        ),
        ("k: kst, stop: {k: kst}", "needs `compression`"),
        ("k: kst, stop: {compression: -1, k: kst}", "at least 0"),
        ("k: kst, friction: {force: kst}", "used as a force"),
    ];
    for (axis, want) in cases {
        let err = model(&mass_on(10.0, p, axis)).unwrap_err();
        assert!(err.contains(want), "{axis}: {err}");
        assert!(err.starts_with("p.yaml:"), "{axis}: located: {err}");
    }
}

#[test]
fn the_balance_holds_with_curves_and_stribeck_friction_too() {
    let params =
        "  kst: {value: 3e5, unit: N/m}\n  F: {value: 20, unit: N}\n  Fs: {value: 35, unit: N}\n";
    let axis = "curve: {deflection: [-20, 0, 10, 20, 30], force: [-300, 0, 200, 500, 1000]}, \
                damper_curve: {velocity: [-0.5, 0, 0.2, 0.5], force: [-150, 0, 120, 200]}, \
                stop: {compression: 8, rebound: 8, k: kst, exponent: 1.5}, \
                friction: {force: F, static: Fs, stribeck_velocity: 0.02}";
    let desc = model(&mass_on(30.0, params, axis)).unwrap();
    let dt = 1e-3;
    let out = run(&desc, 9.81, sine(2.5, 9.0, dt, 4.0), dt, 4);
    let e = out.energy;
    assert!(out.events.iter().any(|e| e.kind == EventKind::StopContact));
    assert!(out.events.iter().any(|e| e.kind == EventKind::Slip));
    let imbalance = e.input_j - e.dissipated_j - e.stored_j;
    assert!(
        imbalance.abs() <= 1e-6 * e.input_j,
        "imbalance {imbalance:e} of {} J",
        e.input_j
    );
}

/// `simulate::equations` (what `simulate --equations` writes for another solver) holds the
/// shipped example's equations as the spec states them: at the dumped equilibrium every DOF
/// that no curve element touches is in balance, `w = Σ r_e k_e Δ_e` with `Δ_e = r_e·q + s_e·u`
/// recomputed here from the dumped rows; the stop's contacts sit at the spec's 40 mm from
/// that equilibrium each way; the friction is the spec's 40 N.
#[test]
fn the_equations_for_other_solvers_are_the_example_as_specified() {
    let path =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("model-spec/examples/suspension-endstops.yaml");
    let m = seatdyn_spec::load_model(&path).unwrap();
    let desc = seatdyn_derive::derive(&m).unwrap().description;
    let p = desc.defaults();
    let z0 = sine(2.0, 1.0, 1e-3, 0.1);
    let req = Request {
        params: &p,
        gravity: 9.80665,
        inputs: vec![vec![0.0; z0.len()], z0],
        dt: 1e-3,
        substeps: 2,
    };
    let eq = simulate::equations(&desc, &req).unwrap();
    let u: Vec<f64> = eq.histories.iter().map(|h| h[0]).collect();
    let n = eq.dof.len();
    let mut balance = eq.gravity_load.clone();
    let mut curved = vec![false; n];
    for e in &eq.elements {
        let d: f64 = e
            .dof_row
            .iter()
            .map(|&(i, r)| r * eq.q_static[i])
            .sum::<f64>()
            + e.input_row.iter().zip(&u).map(|(s, u)| s * u).sum::<f64>();
        for &(i, r) in &e.dof_row {
            balance[i] -= r * e.k * d;
            curved[i] |= e.curve.is_some();
        }
        if let Some(s) = e.stop {
            assert!((s.upper - d - 0.04).abs() < 1e-12 && (d - s.lower - 0.04).abs() < 1e-12);
        }
        if let Some(f) = e.friction {
            assert_eq!((f[0], f[1]), (40.0, 40.0), "{}", e.name);
        }
    }
    let weight = eq.gravity_load.iter().fold(0.0f64, |a, w| a.max(w.abs()));
    for i in (0..n).filter(|&i| !curved[i]) {
        assert!(
            balance[i].abs() < 1e-9 * weight,
            "{}: {}",
            eq.dof[i],
            balance[i]
        );
    }
    assert!(curved.iter().any(|&c| c) && curved.iter().any(|&c| !c));
    assert_eq!(eq.elements.iter().filter(|e| e.stop.is_some()).count(), 1);
}

/// `--large-motion` runs the same laws: on a mass moving along a fixed world axis the
/// exact kinematics are the linear rows, so its stops, friction and active set must give
/// the linear kinematics' run (the same events, histories to 1e-9 of the stroke), and its
/// stored energy is the closed form's as the default one's is.
#[test]
fn large_motion_runs_the_same_laws_where_the_kinematics_are_linear() {
    let desc = stopped_mass();
    let dt = 1e-3;
    let z0 = sine(3.0, 8.0, dt, 3.0);
    let p = desc.defaults();
    let req = Request {
        params: &p,
        gravity: 9.81,
        inputs: vec![vec![0.0; z0.len()], z0],
        dt,
        substeps: 4,
    };
    let lin = simulate::simulate(&desc, &req).unwrap();
    let big = simulate::simulate_large_motion(&desc, &req).unwrap();
    assert!(
        (lin.q_static[0] - big.q_static[0]).abs() <= 1e-14,
        "the same equilibrium"
    );
    let stroke = lin.q[0].iter().fold(0.0f64, |a, x| a.max(x.abs()));
    for (series, name) in [(&lin.q[0], "q"), (&lin.force[0], "force")] {
        let other = if name == "q" {
            &big.q[0]
        } else {
            &big.force[0]
        };
        let scale = series.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let worst = series
            .iter()
            .zip(other)
            .fold(0.0f64, |a, (x, y)| a.max((x - y).abs()));
        assert!(worst <= 1e-9 * scale, "{name}: {worst:e} of {scale:e}");
    }
    assert!(stroke > 0.005, "reaches the stop: {stroke}");
    let kinds = |o: &simulate::Outcome| o.events.iter().map(|e| e.kind).collect::<Vec<_>>();
    assert_eq!(kinds(&lin), kinds(&big));
    for (a, b) in lin.events.iter().zip(&big.events) {
        assert!((a.t_s - b.t_s).abs() <= dt / 4.0 + 1e-12, "{a:?} vs {b:?}");
    }
    let (el, eb) = (lin.energy, big.energy);
    assert!((el.stored_j - eb.stored_j).abs() <= 1e-6 * el.input_j);
    assert!((el.dissipated_j - eb.dissipated_j).abs() <= 1e-6 * el.input_j);
}
