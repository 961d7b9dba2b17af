//! The workspace's acceptance tests, one test binary (issue 26, the suite's wall time): each
//! file of `tests/` is a module here, so the suite links once instead of once per file, and
//! the harness spreads every file's tests over both cores instead of running the files one
//! after another with a core idle behind each file's longest test. Run one file's tests by
//! its module path: `cargo test --release --test acceptance -- report_expected::`.
//!
//! `autotests = false` in the root Cargo.toml: a file of `tests/` that is not listed below
//! would not run at all, so [`every_file_of_tests_is_a_module_here`] holds the list — this
//! binary's and the CLI's (`crates/seatdyn-cli/tests/end_to_end.rs`).

mod architecture;
mod biodynamics;
mod codegen_edit;
mod generated_models;
mod hostile_numerics;
mod house_rules;
mod invalid_specs;
mod invariants;
mod joints;
mod joints_finite_motion;
mod large_chain;
mod large_modes;
mod layering;
mod literature_occupants;
mod msrv;
mod named_inputs;
mod no_names;
mod nonlinear_check;
mod nonlinear_time;
mod optimisation;
mod properties;
mod report_design_space;
mod report_expected;
mod ride;
mod robust_roads;
mod runtime;
mod seat_test;
mod spec_mutation;
mod spec_reuse;
mod spectral_power;
mod statics;
mod thesis_case3;
mod transfer;

/// The two test folders with `autotests = false` and the one file each that lists them.
const HARNESSES: [(&str, &str); 2] = [
    ("tests", "acceptance"),
    ("crates/seatdyn-cli/tests", "end_to_end"),
];

/// In each of [`HARNESSES`], every `*.rs` file but the harness is a `mod` of the harness,
/// and no `*/main.rs` waits to be found (with `autotests = false` cargo no longer finds
/// either by itself).
#[test]
fn every_file_of_tests_is_a_module_here() {
    let mut missing = Vec::new();
    for (folder, harness) in HARNESSES {
        let dir = seatdyn_suite::root().join(folder);
        let this = std::fs::read_to_string(dir.join(format!("{harness}.rs"))).unwrap();
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let Some(stem) = path.file_stem().and_then(|s| s.to_str()) else {
                continue;
            };
            // A folder with a `main.rs` was a test target of its own before `autotests = false`.
            if path.join("main.rs").is_file() {
                missing.push(format!("{folder}/{stem}/main.rs"));
            }
            if path.extension().is_some_and(|e| e == "rs")
                && stem != harness
                && !this.lines().any(|l| l == format!("mod {stem};"))
            {
                missing.push(format!(
                    "{folder}/{stem}.rs (add `mod {stem};` to {harness}.rs)"
                ));
            }
        }
    }
    assert!(missing.is_empty(), "test files that never run: {missing:?}");
}
