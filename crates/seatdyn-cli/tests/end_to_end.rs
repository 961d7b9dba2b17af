//! The CLI's end-to-end tests, one test binary (issue 26, the suite's wall time): each file
//! of `tests/` runs the `seatdyn` binary as a user would and is a module here, so the tests
//! link once instead of once per file and the harness spreads all of them over both cores.
//! Run one file's tests by its module path: `cargo test --release -p seatdyn-cli --test
//! end_to_end -- export::` (the tools' exports) or `-- hostile::`.
//!
//! `autotests = false` in this crate's Cargo.toml: a file of `tests/` not listed below would
//! never run, so the workspace's `tests/acceptance.rs::every_file_of_tests_is_a_module_here`
//! holds the list.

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
