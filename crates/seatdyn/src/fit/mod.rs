//! Validation against measured biodynamics, and fitting a model to measurements.
//!
//! A lumped occupant replaces people only when its biodynamic response matches theirs; the
//! literature occupants were all obtained by fitting parameters to measured apparent mass
//! or seat-to-head transmissibility (STHT). This module compares a model's response with a
//! target curve and identifies chosen parameters from one or several targets:
//!
//! - [`reference`]: published mean curves shipped as data (ISO 5982:2001 STHT);
//! - [`target_csv`]: measured curves from CSV text (the caller reads the file);
//! - [`response`]: the model's curve for a [`Quantity`] and its exact Jacobian with
//!   respect to any stiffness, damping or mass, `dq/dp = −Z⁻¹ (dZ/dp q − db/dp)`;
//! - [`measures`]: the error measures of the literature (normalised r.m.s. of the
//!   magnitude and of the complex difference, peak frequency and peak value);
//! - [`solve`]: the fit — differential evolution ([`crate::optimize`]) for a global start,
//!   then Levenberg–Marquardt on the exact Jacobian; 95 % intervals and correlations from
//!   `s² (JᵀJ)⁻¹` (`stats`), and which parameters the data do not determine.
//!
//! Every quantity is for vertical floor input (the ISO 5982 direction) at the spec's
//! tagged `seat_pan` and `head` sites; the runtime knows no part names.

pub mod measures;
pub mod reference;
pub mod response;
pub mod solve;
mod stats;
pub mod target_csv;

use crate::error::{Error, Result};
use crate::system::C64;

/// What a curve measures, all under vertical floor motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Seat-pan force over seat-pan surface acceleration (kg): the driving-point apparent
    /// mass (`apparent_mass_kg`).
    ApparentMass,
    /// Seat-pan force over seat-pan surface velocity (N s/m) (`impedance_n_s_m`).
    Impedance,
    /// Head motion along `head_axis` (0 = x, 1 = z) over seat-pan surface vertical motion
    /// (`stht_zz`, `stht_xz`).
    Stht { head_axis: usize },
    /// Seat-pan surface vertical motion over floor vertical motion (`transmissibility`):
    /// the seat's transmissibility with the occupant on it.
    SeatTransmissibility,
}

impl Quantity {
    /// Every quantity with its CSV column stem (units included).
    pub const ALL: [(Quantity, &'static str); 5] = [
        (Quantity::ApparentMass, "apparent_mass_kg"),
        (Quantity::Impedance, "impedance_n_s_m"),
        (Quantity::Stht { head_axis: 1 }, "stht_zz"),
        (Quantity::Stht { head_axis: 0 }, "stht_xz"),
        (Quantity::SeatTransmissibility, "transmissibility"),
    ];

    /// The CSV column stem (`apparent_mass_kg`, `stht_zz`, …).
    pub fn stem(self) -> &'static str {
        Quantity::ALL
            .iter()
            .find(|(q, _)| *q == self)
            .map_or("", |(_, s)| s)
    }

    /// SI unit of the quantity ("" for ratios of motions).
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::ApparentMass => "kg",
            Quantity::Impedance => "N s/m",
            Quantity::Stht { .. } | Quantity::SeatTransmissibility => "",
        }
    }
}

/// A target curve: measured or published values of one quantity on a frequency grid.
#[derive(Clone, Debug, PartialEq)]
pub struct Target {
    /// How the target is named in outputs (`iso5982-stht`, a file name).
    pub name: String,
    pub quantity: Quantity,
    /// Strictly increasing, positive (Hz).
    pub freq_hz: Vec<f64>,
    /// Complex values; with `has_phase == false` only the magnitudes count (the phase of
    /// `value` is zero).
    pub value: Vec<C64>,
    pub has_phase: bool,
    /// Standard deviation of each point, in the quantity's unit: the residual of a point
    /// is divided by it (of the magnitude, or of the real and imaginary parts alike).
    pub sd: Option<Vec<f64>>,
}

impl Target {
    /// Refuse a target no error measure or residual can be computed from: mismatched
    /// lengths, no point, a value or deviation that is not finite, a curve that is zero
    /// everywhere (nothing to normalise by) or so large its squares overflow, a deviation
    /// whose inverse overflows.
    pub fn check(&self) -> Result<()> {
        let n = self.freq_hz.len();
        let bad = |why: String| Err(Error::Invalid(format!("target `{}`: {why}", self.name)));
        if n == 0 || self.value.len() != n || self.sd.as_ref().is_some_and(|s| s.len() != n) {
            let sd = self
                .sd
                .as_ref()
                .map_or(String::new(), |s| format!(", {} deviations", s.len()));
            return bad(format!("{n} frequencies, {} values{sd}", self.value.len()));
        }
        let sum: f64 = self.value.iter().map(|z| z.norm_sqr()).sum();
        if !sum.is_finite() {
            return bad("values too large to square (or not finite)".into());
        }
        if !(sum > 0.0) {
            return bad("zero at every frequency: nothing to compare a model with".into());
        }
        if let Some(sd) = &self.sd {
            if let Some((f, s)) = self
                .freq_hz
                .iter()
                .zip(sd)
                .find(|(_, s)| !(**s >= f64::MIN_POSITIVE && s.is_finite()))
            {
                return bad(format!(
                    "the standard deviation at {f} Hz ({s:e}) is not a positive normal number"
                ));
            }
        }
        Ok(())
    }
}
