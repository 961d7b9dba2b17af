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
        feedthrough: Vec::new(),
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
    assert!(
        close(tf.gain.value(), c / m, 1e-12),
        "gain {}",
        tf.gain.value()
    );
    // Poles: −ζωn ± iωn√(1−ζ²)
    let wn = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let p = sorted(&tf.poles);
    assert!(close(p[0].re, -zeta * wn, 1e-12));
    assert!(close(p[1].im, wn * (1.0 - zeta * zeta).sqrt(), 1e-12));
    assert!(close(p[0].im, -wn * (1.0 - zeta * zeta).sqrt(), 1e-12));
    // Coefficients, highest power first: [c/m, k/m] over [1, c/m, k/m].
    let num = tf.numerator().unwrap();
    let den = tf.denominator().unwrap();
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
    assert!(
        close(top.gain.value(), c1 * c2 / (m1 * m2), 1e-10),
        "{}",
        top.gain.value()
    );
    // The bottom mass: x1/z0 = (k1 + c1 s)(m2 s² + c2 s + k2) / det: gain c1/m1, three zeros.
    let bottom = transfer_function(&sys, 1, &unit_row(2, 0)).unwrap();
    assert_eq!(bottom.zeros.len(), 3);
    assert!(close(bottom.gain.value(), c1 / m1, 1e-10));
    let wn2 = (k2 / m2).sqrt();
    let zeta2 = c2 / (2.0 * (k2 * m2).sqrt());
    let zb = sorted(&bottom.zeros);
    assert!(zb.iter().any(|z| close(z.re, -k1 / c1, 1e-10)));
    assert!(zb.iter().any(|z| close(z.re, -zeta2 * wn2, 1e-10)
        && close(z.im.abs(), wn2 * (1.0 - zeta2 * zeta2).sqrt(), 1e-10)));
    // No input reaches a model through an absent column: x0 gives H ≡ 0.
    let none = transfer_function(&sys, 0, &unit_row(2, 1)).unwrap();
    assert_eq!((none.gain.value(), none.zeros.len()), (0.0, 0));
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
            q.iter().zip(r.row.iter()).map(|(q, r)| q * *r).sum::<C64>() + r.feedthrough_of(input);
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
                if tf.gain.value() == 0.0 {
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

/// A chain of `n` unit masses, each tied to the one below by `k` and `c_i` (the bottom one
/// to the floor), the top mass the output: `H(s) = ∏(c_i s + k) / det`, so the gain is
/// `∏ c_i / m_i` exactly and every zero is `−k / c_i`.
fn chain(n: usize, k: f64, c: &[f64]) -> LinearSystem {
    let mut kk = DMatrix::zeros(n, n);
    let mut cc = DMatrix::zeros(n, n);
    for i in 0..n {
        // Link i joins mass i to mass i − 1 (the floor for i = 0).
        kk[(i, i)] += k;
        cc[(i, i)] += c[i];
        if i > 0 {
            kk[(i - 1, i - 1)] += k;
            cc[(i - 1, i - 1)] += c[i];
            kk[(i, i - 1)] -= k;
            kk[(i - 1, i)] -= k;
            cc[(i, i - 1)] -= c[i];
            cc[(i - 1, i)] -= c[i];
        }
    }
    let mut fk = vec![0.0; n];
    let mut fv = vec![0.0; n];
    fk[0] = k;
    fv[0] = c[0];
    system(&vec![1.0; n], cc, kk, &fk, &fv)
}

/// Issue 27 item 15: a well-conditioned 60-mass chain (ζ ≈ 0.5 per link, every scale near
/// 1e6 rad/s) has a gain of about 1e360, beyond `f64`: it must come back as its logarithm,
/// with `H(iω)` still right, not fail "not finite".
#[test]
fn a_gain_beyond_double_precision_is_kept_as_its_logarithm() {
    let n = 60;
    let c: Vec<f64> = (0..n).map(|i| 1e6 * (1.0 + i as f64 / n as f64)).collect();
    let sys = chain(n, 1e12, &c);
    let tf = transfer_function(&sys, 1, &unit_row(n, n - 1)).unwrap();
    let expected: f64 = c.iter().map(|c| c.log10()).sum();
    assert!(expected > 360.0, "{expected}");
    let got = tf.gain.log10().unwrap();
    assert!(
        (got - expected).abs() < 1e-9 * expected,
        "log10 k = {got}, expected {expected}"
    );
    assert_eq!(tf.gain.sign(), 1.0);
    assert!(!tf.gain.representable() && tf.gain.value().is_infinite());
    assert!(
        tf.numerator().is_none(),
        "coefficients beyond f64 are not offered"
    );
    assert_eq!(tf.zeros.len(), n);
    // H(iω) from the factored form against the direct solve, below, at and above the band.
    for w in [1e5, 1e6, 3e6] {
        let q = sys
            .solve(w, &[C64::new(0.0, 0.0), C64::new(1.0, 0.0)])
            .unwrap();
        let h = tf.eval(C64::new(0.0, w));
        assert!(
            (h - q[n - 1]).norm() < 1e-6 * q[n - 1].norm(),
            "ω {w}: {h} vs {}",
            q[n - 1]
        );
    }
}

/// The gain's mantissa-exponent form keeps a representable gain's bits.
#[test]
fn a_representable_gain_keeps_its_bits() {
    let mut g = seatdyn::transfer::Gain::ONE;
    let mut direct = 1.0;
    for f in [3.7, -1e-5, 2.0, 1e300, 1e-290, 0.5, 7.0e-3] {
        g = g.times(f);
        direct *= f;
        assert_eq!(g.value(), direct, "after × {f}");
    }
    let huge = (0..5).fold(seatdyn::transfer::Gain::ONE, |g, _| g.times(1e100));
    assert!((huge.log10().unwrap() - 500.0).abs() < 1e-12);
    assert_eq!(huge.decimal().1, 500);
}

/// Derive a model of one part from memory.
fn derive_spec(part: &str) -> ModelDescription {
    let path = std::path::PathBuf::from("/virtual/model.yaml");
    let read = |p: &std::path::Path| {
        if p == path {
            Ok("model: t\nparts:\n  - file: part.yaml\n".to_string())
        } else if p == std::path::Path::new("/virtual/part.yaml") {
            Ok(part.to_string())
        } else {
            Err(std::io::Error::new(
                std::io::ErrorKind::NotFound,
                "no such file",
            ))
        }
    };
    let m = seatdyn_spec::load_model_with(&path, &read).unwrap_or_else(|e| panic!("{e}"));
    seatdyn_derive::derive(&m)
        .unwrap_or_else(|e| panic!("{e}"))
        .description
}

/// A bar on a front and a rear road ground, pushed by a force, its seat pan on the bar
/// and its floor site resting on the rear ground: five named inputs.
const FIVE_INPUTS: &str = "part: bar
length_unit: mm
parameters:
  m: {value: 500, unit: kg}
  i: {value: 600, unit: kg*m^2}
  k: {value: 30000, unit: N/m}
  c: {value: 1500, unit: N*s/m}
  kx: {value: 50000, unit: N/m}
bodies:
  - name: bar
    mass: m
    inertia: i
    dof_names: [x, z, th]
    cg: [0, 0]
    points: {front: [1200, 0], rear: [-1200, 0]}
inputs:
  z_f: {kind: displacement, ground: road_f, axis: z, at: [1200, 0]}
  z_r: {kind: displacement, ground: road_r, axis: z, at: [-1200, 0]}
  x_r: {kind: displacement, ground: road_r, axis: x, at: [-1200, 0]}
  pitch: {kind: rotation, ground: road_f, at: [0, 0]}
  push: {kind: force, point: bar.front, axis: x}
elements:
  - contact: {name: f, point: bar.front, to: road_f, axes: [{name: z, axis: z, k: k, c: c}]}
  - contact: {name: r, point: bar.rear, to: road_r, axes: [{name: z, axis: z, k: k, c: c}]}
  - contact: {name: g, point: bar, to: road_r, axes: [{name: x, axis: x, k: kx}]}
sites:
  seat_pan: {point: bar}
  floor: {point: road_r}
";

/// Issue 27 items 1 and 2: every named input, not only the first two, gives a transfer
/// function (no index out of bounds); a site resting on a named ground moves with the
/// inputs that move that ground, and only with them.
#[test]
fn every_named_input_reaches_a_site_on_its_own_ground_only() {
    let desc = derive_spec(FIVE_INPUTS);
    let p = desc.defaults();
    let sys = LinearSystem::new(&desc, &p);
    // The floor site rests on road_r: H = 1 from z_r (z) and x_r (x), exactly 0 from
    // everything else (a pure feedthrough; no DOF reads it).
    for (input, out, h) in [
        ("z_r", "floor.z", 1.0),
        ("x_r", "floor.x", 1.0),
        ("z_f", "floor.z", 0.0),
        ("z_f", "floor.x", 0.0),
        ("pitch", "floor.z", 0.0),
        ("push", "floor.x", 0.0),
        ("x_r", "floor.z", 0.0),
    ] {
        let tf = seatdyn::transfer::of_model(&desc, &p, input, out).unwrap();
        let got = tf.eval(C64::new(0.0, 10.0));
        assert!(
            (got - h).norm() < 1e-12,
            "{input} -> {out}: {got}, expected {h}"
        );
    }
    // The bar's seat pan against a direct solve for each of the five inputs.
    let r = output_row(&desc, "seat_pan.z").unwrap();
    for (j, u) in desc.inputs.iter().enumerate() {
        let tf = seatdyn::transfer::of_model(&desc, &p, &u.name, "seat_pan.z").unwrap();
        for w in [3.0, 30.0] {
            let mut x = vec![C64::new(0.0, 0.0); desc.inputs.len()];
            x[j] = C64::new(1.0, 0.0);
            let q = sys.solve(w, &x).unwrap();
            let h: C64 = q.iter().zip(r.row.iter()).map(|(q, r)| q * *r).sum();
            let t = tf.eval(C64::new(0.0, w));
            assert!(
                (t - h).norm() < 1e-9 * h.norm().max(1e-12),
                "{}: {t} vs {h}",
                u.name
            );
        }
    }
}
