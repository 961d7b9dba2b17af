//! The resolution context shared by the phases after bodies and interfaces are placed:
//! it turns names in element, site and limit declarations into parameters (marking them
//! used), bodies, points and interface frames.

use super::{at, list, BodyWork, Interface, Loader, Result};
use crate::decl::S;
use crate::error::Loc;
use crate::*;
use std::collections::HashMap;

/// Resolution context for elements.
pub(super) struct Ctx<'a, 'r> {
    pub l: &'a Loader<'r>,
    pub params: &'a [ResolvedParam],
    pub param_ix: &'a HashMap<String, usize>,
    pub used: Vec<bool>,
    pub bodies: &'a [BodyWork],
    pub body_ix: &'a HashMap<String, usize>,
    pub points: &'a [Vec<(String, [f64; 2])>],
    pub interfaces: &'a HashMap<String, Interface>,
    /// Named bases (moving ground points) of the declared inputs.
    pub bases: &'a HashMap<String, usize>,
    /// The length unit (factor to m) and variables of the part being resolved, for the
    /// lengths and numbers of its elements' force laws.
    pub scope: (f64, HashMap<String, f64>),
}

/// A resolved element end reference.
pub(super) struct Target {
    pub anchor: Anchor,
    /// Explicit point position if the reference named one.
    pub position: Option<[f64; 2]>,
    /// Frame angle if the reference is an interface.
    pub frame: Option<f64>,
    /// Whether the body has a rotation DOF.
    pub rotates: bool,
}

impl<'a, 'r> Ctx<'a, 'r> {
    pub(super) fn param_by_name(&mut self, n: &str, loc: &Loc, role: ParamRole) -> Result<usize> {
        let Some(&i) = self.param_ix.get(n) else {
            return Err(at(loc, format!("unknown parameter `{n}`")));
        };
        let p = &self.params[i];
        if p.role != role {
            return Err(at(
                loc,
                format!(
                    "parameter `{n}` is a {} ({}) but is used as a {}",
                    p.role.describe(),
                    p.role.si_unit(),
                    role.describe()
                ),
            ));
        }
        self.used[i] = true;
        Ok(i)
    }

    pub(super) fn param(
        &mut self,
        s: &Option<S<String>>,
        role: ParamRole,
    ) -> Result<Option<usize>> {
        match s {
            None => Ok(None),
            Some(s) => {
                let loc = self.l.loc(s.span());
                Ok(Some(self.param_by_name(s.as_str(), &loc, role)?))
            }
        }
    }

    pub(super) fn weighting(
        &self,
        s: &Option<S<String>>,
        default: WeightingClass,
    ) -> Result<WeightingClass> {
        match s {
            None => Ok(default),
            Some(s) => WeightingClass::from_name(s.as_str()).ok_or_else(|| {
                at(
                    &self.l.loc(s.span()),
                    format!(
                        "unknown weighting `{}` (use Wk, Wd, Wc, We, Wj, Wf or none)",
                        s.as_str()
                    ),
                )
            }),
        }
    }

    /// Resolve `ground`, a base, an interface, `body` or `body.point`.
    pub(super) fn target(&self, s: &S<String>) -> Result<Target> {
        let r = s.as_str();
        let loc = self.l.loc(s.span());
        if r == "ground" {
            return Ok(Target {
                anchor: Anchor::Ground,
                position: None,
                frame: None,
                rotates: false,
            });
        }
        if let Some(&b) = self.bases.get(r) {
            return Ok(Target {
                anchor: Anchor::Base(b),
                position: None,
                frame: None,
                rotates: false,
            });
        }
        if let Some(itf) = self.interfaces.get(r) {
            let anchor = if itf.target == "ground" {
                Anchor::Ground
            } else if let Some(&b) = self.bases.get(&itf.target) {
                Anchor::Base(b)
            } else {
                Anchor::Body(self.body_ix[&itf.target])
            };
            let rotates = match anchor {
                Anchor::Body(i) => self.bodies[i].inertia.is_some(),
                Anchor::Ground | Anchor::Base(_) => false,
            };
            return Ok(Target {
                anchor,
                position: None,
                frame: Some(itf.angle),
                rotates,
            });
        }
        let (bn, pn) = match r.split_once('.') {
            Some((b, p)) => (b, Some(p)),
            None => (r, None),
        };
        let Some(&bi) = self.body_ix.get(bn) else {
            let hint = if pn.is_none() {
                format!("unknown body or interface `{bn}`")
            } else {
                format!("unknown body `{bn}` in `{r}`")
            };
            return Err(at(&loc, hint));
        };
        let position = match pn {
            None => None,
            Some(pn) => match self.points[bi].iter().find(|(n, _)| n == pn) {
                Some((_, p)) => Some(*p),
                None => {
                    return Err(at(
                        &loc,
                        format!(
                            "body `{bn}` has no point `{pn}` (its points: {})",
                            list(self.points[bi].iter().map(|(n, _)| n.as_str()))
                        ),
                    ))
                }
            },
        };
        Ok(Target {
            anchor: Anchor::Body(bi),
            position,
            frame: None,
            rotates: self.bodies[bi].inertia.is_some(),
        })
    }

    /// The first end of an element: must be a body point (`body` alone means its CG).
    pub(super) fn point_end(&self, s: &S<String>) -> Result<(usize, [f64; 2])> {
        let t = self.target(s)?;
        match t.anchor {
            Anchor::Body(bi) if t.frame.is_none() => {
                Ok((bi, t.position.unwrap_or(self.points[bi][0].1)))
            }
            _ => Err(at(
                &self.l.loc(s.span()),
                format!("`{}` must be a body point (`body.point`)", s.as_str()),
            )),
        }
    }

    pub(super) fn frame_angle(&self, s: &Option<S<String>>, default: f64) -> Result<f64> {
        let Some(s) = s else { return Ok(default) };
        let n = s.as_str();
        if n == "world" {
            return Ok(0.0);
        }
        if let Some(itf) = self.interfaces.get(n) {
            return Ok(itf.angle);
        }
        if let Some(&bi) = self.body_ix.get(n) {
            return Ok(self.bodies[bi].angle);
        }
        Err(at(
            &self.l.loc(s.span()),
            format!("unknown frame `{n}` (use world, a body or an interface)"),
        ))
    }
}
