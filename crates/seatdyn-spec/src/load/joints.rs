//! Joints: ideal `pin`, `slider` and `weld` joints between a body point and another body,
//! an interface or the ground. They are resolved to two coincident material points and
//! what the joint holds fixed; `seatdyn-derive` turns them into exact constraints.

use super::{at, Ctx, PartWork, Result};
use crate::decl::*;
use crate::*;
use std::collections::HashMap;

impl<'a, 'r> Ctx<'a, 'r> {
    /// Every part's joints, in part and declaration order.
    pub(super) fn joints(&mut self, parts: &[PartWork]) -> Result<Vec<ResolvedJoint>> {
        let mut out: Vec<ResolvedJoint> = Vec::new();
        for part in parts {
            for j in &part.decl.joints {
                let name = match &**j {
                    JointDecl::Pin(d) | JointDecl::Weld(d) => &d.name,
                    JointDecl::Slider(d) => &d.name,
                };
                if let Some(o) = out.iter().find(|o| o.name == name.as_str()) {
                    return Err(at(
                        &self.l.loc(name.span()),
                        format!("duplicate joint name `{}` (also at {})", o.name, o.loc),
                    ));
                }
                let joint = self.joint(j, &part.name, &part.vars)?;
                out.push(joint);
            }
        }
        Ok(out)
    }

    fn joint(
        &mut self,
        j: &S<JointDecl>,
        part: &str,
        vars: &HashMap<String, f64>,
    ) -> Result<ResolvedJoint> {
        let (name, at_ref, to) = match &**j {
            JointDecl::Pin(d) | JointDecl::Weld(d) => (&d.name, &d.at, &d.to),
            JointDecl::Slider(d) => (&d.name, &d.at, &d.to),
        };
        let (ab, p) = self.point_end(at_ref)?;
        let t = self.target(to)?;
        if t.anchor == Anchor::Body(ab) {
            return Err(at(
                &self.l.loc(to.span()),
                format!("joint `{}` must join two different bodies", name.as_str()),
            ));
        }
        if let Some(q) = t.position {
            if (q[0] - p[0]).hypot(q[1] - p[1]) > 1e-9 {
                return Err(at(
                    &self.l.loc(to.span()),
                    format!(
                        "joint `{}`: `{}` is at [{:.6}, {:.6}] m but `{}` is at [{:.6}, {:.6}] m; \
                         a joint's two points must coincide (use `{{at: ...}}` to place one on the other)",
                        name.as_str(),
                        to.as_str(),
                        q[0],
                        q[1],
                        at_ref.as_str(),
                        p[0],
                        p[1]
                    ),
                ));
            }
        }
        let kind = match &**j {
            JointDecl::Pin(_) => JointKind::Pin,
            JointDecl::Weld(_) => JointKind::Weld,
            JointDecl::Slider(d) => self.slider_kind(d, t.frame.unwrap_or(0.0), vars, j)?,
        };
        let loc = self.l.loc(j.span());
        Ok(ResolvedJoint {
            name: name.as_str().to_string(),
            part: part.to_string(),
            kind,
            a: End {
                anchor: Anchor::Body(ab),
                position: p,
            },
            b: End {
                anchor: t.anchor,
                position: p,
            },
            loc,
        })
    }

    fn slider_kind(
        &self,
        d: &SliderDecl,
        default_frame: f64,
        vars: &HashMap<String, f64>,
        j: &S<JointDecl>,
    ) -> Result<JointKind> {
        let frame = self.frame_angle(&d.frame, default_frame)?;
        let local = match (&d.axis, &d.angle_deg) {
            (Some(a), None) => match a.as_str() {
                "x" => 0.0,
                "z" => std::f64::consts::FRAC_PI_2,
                other => {
                    return Err(at(
                        &self.l.loc(a.span()),
                        format!("unknown axis `{other}` (use x or z of the frame, or angle_deg)"),
                    ))
                }
            },
            (None, Some(an)) => self.l.angle(an, vars)?,
            _ => {
                return Err(at(
                    &self.l.loc(j.span()),
                    format!(
                        "slider `{}`: give exactly one of `axis` or `angle_deg` (the direction it slides along)",
                        d.name.as_str()
                    ),
                ))
            }
        };
        let rotation_locked = match d.rotation.as_ref().map(|r| (r, r.as_str())) {
            None | Some((_, "locked")) => true,
            Some((_, "free")) => false,
            Some((r, other)) => {
                return Err(at(
                    &self.l.loc(r.span()),
                    format!("unknown rotation `{other}` (use locked or free)"),
                ))
            }
        };
        let th = frame + local;
        Ok(JointKind::Slider {
            axis: [th.cos(), th.sin()],
            rotation_locked,
        })
    }
}
