//! seatdyn runtime: analysis of any generated or run-time-derived seat–occupant model.
//!
//! Everything works from a [`ModelDescription`](seatdyn_core::ModelDescription) and a
//! parameter vector, through the element table — no formula per damper:
//!
//! - [`system`]: `M, C, K, f_c` and the state space of thesis eq. 3.5–3.7;
//! - [`frf`]: frequency response and transmissibility (eq. 3.11–3.15);
//! - [`modes`]: undamped modes and damped poles;
//! - `eig` (private; its [`eigenvalues`], [`schur_eigenvectors`] and [`QuadraticModes`] are
//!   re-exported): eigen-decomposition of the state matrix and the modal expansion behind
//!   the fast frequency response;
//! - [`power`]: absorbed power, unweighted and ISO-weighted (chapter 4), and the fast
//!   evaluator used by the optimiser;
//! - [`spectral_power`]: mean absorbed power for a floor spectrum, grid-independent;
//! - [`biodynamic`]: apparent mass, driving-point impedance, seat-to-head transmissibility
//!   at the spec's tagged seat pan and head;
//! - [`weighting`]: ISO 2631-1 Annex A frequency weightings as transfer functions;
//! - [`digital`]: the same weightings as digital filters, for sampled histories;
//! - [`metrics`]: time-domain metrics of a weighted history (r.m.s., VDV, MTVV, crest
//!   factor, ISO 2631-1 clause 6);
//! - [`iso2631`]: ISO 2631-1 evaluation rules (comfort, health caution zone) and the EU
//!   2002/44/EC values;
//! - [`optimize`]: seeded, constraint-aware differential evolution with a gradient polish;
//! - [`design`]: the seat-design problem of chapter 5 (variables, sag and travel limits,
//!   sensitivities) on top of [`optimize`];
//! - [`sweep`]: design-space sweeps (Sobol, Latin hypercube, grid) in parallel, and the
//!   Pareto front of power against sag and travel;
//! - [`robust`]: one seat for several occupants (mass percentiles) and inputs, worst case
//!   or weighted mean, the same limits for all;
//! - [`road`]: ISO 8608 road PSDs and seeded synthetic profiles;
//! - [`ride`]: random road input in the frequency domain and first-order-hold time-domain
//!   simulation, evaluated to ISO 2631-1, with the SEAT value;
//! - [`wheels`]: several wheel inputs on one road track, the wheelbase delay as coherent
//!   inputs;
//! - [`record`]: ISO 2631-1 evaluation of a measured acceleration record;
//! - [`signal`]: double integration of a measured record and log-log PSD tables;
//! - [`transfer`]: poles, transmission zeros (system pencil) and gain of one floor input
//!   to one output;
//! - [`simulate`]: time-domain simulation of nonlinear laws (end-stops, friction, force
//!   curves) from the static equilibrium, with its ISO 2631-1 figures;
//! - [`statics`]: nonlinear static equilibrium under gravity and the linear model about it;
//! - [`fit`]: comparison with measured or published biodynamic curves (ISO 5982) and the
//!   fit of parameters to them, with confidence intervals.
//!
//! Pure functions: no I/O.

// `!(x < limit)` is deliberate throughout: a NaN must fail every acceptance check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Dense linear-algebra kernels read best with explicit indices.
#![allow(clippy::needless_range_loop)]

pub mod design;
mod eig;
pub mod error;
pub mod fit;
pub mod frf;
pub mod modes;
pub mod power;
pub mod ride;
pub mod simulate;
pub mod statics;
pub mod system;
pub mod transfer;

pub use seatdyn_design::optimize;
pub use seatdyn_signal::conditioning as signal;
pub use seatdyn_signal::STANDARD_GRAVITY;
pub use seatdyn_signal::{digital, iso2631, metrics, record, record_csv, road, weighting};

// Old paths of modules that moved into a folder of their concern.
pub use design::{robust, sweep};
pub use power::{biodynamic, spectral_power};
pub use ride::wheels;

pub use eig::{eigenvalues, quadratic_modes, schur_eigenvectors, EigenError, QuadraticModes};
pub use error::Error;
pub use system::C64;
