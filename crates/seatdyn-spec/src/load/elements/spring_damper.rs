//! A spring-damper acts along the line between its two points.
use super::{ends, unit, Law, LineOfAction, Named};
use crate::decl::*;
use crate::error::Loc;
use crate::load::{at, Ctx, Result};
use crate::*;

impl<'a, 'r> Ctx<'a, 'r> {
    pub(super) fn spring_damper(
        &mut self,
        d: &SpringDamperDecl,
        part: &str,
        loc: Loc,
        out: &mut Vec<ResolvedElement>,
    ) -> Result<()> {
        let g = d.name.as_str();
        let (ab, p) = self.point_end(&d.from)?;
        let t = self.target(&d.to)?;
        let Some(q) = t.position else {
            return Err(at(
                &self.l.loc(d.to.span()),
                "a spring_damper needs `to: body.point` (its axis is the line between the points)",
            ));
        };
        if t.anchor == Anchor::Body(ab) {
            return Err(at(
                &self.l.loc(d.to.span()),
                "a spring_damper must join two different bodies",
            ));
        }
        let axis = unit(p, q).ok_or_else(|| at(&loc, format!("spring_damper `{g}`: the two points coincide, so it has no axis; use a contact or inclined_spring")))?;
        let (a, b) = ends(ab, p, t.anchor, q);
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
                line: Line::EndToEnd,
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
