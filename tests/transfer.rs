//! Transfer functions (`seatdyn::transfer`) against closed forms and against the frequency
//! response computed by a direct solve of `(K − ω²M + iωC) q = (f_k + iω f_v) u`.

use nalgebra::DMatrix;
use seatdyn::system::{LinearSystem, C64};
use seatdyn::transfer::{output_row, transfer_function, TransferFunction};
use seatdyn_core::ModelDescription;

fn system(m: &[f64], c: DMatrix<f64>, k: DMatrix<f64>, fk: &[f64], fv: &[f64]) -> LinearSystem {
    let n = m.len();
    let col = |v: &[f64]| {
        let mut f = DMatrix::zeros(n, 2);
        for i in 0..n {
            f[(i, 1)] = v[i];
        }
        f
    };
    LinearSystem {
        n,
        m: DMatrix::from_diagonal(&nalgebra::DVector::from_column_slice(m)),
        c,
        k,
        fk: col(fk),
        fc: col(fv),
    }
}

fn unit_row(n: usize, i: usize) -> seatdyn::transfer::OutputRow {
    let mut row = nalgebra::DVector::zeros(n);
    row[i] = 1.0;
    seatdyn::transfer::OutputRow {
        row,
        feedthrough: [0.0, 0.0],
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

/// Sorted by real then imaginary part, for comparing root sets.
fn sorted(v: &[C64]) -> Vec<C64> {
    let mut v = v.to_vec();
    v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    v
}

#[test]
fn one_mass_on_a_spring_and_damper_has_the_textbook_transfer_function() {
    // m ẍ + c (ẋ − ż0) + k (x − z0) = 0  ⇒  H(s) = (c s + k) / (m s² + c s + k)
    let (m, c, k) = (80.0, 1200.0, 6.0e4);
    let sys = system(
        &[m],
        DMatrix::from_element(1, 1, c),
        DMatrix::from_element(1, 1, k),
        &[k],
        &[c],
    );
    let tf = transfer_function(&sys, 1, &unit_row(1, 0)).unwrap();
    assert_eq!(tf.zeros.len(), 1);
    assert!(close(tf.zeros[0].re, -k / c, 1e-12) && tf.zeros[0].im == 0.0);
    assert!(close(tf.gain, c / m, 1e-12), "gain {}", tf.gain);
    // Poles: −ζωn ± iωn√(1−ζ²)
    let wn = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let p = sorted(&tf.poles);
    assert!(close(p[0].re, -zeta * wn, 1e-12));
    assert!(close(p[1].im, wn * (1.0 - zeta * zeta).sqrt(), 1e-12));
    assert!(close(p[0].im, -wn * (1.0 - zeta * zeta).sqrt(), 1e-12));
    // Coefficients, highest power first: [c/m, k/m] over [1, c/m, k/m].
    let num = tf.numerator();
    let den = tf.denominator();
    assert!(close(num[0], c / m, 1e-12) && close(num[1], k / m, 1e-12));
    assert!(den[0] == 1.0 && close(den[1], c / m, 1e-12) && close(den[2], k / m, 1e-12));
}

#[test]
fn two_mass_chain_has_relative_degree_two_and_the_springs_corner_zeros() {
    // floor –(k1, c1)– m1 –(k2, c2)– m2: x2/z0 = (k1 + c1 s)(k2 + c2 s) / det(Z(s)), so the
    // zeros of the top mass are −k1/c1 and −k2/c2 and the gain is c1 c2 / (m1 m2).
    let (m1, m2, k1, c1, k2, c2) = (40.0, 55.0, 9.0e4, 900.0, 3.0e4, 1500.0);
    let k = DMatrix::from_row_slice(2, 2, &[k1 + k2, -k2, -k2, k2]);
    let c = DMatrix::from_row_slice(2, 2, &[c1 + c2, -c2, -c2, c2]);
    let sys = system(&[m1, m2], c, k, &[k1, 0.0], &[c1, 0.0]);
    let top = transfer_function(&sys, 1, &unit_row(2, 1)).unwrap();
    let z = sorted(&top.zeros);
    assert_eq!(z.len(), 2);
    assert!(close(z[0].re, -k1 / c1, 1e-10), "{z:?}");
    assert!(close(z[1].re, -k2 / c2, 1e-10), "{z:?}");
    assert!(z.iter().all(|z| z.im.abs() < 1e-9));
    assert!(close(top.gain, c1 * c2 / (m1 * m2), 1e-10), "{}", top.gain);
    // The bottom mass: x1/z0 = (k1 + c1 s)(m2 s² + c2 s + k2) / det: gain c1/m1, three zeros.
    let bottom = transfer_function(&sys, 1, &unit_row(2, 0)).unwrap();
    assert_eq!(bottom.zeros.len(), 3);
    assert!(close(bottom.gain, c1 / m1, 1e-10));
    let wn2 = (k2 / m2).sqrt();
    let zeta2 = c2 / (2.0 * (k2 * m2).sqrt());
    let zb = sorted(&bottom.zeros);
    assert!(zb.iter().any(|z| close(z.re, -k1 / c1, 1e-10)));
    assert!(zb.iter().any(|z| close(z.re, -zeta2 * wn2, 1e-10)
        && close(z.im.abs(), wn2 * (1.0 - zeta2 * zeta2).sqrt(), 1e-10)));
    // No input reaches a model through an absent column: x0 gives H ≡ 0.
    let none = transfer_function(&sys, 0, &unit_row(2, 1)).unwrap();
    assert_eq!((none.gain, none.zeros.len()), (0.0, 0));
}

/// The factored `H(iω)` against a direct solve on a geometric grid 0.1 … 100 Hz: the
/// largest difference relative to the response there, from 0.5 Hz up (the thesis's band
/// starts at 0.5 Hz; below it, responses that vanish at 0 Hz, like a vertical DOF under x0,
/// fall towards the rounding of their zeros near the origin), and the largest over the
/// whole grid relative to the peak response. The worst cases are the weak couplings of x0
/// into vertical DOFs (about 4e-6 and 7e-9 of the peak).
fn worst_against_direct(
    desc: &ModelDescription,
    sys: &LinearSystem,
    input: usize,
    out: &str,
    tf: &TransferFunction,
) -> (f64, f64) {
    let r = output_row(desc, out).unwrap();
    let (mut pointwise, mut peak, mut diff): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for j in 0..60 {
        let f = 0.1 * 1000f64.powf(j as f64 / 59.0);
        let w = 2.0 * std::f64::consts::PI * f;
        let mut u = [C64::new(0.0, 0.0); 2];
        u[input] = C64::new(1.0, 0.0);
        let q = sys.solve(w, &u).unwrap();
        let h: C64 =
            q.iter().zip(r.row.iter()).map(|(q, r)| q * *r).sum::<C64>() + r.feedthrough[input];
        let t = tf.eval(C64::new(0.0, w));
        if f >= 0.5 {
            pointwise = pointwise.max((t - h).norm() / h.norm().max(1e-300));
        }
        peak = peak.max(h.norm());
        diff = diff.max((t - h).norm());
    }
    (pointwise, diff / peak)
}

fn assert_matches(what: &str, (pointwise, of_peak): (f64, f64)) {
    assert!(
        pointwise < 1e-5 && of_peak < 3e-8,
        "{what}: relative error {pointwise:e} (0.5-100 Hz), {of_peak:e} of the peak"
    );
}

#[test]
fn every_model_input_and_dof_matches_the_frequency_response() {
    for (name, f) in seatdyn_models::MODELS {
        let desc = f();
        let p = desc.defaults();
        let sys = LinearSystem::new(&desc, &p);
        let n = desc.n_dof();
        for input in 0..2 {
            for d in &desc.dofs {
                let tf =
                    seatdyn::transfer::of_model(&desc, &p, ["x0", "z0"][input], &d.name).unwrap();
                assert_eq!(tf.poles.len(), 2 * n);
                if tf.gain == 0.0 {
                    // Identically zero: so must the direct response be.
                    let mut u = [C64::new(0.0, 0.0); 2];
                    u[input] = C64::new(1.0, 0.0);
                    let q = sys.solve(2.0 * std::f64::consts::PI * 3.0, &u).unwrap();
                    let i = desc.dof_index(&d.name).unwrap();
                    assert!(
                        q[i].norm() < 1e-12,
                        "{name} {}: H ≡ 0 but |q| = {}",
                        d.name,
                        q[i]
                    );
                    continue;
                }
                let e = worst_against_direct(&desc, &sys, input, &d.name, &tf);
                assert_matches(&format!("{name} input {input} -> {}", d.name), e);
            }
        }
    }
}

#[test]
fn sites_are_outputs_too() {
    let desc = seatdyn_models::by_name("case3-21").unwrap();
    let p = desc.defaults();
    let sys = LinearSystem::new(&desc, &p);
    for out in ["seat_pan.z", "seat_pan.x", "head.z", "backrest.x"] {
        let tf = seatdyn::transfer::of_model(&desc, &p, "z0", out).unwrap();
        assert_matches(out, worst_against_direct(&desc, &sys, 1, out, &tf));
    }
    let err = seatdyn::transfer::of_model(&desc, &p, "z0", "nowhere.z").unwrap_err();
    assert!(err.to_string().contains("no output `nowhere.z`"), "{err}");
}

#[test]
fn an_undamped_seat_raises_the_relative_degree_and_still_matches() {
    // With the seat's dampers at zero, f_v has no seat term: the occupant's DOFs now see
    // the floor through springs only, and C B of the seat DOFs vanishes exactly.
    let desc = seatdyn_models::by_name("case3-21").unwrap();
    let mut p = desc.defaults();
    for (i, q) in desc.params.iter().enumerate() {
        if q.role.is_damping() && q.part_role == seatdyn_core::PartRole::Seat {
            p[i] = 0.0;
        }
    }
    let sys = LinearSystem::new(&desc, &p);
    let damped = seatdyn::transfer::of_model(&desc, &desc.defaults(), "z0", "z_st").unwrap();
    for d in &desc.dofs {
        let tf = seatdyn::transfer::of_model(&desc, &p, "z0", &d.name).unwrap();
        assert_matches(&d.name, worst_against_direct(&desc, &sys, 1, &d.name, &tf));
    }
    let tf = seatdyn::transfer::of_model(&desc, &p, "z0", "z_st").unwrap();
    assert!(
        tf.zeros.len() < damped.zeros.len(),
        "relative degree {} with the seat undamped vs {} damped",
        tf.poles.len() - tf.zeros.len(),
        damped.poles.len() - damped.zeros.len()
    );
}
