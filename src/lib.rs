//! Helpers shared by the workspace-level acceptance tests in `tests/`.
//!
//! The tests read the committed specs under `model-spec/` (so editing a coordinate changes
//! what they check) and fixtures under `tests/fixtures/` (copies of the transcribed thesis
//! data); nothing outside the repository.

pub mod chain;
pub mod fixture_diff;

use seatdyn_derive::Derived;
use std::path::{Path, PathBuf};

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every shipped model spec, relative to the root.
pub fn shipped_specs() -> Vec<PathBuf> {
    seatdyn_codegen::model_specs(&root()).expect("model-spec/models is readable")
}

/// Load and derive a spec (path relative to the root), panicking with the error text.
pub fn derive_spec(rel: &Path) -> Derived {
    seatdyn_codegen::load(&root(), rel).unwrap_or_else(|e| panic!("{e}"))
}

/// Load a spec (relative to the root) without deriving it.
pub fn resolve_spec(rel: &Path) -> seatdyn_spec::ResolvedModel {
    seatdyn_spec::load_model(root().join(rel)).unwrap_or_else(|e| panic!("{e}"))
}

/// Read a fixture file.
pub fn fixture(name: &str) -> String {
    std::fs::read_to_string(root().join("tests/fixtures").join(name))
        .unwrap_or_else(|e| panic!("fixture {name}: {e}"))
}

/// Largest absolute entry of a matrix (scale for relative comparisons).
pub fn max_abs(m: &nalgebra::DMatrix<f64>) -> f64 {
    m.iter().fold(0.0_f64, |a, x| a.max(x.abs()))
}

/// The default report as `seatdyn report` builds it, with the vehicle models read from the
/// repository's specs (the CLI reads the same files, embedded).
pub fn default_report() -> Vec<seatdyn_report::Document> {
    let root = root();
    let read = |p: &Path| std::fs::read_to_string(root.join(p));
    let on_quarter_car = |name: &str| {
        let model = seatdyn_spec::load_model_composed(
            Path::new(&format!("model-spec/models/{name}.yaml")),
            &[PathBuf::from("model-spec/vehicles/quarter-car.yaml")],
            &read,
        )
        .map_err(|e| e.to_string())?;
        Ok(seatdyn_derive::derive(&model)
            .map_err(|e| e.to_string())?
            .description)
    };
    let model_spec = |path: &str| {
        let model =
            seatdyn_spec::load_model_with(Path::new(path), &read).map_err(|e| e.to_string())?;
        Ok(seatdyn_derive::derive(&model)
            .map_err(|e| e.to_string())?
            .description)
    };
    seatdyn_report::build(&seatdyn_report::Inputs {
        on_quarter_car: &on_quarter_car,
        model_spec: &model_spec,
        progress: &|_| {},
        provenance: "seatdyn (acceptance tests)",
    })
    .unwrap_or_else(|e| panic!("report: {e}"))
}
