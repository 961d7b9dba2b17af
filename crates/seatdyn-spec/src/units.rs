//! Units accepted in specs and their SI conversion factors.
//!
//! A parameter's unit fixes its physical role, so a stiffness can never be used as a mass.

use seatdyn_core::ParamRole;

/// Length units for geometry (`length_unit:`), as factor to metres.
pub fn length_factor(unit: &str) -> Option<f64> {
    match unit.trim() {
        "m" => Some(1.0),
        "cm" => Some(1e-2),
        "mm" => Some(1e-3),
        _ => None,
    }
}

pub const LENGTH_UNITS: &str = "m, cm, mm";

/// Remove spacing and multiplication marks so `N-s/m`, `N s/m` and `N*s/m` compare equal.
fn normalise(unit: &str) -> String {
    unit.chars()
        .filter(|c| !matches!(c, ' ' | '*' | '·' | '.' | '-' | '\u{22c5}'))
        .collect()
}

/// Role and factor to SI of a parameter unit.
pub fn param_unit(unit: &str) -> Option<(ParamRole, f64)> {
    use ParamRole::*;
    Some(match normalise(unit).as_str() {
        "kg" => (Mass, 1.0),
        "g" => (Mass, 1e-3),
        "kgm^2" | "kgm2" => (Inertia, 1.0),
        "kgcm^2" | "kgcm2" => (Inertia, 1e-4),
        "kgmm^2" | "kgmm2" => (Inertia, 1e-6),
        "N/m" => (TranslationalStiffness, 1.0),
        "N/mm" | "kN/m" => (TranslationalStiffness, 1e3),
        "Ns/m" => (TranslationalDamping, 1.0),
        "Ns/mm" | "kNs/m" => (TranslationalDamping, 1e3),
        "Nm/rad" => (RotationalStiffness, 1.0),
        "Nms/rad" => (RotationalDamping, 1.0),
        "N" => (Force, 1.0),
        "kN" => (Force, 1e3),
        "Nm" => (Moment, 1.0),
        _ => return None,
    })
}

pub const PARAM_UNITS: &str =
    "kg, g, kg*m^2, kg*cm^2, kg*mm^2, N/m, N/mm, kN/m, N*s/m, N*s/mm, kN*s/m, N*m/rad, N*m*s/rad, N, kN, N*m";
