//! Bodies: their base geometry (the CG and named points), the postures that move them,
//! the final place of every point (following `at` references), and the resolved bodies
//! with their mass, inertia and coordinates.

use super::{at, is_ident, list, rot, BodyWork, Ctx, Loader, PartWork, PointVal, Result};
use crate::decl::*;
use crate::error::Loc;
use crate::*;
use std::collections::HashMap;

use super::analysis::{slot_list, SLOT_NAMES};

/// The bodies being placed and their index by name.
pub(super) type Bodies = (Vec<BodyWork>, HashMap<String, usize>);

/// Every body's points in their final place, `cg` first.
pub(super) type Points = Vec<Vec<(String, [f64; 2])>>;

impl<'r> Loader<'r> {
    /// Every part's bodies with their points as declared (before any posture).
    pub(super) fn bodies(&self, parts: &[PartWork]) -> Result<Bodies> {
        let mut bodies: Vec<BodyWork> = Vec::new();
        let mut body_ix: HashMap<String, usize> = HashMap::new();
        for (pi, part) in parts.iter().enumerate() {
            for b in &part.decl.bodies {
                let n = b.name.as_str();
                if n == "ground" || n == "world" || n == "floor" {
                    return self.err(
                        b.name.span(),
                        format!("`{n}` is reserved and cannot name a body"),
                    );
                }
                if !is_ident(n) {
                    return self.err(
                        b.name.span(),
                        format!("body name `{n}` must be letters, digits and `_`"),
                    );
                }
                if body_ix.contains_key(n) {
                    return self.err(b.name.span(), format!("duplicate body name `{n}`"));
                }
                let cg = self.coords(&b.cg, part)?;
                let mut points = vec![("cg".to_string(), PointVal::At(cg))];
                for (pn, pd) in &b.points.0 {
                    if points.iter().any(|(x, _)| x == pn.as_str()) {
                        return self.err(
                            pn.span(),
                            format!("duplicate point `{}` on body `{n}`", pn.as_str()),
                        );
                    }
                    let v = match &**pd {
                        PointDecl::Coords(c) => {
                            PointVal::At(self.coord_list(c, pd.span(), part)?)
                        }
                        PointDecl::At(r) => {
                            PointVal::Ref(r.as_str().to_string(), self.loc(r.span()))
                        }
                    };
                    points.push((pn.as_str().to_string(), v));
                }
                let base = points
                    .iter()
                    .map(|(_, v)| match v {
                        PointVal::At(p) => Some(*p),
                        PointVal::Ref(..) => None,
                    })
                    .collect();
                let dof_names = b.dof_names.as_ref().map(|d| {
                    (
                        d.iter().map(|s| s.as_str().to_string()).collect(),
                        self.loc(d.span()),
                    )
                });
                body_ix.insert(n.to_string(), bodies.len());
                bodies.push(BodyWork {
                    name: n.to_string(),
                    part: pi,
                    description: b.description.clone().unwrap_or_default(),
                    mass: (b.mass.as_str().to_string(), self.loc(b.mass.span())),
                    inertia: b
                        .inertia
                        .as_ref()
                        .map(|i| (i.as_str().to_string(), self.loc(i.span()))),
                    points,
                    base,
                    angle: 0.0,
                    shift: [0.0, 0.0],
                    dof_names,
                    dofs: b
                        .dofs
                        .as_ref()
                        .map(|d| (d.iter().cloned().collect(), self.loc(d.span()))),
                    loc: self.loc(b.span()),
                });
            }
        }

        Ok((bodies, body_ix))
    }

    /// Apply the posture each part is loaded in, step by step.
    pub(super) fn apply_postures(
        &self,
        parts: &[PartWork],
        postures: &[Option<S<String>>],
        (bodies, body_ix): &mut Bodies,
    ) -> Result<()> {
        for (pi, sel) in postures.iter().enumerate() {
            let Some(sel) = sel else { continue };
            let part = &parts[pi];
            let Some((_, posture)) = part
                .decl
                .postures
                .0
                .iter()
                .find(|(k, _)| k.as_str() == sel.as_str())
            else {
                return self.err(
                    sel.span(),
                    format!(
                        "part `{}` has no posture `{}` (it declares: {})",
                        part.name,
                        sel.as_str(),
                        list(part.decl.postures.0.iter().map(|(k, _)| k.as_str()))
                    ),
                );
            };
            for step in &posture.steps {
                self.apply_step(step, part, pi, bodies, body_ix)?;
            }
        }
        Ok(())
    }

    /// Resolve `at` points now that every literal point is in its final place.
    pub(super) fn final_points(&self, (bodies, body_ix): &Bodies) -> Result<Points> {
        let mut final_points: Vec<Vec<(String, [f64; 2])>> = Vec::new();
        for bi in 0..bodies.len() {
            let mut pts = Vec::new();
            for (pn, _) in &bodies[bi].points {
                let p = self.point_pos(bodies, body_ix, bi, pn, 0)?;
                pts.push((pn.clone(), p));
            }
            final_points.push(pts);
        }
        Ok(final_points)
    }

    /// Current position of point `pn` of body `bi`, following `at` references.
    fn point_pos(
        &self,
        bodies: &[BodyWork],
        body_ix: &HashMap<String, usize>,
        bi: usize,
        pn: &str,
        depth: usize,
    ) -> Result<[f64; 2]> {
        let b = &bodies[bi];
        let Some((_, v)) = b.points.iter().find(|(n, _)| n == pn) else {
            unreachable!("caller checked the point exists")
        };
        match v {
            PointVal::At(p) => Ok(*p),
            PointVal::Ref(r, loc) => {
                if depth > 8 {
                    return Err(at(loc, format!("point reference `{r}` is circular")));
                }
                let (tb, tp) = self.split_point(r, loc, bodies, body_ix)?;
                self.point_pos(bodies, body_ix, tb, &tp, depth + 1)
            }
        }
    }

    fn split_point(
        &self,
        r: &str,
        loc: &Loc,
        bodies: &[BodyWork],
        body_ix: &HashMap<String, usize>,
    ) -> Result<(usize, String)> {
        let (bn, pn) = r.split_once('.').unwrap_or((r, "cg"));
        let Some(&bi) = body_ix.get(bn) else {
            return Err(at(
                loc,
                format!("unknown body `{bn}` in point reference `{r}`"),
            ));
        };
        if !bodies[bi].points.iter().any(|(n, _)| n == pn) {
            return Err(at(
                loc,
                format!(
                    "body `{bn}` has no point `{pn}` (its points: {})",
                    list(bodies[bi].points.iter().map(|(n, _)| n.as_str()))
                ),
            ));
        }
        Ok((bi, pn.to_string()))
    }

    fn apply_step(
        &self,
        step: &S<PostureStep>,
        part: &PartWork,
        pi: usize,
        bodies: &mut [BodyWork],
        body_ix: &HashMap<String, usize>,
    ) -> Result<()> {
        let pick = |names: &[S<String>]| -> Result<Vec<usize>> {
            names
                .iter()
                .map(|n| match body_ix.get(n.as_str()) {
                    Some(&i) if bodies[i].part == pi => Ok(i),
                    Some(_) => self.err(
                        n.span(),
                        format!(
                            "posture of part `{}` cannot move body `{}` of another part",
                            part.name,
                            n.as_str()
                        ),
                    ),
                    None => self.err(
                        n.span(),
                        format!("unknown body `{}` in posture", n.as_str()),
                    ),
                })
                .collect()
        };
        let move_body = |b: &mut BodyWork, angle: f64, pivot: [f64; 2], shift: [f64; 2]| {
            let tr = |p: [f64; 2]| {
                let r = rot(angle, [p[0] - pivot[0], p[1] - pivot[1]]);
                [r[0] + pivot[0] + shift[0], r[1] + pivot[1] + shift[1]]
            };
            for (_, v) in b.points.iter_mut() {
                if let PointVal::At(p) = v {
                    *p = tr(*p);
                }
            }
            b.angle += angle;
            let s = tr(b.shift);
            // shift maps base origin: T(p) = R p + t; composing with the step gives R' = Rs R,
            // t' = step(t) applied as a point.
            b.shift = [s[0], s[1]];
        };
        match &**step {
            PostureStep::Rotate(r) => {
                let ids = pick(&r.bodies)?;
                let loc = self.loc(r.about.span());
                let (pb, pp) = self.split_point(r.about.as_str(), &loc, bodies, body_ix)?;
                let pivot = self.point_pos(bodies, body_ix, pb, &pp, 0)?;
                let angle = self.angle(&r.angle_deg, &part.vars)?;
                for i in ids {
                    move_body(&mut bodies[i], angle, pivot, [0.0, 0.0]);
                }
            }
            PostureStep::Translate(t) => {
                let ids = pick(&t.bodies)?;
                let shift = match (&t.by, &t.attach, &t.to) {
                    (Some(by), None, None) => self.coords(by, part)?,
                    (None, Some(att), Some(to)) => {
                        let loc = self.loc(att.span());
                        let (ab, ap) = self.split_point(att.as_str(), &loc, bodies, body_ix)?;
                        if !ids.contains(&ab) {
                            return self.err(
                                att.span(),
                                format!("`attach` point `{}` must belong to one of the translated bodies", att.as_str()),
                            );
                        }
                        let Some(&tb) = body_ix.get(to.as_str()) else {
                            return self.err(to.span(), format!("unknown body `{}`", to.as_str()));
                        };
                        let k = bodies[ab].points.iter().position(|(n, _)| *n == ap).unwrap();
                        let Some(p0) = bodies[ab].base[k] else {
                            return self.err(att.span(), "`attach` needs a point given by coordinates");
                        };
                        let target = {
                            let b = &bodies[tb];
                            let r = rot(b.angle, p0);
                            [r[0] + b.shift[0], r[1] + b.shift[1]]
                        };
                        let b = &bodies[ab];
                        let r = rot(b.angle, p0);
                        let now = [r[0] + b.shift[0], r[1] + b.shift[1]];
                        [target[0] - now[0], target[1] - now[1]]
                    }
                    _ => {
                        return self.err(
                            step.span(),
                            "translate needs either `by: [dx, dz]` or both `attach: body.point` and `to: body`",
                        )
                    }
                };
                for i in ids {
                    move_body(&mut bodies[i], 0.0, [0.0, 0.0], shift);
                }
            }
        }
        Ok(())
    }
}

impl<'a, 'r> Ctx<'a, 'r> {
    /// The resolved bodies: mass and inertia parameters, coordinates and their names
    /// (unique across the model).
    pub(super) fn resolved_bodies(&mut self, parts: &[PartWork]) -> Result<Vec<ResolvedBody>> {
        let (bodies, final_points) = (self.bodies, self.points);
        let mut rbodies = Vec::new();
        for (bi, b) in bodies.iter().enumerate() {
            let mass = self.param_by_name(&b.mass.0, &b.mass.1, ParamRole::Mass)?;
            let inertia = match &b.inertia {
                Some((n, l)) => Some(self.param_by_name(n, l, ParamRole::Inertia)?),
                None => None,
            };
            let dof_slots = self.l.dof_slots(b, inertia.is_some())?;
            let dof_names = match &b.dof_names {
                Some((names, loc)) => {
                    if names.len() != dof_slots.len() {
                        return Err(at(
                            loc,
                            format!(
                                "body `{}` has {} DOFs ({}), but {} dof_names are given",
                                b.name,
                                dof_slots.len(),
                                slot_list(&dof_slots),
                                names.len()
                            ),
                        ));
                    }
                    names.clone()
                }
                None => dof_slots
                    .iter()
                    .map(|&s| format!("{}.{}", b.name, SLOT_NAMES[s]))
                    .collect(),
            };
            rbodies.push(ResolvedBody {
                name: b.name.clone(),
                part: parts[b.part].name.clone(),
                part_role: parts[b.part].role,
                description: b.description.clone(),
                mass,
                inertia,
                cg: final_points[bi][0].1,
                orientation: b.angle,
                points: final_points[bi].clone(),
                dof_names,
                dof_slots,
                loc: b.loc.clone(),
            });
        }
        {
            let mut seen: HashMap<&str, &str> = HashMap::new();
            for b in &rbodies {
                for d in &b.dof_names {
                    if let Some(other) = seen.insert(d, &b.name) {
                        return Err(at(
                            &b.loc,
                            format!(
                                "DOF name `{d}` of body `{}` is also used by body `{other}`",
                                b.name
                            ),
                        ));
                    }
                }
            }
        }
        Ok(rbodies)
    }
}
