//! Model-level edits of a part (`edit:` under a part reference): parameter values and
//! units, point coordinates (and new points), new bodies and elements, removed elements,
//! elements given a new `to`, and sites removed, added or replaced. Edits change the part's declaration before anything is resolved, so
//! what they add is validated by the same phases, with positions in the model file.

use super::namespace::{group, modify};
use super::{list, Loader, Result};
use crate::decl::*;

impl<'r> Loader<'r> {
    /// Apply `edit` to `decl` (names are the part's, after any `as:` prefix).
    pub(super) fn apply_edit(&self, decl: &mut PartFile, edit: &PartEdit) -> Result<()> {
        let part = decl.part.as_str().to_string();
        for (k, pe) in &edit.parameters.0 {
            self.edit_param(decl, &part, k, pe)?;
        }
        decl.bodies.extend(edit.bodies.iter().cloned());
        for (k, p) in &edit.points.0 {
            self.edit_point(decl, &part, k, p)?;
        }
        for r in &edit.remove {
            let i = self.element_of(decl, &part, r)?;
            decl.elements.remove(i);
        }
        for r in &edit.remove_parameters {
            let Some(i) = decl.parameters.0.iter().position(|(k, _)| k == r) else {
                return self.err(
                    r.span(),
                    format!(
                        "part `{part}` has no parameter `{}` (its parameters: {})",
                        r.as_str(),
                        list(decl.parameters.0.iter().map(|(k, _)| k.as_str()))
                    ),
                );
            };
            decl.parameters.0.remove(i);
        }
        for (k, t) in &edit.retarget.0 {
            let i = self.element_of(decl, &part, k)?;
            let to = t.to.clone();
            modify(&mut decl.elements[i], |e| match e {
                ElementDecl::Bushing(d) => d.to = to,
                ElementDecl::Contact(d) => d.to = to,
                ElementDecl::InclinedSpring(d) => d.to = to,
                ElementDecl::SpringDamper(d) => d.to = to,
                ElementDecl::RotationalSpringDamper(d) => d.to = to,
            });
        }
        decl.elements.extend(edit.elements.iter().cloned());
        for t in &edit.remove_sites {
            let Some(i) = decl.sites.0.iter().position(|(k, _)| k == t) else {
                return self.err(
                    t.span(),
                    format!(
                        "part `{part}` declares no site `{}` (its sites: {})",
                        t.as_str(),
                        list(decl.sites.0.iter().map(|(k, _)| k.as_str()))
                    ),
                );
            };
            decl.sites.0.remove(i);
        }
        for (k, site) in &edit.sites.0 {
            match decl.sites.0.iter_mut().find(|(t, _)| t == k) {
                Some(slot) => slot.1 = site.clone(),
                None => decl.sites.0.push((k.clone(), site.clone())),
            }
        }
        Ok(())
    }

    fn edit_param(
        &self,
        decl: &mut PartFile,
        part: &str,
        k: &S<String>,
        pe: &S<ParamEdit>,
    ) -> Result<()> {
        if let Some((_, p)) = decl.parameters.0.iter_mut().find(|(n, _)| n == k) {
            if pe.value.is_none() && pe.unit.is_none() {
                return self.err(
                    pe.span(),
                    format!(
                        "edit of parameter `{}` gives neither `value` nor `unit`",
                        k.as_str()
                    ),
                );
            }
            modify(p, |p| {
                if let Some(v) = &pe.value {
                    p.value = Some(v.clone());
                }
                if let Some(u) = &pe.unit {
                    p.unit = u.clone();
                }
                if pe.description.is_some() {
                    p.description = pe.description.clone();
                }
            });
            return Ok(());
        }
        let Some(unit) = &pe.unit else {
            return self.err(
                k.span(),
                format!(
                    "part `{part}` has no parameter `{}` to change (it declares: {}); a new \
                     parameter needs a `unit`",
                    k.as_str(),
                    list(decl.parameters.0.iter().map(|(n, _)| n.as_str()))
                ),
            );
        };
        let p = ParamDecl {
            value: pe.value.clone(),
            unit: unit.clone(),
            description: pe.description.clone(),
        };
        decl.parameters.0.push((k.clone(), S::new(*pe.span(), p)));
        Ok(())
    }

    fn edit_point(
        &self,
        decl: &mut PartFile,
        part: &str,
        k: &S<String>,
        p: &S<PointDecl>,
    ) -> Result<()> {
        let Some((bn, pn)) = k.split_once('.') else {
            return self.err(
                k.span(),
                format!("`{}`: a point edit is keyed `body.point`", k.as_str()),
            );
        };
        let bodies = list(decl.bodies.iter().map(|b| b.name.as_str()));
        let Some(b) = decl.bodies.iter_mut().find(|b| b.name == bn) else {
            return self.err(
                k.span(),
                format!("part `{part}` has no body `{bn}` (its bodies: {bodies})"),
            );
        };
        if pn == "cg" {
            let PointDecl::Coords(c) = &**p else {
                return self.err(p.span(), "the `cg` of a body takes coordinates [x, z]");
            };
            let cg = S::new(*p.span(), c.clone());
            modify(b, |b| b.cg = cg);
            return Ok(());
        }
        let point = (S::new(*k.span(), pn.to_string()), p.clone());
        modify(b, |b| {
            match b.points.0.iter_mut().find(|(n, _)| n.as_str() == pn) {
                Some(slot) => *slot = point,
                None => b.points.0.push(point),
            }
        });
        Ok(())
    }

    /// The index of element group `g` of the part, or an error listing them.
    fn element_of(&self, decl: &PartFile, part: &str, g: &S<String>) -> Result<usize> {
        match decl.elements.iter().position(|e| group(e) == g.as_str()) {
            Some(i) => Ok(i),
            None => self.err(
                g.span(),
                format!(
                    "part `{part}` has no element `{}` (its elements: {})",
                    g.as_str(),
                    list(decl.elements.iter().map(|e| group(e)))
                ),
            ),
        }
    }
}
