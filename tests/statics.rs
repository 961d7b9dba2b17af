//! Nonlinear statics under gravity and the linear model about the loaded equilibrium
//! (issue 14), checked against what does not share the runtime's code:
//!
//! - the equilibrium against a direct minimisation of the potential energy written here
//!   from the resolved spec (absolute positions with rotation matrices, not the runtime's
//!   displacement form), by a Newton iteration on finite differences of that energy alone;
//! - the tangent stiffness against central differences of the nonlinear forces;
//! - closed forms: a bar levered out from a pivot (`k_r θ = −m g L cos θ`), an inverted
//!   pendulum that buckles when `k_r < m g L` and whose frequency is
//!   `√((k_r − m g L)/(I + m L²))` when it does not;
//! - with g = 0, the linearised model equals today's model to the last bit.

use seatdyn::statics::{self, STANDARD_GRAVITY as G};
use seatdyn_core::ModelDescription;
use seatdyn_spec::{Anchor, ElementGeometry, Line, ResolvedModel};
use seatdyn_suite::*;
use std::path::Path;

/// The potential energy of the resolved spec at DOF vector `q` (DOFs in `desc` order).
struct Potential<'a> {
    m: &'a ResolvedModel,
    p: Vec<f64>,
    /// Per DOF: (body, coordinate slot 0 = x, 1 = z, 2 = θ).
    coords: Vec<(usize, usize)>,
}

impl<'a> Potential<'a> {
    fn new(m: &'a ResolvedModel, desc: &ModelDescription) -> Self {
        let coords = desc
            .dofs
            .iter()
            .map(|d| {
                let bi = m.bodies.iter().position(|b| b.name == d.body).unwrap();
                let b = &m.bodies[bi];
                let k = b.dof_names.iter().position(|x| *x == d.name).unwrap();
                (bi, b.dof_slots[k])
            })
            .collect();
        Potential {
            m,
            p: m.params.iter().map(|p| p.value).collect(),
            coords,
        }
    }

    fn energy(&self, q: &[f64]) -> f64 {
        let m = self.m;
        let mut v: f64 = self
            .m
            .elements
            .iter()
            .zip(self.deflections(q, [0.0, 0.0]))
            .filter_map(|(e, d)| e.stiffness().map(|k| 0.5 * self.p[k] * d * d))
            .sum();
        let mut st = vec![[0.0; 3]; m.bodies.len()];
        for (i, &(b, k)) in self.coords.iter().enumerate() {
            st[b][k] = q[i];
        }
        for (bi, b) in m.bodies.iter().enumerate() {
            if !b.dof_slots.contains(&1) {
                continue;
            }
            let carried: f64 = m
                .carried
                .iter()
                .filter(|c| c.carrier == Anchor::Body(bi))
                .map(|c| self.p[c.mass])
                .sum();
            v += (self.p[b.mass] + carried) * G * st[bi][1];
        }
        v
    }

    /// Every element's deflection at DOFs `q` and floor displacement `u = [x0, z0]`.
    fn deflections(&self, q: &[f64], u: [f64; 2]) -> Vec<f64> {
        let m = self.m;
        let mut st = vec![[0.0; 3]; m.bodies.len()];
        for (i, &(b, k)) in self.coords.iter().enumerate() {
            st[b][k] = q[i];
        }
        let pos = |a: Anchor, pt: [f64; 2]| -> [f64; 2] {
            match a {
                Anchor::Ground | Anchor::Base(_) => [pt[0] + u[0], pt[1] + u[1]],
                Anchor::Body(bi) => {
                    let g = m.bodies[bi].cg;
                    let [x, z, th] = st[bi];
                    let (s, c) = th.sin_cos();
                    let d = [pt[0] - g[0], pt[1] - g[1]];
                    [
                        g[0] + x + c * d[0] - s * d[1],
                        g[1] + z + s * d[0] + c * d[1],
                    ]
                }
            }
        };
        let theta = |a: Anchor| match a {
            Anchor::Ground | Anchor::Base(_) => 0.0,
            Anchor::Body(bi) => st[bi][2],
        };
        let mut out = Vec::with_capacity(m.elements.len());
        for e in &m.elements {
            let delta = match &e.geometry {
                ElementGeometry::Rotational { a, b } => theta(*a) - theta(*b),
                ElementGeometry::Translational { a, b, axis } => {
                    let (pa, pb) = (pos(a.anchor, a.position), pos(b.anchor, b.position));
                    let d0 = [a.position[0] - b.position[0], a.position[1] - b.position[1]];
                    let dot = |n: [f64; 2], d: [f64; 2]| n[0] * d[0] + n[1] * d[1];
                    let d = [pa[0] - pb[0], pa[1] - pb[1]];
                    match e.line {
                        Line::World => dot(*axis, d) - dot(*axis, d0),
                        Line::WithTo => {
                            let (s, c) = theta(b.anchor).sin_cos();
                            let n = [c * axis[0] - s * axis[1], s * axis[0] + c * axis[1]];
                            dot(n, d) - dot(*axis, d0)
                        }
                        Line::EndToEnd => d0[0].hypot(d0[1]) - d[0].hypot(d[1]),
                    }
                }
            };
            out.push(delta);
        }
        out
    }

    fn gradient(&self, q: &[f64], h: f64) -> Vec<f64> {
        let mut x = q.to_vec();
        (0..q.len())
            .map(|i| {
                x[i] = q[i] + h;
                let vp = self.energy(&x);
                x[i] = q[i] - h;
                let vm = self.energy(&x);
                x[i] = q[i];
                (vp - vm) / (2.0 * h)
            })
            .collect()
    }

    /// Minimise the energy: Newton steps on a finite-difference Hessian of the finite-
    /// difference gradient, halved until the energy decreases.
    fn minimise(&self, n: usize) -> Vec<f64> {
        let mut q = vec![0.0; n];
        for _ in 0..200 {
            let g = self.gradient(&q, 1e-7);
            if g.iter().fold(0.0_f64, |a, x| a.max(x.abs())) < 1e-7 {
                break;
            }
            let h = 1e-6;
            let mut hess = nalgebra::DMatrix::zeros(n, n);
            let mut x = q.clone();
            for j in 0..n {
                x[j] = q[j] + h;
                let gp = self.gradient(&x, 1e-7);
                x[j] = q[j] - h;
                let gm = self.gradient(&x, 1e-7);
                x[j] = q[j];
                for i in 0..n {
                    hess[(i, j)] = (gp[i] - gm[i]) / (2.0 * h);
                }
            }
            let hs = (&hess + hess.transpose()) * 0.5;
            let step = hs
                .lu()
                .solve(&(-nalgebra::DVector::from_vec(g)))
                .expect("FD Hessian solvable");
            let v0 = self.energy(&q);
            let mut t = 1.0;
            loop {
                let trial: Vec<f64> = q.iter().zip(step.iter()).map(|(a, d)| a + t * d).collect();
                if self.energy(&trial) <= v0 || t < 1e-6 {
                    q = trial;
                    break;
                }
                t *= 0.5;
            }
        }
        q
    }
}

/// The shipped specs and the test specs whose lines turn under finite rotation.
fn specs() -> Vec<std::path::PathBuf> {
    let mut v = shipped_specs();
    for f in [
        "tilting-plate.yaml",
        "pendulum-lever.yaml",
        "pendulum-upright.yaml",
    ] {
        v.push(Path::new("tests/specs-valid").join(f));
    }
    v
}

fn amax(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |a, x| a.max(x.abs()))
}

/// Solve the runtime's statics; `None` if it refuses (buckling), with its message.
fn runtime(desc: &ModelDescription) -> Result<statics::Equilibrium, String> {
    statics::solve(desc, &desc.defaults(), G).map_err(|e| e.to_string())
}

#[test]
fn equilibrium_is_the_minimum_of_an_independently_written_potential() {
    for spec in specs() {
        let resolved = resolve_spec(&spec);
        let desc = derive_spec(&spec).description;
        let pot = Potential::new(&resolved, &desc);
        let eq = runtime(&desc).unwrap_or_else(|e| panic!("{}: {e}", spec.display()));
        let q_ind = pot.minimise(desc.n_dof());
        for (i, d) in desc.dofs.iter().enumerate() {
            assert!(
                (eq.q[i] - q_ind[i]).abs() < 1e-6,
                "{}: {} runtime {} vs energy minimum {}",
                spec.display(),
                d.name,
                eq.q[i],
                q_ind[i]
            );
        }
        // The runtime's point is itself a minimum of the independent energy: its gradient
        // is at rounding level and every coordinate direction raises the energy.
        let grad = pot.gradient(&eq.q, 1e-7);
        assert!(amax(&grad) < 1e-5, "{}: gradient {grad:?}", spec.display());
        let v0 = pot.energy(&eq.q);
        for i in 0..desc.n_dof() {
            for s in [-1e-4, 1e-4] {
                let mut x = eq.q.clone();
                x[i] += s;
                assert!(
                    pot.energy(&x) > v0,
                    "{}: not a minimum along {i}",
                    spec.display()
                );
            }
        }
    }
}

#[test]
fn tangent_stiffness_matches_finite_differences_of_the_nonlinear_forces() {
    for spec in specs() {
        let desc = derive_spec(&spec).description;
        let p = desc.defaults();
        let eq = runtime(&desc).unwrap();
        let n = desc.n_dof();
        let scale = max_abs(&eq.tangent);
        let h = 1e-6;
        for j in 0..n {
            let mut qp = eq.q.clone();
            let mut qm = eq.q.clone();
            qp[j] += h;
            qm[j] -= h;
            let fp = statics::residual(&desc, &p, G, &qp);
            let fm = statics::residual(&desc, &p, G, &qm);
            for i in 0..n {
                // K = −∂f/∂q.
                let fd = -(fp[i] - fm[i]) / (2.0 * h);
                let k = eq.tangent[(i, j)];
                assert!(
                    (fd - k).abs() <= 1e-6 * k.abs() + 1e-8 * scale,
                    "{}: K_T({i},{j}) exact {k} vs finite differences {fd}",
                    spec.display()
                );
            }
        }
        // The linear model's K is that tangent.
        let (lin, _) = statics::linearise(&desc, &p, G).unwrap();
        let k = lin.matrices(&p).k;
        assert!(
            (&k - &eq.tangent).amax() <= 1e-12 * scale,
            "{}: linearised K differs from the tangent",
            spec.display()
        );
    }
}

#[test]
fn damping_and_input_matrices_are_the_hessians_at_the_equilibrium() {
    // C = ∂²D/∂q̇² = Σ c ∇Δ ∇Δᵀ and f_c = −∂²V/∂q∂u, −∂²D/∂q̇∂u̇ at q*, with ∇Δ from central
    // differences of the independently written deflections; the K part of f_c adds the
    // preload term Σ F ∂²Δ/∂q∂u, differenced the same way.
    for spec in specs() {
        let resolved = resolve_spec(&spec);
        let desc = derive_spec(&spec).description;
        let p = desc.defaults();
        let pot = Potential::new(&resolved, &desc);
        let (lin, eq) = statics::linearise(&desc, &p, G).unwrap();
        let mats = lin.matrices(&p);
        let n = desc.n_dof();
        let h = 1e-6;
        // Columns 0..n: ∂Δ/∂q_j; n, n+1: ∂Δ/∂x0, ∂Δ/∂z0 — per element.
        let diff = |j: usize, q: &[f64]| -> Vec<f64> {
            let (mut qp, mut qm) = (q.to_vec(), q.to_vec());
            let (mut up, mut um) = ([0.0; 2], [0.0; 2]);
            if j < n {
                qp[j] += h;
                qm[j] -= h;
            } else {
                up[j - n] += h;
                um[j - n] -= h;
            }
            let (a, b) = (pot.deflections(&qp, up), pot.deflections(&qm, um));
            a.iter().zip(&b).map(|(x, y)| (x - y) / (2.0 * h)).collect()
        };
        let grads: Vec<Vec<f64>> = (0..n + 2).map(|j| diff(j, &eq.q)).collect();
        let scale_c = max_abs(&mats.c).max(1.0);
        let scale_f = max_abs(&mats.f_c).max(1.0);
        for i in 0..n {
            for j in 0..n + 2 {
                let (mut c, mut fk) = (0.0, 0.0);
                for (ei, e) in resolved.elements.iter().enumerate() {
                    let gg = grads[i][ei] * grads[j][ei];
                    c += e.damping().map_or(0.0, |k| p[k] * gg);
                    fk -= e.stiffness().map_or(0.0, |k| p[k] * gg);
                }
                if j < n {
                    let got = mats.c[(i, j)];
                    assert!(
                        (got - c).abs() <= 1e-6 * scale_c,
                        "{}: C({i},{j}) {got} vs {c}",
                        spec.display()
                    );
                } else {
                    let col = j - n;
                    let cd = -c;
                    let got_c = mats.f_c[(i, col + 2)];
                    assert!(
                        (got_c - cd).abs() <= 1e-6 * scale_f,
                        "{}: f_c({i},{}) {got_c} vs {cd}",
                        spec.display(),
                        col + 2
                    );
                    // Preload term: ∂/∂u of Σ F ∂Δ/∂q_i, by differencing ∂Δ/∂q_i in u.
                    let (mut up, mut um) = ([0.0; 2], [0.0; 2]);
                    up[col] += 1e-5;
                    um[col] -= 1e-5;
                    let mixed: f64 = resolved
                        .elements
                        .iter()
                        .enumerate()
                        .map(|(ei, e)| {
                            let d = |u: [f64; 2]| {
                                let (mut qp, mut qm) = (eq.q.clone(), eq.q.clone());
                                qp[i] += h;
                                qm[i] -= h;
                                (pot.deflections(&qp, u)[ei] - pot.deflections(&qm, u)[ei])
                                    / (2.0 * h)
                            };
                            e.stiffness()
                                .map_or(0.0, |k| p[k] * eq.deflection[ei] * (d(up) - d(um)) / 2e-5)
                        })
                        .sum();
                    let fkk = fk - mixed;
                    let got = mats.f_c[(i, col)];
                    assert!(
                        (got - fkk).abs() <= 1e-6 * scale_f,
                        "{}: f_c({i},{col}) {got} vs {fkk}",
                        spec.display()
                    );
                }
            }
        }
    }
}

#[test]
fn without_gravity_the_linear_model_is_todays_to_the_last_bit() {
    for spec in specs() {
        let desc = derive_spec(&spec).description;
        let p = desc.defaults();
        let (lin, eq) = statics::linearise(&desc, &p, 0.0).unwrap();
        assert!(eq.q.iter().all(|&x| x == 0.0), "{}", spec.display());
        let (a, b) = (desc.matrices(&p), lin.matrices(&p));
        for (name, x, y) in [
            ("M", &a.m, &b.m),
            ("C", &a.c, &b.c),
            ("K", &a.k, &b.k),
            ("f_c", &a.f_c, &b.f_c),
        ] {
            let same = x
                .iter()
                .zip(y.iter())
                .all(|(u, v)| u.to_bits() == v.to_bits());
            assert!(same, "{}: {name} differs in some bit", spec.display());
        }
        for (e, f) in desc.elements.iter().zip(&lin.elements) {
            assert_eq!(e.dof_row, f.dof_row, "{}: {}", spec.display(), e.name);
            assert_eq!(e.input_row, f.input_row, "{}: {}", spec.display(), e.name);
        }
        assert_eq!(desc.points, lin.points);
        assert_eq!(desc.sites, lin.sites);
    }
}

fn pendulum(file: &str) -> ModelDescription {
    derive_spec(Path::new(&format!("tests/specs-valid/{file}"))).description
}

/// Value of a named parameter.
fn param(d: &ModelDescription, name: &str) -> f64 {
    d.defaults()[d.param_index(name).unwrap()]
}

#[test]
fn a_levered_bar_settles_where_its_spring_balances_its_weight() {
    let d = pendulum("pendulum-lever.yaml");
    let (m, kr, kp) = (param(&d, "m_b"), param(&d, "K_r"), param(&d, "K_p"));
    let l = 0.5;
    // k_r θ = −m g L cos θ, solved here by bisection on [−π/2, 0].
    let f = |t: f64| kr * t + m * G * l * t.cos();
    let (mut lo, mut hi) = (-std::f64::consts::FRAC_PI_2, 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let th = 0.5 * (lo + hi);
    let eq = statics::solve(&d, &d.defaults(), G).unwrap();
    let q = |n: &str| eq.q[d.dof_index(n).unwrap()];
    assert!((q("thb") - th).abs() < 1e-9, "θ {} vs {th}", q("thb"));
    // The pivot sinks by m g / k and the CG swings on the bar.
    assert!((q("xb") - (l * th.cos() - l)).abs() < 1e-9);
    assert!((q("zb") - (-m * G / kp + l * th.sin())).abs() < 1e-9);
    // It rotates by 30 degrees or so, which is reported.
    assert!(th.to_degrees() < -28.0);
    assert!(
        eq.warnings.iter().any(|w| w.contains("thb")),
        "{:?}",
        eq.warnings
    );
}

#[test]
fn an_inverted_pendulum_buckles_when_its_spring_is_weaker_than_m_g_l() {
    let d = pendulum("pendulum-inverted.yaml");
    let (m, kr) = (param(&d, "m_b"), param(&d, "K_r"));
    assert!(kr < m * G * 0.5, "the test needs k_r < m g L");
    let e = statics::solve(&d, &d.defaults(), G)
        .unwrap_err()
        .to_string();
    assert!(e.contains("buckles") && e.contains("thb"), "{e}");
}

#[test]
fn an_upright_pendulum_has_the_frequency_of_its_geometric_stiffness() {
    let d = pendulum("pendulum-upright.yaml");
    assert!(d.gravity, "the spec says gravity: true");
    let p = d.defaults();
    let (m, kr, i) = (param(&d, "m_b"), param(&d, "K_r"), param(&d, "I_b"));
    let l = 0.5;
    let (lin, eq) = statics::linearise(&d, &p, G).unwrap();
    assert!(eq.q[d.dof_index("thb").unwrap()].abs() < 1e-12);
    // About a (nearly) rigid pivot: ω² = (k_r − m g L) / (I + m L²).
    let w2 = (kr - m * G * l) / (i + m * l * l);
    let lowest = seatdyn::modes::modes(&lin, &p).undamped[0].freq_hz;
    let expected = w2.sqrt() / (2.0 * std::f64::consts::PI);
    assert!(
        (lowest - expected).abs() < 1e-5 * expected,
        "{lowest} Hz vs {expected} Hz"
    );
    // Without gravity the same bar is stiffer: ω² = k_r / (I + m L²).
    let lowest0 = seatdyn::modes::modes(&d, &p).undamped[0].freq_hz;
    let expected0 = (kr / (i + m * l * l)).sqrt() / (2.0 * std::f64::consts::PI);
    assert!((lowest0 - expected0).abs() < 1e-5 * expected0);
}

#[test]
fn contacts_that_end_up_pulling_are_named() {
    // The thesis's Case 3: the torso falls back onto its soft J3 bushing (K_3 = 299 N/m)
    // and levers the thighs off the seat pan, whose normal spring ends up in tension.
    let d = derive_spec(Path::new("model-spec/models/case3-21.yaml")).description;
    let eq = runtime(&d).unwrap();
    let v1 = d.element_index("c1.v1").unwrap();
    assert!(eq.force[v1] > 0.0 && eq.pulling.contains(&v1));
    assert!(eq.warnings.iter().any(|w| w.contains("`c1.v1` pulls")));
    // A point mass on one normal contact pushes with its weight and pulls nothing.
    let d = derive_spec(Path::new("model-spec/models/coermann1-hard.yaml")).description;
    let eq = runtime(&d).unwrap();
    assert!(eq.pulling.is_empty(), "{:?}", eq.warnings);
    let total: f64 = d.gravity_load(&d.defaults(), G).iter().sum();
    let normal: f64 = d
        .elements
        .iter()
        .zip(&eq.force)
        .filter(|(e, _)| e.normal)
        .map(|(_, f)| f)
        .sum();
    assert!(
        (normal - total).abs() < 1e-9 * total.abs(),
        "{normal} vs {total}"
    );
}

#[test]
fn a_box_whose_weight_no_spring_can_hold_has_no_equilibrium() {
    // The box's weight 20 g at 0.2 m from the hinge is a 39 N m moment; only k_r = 1 N m/rad
    // resists the plate's rotation, and the contact's normal turns with the plate, so the
    // box slides off before any spring carries it.
    let d = pendulum("tipping-box.yaml");
    let e = statics::solve(&d, &d.defaults(), G)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no static equilibrium"), "{e}");
    // Without gravity it is an ordinary linear model.
    assert!(statics::solve(&d, &d.defaults(), 0.0).is_ok());
}

/// Issue 27 item 3: a contact to a point of a rotating body offset from where it rests.
/// As the load vanishes (masses ×1e-6), the loaded linear model must approach the
/// unloaded one (K[z, θ] was 0 under gravity against 2000 N/rad unloaded).
#[test]
fn a_contact_to_an_offset_point_approaches_the_unloaded_model_as_the_load_vanishes() {
    let part = "part: t
length_unit: mm
parameters:
  m_p: {value: 40, unit: kg}
  i_p: {value: 3, unit: kg*m^2}
  m_b: {value: 10, unit: kg}
  k: {value: 20000, unit: N/m}
  k_c: {value: 10000, unit: N/m}
bodies:
  - name: plate
    mass: m_p
    inertia: i_p
    cg: [0, 0]
    points: {left: [-300, 0], right: [300, 0], edge: [200, 0]}
  - {name: box, mass: m_b, cg: [0, 100]}
elements:
  - bushing: {name: l, at: plate.left, to: ground, kx: k, kz: k}
  - bushing: {name: r, at: plate.right, to: ground, kz: k}
  - contact: {name: c, point: box, to: plate.edge, axes: [{name: z, axis: z, k: k_c}, {name: x, axis: x, k: k_c}]}
";
    let read = |p: &std::path::Path| -> std::io::Result<String> {
        if p.ends_with("part.yaml") {
            Ok(part.to_string())
        } else {
            Ok("model: t\nparts:\n  - file: part.yaml\n".into())
        }
    };
    let m = seatdyn_spec::load_model_with(std::path::Path::new("m.yaml"), &read).unwrap();
    let d = seatdyn_derive::derive(&m).unwrap().description;
    let mut p = d.defaults();
    for (i, q) in d.params.iter().enumerate() {
        if matches!(
            q.role,
            seatdyn_core::ParamRole::Mass | seatdyn_core::ParamRole::Inertia
        ) {
            p[i] *= 1e-6;
        }
    }
    let (lin, _) = statics::linearise(&d, &p, G).unwrap();
    let (k0, k1) = (d.matrices(&p).k, lin.matrices(&p).k);
    let (zb, th) = (
        d.dof_index("box.z").unwrap(),
        d.dof_index("plate.theta").unwrap_or_else(|| {
            panic!(
                "dofs: {:?}",
                d.dofs.iter().map(|x| &x.name).collect::<Vec<_>>()
            )
        }),
    );
    assert!(
        k0[(zb, th)].abs() > 100.0,
        "the test needs a z-θ coupling: {}",
        k0[(zb, th)]
    );
    let scale = k0.abs().max();
    let worst = (&k1 - &k0).abs().max();
    assert!(
        worst < 1e-5 * scale,
        "loaded K differs from the unloaded by {worst:e} (of {scale:e}): K[z, θ] {} vs {}",
        k1[(zb, th)],
        k0[(zb, th)]
    );
}
