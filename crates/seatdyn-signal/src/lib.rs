//! Vibration signals without a model: what ISO 2631-1 and ISO 8608 say about a sampled
//! acceleration or a road, whatever produced it.
//!
//! A leaf of the workspace (no other seatdyn crate): the runtime (`seatdyn`) weights the
//! responses of its models with it and re-exports every module under its old path
//! (`seatdyn::iso2631`, `seatdyn::road`, …), and a measured record is evaluated here
//! without any model at all.
//!
//! - [`weighting`]: ISO 2631-1 Annex A frequency weightings as transfer functions;
//! - [`digital`]: the same weightings as digital filters (ISO 8041), for sampled histories;
//! - [`metrics`]: time-domain metrics of a weighted history (r.m.s., VDV, MTVV, crest
//!   factor, ISO 2631-1 clause 6);
//! - [`iso2631`]: ISO 2631-1 evaluation rules (comfort, health caution zone) and the EU
//!   2002/44/EC values;
//! - [`record`]: ISO 2631-1 evaluation of a measured acceleration record, and
//!   [`record_csv`] its CSV text (the caller reads the file);
//! - [`road`]: ISO 8608 road PSDs and seeded synthetic profiles;
//! - [`conditioning`]: double integration of a measured record and log-log PSD tables;
//! - [`error`]: the one error type, shared with the runtime.
//!
//! The weighted r.m.s. of a 4 Hz sine of 1 m/s² amplitude on the seat (`W_k`, vertical):
//! its r.m.s. is `1/√2`, and Annex A's product `H_h·H_l·H_t·H_s` for `W_k` (f₁ = 0.4,
//! f₂ = 100, f₃ = f₄ = 12.5 Hz, Q₄ = 0.63, f₅ = 2.37, Q₅ = 0.91, f₆ = 3.35 Hz, Q₆ = 0.91),
//! evaluated by hand at `p = j·2π·4`, has magnitude 0.967 (ISO 2631-1 Table 3 prints 967 ×
//! 10⁻³ for the 4 Hz band), so `a_w = 0.967/√2 = 0.684 m/s²`.
//! The digital filter (bilinear, pre-warped) matches it to well under 1 %:
//!
//! ```
//! use seatdyn_signal::{digital::DigitalWeighting, metrics, weighting::Weighting};
//!
//! let fs = 1000.0;
//! let a: Vec<f64> = (0..20_000)
//!     .map(|i| (2.0 * std::f64::consts::PI * 4.0 * i as f64 / fs).sin())
//!     .collect();
//! let mut w_k = DigitalWeighting::new(Weighting::Wk, fs).unwrap();
//! let weighted = w_k.filter_slice(&a);
//! // Skip the first two seconds, while the filter settles.
//! let a_w = metrics::rms(&weighted[2000..]);
//! let by_hand = 0.967 / 2f64.sqrt();
//! assert!((a_w - by_hand).abs() / by_hand < 0.005, "{a_w}");
//! ```
//!
//! Pure functions: no I/O.

// `!(x < limit)` is deliberate throughout: a NaN must fail every acceptance check.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
#![allow(clippy::needless_range_loop)]

pub mod conditioning;
pub mod digital;
pub mod error;
pub mod fft;
pub mod iso2631;
pub mod metrics;
pub mod record;
pub mod record_csv;
pub mod road;
pub mod weighting;

pub use error::{Error, Result};

/// Standard gravity `g_n` (m/s²), exact by definition (3rd CGPM, 1901; ISO 80000-3): the
/// one value of the workspace, for records given in g, the weight of a model under
/// gravity and the static sag of a seat. The runtime re-exports it as
/// `seatdyn::STANDARD_GRAVITY`.
pub const STANDARD_GRAVITY: f64 = 9.80665;
