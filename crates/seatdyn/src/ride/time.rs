//! Ride in the time domain: the state space discretised exactly for inputs linear over each
//! step (first-order hold), the channel outputs, and the digital ISO 2631-1 weighting of
//! their histories.

use super::channel::{channels, Channel};
use crate::error::Error;
use crate::power::DamperSet;
use crate::system::LinearSystem;
use nalgebra::DMatrix;
use seatdyn_core::ModelDescription;
use seatdyn_signal::digital::DigitalWeighting;

/// First-order-hold discretisation of the state space and the channel outputs: exact for
/// inputs linear over each step (see [`Simulator::new`]).
pub struct Simulator {
    n2: usize,
    /// Column-major Φ (2n × 2n) and Γ (2n × 2m) of the first-order-hold discretisation:
    /// columns for the input u and for its rate over the step.
    phi: Vec<f64>,
    gamma: Vec<f64>,
    /// Number of inputs `m`.
    ni: usize,
    /// Per channel: output row over the state (2n) and over the input (2m), giving the
    /// acceleration `(A y + B u)` of the DOF, or the ground's motion per input.
    out: Vec<ChannelOut>,
    channels: Vec<Channel>,
    /// Thesis dampers: damping coefficient and the rows giving Δ̇ = r·q̇ + s·u̇.
    dampers: Vec<DamperRate>,
    /// `K⁻¹ f_k`: the static displacement per unit input (n × m), to start a
    /// record in equilibrium with its first input sample rather than with a step.
    statics: DMatrix<f64>,
    pub dt: f64,
}

/// A damper's coefficient and the rows of its rate `Δ̇ = r·y + s·u̇` over the state.
type DamperRate = (f64, Vec<(usize, f64)>, Vec<f64>);

/// Time-domain results of [`Simulator::run`].
#[derive(Clone, Debug)]
pub struct History {
    /// Per channel: unweighted acceleration (m/s²).
    pub accel: Vec<Vec<f64>>,
    /// Mean absorbed power of the thesis's dampers over the record (W), `Σ c ⟨Δ̇²⟩`.
    pub absorbed_power_w: f64,
}

impl Simulator {
    /// The simulator of the floor axes: `x0`, `z0` histories (named inputs move together,
    /// [`ModelDescription::rigid_axes`]).
    pub fn new(desc: &ModelDescription, p: &[f64], dt: f64) -> Result<Self, Error> {
        Simulator::with_inputs(&desc.rigid_axes(), p, dt)
    }

    /// The simulator of every input of `desc` ([`Simulator::run_inputs`] takes one history
    /// per input, in [`ModelDescription::inputs`] order).
    pub fn with_inputs(desc: &ModelDescription, p: &[f64], dt: f64) -> Result<Self, Error> {
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(Error::from(format!("time step must be positive, got {dt}")));
        }
        let ch = channels(desc)?;
        let sys = LinearSystem::new(desc, p);
        let ss = sys.state_space();
        let n2 = 2 * sys.n;
        let ni = sys.n_inputs();
        // The floor enters with its rate (ẏ = A y + B0 u + B1 u̇: dampers to the floor), so a
        // zero-order hold on u and u̇ would be inconsistent within a step. A first-order hold
        // is exact for inputs linear over each step, with u̇ = (u_{k+1} − u_k)/dt constant:
        // the augmented state [y; u; w], u̇ = w, ẇ = 0 gives
        // exp([[A, B0, B1], [0, 0, I], [0, 0, 0]] dt) = [[Φ, Γu, Γw], …] and
        // y_{k+1} = Φ y_k + Γu u_k + Γw (u_{k+1} − u_k)/dt.
        let b0 = ss.b.columns(0, ni).into_owned();
        let b1 = ss.b.columns(ni, ni).into_owned();
        let m = n2 + 2 * ni;
        let mut aug = DMatrix::zeros(m, m);
        aug.view_mut((0, 0), (n2, n2)).copy_from(&(&ss.a * dt));
        aug.view_mut((0, n2), (n2, ni)).copy_from(&(&b0 * dt));
        aug.view_mut((0, n2 + ni), (n2, ni)).copy_from(&(&b1 * dt));
        for j in 0..ni {
            aug[(n2 + j, n2 + ni + j)] = dt;
        }
        let e = aug.exp();
        if !e.iter().all(|x| x.is_finite()) {
            return Err(Error::Numerical(
                "matrix exponential did not converge".into(),
            ));
        }
        let phi: Vec<f64> = e.view((0, 0), (n2, n2)).iter().copied().collect();
        // Γ (2n × 2m): columns for u (x0, z0) then w (ẋ0, ż0 over the step).
        let gamma: Vec<f64> = e.view((0, n2), (n2, 2 * ni)).iter().copied().collect();
        let n = sys.n;
        let out = ch
            .iter()
            .map(|c| match c.motion.row(c.axis) {
                Some(row) => {
                    let mut a = vec![0.0; n2];
                    let mut b = vec![0.0; 2 * ni];
                    for &(d, k) in row {
                        for (o, v) in a.iter_mut().zip(ss.a.row(n + d).iter()) {
                            *o += v * k;
                        }
                        for (o, v) in b.iter_mut().zip(ss.b.row(n + d).iter()) {
                            *o += v * k;
                        }
                    }
                    ChannelOut::State(a, b)
                }
                None => ChannelOut::Input(c.motion.input_row(c.axis).unwrap_or_default()),
            })
            .collect();
        let dampers = desc
            .elements
            .iter()
            .filter(|e| DamperSet::Thesis.selects(e))
            .map(|e| {
                (
                    p[e.damping().unwrap()],
                    e.dof_row.iter().map(|(i, c)| (n + i, *c)).collect(),
                    e.input_row.clone(),
                )
            })
            .collect();
        let statics = sys
            .k
            .clone()
            .lu()
            .solve(&sys.fk)
            .ok_or_else(|| Error::Numerical("singular stiffness matrix".into()))?;
        Ok(Simulator {
            n2,
            ni,
            phi,
            gamma,
            out,
            channels: ch,
            dampers,
            statics,
            dt,
        })
    }

    pub fn channels(&self) -> &[Channel] {
        &self.channels
    }

    /// Simulate floor/road displacement histories `x0`, `z0` (m, sampled at `dt`, same
    /// length) from rest: each channel's acceleration and the dampers' absorbed power.
    pub fn run(&self, x0: &[f64], z0: &[f64]) -> Result<History, Error> {
        if x0.len() != z0.len() {
            return Err(Error::from("x0 and z0 histories differ in length"));
        }
        self.run_inputs(&[x0, z0])
    }

    /// Simulate one displacement (or force) history per input (sampled at `dt`, same
    /// length), from static equilibrium with the first samples.
    pub fn run_inputs(&self, u_hist: &[&[f64]]) -> Result<History, Error> {
        let ni = self.ni;
        if u_hist.len() != ni {
            return Err(Error::from(format!(
                "the model has {ni} inputs, but {} histories were given",
                u_hist.len()
            )));
        }
        let n = u_hist.first().map_or(0, |h| h.len());
        if u_hist.iter().any(|h| h.len() != n) {
            return Err(Error::from("input histories differ in length"));
        }
        let n2 = self.n2;
        let dt = self.dt;
        // Start in static equilibrium with the first input sample, at rest.
        let mut y = vec![0.0; n2];
        if n > 0 {
            for (i, yi) in y.iter_mut().enumerate().take(n2 / 2) {
                *yi = (0..ni).fold(0.0, |a, j| a + self.statics[(i, j)] * u_hist[j][0]);
            }
        }
        let mut next = vec![0.0; n2];
        let mut outs = vec![Vec::with_capacity(n); self.channels.len()];
        let mut energy = 0.0;
        let mut u = vec![0.0; 2 * ni];
        let mut hold = vec![0.0; 2 * ni];
        for k in 0..n {
            for j in 0..ni {
                u[j] = u_hist[j][k];
                u[ni + j] = central_rate(u_hist[j], k, dt);
            }
            for (o, out) in self.out.iter().zip(outs.iter_mut()) {
                out.push(channel_accel(o, &y, &u, u_hist, k, dt));
            }
            energy += self.damper_power(&y, &u[ni..]);
            // First-order hold: the input and its slope over [k, k+1].
            for j in 0..ni {
                hold[j] = u[j];
                hold[ni + j] = if k + 1 < n {
                    (u_hist[j][k + 1] - u_hist[j][k]) / dt
                } else {
                    0.0
                };
            }
            self.step(&y, &hold, &mut next);
            std::mem::swap(&mut y, &mut next);
        }
        Ok(History {
            accel: outs,
            absorbed_power_w: if n > 0 { energy / n as f64 } else { 0.0 },
        })
    }

    /// The dampers' instantaneous power `Σ c Δ̇²` at state `y` and input rates `u_rate`.
    fn damper_power(&self, y: &[f64], u_rate: &[f64]) -> f64 {
        let mut p = 0.0;
        for (c, row, sr) in &self.dampers {
            let mut d = sr.iter().zip(u_rate).fold(0.0, |a, (s, v)| a + s * v);
            for (i, r) in row {
                d += y[*i] * r;
            }
            p += c * d * d;
        }
        p
    }

    /// One step `next = Φ y + Γ hold` (column-major axpy form, which vectorises).
    fn step(&self, y: &[f64], hold: &[f64], next: &mut [f64]) {
        let n2 = self.n2;
        next.iter_mut().for_each(|v| *v = 0.0);
        for (j, yj) in y.iter().enumerate() {
            let col = &self.phi[j * n2..(j + 1) * n2];
            for i in 0..n2 {
                next[i] += col[i] * yj;
            }
        }
        for (j, uj) in hold.iter().enumerate() {
            let col = &self.gamma[j * n2..(j + 1) * n2];
            for i in 0..n2 {
                next[i] += col[i] * uj;
            }
        }
    }
}

/// The rate of sampled signal `s` at sample `k`: central difference inside, one-sided at
/// the ends, zero for fewer than two samples.
fn central_rate(s: &[f64], k: usize, dt: f64) -> f64 {
    let n = s.len();
    if n < 2 {
        0.0
    } else if k == 0 {
        (s[1] - s[0]) / dt
    } else if k == n - 1 {
        (s[n - 1] - s[n - 2]) / dt
    } else {
        (s[k + 1] - s[k - 1]) / (2.0 * dt)
    }
}

/// The second difference of `s` at sample `k` (zero at the ends).
fn second_rate(s: &[f64], k: usize, dt: f64) -> f64 {
    let n = s.len();
    if n < 3 || k == 0 || k == n - 1 {
        0.0
    } else {
        (s[k + 1] - 2.0 * s[k] + s[k - 1]) / (dt * dt)
    }
}

/// A channel's acceleration at sample `k`, from the state `y` and inputs `u` (a point on a
/// body) or from the inputs' second differences alone (a point on a ground).
fn channel_accel(
    o: &ChannelOut,
    y: &[f64],
    u: &[f64],
    u_hist: &[&[f64]],
    k: usize,
    dt: f64,
) -> f64 {
    match o {
        ChannelOut::Input(c) => c.iter().zip(u_hist).fold(0.0, |a, (c, h)| {
            a + if *c == 0.0 {
                0.0
            } else {
                c * second_rate(h, k, dt)
            }
        }),
        ChannelOut::State(ra, rb) => {
            let mut s = 0.0;
            for (r, yi) in ra.iter().zip(y) {
                s += r * yi;
            }
            for (r, ui) in rb.iter().zip(u) {
                s += r * ui;
            }
            s
        }
    }
}

/// How a channel's acceleration is formed: from the state and the inputs (a point on a
/// body), or from the inputs alone (a point on a ground), per unit of each input.
enum ChannelOut {
    State(Vec<f64>, Vec<f64>),
    Input(Vec<f64>),
}

/// Weight a channel's acceleration history with its ISO 2631-1 digital filter.
pub fn weight_history(c: &Channel, a: &[f64], fs_hz: f64) -> Result<Vec<f64>, Error> {
    let mut f = DigitalWeighting::new(c.weighting, fs_hz)?;
    Ok(f.filter_slice(a))
}
