//! Repository automation.
//!
//! - `cargo xtask codegen` regenerates every generated artifact: the model modules in
//!   `crates/seatdyn-models/src/generated/` (from `model-spec/models/*.yaml`) and the errata
//!   table in `docs/thesis-errata.md` (from `tests/fixtures/thesis-errata.yaml`);
//! - `cargo xtask codegen --check` fails, naming every stale file, when a committed artifact
//!   differs from what its sources produce (CI runs it);
//! - `cargo xtask errata [--check]` does the same for the errata table only;
//! - `cargo xtask test [ARGS…]` is the README's test command: it provides the outside tools
//!   the tests run (a project venv for the Python ones, apt-get or a one-line instruction for
//!   Octave, a C compiler and Chromium), then runs `cargo test --workspace --release ARGS…`;
//! - `cargo xtask bless` re-records the report fixtures in `tests/fixtures/report-expected/`
//!   after a deliberate change of content, printing per file how many numbers moved and the
//!   largest relative change (it runs `tests/report_expected.rs` with `SEATDYN_BLESS=1`),
//!   then re-records the generated values of the Case 3 errata (`tests/thesis_case3.rs`,
//!   printing each change) and renders the errata page's table again.
//!
//! Every artifact goes through one function, [`artifacts::ensure_file_contents`], so that
//! writing and checking can never disagree.

mod artifacts;
mod errata;
mod test;

use artifacts::{ensure_file_contents, Ensured};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the repository root")
        .to_path_buf()
}

fn usage() -> ExitCode {
    eprintln!(
        "usage: cargo xtask codegen [--check] | cargo xtask errata [--check] | cargo xtask bless | cargo xtask test [CARGO TEST ARGS]"
    );
    ExitCode::from(2)
}

/// Which artifacts a command covers.
#[derive(Clone, Copy)]
enum Scope {
    All,
    Errata,
}

/// Brings every artifact in `scope` up to date (or, with `check`, lists the stale ones).
fn run(root: &Path, scope: Scope, check: bool) -> Result<Vec<Ensured>, String> {
    let mut files = Vec::new();
    if matches!(scope, Scope::All) {
        files.extend(
            seatdyn_codegen::generate(root)
                .map_err(|e| e.to_string())?
                .into_iter()
                .map(|f| (f.path, f.contents)),
        );
    }
    files.push(errata::render(root)?);
    let mut outcomes = Vec::new();
    for (path, contents) in &files {
        outcomes.extend(ensure_file_contents(root, path, contents, check)?);
    }
    if matches!(scope, Scope::All) {
        let produced: Vec<&Path> = files.iter().map(|(p, _)| p.as_path()).collect();
        outcomes.extend(artifacts::ensure_no_extra_files(
            root,
            Path::new(seatdyn_codegen::GENERATED_DIR),
            &produced,
            check,
        )?);
    }
    Ok(outcomes)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    match args.as_slice() {
        ["bless"] => {
            if test::bless(&root()) != ExitCode::SUCCESS {
                return ExitCode::FAILURE;
            }
            // The errata page's table follows the re-recorded errata fixture.
            return match run(&root(), Scope::Errata, false) {
                Ok(_) => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: {e}");
                    ExitCode::FAILURE
                }
            };
        }
        ["test", rest @ ..] => return test::run(&root(), rest),
        _ => {}
    }
    let (scope, check) = match args.as_slice() {
        ["codegen"] => (Scope::All, false),
        ["codegen", "--check"] => (Scope::All, true),
        ["errata"] => (Scope::Errata, false),
        ["errata", "--check"] => (Scope::Errata, true),
        _ => return usage(),
    };
    let t = Instant::now();
    match run(&root(), scope, check) {
        Ok(outcomes) if check && !outcomes.is_empty() => {
            for o in &outcomes {
                eprintln!("error: {o}");
            }
            eprintln!("run `cargo xtask codegen` and commit the result");
            ExitCode::FAILURE
        }
        Ok(_) if check => {
            println!("codegen: generated files are up to date");
            ExitCode::SUCCESS
        }
        Ok(outcomes) => {
            for o in &outcomes {
                println!("{o}");
            }
            println!(
                "codegen: {} file(s) changed in {:.0} ms",
                outcomes.len(),
                t.elapsed().as_secs_f64() * 1e3
            );
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
