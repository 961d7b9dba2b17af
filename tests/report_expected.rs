//! Architecture invariant (d): the default thesis report reproduces the thesis's
//! convention bit for bit. Every table and figure CSV of the default report equals the
//! copy recorded in `tests/fixtures/report-expected/` (recorded before the report moved
//! into its own crate), and the report writes exactly the files it lists.
//!
//! A deliberate change of the report's content updates the fixtures with
//! `SEATDYN_BLESS=1 cargo test --release --test report_expected`, and the diff shows
//! every number that changed.

use seatdyn_suite::{default_report, root};
use std::collections::BTreeSet;

const EXPECTED: &str = "tests/fixtures/report-expected";

fn first_difference(expected: &str, actual: &str) -> String {
    for (i, (e, a)) in expected.lines().zip(actual.lines()).enumerate() {
        if e != a {
            return format!("line {}:\n  expected {e}\n  actual   {a}", i + 1);
        }
    }
    format!(
        "{} lines expected, {} written",
        expected.lines().count(),
        actual.lines().count()
    )
}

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
    let mut csvs = BTreeSet::new();
    for d in docs.iter().filter(|d| d.path.ends_with(".csv")) {
        csvs.insert(d.path.clone());
        let path = dir.join(&d.path);
        let actual = String::from_utf8(d.contents.clone()).expect("CSV is UTF-8");
        // Spreadsheets misread non-ASCII CSV without a byte-order mark: plain ASCII only.
        assert!(actual.is_ascii(), "{} is not plain ASCII", d.path);
        if bless {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &actual).unwrap();
            continue;
        }
        match std::fs::read_to_string(&path) {
            Ok(expected) if expected == actual => {}
            Ok(expected) => failures.push(format!(
                "{} differs, {}",
                d.path,
                first_difference(&expected, &actual)
            )),
            Err(_) => failures.push(format!("{} is new (no expected copy)", d.path)),
        }
    }
    for sub in ["tables", "figures"] {
        for e in std::fs::read_dir(dir.join(sub)).unwrap().flatten() {
            let rel = format!("{sub}/{}", e.file_name().to_string_lossy());
            if !csvs.contains(&rel) {
                if bless {
                    std::fs::remove_file(e.path()).unwrap();
                } else {
                    failures.push(format!("{rel} is expected but no longer written"));
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "the report's numbers changed (if deliberate: SEATDYN_BLESS=1 cargo test --release \
         --test report_expected, and review the fixture diff):\n{}",
        failures.join("\n")
    );
}
