//! A rotational spring-damper joins the rotation of a body with inertia to another
//! body's (or the ground's).
use crate::decl::*;
use crate::error::Loc;
use crate::load::{at, Ctx, Result};
use crate::*;

impl<'a, 'r> Ctx<'a, 'r> {
    pub(super) fn rotational(
        &mut self,
        d: &RotationalDecl,
        part: &str,
        loc: Loc,
        out: &mut Vec<ResolvedElement>,
    ) -> Result<()> {
        let g = d.name.as_str();
        let ta = self.target(&d.from)?;
        let tb = self.target(&d.to)?;
        for (t, s) in [(&ta, &d.from), (&tb, &d.to)] {
            if t.position.is_some() {
                return Err(at(
                    &self.l.loc(s.span()),
                    format!(
                        "`{}`: a rotational spring-damper joins bodies, not points",
                        s.as_str()
                    ),
                ));
            }
        }
        let Anchor::Body(ab) = ta.anchor else {
            return Err(at(&self.l.loc(d.from.span()), "`from` must be a body"));
        };
        if ta.anchor == tb.anchor {
            return Err(at(
                &self.l.loc(d.to.span()),
                "a rotational spring-damper must join two different bodies",
            ));
        }
        if !ta.rotates {
            return Err(at(&loc, format!("rotational spring-damper `{g}` needs `from` to have inertia (a point mass has no rotation)")));
        }
        let stiffness = self.param(&d.k, ParamRole::RotationalStiffness)?;
        let damping = self.param(&d.c, ParamRole::RotationalDamping)?;
        if stiffness.is_none() && damping.is_none() && !d.laws().any() {
            return Ok(());
        }
        // A rotational element closes as its deflection falls (docs/spec.md §2.6.1).
        let laws = self.laws(d.laws(), &d.k, &d.c, -1.0, true)?;
        let weighting = self.weighting(&d.weighting, WeightingClass::We)?;
        out.push(ResolvedElement {
            name: g.to_string(),
            group: g.to_string(),
            part: part.to_string(),
            part_role: PartRole::Unassigned,
            geometry: ElementGeometry::Rotational {
                a: Anchor::Body(ab),
                b: tb.anchor,
            },
            line: Line::World,
            normal: false,
            weighting,
            law: seatdyn_core::Law {
                k: stiffness,
                c: damping,
                terms: laws,
            },
            loc,
        });
        Ok(())
    }
}
