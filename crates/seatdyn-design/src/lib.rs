//! Design without a model: what a seat optimisation or a design-space study needs that
//! knows nothing of seats.
//!
//! A leaf of the workspace (no seatdyn crate but the shared generator `seatdyn-rng`): the
//! runtime's seat problem (`seatdyn::design::SeatProblem`) implements [`optimize::Problem`]
//! and re-exports these modules under their old paths (`seatdyn::optimize`,
//! `seatdyn::sweep::sampling`).
//!
//! - [`optimize`]: seeded, constraint-aware differential evolution with a gradient polish;
//! - [`sampling`]: space-filling plans on the unit cube (Sobol, Latin hypercube, grid);
//! - [`pareto`]: the non-dominated set of points with several objectives;
//! - [`parallel`]: the one ordered parallel map (rayon), so results never depend on the
//!   number of threads;
//! - [`error`]: the crate's one error type.
//!
//! Differential evolution on a shifted quadratic `Σ (y_k − k)²` over `[−5, 5]³`, whose
//! minimum, 0 at `y = (0, 1, 2)`, can be read off:
//!
//! ```
//! use seatdyn_design::optimize::{minimize, Problem, Settings};
//!
//! struct Bowl;
//! impl Problem for Bowl {
//!     fn dim(&self) -> usize { 3 }
//!     fn bounds(&self) -> (Vec<f64>, Vec<f64>) { (vec![-5.0; 3], vec![5.0; 3]) }
//!     fn eval(&self, y: &[f64]) -> (f64, f64) {
//!         (y.iter().enumerate().map(|(k, v)| (v - k as f64).powi(2)).sum(), 0.0)
//!     }
//!     fn gradient(&self, y: &[f64]) -> Option<Vec<f64>> {
//!         Some(y.iter().enumerate().map(|(k, v)| 2.0 * (v - k as f64)).collect())
//!     }
//! }
//!
//! let best = minimize(&Bowl, &Settings::default(), &mut |_, _, _| {});
//! assert!(best.objective < 1e-12);
//! for (k, y) in best.y.iter().enumerate() {
//!     assert!((y - k as f64).abs() < 1e-6);
//! }
//! ```
//!
//! Pure functions: no I/O.

// `!(x < limit)` is deliberate throughout: a NaN must fail every acceptance check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
#![allow(clippy::needless_range_loop)]

pub mod error;
pub mod optimize;
pub mod parallel;
pub mod pareto;
pub mod sampling;

pub use error::{Error, Result};
