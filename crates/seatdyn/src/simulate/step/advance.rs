//! One step: Newton on the current active set, then the stick/slip checks.

use super::{Fric, Stepper, MAX_NEWTON, MAX_PASSES, REFRESH_AFTER};
use crate::simulate::{Event, EventKind};
use crate::Error;
use nalgebra::DVector;

/// The converged step: new DOFs, deflections, and each element's step force split.
struct Solved {
    dq: Vec<f64>,
    d1: Vec<f64>,
    /// Per element: total step force and its dissipative part (friction included).
    force: Vec<f64>,
    dissipative: Vec<f64>,
}

impl Stepper<'_, '_> {
    /// Advance from `u0` to `u1` (inputs at the step's ends) starting at time `t0`.
    pub(in crate::simulate) fn step(
        &mut self,
        u0: &[f64],
        u1: &[f64],
        t0: f64,
        events: &mut Vec<Event>,
    ) -> Result<(), Error> {
        let before = self.fric.clone();
        let mut solved = self.solve_set(u0, u1)?;
        for _ in 0..MAX_PASSES {
            if !self.update_set(&solved) {
                break;
            }
            self.factor = None;
            solved = self.solve_set(u0, u1)?;
        }
        self.account(&solved, u0, u1);
        self.log_events(&solved.d1, &before, t0, events);
        let h = self.h;
        for i in 0..self.n {
            let dq = solved.dq[i];
            self.q[i] += dq;
            let v = 2.0 * dq / h - self.v[i];
            self.accel[i] = (v - self.v[i]) / h;
            self.v[i] = v;
        }
        self.d = solved.d1;
        self.lock_velocities(u0, u1);
        Ok(())
    }

    /// A stuck element moves with its other end: the trapezoidal velocity `2Δq/h − v` would
    /// ring about that (±v from step to step), so the velocities are projected onto the
    /// stuck elements' constraints `r·v = −s·u̇` in the mass metric, the kinetic energy
    /// that takes booked as dissipated (the locking loss of a step of finite length).
    fn lock_velocities(&mut self, u0: &[f64], u1: &[f64]) {
        let stuck: Vec<usize> = (0..self.fric.len())
            .filter(|&i| self.fric[i] == Some(super::Fric::Stick))
            .collect();
        if stuck.is_empty() {
            return;
        }
        let model = self.model;
        let n = self.n;
        let mut g = nalgebra::DMatrix::zeros(stuck.len(), n);
        let mut target = DVector::zeros(stuck.len());
        for (r, &ei) in stuck.iter().enumerate() {
            let e = &model.desc.elements[ei];
            for &(i, c) in &e.dof_row {
                g[(r, i)] += c;
            }
            for (j, sj) in e.input_row.iter().enumerate() {
                if model.force_rows[j].is_none() {
                    target[r] -= sj * (u1[j] - u0[j]) / self.h;
                }
            }
        }
        let v = DVector::from_column_slice(&self.v);
        let Some(minv_gt) = self.m_lu.solve(&g.transpose()) else {
            return;
        };
        let Some(mu) = (&g * &minv_gt).lu().solve(&(&g * &v - target)) else {
            return;
        };
        let w = &v - minv_gt * mu;
        let ke = |x: &DVector<f64>| 0.5 * (&model.m * x).dot(x);
        self.energy.dissipated_j += ke(&v) - ke(&w);
        self.v = w.iter().copied().collect();
    }

    /// Newton's method for `Δq` (and the stuck elements' forces) on the current set.
    fn solve_set(&mut self, u0: &[f64], u1: &[f64]) -> Result<Solved, Error> {
        let (n, h) = (self.n, self.h);
        let m = &self.model.m;
        // Predictor: the last step's mean acceleration carried on.
        let mut dq: Vec<f64> = self
            .v
            .iter()
            .zip(&self.accel)
            .map(|(v, a)| v * h + 0.5 * h * h * a)
            .collect();
        let mut ubar: Vec<f64> = u0.iter().zip(u1).map(|(a, b)| 0.5 * (a + b)).collect();
        let mut load = self.model.w.clone();
        self.model.input_force(&ubar, &mut load);
        ubar.clear();
        let mv = m * DVector::from_column_slice(&self.v);
        let mut since_refresh = 0;
        let mut last_change = f64::INFINITY;
        for _ in 0..MAX_NEWTON {
            let qn: Vec<f64> = self.q.iter().zip(&dq).map(|(a, b)| a + b).collect();
            let d1 = self.model.deflections(&qn, u1);
            if self.factor.is_none() || since_refresh >= REFRESH_AFTER {
                self.refactor(&d1)?;
                since_refresh = 0;
            }
            let (r, force, dissipative) = self.residual(&dq, &d1, &mv, &load);
            let f = self.factor.as_ref().expect("factorised above");
            let mut a =
                f.lu.solve(&(-&r))
                    .ok_or_else(|| Error::Numerical("the step matrix is singular".into()))?;
            if let Some(schur) = &f.schur {
                // Constraints G Δq⁺ = −g (g: the stuck elements' deflection change).
                let g = DVector::from_iterator(
                    f.stuck.len(),
                    f.stuck.iter().map(|&e| d1[e] - self.d[e]),
                );
                let ga = f.y.transpose() * &a;
                let dl = schur.solve(&(ga + g)).ok_or_else(|| {
                    Error::Numerical("the stuck friction elements are redundant".into())
                })?;
                a -= &f.y * &dl;
                for (c, &e) in f.stuck.iter().enumerate() {
                    self.lambda[e] += dl[c];
                }
            }
            let size = dq.iter().fold(0.0f64, |s, x| s.max(x.abs()));
            let change = a.amax();
            for i in 0..n {
                dq[i] += a[i];
            }
            since_refresh += 1;
            // Converged: the update is below 1e-12 of the step, or rounding of the forces
            // (1e-15 of the displacements) no longer lets it fall.
            let floor = 1e-15 * self.q.iter().fold(1e-3f64, |s, x| s.max(x.abs()));
            let stalled = change >= last_change && change <= 1e3 * floor;
            last_change = change;
            if change <= 1e-12 * size + floor || stalled {
                let qn: Vec<f64> = self.q.iter().zip(&dq).map(|(a, b)| a + b).collect();
                let d1 = self.model.deflections(&qn, u1);
                let (_, force, dissipative) = self.residual(&dq, &d1, &mv, &load);
                return Ok(Solved {
                    dq,
                    d1,
                    force,
                    dissipative,
                });
            }
            let _ = (force, dissipative);
        }
        Err(Error::Numerical(format!(
            "the implicit step did not converge in {MAX_NEWTON} Newton iterations (time step \
             {h:e} s); use more substeps"
        )))
    }

    /// `2M Δq/h² − 2M v/h − load + Σ r F̄`, with each element's step force.
    fn residual(
        &self,
        dq: &[f64],
        d1: &[f64],
        mv: &DVector<f64>,
        load: &[f64],
    ) -> (DVector<f64>, Vec<f64>, Vec<f64>) {
        let h = self.h;
        let mdq = &self.model.m * DVector::from_column_slice(dq);
        let mut r = DVector::from_fn(self.n, |i, _| {
            2.0 / (h * h) * mdq[i] - 2.0 / h * mv[i] - load[i]
        });
        let ne = d1.len();
        let (mut force, mut diss) = (vec![0.0; ne], vec![0.0; ne]);
        for (ei, (e, l)) in self.model.element_laws() {
            let (d0, d1) = (self.d[ei], d1[ei]);
            let sf = l.step(d0, d1, h);
            let mut fd = sf.dissipative;
            match (self.fric[ei], l.friction) {
                (Some(Fric::Stick), _) => fd += self.lambda[ei],
                (Some(Fric::Slip(s)), Some(fr)) => fd += s * fr.sliding((d1 - d0) / h).0,
                _ => {}
            }
            let f = sf.conservative + fd;
            force[ei] = f;
            diss[ei] = fd;
            for &(i, ri) in &e.dof_row {
                r[i] += ri * f;
            }
        }
        (r, force, diss)
    }

    /// Stick/slip changes the converged step asks for; whether any was made.
    fn update_set(&mut self, s: &Solved) -> bool {
        let mut changed = false;
        for (ei, l) in self.model.laws.iter().enumerate() {
            let Some(f) = l.friction else { continue };
            let rate = (s.d1[ei] - self.d[ei]) / self.h;
            match self.fric[ei] {
                Some(Fric::Stick) if self.lambda[ei].abs() > f.breakaway => {
                    self.fric[ei] = Some(Fric::Slip(self.lambda[ei].signum()));
                    self.lambda[ei] = 0.0;
                    changed = true;
                }
                Some(Fric::Slip(sign)) if rate * sign < 0.0 => {
                    self.fric[ei] = Some(Fric::Stick);
                    self.lambda[ei] = sign * f.sliding(0.0).0;
                    changed = true;
                }
                _ => {}
            }
        }
        changed
    }

    /// Input work and dissipation of the step.
    fn account(&mut self, s: &Solved, u0: &[f64], u1: &[f64]) {
        let model = self.model;
        for (ei, e) in model.desc.elements.iter().enumerate() {
            let mut du = 0.0;
            for (j, sj) in e.input_row.iter().enumerate() {
                if model.force_rows[j].is_none() {
                    du += sj * (u1[j] - u0[j]);
                }
            }
            self.energy.input_j += s.force[ei] * du;
            self.energy.dissipated_j += s.dissipative[ei] * (s.d1[ei] - self.d[ei]);
        }
        let ubar: Vec<f64> = u0.iter().zip(u1).map(|(a, b)| 0.5 * (a + b)).collect();
        let mut f = vec![0.0; self.n];
        model.input_force(&ubar, &mut f);
        self.energy.input_j += f.iter().zip(&s.dq).map(|(a, b)| a * b).sum::<f64>();
    }

    fn log_events(&self, d1: &[f64], before: &[Option<Fric>], t0: f64, events: &mut Vec<Event>) {
        for (ei, l) in self.model.laws.iter().enumerate() {
            if let Some(stop) = &l.stop {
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
            let kind = match (before[ei], self.fric[ei]) {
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
