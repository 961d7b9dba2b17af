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
use std::sync::OnceLock;

const EXPECTED: &str = "tests/fixtures/report-expected";

/// The default report, built once for every test of this file.
fn report() -> &'static [seatdyn_report::Document] {
    static DOCS: OnceLock<Vec<seatdyn_report::Document>> = OnceLock::new();
    DOCS.get_or_init(default_report)
}

#[test]
fn default_report_tables_and_figure_data_are_unchanged() {
    let docs = report();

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

/// Appended to a copy of `index.html`: measures, in the browser's layout, every table that
/// is wider than the column it stands in, and finds text that leaks markup (a raw backtick)
/// or an internal id; prints the findings as JSON into the DOM for `--dump-dom`.
const CHECK_SCRIPT: &str = r#"<script>
window.addEventListener('load', () => {
  const wide = [];
  for (const t of document.querySelectorAll('table')) {
    const box = t.closest('section') || document.body;
    if (t.getBoundingClientRect().width > box.clientWidth + 1) wide.push(t.id);
  }
  const text = document.body.innerText;
  const leaks = [];
  if (text.includes('`')) leaks.push('raw backtick');
  const id = text.match(/(Table|Figure) (table|fig)-[a-z0-9-]+/);
  if (id) leaks.push(id[0]);
  const sections = document.querySelectorAll('section').length;
  const out = document.createElement('pre');
  out.id = 'seatdyn-check';
  out.textContent = JSON.stringify({wide, leaks, sections});
  document.body.appendChild(out);
});
</script>"#;

fn chromium(args: &[&str]) -> std::process::Output {
    std::process::Command::new("chromium")
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            "--window-size=1200,2400",
        ])
        .args(args)
        .output()
        .unwrap_or_else(|e| {
            panic!(
                "headless Chromium is needed to check the report's layout ({e}): \
                 apt-get install chromium"
            )
        })
}

/// The report's HTML as a reader sees it, laid out by headless Chromium: no table wider than
/// its column, no raw markdown backtick or internal id in the text, every section there; a
/// screenshot of every section goes to `target/report-screenshots/` for review.
#[test]
fn report_pages_lay_out_in_chromium_without_overflow_or_leaks() {
    let docs = report();
    let html = docs
        .iter()
        .find(|d| d.path == "index.html")
        .map(|d| String::from_utf8(d.contents.clone()).unwrap())
        .unwrap();
    let dir = std::env::temp_dir().join(format!("seatdyn-report-html-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let page = dir.join("check.html");
    std::fs::write(
        &page,
        html.replace("</body>", &format!("{CHECK_SCRIPT}</body>")),
    )
    .unwrap();
    let url = format!("file://{}", page.display());
    let out = chromium(&["--virtual-time-budget=5000", "--dump-dom", &url]);
    let dom = String::from_utf8_lossy(&out.stdout);
    let start = dom
        .find("<pre id=\"seatdyn-check\">")
        .unwrap_or_else(|| panic!("no check result: {}", String::from_utf8_lossy(&out.stderr)));
    let json = &dom[start + "<pre id=\"seatdyn-check\">".len()..];
    let json = json[..json.find("</pre>").unwrap()].replace("&quot;", "\"");
    let r: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(
        r["wide"],
        serde_json::json!([]),
        "tables wider than their column"
    );
    assert_eq!(
        r["leaks"],
        serde_json::json!([]),
        "markup or ids in the text"
    );
    let anchors: Vec<&str> = seatdyn_report::sections::SECTIONS
        .iter()
        .map(|s| s.anchor)
        .collect();
    assert_eq!(r["sections"], anchors.len());

    let shots = root().join("target/report-screenshots");
    std::fs::create_dir_all(&shots).unwrap();
    for a in anchors {
        let one = dir.join(format!("{a}.html"));
        let style =
            format!("<style>section,nav{{display:none}}section#{a}{{display:block}}</style>");
        std::fs::write(&one, html.replace("</head>", &format!("{style}</head>"))).unwrap();
        let png = shots.join(format!("{a}.png"));
        let arg = format!("--screenshot={}", png.display());
        chromium(&[&arg, &format!("file://{}", one.display())]);
        assert!(
            std::fs::metadata(&png).is_ok_and(|m| m.len() > 1000),
            "no screenshot of section {a}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Each legend entry of a line chart: the series' name and the style it is drawn in.
fn legend_styles(svg: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for legend in svg.split("<g class=\"legend\">").skip(1) {
        let legend = legend.split("</g>").next().unwrap_or("");
        let mut style = None;
        for line in legend.lines() {
            if let Some(rest) = line.strip_prefix("<path d=\"M") {
                // The line sample comes first; the marker drawn over it is skipped.
                if let (None, Some((_, s))) = (&style, rest.split_once("\" fill=\"none\" ")) {
                    style = Some(s.trim_end_matches("/>").to_string());
                }
            } else if let (Some(s), Some(start)) = (style.take(), line.find('>')) {
                if line.starts_with("<text") {
                    let name = line[start + 1..].trim_end_matches("</text>");
                    let name = name.replace("&amp;", "&");
                    out.push((name, s));
                } else {
                    style = Some(s);
                }
            }
        }
    }
    out
}

/// One thing keeps one look: an occupant (or a seat) drawn in several figures of the report
/// has the same colour, dash and marker in each, whichever other curves share the figure.
#[test]
fn a_series_keeps_its_style_across_figures() {
    let mut seen: std::collections::BTreeMap<String, (String, String)> = Default::default();
    let mut legends = 0;
    for d in report().iter().filter(|d| d.path.ends_with(".svg")) {
        let svg = String::from_utf8_lossy(&d.contents);
        for (name, style) in legend_styles(&svg) {
            legends += 1;
            match seen.get(&name) {
                Some((first, s)) => assert_eq!(
                    s, &style,
                    "`{name}` is drawn one way in {first} and another in {}",
                    d.path
                ),
                None => {
                    seen.insert(name, (d.path.clone(), style));
                }
            }
        }
    }
    assert!(legends > 50, "the legends were read ({legends})");
    for occupant in [
        "Coermann 1-DOF",
        "Wan & Schimmels 4-DOF",
        "Case 1 (hard seat)",
    ] {
        assert!(seen.contains_key(occupant), "{occupant} is in a legend");
    }
}

/// Every column of every CSV the report writes says its unit: in parentheses (`power (W)`,
/// `ratio (-)`), as a suffix (`f_hz`, `seatdyn_total_w`), or it is a label column (what the
/// row is) or a column whose cells carry their own unit (`-34 %`). In a table whose rows
/// are parameters with a `unit` column or a `parameter (unit)` label, every value is in its
/// row's unit.
#[test]
fn every_csv_column_names_its_unit() {
    const LABELS: [&str; 25] = [
        "case",
        "seat",
        "model",
        "mode",
        "problem",
        "design",
        "element",
        "occupant",
        "class",
        "dominant",
        "dominant DOF",
        "input",
        "response",
        "road class",
        "pole",
        "rank",
        "determined",
        "unit",
        "comfort (Annex C)",
        "designs",
        "within the limits",
        "within limits",
        "the design as a whole",
        "contacts pulling",
        "parameter",
    ];
    const CELLS_CARRY_UNIT: [&str; 5] = [
        "change",
        "energy share",
        "original: parameter",
        "optimum: parameter",
        "comfort",
    ];
    const SUFFIXES: [&str; 10] = [
        "_hz", "_w", "_kmh", "_m_s2", "_m_s1_75", "_percent", "_m", "_s", "_kg", "_n",
    ];
    let mut missing = Vec::new();
    let mut csvs = 0;
    for d in report().iter().filter(|d| d.path.ends_with(".csv")) {
        csvs += 1;
        let text = String::from_utf8_lossy(&d.contents);
        let header = seatdyn_suite::fixture_diff::fields(text.lines().next().unwrap_or(""));
        let row_units = header.iter().any(|c| c == "unit" || c.ends_with("(unit)"));
        for cell in header {
            let unit = row_units
                || (cell.contains('(') && cell.ends_with(')'))
                || cell.contains(" (Hz)")
                || SUFFIXES.iter().any(|s| cell.ends_with(s))
                || LABELS.contains(&cell.as_str())
                || CELLS_CARRY_UNIT.contains(&cell.as_str());
            if !unit {
                missing.push(format!("{}: `{cell}`", d.path));
            }
        }
    }
    assert!(csvs > 40, "the CSVs were read ({csvs})");
    assert!(
        missing.is_empty(),
        "columns without a unit:\n{}",
        missing.join("\n")
    );
}
