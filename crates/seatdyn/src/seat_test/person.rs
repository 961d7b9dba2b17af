//! Test persons as the model's occupant scaled to their mass.
//!
//! The rule (docs/decisions.md "Test persons"): every parameter of the parts with `role:
//! occupant` that is a mass, an inertia, a stiffness, a damping or a force is multiplied by
//! the mass ratio `r = m_person / m_occupant`. The occupant's natural frequencies and
//! damping ratios on a rigid seat are then unchanged and its apparent mass scales by `r`:
//! the observation that apparent mass normalised by static mass varies little between
//! subjects (Fairley & Griffin 1989, J. Biomech. 22, 81-94) made into a model. The geometry
//! is kept. `r = 1` returns the parameters unchanged, bit for bit.

use crate::Error;
use seatdyn_core::{ModelDescription, ParamRole, PartRole};

/// The test persons' masses seatdyn accepts (kg): ISO 7096's light and heavy persons (about
/// 55 and 98 kg) with room either side; beyond it a scaled seated model is a guess.
pub const MASS_RANGE_KG: (f64, f64) = (40.0, 150.0);

/// The occupant's mass (kg): its bodies' and its carried masses' sum.
pub fn occupant_mass(desc: &ModelDescription, p: &[f64]) -> Result<f64, Error> {
    let bodies = desc
        .bodies
        .iter()
        .filter(|b| b.part_role == PartRole::Occupant)
        .map(|b| p[b.mass]);
    let carried = desc
        .carried
        .iter()
        .filter(|c| c.part_role == PartRole::Occupant)
        .map(|c| p[c.mass]);
    let m: f64 = bodies.chain(carried).sum();
    if !(m > 0.0) {
        return Err(Error::Invalid(format!(
            "model `{}` has no part with `role: occupant` (or its bodies have no mass): the \
             seat test scales the occupant to each test person's mass",
            desc.name
        )));
    }
    Ok(m)
}

/// The parameters of `desc` with its occupant scaled to `mass_kg`.
pub fn scaled_to(desc: &ModelDescription, p: &[f64], mass_kg: f64) -> Result<Vec<f64>, Error> {
    let (lo, hi) = MASS_RANGE_KG;
    if !(lo..=hi).contains(&mass_kg) {
        return Err(Error::Invalid(format!(
            "--persons {mass_kg}: a test person's mass must be {lo}-{hi} kg"
        )));
    }
    let m0 = occupant_mass(desc, p)?;
    let r = mass_kg / m0;
    let mut out = p.to_vec();
    if mass_kg == m0 {
        return Ok(out);
    }
    for (v, param) in out.iter_mut().zip(&desc.params) {
        let scaled = matches!(
            param.role,
            ParamRole::Mass | ParamRole::Inertia | ParamRole::Force | ParamRole::Moment
        ) || param.role.is_stiffness()
            || param.role.is_damping();
        if param.part_role == PartRole::Occupant && scaled {
            *v *= r;
        }
    }
    Ok(out)
}
