//! Elements: each kind of element declaration resolved, in its own file under
//! `elements/`, into translational elements along an axis (a line of action between two
//! ends) or rotational ones between two bodies, each with its stiffness, damping and
//! weighting. A new kind is a new file there and one arm in [`Ctx::element`].

use super::{at, Ctx, PartWork, Result};
use crate::decl::*;
use crate::error::Loc;
use crate::*;
use std::collections::HashMap;

mod bushing;
mod contact;
mod inclined;
mod rotational;
mod spring_damper;

impl<'a, 'r> Ctx<'a, 'r> {
    /// Every part's elements, in declaration order, tagged with the part's role.
    pub(super) fn elements(&mut self, parts: &[PartWork]) -> Result<Vec<ResolvedElement>> {
        let mut elements: Vec<ResolvedElement> = Vec::new();
        for part in parts {
            for e in &part.decl.elements {
                let loc = self.l.loc(e.span());
                let before = elements.len();
                self.element(e, &part.name, &part.vars, loc.clone(), &mut elements)?;
                if elements.len() == before {
                    return Err(at(&loc, "element has neither stiffness nor damping"));
                }
                for el in &mut elements[before..] {
                    el.part_role = part.role;
                }
            }
        }
        Ok(elements)
    }

    fn default_weighting(axis: [f64; 2]) -> WeightingClass {
        if axis[0].abs() >= axis[1].abs() {
            WeightingClass::Wd
        } else {
            WeightingClass::Wk
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn push_translational(
        &mut self,
        out: &mut Vec<ResolvedElement>,
        name: String,
        group: &str,
        part: &str,
        a: End,
        b: End,
        axis: [f64; 2],
        k: &Option<S<String>>,
        c: &Option<S<String>>,
        w: &Option<S<String>>,
        loc: &Loc,
    ) -> Result<()> {
        let stiffness = self.param(k, ParamRole::TranslationalStiffness)?;
        let damping = self.param(c, ParamRole::TranslationalDamping)?;
        if stiffness.is_none() && damping.is_none() {
            return Ok(());
        }
        let weighting = self.weighting(w, Self::default_weighting(axis))?;
        out.push(ResolvedElement {
            name,
            group: group.to_string(),
            part: part.to_string(),
            part_role: PartRole::Unassigned,
            geometry: ElementGeometry::Translational { a, b, axis },
            stiffness,
            damping,
            weighting,
            loc: loc.clone(),
        });
        Ok(())
    }

    /// Resolve one element declaration into `out` (nothing if it has neither law).
    fn element(
        &mut self,
        e: &S<ElementDecl>,
        part: &str,
        vars: &HashMap<String, f64>,
        loc: Loc,
        out: &mut Vec<ResolvedElement>,
    ) -> Result<()> {
        match &**e {
            ElementDecl::Bushing(d) => self.bushing(d, part, loc, out),
            ElementDecl::Contact(d) => self.contact(d, part, vars, loc, out),
            ElementDecl::InclinedSpring(d) => self.inclined_spring(d, part, vars, loc, out),
            ElementDecl::SpringDamper(d) => self.spring_damper(d, part, loc, out),
            ElementDecl::RotationalSpringDamper(d) => self.rotational(d, part, loc, out),
        }
    }
}

/// The two ends of a translational element: body `ab`'s point `p` and `b`'s point `q`.
fn ends(ab: usize, p: [f64; 2], b: Anchor, q: [f64; 2]) -> (End, End) {
    (
        End {
            anchor: Anchor::Body(ab),
            position: p,
        },
        End {
            anchor: b,
            position: q,
        },
    )
}

fn unit(p: [f64; 2], q: [f64; 2]) -> Option<[f64; 2]> {
    let d = [q[0] - p[0], q[1] - p[1]];
    let n = (d[0] * d[0] + d[1] * d[1]).sqrt();
    (n > 1e-9).then(|| [d[0] / n, d[1] / n])
}
