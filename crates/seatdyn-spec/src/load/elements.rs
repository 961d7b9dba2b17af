//! Elements: each kind of element declaration is resolved, in its own file under
//! `elements/`, into translational elements — a [`LineOfAction`] (two ends and an axis)
//! with a [`Law`] (stiffness, damping, weighting) — or rotational ones between two
//! bodies. A new kind is a new file there and one arm in [`Ctx::element`].

use super::{at, Ctx, PartWork, Result};
use crate::decl::*;
use crate::error::Loc;
use crate::*;
use std::collections::HashMap;

mod bushing;
mod contact;
mod inclined;
mod laws;
mod rotational;
mod spring_damper;

/// Which element: its name, its group (the declaration it comes from) and its part.
struct Named<'n> {
    name: String,
    group: &'n str,
    part: &'n str,
}

/// Where a translational element acts: between end `a` and end `b`, along the unit `axis`.
struct LineOfAction {
    a: End,
    b: End,
    axis: [f64; 2],
    /// How the line behaves under finite rotation (docs/spec.md §2.6).
    line: Line,
    /// A contact's surface normal.
    normal: bool,
}

/// What a translational element does along its line: stiffness and damping parameters
/// (either may be absent) and the weighting class of its power (default from the axis).
struct Law<'d> {
    k: &'d Option<S<String>>,
    c: &'d Option<S<String>>,
    weighting: &'d Option<S<String>>,
    /// The nonlinear laws (`stop`, `friction`, `curve`, `damper_curve`).
    laws: LawSet<'d>,
}

impl<'a, 'r> Ctx<'a, 'r> {
    /// Every part's elements, in declaration order, tagged with the part's role.
    pub(super) fn elements(&mut self, parts: &[PartWork]) -> Result<Vec<ResolvedElement>> {
        let mut elements: Vec<ResolvedElement> = Vec::new();
        for part in parts {
            self.scope = (part.length, part.vars.clone());
            for e in &part.decl.elements {
                let loc = self.l.loc(e.span());
                let before = elements.len();
                self.element(e, &part.name, &part.vars, loc.clone(), &mut elements)?;
                if elements.len() == before {
                    return Err(at(
                        &loc,
                        "element has neither stiffness nor damping nor a force law",
                    ));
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

    /// Push a translational element acting along `line` with `law`; nothing if the law has
    /// neither stiffness nor damping. The parameters resolve before the weighting, so the
    /// first error in a declaration is the one reported.
    fn push_translational(
        &mut self,
        out: &mut Vec<ResolvedElement>,
        id: Named,
        line: LineOfAction,
        law: Law,
        loc: &Loc,
    ) -> Result<()> {
        let LineOfAction {
            a,
            b,
            axis,
            line,
            normal,
        } = line;
        let stiffness = self.param(law.k, ParamRole::TranslationalStiffness)?;
        let damping = self.param(law.c, ParamRole::TranslationalDamping)?;
        if stiffness.is_none() && damping.is_none() && !law.laws.any() {
            return Ok(());
        }
        let closing = laws::closing_sign(&a, &b, axis, line);
        let laws = self.laws(law.laws, law.k, law.c, closing, false)?;
        let weighting = self.weighting(law.weighting, Self::default_weighting(axis))?;
        out.push(ResolvedElement {
            name: id.name,
            group: id.group.to_string(),
            part: id.part.to_string(),
            part_role: PartRole::Unassigned,
            geometry: ElementGeometry::Translational { a, b, axis },
            line,
            normal,
            weighting,
            law: seatdyn_core::Law {
                k: stiffness,
                c: damping,
                terms: laws,
            },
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
