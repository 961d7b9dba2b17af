//! seatdyn runtime: analysis of any generated or run-time-derived seat–occupant model.
//!
//! Everything works from a [`ModelDescription`](seatdyn_core::ModelDescription) and a
//! parameter vector, through the element table — no formula per damper.
//!
//! Two leaf crates below it know no model, and their modules are re-exported here under
//! the paths they always had: `seatdyn-signal` ([`weighting`], [`digital`], [`metrics`],
//! [`iso2631`], [`record`], [`record_csv`], [`road`], and [`signal`] = its
//! `conditioning`; its [`Error`] is the runtime's) and `seatdyn-design` ([`optimize`], and
//! `sweep::sampling`, `sweep::pareto::non_dominated`). The runtime's own modules, by
//! layer (no cycles, held by `tests/layering.rs`):
//!
//! - the linear kernels: [`system`] (`M, C, K, f_c` and the state space of thesis eq.
//!   3.5–3.7), [`frf`] (frequency response and transmissibility, eq. 3.11–3.15), [`modes`]
//!   (undamped modes and damped poles), `eig` (private; its [`eigenvalues`],
//!   [`schur_eigenvectors`] and [`QuadraticModes`] are re-exported: eigen-decomposition
//!   and the modal expansion behind the fast frequency response) and [`transfer`] (poles,
//!   transmission zeros and gain of one floor input to one output);
//! - [`power`]: absorbed power, unweighted and ISO-weighted (chapter 4), the fast
//!   evaluator used by the optimiser, [`spectral_power`] (mean absorbed power for a floor
//!   spectrum, grid-independent) and [`biodynamic`] (apparent mass, driving-point
//!   impedance, seat-to-head transmissibility at the spec's seat pan and head);
//! - [`ride`]: random road input in the frequency domain and first-order-hold time-domain
//!   simulation, evaluated to ISO 2631-1, with the SEAT value; [`wheels`]: several wheel
//!   inputs on one road track, the wheelbase delay as coherent inputs;
//! - [`design`]: the seat-design problem of chapter 5 (variables, sag and travel limits,
//!   sensitivities) on [`optimize`], with [`sweep`] (design-space sweeps and the Pareto
//!   front of power against sag and travel) and [`robust`] (one seat for several
//!   occupants and inputs);
//! - [`statics`]: nonlinear static equilibrium under gravity and the linear model about it;
//! - [`simulate`]: time-domain simulation of nonlinear laws (end-stops, friction, force
//!   curves) from the static equilibrium, with its ISO 2631-1 figures;
//! - [`fit`]: comparison with measured or published biodynamic curves (ISO 5982) and the
//!   fit of parameters to them, with confidence intervals.
//!
//! A built-in model's response to a very slow vertical floor motion: every spring keeps its
//! length, so the whole body rides the floor — each vertical coordinate moves with it and
//! nothing translates fore-aft or rotates:
//!
//! ```
//! use seatdyn::frf::{FrfSolver, Input};
//! use seatdyn::system::LinearSystem;
//! use seatdyn_core::DofKind;
//!
//! let name = seatdyn_models::names()[0]; // the first built-in model
//! let d = seatdyn_models::by_name(name).unwrap();
//! let solver = FrfSolver::new(&LinearSystem::new(&d, &d.defaults()));
//! let q = solver.response(1e-4, &Input::z0()); // 0.1 mHz: quasi-static
//! for (dof, x) in d.dofs.iter().zip(q.iter()) {
//!     let rigid = if dof.kind == DofKind::Z { 1.0 } else { 0.0 };
//!     assert!((x - rigid).norm() < 1e-6, "{name} {}: {x}", dof.name);
//! }
//! ```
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
pub mod seat_test;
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
