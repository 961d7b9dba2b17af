//! Application results as Python objects.

use pyo3::prelude::*;
use pyo3::types::PyDict;

/// An application result as a Python dict by its `Serialize` — the one the CLI writes its
/// `--json` with, so the dict has the JSON's keys, in its order, by construction (no hand
/// transcription per key to fall behind a new one).
pub fn to_py<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyDict>> {
    let o = pythonize::pythonize(py, v)?;
    Ok(o.cast_into::<PyDict>()?)
}
