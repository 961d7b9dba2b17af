//! Running the `seatdyn` binary from the repository root, for the CLI tests.
#![allow(dead_code)] // each test file uses its own subset

use serde_json::Value;
use std::path::Path;
use std::process::Command;

/// Runs the binary with `args`: (success, stdout, stderr).
pub fn seatdyn(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_seatdyn"))
        .args(args)
        .current_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("../.."))
        .output()
        .expect("runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Runs the binary and parses its stdout as JSON, failing the test on error.
pub fn json(args: &[&str]) -> Value {
    let (ok, out, err) = seatdyn(args);
    assert!(ok, "seatdyn {args:?} failed: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}): {out}"))
}
