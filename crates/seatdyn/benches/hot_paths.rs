//! Hot paths named in the issues (figures in docs/performance.md):
//! - frequency response of case3-21, all 20 DOFs, both inputs, 1000 frequencies;
//! - weighted absorbed power of case3-21 over 1..20 Hz, both inputs, after a change of the
//!   seat parameters (the optimiser's inner loop).

use criterion::{criterion_group, criterion_main, Criterion};
use seatdyn::frf::{grid, FrfSolver, Input};
use seatdyn::power::{thesis_grid, Amplitude, PowerEvaluator, PowerOptions};
use seatdyn::system::{LinearSystem, C64};
use std::hint::black_box;

fn frf(c: &mut Criterion) {
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let p = d.defaults();
    let f = grid(0.02, 20.0, 0.02);
    assert_eq!(f.len(), 1000);
    let sys = LinearSystem::new(&d, &p);
    let both = [Input::x0(), Input::z0()];
    // The target row (issue 21): set-up and sweep, the 640 kB of outputs reused between
    // calls as a caller sweeping repeatedly would; the next row allocates them afresh
    // (glibc then maps them from the OS and page-faults them in on every call).
    let mut outs = Vec::new();
    c.bench_function("frf case3-21 1000 freqs x 2 inputs (setup + sweep)", |b| {
        b.iter(|| {
            let s = FrfSolver::new(black_box(&sys));
            s.sweep_many_into(&f, &both, &mut outs);
            black_box(&outs);
        })
    });
    c.bench_function(
        "frf case3-21 1000 freqs x 2 inputs (setup + sweep, fresh outputs)",
        |b| {
            b.iter(|| {
                let s = FrfSolver::new(black_box(&sys));
                black_box(s.sweep_many(&f, &both))
            })
        },
    );
    c.bench_function("frf case3-21 modal setup only", |b| {
        b.iter(|| black_box(FrfSolver::new(black_box(&sys))))
    });
    let a = sys.state_space().a;
    c.bench_function("schur eigenvalues 40x40", |b| {
        b.iter(|| black_box(seatdyn::eigenvalues(black_box(&a))))
    });
    let s = FrfSolver::new(&sys);
    c.bench_function("frf case3-21 1000 freqs x 2 inputs (sweep only)", |b| {
        b.iter(|| {
            s.sweep_many_into(&f, &both, &mut outs);
            black_box(&outs);
        })
    });
    let mut out = vec![C64::new(0.0, 0.0); 2 * d.n_dof()];
    c.bench_function(
        "frf case3-21 one frequency x 2 inputs (point kernel)",
        |b| {
            b.iter(|| {
                s.responses_into(black_box(2.0 * std::f64::consts::PI * 5.0), &both, &mut out);
                black_box(&out);
            })
        },
    );
    let direct = FrfSolver::direct(&sys);
    c.bench_function(
        "frf case3-21 1000 freqs x 2 inputs (direct LU reference)",
        |b| {
            b.iter(|| {
                black_box((
                    direct.sweep(&f, &Input::x0()),
                    direct.sweep(&f, &Input::z0()),
                ))
            })
        },
    );
}

fn power(c: &mut Criterion) {
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let base = d.defaults();
    let seat = seatdyn::design::seat_parameters(&d);
    let opts = PowerOptions {
        weighted: true,
        amplitude: Amplitude::Acceleration(1.0),
        ..Default::default()
    };
    let ev = PowerEvaluator::new(&d, &base, &seat, &thesis_grid(), &opts);
    let vals: Vec<f64> = seat.iter().map(|i| base[*i] * 0.7).collect();
    c.bench_function(
        "weighted power case3-21 1..20 Hz, seat params changed",
        |b| b.iter(|| black_box(ev.total(black_box(&vals)))),
    );
    c.bench_function("power evaluator setup case3-21", |b| {
        b.iter(|| black_box(PowerEvaluator::new(&d, &base, &seat, &thesis_grid(), &opts)))
    });
    // The constrained objective: power, peak travel and static sag of every varying element.
    c.bench_function(
        "constrained objective case3-21 (power + travel + sag, evaluate_fast)",
        |b| b.iter(|| black_box(ev.evaluate_fast(black_box(&vals)))),
    );
    c.bench_function(
        "constrained objective case3-21 (general path, evaluate)",
        |b| b.iter(|| black_box(ev.evaluate(black_box(&vals)))),
    );
}

/// The 600-DOF chain of tests/large_chain.rs: 200 rigid bodies on bushings.
fn chain_model() -> seatdyn_core::ModelDescription {
    chain_spec(None)
}

/// The chain with the translational damping of bushing `e37` doubled (`c_odd`): no longer
/// classically damped, so `modes` takes the general path.
fn non_classical_chain_model() -> seatdyn_core::ModelDescription {
    chain_spec(Some(37))
}

/// The chain's spec, with bushing `odd`'s translational damping doubled if given.
fn chain_spec(odd: Option<usize>) -> seatdyn_core::ModelDescription {
    let mut part = String::from("part: chain\nrole: occupant\nlength_unit: mm\nparameters:\n  m: {value: 2, unit: kg}\n  I: {value: 0.01, unit: kg*m^2}\n  k: {value: 50000, unit: N/m}\n  c: {value: 100, unit: N*s/m}\n  kr: {value: 500, unit: N*m/rad}\n  cr: {value: 1, unit: N*m*s/rad}\n");
    if odd.is_some() {
        part += "  c_odd: {value: 200, unit: N*s/m}\n";
    }
    part += "bodies:\n";
    for i in 0..200i64 {
        part += &format!(
            "  - {{name: b{i}, mass: m, inertia: I, cg: [{}, 0], points: {{j: [{}, 0]}}}}\n",
            100 * i,
            100 * i - 50
        );
    }
    part +=
        "elements:\n  - bushing: {name: e0, at: b0.j, to: ground, k: k, c: c, kr: kr, cr: cr}\n";
    for i in 1..200 {
        let c = if Some(i) == odd { "c_odd" } else { "c" };
        part += &format!(
            "  - bushing: {{name: e{i}, at: b{i}.j, to: b{}, k: k, c: {c}, kr: kr, cr: cr}}\n",
            i - 1
        );
    }
    let model = "model: chain\ndescription: chain\nparts:\n  - file: chain-part.yaml\n";
    let read = |p: &std::path::Path| -> std::io::Result<String> {
        Ok(if p.ends_with("chain-part.yaml") {
            part.clone()
        } else {
            model.to_string()
        })
    };
    let m = seatdyn_spec::load_model_with(std::path::Path::new("chain.yaml"), &read).unwrap();
    seatdyn_derive::derive(&m).unwrap().description
}

fn chain(c: &mut Criterion) {
    let d = chain_model();
    let p = d.defaults();
    let f = thesis_grid();
    let mut g = c.benchmark_group("chain600");
    g.sample_size(10);
    g.bench_function("frf 20 freqs (cost-aware: banded)", |b| {
        b.iter(|| {
            black_box(seatdyn::frf::FrequencyResponse::compute(
                &d,
                &p,
                &f,
                Input::z0(),
            ))
        })
    });
    g.bench_function("power 20 freqs (cost-aware: banded)", |b| {
        b.iter(|| {
            black_box(seatdyn::power::absorbed_power(
                &d,
                &p,
                &f,
                &PowerOptions::default(),
            ))
        })
    });
    let sys = LinearSystem::new(&d, &p);
    g.bench_function("20 dense complex LU solves (reference)", |b| {
        b.iter(|| {
            for hz in &f {
                let w = 2.0 * std::f64::consts::PI * hz;
                black_box(
                    sys.dynamic_stiffness(w)
                        .lu()
                        .solve(&sys.load(w, Input::z0().as_array())),
                );
            }
        })
    });
    g.finish();
}

/// `modes` of the 600-DOF chain: classically damped (C = 0.002 K, poles mode by mode from
/// the undamped modes) and with one bushing's damping doubled (the dense eigen path of the
/// 1200-row state matrix).
fn chain_modes(c: &mut Criterion) {
    let classical = chain_model();
    let general = non_classical_chain_model();
    let mut g = c.benchmark_group("chain600");
    g.sample_size(10);
    g.bench_function("modes (classical damping path)", |b| {
        b.iter(|| black_box(seatdyn::modes::modes(&classical, &classical.defaults())))
    });
    g.bench_function("modes (non-classical, general path)", |b| {
        b.iter(|| black_box(seatdyn::modes::modes(&general, &general.defaults())))
    });
    g.finish();
}

fn ride(c: &mut Criterion) {
    use seatdyn::ride::{random_grid, spectrum, RandomInput, Simulator};
    use seatdyn::road::{synthesize, RoadClass, RoadPsd};
    use std::path::{Path, PathBuf};
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let read = |p: &Path| std::fs::read_to_string(root.join(p));
    let m = seatdyn_spec::load_model_composed(
        Path::new("model-spec/models/case3-21.yaml"),
        &[PathBuf::from("model-spec/vehicles/quarter-car.yaml")],
        &read,
    )
    .unwrap();
    let d = seatdyn_derive::derive(&m).unwrap().description;
    let p = d.defaults();
    let v = 60.0 / 3.6;
    let road = RoadPsd::class(RoadClass::C);
    let fs = 1000.0;
    let z0 = synthesize(&road, v, 600.0, 1.0 / fs, 1).unwrap();
    let x0 = vec![0.0; z0.len()];
    let sim = Simulator::new(&d, &p, 1.0 / fs).unwrap();
    let mut g = c.benchmark_group("ride");
    g.sample_size(10);
    g.bench_function(
        "simulate case3-21 on the quarter car, 10 min at 1 kHz",
        |b| b.iter(|| black_box(sim.run(black_box(&x0), &z0).unwrap())),
    );
    let grid = random_grid(400);
    let zf = |f: f64| road.temporal(f, v);
    let zero = |_: f64| 0.0;
    g.bench_function(
        "frequency-domain ride evaluation, one road and speed",
        |b| {
            b.iter(|| {
                black_box(spectrum(&d, &p, &RandomInput { x0: &zero, z0: &zf }, &grid).unwrap())
            })
        },
    );
    g.finish();
}

fn optimize(c: &mut Criterion) {
    use seatdyn::design::{default_limits, optimize, SeatProblem};
    use seatdyn::optimize::Settings;
    let mut g = c.benchmark_group("optimise");
    g.sample_size(10);
    for (name, amp, label) in [
        (
            "case2-21",
            Amplitude::Displacement(0.005),
            "case2-21 displacement",
        ),
        (
            "case2-21",
            Amplitude::Acceleration(1.0),
            "case2-21 acceleration",
        ),
        (
            "case3-21",
            Amplitude::Displacement(0.005),
            "case3-21 displacement",
        ),
        (
            "case3-21",
            Amplitude::Acceleration(1.0),
            "case3-21 acceleration",
        ),
    ] {
        let d = seatdyn_models::by_name(name).unwrap();
        let vars = seatdyn::design::declared_variables(&d);
        let opts = PowerOptions {
            weighted: true,
            amplitude: amp,
            ..Default::default()
        };
        g.bench_function(format!("{label}, constrained, setup + DE + polish"), |b| {
            b.iter(|| {
                let p = SeatProblem::new(
                    &d,
                    &d.defaults(),
                    vars.clone(),
                    &thesis_grid(),
                    &opts,
                    default_limits(&d, &vars),
                )
                .unwrap();
                black_box(optimize(&p, &Settings::default(), &mut |_, _, _| {}))
            })
        });
    }
    g.finish();
}

criterion_group!(benches, frf, power, ride, optimize, chain, chain_modes);
criterion_main!(benches);
