//! Architecture invariants that hold by structure, checked on the source text
//! (docs/architecture.md names each of these tests).

use seatdyn_suite::root;
use std::path::{Path, PathBuf};

/// Every `.rs` file under `dir`, sorted.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

/// Source lines that are code, not comments.
fn code_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim_start()))
        .filter(|(_, l)| !l.starts_with("//"))
}

/// What counts as I/O: files, standard streams, processes, the environment, the network.
const IO: [&str; 13] = [
    "std::fs",
    "fs::",
    "File::",
    "std::io::stdout",
    "std::io::stderr",
    "std::io::stdin",
    "println!",
    "print!(",
    "eprintln!",
    "eprint!(",
    "std::process",
    "std::env::",
    "std::net",
];

/// The known exceptions outside the CLI, with why they may do I/O. Each must still exist
/// (so a removed exception is noticed and dropped from here and from the doc).
const IO_EXCEPTIONS: [(&str, &str); 2] = [
    (
        "crates/seatdyn-spec/src/load.rs",
        "`load_model(path)`: the disk convenience wrapper over `load_model_with(path, read)`",
    ),
    (
        "crates/seatdyn-codegen/src/lib.rs",
        "the generator reads the specs, runs rustfmt and writes its modules (for xtask)",
    ),
];

/// Invariant (a): only the CLI (and the xtask tool) does I/O; every library crate is pure.
#[test]
fn only_the_cli_does_io() {
    let root = root();
    let mut found = Vec::new();
    for e in std::fs::read_dir(root.join("crates")).unwrap().flatten() {
        let krate = e.file_name().to_string_lossy().to_string();
        if krate == "seatdyn-cli" {
            continue;
        }
        for file in rust_files(&e.path().join("src")) {
            let rel = file
                .strip_prefix(&root)
                .unwrap()
                .to_string_lossy()
                .to_string();
            if IO_EXCEPTIONS.iter().any(|(f, _)| *f == rel) {
                continue;
            }
            let text = std::fs::read_to_string(&file).unwrap();
            for (n, line) in code_lines(&text) {
                if let Some(p) = IO.iter().find(|p| line.contains(*p)) {
                    found.push(format!("{rel}:{n}: `{p}` in `{line}`"));
                }
            }
        }
    }
    for (f, _) in IO_EXCEPTIONS {
        assert!(
            root.join(f).exists(),
            "{f} is listed as an I/O exception but is gone"
        );
    }
    assert!(
        found.is_empty(),
        "I/O outside the CLI (return data and let seatdyn-cli write it):\n{}",
        found.join("\n")
    );
}

/// The `[dependencies]` names of a crate's Cargo.toml.
fn dependencies(manifest: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(manifest).unwrap();
    let mut in_deps = false;
    let mut out = Vec::new();
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            in_deps = line == "[dependencies]";
        } else if in_deps && !line.is_empty() && !line.starts_with('#') {
            let name = line.split(['=', '.', ' ']).next().unwrap_or("").to_string();
            out.push(name);
        }
    }
    out
}

/// Invariant (b): generated code depends only on seatdyn-core (and nalgebra, the matrix
/// library core's API is written in) — never on the runtime, the spec loader, the
/// derivation or the generator, so the generated modules compile on their own.
#[test]
fn generated_code_depends_only_on_core() {
    let root = root();
    let allowed = ["seatdyn-core", "nalgebra"];
    for dep in dependencies(&root.join("crates/seatdyn-models/Cargo.toml")) {
        assert!(
            allowed.contains(&dep.as_str()),
            "seatdyn-models depends on {dep}"
        );
    }
    let files = rust_files(&root.join("crates/seatdyn-models/src"));
    // A `use` may start with an allowed crate or with one of the crate's own modules.
    let mut crates_allowed: Vec<String> = [
        "seatdyn_core",
        "nalgebra",
        "std",
        "core",
        "crate",
        "super",
        "self",
    ]
    .map(String::from)
    .to_vec();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        for (_, line) in code_lines(&text) {
            let decl = line
                .strip_prefix("pub mod ")
                .or_else(|| line.strip_prefix("mod "));
            if let Some(name) = decl {
                crates_allowed.push(name.trim_end_matches([';', ' ', '{']).to_string());
            }
        }
    }
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap();
        for (n, line) in code_lines(&text) {
            let Some(path) = line
                .strip_prefix("use ")
                .or_else(|| line.strip_prefix("pub use "))
            else {
                continue;
            };
            let first = path.split([':', ';', ' ', '{']).next().unwrap_or("");
            assert!(
                crates_allowed.iter().any(|c| c == first),
                "{}:{n}: `{line}` uses {first}",
                file.display()
            );
        }
        // Paths written inline, e.g. `seatdyn::…` or `seatdyn_spec::…`.
        for forbidden in [
            "seatdyn::",
            "seatdyn_spec::",
            "seatdyn_derive::",
            "seatdyn_codegen::",
        ] {
            assert!(
                !text.contains(forbidden),
                "{} names {forbidden}",
                file.display()
            );
        }
    }
}

/// The crate graph follows the pipeline (docs/architecture.md, "Code map"): each crate's
/// `[dependencies]` avoid the crates it must not know.
#[test]
fn crate_dependencies_follow_the_pipeline() {
    let all = [
        "seatdyn-core",
        "seatdyn-spec",
        "seatdyn-derive",
        "seatdyn-codegen",
        "seatdyn-models",
        "seatdyn",
        "seatdyn-chart",
        "seatdyn-report",
        "seatdyn-export",
        "seatdyn-app",
        "seatdyn-cli",
        "seatdyn-signal",
        "seatdyn-design",
        "seatdyn-rng",
    ];
    let must_not: [(&str, &[&str]); 9] = [
        ("seatdyn-core", &all),
        ("seatdyn-chart", &all),
        (
            "seatdyn-spec",
            &[
                "seatdyn-derive",
                "seatdyn-codegen",
                "seatdyn-models",
                "seatdyn",
                "seatdyn-report",
                "seatdyn-chart",
                "seatdyn-export",
                "seatdyn-cli",
            ],
        ),
        (
            "seatdyn-derive",
            &[
                "seatdyn-codegen",
                "seatdyn-models",
                "seatdyn",
                "seatdyn-report",
                "seatdyn-chart",
                "seatdyn-export",
                "seatdyn-cli",
            ],
        ),
        (
            "seatdyn",
            &[
                "seatdyn-spec",
                "seatdyn-derive",
                "seatdyn-codegen",
                "seatdyn-models",
                "seatdyn-report",
                "seatdyn-chart",
                "seatdyn-export",
                "seatdyn-cli",
            ],
        ),
        (
            "seatdyn-report",
            &[
                "seatdyn-spec",
                "seatdyn-derive",
                "seatdyn-codegen",
                "seatdyn-export",
                "seatdyn-cli",
            ],
        ),
        (
            "seatdyn-export",
            &[
                "seatdyn-spec",
                "seatdyn-codegen",
                "seatdyn-models",
                "seatdyn-report",
                "seatdyn-chart",
                "seatdyn-cli",
            ],
        ),
        ("seatdyn-cli", &["seatdyn-codegen"]),
        // The application layer sits below every front end and knows no format: results
        // derive `Serialize`, and only the outermost crate picks JSON (docs/architecture.md).
        (
            "seatdyn-app",
            &[
                "seatdyn-codegen",
                "seatdyn-report",
                "seatdyn-chart",
                "seatdyn-export",
                "seatdyn-cli",
                "serde_json",
            ],
        ),
    ];
    let root = root();
    for (krate, forbidden) in must_not {
        for dep in dependencies(&root.join(format!("crates/{krate}/Cargo.toml"))) {
            assert!(
                !forbidden.contains(&dep.as_str()),
                "{krate} must not depend on {dep}"
            );
        }
    }
}

/// docs/architecture.md's "A new force law" names every file that matches on a `Law::`
/// variant, and no other: a new law touches exactly those, one per concern.
#[test]
fn the_files_a_new_law_touches_are_listed() {
    let root = root();
    let doc = std::fs::read_to_string(root.join("docs/architecture.md")).unwrap();
    let start = doc.find("- A new force law").expect("the section exists");
    let section = &doc[start..];
    let section = &section[..section.find("\n## ").unwrap_or(section.len())];
    let mut listed: Vec<String> = section
        .split('`')
        .skip(1)
        .step_by(2)
        .filter(|s| s.ends_with(".rs") && s.starts_with("crates/"))
        .map(str::to_string)
        .collect();
    listed.sort();
    listed.dedup();
    let mut naming = Vec::new();
    let mut stack = vec![root.join("crates")];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            let rel = p
                .strip_prefix(&root)
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            if p.is_dir() {
                // Sources only: generated models, integration tests and build output aside.
                if !rel.ends_with("/generated")
                    && !rel.ends_with("/tests")
                    && !rel.ends_with("/target")
                {
                    stack.push(p);
                }
            } else if rel.ends_with(".rs") && rel.contains("/src/") {
                let text = std::fs::read_to_string(&p).unwrap();
                if [
                    "Term::Stop",
                    "Term::Friction",
                    "Term::Curve",
                    "Term::DamperCurve",
                ]
                .iter()
                .any(|v| text.contains(v))
                {
                    naming.push(rel);
                }
            }
        }
    }
    naming.sort();
    for f in &listed {
        assert!(
            root.join(f).exists(),
            "docs/architecture.md lists {f}, which does not exist"
        );
    }
    let unlisted: Vec<&String> = naming.iter().filter(|f| !listed.contains(f)).collect();
    assert!(
        unlisted.is_empty(),
        "files matching on a law's Term not listed in docs/architecture.md: {unlisted:?}"
    );
}

/// The application layer is used by the front ends only (the CLI and the report here,
/// which compute what the commands their tables name compute — issue 21; the Python package
/// in its own workspace): no library crate below it may depend on it.
#[test]
fn only_the_front_ends_depend_on_the_app_layer() {
    let root = root();
    for e in std::fs::read_dir(root.join("crates")).unwrap().flatten() {
        let krate = e.file_name().to_string_lossy().to_string();
        if krate == "seatdyn-cli" || krate == "seatdyn-report" {
            continue;
        }
        let deps = dependencies(&e.path().join("Cargo.toml"));
        assert!(
            !deps.iter().any(|d| d == "seatdyn-app"),
            "{krate} depends on seatdyn-app, which sits above it"
        );
    }
}
