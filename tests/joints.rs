//! Ideal joints are exact constraints: the reduced model of `scissor-pinned.yaml` is
//! checked against (1) the penalty model `scissor-bushed.yaml`, whose modes converge to it
//! as the bushing stiffness rises, (2) `Tᵀ M T`, `Tᵀ K T`, `Tᵀ f_c` computed here from the
//! same bodies without joints, and (3) the null space of the joint conditions written out
//! by hand from the geometry (an orthonormal basis), which must give the same natural frequencies.

use nalgebra::{DMatrix, SymmetricEigen};
use seatdyn_core::ModelDescription;
use seatdyn_suite::*;
use std::path::Path;

const PINNED: &str = "model-spec/examples/scissor-pinned.yaml";
const BUSHED: &str = "model-spec/examples/scissor-bushed.yaml";

/// Natural frequencies (Hz) of `K φ = ω² M φ`, ascending, by an independent route:
/// Cholesky of M and a symmetric eigen-solve.
fn freqs(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Vec<f64> {
    let l = m.clone().cholesky().expect("M positive definite").l();
    let li = l.try_inverse().unwrap();
    let s = &li * k * li.transpose();
    let s = (&s + s.transpose()) * 0.5;
    let mut f: Vec<f64> = SymmetricEigen::new(s)
        .eigenvalues
        .iter()
        .map(|w2| w2.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

fn below_30(d: &ModelDescription, p: &[f64]) -> Vec<f64> {
    let mut f: Vec<f64> = seatdyn::modes::modes(d, p)
        .undamped
        .iter()
        .map(|m| m.freq_hz)
        .filter(|f| *f < 30.0)
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len(), "{a:?} vs {b:?}");
    a.iter()
        .zip(b)
        .map(|(x, y)| ((x - y) / y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn pinned_and_bushed_scissors_agree_below_30_hz() {
    let pinned = derive_spec(Path::new(PINNED)).description;
    let bushed = derive_spec(Path::new(BUSHED)).description;
    let fp = below_30(&pinned, &pinned.defaults());
    let fb = below_30(&bushed, &bushed.defaults());
    assert_eq!(
        fp.len(),
        4,
        "occupant x, z, pitch and the suspension: {fp:?}"
    );
    let e = max_rel(&fb, &fp);
    assert!(
        e < 1e-3,
        "modes below 30 Hz: pinned {fp:?}, bushed {fb:?} ({e:e})"
    );
    // The ideal joints leave 7 of the 15 body coordinates: the mechanism's one motion,
    // the base frame's three and the occupant's three.
    assert_eq!(pinned.n_dof(), 7);
    assert_eq!(bushed.n_dof(), 15);
}

#[test]
fn the_penalty_model_converges_to_the_ideal_joints() {
    let pinned = derive_spec(Path::new(PINNED)).description;
    let bushed = derive_spec(Path::new(BUSHED)).description;
    let fp = below_30(&pinned, &pinned.defaults());
    let k = bushed.param_index("K_pin").unwrap();
    let mut errors = Vec::new();
    for kp in [1e6, 1e7, 1e8, 1e9] {
        let mut p = bushed.defaults();
        p[k] = kp;
        // The four modes the ideal model has below 30 Hz (a soft penalty adds its own).
        let fb = below_30(&bushed, &p);
        errors.push(max_rel(&fb[..fp.len()], &fp));
    }
    // A penalty stiffness k leaves an error of order (ω/ω_pin)² ∝ 1/k: each decade of
    // stiffness takes about a decade off the error.
    for w in errors.windows(2) {
        let ratio = w[0] / w[1];
        assert!(
            (8.0..12.5).contains(&ratio),
            "not first-order convergence: {errors:?}"
        );
    }
    assert!(errors[3] < 2e-4, "{errors:?}");
}

/// `T` of the reduced model as a dense `n_full × n` matrix.
fn t_dense(d: &ModelDescription) -> DMatrix<f64> {
    let r = d
        .reduction
        .as_ref()
        .expect("a model with joints has a reduction");
    let mut t = DMatrix::zeros(r.full_dofs.len(), d.n_dof());
    for (i, row) in r.t.iter().enumerate() {
        for &(a, v) in row {
            t[(i, a)] = v;
        }
    }
    t
}

fn close(a: &DMatrix<f64>, b: &DMatrix<f64>, what: &str) {
    let scale = max_abs(b).max(1e-300);
    let e = max_abs(&(a - b)) / scale;
    assert!(e < 1e-12, "{what}: relative difference {e:e}");
}

#[test]
fn reduced_matrices_are_the_projection_of_the_unjointed_model() {
    let pinned = derive_spec(Path::new(PINNED));
    let bushed = derive_spec(Path::new(BUSHED)).description;
    let d = &pinned.description;
    let full = &d.reduction.as_ref().unwrap().full_dofs;
    let names = |v: &[seatdyn_core::Dof]| v.iter().map(|x| x.name.clone()).collect::<Vec<_>>();
    assert_eq!(
        names(full),
        names(&bushed.dofs),
        "same bodies, same coordinates"
    );
    // The bushed model with the pin bushings switched off is the unjointed model.
    let mut pb = bushed.defaults();
    pb[bushed.param_index("K_pin").unwrap()] = 0.0;
    let f = bushed.matrices(&pb);
    let t = t_dense(d);
    let p = d.defaults();
    let r = d.matrices(&p);
    close(&r.m, &(t.transpose() * &f.m * &t), "M");
    close(&r.k, &(t.transpose() * &f.k * &t), "K");
    close(&r.c, &(t.transpose() * &f.c * &t), "C");
    close(&r.f_c, &(t.transpose() * &f.f_c), "f_c");
    // The generated-code route (symbolic matrices) gives the same numbers.
    close(&pinned.mass.eval(&p), &r.m, "symbolic M");
    close(&pinned.stiffness.eval(&p), &r.k, "symbolic K");
    close(&pinned.input.eval(&p), &r.f_c, "symbolic f_c");
    // Reduced DOFs are named after the coordinates they keep.
    for dof in &d.dofs {
        assert!(full.iter().any(|x| x.name == dof.name), "{}", dof.name);
    }
}

/// The joint conditions of scissor-pinned.yaml written out from its geometry (m), over
/// the body coordinates [x, z, θ] of base, top, link_a, link_b.
fn hand_conditions() -> DMatrix<f64> {
    let cg = [[0.0, 0.02], [0.0, 0.24], [0.0, 0.13], [0.0, 0.13]];
    // Displacement of point `p` of body `b` along world axis `axis` (0 = x, 1 = z).
    let u = |b: usize, p: [f64; 2], axis: usize| {
        let mut r = vec![0.0; 12];
        r[3 * b + axis] = 1.0;
        r[3 * b + 2] = if axis == 0 {
            -(p[1] - cg[b][1])
        } else {
            p[0] - cg[b][0]
        };
        r
    };
    let rel = |a: usize, b: usize, p: [f64; 2], axis: usize| -> Vec<f64> {
        u(a, p, axis)
            .iter()
            .zip(u(b, p, axis))
            .map(|(x, y)| x - y)
            .collect()
    };
    let (base, top, la, lb) = (0, 1, 2, 3);
    let rows = [
        rel(la, base, [-0.15, 0.04], 0), // pin a_base
        rel(la, base, [-0.15, 0.04], 1),
        rel(la, top, [0.15, 0.22], 1),  // roller a_top: no relative z
        rel(lb, top, [-0.15, 0.22], 0), // pin b_top
        rel(lb, top, [-0.15, 0.22], 1),
        rel(lb, base, [0.15, 0.04], 1), // roller b_base
        rel(lb, la, [0.0, 0.13], 0),    // middle pin
        rel(lb, la, [0.0, 0.13], 1),
    ];
    DMatrix::from_fn(rows.len(), 12, |i, j| rows[i][j])
}

#[test]
fn reduced_model_matches_the_null_space_of_the_hand_written_conditions() {
    let d = derive_spec(Path::new(PINNED)).description;
    let bushed = derive_spec(Path::new(BUSHED)).description;
    let g = hand_conditions();
    // Occupant coordinates are free: G acts on the 12 suspension coordinates only.
    let n_full = bushed.n_dof();
    let mut gf = DMatrix::zeros(g.nrows(), n_full);
    gf.view_mut((0, 0), (g.nrows(), 12)).copy_from(&g);
    let t = t_dense(&d);
    let gt = &gf * &t;
    assert!(max_abs(&gt) < 1e-12, "G T = 0 (max {:e})", max_abs(&gt));
    let nsp = null_space(&gf);
    assert_eq!(
        nsp.ncols(),
        n_full - 8,
        "eight independent joint conditions"
    );
    assert_eq!(nsp.ncols(), d.n_dof());
    let mut pb = bushed.defaults();
    pb[bushed.param_index("K_pin").unwrap()] = 0.0;
    let f = bushed.matrices(&pb);
    let fn_ = freqs(
        &(nsp.transpose() * &f.m * &nsp),
        &(nsp.transpose() * &f.k * &nsp),
    );
    let p = d.defaults();
    let r = d.matrices(&p);
    let fr = freqs(&r.m, &r.k);
    let e = max_rel(&fr, &fn_);
    assert!(e < 1e-9, "reduced {fr:?} vs null space {fn_:?}");
}

/// An orthonormal basis of the null space of `g` (columns): eigenvectors of `gᵀ g` of
/// (numerically) zero eigenvalue.
fn null_space(g: &DMatrix<f64>) -> DMatrix<f64> {
    let gtg = g.transpose() * g;
    let eig = SymmetricEigen::new(gtg);
    let max = eig.eigenvalues.max();
    let cols: Vec<usize> = (0..g.ncols())
        .filter(|&i| eig.eigenvalues[i] < 1e-12 * max)
        .collect();
    DMatrix::from_fn(g.ncols(), cols.len(), |i, j| eig.eigenvectors[(i, cols[j])])
}

fn derive_text(part: &str) -> ModelDescription {
    let model = "model: w\nparts:\n  - file: p.yaml\n";
    let read = |p: &Path| -> std::io::Result<String> {
        match p.to_str().unwrap() {
            "m.yaml" => Ok(model.to_string()),
            "p.yaml" => Ok(part.to_string()),
            _ => Err(std::io::Error::other("no such file")),
        }
    };
    let r =
        seatdyn_spec::load_model_with(Path::new("m.yaml"), &read).unwrap_or_else(|e| panic!("{e}"));
    seatdyn_derive::derive(&r)
        .unwrap_or_else(|e| panic!("{e}"))
        .description
}

/// Two bodies welded together are one rigid body: mass m1 + m2 at the combined CG and,
/// by the parallel-axis theorem, inertia I1 + I2 + m1 d1² + m2 d2² about it.
#[test]
fn a_weld_makes_one_rigid_body() {
    let springs = "
elements:
  - bushing: {name: rear, at: ~R~, to: ground, kx: kx, kz: kz}
  - bushing: {name: front, at: ~F~, to: ground, kz: kz2}
";
    let params = "
parameters:
  m1: {value: 3, unit: kg}
  I1: {value: 0.04, unit: kg*m^2}
  m2: {value: 5, unit: kg}
  I2: {value: 0.02, unit: kg*m^2}
  kx: {value: 20000, unit: N/m}
  kz: {value: 30000, unit: N/m}
  kz2: {value: 45000, unit: N/m}
";
    let welded = format!(
        "part: p\nlength_unit: mm\n{params}bodies:\n  - {{name: a, mass: m1, inertia: I1, cg: [0, 0], points: {{r: [-200, -50]}}}}\n  - {{name: b, mass: m2, inertia: I2, cg: [300, 100], points: {{f: [400, -50], w: [150, 50]}}}}\n{}joints:\n  - weld: {{name: glue, at: b.w, to: a}}\n",
        springs.replace("~R~", "a.r").replace("~F~", "b.f")
    );
    // The same as one body: CG at (m1 g1 + m2 g2)/(m1 + m2) = (187.5, 62.5) mm; inertia
    // 0.04 + 0.02 + 3 (0.1875² + 0.0625²) + 5 (0.1125² + 0.0375²) = 0.2475 kg m².
    let one = format!(
        "part: p\nlength_unit: mm\n{}bodies:\n  - {{name: ab, mass: mt, inertia: It, cg: [187.5, 62.5], points: {{r: [-200, -50], f: [400, -50]}}}}\n{}",
        "\nparameters:\n  mt: {value: 8, unit: kg}\n  It: {value: 0.2475, unit: kg*m^2}\n  kx: {value: 20000, unit: N/m}\n  kz: {value: 30000, unit: N/m}\n  kz2: {value: 45000, unit: N/m}\n",
        springs.replace("~R~", "ab.r").replace("~F~", "ab.f")
    );
    let w = derive_text(&welded);
    let o = derive_text(&one);
    assert_eq!(w.n_dof(), 3);
    let (mw, mo) = (w.matrices(&w.defaults()), o.matrices(&o.defaults()));
    let e = max_rel(&freqs(&mw.m, &mw.k), &freqs(&mo.m, &mo.k));
    assert!(
        e < 1e-12,
        "welded {:?} vs one body {:?}",
        freqs(&mw.m, &mw.k),
        freqs(&mo.m, &mo.k)
    );
}

/// The occupant's response to floor motion (damped, through f_c) converges too: the
/// penalty model's occupant DOFs approach the reduced model's as the bushings stiffen.
#[test]
fn the_penalty_models_frequency_response_converges_to_the_ideal_joints() {
    use seatdyn::system::{LinearSystem, C64};
    let pinned = derive_spec(Path::new(PINNED)).description;
    let bushed = derive_spec(Path::new(BUSHED)).description;
    let sp = LinearSystem::new(&pinned, &pinned.defaults());
    let k = bushed.param_index("K_pin").unwrap();
    let occupant = ["x_occ", "z_occ", "th_occ", "z_base"];
    let mut errors = Vec::new();
    for kp in [1e7, 1e8, 1e9] {
        let mut p = bushed.defaults();
        p[k] = kp;
        let sb = LinearSystem::new(&bushed, &p);
        let mut worst = 0.0_f64;
        for f in [1.0, 2.0, 5.0, 10.0, 20.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            for u in [
                [C64::new(1.0, 0.0), C64::new(0.0, 0.0)],
                [C64::new(0.0, 0.0), C64::new(1.0, 0.0)],
            ] {
                let (qp, qb) = (sp.solve(w, &u).unwrap(), sb.solve(w, &u).unwrap());
                let scale = qp.iter().fold(0.0_f64, |a, x| a.max(x.norm()));
                for name in occupant {
                    let (i, j) = (
                        pinned.dof_index(name).unwrap(),
                        bushed.dof_index(name).unwrap(),
                    );
                    worst = worst.max((qp[i] - qb[j]).norm() / scale);
                }
            }
        }
        errors.push(worst);
    }
    assert!(
        errors[1] < errors[0] / 5.0 && errors[2] < errors[1] / 5.0,
        "{errors:?}"
    );
    assert!(errors[2] < 1e-3, "{errors:?}");
}
