//! The one error type of the application layer. Every message is the one the user reads:
//! it names the option (`--freq`, `--param`, …), the file or the model it is about, so a
//! front end prints it as is (the CLI after `error: `, Python as a `ValueError`).

use std::fmt;

/// Why a request could not be answered.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// An option's value is outside its grammar or its bounds; `option` is its name as the
    /// CLI spells it (`--freq`), `message` the whole sentence (which names it too).
    Option { option: String, message: String },
    /// The name given is neither a built-in model nor a spec file the reader found.
    NotAModel { given: String, message: String },
    /// The spec could not be loaded or derived (`file:line:column: …`).
    Spec(String),
    /// The model cannot be analysed as asked (too large, ill posed with these parameters,
    /// no equilibrium under gravity, no role or site the command needs).
    Model(String),
    /// The analysis did not give a finite answer, or the runtime refused it.
    Analysis(String),
}

impl Error {
    /// An option error: `option` for programs, `message` (naming it) for people.
    pub fn option(option: &str, message: impl Into<String>) -> Error {
        Error::Option {
            option: option.to_string(),
            message: message.into(),
        }
    }

    /// The option this error is about, if it is about one.
    pub fn option_name(&self) -> Option<&str> {
        match self {
            Error::Option { option, .. } => Some(option),
            _ => None,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Option { message, .. } | Error::NotAModel { message, .. } => {
                f.write_str(message)
            }
            Error::Spec(m) | Error::Model(m) | Error::Analysis(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for Error {}

/// The CLI's commands not yet moved here still speak `Result<_, String>`; `?` converts.
impl From<Error> for String {
    fn from(e: Error) -> String {
        e.to_string()
    }
}

/// Runtime errors (`seatdyn::…`'s own types, or their strings) are analysis errors.
pub(crate) fn analysis(e: impl fmt::Display) -> Error {
    Error::Analysis(e.to_string())
}

pub type Result<T> = std::result::Result<T, Error>;
