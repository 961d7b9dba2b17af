//! The design crate's error: a plan or setting that cannot be drawn.
//!
//! One kind only: the optimiser itself cannot fail on valid settings (an infeasible or
//! non-finite objective is ranked by Deb's rules, not refused), so what can go wrong is the
//! request. The message is the one shown to the user.

use std::fmt;

#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A plan or setting outside what can be drawn (too many points, too many Sobol
    /// dimensions).
    Invalid(String),
}

impl Error {
    pub fn message(&self) -> &str {
        match self {
            Error::Invalid(m) => m,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}

impl std::error::Error for Error {}

/// Callers that only report the message (the CLI) turn the error into it with `?`.
impl From<Error> for String {
    fn from(e: Error) -> Self {
        e.message().to_string()
    }
}

/// The design crate's result type.
pub type Result<T> = std::result::Result<T, Error>;
