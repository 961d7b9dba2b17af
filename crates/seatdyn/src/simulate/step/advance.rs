//! One step: the linear solve, Newton on the law elements' equations for the current
//! active set, then the stick/slip checks, the energy account and the events.

use super::{solve_small, Fric, Stepper, MAX_NEWTON, MAX_PASSES};
use crate::simulate::{Event, EventKind};
use crate::Error;

impl Stepper<'_, '_> {
    /// Advance from `u0` to `u1` (inputs at the step's ends) starting at time `t0`.
    pub(in crate::simulate) fn step(
        &mut self,
        u0: &[f64],
        u1: &[f64],
        t0: f64,
        events: &mut Vec<Event>,
    ) -> Result<(), Error> {
        self.linear_part(u0, u1);
        let before: Vec<(usize, Option<Fric>)> = self
            .lin
            .nl
            .iter()
            .filter(|&&e| self.fric[e].is_some())
            .map(|&e| (e, self.fric[e]))
            .collect();
        for (a, &e) in self.lin.nl.iter().enumerate() {
            self.buf.z[a] = self.d[e] + self.last_dd[a];
        }
        self.solve_laws()?;
        for _ in 0..MAX_PASSES {
            if !self.update_set() {
                break;
            }
            self.solve_laws()?;
        }
        // Δq = x − Y ḡ, then every deflection from the new state.
        let b = &mut self.buf;
        b.dq.copy_from(&b.x);
        b.dq.gemv(-1.0, &self.lin.y, &b.g, 1.0);
        let model = self.model;
        for (ei, e) in model.desc.elements.iter().enumerate() {
            let mut d: f64 = e
                .dof_row
                .iter()
                .map(|&(i, r)| r * (self.q[i] + b.dq[i]))
                .sum();
            for (j, s) in e.input_row.iter().enumerate() {
                if model.force_rows[j].is_none() {
                    d += s * u1[j];
                }
            }
            b.d1[ei] = d;
        }
        self.account();
        self.log_events(&before, t0, events);
        let h = self.h;
        for i in 0..self.n {
            let dq = self.buf.dq[i];
            self.q[i] += dq;
            self.v[i] = 2.0 * dq / h - self.v[i];
        }
        for (a, &e) in self.lin.nl.iter().enumerate() {
            self.last_dd[a] = self.buf.d1[e] - self.d[e];
        }
        std::mem::swap(&mut self.d, &mut self.buf.d1);
        self.lock_velocities();
        Ok(())
    }

    /// The step's linear part: each element's input change `du`, the load, and
    /// `x = A⁻¹ b` with `b = 2Mv/h + w + f ū − Σ r (k Δ⁻ + (k/2 + c/h) du)`; then each law
    /// element's free deflection `Δ⁻ + r·x + du` (where it would be without its laws).
    fn linear_part(&mut self, u0: &[f64], u1: &[f64]) {
        let model = self.model;
        let (h, lin, b) = (self.h, &self.lin, &mut self.buf);
        for (j, u) in b.ubar.iter_mut().enumerate() {
            *u = 0.5 * (u0[j] + u1[j]);
        }
        b.load.copy_from_slice(&model.w);
        model.input_force(&b.ubar, &mut b.load);
        let v = nalgebra::DVectorView::from_slice(&self.v, self.n);
        b.mv.gemv(1.0, &model.m, &v, 0.0);
        for i in 0..self.n {
            b.rhs_n[i] = 2.0 / h * b.mv[i] + b.load[i];
        }
        for (ei, e) in model.desc.elements.iter().enumerate() {
            let mut du = 0.0;
            for (j, s) in e.input_row.iter().enumerate() {
                if model.force_rows[j].is_none() {
                    du += s * (u1[j] - u0[j]);
                }
            }
            b.du[ei] = du;
            let f = lin.k[ei] * self.d[ei] + (0.5 * lin.k[ei] + lin.c[ei] / h) * du;
            for &(i, r) in &e.dof_row {
                b.rhs_n[i] -= r * f;
            }
        }
        b.x.gemv(1.0, &lin.a_inv, &b.rhs_n, 0.0);
        for (a, &e) in lin.nl.iter().enumerate() {
            let rx: f64 = model.desc.elements[e]
                .dof_row
                .iter()
                .map(|&(i, r)| r * b.x[i])
                .sum();
            b.dfree[a] = self.d[e] + rx + b.du[e];
        }
    }

    /// Each law element's step force `ḡ` and its slope at the current unknowns (a stuck
    /// element's deflection held, its force the multiplier `λ`).
    fn law_forces(&mut self) {
        let h = self.h;
        for (a, &e) in self.lin.nl.iter().enumerate() {
            let l = &self.model.laws[e];
            let d0 = self.d[e];
            if self.fric[e] == Some(Fric::Stick) {
                self.buf.z[a] = d0;
            }
            let d1 = self.buf.z[a];
            let sf = l.law_step(d0, d1, h);
            let (mut g, mut slope) = (sf.conservative + sf.dissipative, sf.slope);
            match (self.fric[e], l.friction) {
                (Some(Fric::Stick), _) => g += self.lambda[e],
                (Some(Fric::Slip(s)), Some(f)) => {
                    let (fv, dfv) = f.sliding((d1 - d0) / h);
                    g += s * fv;
                    slope += s * dfv / h;
                }
                _ => {}
            }
            self.buf.g[a] = g;
            self.buf.slope[a] = slope;
        }
    }

    /// Newton's method on `Δ⁺ + S ḡ(Δ⁺) = Δ_free` (unknown `Δ⁺`, or `λ` for a stuck
    /// element) on the current active set.
    fn solve_laws(&mut self) -> Result<(), Error> {
        let m = self.lin.nl.len();
        let mut last_change = f64::INFINITY;
        for _ in 0..MAX_NEWTON {
            self.law_forces();
            let (lin, b) = (&self.lin, &mut self.buf);
            let stuck = |a: usize| self.fric[lin.nl[a]] == Some(Fric::Stick);
            for a in 0..m {
                let sg: f64 = (0..m).map(|c| lin.s[(a, c)] * b.g[c]).sum();
                b.rhs[a] = b.dfree[a] - b.z[a] - sg;
                for c in 0..m {
                    let dg = if stuck(c) { 1.0 } else { b.slope[c] };
                    let eye = if a == c && !stuck(c) { 1.0 } else { 0.0 };
                    b.jac[a * m + c] = eye + lin.s[(a, c)] * dg;
                }
            }
            if !solve_small(&mut b.jac, &mut b.rhs, m) {
                return Err(Error::Numerical(format!(
                    "the law elements' step equations are singular at time step {:e} s (stuck \
                     friction elements that hold the same motion, or a Stribeck fall steeper \
                     than the step resolves); use more substeps",
                    self.h
                )));
            }
            let (mut change, mut size, mut scale) = (0.0f64, 0.0f64, 1e-3f64);
            for a in 0..m {
                let e = lin.nl[a];
                if stuck(a) {
                    self.lambda[e] += b.rhs[a];
                    change = change.max((b.rhs[a] * lin.s[(a, a)]).abs());
                } else {
                    b.z[a] += b.rhs[a];
                    change = change.max(b.rhs[a].abs());
                    size = size.max((b.z[a] - self.d[e]).abs());
                }
                scale = scale.max(self.d[e].abs());
            }
            // Converged: the update is below 1e-12 of the step, or rounding of the forces
            // (1e-15 of the deflections) no longer lets it fall.
            let floor = 1e-15 * scale;
            let stalled = change >= last_change && change <= 1e3 * floor;
            last_change = change;
            if change <= 1e-12 * size + floor || stalled {
                self.law_forces();
                return Ok(());
            }
        }
        Err(Error::Numerical(format!(
            "the implicit step did not converge in {MAX_NEWTON} Newton iterations (time step \
             {:e} s); use more substeps",
            self.h
        )))
    }

    /// Stick/slip changes the converged step asks for; whether any was made.
    fn update_set(&mut self) -> bool {
        let mut changed = false;
        for (a, &e) in self.lin.nl.iter().enumerate() {
            let Some(f) = self.model.laws[e].friction else {
                continue;
            };
            let rate = (self.buf.z[a] - self.d[e]) / self.h;
            match self.fric[e] {
                Some(Fric::Stick) if self.lambda[e].abs() > f.breakaway => {
                    self.fric[e] = Some(Fric::Slip(self.lambda[e].signum()));
                    self.lambda[e] = 0.0;
                    changed = true;
                }
                Some(Fric::Slip(sign)) if rate * sign < 0.0 => {
                    self.fric[e] = Some(Fric::Stick);
                    self.lambda[e] = sign * f.sliding(0.0).0;
                    changed = true;
                }
                _ => {}
            }
        }
        changed
    }

    /// Input work and dissipation of the step, each element's step force evaluated at
    /// its new deflection.
    fn account(&mut self) {
        let (model, h, b) = (self.model, self.h, &self.buf);
        for (ei, l) in model.laws.iter().enumerate() {
            let (d0, d1) = (self.d[ei], b.d1[ei]);
            let sf = l.law_step(d0, d1, h);
            let mut fd = sf.dissipative + l.c * (d1 - d0) / h;
            match (self.fric[ei], l.friction) {
                (Some(Fric::Stick), _) => fd += self.lambda[ei],
                (Some(Fric::Slip(s)), Some(fr)) => fd += s * fr.sliding((d1 - d0) / h).0,
                _ => {}
            }
            let f = sf.conservative + 0.5 * l.k * (d0 + d1) + fd;
            self.energy.input_j += f * b.du[ei];
            self.energy.dissipated_j += fd * (d1 - d0);
        }
        let forced: f64 = (0..self.n)
            .map(|i| (b.load[i] - model.w[i]) * b.dq[i])
            .sum();
        self.energy.input_j += forced;
    }

    /// A stuck element moves with its other end: the trapezoidal velocity `2Δq/h − v` would
    /// ring about that (±v from step to step), so the velocities are projected onto the
    /// stuck elements' constraints `r·v = −s·u̇` in the mass metric, the kinetic energy
    /// that takes booked as dissipated (the locking loss of a step of finite length).
    fn lock_velocities(&mut self) {
        let lin = &self.lin;
        let stuck: Vec<usize> = (0..lin.nl.len())
            .filter(|&a| self.fric[lin.nl[a]] == Some(Fric::Stick))
            .collect();
        if stuck.is_empty() {
            return;
        }
        let ns = stuck.len();
        let (b, desc) = (&mut self.buf, self.model.desc);
        for (r, &a) in stuck.iter().enumerate() {
            let e = lin.nl[a];
            let gv: f64 = desc.elements[e]
                .dof_row
                .iter()
                .map(|&(i, c)| c * self.v[i])
                .sum();
            b.rhs[r] = gv + b.du[e] / self.h;
            for (c, &a2) in stuck.iter().enumerate() {
                b.jac[r * ns + c] = lin.r_minv_r[(a, a2)];
            }
        }
        if !solve_small(&mut b.jac, &mut b.rhs, ns) {
            return;
        }
        let m = &self.model.m;
        let ke = |x: &[f64]| -> f64 {
            let mut s = 0.0;
            for i in 0..x.len() {
                for j in 0..x.len() {
                    s += x[i] * m[(i, j)] * x[j];
                }
            }
            0.5 * s
        };
        let before = ke(&self.v);
        for (r, &a) in stuck.iter().enumerate() {
            for i in 0..self.n {
                self.v[i] -= lin.minv_r[(i, a)] * b.rhs[r];
            }
        }
        self.energy.dissipated_j += before - ke(&self.v);
    }

    fn log_events(&self, before: &[(usize, Option<Fric>)], t0: f64, events: &mut Vec<Event>) {
        let d1 = &self.buf.d1;
        for &ei in &self.lin.nl {
            let Some(stop) = &self.model.laws[ei].stop else {
                continue;
            };
            let (a, b) = (stop.in_contact(self.d[ei]), stop.in_contact(d1[ei]));
            if a != b {
                let edge = if (d1[ei] > stop.upper) || (self.d[ei] > stop.upper) {
                    stop.upper
                } else {
                    stop.lower
                };
                let frac = ((edge - self.d[ei]) / (d1[ei] - self.d[ei])).clamp(0.0, 1.0);
                events.push(Event {
                    t_s: t0 + frac * self.h,
                    element: ei,
                    kind: if b {
                        EventKind::StopContact
                    } else {
                        EventKind::StopRelease
                    },
                });
            }
        }
        for &(ei, was) in before {
            let kind = match (was, self.fric[ei]) {
                (Some(Fric::Stick), Some(Fric::Slip(_))) => EventKind::Slip,
                (Some(Fric::Slip(_)), Some(Fric::Stick)) => EventKind::Stick,
                _ => continue,
            };
            events.push(Event {
                t_s: t0 + self.h,
                element: ei,
                kind,
            });
        }
    }
}
