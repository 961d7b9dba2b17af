//! The CLI's end-to-end tests, one test binary (issue 26, the suite's wall time): each file
//! of `tests/` runs the `seatdyn` binary as a user would and is a module here, so the tests
//! link once instead of once per file and the harness spreads all of them over both cores.
//! Run one file's tests by its module path: `cargo test --release -p seatdyn-cli --test
//! end_to_end -- export::` (the tools' exports) or `-- hostile::`.
//!
//! `autotests = false` in this crate's Cargo.toml: a file of `tests/` not listed below would
//! never run, so [`every_file_of_tests_is_a_module_here`] holds the list.

mod common;

mod cli;
mod csv;
mod design_space;
mod engineer_outputs;
mod every_model;
mod export;
mod grammar;
mod gravity;
mod hostile;
mod json_doc;
mod named_inputs;
mod psd_tables;
mod readme_tour;
mod seat_test;
mod simulate_input;
mod sweep;
mod tf;

/// Every `tests/*.rs` file but this one is a `mod` of this binary, and no `tests/*/main.rs`
/// waits to be found (with `autotests = false` cargo no longer finds either by itself).
#[test]
fn every_file_of_tests_is_a_module_here() {
    let this = include_str!("end_to_end.rs");
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let mut missing = Vec::new();
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let Some(stem) = path.file_stem().and_then(|s| s.to_str()) else {
            continue;
        };
        // A folder with a `main.rs` was a test target of its own before `autotests = false`.
        if path.join("main.rs").is_file() {
            missing.push(format!("{stem}/main.rs"));
        }
        if path.extension().is_some_and(|e| e == "rs")
            && stem != "end_to_end"
            && !this.lines().any(|l| l == format!("mod {stem};"))
        {
            missing.push(stem.to_string());
        }
    }
    assert!(
        missing.is_empty(),
        "files of tests/ that never run (add `mod NAME;` to tests/end_to_end.rs): {missing:?}"
    );
}
