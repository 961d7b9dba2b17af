//! seatdyn runtime: analysis of any generated or run-time-derived seat–occupant model.
//!
//! Everything works from a [`ModelDescription`](seatdyn_core::ModelDescription) and a
//! parameter vector, through the element table — no formula per damper:
//!
//! - [`system`]: `M, C, K, f_c` and the state space of thesis eq. 3.5–3.7;
//! - [`frf`]: frequency response and transmissibility (eq. 3.11–3.15);
//! - [`modes`]: undamped modes and damped poles;
//! - [`power`]: absorbed power, unweighted and ISO-weighted (chapter 4), and the fast
//!   evaluator used by the optimiser;
//! - [`biodynamic`]: apparent mass, driving-point impedance, seat-to-head transmissibility;
//! - [`weighting`]: ISO 2631-1 Annex A frequency weightings.
//!
//! Pure functions: no I/O.

// `!(x < limit)` is deliberate throughout: a NaN must fail every acceptance check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Dense linear-algebra kernels read best with explicit indices.
#![allow(clippy::needless_range_loop)]

pub mod biodynamic;
pub mod design;
pub mod digital;
mod eig;
pub mod frf;
pub mod iso2631;
pub mod metrics;
pub mod modes;
pub mod optimize;
pub mod power;
pub mod record;
pub mod ride;
pub mod road;
pub mod spectral_power;
pub mod system;
pub mod weighting;

pub use eig::{eigenvalues, quadratic_modes, schur_eigenvectors, EigenError, QuadraticModes};
pub use system::C64;
