//! Each element's force law in the time integrator, as the discrete force over one step.
//!
//! The integrator is the discrete-gradient (energy-consistent) form of the trapezoidal
//! rule: over a step from deflection `Δ⁻` to `Δ⁺` (rate `ρ = (Δ⁺ − Δ⁻)/h`) an element
//! exerts the constant force `F̄ = F̄_c + F̄_d`, its conservative part the secant
//! `(V(Δ⁺) − V(Δ⁻))/(Δ⁺ − Δ⁻)` of its potential (so the stored energy changes by exactly
//! the work done) and its dissipative part a function of the rate that never generates
//! energy. Friction is set-valued and resolved by the step's active set (`step.rs`); here it
//! gives its sliding force. One function per law.

use seatdyn_core::{Element, Table, Term, STOP_REFERENCE};

/// Below this step in deflection (m, rad) the secant is taken at the midpoint (the two are
/// equal to rounding; the secant's difference quotient would lose the digits).
const SECANT_MIN: f64 = 1e-10;

/// One element's laws with their parameters read, ready for the steps.
#[derive(Clone, Debug)]
pub(crate) struct ElementLaw {
    pub k: f64,
    pub c: f64,
    pub curve: Option<Table>,
    pub damper: Option<Table>,
    pub stop: Option<Stop>,
    pub friction: Option<Friction>,
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Stop {
    /// Absolute deflections (m, rad) where contact begins: equilibrium plus the gaps.
    pub lower: f64,
    pub upper: f64,
    pub k: f64,
    pub exponent: f64,
    pub c: f64,
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Friction {
    /// Sliding force and breakaway force (equal without Stribeck).
    pub kinetic: f64,
    pub breakaway: f64,
    pub stribeck_velocity: f64,
}

impl Friction {
    /// Sliding force magnitude at rate `v` and its derivative in `v` (for `v ≠ 0`).
    pub fn sliding(&self, v: f64) -> (f64, f64) {
        if self.breakaway == self.kinetic {
            return (self.kinetic, 0.0);
        }
        let r = v / self.stribeck_velocity;
        let e = (-r * r).exp();
        let f = self.kinetic + (self.breakaway - self.kinetic) * e;
        let df = (self.breakaway - self.kinetic) * e * (-2.0 * r / self.stribeck_velocity);
        (f, df * v.signum())
    }
}

/// The discrete force of one step and its derivative in `Δ⁺`.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct StepForce {
    /// Conservative part (the secant of the potential).
    pub conservative: f64,
    /// Dissipative part (dampers, stop damping; not friction).
    pub dissipative: f64,
    /// `∂F̄/∂Δ⁺`.
    pub slope: f64,
}

impl ElementLaw {
    pub fn new(e: &Element, p: &[f64], static_deflection: f64) -> ElementLaw {
        let mut l = ElementLaw {
            k: e.stiffness().map_or(0.0, |i| p[i]),
            c: e.damping().map_or(0.0, |i| p[i]),
            curve: None,
            damper: None,
            stop: None,
            friction: None,
        };
        for law in e.terms() {
            match law {
                Term::Curve { deflection, force } => l.curve = Table::new(deflection, force),
                Term::DamperCurve { velocity, force } => l.damper = Table::new(velocity, force),
                Term::Stop {
                    lower,
                    upper,
                    k,
                    exponent,
                    c,
                } => {
                    l.stop = Some(Stop {
                        lower: static_deflection + lower,
                        upper: static_deflection + upper,
                        k: p[*k],
                        exponent: *exponent,
                        c: c.map_or(0.0, |i| p[i]),
                    })
                }
                Term::Friction {
                    force,
                    static_force,
                    stribeck_velocity,
                } => {
                    l.friction = Some(Friction {
                        kinetic: p[*force],
                        breakaway: static_force.map_or(p[*force], |i| p[i]),
                        stribeck_velocity: *stribeck_velocity,
                    })
                }
            }
        }
        l
    }

    /// Potential energy at deflection `d` (J), from the drawn reference's zero.
    pub fn potential(&self, d: f64) -> f64 {
        let mut v = 0.5 * self.k * d * d;
        if let Some(t) = &self.curve {
            v += t.eval(d).2 - t.eval(0.0).2;
        }
        if let Some(s) = &self.stop {
            v += s.potential(d);
        }
        v
    }

    /// Conservative force and tangent at `d`.
    pub fn elastic(&self, d: f64) -> (f64, f64) {
        let (f, k) = self.law_elastic(d);
        (f + self.k * d, k + self.k)
    }

    /// The laws' part of [`ElementLaw::elastic`] (curve and stop; no linear `k`).
    fn law_elastic(&self, d: f64) -> (f64, f64) {
        let (mut f, mut k) = (0.0, 0.0);
        if let Some(t) = &self.curve {
            let (ft, kt, _) = t.eval(d);
            f += ft;
            k += kt;
        }
        if let Some(s) = &self.stop {
            let (fs, ks) = s.elastic(d);
            f += fs;
            k += ks;
        }
        (f, k)
    }

    /// Whether the element has a law beyond its linear `k` and `c`.
    pub fn is_nonlinear(&self) -> bool {
        self.curve.is_some()
            || self.damper.is_some()
            || self.stop.is_some()
            || self.friction.is_some()
    }

    /// Dissipative force at deflection `d` and rate `v` (no friction), as an instant.
    pub fn viscous(&self, d: f64, v: f64) -> f64 {
        let mut f = self.c * v;
        if let Some(t) = &self.damper {
            f += t.value(v);
        }
        if let Some(s) = &self.stop {
            f += s.damping(s.weight(d), self.elastic_stop(d), v);
        }
        f
    }

    fn elastic_stop(&self, d: f64) -> f64 {
        self.stop.map_or(0.0, |s| s.elastic(d).0)
    }

    /// The laws' part of the discrete force over a step from `d0` to `d1` in time `h`
    /// (curve, damper curve, stop; not friction, which the active set resolves), with its
    /// derivative in `Δ⁺`. The linear `k`, `c` part is `k (d0 + d1)/2 + c (d1 − d0)/h`,
    /// which the integrator keeps in its constant step matrix.
    pub fn law_step(&self, d0: f64, d1: f64, h: f64) -> StepForce {
        let dd = d1 - d0;
        let rate = dd / h;
        // The secant of the potential, term by term so no large preload cancels: a
        // curve's exact mean over the step, a stop's the difference of its (small,
        // contact-relative) potential.
        let mut conservative = 0.0;
        if let Some(t) = &self.curve {
            conservative += t.mean(d0, d1);
        }
        if let Some(s) = &self.stop {
            conservative += if dd.abs() < SECANT_MIN {
                s.elastic(0.5 * (d0 + d1)).0
            } else {
                (s.potential(d1) - s.potential(d0)) / dd
            };
        }
        let mut dissipative = 0.0;
        let mut slope = 0.5 * self.law_elastic(d1).1;
        if let Some(t) = &self.damper {
            let (f, k, _) = t.eval(rate);
            dissipative += f;
            slope += k / h;
        }
        if let Some(s) = &self.stop {
            let w = 0.5 * (s.weight(d0) + s.weight(d1));
            if w > 0.0 {
                let fc = 0.5 * (s.elastic(d0).0 + s.elastic(d1).0);
                let f = s.damping(w, fc, rate);
                dissipative += f;
                if f == s.c * w * rate {
                    slope += s.c * w / h;
                }
            }
        }
        StepForce {
            conservative,
            dissipative,
            slope,
        }
    }
}

impl Stop {
    /// Penetration beyond the upper (positive) or lower (negative) contact.
    fn penetration(&self, d: f64) -> f64 {
        if d > self.upper {
            d - self.upper
        } else if d < self.lower {
            d - self.lower
        } else {
            0.0
        }
    }

    pub fn in_contact(&self, d: f64) -> bool {
        self.penetration(d) != 0.0
    }

    /// `(|p|/p₀)ⁿ`: the Hunt–Crossley weight of the damping.
    fn weight(&self, d: f64) -> f64 {
        (self.penetration(d).abs() / STOP_REFERENCE).powf(self.exponent)
    }

    fn elastic(&self, d: f64) -> (f64, f64) {
        let p = self.penetration(d);
        if p == 0.0 {
            return (0.0, 0.0);
        }
        let r = p.abs() / STOP_REFERENCE;
        let f = self.k * STOP_REFERENCE * r.powf(self.exponent);
        let k = self.k * self.exponent * r.powf(self.exponent - 1.0);
        (f * p.signum(), k)
    }

    fn potential(&self, d: f64) -> f64 {
        let p = self.penetration(d).abs();
        let n = self.exponent;
        self.k * STOP_REFERENCE * STOP_REFERENCE * (p / STOP_REFERENCE).powf(n + 1.0) / (n + 1.0)
    }

    /// Contact damping `c w v`, limited so the stop's total force never pulls (its elastic
    /// part `fc` plus this keeps the sign of `fc`).
    fn damping(&self, w: f64, fc: f64, v: f64) -> f64 {
        let f = self.c * w * v;
        if fc > 0.0 {
            f.max(-fc)
        } else if fc < 0.0 {
            f.min(-fc)
        } else {
            0.0
        }
    }
}
