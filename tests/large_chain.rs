//! A 600-DOF chain (200 rigid bodies on bushings, the spec written here into a temporary
//! folder): the frequency response and the absorbed power take the banded direct path,
//! agree with dense solves and balance the power the floor delivers. What they cost against
//! 20 dense complex solves is measured by the `chain600` benchmarks beside numpy's
//! (`bench/peers.py`, docs/performance.md), not asserted here: a timed test on a shared
//! machine measures the machine.

use seatdyn::frf::{FrfSolver, Input, Path as SolverPath};
use seatdyn::power::{absorbed_power, floor_power, DamperSet, PowerOptions};
use seatdyn::system::LinearSystem;
use seatdyn_core::ModelDescription;
use std::f64::consts::PI;

const BODIES: usize = 200;

/// The chain's spec (`seatdyn_suite::chain`), written into `dir`.
fn chain_spec(dir: &std::path::Path) -> std::path::PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    std::fs::write(
        dir.join("chain-part.yaml"),
        seatdyn_suite::chain::part_text(BODIES),
    )
    .unwrap();
    let model = dir.join("chain.yaml");
    std::fs::write(&model, seatdyn_suite::chain::model_text(BODIES)).unwrap();
    model
}

/// The chain, written and derived once for the whole binary: the tests run in parallel, and
/// each writing the same spec files while another read them gave a half-written file.
fn chain() -> ModelDescription {
    static CHAIN: std::sync::OnceLock<ModelDescription> = std::sync::OnceLock::new();
    CHAIN
        .get_or_init(|| {
            let dir = std::env::temp_dir().join(format!("seatdyn-chain-{}", std::process::id()));
            let path = chain_spec(&dir);
            let m = seatdyn_spec::load_model(&path).expect("the chain loads");
            let d = seatdyn_derive::derive(&m).expect("derives").description;
            let _ = std::fs::remove_dir_all(&dir);
            d
        })
        .clone()
}

#[test]
fn chain_takes_the_banded_path_and_matches_dense_solves() {
    let d = chain();
    assert_eq!(d.n_dof(), 3 * BODIES);
    let sys = LinearSystem::new(&d, &d.defaults());
    let fast = FrfSolver::for_grid(&sys, 20);
    assert!(
        matches!(fast.path(), SolverPath::Banded { kl, ku } if kl <= 6 && ku <= 6),
        "{:?}",
        fast.path()
    );
    let dense = FrfSolver::direct(&sys);
    for f in [0.7, 3.3, 19.0] {
        for u in [Input::x0(), Input::z0()] {
            let (a, b) = (fast.response(f, &u), dense.response(f, &u));
            let err = (&a - &b).norm() / b.norm();
            assert!(err < 1e-10, "{f} Hz: relative difference {err}");
        }
    }
    // Many frequencies on a model this size: the modal set-up pays for itself only when
    // the band is wide; this one stays banded.
    assert!(matches!(
        FrfSolver::for_grid(&sys, 100_000).path(),
        SolverPath::Banded { .. }
    ));
}

/// Energy balance: the dampers dissipate exactly what the floor delivers, computed
/// independently from the floor's reaction forces (`floor_power`, dense solve).
#[test]
fn chain_power_balances_the_floor() {
    let d = chain();
    let p = d.defaults();
    let opts = PowerOptions {
        dampers: DamperSet::All,
        ..Default::default()
    };
    let f = [1.0, 4.0, 13.0];
    let ap = absorbed_power(&d, &p, &f, &opts);
    for (j, hz) in f.iter().enumerate() {
        let a = opts.amplitude.displacement(2.0 * PI * hz);
        let delivered = floor_power(&d, &p, *hz, Input::both(a, 0.0, 0.0))
            + floor_power(&d, &p, *hz, Input::both(0.0, a, 0.0));
        let absorbed = ap.per_freq()[j];
        assert!(
            (absorbed - delivered).abs() <= 1e-9 * delivered,
            "{hz} Hz: {absorbed} vs {delivered}"
        );
    }
}
