//! Errors as Python reads them: a `ValueError` with the application layer's message, the
//! option named as the keyword instead of the CLI's flag.

use pyo3::exceptions::PyValueError;
use pyo3::PyErr;

/// A `ValueError` with `msg`.
pub(crate) fn err(msg: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(msg.to_string())
}

/// An application-layer error as Python reads it: the option named as the keyword
/// (`freq_hz`, `input`, `dampers`, a parameter) instead of the CLI's flag.
pub(crate) fn app_err(e: seatdyn_app::Error) -> PyErr {
    err(app_msg(e))
}

/// [`app_err`]'s message.
pub(crate) fn app_msg(e: seatdyn_app::Error) -> String {
    let m = e.to_string();
    match e.option_name() {
        Some("--param") => m
            .replacen("--param: ", "", 1)
            .replacen("--param ", "parameter ", 1),
        Some("--freq") => m.replacen("--freq", "freq_hz", 1),
        Some(o) => m.replacen(o, &o.trim_start_matches('-').replace('-', "_"), 1),
        None => m,
    }
}
