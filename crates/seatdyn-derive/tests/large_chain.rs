//! Large models (issue 27 item 20): a vertical chain of point masses on springs and
//! dampers, body 0 on the floor. Its K and C are the tridiagonal matrices written below
//! from the physics (not from the derivation), and the derivation must give them exactly,
//! decide well-posedness from the sparse rows, and take well under a second at 2000 DOFs
//! (it took 44 s when every check decomposed dense matrices).

use seatdyn_derive::{derive, ill_posed, Derived};
use std::path::Path;
use std::time::Instant;

const M: f64 = 3.0;
const K: f64 = 40_000.0;
const C: f64 = 150.0;

/// The chain's two files; `cut` leaves out the spring and damper under that body, so the
/// bodies from it up float.
fn load(n: usize, cut: Option<usize>) -> seatdyn_spec::ResolvedModel {
    let mut part = format!(
        "part: chain\nrole: occupant\nlength_unit: mm\nparameters:\n  m: {{value: {M}, unit: kg}}\n  k: {{value: {K}, unit: N/m}}\n  c: {{value: {C}, unit: N*s/m}}\nbodies:\n"
    );
    for i in 0..n {
        part += &format!(
            "  - {{name: b{i}, mass: m, dofs: [z], dof_names: [z{i}], cg: [0, {}]}}\n",
            10 * i
        );
    }
    part += "elements:\n";
    for i in 0..n {
        let to = if i == 0 {
            "ground".to_string()
        } else {
            format!("b{}", i - 1)
        };
        if Some(i) == cut {
            continue;
        }
        part += &format!(
            "  - contact: {{name: s{i}, point: b{i}, to: {to}, axes: [{{name: z, axis: z, k: k, c: c}}]}}\n"
        );
    }
    let model = "model: chain\ndescription: springs in series\nparts:\n  - file: part.yaml\n";
    let read = move |p: &Path| -> std::io::Result<String> {
        Ok(if p.ends_with("part.yaml") {
            part.clone()
        } else {
            model.to_string()
        })
    };
    seatdyn_spec::load_model_with(Path::new("chain.yaml"), &read).expect("the chain loads")
}

/// `a` on the diagonal except `a/2` at the free end, `−a/2` beside it: `Σ a r rᵀ` of
/// springs in series with one end on the floor, entry by entry.
fn tridiagonal(n: usize, a: f64, i: usize, j: usize) -> f64 {
    match i.abs_diff(j) {
        0 if i + 1 == n => a,
        0 => 2.0 * a,
        1 => -a,
        _ => 0.0,
    }
}

fn check_matrices(d: &Derived, n: usize) {
    let p = d.description.defaults();
    let (k, c, m) = (d.stiffness.eval(&p), d.damping.eval(&p), d.mass.eval(&p));
    for i in 0..n {
        for j in 0..n {
            assert!(
                (k[(i, j)] - tridiagonal(n, K, i, j)).abs() <= 1e-13 * K,
                "K[{i},{j}]"
            );
            assert!(
                (c[(i, j)] - tridiagonal(n, C, i, j)).abs() <= 1e-13 * C,
                "C[{i},{j}]"
            );
            assert_eq!(m[(i, j)], if i == j { M } else { 0.0 });
        }
    }
    // The floor drives body 0 alone, through its spring and damper: f_c's z0 and ż0
    // columns (x0, z0, ẋ0, ż0).
    let f = d.input.eval(&p);
    for i in 0..n {
        assert_eq!(f[(i, 1)], if i == 0 { K } else { 0.0 });
        assert_eq!(f[(i, 3)], if i == 0 { C } else { 0.0 });
    }
}

#[test]
fn a_600_dof_spring_chain_is_the_tridiagonal_assembly() {
    let d = derive(&load(600, None)).expect("derives");
    check_matrices(&d, 600);
    assert_eq!(ill_posed(&d.description, &d.description.defaults()), None);
}

#[test]
fn a_2000_dof_chain_derives_in_well_under_a_second() {
    let model = load(2000, None);
    let t = Instant::now();
    let d = derive(&model).expect("derives");
    let took = t.elapsed().as_secs_f64();
    // About 0.05 s in a release build on a quiet machine; 44 s before the sparse checks.
    // The bound leaves room for a debug build and five other builds on two cores.
    assert!(took < 5.0, "derive took {took:.2} s");
    check_matrices(&d, 2000);
}

#[test]
fn a_large_chain_cut_loose_is_a_free_mode_naming_the_floating_bodies() {
    let e = derive(&load(800, Some(300))).expect_err("the bodies above the cut float");
    let msg = e.to_string();
    assert!(msg.contains("free (zero-stiffness) mode"), "{msg}");
    // Bodies 300…799 move together: named up to twelve, then counted.
    assert!(msg.contains("and 488 more"), "{msg}");
    let named: Vec<usize> = msg
        .split(|ch: char| !ch.is_ascii_alphanumeric())
        .filter_map(|w| w.strip_prefix('z')?.parse().ok())
        .collect();
    assert_eq!(named.len(), 12, "{msg}");
    assert!(
        named.iter().all(|&i| i >= 300),
        "a grounded body named: {msg}"
    );
    assert!(msg.len() < 600, "{} bytes", msg.len());
}

#[test]
fn a_large_chain_with_one_extreme_spring_is_ill_conditioned_not_free() {
    let model = load(400, None);
    let d = derive(&model).expect("derives").description;
    let mut p = d.defaults();
    let k = d.param_index("k").unwrap();
    // Every spring at once is still the same chain; one parameter for all of them, so
    // scale the mass instead: 1e-30 kg beside 40 kN/m rings above 1 MHz.
    p[d.param_index("m").unwrap()] = 1e-30;
    let msg = ill_posed(&d, &p).expect("refused");
    assert!(
        msg.contains("natural frequency") || msg.contains("ill-conditioned"),
        "{msg}"
    );
    p[k] = 0.0;
    p[d.param_index("m").unwrap()] = M;
    let msg = ill_posed(&d, &p).expect("no springs at all: free");
    assert!(msg.contains("free"), "{msg}");
}
