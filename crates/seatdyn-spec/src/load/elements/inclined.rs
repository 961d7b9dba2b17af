//! An inclined spring acts along an axis given by an angle in a frame or by two points
//! it passes `through`.
use super::{ends, unit, Law, LineOfAction, Named};
use crate::decl::*;
use crate::error::Loc;
use crate::load::{at, Ctx, Result};
use crate::*;
use std::collections::HashMap;

impl<'a, 'r> Ctx<'a, 'r> {
    pub(super) fn inclined_spring(
        &mut self,
        d: &InclinedDecl,
        part: &str,
        vars: &HashMap<String, f64>,
        loc: Loc,
        out: &mut Vec<ResolvedElement>,
    ) -> Result<()> {
        let g = d.name.as_str();
        let (ab, p) = self.point_end(&d.from)?;
        let t = self.target(&d.to)?;
        if t.anchor == Anchor::Body(ab) {
            return Err(at(
                &self.l.loc(d.to.span()),
                "an inclined spring must join two different bodies",
            ));
        }
        let axis = match (&d.angle_deg, &d.through) {
            (Some(an), None) => {
                let th =
                    self.frame_angle(&d.frame, t.frame.unwrap_or(0.0))? + self.l.angle(an, vars)?;
                [th.cos(), th.sin()]
            }
            (None, Some(th)) => {
                if th.len() != 2 {
                    return Err(at(&self.l.loc(th.span()), "`through` needs two points"));
                }
                let (_, p1) = self.point_end(&th[0])?;
                let (_, p2) = self.point_end(&th[1])?;
                unit(p1, p2).ok_or_else(|| {
                    at(&self.l.loc(th.span()), "the two `through` points coincide")
                })?
            }
            _ => {
                return Err(at(
                    &loc,
                    format!("inclined spring `{g}`: give exactly one of `angle_deg` or `through`"),
                ))
            }
        };
        let (a, b) = ends(ab, p, t.anchor, t.position.unwrap_or(p));
        self.push_translational(
            out,
            Named {
                name: g.to_string(),
                group: g,
                part,
            },
            LineOfAction {
                a,
                b,
                axis,
                line: Line::World,
                normal: false,
            },
            Law {
                k: &d.k,
                c: &d.c,
                weighting: &d.weighting,
                laws: d.laws(),
            },
            &loc,
        )?;
        Ok(())
    }
}
