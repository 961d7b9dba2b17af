//! The nonlinear force laws of an element axis (`stop`, `friction`, `curve`,
//! `damper_curve`; docs/spec.md §2.6.1), resolved into the element's own coordinates.
//!
//! A spec states them the way a seat engineer measures them: compression and rebound
//! gaps, force–deflection tables positive in compression. The element's deflection `Δ` is
//! positive where its linear spring's `k Δ` is; `closing` (±1) is the sign of `Δ` when the
//! element's ends approach, so a table point `(d, f)` in compression is `(closing·d,
//! closing·f)` in the element's coordinates.

use super::End;
use crate::decl::*;
use crate::load::{at, Ctx, Result};
use crate::*;
use seatdyn_core::{Table, Term};

/// The sign of the deflection when the ends of a translational element approach: `+1` for
/// a line between its end points (`Δ = L₀ − |p_b − p_a|`) or an axis pointing from the first
/// end towards the second, `−1` for an axis pointing from the second end to the first, or
/// ends that coincide (a contact, whose axis points from the surface to the point on it).
pub(super) fn closing_sign(a: &End, b: &End, axis: [f64; 2], line: Line) -> f64 {
    if line == Line::EndToEnd {
        return 1.0;
    }
    let d = axis[0] * (b.position[0] - a.position[0]) + axis[1] * (b.position[1] - a.position[1]);
    if d > 1e-9 {
        1.0
    } else {
        -1.0
    }
}

impl<'a, 'r> Ctx<'a, 'r> {
    /// Resolve the laws of one element axis. `k`, `c`: its linear parameters (a curve
    /// replaces `k`, a damper curve `c`); `rotational`: lengths in degrees, forces in N m.
    pub(super) fn laws(
        &mut self,
        refs: LawSet,
        k: &Option<S<String>>,
        c: &Option<S<String>>,
        closing: f64,
        rotational: bool,
    ) -> Result<Vec<Term>> {
        let mut out = Vec::new();
        let length = if rotational {
            1f64.to_radians()
        } else {
            self.scope.0
        };
        if let Some(s) = refs.stop {
            out.push(self.stop(s, closing, length, rotational)?);
        }
        if let Some(f) = refs.friction {
            out.push(self.friction(f, rotational)?);
        }
        if let Some(cv) = refs.curve {
            if k.is_some() {
                return Err(at(
                    &self.l.loc(cv.span()),
                    "`curve` replaces `k`: give one of them",
                ));
            }
            let x = self.list(&cv.deflection, length)?;
            let f = self.list(&cv.force, 1.0)?;
            out.push(Term::Curve {
                deflection: oriented(&x, closing),
                force: oriented(&f, closing),
            });
            self.check_table(&cv.deflection, &cv.force, "deflection")?;
        }
        if let Some(dc) = refs.damper_curve {
            if c.is_some() {
                return Err(at(
                    &self.l.loc(dc.span()),
                    "`damper_curve` replaces `c`: give one of them",
                ));
            }
            let v = self.list(&dc.velocity, 1.0)?;
            let f = self.list(&dc.force, 1.0)?;
            self.check_table(&dc.velocity, &dc.force, "velocity")?;
            let at_rest = v.iter().zip(&f).any(|(v, f)| *v == 0.0 && *f == 0.0);
            if !at_rest {
                return Err(at(
                    &self.l.loc(dc.velocity.span()),
                    "a damper curve needs the point velocity 0, force 0 (a force at rest is \
                     `friction:`)",
                ));
            }
            out.push(Term::DamperCurve {
                velocity: oriented(&v, closing),
                force: oriented(&f, closing),
            });
        }
        Ok(out)
    }

    fn stop(
        &mut self,
        s: &S<StopDecl>,
        closing: f64,
        length: f64,
        rotational: bool,
    ) -> Result<Term> {
        let vars = self.scope.1.clone();
        let gap = |cx: &Self, g: &Option<S<String>>| -> Result<f64> {
            let Some(g) = g else {
                return Ok(f64::INFINITY);
            };
            let v = cx.l.number(g, &vars)?;
            if !(v >= 0.0 && v.is_finite()) {
                return Err(at(
                    &cx.l.loc(g.span()),
                    format!(
                        "a stop's free travel must be a length of at least 0, got `{}`",
                        g.as_str()
                    ),
                ));
            }
            Ok(v * length)
        };
        let compression = gap(self, &s.compression)?;
        let rebound = gap(self, &s.rebound)?;
        if compression.is_infinite() && rebound.is_infinite() {
            return Err(at(
                &self.l.loc(s.span()),
                "a stop needs `compression`, `rebound` or both (its free travel each way)",
            ));
        }
        let exponent = match &s.exponent {
            None => 1.0,
            Some(e) => {
                let v = self.l.number(e, &vars)?;
                if !(1.0..=10.0).contains(&v) {
                    return Err(at(
                        &self.l.loc(e.span()),
                        format!(
                            "a stop's exponent must be between 1 and 10, got `{}`",
                            e.as_str()
                        ),
                    ));
                }
                v
            }
        };
        let (kr, cr) = if rotational {
            (ParamRole::RotationalStiffness, ParamRole::RotationalDamping)
        } else {
            (
                ParamRole::TranslationalStiffness,
                ParamRole::TranslationalDamping,
            )
        };
        let k = self.param(&Some(s.k.clone()), kr)?.unwrap_or_default();
        let c = self.param(&s.c, cr)?;
        let (upper, lower) = if closing > 0.0 {
            (compression, -rebound)
        } else {
            (rebound, -compression)
        };
        Ok(Term::Stop {
            lower,
            upper,
            k,
            exponent,
            c,
        })
    }

    fn friction(&mut self, f: &S<FrictionDecl>, rotational: bool) -> Result<Term> {
        let role = if rotational {
            ParamRole::Moment
        } else {
            ParamRole::Force
        };
        let force = self
            .param(&Some(f.force.clone()), role)?
            .unwrap_or_default();
        let static_force = self.param(&f.static_force, role)?;
        if let Some(s) = static_force {
            if self.params[s].value < self.params[force].value {
                return Err(at(
                    &self
                        .l
                        .loc(f.static_force.as_ref().map_or(f.span(), |s| s.span())),
                    format!(
                        "the static (breakaway) friction `{}` is below the sliding force `{}`",
                        self.params[s].name, self.params[force].name
                    ),
                ));
            }
        }
        let vars = self.scope.1.clone();
        let stribeck_velocity = match &f.stribeck_velocity {
            None => 0.01,
            Some(v) => {
                let x = self.l.number(v, &vars)?;
                if !(x > 0.0 && x.is_finite()) {
                    return Err(at(
                        &self.l.loc(v.span()),
                        format!(
                            "the Stribeck velocity must be positive (m/s), got `{}`",
                            v.as_str()
                        ),
                    ));
                }
                x
            }
        };
        Ok(Term::Friction {
            force,
            static_force,
            stribeck_velocity,
        })
    }

    /// The numbers of a table column, times `factor`.
    fn list(&self, v: &S<Vec<S<String>>>, factor: f64) -> Result<Vec<f64>> {
        let vars = self.scope.1.clone();
        v.iter()
            .map(|s| {
                let x = self.l.number(s, &vars)?;
                if !x.is_finite() {
                    return Err(at(
                        &self.l.loc(s.span()),
                        format!("`{}` is not a finite number", s.as_str()),
                    ));
                }
                Ok(x * factor)
            })
            .collect()
    }

    /// A table's columns: the same length, at least two points, `x` strictly increasing
    /// and the force non-decreasing (errors at the offending value).
    fn check_table(&self, x: &S<Vec<S<String>>>, f: &S<Vec<S<String>>>, what: &str) -> Result<()> {
        let xs = self.list(x, 1.0)?;
        let fs = self.list(f, 1.0)?;
        if xs.len() < 2 {
            return Err(at(
                &self.l.loc(x.span()),
                format!("a curve needs at least two points, got {}", xs.len()),
            ));
        }
        if xs.len() != fs.len() {
            return Err(at(
                &self.l.loc(f.span()),
                format!(
                    "`force` has {} values but `{what}` has {}",
                    fs.len(),
                    xs.len()
                ),
            ));
        }
        if let Some(i) = (1..xs.len()).find(|&i| xs[i] <= xs[i - 1]) {
            return Err(at(
                &self.l.loc(x[i].span()),
                format!(
                    "`{what}` must increase strictly: `{}` follows `{}`",
                    x[i].as_str(),
                    x[i - 1].as_str()
                ),
            ));
        }
        if let Some(i) = (1..fs.len()).find(|&i| fs[i] < fs[i - 1]) {
            return Err(at(
                &self.l.loc(f[i].span()),
                format!(
                    "`force` must not decrease with `{what}` (a monotone law): `{}` follows `{}`",
                    f[i].as_str(),
                    f[i - 1].as_str()
                ),
            ));
        }
        debug_assert!(Table::new(&xs, &fs).is_some());
        Ok(())
    }
}

/// A column in compression coordinates turned into the element's (reversed when the
/// element closes as its deflection falls, so it still increases).
fn oriented(v: &[f64], closing: f64) -> Vec<f64> {
    let mut out: Vec<f64> = v.iter().map(|x| x * closing).collect();
    if closing < 0.0 {
        out.reverse();
    }
    out
}
