//! The implicit steps: the discrete-gradient trapezoidal rule
//!
//! ```text
//! q⁺ = q + h (v + v⁺)/2,   M (v⁺ − v) = h (−Σ r_e F̄_e + w + f ū)
//! ```
//!
//! solved for `Δq = q⁺ − q` by Newton's method on a Jacobian `2M/h² + Σ ∂F̄/∂Δ⁺ r rᵀ` kept
//! while it converges (the mass term dominates it at these steps, so one factorisation
//! serves many steps), with the stuck friction elements as equality constraints (their
//! force a Lagrange multiplier, through the Schur complement) and an active set deciding
//! stick and slip.

use super::{Energy, Event, EventKind, Model, Outcome, Request};
use crate::Error;
use nalgebra::{DMatrix, DVector};

/// Newton iterations on one active set before the Jacobian is refreshed, and in all.
const REFRESH_AFTER: usize = 8;
const MAX_NEWTON: usize = 60;
/// Active-set passes per step (stick/slip changes), beyond which the last is kept.
const MAX_PASSES: usize = 8;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Fric {
    Stick,
    /// Sliding with the rate's sign (+1 or −1).
    Slip(f64),
}

/// The factorised step matrix with the stuck elements' constraint rows.
struct Factor {
    lu: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
    /// Stuck elements, `J⁻¹ Gᵀ` and the Schur complement's LU.
    stuck: Vec<usize>,
    y: DMatrix<f64>,
    schur: Option<nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>>,
}

pub(super) struct Stepper<'m, 'a> {
    model: &'m Model<'a>,
    h: f64,
    n: usize,
    q: Vec<f64>,
    v: Vec<f64>,
    d: Vec<f64>,
    fric: Vec<Option<Fric>>,
    /// Holding force of each stuck element (N, N m).
    lambda: Vec<f64>,
    factor: Option<Factor>,
    energy: Energy,
    start_energy: f64,
    /// The last step's mean acceleration (the Newton predictor).
    accel: Vec<f64>,
    /// The mass matrix's LU (velocity projection of stuck elements).
    m_lu: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
}

impl<'m, 'a> Stepper<'m, 'a> {
    fn new(model: &'m Model<'a>, h: f64, q: Vec<f64>, d: Vec<f64>) -> Self {
        let n = q.len();
        let fric = model
            .laws
            .iter()
            .map(|l| l.friction.map(|_| Fric::Stick))
            .collect();
        let mut s = Stepper {
            model,
            h,
            n,
            v: vec![0.0; n],
            lambda: vec![0.0; d.len()],
            q,
            d,
            fric,
            factor: None,
            energy: Energy::default(),
            start_energy: 0.0,
            m_lu: model.m.clone().lu(),
            accel: vec![0.0; n],
        };
        s.start_energy = s.total_energy();
        s
    }

    /// Kinetic, elastic and gravitational energy of the current state.
    fn total_energy(&self) -> f64 {
        let v = DVector::from_column_slice(&self.v);
        let kinetic = 0.5 * (&self.model.m * &v).dot(&v);
        let elastic: f64 = self
            .model
            .laws
            .iter()
            .zip(&self.d)
            .map(|(l, d)| l.potential(*d))
            .sum();
        let gravity: f64 = self.model.w.iter().zip(&self.q).map(|(w, q)| w * q).sum();
        kinetic + elastic - gravity
    }

    /// The step matrix at the current slopes, with the stuck elements' constraints.
    fn refactor(&mut self, d1: &[f64]) -> Result<(), Error> {
        let (n, h) = (self.n, self.h);
        let mut j = &self.model.m * (2.0 / (h * h));
        for (ei, (e, l)) in self.model.element_laws() {
            let (d0, d1) = (self.d[ei], d1[ei]);
            let mut k = l.step(d0, d1, h).slope;
            if let (Some(Fric::Slip(s)), Some(f)) = (self.fric[ei], l.friction) {
                k += s * f.sliding((d1 - d0) / h).1 / h;
            }
            for &(a, ra) in &e.dof_row {
                for &(b, rb) in &e.dof_row {
                    j[(a, b)] += k * ra * rb;
                }
            }
        }
        let lu = j.lu();
        let stuck: Vec<usize> = (0..self.fric.len())
            .filter(|&i| self.fric[i] == Some(Fric::Stick))
            .collect();
        let mut g = DMatrix::zeros(n, stuck.len());
        for (c, &ei) in stuck.iter().enumerate() {
            for &(a, r) in &self.model.desc.elements[ei].dof_row {
                g[(a, c)] += r;
            }
        }
        let y = lu
            .solve(&g)
            .ok_or_else(|| Error::Numerical("the step matrix is singular".into()))?;
        let schur = (!stuck.is_empty()).then(|| (g.transpose() * &y).lu());
        self.factor = Some(Factor {
            lu,
            stuck,
            y,
            schur,
        });
        Ok(())
    }
}

/// Run the whole record from the equilibrium `q`, deflections `d`.
pub(super) fn run(
    model: &Model,
    req: &Request,
    q: Vec<f64>,
    d: Vec<f64>,
) -> Result<Outcome, Error> {
    let h = req.dt / req.substeps as f64;
    let q_static = q.clone();
    let d_static = d.clone();
    let mut s = Stepper::new(model, h, q, d);
    let samples = req.inputs[0].len();
    let mut out = Recorder::new(model, samples);
    let mut events = Vec::new();
    let ni = model.desc.n_inputs();
    let input_at = |k: usize, frac: f64| -> Vec<f64> {
        (0..ni)
            .map(|j| {
                let a = req.inputs[j][k];
                let b = req.inputs[j][(k + 1).min(samples - 1)];
                a + (b - a) * frac
            })
            .collect()
    };
    for k in 0..samples {
        out.record(&s, req, k, &q_static, &d_static);
        if k + 1 == samples {
            break;
        }
        for sub in 0..req.substeps {
            let u0 = input_at(k, sub as f64 / req.substeps as f64);
            let u1 = input_at(k, (sub + 1) as f64 / req.substeps as f64);
            let t0 = (k as f64 + sub as f64 / req.substeps as f64) * req.dt;
            s.step(&u0, &u1, t0, &mut events)?;
        }
    }
    debounce(&mut events, req.dt);
    let mut energy = s.energy;
    energy.stored_j = s.total_energy() - s.start_energy;
    let mut o = out.finish(q_static, d_static, events, energy);
    o.dt = req.dt;
    Ok(o)
}

/// Merge friction chatter: a stick (or slip) undone within `window` (s) by the opposite
/// change of the same element is dropped with it, so the log keeps the changes that last
/// (the histories keep every step).
fn debounce(events: &mut Vec<Event>, window: f64) {
    let mut kept: Vec<Event> = Vec::with_capacity(events.len());
    for e in events.drain(..) {
        let friction = matches!(e.kind, EventKind::Stick | EventKind::Slip);
        let last = kept.iter().rposition(|k| k.element == e.element);
        if let (true, Some(i)) = (friction, last) {
            let k = &kept[i];
            let opposite = matches!(
                (k.kind, e.kind),
                (EventKind::Stick, EventKind::Slip) | (EventKind::Slip, EventKind::Stick)
            );
            if opposite && e.t_s - k.t_s <= window {
                kept.remove(i);
                continue;
            }
        }
        kept.push(e);
    }
    *events = kept;
}

mod advance;
mod record;
use record::Recorder;
