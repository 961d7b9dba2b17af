//! Biodynamic response functions (thesis §1.4): driving-point apparent mass and mechanical
//! impedance at an interface, and seat-to-head transmissibility. [`biodynamics`] takes the
//! seat pan and the head from the spec's tagged sites.
//!
//! An interface is a set of elements (e.g. the seat-pan contacts `c1.*`, `c2.*`); its force
//! is what the elements apply to their first end (the occupant side of a contact, the body a
//! bushing is declared on), `−(k + iωc) Δ n`, resolved on a world axis.

use crate::error::Error;
use crate::frf::{FrfSolver, Input};
use crate::power::element_delta;
use crate::system::{LinearSystem, C64};
use seatdyn_core::{Element, ElementKind, ModelDescription, PartRole, Site, SiteTag};
use std::f64::consts::PI;

/// Force (N) applied through the elements whose group is in `groups`, along world axis
/// `axis` (0 = x, 1 = z), per unit input, on a grid.
pub fn interface_force(
    desc: &ModelDescription,
    p: &[f64],
    groups: &[&str],
    axis: usize,
    freq_hz: &[f64],
    input: Input,
) -> Vec<C64> {
    let sys = LinearSystem::new(desc, p);
    let solver = FrfSolver::for_grid(&sys, freq_hz.len());
    freq_hz
        .iter()
        .map(|&f| {
            let w = 2.0 * PI * f;
            let q = solver.response(f, &input);
            desc.elements
                .iter()
                .filter(|e| {
                    e.kind == ElementKind::Translational && groups.contains(&e.group.as_str())
                })
                .map(|e| {
                    let z = C64::new(
                        e.stiffness().map_or(0.0, |i| p[i]),
                        w * e.damping().map_or(0.0, |i| p[i]),
                    );
                    -z * element_delta(e, q.as_slice(), input.as_array()) * e.axis[axis]
                })
                .sum()
        })
        .collect()
}

/// Apparent mass F/a (kg) at an interface for floor motion along `axis`.
pub fn apparent_mass(
    desc: &ModelDescription,
    p: &[f64],
    groups: &[&str],
    axis: usize,
    freq_hz: &[f64],
) -> Vec<C64> {
    let input = Input::rigid(desc, axis);
    interface_force(desc, p, groups, axis, freq_hz, input)
        .into_iter()
        .zip(freq_hz)
        .map(|(f, hz)| {
            let w = 2.0 * PI * hz;
            f / C64::new(-w * w, 0.0)
        })
        .collect()
}

/// Driving-point mechanical impedance F/v (N s/m) at an interface.
pub fn impedance(
    desc: &ModelDescription,
    p: &[f64],
    groups: &[&str],
    axis: usize,
    freq_hz: &[f64],
) -> Vec<C64> {
    let input = Input::rigid(desc, axis);
    interface_force(desc, p, groups, axis, freq_hz, input)
        .into_iter()
        .zip(freq_hz)
        .map(|(f, hz)| f / C64::new(0.0, 2.0 * PI * hz))
        .collect()
}

/// Seat-to-head transmissibility: vertical motion of `head` point over the vertical motion
/// of `seat` point (`None` = the floor), for vertical floor input.
pub fn seat_to_head(
    desc: &ModelDescription,
    p: &[f64],
    head: &str,
    seat: Option<&str>,
    freq_hz: &[f64],
) -> Option<Vec<C64>> {
    let r = crate::frf::FrequencyResponse::compute(desc, p, freq_hz, Input::rigid(desc, 1));
    let h = r.point(desc, head, 1)?;
    let s = match seat {
        Some(s) => r.point(desc, s, 1)?,
        None => vec![C64::new(1.0, 0.0); freq_hz.len()],
    };
    Some(h.iter().zip(&s).map(|(a, b)| a / b).collect())
}

/// The runtime's error under the name this module gave it (the path
/// `seatdyn::biodynamic::BioError` keeps resolving; one error type per crate).
pub type BioError = Error;

/// The spec tags no `seat_pan` site with `support_of` contacts.
pub(crate) fn no_seat_pan(model: &str) -> Error {
    Error::Invalid(format!(
        "model `{model}` tags no seat pan to measure at: add `sites: {{seat_pan: \
                 {{support_of: [<the occupant's seat contacts>]}}}}` to the occupant's part \
                 file (docs/spec.md, Sites)"
    ))
}

/// A seat-to-head transmissibility was asked of a model without a `head` site.
pub(crate) fn no_head(model: &str) -> Error {
    Error::Invalid(format!(
        "model `{model}` tags no head: add `sites: {{head: {{point: <head body>}}}}` \
                 to the occupant's part file"
    ))
}

/// The stiffness or dynamic stiffness matrix cannot be factorised.
fn singular(model: &str) -> Error {
    Error::Numerical(format!(
        "model `{model}`: the stiffness matrix is singular at these parameters, so its \
                 response to floor motion is not defined"
    ))
}

/// Biodynamic responses at the seat pan, per input axis (index 0 = x, 1 = z), on a grid.
///
/// The seat-pan force is what the contacts resting on the seat pan (the `seat_pan` site's
/// `support_of` groups) apply to the occupant along the input axis, plus the inertia force
/// of occupant masses carried rigidly by the seat pan. Ratios "over the floor" take the
/// prescribed floor motion; "at the seat" ones the seat-pan surface's motion (the driving
/// point). On a rigid seat the two are the same.
#[derive(Clone, Debug)]
pub struct Biodynamics {
    pub freq_hz: Vec<f64>,
    /// Seat-pan force over floor acceleration (kg).
    pub apparent_mass: [Vec<C64>; 2],
    /// Seat-pan force over floor velocity (N s/m).
    pub impedance: [Vec<C64>; 2],
    /// Seat-pan force over seat-pan surface acceleration (kg): the driving-point apparent mass.
    pub apparent_mass_seat: [Vec<C64>; 2],
    /// Seat-pan force over seat-pan surface velocity (N s/m).
    pub impedance_seat: [Vec<C64>; 2],
    /// Seat-to-head transmissibility `[head axis][input axis]`: head motion over seat-pan
    /// surface motion along the input axis; `None` without a `head` site.
    pub stht: Option<[[Vec<C64>; 2]; 2]>,
    /// Per input axis: whether the seat-pan surface moves along it, so that the quantities
    /// over its motion (`apparent_mass_seat`, `impedance_seat`, `stht`) are defined. A
    /// cushion without x motion has none along x: those entries are 0 and mean nothing.
    pub seat_moves: [bool; 2],
}

/// Motion of a site along `axis` for DOF response `q` and floor input `u`.
fn site_motion(site: &Site, axis: usize, q: &[C64], u: &[C64]) -> C64 {
    if site.on_ground() {
        let r = if axis == 0 {
            &site.input_x
        } else {
            &site.input_z
        };
        if r.is_empty() {
            return u[axis];
        }
        return r.iter().zip(u).map(|(r, u)| u * *r).sum();
    }
    let row = if axis == 0 { &site.x_row } else { &site.z_row };
    row.iter().map(|&(i, k)| q[i] * k).sum()
}

/// Apparent mass, impedance and seat-to-head transmissibility from the spec's sites.
pub fn biodynamics(
    desc: &ModelDescription,
    p: &[f64],
    freq_hz: &[f64],
) -> Result<Biodynamics, Error> {
    // Per floor axis: named inputs move together.
    let rigid = desc.rigid_axes();
    let desc = &rigid;
    let seat = desc
        .site(SiteTag::SeatPan)
        .filter(|s| !s.groups.is_empty())
        .ok_or_else(|| no_seat_pan(&desc.name))?;
    let head = desc.site(SiteTag::Head);
    let contacts: Vec<&Element> = desc
        .elements
        .iter()
        .filter(|e| e.kind == ElementKind::Translational && seat.groups.contains(&e.group))
        .collect();
    let carrier = desc.bodies.iter().position(|b| b.name == seat.body);
    let carried: f64 = desc
        .carried
        .iter()
        .filter(|c| c.part_role == PartRole::Occupant && c.carrier == carrier)
        .map(|c| p[c.mass])
        .sum();
    let sys = LinearSystem::new(desc, p);
    let nf = freq_hz.len();
    let empty = || [vec![C64::new(0.0, 0.0); nf], vec![C64::new(0.0, 0.0); nf]];
    let mut out = Biodynamics {
        freq_hz: freq_hz.to_vec(),
        apparent_mass: empty(),
        impedance: empty(),
        apparent_mass_seat: empty(),
        impedance_seat: empty(),
        stht: head.map(|_| [empty(), empty()]),
        seat_moves: [true, true],
    };
    let k_lu = sys.k.clone().lu();
    for b in 0..2 {
        let ub = [Input::x0(), Input::z0()];
        let u = ub[b].as_array();
        // The quasi-static response q_s = K⁻¹ f_k u (the model riding the floor rigidly).
        // Solving for the motion relative to it keeps the small element deflections of
        // low frequencies free of the cancellation that `q − u` would suffer.
        let qs = k_lu
            .solve(&sys.fk.column(b).into_owned())
            .ok_or_else(|| singular(&desc.name))?;
        for (j, &f) in freq_hz.iter().enumerate() {
            let w = 2.0 * PI * f;
            let iw = C64::new(0.0, w);
            let rhs = (&sys.m * &qs).map(|x| C64::new(w * w * x, 0.0))
                + (sys.fc.column(b) - &sys.c * &qs).map(|x| iw * x);
            let q_rel = sys
                .dynamic_stiffness(w)
                .lu()
                .solve(&rhs)
                .ok_or_else(|| singular(&desc.name))?;
            let q: Vec<C64> = q_rel
                .iter()
                .zip(qs.iter())
                .map(|(r, s)| r + C64::new(*s, 0.0))
                .collect();
            let s = site_motion(seat, b, &q, u);
            let accel = -w * w;
            let mut force = C64::new(carried * accel, 0.0) * s;
            for e in &contacts {
                let z = C64::new(
                    e.stiffness().map_or(0.0, |i| p[i]),
                    w * e.damping().map_or(0.0, |i| p[i]),
                );
                let static_part: f64 =
                    e.dof_row.iter().map(|&(i, r)| r * qs[i]).sum::<f64>() + e.input_row[b];
                let rel: C64 = e.dof_row.iter().map(|&(i, r)| q_rel[i] * r).sum();
                force -= z * (rel + static_part) * e.axis[b];
            }
            out.apparent_mass[b][j] = force / accel;
            out.impedance[b][j] = force / iw;
            if s == C64::new(0.0, 0.0) || !s.is_finite() {
                out.seat_moves[b] = false;
                continue;
            }
            out.apparent_mass_seat[b][j] = force / (s * accel);
            out.impedance_seat[b][j] = force / (s * iw);
            if let (Some(hd), Some(t)) = (head, out.stht.as_mut()) {
                for (a, row) in t.iter_mut().enumerate() {
                    row[b][j] = site_motion(hd, a, &q, u) / s;
                }
            }
        }
        if !out.seat_moves[b] {
            let zero = C64::new(0.0, 0.0);
            out.apparent_mass_seat[b].fill(zero);
            out.impedance_seat[b].fill(zero);
            if let Some(t) = out.stht.as_mut() {
                t.iter_mut().for_each(|row| row[b].fill(zero));
            }
        }
    }
    Ok(out)
}
