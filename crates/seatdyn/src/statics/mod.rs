//! Nonlinear statics under gravity and the linear model about the loaded equilibrium.
//!
//! The drawn reference of a spec has every spring at rest length and no weight (the thesis's
//! convention). Here every body's weight (and that of the masses it carries), `g` in −z of
//! the world, acts on the exact nonlinear kinematics of the element table's geometry
//! ([`kinematics`]: finite rotations, each element along its [`Line`](seatdyn_core::Line)).
//! The potential `V(q) = Σ ½ k Δ_e(q)² + Σ m g z` is minimised by Newton's method with the
//! exact tangent `∂²V/∂q²` from hyper-dual numbers ([`dual`]), with a backtracking line
//! search on `V`.
//!
//! [`linearise`] then gives the linear model about the equilibrium `q*`, exactly: the element
//! rows become `∇Δ_e(q*)` (so `C = Σ c ∇Δ∇Δᵀ` is the Hessian of the dissipation function),
//! and K and f_c gain the geometric terms of the preloads `F_e = k Δ_e(q*)`:
//! `K = Σ k ∇Δ∇Δᵀ + Σ F_e ∂²Δ_e/∂q²`, `f_c = −Σ k ∇Δ ∂Δ/∂u − Σ F_e ∂²Δ_e/∂q∂u`.
//! With `g = 0` the equilibrium is the reference and the result equals the unloaded model
//! to the last bit.

pub mod dual;
mod joints;
pub mod kinematics;
mod linear;
mod solve;

pub use linear::linearise;
pub use solve::{residual, solve, Equilibrium};

/// Standard gravity (m/s²), ISO 80000-3: the one constant of the signal crate.
pub use seatdyn_signal::STANDARD_GRAVITY;

/// Offsets and coefficients below this are the rounding of exact zeros (coincident points,
/// cos 90°), as in the derivation.
const ZERO: f64 = 1e-14;

fn clean(x: f64) -> f64 {
    if x.abs() < ZERO {
        0.0
    } else {
        x
    }
}
