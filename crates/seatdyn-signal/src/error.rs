//! The error of signal work and of the runtime's analyses: what kind of failure it is, in
//! the user's words.
//!
//! `seatdyn` re-exports this type as `seatdyn::Error`: an analysis of a model and the
//! weighting of its response fail in the same two ways, so `?` carries a signal error
//! through an analysis unchanged and callers match one type.
//!
//! Analyses refuse what they cannot compute instead of returning NaN: settings outside the
//! range a computation is defined for are [`Error::Invalid`], failures of the numerics on
//! valid input (a singular matrix, a series that does not converge) are
//! [`Error::Numerical`]. The message is the one shown to the user; callers that only report
//! it can turn the error into a `String`.

use std::fmt;

#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// An input or setting outside what the computation is defined for.
    Invalid(String),
    /// The numerics failed on valid input.
    Numerical(String),
}

impl Error {
    pub fn message(&self) -> &str {
        match self {
            Error::Invalid(m) | Error::Numerical(m) => m,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}

impl std::error::Error for Error {}

impl From<String> for Error {
    fn from(m: String) -> Self {
        Error::Invalid(m)
    }
}

impl From<&str> for Error {
    fn from(m: &str) -> Self {
        Error::Invalid(m.to_string())
    }
}

impl From<Error> for String {
    fn from(e: Error) -> Self {
        e.message().to_string()
    }
}

/// The result type of signal work and of the runtime.
pub type Result<T> = std::result::Result<T, Error>;
