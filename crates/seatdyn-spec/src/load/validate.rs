//! Whole-model checks once everything is resolved: unique element names, every parameter
//! used, every body connected, and a `dof_order` that lists each coordinate once.

use super::{at, Ctx, Loader, Result};
use crate::decl::ModelFile;
use crate::error::Loc;
use crate::*;
use std::collections::HashMap;

/// No two elements share a name.
pub(super) fn element_names_unique(elements: &[ResolvedElement]) -> Result<()> {
    let mut seen: HashMap<&str, &Loc> = HashMap::new();
    for e in elements {
        if seen.insert(&e.name, &e.loc).is_some() {
            return Err(at(&e.loc, format!("duplicate element name `{}`", e.name)));
        }
    }
    Ok(())
}

/// Every body is acted on by at least one element or joint.
pub(super) fn bodies_connected(
    rbodies: &[ResolvedBody],
    elements: &[ResolvedElement],
    joints: &[ResolvedJoint],
) -> Result<()> {
    // One pass marking the bodies every element and joint acts on (a scan of every element
    // per body was quadratic: a quarter of a 2000-DOF chain's load time).
    let mut touched = vec![false; rbodies.len()];
    let mut mark = |a: Anchor| {
        if let Anchor::Body(bi) = a {
            touched[bi] = true;
        }
    };
    for j in joints {
        mark(j.a.anchor);
        mark(j.b.anchor);
    }
    for e in elements {
        match &e.geometry {
            ElementGeometry::Translational { a, b, .. } => {
                mark(a.anchor);
                mark(b.anchor);
            }
            ElementGeometry::Rotational { a, b } => {
                mark(*a);
                mark(*b);
            }
        }
    }
    for (b, touches) in rbodies.iter().zip(touched) {
        if !touches {
            return Err(at(
                &b.loc,
                format!(
                    "body `{}` is not connected to anything: no element or joint acts on it",
                    b.name
                ),
            ));
        }
    }
    Ok(())
}

impl<'a, 'r> Ctx<'a, 'r> {
    /// Every declared parameter is used by a body or an element.
    pub(super) fn params_used(&self) -> Result<()> {
        let params = self.params;
        for (i, used) in self.used.iter().enumerate() {
            if !used {
                return Err(at(
                    &params[i].loc,
                    format!(
                        "parameter `{}` is declared but never used (a model's `edit:` that \
                         removes the groups using it can remove it too: `remove_parameters: [{}]`)",
                        params[i].name, params[i].name
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl<'r> Loader<'r> {
    /// The model's `dof_order`, if given: each DOF once, none missing.
    pub(super) fn dof_order(
        &self,
        mf: &ModelFile,
        rbodies: &[ResolvedBody],
        extra_parts: &[&str],
    ) -> Result<Option<Vec<String>>> {
        Ok(match &mf.dof_order {
            None => None,
            Some(list) => {
                let (outside, own): (Vec<&ResolvedBody>, Vec<&ResolvedBody>) = rbodies
                    .iter()
                    .partition(|b| extra_parts.contains(&b.part.as_str()));
                let all: Vec<&String> = own.iter().flat_map(|b| b.dof_names.iter()).collect();
                let mut seen: Vec<String> = outside
                    .iter()
                    .flat_map(|b| b.dof_names.iter().cloned())
                    .collect();
                let n_outside = seen.len();
                for d in list {
                    if !all.iter().any(|a| *a == d.as_str()) {
                        return self.err(
                            d.span(),
                            format!("unknown DOF `{}` in dof_order", d.as_str()),
                        );
                    }
                    if seen[n_outside..].contains(&d.as_str().to_string()) {
                        return self.err(
                            d.span(),
                            format!("DOF `{}` listed twice in dof_order", d.as_str()),
                        );
                    }
                    seen.push(d.as_str().to_string());
                }
                let missing: Vec<&str> = all
                    .iter()
                    .filter(|a| !seen.contains(a))
                    .map(|s| s.as_str())
                    .collect();
                if !missing.is_empty() {
                    return self.err(
                        mf.model.span(),
                        format!("dof_order misses DOFs: {}", missing.join(", ")),
                    );
                }
                Some(seen)
            }
        })
    }
}

/// Every base an input moves is attached to: an input that drives nothing is a mistake.
pub(super) fn bases_used(
    inputs: &[ResolvedInput],
    elements: &[ResolvedElement],
    sites: &[ResolvedSite],
) -> Result<()> {
    for u in inputs {
        let Anchor::Base(b) = u.anchor else { continue };
        let on = |a: Anchor| a == Anchor::Base(b);
        let used = elements.iter().any(|e| match &e.geometry {
            ElementGeometry::Translational { a, b, .. } => on(a.anchor) || on(b.anchor),
            ElementGeometry::Rotational { a, b } => on(*a) || on(*b),
        }) || sites.iter().any(|s| on(s.anchor));
        if !used {
            return Err(at(
                &u.loc,
                format!(
                    "input `{}` moves a ground that no element attaches to (use its `ground:` name as an element's `to:`)",
                    u.name
                ),
            ));
        }
    }
    Ok(())
}
