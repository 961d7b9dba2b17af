//! Architecture invariant (d): the default thesis report reproduces the thesis's
//! convention. Every table and figure CSV of the default report matches its reviewed copy in
//! `tests/fixtures/report-expected/`: transcribed thesis values and text to the letter,
//! every computed number within 1e-12 relative (1e-15 absolute) — see
//! `seatdyn_suite::fixture_diff` — and the report writes exactly the files it lists.
//!
//! A deliberate change of the report's content re-records the fixtures with
//! `cargo xtask bless` (which runs this test with `SEATDYN_BLESS=1`) and prints, per file,
//! how many numbers moved and by how much; review the fixture diff.

use seatdyn_suite::fixture_diff::compare;
use seatdyn_suite::{default_report, root};
use std::collections::BTreeSet;

const EXPECTED: &str = "tests/fixtures/report-expected";

#[test]
fn default_report_tables_and_figure_data_are_unchanged() {
    let docs = default_report();

    let written: Vec<&str> = docs.iter().map(|d| d.path.as_str()).collect();
    assert_eq!(
        written,
        seatdyn_report::files(),
        "the report writes other files than `seatdyn report --list-files` lists"
    );

    let bless = std::env::var_os("SEATDYN_BLESS").is_some();
    let dir = root().join(EXPECTED);
    let mut failures = Vec::new();
    let mut moved = Vec::new();
    let mut csvs = BTreeSet::new();
    for d in docs.iter().filter(|d| d.path.ends_with(".csv")) {
        csvs.insert(d.path.clone());
        let path = dir.join(&d.path);
        let actual = String::from_utf8(d.contents.clone()).expect("CSV is UTF-8");
        // Spreadsheets misread non-ASCII CSV without a byte-order mark: plain ASCII only.
        assert!(actual.is_ascii(), "{} is not plain ASCII", d.path);
        match std::fs::read_to_string(&path) {
            Ok(expected) => {
                let diff = compare(&expected, &actual);
                if !diff.identical() {
                    moved.push(format!("{}: {}", d.path, diff.summary()));
                }
                if !diff.holds() {
                    failures.push(format!("{}: {}", d.path, diff.summary()));
                }
            }
            Err(_) => {
                moved.push(format!("{}: new", d.path));
                failures.push(format!("{} is new (no expected copy)", d.path));
            }
        }
        if bless {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &actual).unwrap();
        }
    }
    for sub in ["tables", "figures"] {
        for e in std::fs::read_dir(dir.join(sub)).unwrap().flatten() {
            let rel = format!("{sub}/{}", e.file_name().to_string_lossy());
            if !csvs.contains(&rel) {
                moved.push(format!("{rel}: no longer written"));
                failures.push(format!("{rel} is expected but no longer written"));
                if bless {
                    std::fs::remove_file(e.path()).unwrap();
                }
            }
        }
    }
    if bless {
        println!("re-recorded {} fixture(s) in {EXPECTED}", csvs.len());
        for m in &moved {
            println!("  {m}");
        }
        if moved.is_empty() {
            println!("  nothing moved");
        }
        return;
    }
    assert!(
        failures.is_empty(),
        "the report's numbers changed beyond 1e-12 relative (if deliberate: `cargo xtask \
         bless`, and review the fixture diff):\n{}",
        failures.join("\n")
    );
}
