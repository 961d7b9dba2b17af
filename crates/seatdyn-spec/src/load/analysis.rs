//! The analysis-facing declarations of a spec: which coordinates a body has, masses carried
//! rigidly by another body, measurement sites, element limits and design variables.
//!
//! These say nothing about the mechanics of the elements; they tell the runtime where to
//! measure, what a designer may change and within which limits — so that no analysis has
//! to know a part or element by its name.

use super::{at, list, BodyWork, Ctx, Loader, PartWork, Result};
use crate::decl::{BoundDecl, Names, Ordered, S};
use crate::*;
use std::collections::HashMap;

/// Coordinate names in slot order (0 = x, 1 = z, 2 = θ).
pub(super) const SLOT_NAMES: [&str; 3] = ["x", "z", "theta"];

/// `x, z, theta` for a list of slots.
pub(super) fn slot_list(slots: &[usize]) -> String {
    slots
        .iter()
        .map(|&s| SLOT_NAMES[s])
        .collect::<Vec<_>>()
        .join(", ")
}

/// Everything this phase adds to the resolved model.
pub(super) struct Analysis {
    pub sites: Vec<ResolvedSite>,
    pub limits: Vec<ElementLimit>,
    pub design: Vec<DesignBound>,
    pub carried: Vec<ResolvedCarried>,
}

impl<'r> Loader<'r> {
    /// The coordinates a body has: declared with `dofs:` (a vertical literature model's
    /// masses have only `z`), else x and z, plus θ for a body with inertia.
    pub(super) fn dof_slots(&self, b: &BodyWork, rigid: bool) -> Result<Vec<usize>> {
        let Some((names, loc)) = &b.dofs else {
            return Ok(if rigid { vec![0, 1, 2] } else { vec![0, 1] });
        };
        let mut slots = Vec::new();
        for n in names {
            let Some(s) = SLOT_NAMES.iter().position(|x| *x == n.as_str()) else {
                return self.err(
                    n.span(),
                    format!("unknown DOF `{}` (use x, z or theta)", n.as_str()),
                );
            };
            if slots.contains(&s) {
                return self.err(n.span(), format!("DOF `{}` listed twice", n.as_str()));
            }
            slots.push(s);
        }
        if slots.is_empty() {
            return Err(at(
                loc,
                format!("body `{}` declares no DOFs (`dofs: []`)", b.name),
            ));
        }
        slots.sort_unstable();
        let has_theta = slots.contains(&2);
        if has_theta && !rigid {
            return Err(at(
                loc,
                format!(
                    "body `{}` has a `theta` DOF but no `inertia` (a point mass has no rotation)",
                    b.name
                ),
            ));
        }
        if rigid && !has_theta {
            return Err(at(
                loc,
                format!(
                    "body `{}` has an `inertia` but no `theta` DOF; drop the inertia or add theta",
                    b.name
                ),
            ));
        }
        Ok(slots)
    }
}

impl<'a, 'r> Ctx<'a, 'r> {
    /// Resolve every part's analysis declarations; the model file's `design:` replaces the
    /// parts' design variables.
    pub(super) fn analysis(
        &mut self,
        parts: &[PartWork],
        elements: &[ResolvedElement],
        model_design: Option<&S<Ordered<S<BoundDecl>>>>,
    ) -> Result<Analysis> {
        let mut out = Analysis {
            sites: Vec::new(),
            limits: Vec::new(),
            design: Vec::new(),
            carried: Vec::new(),
        };
        for part in parts {
            self.carried(part, &mut out.carried)?;
            self.sites(part, elements, &mut out.sites)?;
            self.limits(part, elements, &mut out.limits)?;
            if model_design.is_none() {
                self.design(&part.decl.design, &part.vars, &mut out.design)?;
            }
        }
        if let Some(d) = model_design {
            self.design(d, &HashMap::new(), &mut out.design)?;
        }
        Ok(out)
    }

    fn carried(&mut self, part: &PartWork, out: &mut Vec<ResolvedCarried>) -> Result<()> {
        for c in &part.decl.carried_masses {
            let loc = self.l.loc(c.name.span());
            let n = c.name.as_str();
            if self.body_ix.contains_key(n) || out.iter().any(|o| o.name == n) {
                return Err(at(&loc, format!("duplicate body name `{n}`")));
            }
            let mass =
                self.param_by_name(c.mass.as_str(), &self.l.loc(c.mass.span()), ParamRole::Mass)?;
            let t = self.target(&c.on)?;
            if t.rotates {
                return Err(at(
                    &self.l.loc(c.on.span()),
                    format!(
                        "carried mass `{n}`: `{}` rotates, and a mass carried off its centre \
                         would add rotary inertia; give the mass its own body and a stiff \
                         bushing instead",
                        c.on.as_str()
                    ),
                ));
            }
            out.push(ResolvedCarried {
                name: n.to_string(),
                part: part.name.clone(),
                part_role: part.role,
                mass,
                carrier: t.anchor,
                loc,
            });
        }
        Ok(())
    }

    fn sites(
        &self,
        part: &PartWork,
        elements: &[ResolvedElement],
        out: &mut Vec<ResolvedSite>,
    ) -> Result<()> {
        for (tag, d) in &part.decl.sites.0 {
            let loc = self.l.loc(tag.span());
            let Some(t) = SiteTag::from_name(tag.as_str()) else {
                return Err(at(
                    &loc,
                    format!(
                        "unknown site `{}` (use one of: {})",
                        tag.as_str(),
                        list(SiteTag::ALL.iter().map(|t| t.name()))
                    ),
                ));
            };
            if out.iter().any(|s| s.tag == t) {
                return Err(at(&loc, format!("site `{}` is declared twice", t.name())));
            }
            let (anchor, position, groups) = match (&d.point, &d.support_of) {
                (Some(p), None) => {
                    let (a, pos) = self.site_point(p)?;
                    (a, pos, Vec::new())
                }
                (None, Some(g)) => self.support_point(g, elements)?,
                _ => {
                    return Err(at(
                        &loc,
                        format!(
                            "site `{}` needs exactly one of `point` or `support_of`",
                            t.name()
                        ),
                    ))
                }
            };
            out.push(ResolvedSite {
                tag: t,
                anchor,
                position,
                groups,
                loc,
            });
        }
        Ok(())
    }

    /// `point: body.point`, `body` (its CG), an interface (its body's CG) or `ground`.
    fn site_point(&self, p: &S<String>) -> Result<(Anchor, [f64; 2])> {
        let t = self.target(p)?;
        let position = match t.anchor {
            Anchor::Ground | Anchor::Base(_) => [0.0, 0.0],
            Anchor::Body(bi) => t.position.unwrap_or(self.points[bi][0].1),
        };
        Ok((t.anchor, position))
    }

    /// `support_of: G` or `[G, H, …]`: the material point that the first group rests on (its
    /// `to` end); every group must rest on that same body.
    fn support_point(
        &self,
        g: &S<Names>,
        elements: &[ResolvedElement],
    ) -> Result<(Anchor, [f64; 2], Vec<String>)> {
        let names: Vec<(String, Loc)> = match &**g {
            Names::One(n) => vec![(n.clone(), self.l.loc(g.span()))],
            Names::Many(v) => v
                .iter()
                .map(|n| (n.as_str().to_string(), self.l.loc(n.span())))
                .collect(),
        };
        if names.is_empty() {
            return Err(at(&self.l.loc(g.span()), "`support_of` lists no element"));
        }
        let mut first: Option<(Anchor, [f64; 2])> = None;
        for (name, loc) in &names {
            let group: Vec<&ResolvedElement> =
                elements.iter().filter(|e| e.group == *name).collect();
            if group.is_empty() {
                return Err(at(
                    loc,
                    format!("`support_of`: no element `{name}` in the model"),
                ));
            }
            let end = group
                .iter()
                .find_map(|e| match e.geometry {
                    ElementGeometry::Translational { b, .. } => Some((b.anchor, b.position)),
                    ElementGeometry::Rotational { .. } => None,
                })
                .ok_or_else(|| {
                    at(
                        loc,
                        format!(
                            "`support_of: {name}` needs a translational element (it has no contact point)"
                        ),
                    )
                })?;
            match first {
                None => first = Some(end),
                Some((a, _)) if a != end.0 => {
                    return Err(at(
                        loc,
                        format!(
                            "`support_of`: `{name}` rests on another body than `{}`",
                            names[0].0
                        ),
                    ))
                }
                Some(_) => {}
            }
        }
        let (anchor, position) = first.expect("at least one group");
        Ok((
            anchor,
            position,
            names.into_iter().map(|(n, _)| n).collect(),
        ))
    }

    fn limits(
        &self,
        part: &PartWork,
        elements: &[ResolvedElement],
        out: &mut Vec<ElementLimit>,
    ) -> Result<()> {
        for (name, d) in &part.decl.limits.0 {
            let n = name.as_str();
            let loc = self.l.loc(name.span());
            if !elements.iter().any(|e| e.name == n) {
                return Err(at(
                    &loc,
                    format!(
                        "limit on unknown element `{n}` (elements of part `{}`: {})",
                        part.name,
                        list(
                            elements
                                .iter()
                                .filter(|e| e.part == part.name)
                                .map(|e| e.name.as_str())
                        )
                    ),
                ));
            }
            if out.iter().any(|l| l.element == n) {
                return Err(at(&loc, format!("element `{n}` has two limits")));
            }
            let mm = |s: &Option<S<String>>| -> Result<Option<f64>> {
                let Some(s) = s else { return Ok(None) };
                let v = self.l.number(s, &part.vars)?;
                if v <= 0.0 {
                    return self.l.err(
                        s.span(),
                        format!("limit on `{n}` must be a positive length in mm, got {v}"),
                    );
                }
                Ok(Some(v * 1e-3))
            };
            let static_m = mm(&d.static_mm)?;
            let travel_m = mm(&d.travel_mm)?;
            if static_m.is_none() && travel_m.is_none() {
                return Err(at(
                    &loc,
                    format!("limit on `{n}` needs `static_mm`, `travel_mm` or both"),
                ));
            }
            out.push(ElementLimit {
                element: n.to_string(),
                static_m,
                travel_m,
            });
        }
        Ok(())
    }

    fn design(
        &self,
        decl: &Ordered<S<BoundDecl>>,
        vars: &HashMap<String, f64>,
        out: &mut Vec<DesignBound>,
    ) -> Result<()> {
        for (name, d) in &decl.0 {
            let n = name.as_str();
            let loc = self.l.loc(name.span());
            let Some(&i) = self.param_ix.get(n) else {
                return Err(at(
                    &loc,
                    format!("design variable: unknown parameter `{n}`"),
                ));
            };
            let role = self.params[i].role;
            if !(role.is_stiffness() || role.is_damping()) {
                return Err(at(
                    &loc,
                    format!(
                        "design variable `{n}` is a {}; only stiffness and damping can be varied",
                        role.describe()
                    ),
                ));
            }
            if out.iter().any(|b| b.param == n) {
                return Err(at(&loc, format!("design variable `{n}` is declared twice")));
            }
            let lower = self.l.number(&d.min, vars)?;
            let upper = self.l.number(&d.max, vars)?;
            if lower <= 0.0 || upper <= lower {
                return Err(at(
                    &loc,
                    format!(
                        "design variable `{n}`: bounds must satisfy 0 < min < max (SI, {}), got {lower} and {upper}",
                        role.si_unit()
                    ),
                ));
            }
            out.push(DesignBound {
                param: n.to_string(),
                lower,
                upper,
            });
        }
        Ok(())
    }
}
