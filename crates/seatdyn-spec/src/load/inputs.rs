//! Named prescribed inputs (`inputs:` of a part file): bases (ground points) moving along
//! an axis or rotating about a point, and forces at body points. A model that declares
//! none keeps the default inputs `x0, z0` of the ground.

use super::{at, is_ident, Ctx, Loader, PartWork, Result};
use crate::decl::{InputDecl, S};
use crate::*;
use seatdyn_core::derivative_of;
use std::collections::HashMap;

impl<'r> Loader<'r> {
    /// The named bases the inputs move (every `ground:` other than `ground`), in order of
    /// first mention. A base is a target like `ground`, so it must not clash with a body,
    /// an interface or a reserved name.
    pub(super) fn bases(
        &self,
        parts: &[PartWork],
        body_ix: &HashMap<String, usize>,
    ) -> Result<HashMap<String, usize>> {
        let mut bases: HashMap<String, usize> = HashMap::new();
        for part in parts {
            for (_, d) in &part.decl.inputs.0 {
                let Some(g) = &d.ground else { continue };
                let n = g.as_str();
                if n == "ground" || bases.contains_key(n) {
                    continue;
                }
                let clash = if n == "world" || n == "floor" {
                    Some(format!("`{n}` is reserved and cannot name a ground"))
                } else if !is_ident(n) {
                    Some(format!(
                        "ground name `{n}` must be letters, digits and `_`, starting with a letter"
                    ))
                } else if body_ix.contains_key(n) {
                    Some(format!("ground `{n}` has the name of a body"))
                } else if parts
                    .iter()
                    .any(|p| p.decl.interfaces.0.iter().any(|(k, _)| k.as_str() == n))
                {
                    Some(format!("ground `{n}` has the name of an interface"))
                } else {
                    None
                };
                if let Some(m) = clash {
                    return self.err(g.span(), m);
                }
                let i = bases.len();
                bases.insert(n.to_string(), i);
            }
        }
        Ok(bases)
    }
}

impl<'a, 'r> Ctx<'a, 'r> {
    /// Every declared input, in part order, checked for kind, keys and redundancy.
    pub(super) fn inputs(&self, parts: &[PartWork]) -> Result<Vec<ResolvedInput>> {
        let mut out: Vec<ResolvedInput> = Vec::new();
        for part in parts {
            for (name, d) in &part.decl.inputs.0 {
                let n = name.as_str();
                let loc = self.l.loc(name.span());
                if !is_ident(n) {
                    return Err(at(
                        &loc,
                        format!("input name `{n}` must be letters, digits and `_`, starting with a letter"),
                    ));
                }
                if out.iter().any(|u| u.name == n) {
                    return Err(at(&loc, format!("duplicate input name `{n}`")));
                }
                if seatdyn_core::INPUTS.contains(&n) {
                    return Err(at(
                        &loc,
                        format!("input name `{n}` is reserved: `x0`/`z0` are every ground moving rigidly (`frf --input x0`), not one input"),
                    ));
                }
                if let Some(o) = out.iter().find(|u| {
                    derivative_of(n) == Some(u.name.as_str()) || derivative_of(&u.name) == Some(n)
                }) {
                    let (input, rate) = match derivative_of(n) {
                        Some(_) => (o.name.as_str(), n),
                        None => (n, o.name.as_str()),
                    };
                    return Err(at(
                        &loc,
                        format!("input names `{input}` and `{rate}` collide: `{rate}` names the rate column of input `{input}` (`NAME_dot` is each input's derivative); rename one"),
                    ));
                }
                let u = self.input(n, d, part, loc)?;
                if let Some(o) = out.iter().find(|o| redundant(o, &u)) {
                    return Err(at(
                        &u.loc,
                        format!(
                            "input `{n}` moves the same ground in the same way as input `{}` (redundant: tie them in the analysis instead)",
                            o.name
                        ),
                    ));
                }
                out.push(u);
            }
        }
        Ok(out)
    }

    fn input(&self, n: &str, d: &InputDecl, part: &PartWork, loc: Loc) -> Result<ResolvedInput> {
        let kind = InputKind::from_name(d.kind.as_str()).ok_or_else(|| {
            at(
                &self.l.loc(d.kind.span()),
                format!(
                    "unknown input kind `{}` (use displacement, rotation or force)",
                    d.kind.as_str()
                ),
            )
        })?;
        let position = match &d.at {
            Some(c) => self.l.coords(c, part)?,
            None => [0.0, 0.0],
        };
        let (anchor, position) = match (kind, &d.point) {
            (InputKind::Force, Some(p)) => {
                if let Some(g) = &d.ground {
                    return self.l.err(
                        g.span(),
                        format!("input `{n}`: a force acts at `point`; `ground` is for displacements and rotations"),
                    );
                }
                let (bi, pos) = self.point_end(p)?;
                (Anchor::Body(bi), pos)
            }
            (InputKind::Force, None) => {
                return Err(at(
                    &loc,
                    format!("input `{n}`: a force needs `point: body.point`"),
                ))
            }
            (_, Some(p)) => {
                return self.l.err(
                    p.span(),
                    format!(
                        "input `{n}`: `point` is for forces; a {} moves a `ground`",
                        kind.name()
                    ),
                )
            }
            (_, None) => (self.base_anchor(&d.ground), position),
        };
        if kind == InputKind::Rotation && d.at.is_none() {
            return Err(at(
                &loc,
                format!("input `{n}`: a rotation needs `at: [x, z]`, its centre"),
            ));
        }
        let axis = self.input_axis(n, d, kind, part, &loc)?;
        Ok(ResolvedInput {
            name: n.to_string(),
            kind,
            anchor,
            axis,
            position,
            loc,
        })
    }

    fn base_anchor(&self, g: &Option<S<String>>) -> Anchor {
        match g {
            Some(g) if g.as_str() != "ground" => Anchor::Base(self.bases[g.as_str()]),
            _ => Anchor::Ground,
        }
    }

    /// World direction of a displacement or force: `axis: x|z` or `angle_deg`.
    fn input_axis(
        &self,
        n: &str,
        d: &InputDecl,
        kind: InputKind,
        part: &PartWork,
        loc: &Loc,
    ) -> Result<[f64; 2]> {
        if kind == InputKind::Rotation {
            if let Some(s) = d.axis.as_ref().or(d.angle_deg.as_ref()) {
                return self.l.err(
                    s.span(),
                    format!("input `{n}`: a rotation has no `axis` or `angle_deg` (it turns about `at`)"),
                );
            }
            return Ok([0.0, 0.0]);
        }
        match (&d.axis, &d.angle_deg) {
            (Some(a), None) => match a.as_str() {
                "x" => Ok([1.0, 0.0]),
                "z" => Ok([0.0, 1.0]),
                o => self.l.err(
                    a.span(),
                    format!("unknown axis `{o}` (use x or z, or angle_deg)"),
                ),
            },
            (None, Some(a)) => {
                let t = self.l.angle(a, &part.vars)?;
                let c = |v: f64| if v.abs() < 1e-15 { 0.0 } else { v };
                Ok([c(t.cos()), c(t.sin())])
            }
            _ => Err(at(
                loc,
                format!("input `{n}`: give exactly one of `axis` or `angle_deg`"),
            )),
        }
    }
}

/// Two inputs that move the same base along the same line, or both rotate it.
fn redundant(a: &ResolvedInput, b: &ResolvedInput) -> bool {
    if a.kind == InputKind::Force || a.kind != b.kind || a.anchor != b.anchor {
        return false;
    }
    let cross = a.axis[0] * b.axis[1] - a.axis[1] * b.axis[0];
    a.kind == InputKind::Rotation || cross.abs() < 1e-9
}
