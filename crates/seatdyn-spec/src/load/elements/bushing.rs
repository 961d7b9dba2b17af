//! A bushing joins a body point to another body (or an interface) with stiffness and
//! damping along the world x and z axes (isotropic or per axis) and, optionally, in
//! rotation.
use super::{ends, Law, LineOfAction, Named};
use crate::decl::*;
use crate::error::Loc;
use crate::load::{at, Ctx, Result};
use crate::*;

impl<'a, 'r> Ctx<'a, 'r> {
    pub(super) fn bushing(
        &mut self,
        d: &BushingDecl,
        part: &str,
        loc: Loc,
        out: &mut Vec<ResolvedElement>,
    ) -> Result<()> {
        let g = d.name.as_str();
        let (ab, p) = self.point_end(&d.at)?;
        let t = self.target(&d.to)?;
        if t.anchor == Anchor::Body(ab) {
            return Err(at(
                &self.l.loc(d.to.span()),
                "a bushing must join two different bodies",
            ));
        }
        check_per_axis(d, &loc)?;
        let (a, b) = ends(ab, p, t.anchor, t.position.unwrap_or(p));
        let w = d.weighting.as_ref();
        // One translational element per world axis, each the per-axis value or else the
        // isotropic one.
        let axes = [
            (
                "x",
                [1.0, 0.0],
                d.kx.clone().or_else(|| d.k.clone()),
                d.cx.clone().or_else(|| d.c.clone()),
                w.and_then(|w| w.x.clone()),
            ),
            (
                "z",
                [0.0, 1.0],
                d.kz.clone().or_else(|| d.k.clone()),
                d.cz.clone().or_else(|| d.c.clone()),
                w.and_then(|w| w.z.clone()),
            ),
        ];
        for (suffix, axis, k, c, weighting) in axes {
            self.push_translational(
                out,
                Named {
                    name: format!("{g}.{suffix}"),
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
                    k: &k,
                    c: &c,
                    weighting: &weighting,
                    laws: LawSet::default(),
                },
                &loc,
            )?;
        }
        if d.kr.is_some() || d.cr.is_some() {
            self.bushing_rotation(d, ab, t.anchor, part, &loc, out)?;
        }
        Ok(())
    }

    /// The bushing's rotational element between the body it is declared on (`ab`, which
    /// must have inertia) and the other end `rb`.
    fn bushing_rotation(
        &mut self,
        d: &BushingDecl,
        ab: usize,
        rb: Anchor,
        part: &str,
        loc: &Loc,
        out: &mut Vec<ResolvedElement>,
    ) -> Result<()> {
        let g = d.name.as_str();
        // The other end may be a body without a rotation DOF (a point mass, e.g. a vehicle
        // floor): its rotation is fixed at zero, like the ground's.
        if self.bodies[ab].inertia.is_none() {
            return Err(at(loc, format!("bushing `{g}`: rotational stiffness/damping needs the body it is declared on (`at`) to have inertia (a point mass has no rotation)")));
        }
        let stiffness = self.param(&d.kr, ParamRole::RotationalStiffness)?;
        let damping = self.param(&d.cr, ParamRole::RotationalDamping)?;
        let w = d.weighting.as_ref();
        let weighting = self.weighting(&w.and_then(|w| w.rotation.clone()), WeightingClass::We)?;
        out.push(ResolvedElement {
            name: format!("{g}.rot"),
            group: g.to_string(),
            part: part.to_string(),
            part_role: PartRole::Unassigned,
            geometry: ElementGeometry::Rotational {
                a: Anchor::Body(ab),
                b: rb,
            },
            line: Line::World,
            normal: false,
            weighting,
            law: seatdyn_core::Law::linear(stiffness, damping),
            loc: loc.clone(),
        });
        Ok(())
    }
}

/// A bushing gives each of stiffness and damping either isotropically (`k`, `c`) or per axis
/// (`kx`, `kz`, `cx`, `cz`), never both for one axis.
fn check_per_axis(d: &BushingDecl, loc: &Loc) -> Result<()> {
    let g = d.name.as_str();
    for (iso, per, axis_name) in [
        (&d.k, &d.kx, "kx"),
        (&d.k, &d.kz, "kz"),
        (&d.c, &d.cx, "cx"),
        (&d.c, &d.cz, "cz"),
    ] {
        if iso.is_some() && per.is_some() {
            return Err(at(
                loc,
                format!(
                    "bushing `{g}`: give either the isotropic value or `{axis_name}`, not both"
                ),
            ));
        }
    }
    Ok(())
}
