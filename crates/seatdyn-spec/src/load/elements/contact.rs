//! A contact joins a body point to another body (or an interface) along one or more
//! named axes of a frame (the interface's by default), each with its own law.
use super::{ends, Law, LineOfAction, Named};
use crate::decl::*;
use crate::error::Loc;
use crate::load::{at, Ctx, Result};
use crate::*;
use std::collections::HashMap;

impl<'a, 'r> Ctx<'a, 'r> {
    pub(super) fn contact(
        &mut self,
        d: &ContactDecl,
        part: &str,
        vars: &HashMap<String, f64>,
        loc: Loc,
        out: &mut Vec<ResolvedElement>,
    ) -> Result<()> {
        let g = d.name.as_str();
        let (ab, p) = self.point_end(&d.point)?;
        let t = self.target(&d.to)?;
        if t.anchor == Anchor::Body(ab) {
            return Err(at(
                &self.l.loc(d.to.span()),
                "a contact must join two different bodies",
            ));
        }
        let frame = self.frame_angle(&d.frame, t.frame.unwrap_or(0.0))?;
        let (a, b) = ends(ab, p, t.anchor, t.position.unwrap_or(p));
        if d.axes.is_empty() {
            return Err(at(&loc, format!("contact `{g}` has no axes")));
        }
        for ax in &d.axes {
            let local = match (&ax.axis, &ax.angle_deg) {
                (Some(a), None) => match a.as_str() {
                    "x" => 0.0,
                    "z" => std::f64::consts::FRAC_PI_2,
                    other => {
                        return Err(at(
                            &self.l.loc(a.span()),
                            format!(
                                "unknown axis `{other}` (use x or z of the frame, or angle_deg)"
                            ),
                        ))
                    }
                },
                (None, Some(an)) => self.l.angle(an, vars)?,
                _ => {
                    return Err(at(
                        &self.l.loc(ax.span()),
                        "give exactly one of `axis` or `angle_deg`",
                    ))
                }
            };
            if ax.k.is_none() && ax.c.is_none() && !ax.laws().any() {
                return Err(at(
                    &self.l.loc(ax.span()),
                    format!(
                        "axis `{}` of contact `{g}` has neither `k` nor `c`",
                        ax.name.as_str()
                    ),
                ));
            }
            let normal = match &ax.normal {
                None => false,
                Some(v) => match v.as_str().trim() {
                    "true" => true,
                    "false" => false,
                    other => {
                        return Err(at(
                            &self.l.loc(v.span()),
                            format!("normal: `{other}` is not `true` or `false`"),
                        ))
                    }
                },
            };
            let th = frame + local;
            let axis = [th.cos(), th.sin()];
            self.push_translational(
                out,
                Named {
                    name: format!("{g}.{}", ax.name.as_str()),
                    group: g,
                    part,
                },
                LineOfAction {
                    a,
                    b,
                    axis,
                    line: Line::WithTo,
                    normal,
                },
                Law {
                    k: &ax.k,
                    c: &ax.c,
                    weighting: &ax.weighting,
                    laws: ax.laws(),
                },
                &self.l.loc(ax.span()),
            )?;
        }
        Ok(())
    }
}
