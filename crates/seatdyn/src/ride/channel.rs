//! The ISO 2631-1 measurement channels of a model: where each one sits (the spec's
//! `seat_pan`, `backrest` and `feet` sites), how its motion follows from the DOFs or the
//! inputs, and its weighting and multiplying factors.

use crate::error::Error;
use seatdyn_core::{ModelDescription, Site, SiteTag};
use seatdyn_signal::iso2631::{multiplying_factor, Axis, Location, Purpose};
use seatdyn_signal::weighting::Weighting;

/// Where a measurement location's motion comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum Motion {
    /// The prescribed input (x0, z0).
    Ground,
    /// A point on a ground that named inputs move: its x and z displacement per unit of
    /// each input.
    Inputs { x: Vec<f64>, z: Vec<f64> },
    /// A material point: sparse rows of its x and z displacement over the DOFs.
    Point {
        x: Vec<(usize, f64)>,
        z: Vec<(usize, f64)>,
    },
}

impl Motion {
    pub(crate) fn of(site: &Site) -> Motion {
        let default =
            site.input_x.is_empty() || (site.input_x == [1.0, 0.0] && site.input_z == [0.0, 1.0]);
        if site.on_ground() && default {
            Motion::Ground
        } else if site.on_ground() {
            Motion::Inputs {
                x: site.input_x.clone(),
                z: site.input_z.clone(),
            }
        } else {
            Motion::Point {
                x: site.x_row.clone(),
                z: site.z_row.clone(),
            }
        }
    }

    /// The DOF row of one axis (0 = x, 1 = z); `None` on the ground.
    pub fn row(&self, axis: usize) -> Option<&[(usize, f64)]> {
        match self {
            Motion::Ground | Motion::Inputs { .. } => None,
            Motion::Point { x, z } => Some(if axis == 0 { x } else { z }),
        }
    }

    /// On the ground: the motion along `axis` per unit of each input (`x0`, `z0` for the
    /// default ground); `None` on a body.
    pub fn input_row(&self, axis: usize) -> Option<Vec<f64>> {
        match self {
            Motion::Ground => Some(if axis == 0 {
                vec![1.0, 0.0]
            } else {
                vec![0.0, 1.0]
            }),
            Motion::Inputs { x, z } => Some(if axis == 0 { x.clone() } else { z.clone() }),
            Motion::Point { .. } => None,
        }
    }
}

/// One ISO 2631-1 measurement channel.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    /// e.g. `seat.z`.
    pub name: String,
    pub location: Location,
    pub motion: Motion,
    /// 0 = x, 1 = z.
    pub axis: usize,
    pub weighting: Weighting,
    /// Comfort multiplying factor (clause 8.2).
    pub k_comfort: f64,
    /// Health multiplying factor (clause 7.2), seat surface only.
    pub k_health: Option<f64>,
}

/// The runtime's error under the name the ride module gave it (the path
/// `seatdyn::ride::RideError` keeps resolving; one error type per crate).
pub type RideError = Error;

/// The error of a model with no seat-pan site: there is nowhere to put the seat
/// accelerometer.
fn no_seat_pan(model: &str) -> Error {
    Error::Invalid(format!(
                "model `{model}` tags no `seat_pan` site: add `sites: {{seat_pan: {{support_of: \
                 <the occupant's seat contact>}}}}` to the occupant's part file (docs/spec.md, Sites)"
    ))
}

/// The seated channels ISO 2631-1 evaluates in the sagittal plane, from the spec's sites:
/// seat x, z (required); backrest x and feet x, z where the spec tags them (no y: the model
/// is planar).
pub fn channels(desc: &ModelDescription) -> Result<Vec<Channel>, Error> {
    let seat = desc
        .site(SiteTag::SeatPan)
        .ok_or_else(|| no_seat_pan(&desc.name))?;
    let mut wanted = vec![
        ("seat.x", Location::SeatSurface, seat, 0),
        ("seat.z", Location::SeatSurface, seat, 1),
    ];
    if let Some(back) = desc.site(SiteTag::Backrest) {
        wanted.push(("backrest.x", Location::Backrest, back, 0));
    }
    if let Some(feet) = desc.site(SiteTag::Feet) {
        wanted.push(("feet.x", Location::Feet, feet, 0));
        wanted.push(("feet.z", Location::Feet, feet, 1));
    }
    let mut out = Vec::new();
    for (name, loc, site, axis) in wanted {
        let ax = if axis == 0 { Axis::X } else { Axis::Z };
        let comfort = multiplying_factor(Purpose::Comfort, loc, ax)
            .ok_or_else(|| format!("no comfort factor for {name}"))?;
        let health = multiplying_factor(Purpose::Health, loc, ax).map(|f| f.k);
        out.push(Channel {
            name: name.to_string(),
            location: loc,
            motion: Motion::of(site),
            axis,
            weighting: comfort.weighting,
            k_comfort: comfort.k,
            k_health: health,
        });
    }
    Ok(out)
}
