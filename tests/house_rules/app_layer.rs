//! The application layer (`crates/seatdyn-app`, docs/architecture.md invariant (k)): the
//! CLI and the Python package render what the app computes. Checked mechanically on the
//! source text (comments and literals blanked): a front-end file that has been moved onto
//! the app calls no function of the runtime, the spec loader or the derivation, and the
//! Python package includes no other crate's source by `#[path]`.

use super::{code_only, shown};
use seatdyn_suite::root;
use std::path::Path;

/// Every command is an app command (the not-yet-moved list of issue 21, 12 files when the
/// app layer began, is empty since `simulate` moved): every file of the CLI only parses,
/// reads, writes and renders, whatever its name, so a new or renamed file is held too.
fn cli_sources(dir: &Path) -> Vec<String> {
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.ends_with(".rs"))
        .collect();
    files.sort();
    files
}

/// Python files with a runtime call left, and why; may only shrink (empty since
/// `optimize` moved into `seatdyn_app::optimize`).
const PYTHON_NOT_YET_MOVED: &[&str] = &[];

/// Runtime types whose constructors a renderer may call (values, not analyses).
const DATA_TYPES: &[&str] = &["C64"];

/// Calls of functions of the library crates below the app: `seatdyn::a::b(`,
/// `seatdyn_spec::…(`, `seatdyn_derive::…(`, and `use` lines that import a function
/// (a lower-case item) from the runtime. Imported types and [`DATA_TYPES`] are allowed.
fn analysis_calls(text: &str) -> Vec<String> {
    let code = String::from_utf8(code_only(text)).unwrap();
    let mut found = Vec::new();
    for (n, line) in code.lines().enumerate() {
        let t = line.trim_start();
        if let Some(rest) = t.strip_prefix("use seatdyn::") {
            let items = rest.trim_end_matches(';');
            let lower = items
                .split(|c: char| "{},".contains(c))
                .filter_map(|i| i.trim().rsplit("::").next())
                .filter(|i| !i.is_empty())
                .any(|i| i.starts_with(|c: char| c.is_ascii_lowercase()) && i != "self");
            if lower {
                found.push(format!("{}: {t}", n + 1));
            }
            continue;
        }
        for krate in ["seatdyn::", "seatdyn_spec::", "seatdyn_derive::"] {
            let mut from = 0;
            while let Some(i) = line[from..].find(krate) {
                let start = from + i;
                from = start + krate.len();
                let before = line[..start].chars().next_back();
                if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
                    continue;
                }
                let path: String = line[from..]
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                    .collect();
                let after = line[from + path.len()..].chars().next();
                let mut segs = path.rsplit("::");
                let last = segs.next().unwrap_or("");
                // Numbers are data: building a complex number computes nothing.
                let data = segs.next().is_some_and(|t| DATA_TYPES.contains(&t));
                if after == Some('(') && last.starts_with(|c: char| c.is_ascii_lowercase()) && !data
                {
                    found.push(format!("{}: {krate}{path}(", n + 1));
                }
            }
        }
    }
    found
}

#[test]
fn the_scanner_finds_runtime_calls_and_allows_types() {
    let calls = analysis_calls(
        "use seatdyn::power::absorbed_power;\nlet r = seatdyn::frf::FrequencyResponse::compute(d);\n\
         let m = seatdyn::modes::modes(d, p);\nlet z = seatdyn::C64::new(1.0, 0.0);\n\
         use seatdyn::transfer::TransferFunction;\n// seatdyn::modes::modes(d, p) in a comment\n\
         let s = \"seatdyn::modes::modes(\";\nlet x = seatdyn_spec::load_model(p);",
    );
    assert_eq!(calls.len(), 4, "{calls:?}");
    assert!(calls[0].starts_with("1: use seatdyn::power::absorbed_power"));
    assert!(calls[1].contains("FrequencyResponse::compute("));
    assert!(calls[2].contains("seatdyn::modes::modes("));
    assert!(calls[3].contains("seatdyn_spec::load_model("));
    // And it can fail on the real tree: the pre-app CLI's frf was such a call.
    assert_eq!(
        analysis_calls(
            "    let r = seatdyn::frf::FrequencyResponse::compute(&l.desc, &l.params, &f, u);"
        )
        .len(),
        1
    );
}

fn check_files(dir: &Path, files: &[&str]) -> Vec<String> {
    let mut found = Vec::new();
    for f in files {
        let p = dir.join(f);
        let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", shown(&p)));
        found.extend(
            analysis_calls(&text)
                .into_iter()
                .map(|c| format!("{}:{c}", shown(&p))),
        );
    }
    found
}

#[test]
fn the_cli_renders_what_the_app_computes() {
    let root = root();
    let cli = root.join("crates/seatdyn-cli");
    let manifest = std::fs::read_to_string(cli.join("Cargo.toml")).unwrap();
    assert!(
        manifest.contains("\nseatdyn-app.workspace = true"),
        "the CLI must depend on seatdyn-app"
    );
    let files = cli_sources(&cli.join("src"));
    assert!(files.len() > 20, "{files:?}");
    let names: Vec<&str> = files.iter().map(String::as_str).collect();
    let found = check_files(&cli.join("src"), &names);
    assert!(
        found.is_empty(),
        "the CLI computes (move it into crates/seatdyn-app):
{}",
        found.join(
            "
"
        )
    );
}

#[test]
fn python_calls_the_app_and_includes_no_other_crates_source() {
    let src = root().join("python/src");
    let mut files: Vec<String> = std::fs::read_dir(&src)
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.ends_with(".rs"))
        .collect();
    files.sort();
    for f in &files {
        let text = std::fs::read_to_string(src.join(f)).unwrap();
        assert!(
            !text.contains("#[path"),
            "python/src/{f} includes another crate's source by #[path]"
        );
    }
    let moved: Vec<&str> = files
        .iter()
        .map(String::as_str)
        .filter(|f| !PYTHON_NOT_YET_MOVED.contains(f))
        .collect();
    let found = check_files(&src, &moved);
    assert!(
        found.is_empty(),
        "python/src computes (call the seatdyn-app function the CLI calls):\n{}",
        found.join("\n")
    );
    assert_eq!(PYTHON_NOT_YET_MOVED.len(), 0);
}

/// The command modules of `crates/seatdyn-app/src/lib.rs` (after its `// Commands` line).
fn app_commands() -> Vec<String> {
    let lib = std::fs::read_to_string(root().join("crates/seatdyn-app/src/lib.rs")).unwrap();
    let (_, commands) = lib
        .split_once("// Commands")
        .expect("lib.rs marks its commands");
    commands
        .lines()
        .filter_map(|l| l.trim().strip_prefix("pub mod "))
        .map(|m| m.trim_end_matches(';').to_string())
        .collect()
}

/// docs/architecture.md: a new command is one app module, one CLI renderer (a subcommand
/// in `args.rs`) and its docs/json.md section. Each app command has the other two.
#[test]
fn every_app_command_has_a_subcommand_and_a_json_section() {
    let root = root();
    let args = std::fs::read_to_string(root.join("crates/seatdyn-cli/src/args.rs")).unwrap();
    let json = std::fs::read_to_string(root.join("docs/json.md")).unwrap();
    let commands = app_commands();
    assert!(commands.len() >= 7, "{commands:?}");
    for c in &commands {
        // `seat_test` is the subcommand `SeatTest`, spelled `seat-test`.
        let variant: String = c
            .split('_')
            .map(|w| format!("{}{}", w[..1].to_uppercase(), &w[1..]))
            .collect();
        let spelled = c.replace('_', "-");
        assert!(
            args.contains(&format!("    {variant} {{"))
                || args.contains(&format!("    {variant}(")),
            "seatdyn-app command `{c}` has no `{variant}` subcommand in args.rs"
        );
        assert!(
            json.lines()
                .any(|l| l == format!("## {spelled}") || l.starts_with(&format!("## {spelled} "))),
            "seatdyn-app command `{c}` has no `## {spelled}` section in docs/json.md"
        );
    }
}
