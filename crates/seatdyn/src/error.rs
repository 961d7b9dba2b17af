//! The runtime's error is the signal crate's [`Error`](seatdyn_signal::Error), re-exported:
//! an analysis of a model and the weighting of its response fail in the same two ways
//! (an input outside what the computation is defined for, or numerics that fail on valid
//! input), so `?` carries either through unchanged and every caller matches one type.

pub use seatdyn_signal::error::{Error, Result};
