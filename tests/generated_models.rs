//! The committed generated modules agree with the specs: they are not stale, and their
//! static matrices equal the run-time derivation of every shipped spec.

use nalgebra::DMatrix;
use seatdyn_suite::*;

#[test]
fn generated_files_are_up_to_date() {
    let stale = seatdyn_codegen::check(&root()).expect("codegen runs");
    assert!(
        stale.is_empty(),
        "stale generated files (run `cargo xtask codegen`): {:?}",
        stale.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    );
}

fn dm<const R: usize, const C: usize>(m: nalgebra::SMatrix<f64, R, C>) -> DMatrix<f64> {
    DMatrix::from_iterator(R, C, m.iter().cloned())
}

macro_rules! check_model {
    ($module:ident, $spec:expr) => {{
        use seatdyn_models::$module as g;
        let d = derive_spec(std::path::Path::new($spec));
        let desc = &d.description;
        assert_eq!(g::description(), *desc, "description differs for {}", $spec);
        let p = g::Params::default();
        let v = p.to_vec();
        assert_eq!(v, desc.defaults());
        let runtime = desc.matrices(&v);
        let gens = [
            ("M", dm(g::mass(&p)), runtime.m.clone()),
            ("C", dm(g::damping(&p)), runtime.c.clone()),
            ("K", dm(g::stiffness(&p)), runtime.k.clone()),
            ("f_c", dm(g::input(&p)), runtime.f_c.clone()),
        ];
        for (name, a, b) in gens {
            let tol = 1e-12 * max_abs(&b).max(1.0);
            let diff = max_abs(&(&a - &b));
            assert!(
                diff <= tol,
                "{} {name}: generated vs run-time differ by {diff}",
                $spec
            );
        }
        // Also with parameters far from the defaults (each its own value).
        let q: Vec<f64> = v
            .iter()
            .enumerate()
            .map(|(i, x)| x * (1.0 + 0.1 * i as f64))
            .collect();
        let pq = g::Params::from_slice(&q).unwrap();
        let r2 = desc.matrices(&q);
        assert!(max_abs(&(dm(g::stiffness(&pq)) - &r2.k)) <= 1e-12 * max_abs(&r2.k));
        assert!(max_abs(&(dm(g::damping(&pq)) - &r2.c)) <= 1e-12 * max_abs(&r2.c));
        assert!(max_abs(&(dm(g::input(&pq)) - &r2.f_c)) <= 1e-12 * max_abs(&r2.f_c));
        assert!(max_abs(&(dm(g::mass(&pq)) - &r2.m)) <= 1e-12 * max_abs(&r2.m));
        assert_eq!(g::N_DOF, desc.n_dof());
        g::N_DOF
    }};
}

#[test]
fn generated_equals_runtime_derivation_for_every_shipped_spec() {
    let specs = shipped_specs();
    let names: Vec<String> = specs.iter().map(|p| p.display().to_string()).collect();
    assert_eq!(
        names.len(),
        seatdyn_models::MODELS.len(),
        "every spec has a generated module: {names:?}"
    );
    assert_eq!(
        check_model!(case1_21, "model-spec/models/case1-21.yaml"),
        14
    );
    assert_eq!(
        check_model!(case2_21, "model-spec/models/case2-21.yaml"),
        18
    );
    assert_eq!(
        check_model!(case3_21, "model-spec/models/case3-21.yaml"),
        20
    );
    assert_eq!(check_model!(case1_0, "model-spec/models/case1-0.yaml"), 14);
    assert_eq!(check_model!(case2_0, "model-spec/models/case2-0.yaml"), 18);
    assert_eq!(check_model!(case3_0, "model-spec/models/case3-0.yaml"), 20);
}

#[test]
fn thesis_dof_order() {
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let names: Vec<&str> = d.dofs.iter().map(|x| x.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "x_st", "z_st", "x_c", "z_c", "x_bc", "z_bc", "x1", "z1", "th1", "x2", "z2", "th2",
            "x3", "z3", "th3", "x4", "z4", "th4", "x5", "z5"
        ]
    );
    let c2: Vec<String> = seatdyn_models::by_name("case2-21")
        .unwrap()
        .dofs
        .iter()
        .map(|x| x.name.clone())
        .collect();
    assert_eq!(c2[..4], ["x_c", "z_c", "x_bc", "z_bc"]);
    let c1: Vec<String> = seatdyn_models::by_name("case1-0")
        .unwrap()
        .dofs
        .iter()
        .map(|x| x.name.clone())
        .collect();
    assert_eq!(c1[0], "x1");
    assert_eq!(c1.len(), 14);
}

#[test]
fn every_built_in_description_equals_its_run_time_derivation() {
    for (name, description) in seatdyn_models::MODELS {
        let generated = description();
        let derived = derive_spec(std::path::Path::new(&generated.source)).description;
        assert_eq!(generated, derived, "{name}: generated description is stale");
    }
}
