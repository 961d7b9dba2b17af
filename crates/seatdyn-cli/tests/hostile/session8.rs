//! Findings of the session-8 hostile-input probe that are not about `simulate`'s input
//! (those are in `simulate_input.rs`, the PSD tables in `psd_tables.rs`).

use super::refused;

/// A list that names one thing twice is refused: two CSV columns under one header, the
/// same person's test twice, one occupant weighted double in the robust mean.
#[test]
fn a_list_naming_one_thing_twice_is_refused() {
    refused(
        &["frf", "case3-21", "--dofs", "z4,x1,z4", "--csv"],
        "--dofs z4,x1,z4: `z4` is listed twice",
    );
    refused(
        &[
            "seat-test",
            "case3-21",
            "--class",
            "EM6",
            "--persons",
            "55,98,55",
        ],
        "--persons 55,98,55: 55 kg is listed twice",
    );
    refused(
        &[
            "optimize",
            "case3-21",
            "--occupants",
            "p5,p95,p5",
            "--generations",
            "2",
        ],
        "--occupants p5,p95,p5: `p5` is listed twice",
    );
}

/// `optimize --unconstrained --limit …` checked no limit and said nothing (`sweep` refused
/// it); both refuse it now, in the one limits function they share.
#[test]
fn a_limit_with_unconstrained_is_refused_by_both_design_commands() {
    for cmd in ["optimize", "sweep"] {
        refused(
            &[
                cmd,
                "case3-21",
                "--unconstrained",
                "--limit",
                "suspension.sv1:static_m=0.05",
            ],
            "--limit: no limits are checked with --unconstrained",
        );
    }
}
