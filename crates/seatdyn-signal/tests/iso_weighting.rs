//! The analytic ISO 2631-1 Annex A weightings against the thesis's Table 1.3.
//!
//! Table 1.3 reproduces ISO 2631-1:1997 Tables 3 and 4 (weighting factors at the
//! one-third-octave band centres). Every printed value must agree with the analytic
//! magnitude, except the entries listed in [`KNOWN_MISPRINTS`], which must *disagree*, so
//! that the list cannot silently go stale.
//!
//! Frequency convention: the printed values are the exact filter evaluated at the
//! *nominal* band centres as printed (0.315, 6.3, 63 Hz ...), not at the exact centres
//! 10^(n/10) Hz. At the nominal centres every entry matches to within one unit of its
//! last digit (ISO tabulates 3 significant figures); at the exact centres about half the
//! entries are further off than that, by up to 3 %
//! (`nominal_band_centres_fit_better_than_exact_ones` pins this).

use seatdyn_signal::weighting::Weighting;
use serde::Deserialize;

const TABLES: &str = include_str!("../../../tests/fixtures/tables.yaml");

/// Agreement required between a printed value and the analytic magnitude.
const REL_TOL: f64 = 0.02;
const ABS_TOL: f64 = 0.0005;

/// A Table 1.3 entry that does not match the Annex A filter.
struct Misprint {
    f_hz: f64,
    weighting: Weighting,
    printed: f64,
    /// |H| of the Annex A filter at the nominal band centre, to 4 significant digits.
    analytic: f64,
    reason: &'static str,
}

/// Entries of Table 1.3 that disagree with the Annex A filters (for docs/thesis-errata.md).
const KNOWN_MISPRINTS: [Misprint; 5] = [
    Misprint {
        f_hz: 0.8,
        weighting: Weighting::Wf,
        printed: 0.0630,
        analytic: 0.05301,
        reason: "W_f falls smoothly 0.116 -> 0.0235 around it; the filter gives 0.0530 \
                 (another copy of the ISO table reads 53.0 x1000); likely 0.053 misprinted",
    },
    Misprint {
        f_hz: 10.0,
        weighting: Weighting::Wd,
        printed: 0.2120,
        analytic: 0.2017,
        reason: "copied faithfully from ISO 2631-1 Table 3 (212 x1000), which itself \
                 disagrees with its Annex A filter; above 2 Hz W_d ~ 2/f, so 0.202 between \
                 0.253 (8 Hz) and 0.161 (12.5 Hz)",
    },
    Misprint {
        f_hz: 63.0,
        weighting: Weighting::Wd,
        printed: 0.0205,
        analytic: 0.02951,
        reason: "ISO 2631-1 Table 3 lists 29.5 x1000; 0.0205 is even below the 0.0211 \
                 printed at 80 Hz",
    },
    Misprint {
        f_hz: 100.0,
        weighting: Weighting::Wk,
        printed: 0.0807,
        analytic: 0.08873,
        reason: "ISO 2631-1 Table 3 lists 88.7 x1000 (digit 8 printed as 0)",
    },
    Misprint {
        f_hz: 160.0,
        weighting: Weighting::Wk,
        printed: 0.0205,
        analytic: 0.02847,
        reason: "ISO 2631-1 Table 3 lists 28.5 x1000 (digit 8 printed as 0); breaks the \
                 smooth fall 0.0540 -> 0.0152 of its neighbours",
    },
];

#[derive(Deserialize)]
struct Tables {
    table_1_3: Table13,
}

#[derive(Deserialize)]
struct Table13 {
    rows: Vec<Row>,
}

/// One printed row. The W_* cells are read as text because marked_yaml hands `null`
/// to `Option<f64>` as `Some("null")` (it never produces `None` for a present scalar).
#[derive(Deserialize)]
struct Row {
    f_hz: f64,
    #[serde(rename = "W_k")]
    w_k: String,
    #[serde(rename = "W_d")]
    w_d: String,
    #[serde(rename = "W_f")]
    w_f: String,
    #[serde(rename = "W_c")]
    w_c: String,
    #[serde(rename = "W_e")]
    w_e: String,
    #[serde(rename = "W_j")]
    w_j: String,
    note: Option<String>,
}

impl Row {
    /// The printed value for `w`, `None` where the print is blank (`null`).
    fn value(&self, w: Weighting) -> Option<f64> {
        let cell = match w {
            Weighting::Wk => &self.w_k,
            Weighting::Wd => &self.w_d,
            Weighting::Wf => &self.w_f,
            Weighting::Wc => &self.w_c,
            Weighting::We => &self.w_e,
            Weighting::Wj => &self.w_j,
        };
        match cell.trim() {
            "null" | "~" | "" => None,
            s => Some(s.parse().unwrap_or_else(|e| panic!("cell {s:?}: {e}"))),
        }
    }
}

fn rows() -> Vec<Row> {
    let tables: Tables = marked_yaml::from_yaml(0, TABLES).expect("tables.yaml parses");
    tables.table_1_3.rows
}

fn misprint(f_hz: f64, w: Weighting) -> Option<&'static Misprint> {
    KNOWN_MISPRINTS
        .iter()
        .find(|m| m.weighting == w && (m.f_hz - f_hz).abs() < 1e-9)
}

fn agrees(printed: f64, analytic: f64) -> bool {
    let diff = (printed - analytic).abs();
    diff <= ABS_TOL || diff <= REL_TOL * analytic.abs()
}

#[test]
fn table_shape_is_as_printed() {
    let rows = rows();
    assert_eq!(rows.len(), 37, "0.1 Hz to 400 Hz in one-third octaves");
    assert_eq!(rows[0].f_hz, 0.1);
    assert_eq!(rows[36].f_hz, 400.0);
    for r in &rows {
        for w in Weighting::ALL {
            let blank = r.value(w).is_none();
            assert_eq!(
                blank,
                w == Weighting::Wf && r.f_hz > 4.0,
                "{} at {} Hz",
                w.name(),
                r.f_hz
            );
        }
    }
}

#[test]
fn table_1_3_matches_annex_a_filters() {
    let mut problems = Vec::new();
    let mut seen = 0;
    for r in rows() {
        for w in Weighting::ALL {
            let Some(printed) = r.value(w) else { continue };
            let analytic = w.magnitude(r.f_hz);
            let at = format!(
                "{} at {} Hz: printed {printed}, analytic {analytic:.5}",
                w.name(),
                r.f_hz
            );
            match misprint(r.f_hz, w) {
                None if !agrees(printed, analytic) => problems.push(format!("disagrees: {at}")),
                None => {}
                Some(m) => {
                    seen += 1;
                    if printed != m.printed {
                        problems.push(format!("misprint list has {}: {at}", m.printed));
                    }
                    if (analytic - m.analytic).abs() > 5e-4 * m.analytic {
                        problems.push(format!("misprint list has analytic {}: {at}", m.analytic));
                    }
                    if agrees(printed, analytic) {
                        problems.push(format!(
                            "listed as misprint but agrees ({}): {at}",
                            m.reason
                        ));
                    }
                }
            }
        }
    }
    assert_eq!(
        seen,
        KNOWN_MISPRINTS.len(),
        "every listed misprint is in the table"
    );
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// The fixture's notes flag suspected typos as "W_x: ... typo ..."; each must be listed.
#[test]
fn fixture_typo_notes_are_listed() {
    for r in rows() {
        let Some(note) = r.note.as_deref() else {
            continue;
        };
        if !note.contains("typo") {
            continue;
        }
        let (name, _) = note.split_once(':').expect("note starts with 'W_x:'");
        let w = Weighting::from_name(name).unwrap_or_else(|| panic!("weighting in {note:?}"));
        assert!(
            misprint(r.f_hz, w).is_some(),
            "{} at {} Hz: {note}",
            w.name(),
            r.f_hz
        );
    }
}

/// One unit in the last significant place: ISO tabulates 3 significant digits (x1000)
/// and the thesis prints 4 decimals, so a correct entry is within the coarser of the two
/// (a full unit, not half: a few ISO entries sit exactly on a rounding boundary, e.g.
/// W_k at 1.25 Hz = 0.48455 printed 0.484).
fn last_place_unit(printed: f64) -> f64 {
    let three_sig = 10f64.powf(printed.abs().log10().floor() - 2.0);
    three_sig.max(0.0001) * (1.0 + 1e-9)
}

#[test]
fn nominal_band_centres_fit_better_than_exact_ones() {
    let (mut nominal_off, mut exact_off, mut n) = (Vec::new(), Vec::new(), 0);
    for r in rows() {
        let band = (10.0 * r.f_hz.log10()).round();
        let f_exact = 10f64.powf(band / 10.0);
        for w in Weighting::ALL {
            let Some(printed) = r.value(w) else { continue };
            if misprint(r.f_hz, w).is_some() {
                continue;
            }
            n += 1;
            let unit = last_place_unit(printed);
            for (f, off) in [(r.f_hz, &mut nominal_off), (f_exact, &mut exact_off)] {
                let analytic = w.magnitude(f);
                if (printed - analytic).abs() > unit {
                    off.push(format!(
                        "{} at {} Hz: printed {printed}, |H({f:.4})| = {analytic:.5}",
                        w.name(),
                        r.f_hz
                    ));
                }
            }
        }
    }
    assert!(n > 190, "{n} entries compared");
    // At the nominal centres every entry is the filter value to within its last digit ...
    assert!(nominal_off.is_empty(), "{}", nominal_off.join("\n"));
    // ... while at the exact centres 10^(n/10) a large share is not.
    assert!(
        exact_off.len() > n / 4,
        "only {} of {n} off at exact centres",
        exact_off.len()
    );
}
