//! The output samples: DOFs, element deflections and forces, site accelerations, each at
//! the sample's instant (the laws evaluated at the state and its rate; a stuck friction
//! element carries the holding force of the step that ended there).

use super::{Fric, Stepper};
use crate::simulate::{Energy, Event, Model, Outcome, Request};
use nalgebra::DVector;

pub(super) struct Recorder<'m, 'a> {
    model: &'m Model<'a>,
    /// `M⁻¹` (the accelerations of every sample: one dense product), and work space.
    m_inv: Option<nalgebra::DMatrix<f64>>,
    gf: DVector<f64>,
    acc: DVector<f64>,
    q: Vec<Vec<f64>>,
    qd: Vec<Vec<f64>>,
    deflection: Vec<Vec<f64>>,
    force: Vec<Vec<f64>>,
    sites: Vec<[Vec<f64>; 2]>,
    ground: [Vec<f64>; 2],
}

impl<'m, 'a> Recorder<'m, 'a> {
    pub fn new(model: &'m Model<'a>, samples: usize) -> Self {
        let n = model.desc.n_dof();
        let ne = model.desc.elements.len();
        let vecs = |k: usize| vec![Vec::with_capacity(samples); k];
        Recorder {
            model,
            m_inv: model.m.clone().try_inverse(),
            gf: DVector::zeros(n),
            acc: DVector::zeros(n),
            q: vecs(n),
            qd: vecs(n),
            deflection: vecs(ne),
            force: vecs(ne),
            sites: (0..model.desc.sites.len())
                .map(|_| [Vec::with_capacity(samples), Vec::with_capacity(samples)])
                .collect(),
            ground: [Vec::with_capacity(samples), Vec::with_capacity(samples)],
        }
    }

    /// Record sample `k` of the stepper's current state.
    pub fn record(&mut self, s: &Stepper, req: &Request, k: usize, q0: &[f64], d0: &[f64]) {
        let desc = self.model.desc;
        let (u, ud, udd) = input_derivatives(req, k);
        let gf = self.gf.as_mut_slice();
        gf.copy_from_slice(&self.model.w);
        self.model.input_force(&u, gf);
        for (ei, (e, l)) in desc.elements.iter().zip(&self.model.laws).enumerate() {
            let d = s.d[ei];
            let mut rate: f64 = e.dof_row.iter().map(|&(i, r)| r * s.v[i]).sum();
            for (j, sj) in e.input_row.iter().enumerate() {
                if self.model.force_rows[j].is_none() {
                    rate += sj * ud[j];
                }
            }
            let mut f = l.elastic(d).0 + l.viscous(d, rate);
            match (s.fric[ei], l.friction) {
                (Some(Fric::Stick), _) => f += s.lambda[ei],
                (Some(Fric::Slip(sign)), Some(fr)) => f += sign * fr.sliding(rate).0,
                _ => {}
            }
            for &(i, r) in &e.dof_row {
                gf[i] -= r * f;
            }
            self.deflection[ei].push(d - d0[ei]);
            self.force[ei].push(f);
        }
        match &self.m_inv {
            Some(m_inv) => self.acc.gemv(1.0, m_inv, &self.gf, 0.0),
            None => self.acc.fill(0.0),
        }
        let acc = &self.acc;
        for i in 0..s.n {
            self.q[i].push(s.q[i] - q0[i]);
            self.qd[i].push(s.v[i]);
        }
        let default = desc.inputs == seatdyn_core::ModelInput::defaults();
        for axis in 0..2 {
            self.ground[axis].push(if default { udd[axis] } else { 0.0 });
        }
        for (si, site) in desc.sites.iter().enumerate() {
            for axis in 0..2 {
                let a = if site.on_ground() {
                    let coef = ground_coefficients(site, axis, udd.len());
                    coef.iter().zip(&udd).map(|(c, a)| c * a).sum()
                } else {
                    let row = if axis == 0 { &site.x_row } else { &site.z_row };
                    row.iter().map(|&(i, r)| r * acc[i]).sum()
                };
                self.sites[si][axis].push(a);
            }
        }
    }

    pub fn finish(
        self,
        q_static: Vec<f64>,
        deflection_static: Vec<f64>,
        events: Vec<Event>,
        energy: Energy,
    ) -> Outcome {
        Outcome {
            dt: 0.0,
            q: self.q,
            qd: self.qd,
            deflection: self.deflection,
            force: self.force,
            site_accel: self.sites,
            ground_accel: self.ground,
            q_static,
            deflection_static,
            events,
            energy,
        }
    }
}

/// A ground site's motion along `axis` per unit of each input (`x0`, `z0` for the
/// default ground).
pub(in crate::simulate) fn ground_coefficients(
    site: &seatdyn_core::Site,
    axis: usize,
    ni: usize,
) -> Vec<f64> {
    let c = if axis == 0 {
        &site.input_x
    } else {
        &site.input_z
    };
    if !c.is_empty() {
        return c.clone();
    }
    let mut v = vec![0.0; ni];
    if axis < ni {
        v[axis] = 1.0;
    }
    v
}

/// Inputs at sample `k`, their rates and accelerations (central differences, one-sided
/// rates and zero acceleration at the ends, as the first-order-hold simulator's outputs).
pub(in crate::simulate) fn input_derivatives(
    req: &Request,
    k: usize,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = req.inputs[0].len();
    let dt = req.dt;
    let mut u = Vec::new();
    let mut ud = Vec::new();
    let mut udd = Vec::new();
    for s in &req.inputs {
        u.push(s[k]);
        ud.push(if k == 0 {
            (s[1] - s[0]) / dt
        } else if k == n - 1 {
            (s[n - 1] - s[n - 2]) / dt
        } else {
            (s[k + 1] - s[k - 1]) / (2.0 * dt)
        });
        udd.push(if k == 0 || k == n - 1 {
            0.0
        } else {
            (s[k + 1] - 2.0 * s[k] + s[k - 1]) / (dt * dt)
        });
    }
    (u, ud, udd)
}
