//! The implicit steps: the discrete-gradient trapezoidal rule
//!
//! ```text
//! q⁺ = q + h (v + v⁺)/2,   M (v⁺ − v) = h (−Σ r_e F̄_e + w + f ū)
//! ```
//!
//! solved for `Δq = q⁺ − q`. The linear `k`, `c` of every element give a step force
//! linear in `Δq`, so they go into one constant matrix `A = 2M/h² + K/2 + C/h`, factorised
//! once for the whole run. Only the few elements with laws (`m` of them) are nonlinear, each
//! in its own deflection: with `Y = A⁻¹ R` (`R` their rows) and `S = Rᵀ Y` (m × m), a step is
//! one solve `x = A⁻¹ b` of the linear part and then Newton's method on the `m` equations
//! `Δ⁺ + S ḡ(Δ⁺) = Δ_free` for the laws' step forces `ḡ`, `Δq = x − Y ḡ` (exact: the
//! Woodbury form of the full step, not an approximation). A stuck friction element holds
//! its deflection and its force `λ` becomes the unknown of its equation, and an active set
//! decides stick and slip; changing the set re-solves only the `m` equations.

use super::{Energy, Event, EventKind, Model, Outcome, Request};
use crate::Error;
use nalgebra::{DMatrix, DVector};

/// Newton iterations on the `m` law equations of one active set.
const MAX_NEWTON: usize = 50;
/// Active-set passes per step (stick/slip changes), beyond which the last is kept.
const MAX_PASSES: usize = 8;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Fric {
    Stick,
    /// Sliding with the rate's sign (+1 or −1).
    Slip(f64),
}

/// What the run keeps fixed: the factorised linear step and the law elements' couplings.
struct Linear {
    /// `A⁻¹`, explicit: `A` is dominated by its mass term at these steps (well
    /// conditioned), and one dense product a step is several times faster than two
    /// triangular solves of this size.
    a_inv: DMatrix<f64>,
    /// Elements with laws, in element order.
    nl: Vec<usize>,
    /// `A⁻¹ R` (n × m) and `Rᵀ A⁻¹ R` (m × m).
    y: DMatrix<f64>,
    s: DMatrix<f64>,
    /// `M⁻¹ R` and `Rᵀ M⁻¹ R`: the velocity projection of stuck elements.
    minv_r: DMatrix<f64>,
    r_minv_r: DMatrix<f64>,
    /// Per element: linear stiffness and damping.
    k: Vec<f64>,
    c: Vec<f64>,
}

/// Work space of a step (no allocation per step).
struct Buffers {
    mv: DVector<f64>,
    /// The step's right-hand side `b` and `x = A⁻¹ b`.
    rhs_n: DVector<f64>,
    x: DVector<f64>,
    dq: DVector<f64>,
    d1: Vec<f64>,
    /// Per element: the displacement inputs' change of its deflection over the step.
    du: Vec<f64>,
    /// Per law element: free deflection, unknowns, forces, slopes; the small system.
    dfree: Vec<f64>,
    z: Vec<f64>,
    g: DVector<f64>,
    slope: Vec<f64>,
    jac: Vec<f64>,
    rhs: Vec<f64>,
    ubar: Vec<f64>,
    load: Vec<f64>,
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
    /// Each law element's deflection change over the last step (the Newton predictor).
    last_dd: Vec<f64>,
    lin: Linear,
    buf: Buffers,
    energy: Energy,
    start_energy: f64,
}

impl<'m, 'a> Stepper<'m, 'a> {
    fn new(model: &'m Model<'a>, h: f64, q: Vec<f64>, d: Vec<f64>) -> Result<Self, Error> {
        let n = q.len();
        let ne = d.len();
        let fric = model
            .laws
            .iter()
            .map(|l| l.friction.map(|_| Fric::Stick))
            .collect();
        let lin = linear(model, h)?;
        let m = lin.nl.len();
        let buf = Buffers {
            mv: DVector::zeros(n),
            rhs_n: DVector::zeros(n),
            x: DVector::zeros(n),
            dq: DVector::zeros(n),
            d1: vec![0.0; ne],
            du: vec![0.0; ne],
            dfree: vec![0.0; m],
            z: vec![0.0; m],
            g: DVector::zeros(m),
            slope: vec![0.0; m],
            jac: vec![0.0; m * m],
            rhs: vec![0.0; m],
            ubar: vec![0.0; model.desc.n_inputs()],
            load: vec![0.0; n],
        };
        let mut s = Stepper {
            model,
            h,
            n,
            v: vec![0.0; n],
            lambda: vec![0.0; ne],
            last_dd: vec![0.0; m],
            q,
            d,
            fric,
            lin,
            buf,
            energy: Energy::default(),
            start_energy: 0.0,
        };
        s.start_energy = s.total_energy();
        Ok(s)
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
}

/// The constant part of every step: `A = 2M/h² + K/2 + C/h` of the elements' linear `k`
/// and `c`, its LU, and the couplings of the law elements through it and through `M`.
fn linear(model: &Model, h: f64) -> Result<Linear, Error> {
    let n = model.m.nrows();
    let mut a = &model.m * (2.0 / (h * h));
    let mut nl = Vec::new();
    let (mut k, mut c) = (Vec::new(), Vec::new());
    for (ei, (e, l)) in model.element_laws() {
        let slope = 0.5 * l.k + l.c / h;
        for &(i, ri) in &e.dof_row {
            for &(j, rj) in &e.dof_row {
                a[(i, j)] += slope * ri * rj;
            }
        }
        if l.is_nonlinear() {
            nl.push(ei);
        }
        k.push(l.k);
        c.push(l.c);
    }
    let mut r = DMatrix::zeros(n, nl.len());
    for (col, &ei) in nl.iter().enumerate() {
        for &(i, ri) in &model.desc.elements[ei].dof_row {
            r[(i, col)] += ri;
        }
    }
    let singular = || Error::Numerical("the step matrix is singular".into());
    let a_inv = a.try_inverse().ok_or_else(singular)?;
    let y = &a_inv * &r;
    let minv_r = model
        .m
        .clone()
        .lu()
        .solve(&r)
        .ok_or_else(|| Error::Numerical("the mass matrix is singular".into()))?;
    Ok(Linear {
        s: r.transpose() * &y,
        r_minv_r: r.transpose() * &minv_r,
        a_inv,
        nl,
        y,
        minv_r,
        k,
        c,
    })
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
    let mut s = Stepper::new(model, h, q, d)?;
    let samples = req.inputs[0].len();
    let mut out = Recorder::new(model, samples);
    let mut events = Vec::new();
    let ni = model.desc.n_inputs();
    let (mut u0, mut u1) = (vec![0.0; ni], vec![0.0; ni]);
    let input_at = |k: usize, frac: f64, u: &mut [f64]| {
        for (j, uj) in u.iter_mut().enumerate() {
            let a = req.inputs[j][k];
            let b = req.inputs[j][(k + 1).min(samples - 1)];
            *uj = a + (b - a) * frac;
        }
    };
    for k in 0..samples {
        out.record(&s, req, k, &q_static, &d_static);
        if k + 1 == samples {
            break;
        }
        input_at(k, 0.0, &mut u1);
        for sub in 0..req.substeps {
            std::mem::swap(&mut u0, &mut u1);
            input_at(k, (sub + 1) as f64 / req.substeps as f64, &mut u1);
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
pub(in crate::simulate) fn debounce(events: &mut Vec<Event>, window: f64) {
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

/// Solve the dense `n × n` system `a x = b` (row-major `a`, overwritten) in place by
/// Gaussian elimination with partial pivoting; `false` when it is singular. The law
/// systems are a handful of unknowns, where this beats a general LU's allocations.
fn solve_small(a: &mut [f64], b: &mut [f64], n: usize) -> bool {
    for col in 0..n {
        let p = (col..n)
            .max_by(|&i, &j| a[i * n + col].abs().total_cmp(&a[j * n + col].abs()))
            .unwrap_or(col);
        if a[p * n + col] == 0.0 || !a[p * n + col].is_finite() {
            return false;
        }
        if p != col {
            for j in 0..n {
                a.swap(p * n + j, col * n + j);
            }
            b.swap(p, col);
        }
        let piv = a[col * n + col];
        for i in col + 1..n {
            let f = a[i * n + col] / piv;
            if f != 0.0 {
                for j in col..n {
                    a[i * n + j] -= f * a[col * n + j];
                }
                b[i] -= f * b[col];
            }
        }
    }
    for col in (0..n).rev() {
        let mut s = b[col];
        for j in col + 1..n {
            s -= a[col * n + j] * b[j];
        }
        b[col] = s / a[col * n + col];
    }
    true
}

mod advance;
pub(in crate::simulate) mod record;
use record::Recorder;
