//! The nonlinear force laws an element axis may declare beside `k` and `c` (docs/spec.md
//! §2.6.1), as written.

use crate::decl::S;
use serde::Deserialize;

/// `stop: {compression: 30, rebound: 30, k: K_stop, exponent: 1, c: C_stop}`: free travel
/// from the static equilibrium (part length unit; degrees on a rotational element).
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct StopDecl {
    #[serde(default)]
    pub compression: Option<S<String>>,
    #[serde(default)]
    pub rebound: Option<S<String>>,
    pub k: S<String>,
    #[serde(default)]
    pub exponent: Option<S<String>>,
    #[serde(default)]
    pub c: Option<S<String>>,
}

/// `friction: {force: F, static: F_s, stribeck_velocity: 0.01}`.
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct FrictionDecl {
    pub force: S<String>,
    #[serde(default, rename = "static")]
    pub static_force: Option<S<String>>,
    #[serde(default)]
    pub stribeck_velocity: Option<S<String>>,
}

/// `curve: {deflection: [...], force: [...]}` (part length unit, N).
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct CurveDecl {
    pub deflection: S<Vec<S<String>>>,
    pub force: S<Vec<S<String>>>,
}

/// `damper_curve: {velocity: [...], force: [...]}` (m/s, N).
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct DamperCurveDecl {
    pub velocity: S<Vec<S<String>>>,
    pub force: S<Vec<S<String>>>,
}

/// The four optional laws of one element axis, borrowed from its declaration.
#[derive(Clone, Copy, Default)]
pub struct LawSet<'d> {
    pub stop: Option<&'d S<StopDecl>>,
    pub friction: Option<&'d S<FrictionDecl>>,
    pub curve: Option<&'d S<CurveDecl>>,
    pub damper_curve: Option<&'d S<DamperCurveDecl>>,
}

impl LawSet<'_> {
    pub fn any(&self) -> bool {
        self.stop.is_some()
            || self.friction.is_some()
            || self.curve.is_some()
            || self.damper_curve.is_some()
    }
}

/// `laws()` of a declaration with the four law fields.
macro_rules! law_refs {
    ($($t:ty),*) => {$(
        impl $t {
            pub fn laws(&self) -> LawSet<'_> {
                LawSet {
                    stop: self.stop.as_ref(),
                    friction: self.friction.as_ref(),
                    curve: self.curve.as_ref(),
                    damper_curve: self.damper_curve.as_ref(),
                }
            }
        }
    )*};
}

law_refs!(
    crate::decl::AxisDecl,
    crate::decl::InclinedDecl,
    crate::decl::SpringDamperDecl,
    crate::decl::RotationalDecl
);
