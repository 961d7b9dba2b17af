//! Independent check of the derivation: K, C and f_c from the *exact nonlinear* planar
//! kinematics (rotation matrices, point positions and velocities, element forces along their
//! axes), differentiated exactly with hyper-dual numbers at the reference configuration.
//!
//! Nothing here uses the derivation's element rows: it works from the resolved spec's bodies,
//! points and element ends, builds the potential energy V(q, u) = Σ ½ k Δ² and the Rayleigh
//! dissipation D(q̇, u̇) = Σ ½ c Δ̇² with Δ = n·(p_a − p_b) − Δ_ref, p = G + r + R(θ)(P − G), and
//! takes K = ∂²V/∂q², C = ∂²D/∂q̇², f_c = −∂²V/∂q∂u | −∂²D/∂q̇∂u̇. Models with ideal joints
//! (`model-spec/examples/scissor-pinned.yaml`) are differentiated along the columns of
//! their reduction `T`.

use seatdyn_spec::{Anchor, ElementGeometry, ResolvedModel};
use seatdyn_suite::*;
use std::ops::{Add, Mul, Neg, Sub};

/// a + b ε1 + c ε2 + d ε1ε2 with ε1² = ε2² = 0: exact first and mixed second derivatives.
#[derive(Clone, Copy, Debug)]
struct Hd {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
}

impl Hd {
    fn k(a: f64) -> Hd {
        Hd {
            a,
            b: 0.0,
            c: 0.0,
            d: 0.0,
        }
    }
    fn sin(self) -> Hd {
        let (s, co) = self.a.sin_cos();
        Hd {
            a: s,
            b: co * self.b,
            c: co * self.c,
            d: co * self.d - s * self.b * self.c,
        }
    }
    fn cos(self) -> Hd {
        let (s, co) = self.a.sin_cos();
        Hd {
            a: co,
            b: -s * self.b,
            c: -s * self.c,
            d: -s * self.d - co * self.b * self.c,
        }
    }
}
impl Add for Hd {
    type Output = Hd;
    fn add(self, o: Hd) -> Hd {
        Hd {
            a: self.a + o.a,
            b: self.b + o.b,
            c: self.c + o.c,
            d: self.d + o.d,
        }
    }
}
impl Sub for Hd {
    type Output = Hd;
    fn sub(self, o: Hd) -> Hd {
        self + (-o)
    }
}
impl Neg for Hd {
    type Output = Hd;
    fn neg(self) -> Hd {
        Hd {
            a: -self.a,
            b: -self.b,
            c: -self.c,
            d: -self.d,
        }
    }
}
impl Mul for Hd {
    type Output = Hd;
    fn mul(self, o: Hd) -> Hd {
        Hd {
            a: self.a * o.a,
            b: self.a * o.b + self.b * o.a,
            c: self.a * o.c + self.c * o.a,
            d: self.a * o.d + self.b * o.c + self.c * o.b + self.d * o.a,
        }
    }
}

/// State of every body (x, z, θ and their rates) and of the floor (x0, z0 and rates).
struct State {
    pos: Vec<[Hd; 3]>,
    vel: Vec<[Hd; 3]>,
    ground: [Hd; 2],
    ground_vel: [Hd; 2],
}

/// Absolute position and velocity of the material point of `anchor` at reference `p`.
fn point(m: &ResolvedModel, s: &State, anchor: Anchor, p: [f64; 2]) -> ([Hd; 2], [Hd; 2]) {
    match anchor {
        Anchor::Ground | Anchor::Base(_) => (
            [Hd::k(p[0]) + s.ground[0], Hd::k(p[1]) + s.ground[1]],
            s.ground_vel,
        ),
        Anchor::Body(bi) => {
            let g = m.bodies[bi].cg;
            let [x, z, th] = s.pos[bi];
            let [xd, zd, thd] = s.vel[bi];
            let (dx, dz) = (Hd::k(p[0] - g[0]), Hd::k(p[1] - g[1]));
            let (c, sn) = (th.cos(), th.sin());
            // p = G + r + R(θ) d;  v = ṙ + θ̇ R'(θ) d
            let pos = [
                Hd::k(g[0]) + x + c * dx - sn * dz,
                Hd::k(g[1]) + z + sn * dx + c * dz,
            ];
            let vel = [
                xd + thd * (-(sn * dx) - c * dz),
                zd + thd * (c * dx - sn * dz),
            ];
            (pos, vel)
        }
    }
}

fn energies(m: &ResolvedModel, p: &[f64], s: &State) -> (Hd, Hd) {
    let mut v = Hd::k(0.0);
    let mut d = Hd::k(0.0);
    let theta = |a: Anchor, pos: bool| match a {
        Anchor::Ground | Anchor::Base(_) => Hd::k(0.0),
        Anchor::Body(bi) => {
            if pos {
                s.pos[bi][2]
            } else {
                s.vel[bi][2]
            }
        }
    };
    for e in &m.elements {
        let (delta, rate) = match &e.geometry {
            ElementGeometry::Translational { a, b, axis } => {
                let (pa, va) = point(m, s, a.anchor, a.position);
                let (pb, vb) = point(m, s, b.anchor, b.position);
                let n = [Hd::k(axis[0]), Hd::k(axis[1])];
                // Springs are unloaded in the reference configuration: a spring_damper
                // between two distinct points has its reference length there.
                let d0 = axis[0] * (a.position[0] - b.position[0])
                    + axis[1] * (a.position[1] - b.position[1]);
                (
                    n[0] * (pa[0] - pb[0]) + n[1] * (pa[1] - pb[1]) - Hd::k(d0),
                    n[0] * (va[0] - vb[0]) + n[1] * (va[1] - vb[1]),
                )
            }
            ElementGeometry::Rotational { a, b } => (
                theta(*a, true) - theta(*b, true),
                theta(*a, false) - theta(*b, false),
            ),
        };
        if let Some(k) = e.stiffness() {
            v = v + Hd::k(0.5 * p[k]) * delta * delta;
        }
        if let Some(c) = e.damping() {
            d = d + Hd::k(0.5 * p[c]) * rate * rate;
        }
    }
    (v, d)
}

/// Coordinates: the model's DOFs (by name, mapped to body slots) then x0, z0.
#[derive(Clone, Copy)]
enum Coord {
    Dof(usize, usize),
    Ground(usize),
}

fn state(m: &ResolvedModel, seeds: &[(Coord, bool, Hd)]) -> State {
    let nb = m.bodies.len();
    let mut s = State {
        pos: vec![[Hd::k(0.0); 3]; nb],
        vel: vec![[Hd::k(0.0); 3]; nb],
        ground: [Hd::k(0.0); 2],
        ground_vel: [Hd::k(0.0); 2],
    };
    for &(c, is_vel, h) in seeds {
        match (c, is_vel) {
            (Coord::Dof(b, k), false) => s.pos[b][k] = s.pos[b][k] + h,
            (Coord::Dof(b, k), true) => s.vel[b][k] = s.vel[b][k] + h,
            (Coord::Ground(j), false) => s.ground[j] = s.ground[j] + h,
            (Coord::Ground(j), true) => s.ground_vel[j] = s.ground_vel[j] + h,
        }
    }
    s
}

const E1: Hd = Hd {
    a: 0.0,
    b: 1.0,
    c: 0.0,
    d: 0.0,
};
const E2: Hd = Hd {
    a: 0.0,
    b: 0.0,
    c: 1.0,
    d: 0.0,
};

/// The body coordinate slot of every coordinate the description names (its DOFs, or the
/// full coordinates of a model with ideal joints).
fn body_coords(resolved: &ResolvedModel, dofs: &[seatdyn_core::Dof]) -> Vec<Coord> {
    dofs.iter()
        .map(|d| {
            let bi = resolved
                .bodies
                .iter()
                .position(|b| b.name == d.body)
                .unwrap();
            let b = &resolved.bodies[bi];
            let k = b.dof_names.iter().position(|x| *x == d.name).unwrap();
            // The body's k-th DOF is coordinate slot dof_slots[k] (x, z or θ).
            Coord::Dof(bi, b.dof_slots[k])
        })
        .collect()
}

/// Each DOF as a direction in the body coordinates: the coordinate itself, or for a model
/// with ideal joints column `a` of `T` (`q_full = T q`). At the unloaded reference
/// configuration the joints carry no force, so the second derivatives of V and D along
/// the columns of `T` are the reduced K and C exactly.
fn directions(
    resolved: &ResolvedModel,
    desc: &seatdyn_core::ModelDescription,
) -> Vec<Vec<(Coord, f64)>> {
    match &desc.reduction {
        None => body_coords(resolved, &desc.dofs)
            .into_iter()
            .map(|c| vec![(c, 1.0)])
            .collect(),
        Some(r) => {
            let full = body_coords(resolved, &r.full_dofs);
            let mut dirs = vec![Vec::new(); desc.n_dof()];
            for (i, row) in r.t.iter().enumerate() {
                for &(a, v) in row {
                    dirs[a].push((full[i], v));
                }
            }
            dirs
        }
    }
}

/// Seeds moving along direction `dir` with dual unit `e` (positions or velocities).
fn seeds(dir: &[(Coord, f64)], is_vel: bool, e: Hd) -> Vec<(Coord, bool, Hd)> {
    dir.iter()
        .map(|&(c, v)| (c, is_vel, Hd::k(v) * e))
        .collect()
}

/// The shipped models and the spec-language examples (which have ideal joints).
fn specs_to_check() -> Vec<std::path::PathBuf> {
    let mut v = shipped_specs();
    v.push("model-spec/examples/scissor-pinned.yaml".into());
    v.push("model-spec/examples/scissor-bushed.yaml".into());
    v
}

#[test]
fn linearisation_matches_exact_nonlinear_kinematics_for_every_model() {
    for spec in specs_to_check() {
        let resolved = resolve_spec(&spec);
        let derived = derive_spec(&spec);
        let desc = &derived.description;
        let p = desc.defaults();
        let mats = desc.matrices(&p);
        let n = desc.n_dof();
        let dirs = directions(&resolved, desc);
        let inputs = [vec![(Coord::Ground(0), 1.0)], vec![(Coord::Ground(1), 1.0)]];
        let (scale_k, scale_c, scale_f) = (max_abs(&mats.k), max_abs(&mats.c), max_abs(&mats.f_c));
        let close = |a: f64, b: f64, scale: f64| {
            (a - b).abs() <= 1e-8 * a.abs().max(b.abs()) + 1e-13 * scale
        };
        for i in 0..n {
            for j in 0..n {
                let (v, _) = energies(
                    &resolved,
                    &p,
                    &state(
                        &resolved,
                        &[seeds(&dirs[i], false, E1), seeds(&dirs[j], false, E2)].concat(),
                    ),
                );
                let (_, d) = energies(
                    &resolved,
                    &p,
                    &state(
                        &resolved,
                        &[seeds(&dirs[i], true, E1), seeds(&dirs[j], true, E2)].concat(),
                    ),
                );
                assert!(
                    close(v.d, mats.k[(i, j)], scale_k),
                    "{}: K({i},{j}) nonlinear {} vs generated {}",
                    spec.display(),
                    v.d,
                    mats.k[(i, j)]
                );
                assert!(
                    close(d.d, mats.c[(i, j)], scale_c),
                    "{}: C({i},{j}) nonlinear {} vs generated {}",
                    spec.display(),
                    d.d,
                    mats.c[(i, j)]
                );
            }
            for (j, u) in inputs.iter().enumerate() {
                let (v, _) = energies(
                    &resolved,
                    &p,
                    &state(
                        &resolved,
                        &[seeds(&dirs[i], false, E1), seeds(u, false, E2)].concat(),
                    ),
                );
                let (_, d) = energies(
                    &resolved,
                    &p,
                    &state(
                        &resolved,
                        &[seeds(&dirs[i], true, E1), seeds(u, true, E2)].concat(),
                    ),
                );
                assert!(
                    close(-v.d, mats.f_c[(i, j)], scale_f),
                    "{}: f_c({i},{j}) nonlinear {} vs generated {}",
                    spec.display(),
                    -v.d,
                    mats.f_c[(i, j)]
                );
                assert!(
                    close(-d.d, mats.f_c[(i, j + 2)], scale_f),
                    "{}: f_c({i},{}) nonlinear {} vs generated {}",
                    spec.display(),
                    j + 2,
                    -d.d,
                    mats.f_c[(i, j + 2)]
                );
            }
        }
        // The reference configuration is an equilibrium of the unloaded springs (to the
        // rounding of coincident points' coordinates, ~1e-16 m, times the stiffness).
        let (v0, _) = energies(
            &resolved,
            &p,
            &state(&resolved, &seeds(&dirs[0], false, E1)),
        );
        assert!(
            v0.b.abs() < 1e-15 * scale_k && v0.a.abs() < 1e-12,
            "{}: V = {}, dV = {}",
            spec.display(),
            v0.a,
            v0.b
        );
    }
}
