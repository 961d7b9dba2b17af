//! Ride on a real road: random floor or road input, ISO 2631-1 evaluation.
//!
//! Frequency domain: response PSDs `S_y(f) = |H_x(f)|² S_x0(f) + |H_z(f)|² S_z0(f)` for
//! independent fore-aft and vertical inputs, weighted r.m.s. `a_w² = ∫ |W(f)|² S_a(f) df`
//! (ISO 2631-1 / thesis eq. 1.3), vibration total values and absorbed power
//! `P = Σ c ∫ ω² S_Δ(f) df`. Time domain: the state space discretised exactly for inputs
//! linear over each step (first-order hold, one matrix exponential of an augmented matrix;
//! the system is stiff, with poles down to about −3300 s⁻¹), then the digital ISO
//! weightings and the clause 6 metrics.
//!
//! Measurement locations are the spec's tagged sites (`seat_pan`, `backrest`, `feet`): the
//! material point each site names, so a seat written only in YAML gets the same channels.
//!
//! # Example
//!
//! The seat-pan weighted acceleration on an ISO 8608 class C road at 60 km/h, with the floor
//! moving as the road (no vehicle):
//!
//! ```
//! use seatdyn::ride::{random_grid, spectrum, RandomInput};
//! use seatdyn::road::{RoadClass, RoadPsd};
//!
//! let d = seatdyn_models::case3_21::description();
//! let road = RoadPsd::class(RoadClass::parse("C").unwrap());
//! let (z, x) = (|f: f64| road.temporal(f, 60.0 / 3.6), |_: f64| 0.0);
//! let r = spectrum(&d, &d.defaults(), &RandomInput { x0: &x, z0: &z }, &random_grid(400)).unwrap();
//! let seat_z = r.channels.iter().position(|c| c.name == "seat.z").unwrap();
//! assert!(r.a_w[seat_z] > 0.0);
//! // SEAT: the suspended seat isolates vertically.
//! assert!(r.seat_value_percent()[1].unwrap() < 100.0);
//! ```
//!
//! The folder by concern: `channel` (where ISO 2631-1 measures, from the spec's sites),
//! `spectrum` (the frequency domain), `time` (the first-order-hold simulation) and
//! [`wheels`] (several wheels on one road track, delayed by the wheelbase).

mod channel;
mod spectrum;
mod time;
pub mod wheels;

pub use crate::power::spectral_power::wheel_delays;
pub use channel::{channels, Channel, Motion, RideError};
pub use spectrum::{random_grid, seat_values, spectrum, RandomInput, RideSpectrum};
pub use time::{weight_history, History, Simulator};
pub use wheels::road_spectrum;
