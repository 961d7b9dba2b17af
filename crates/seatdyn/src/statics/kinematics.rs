//! Exact planar kinematics of the element table's geometry: finite rotations of every body,
//! each element's deflection measured along its line as the spec defines it (`Line`), and
//! its exact first and second derivatives by hyper-dual numbers.
//!
//! A material point `P` of body `b` (CG `G`, offset `d = P − G`) is displaced by
//! `u_P = [x, z] + (R(θ) − I) d`; a point of the ground by the input `[x0, z0]`. Writing the
//! deflection in displacements (not positions) makes it exactly zero at the reference, so
//! the unloaded model's equilibrium is the reference to the last bit.

use super::dual::Hd;
use seatdyn_core::{Element, ElementKind, Line, ModelDescription, GROUND};

use super::clean;

/// First and second derivatives of one element's deflection over its local coordinates
/// (indices into `[q, x0, z0]`).
pub struct Derivs {
    pub value: f64,
    /// `(coordinate, ∂Δ/∂coordinate)`.
    pub grad: Vec<(usize, f64)>,
    /// `(i, j, ∂²Δ/∂i∂j)` over every ordered pair of local coordinates.
    pub hess: Vec<(usize, usize, f64)>,
}

/// The model's geometry prepared for evaluation: each element end's body index.
pub struct Geometry<'a> {
    pub desc: &'a ModelDescription,
    /// Body index of each end, `None` for the ground.
    ends: Vec<[Option<usize>; 2]>,
    /// Local coordinates of each element: its end bodies' DOFs and, for a ground end, x0, z0.
    local: Vec<Vec<usize>>,
}

impl<'a> Geometry<'a> {
    pub fn new(desc: &'a ModelDescription) -> Geometry<'a> {
        let n = desc.n_dof();
        let body = |name: &str| {
            if name == GROUND {
                None
            } else {
                desc.body_index(name)
            }
        };
        let ends: Vec<[Option<usize>; 2]> = desc
            .elements
            .iter()
            .map(|e| [body(&e.bodies[0]), body(&e.bodies[1])])
            .collect();
        let local = ends
            .iter()
            .map(|pair| {
                let mut v: Vec<usize> = Vec::new();
                for end in pair {
                    match end {
                        Some(bi) => v.extend(desc.bodies[*bi].dofs.iter().flatten().copied()),
                        None => v.extend([n, n + 1]),
                    }
                }
                v.sort_unstable();
                v.dedup();
                v
            })
            .collect();
        Geometry { desc, ends, local }
    }

    /// Value, gradient and Hessian of element `ei`'s deflection at coordinates `x = [q, x0, z0]`.
    pub fn derivs(&self, ei: usize, x: &[f64]) -> Derivs {
        let local = &self.local[ei];
        let mut hx: Vec<Hd> = x.iter().map(|&v| Hd::k(v)).collect();
        let mut grad = Vec::with_capacity(local.len());
        let mut hess = Vec::with_capacity(local.len() * local.len());
        let mut value = self.deflection(ei, &hx).a;
        for (li, &i) in local.iter().enumerate() {
            for &j in &local[li..] {
                hx[i].b = 1.0;
                hx[j].c = 1.0;
                let d = self.deflection(ei, &hx);
                hx[i].b = 0.0;
                hx[j].c = 0.0;
                if i == j {
                    grad.push((i, d.b));
                    value = d.a;
                    hess.push((i, i, d.d));
                } else {
                    hess.push((i, j, d.d));
                    hess.push((j, i, d.d));
                }
            }
        }
        Derivs { value, grad, hess }
    }

    /// The deflection alone (m or rad).
    pub fn value(&self, ei: usize, x: &[f64]) -> f64 {
        let hx: Vec<Hd> = x.iter().map(|&v| Hd::k(v)).collect();
        self.deflection(ei, &hx).a
    }

    /// Rotation of an end's body (0 for the ground and bodies without θ).
    fn theta(&self, end: Option<usize>, x: &[Hd]) -> Hd {
        end.and_then(|bi| self.desc.bodies[bi].dofs[2])
            .map_or(Hd::k(0.0), |i| x[i])
    }

    /// Displacement of the material point at reference position `p` of an end.
    fn displacement(&self, end: Option<usize>, p: [f64; 2], x: &[Hd]) -> [Hd; 2] {
        let n = self.desc.n_dof();
        let Some(bi) = end else {
            return [x[n], x[n + 1]];
        };
        let b = &self.desc.bodies[bi];
        let coord = |slot: usize| b.dofs[slot].map_or(Hd::k(0.0), |i| x[i]);
        let (tx, tz) = (coord(0), coord(1));
        match b.dofs[2] {
            None => [tx, tz],
            Some(i) => {
                let (dx, dz) = (Hd::k(clean(p[0] - b.cg[0])), Hd::k(clean(p[1] - b.cg[1])));
                let (c1, s) = (x[i].cos() - Hd::k(1.0), x[i].sin());
                [tx + c1 * dx - s * dz, tz + s * dx + c1 * dz]
            }
        }
    }

    fn deflection(&self, ei: usize, x: &[Hd]) -> Hd {
        let e: &Element = &self.desc.elements[ei];
        let [ea, eb] = self.ends[ei];
        if e.kind == ElementKind::Rotational {
            return self.theta(ea, x) - self.theta(eb, x);
        }
        let ua = self.displacement(ea, e.ends[0], x);
        let ub = self.displacement(eb, e.ends[1], x);
        let rel = [ua[0] - ub[0], ua[1] - ub[1]];
        let n = [Hd::k(e.axis[0]), Hd::k(e.axis[1])];
        match e.line {
            Line::World => n[0] * rel[0] + n[1] * rel[1],
            Line::WithTo => {
                // n(θ_b) = R(θ_b) n₀; Δ = n(θ_b)·(u_a − u_b): the change of the ends'
                // separation along the turning normal. Its first-order part is the
                // derivation's row n₀·(u_a − u_b) whatever the offset P_a − P_b; the
                // former n·(P_a − P_b + u_a − u_b) − n₀·(P_a − P_b) added θ_b n₀⊥·(P_a − P_b)
                // at first order, so a contact to an offset point did not approach the
                // unloaded model as the load vanished (issue 27 item 3).
                let th = self.theta(eb, x);
                let (c1, s) = (th.cos() - Hd::k(1.0), th.sin());
                let dn = [c1 * n[0] - s * n[1], s * n[0] + c1 * n[1]];
                let nt = [n[0] + dn[0], n[1] + dn[1]];
                nt[0] * rel[0] + nt[1] * rel[1]
            }
            Line::EndToEnd => {
                // Δ = L₀ − |L₀ n − rel| with a = n·rel along the line and b = e·rel across
                // it: Δ = a − b² / (L + L₀ − a), L = √((L₀ − a)² + b²). The first term is
                // the linear row exactly; the second has no first derivative at rel = 0.
                let d0 = [e.ends[1][0] - e.ends[0][0], e.ends[1][1] - e.ends[0][1]];
                let l0 = Hd::k((d0[0] * d0[0] + d0[1] * d0[1]).sqrt());
                let along = n[0] * rel[0] + n[1] * rel[1];
                let across = n[0] * rel[1] - n[1] * rel[0];
                let la = l0 - along;
                let l = (la * la + across * across).sqrt();
                let den = l + la;
                if den.a > 1e-12 * l0.a {
                    along - across * across * den.recip()
                } else {
                    // Pushed through zero length and beyond: the direct form.
                    l0 - l
                }
            }
        }
    }

    /// Body index of each end of element `ei` (`None` for the ground).
    pub fn end_bodies(&self, ei: usize) -> [Option<usize>; 2] {
        self.ends[ei]
    }
}
