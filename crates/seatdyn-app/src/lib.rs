//! seatdyn's application layer (the rust-analyzer `ide` pattern): one module per command,
//! each a plain request (validated here: the option grammars and bounds) and a result that
//! derives `serde::Serialize`. The CLI turns clap arguments into requests and results into
//! JSON, CSV or text; the Python package turns keywords into the same requests and results
//! into dicts and numpy arrays. So both front ends give the same numbers from the same code.
//!
//! No I/O here: a model is resolved by [`Session::load`] through the front end's `read`
//! callback, diagnostics are returned (not printed), and no format is chosen (no JSON).

// `!(x > 0.0)` is deliberate in the bounds: NaN must be rejected (as in the CLI).
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bounds;
pub mod error;
pub mod excitation;
pub mod grid;
pub mod named;
pub mod options;
pub mod session;
pub mod specs;

// Commands: one module each, a request and a `Serialize` result (the architecture test
// checks each has a CLI subcommand and a docs/json.md section).
pub mod bio;
pub mod compare;
pub mod export;
pub mod fit;
pub mod frf;
pub mod iso2631;
pub mod matrices;
pub mod models;
pub mod modes;
pub mod optimize;
pub mod power;
pub mod ride;
pub mod seat_test;
pub mod simulate;
pub mod statics;
pub mod sweep;
pub mod tf;

pub use error::{Error, Result};
pub use named::Named;
pub use session::{Diagnostic, LoadRequest, Progress, Session, Vehicle};
