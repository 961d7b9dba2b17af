//! `simulate --large-motion`: the exact finite-rotation kinematics of [`crate::statics`] in
//! the time domain.
//!
//! **Coordinates.** The unknowns are the absolute body coordinates `y` (each body's CG
//! displacement `x, z` and its rotation `θ`; for a model with ideal joints every body's,
//! the reduction's `full_dofs`). In them the kinetic energy is `½ ẏᵀ M ẏ` with `M` the
//! constant diagonal of masses and inertias about the CGs (planar rigid bodies), so `M`
//! does not depend on the configuration and the equations carry no velocity-product
//! terms; gravity is the constant load `w`. Every element's deflection `Δ_e(y, u)` is the
//! statics' exact function ([`Geometry`]: finite rotations, each element along its line),
//! and the joints are the holonomic conditions `c(y, u) = 0` (a pin's points coincide, a
//! slider's point stays on its turning rail, a weld's rotation is held) with multipliers:
//!
//! ```text
//! M ÿ = w − Σ_e ∇Δ_e F_e(Δ_e, Δ̇_e) − ∇cᵀ μ,   c(y, u) = 0.
//! ```
//!
//! **Integrator.** The trapezoidal rule on `y` (as the linear kinematics'), the element
//! forces `F̄_e` the laws' discrete forces over the step (secant of the potential, rate
//! `(Δ⁺ − Δ)/h`) along the mean direction `½(∇Δ_e(y) + ∇Δ_e(y⁺))`, the joints imposed at
//! the step's end (index 3, the impulse `h ∇c(y⁺)ᵀ μ`); Newton's method on the whole
//! nonlinear residual with its exact Jacobian (the Hessians of `Δ_e` and `c` from the
//! statics' hyper-dual numbers). Stuck friction elements hold their deflection as a further
//! condition, an active set deciding stick and slip as in the linear kinematics. After
//! each step the velocities are projected (in the mass metric) onto the joints' and the
//! stuck elements' velocity conditions, so no velocity drifts off the manifold; the kinetic
//! energy that takes is booked as dissipated. The run starts at rest from the statics'
//! exact equilibrium under gravity ([`crate::statics::solve`]), a stop's gaps measured from
//! it. With the mean direction the energy balance holds to the integrator's order (the
//! linear kinematics' discrete gradient holds it to the Newton tolerance).

use super::forces::ElementLaw;
use super::{Energy, Event, EventKind, Outcome, Request};
use crate::statics::kinematics::Geometry;
use crate::Error;
use nalgebra::{DMatrix, DVector};
use seatdyn_core::{ModelDescription, ModelInput};

mod step;

/// Newton iterations of one step (one active set).
const MAX_NEWTON: usize = 40;
/// Active-set passes per step.
const MAX_PASSES: usize = 8;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Fric {
    Stick,
    Slip(f64),
}

/// The model over its body coordinates.
struct Body<'a> {
    /// The model with `dofs` the body coordinates and no reduction.
    full: &'a ModelDescription,
    elements: Geometry<'a>,
    /// The joints' conditions as deflections (`None` without joints).
    joints: Option<Geometry<'a>>,
    laws: Vec<ElementLaw>,
    /// Diagonal mass matrix and gravity load over `y`.
    m: Vec<f64>,
    w: Vec<f64>,
    /// Index in `y` of each of the model's DOFs.
    kept: Vec<usize>,
}

/// One element's (or condition's) deflection at a state: value, gradient over `y` and
/// over the inputs `[x0, z0]`, and the Hessian over `y`.
#[derive(Clone, Debug, Default)]
struct Row {
    value: f64,
    grad: Vec<(usize, f64)>,
    grad_u: [f64; 2],
    hess: Vec<(usize, usize, f64)>,
}

impl Body<'_> {
    fn n(&self) -> usize {
        self.m.len()
    }

    fn rows(geo: &Geometry, count: usize, y: &[f64], u: &[f64; 2], hess: bool) -> Vec<Row> {
        let n = y.len();
        let mut x = y.to_vec();
        x.extend(u);
        (0..count)
            .map(|e| {
                let d = geo.derivs(e, &x);
                let mut r = Row {
                    value: d.value,
                    ..Default::default()
                };
                for (i, g) in d.grad {
                    if i < n {
                        r.grad.push((i, g));
                    } else {
                        r.grad_u[i - n] = g;
                    }
                }
                if hess {
                    r.hess = d.hess.into_iter().filter(|h| h.0 < n && h.1 < n).collect();
                }
                r
            })
            .collect()
    }

    fn element_rows(&self, y: &[f64], u: &[f64; 2], hess: bool) -> Vec<Row> {
        Self::rows(&self.elements, self.laws.len(), y, u, hess)
    }

    fn joint_rows(&self, y: &[f64], u: &[f64; 2], hess: bool) -> Vec<Row> {
        match &self.joints {
            Some(g) => Self::rows(g, g.desc.elements.len(), y, u, hess),
            None => Vec::new(),
        }
    }
}

/// Simulate `desc` under `req` with exact finite-rotation kinematics (module docs).
pub fn simulate_large_motion(desc: &ModelDescription, req: &Request) -> Result<Outcome, Error> {
    super::check(desc, req)?;
    if desc.inputs != ModelInput::defaults() {
        return Err(Error::Invalid(String::from(
            "it declares named inputs: --large-motion moves the ground only by the default \
             x0, z0 (as statics does); simulate it without --large-motion",
        )));
    }
    let eq = crate::statics::solve(desc, req.params, req.gravity)?;
    let mut full = desc.clone();
    let mut cons = None;
    let y0 = match &desc.reduction {
        Some(red) => {
            full.dofs = red.full_dofs.clone();
            full.reduction = None;
            let mut c = full.clone();
            c.elements = red.joints.clone();
            cons = Some(c);
            eq.q_full.clone()
        }
        None => eq.q.clone(),
    };
    let kept = desc
        .dofs
        .iter()
        .map(|d| full.dofs.iter().position(|f| f.name == d.name))
        .collect::<Option<Vec<usize>>>()
        .ok_or_else(|| Error::Invalid("a DOF is not among the body coordinates".into()))?;
    let m: Vec<f64> = full
        .mass_matrix(req.params)
        .diagonal()
        .iter()
        .copied()
        .collect();
    if m.iter().any(|v| !(*v > 0.0)) {
        return Err(Error::Numerical(
            "the mass matrix is singular (a body coordinate without mass or inertia)".into(),
        ));
    }
    let laws = desc
        .elements
        .iter()
        .zip(&eq.deflection)
        .map(|(e, d)| ElementLaw::new(e, req.params, *d))
        .collect();
    let body = Body {
        full: &full,
        elements: Geometry::new(&full),
        joints: cons.as_ref().map(Geometry::new),
        laws,
        w: full.gravity_load(req.params, req.gravity),
        m,
        kept,
    };
    let q_static: Vec<f64> = body.kept.iter().map(|&i| y0[i]).collect();
    step::run(&body, req, y0, q_static, eq.deflection)
}

/// Stick/slip and stop events between two deflection vectors (as the linear kinematics').
fn log_events(
    laws: &[ElementLaw],
    d0: &[f64],
    d1: &[f64],
    fric: (&[Option<Fric>], &[Option<Fric>]),
    t0: f64,
    h: f64,
    events: &mut Vec<Event>,
) {
    for (ei, l) in laws.iter().enumerate() {
        if let Some(stop) = &l.stop {
            let (a, b) = (stop.in_contact(d0[ei]), stop.in_contact(d1[ei]));
            if a != b {
                let edge = if d1[ei] > stop.upper || d0[ei] > stop.upper {
                    stop.upper
                } else {
                    stop.lower
                };
                let frac = ((edge - d0[ei]) / (d1[ei] - d0[ei])).clamp(0.0, 1.0);
                events.push(Event {
                    t_s: t0 + frac * h,
                    element: ei,
                    kind: if b {
                        EventKind::StopContact
                    } else {
                        EventKind::StopRelease
                    },
                });
            }
        }
        let kind = match (fric.0[ei], fric.1[ei]) {
            (Some(Fric::Stick), Some(Fric::Slip(_))) => EventKind::Slip,
            (Some(Fric::Slip(_)), Some(Fric::Stick)) => EventKind::Stick,
            _ => continue,
        };
        events.push(Event {
            t_s: t0 + h,
            element: ei,
            kind,
        });
    }
}

/// Project `v` onto `G v = target` in the metric of the diagonal `m`; the kinetic energy
/// removed (J), or `None` when the conditions are dependent.
fn project(m: &[f64], rows: &[(&[(usize, f64)], f64)], v: &mut [f64]) -> Option<f64> {
    let k = rows.len();
    if k == 0 {
        return Some(0.0);
    }
    let mut a = DMatrix::zeros(k, k);
    let mut b = DVector::zeros(k);
    for (r, (g, target)) in rows.iter().enumerate() {
        b[r] = g.iter().map(|&(i, c)| c * v[i]).sum::<f64>() - target;
        for (c, (g2, _)) in rows.iter().enumerate() {
            a[(r, c)] = g
                .iter()
                .map(|&(i, x)| {
                    x * g2
                        .iter()
                        .filter(|(j, _)| *j == i)
                        .map(|(_, y)| y)
                        .sum::<f64>()
                        / m[i]
                })
                .sum();
        }
    }
    let z = a.lu().solve(&b)?;
    let ke = |v: &[f64]| 0.5 * v.iter().zip(m).map(|(x, mi)| mi * x * x).sum::<f64>();
    let before = ke(v);
    for (r, (g, _)) in rows.iter().enumerate() {
        for &(i, c) in g.iter() {
            v[i] -= c * z[r] / m[i];
        }
    }
    Some(before - ke(v))
}

/// The energy bookkeeping's stored part: kinetic, elastic and gravitational.
fn stored(body: &Body, y: &[f64], v: &[f64], d: &[f64]) -> f64 {
    let kinetic: f64 = 0.5 * v.iter().zip(&body.m).map(|(x, m)| m * x * x).sum::<f64>();
    let elastic: f64 = body.laws.iter().zip(d).map(|(l, d)| l.potential(*d)).sum();
    let gravity: f64 = body.w.iter().zip(y).map(|(w, q)| w * q).sum();
    kinetic + elastic - gravity
}

/// The finished outcome's energy.
fn energy(input_j: f64, dissipated_j: f64, stored_j: f64) -> Energy {
    Energy {
        input_j,
        dissipated_j,
        stored_j,
    }
}
