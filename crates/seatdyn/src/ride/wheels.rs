//! A vehicle with several wheel inputs on one road track: the wheelbase delay between them
//! as coherent inputs (one source driving every wheel, the later ones phase-shifted), for
//! [`crate::ride`] and [`crate::power::spectral_power`] (which owns [`wheel_delays`], the
//! delays themselves, so that the power does not depend on the ride).

use super::spectrum::{spectrum_of_sources, RideSpectrum, Source};
use crate::error::Error;
use crate::frf::{FrfSolver, Input};
use crate::power::spectral_power::wheel_delays;
use crate::system::{LinearSystem, C64};
use nalgebra::DMatrix;
use seatdyn_core::ModelDescription;
use std::f64::consts::PI;

/// A vehicle on one road track: every vertical displacement input (a wheel) sees the same
/// road profile, the ones behind the most forward wheel later by `Δx / v` — coherent
/// inputs with cross-spectra `S_ij(f) = S_road(f) e^{−iω(τ_i − τ_j)}`, not a sum of powers.
/// `road` is the temporal displacement PSD (m²/Hz) at the wheels' speed `speed_m_s`; the
/// delays follow from the inputs' `x` positions (the wheelbase).
pub fn road_spectrum(
    desc: &ModelDescription,
    p: &[f64],
    road: &dyn Fn(f64) -> f64,
    speed_m_s: f64,
    grid: &[f64],
) -> Result<RideSpectrum, Error> {
    let delays = wheel_delays(desc, speed_m_s)?;
    let sys = LinearSystem::new(desc, p);
    let solver = FrfSolver::for_grid(&sys, grid.len());
    let wheels: Vec<usize> = (0..delays.len()).filter(|j| delays[*j].is_some()).collect();
    // A wheel input declared along −z moves by −1 per unit of road.
    let sign = desc.rigid_input(1);
    let units: Vec<Input> = wheels.iter().map(|j| Input::unit(*j)).collect();
    let hs = solver.sweep_many(grid, &units);
    let n = sys.n;
    let zero = C64::new(0.0, 0.0);
    let mut h = DMatrix::from_element(n, grid.len(), zero);
    let mut u = vec![vec![zero; delays.len()]; grid.len()];
    for (j, f) in grid.iter().enumerate() {
        let w = 2.0 * PI * f;
        for (hw, &k) in hs.iter().zip(&wheels) {
            let a = C64::from_polar(sign[k], -w * delays[k].unwrap_or(0.0));
            u[j][k] = a;
            for i in 0..n {
                h[(i, j)] += hw[(i, j)] * a;
            }
        }
    }
    let s: Vec<f64> = grid.iter().map(|f| road(*f).max(0.0)).collect();
    let source = Source {
        h,
        s,
        u,
        ground: [zero, C64::new(1.0, 0.0)],
    };
    spectrum_of_sources(desc, p, std::slice::from_ref(&source), grid)
}

/// A model with its own vehicle part must carry the seat on that vehicle: an element of
/// another part attached straight to a ground the road moves (the default ground, or a
/// ground a displacement or rotation input moves) puts the seat on the road. That happens
/// when the vehicle is composed with `as: PREFIX` (it then provides `PREFIX_floor`, and
/// the seat's `floor` falls back to the ground); the ride would then be the road's own.
pub fn check_seat_on_vehicle(desc: &ModelDescription) -> Result<(), Error> {
    use seatdyn_core::{InputKind, PartRole, GROUND};
    if !desc.has_role(PartRole::Vehicle) {
        return Ok(());
    }
    let moved = |b: &str| {
        b == GROUND
            || desc
                .inputs
                .iter()
                .any(|u| u.kind != InputKind::Force && u.body == b)
    };
    let on_road = desc
        .elements
        .iter()
        .find(|e| e.part_role != PartRole::Vehicle && e.bodies.iter().any(|b| moved(b)));
    match on_road {
        None => Ok(()),
        Some(e) => Err(Error::Invalid(format!(
            "model `{}` has its own vehicle, but element `{}` (a {} part's) is attached to \
             `{}`, which the road moves, not to the vehicle: the seat would ride on the road. \
             A vehicle composed with `as: PREFIX` provides `PREFIX_floor`; attach the seat to \
             it (`connect: {{floor: PREFIX_floor}}` on the seat's parts)",
            desc.name,
            e.name,
            e.part_role.name(),
            e.bodies
                .iter()
                .find(|b| moved(b))
                .map_or("", |b| b.as_str())
        ))),
    }
}
