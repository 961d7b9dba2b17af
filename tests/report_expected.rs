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
