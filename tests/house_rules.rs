//! House rules that keep the code readable for a newcomer (docs/architecture.md, "House
//! rules", invariant (h)): no hand-written source file over 600 lines and no function over
//! 100 lines (issue 21's "done when"). The scanned folders are `crates/*/src`, `src/`,
//! `xtask/src` and `python/src` (the Python package is not a workspace member, but it is
//! hand-written code and is read as text). Generated code
//! (`crates/seatdyn-models/src/generated/`) and the tests are exempt.

use seatdyn_suite::root;
use std::path::{Path, PathBuf};

/// The longest a hand-written source file may be, in lines.
const MAX_FILE_LINES: usize = 600;
/// The longest a function may be, in lines from its `fn` line to its closing brace.
const MAX_FN_LINES: usize = 100;

/// Functions known to be longer than the limit, as `path::name`, to be split (none now).
/// Shrink this list; never grow it.
const KNOWN_LONG_FUNCTIONS: &[&str] = &[];

/// Every hand-written `.rs` file under the source folders (`src/`, `xtask/src`, `python/src`
/// and each crate's `src/`), sorted.
fn sources() -> Vec<PathBuf> {
    let root = root();
    let mut dirs = vec![
        root.join("src"),
        root.join("xtask/src"),
        root.join("python/src"),
    ];
    for e in std::fs::read_dir(root.join("crates")).unwrap().flatten() {
        dirs.push(e.path().join("src"));
    }
    let mut out = Vec::new();
    while let Some(d) = dirs.pop() {
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                if p.file_name().is_some_and(|n| n != "generated") {
                    dirs.push(p);
                }
            } else if p.extension().is_some_and(|x| x == "rs") {
                out.push(p);
            }
        }
    }
    out.sort();
    out
}

fn shown(p: &Path) -> String {
    p.strip_prefix(root()).unwrap_or(p).display().to_string()
}

/// The text with comments, string and character literals blanked (newlines kept), so that
/// braces can be counted.
fn code_only(text: &str) -> Vec<u8> {
    let b = text.as_bytes();
    let mut out = b.to_vec();
    let mut i = 0;
    let blank = |out: &mut Vec<u8>, from: usize, to: usize| {
        for c in &mut out[from..to.min(b.len())] {
            if *c != b'\n' {
                *c = b' ';
            }
        }
    };
    while i < b.len() {
        match b[i] {
            b'/' if b.get(i + 1) == Some(&b'/') => {
                let end = text[i..].find('\n').map_or(b.len(), |n| i + n);
                blank(&mut out, i, end);
                i = end;
            }
            b'/' if b.get(i + 1) == Some(&b'*') => {
                let end = text[i + 2..].find("*/").map_or(b.len(), |n| i + 2 + n + 2);
                blank(&mut out, i, end);
                i = end;
            }
            b'r' if matches!(b.get(i + 1), Some(b'"') | Some(b'#'))
                && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_')) =>
            {
                let hashes = b[i + 1..].iter().take_while(|&&c| c == b'#').count();
                if b.get(i + 1 + hashes) != Some(&b'"') {
                    i += 1;
                    continue;
                }
                let close = format!("\"{}", "#".repeat(hashes));
                let start = i + 2 + hashes;
                let end = text[start..]
                    .find(&close)
                    .map_or(b.len(), |n| start + n + close.len());
                blank(&mut out, i, end);
                i = end;
            }
            b'"' => {
                let mut j = i + 1;
                while j < b.len() && b[j] != b'"' {
                    j += if b[j] == b'\\' { 2 } else { 1 };
                }
                blank(&mut out, i, j + 1);
                i = j + 1;
            }
            // A character literal (`'{'`, `'\n'`), not a lifetime (`'a`).
            b'\'' if b.get(i + 2) == Some(&b'\'') || b.get(i + 1) == Some(&b'\\') => {
                let mut j = i + 1;
                while j < b.len() && b[j] != b'\'' {
                    j += if b[j] == b'\\' { 2 } else { 1 };
                }
                blank(&mut out, i, j + 1);
                i = j + 1;
            }
            _ => i += 1,
        }
    }
    out
}

/// `(name, first line, line count)` of every function with a body.
fn functions(text: &str) -> Vec<(String, usize, usize)> {
    let code = code_only(text);
    let code = String::from_utf8_lossy(&code).into_owned();
    let lines: Vec<&str> = code.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let Some(at) = line.find("fn ") else { continue };
        if at > 0 && !line.as_bytes()[at - 1].is_ascii_whitespace() {
            continue;
        }
        let name: String = line[at + 3..]
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if name.is_empty() {
            continue;
        }
        // Find the body's opening brace (a `;` first means a declaration without body).
        let mut depth = 0usize;
        let mut opened = false;
        'scan: for (j, l) in lines.iter().enumerate().skip(i) {
            let from = if j == i { at } else { 0 };
            for c in l[from..].chars() {
                match c {
                    ';' if !opened && depth == 0 => break 'scan,
                    '{' => {
                        depth += 1;
                        opened = true;
                    }
                    '}' => {
                        depth -= 1;
                        if opened && depth == 0 {
                            out.push((name.clone(), i + 1, j - i + 1));
                            break 'scan;
                        }
                    }
                    _ => {}
                }
            }
        }
    }
    out
}

#[test]
fn no_source_file_over_600_lines() {
    let long: Vec<String> = sources()
        .iter()
        .filter_map(|p| {
            let n = std::fs::read_to_string(p).unwrap().lines().count();
            (n > MAX_FILE_LINES).then(|| format!("{}: {n} lines", shown(p)))
        })
        .collect();
    assert!(
        long.is_empty(),
        "source files over {MAX_FILE_LINES} lines (split them by what they do):\n{}",
        long.join("\n")
    );
}

#[test]
fn no_function_over_100_lines() {
    let mut long = Vec::new();
    let mut known_seen = Vec::new();
    for p in sources() {
        let text = std::fs::read_to_string(&p).unwrap();
        for (name, line, n) in functions(&text) {
            let id = format!("{}::{name}", shown(&p));
            if n <= MAX_FN_LINES {
                continue;
            }
            if KNOWN_LONG_FUNCTIONS.contains(&id.as_str()) {
                known_seen.push(id);
            } else {
                long.push(format!("{}:{line}: fn {name} is {n} lines", shown(&p)));
            }
        }
    }
    assert!(
        long.is_empty(),
        "functions over {MAX_FN_LINES} lines (split them into named steps):\n{}",
        long.join("\n")
    );
    let stale: Vec<&&str> = KNOWN_LONG_FUNCTIONS
        .iter()
        .filter(|k| !known_seen.iter().any(|s| s == *k))
        .collect();
    assert!(
        stale.is_empty(),
        "these functions are no longer over the limit; remove them from KNOWN_LONG_FUNCTIONS: {stale:?}"
    );
}

/// The scanner itself: braces in strings, characters and comments do not count.
#[test]
fn the_function_scanner_ignores_braces_in_literals() {
    let text = "fn a() {\n    let s = \"{\";\n    let c = '}';\n    // }\n    let r = r#\"}\"#;\n}\nfn b<'x>(v: &'x str) -> &'x str {\n    v\n}\ntrait T {\n    fn c(&self);\n}\n";
    let f = functions(text);
    assert_eq!(
        f,
        vec![("a".to_string(), 1, 6), ("b".to_string(), 7, 3)],
        "{f:?}"
    );
}

/// Guard rail (issue 21): `unsafe` is forbidden in every crate (the workspace lint) but the
/// runtime, which denies it and allows it only on the modules of its vector kernels.
#[test]
fn unsafe_code_is_forbidden_but_in_the_runtime_kernels() {
    let root = root();
    let ws = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    assert!(ws.contains("[workspace.lints.rust]\nunsafe_code = \"forbid\""));
    let mut manifests: Vec<PathBuf> = std::fs::read_dir(root.join("crates"))
        .unwrap()
        .flatten()
        .map(|e| e.path().join("Cargo.toml"))
        .collect();
    manifests.push(root.join("xtask/Cargo.toml"));
    manifests.push(root.join("Cargo.toml"));
    for m in manifests {
        let text = std::fs::read_to_string(&m).unwrap();
        let runtime = m.ends_with("crates/seatdyn/Cargo.toml");
        let ok = if runtime {
            text.contains("[lints.rust]\nunsafe_code = \"deny\"")
        } else {
            text.contains("[lints]\nworkspace = true")
        };
        assert!(ok, "{} does not take the unsafe_code lint", shown(&m));
    }
    let allowed = ["frf.rs", "eig.rs", "power/evaluator.rs"];
    for f in sources() {
        let text = std::fs::read_to_string(&f).unwrap();
        if text.contains("#[allow(unsafe_code)]") {
            let s = shown(&f);
            assert!(
                s.starts_with("crates/seatdyn/src/") && allowed.iter().any(|a| s.ends_with(a)),
                "{s} allows unsafe code"
            );
        }
    }
}

/// Guard rail (issue 21 item 2): a library crate's failures are its error type, which says
/// what kind of failure it is (an option, a spec, the numerics), never a bare `String`. Only
/// the front ends (the CLI, which prints; the Python package, which raises the message as a
/// `ValueError`; and xtask) may speak `Result<_, String>`.
#[test]
fn no_string_errors_outside_the_front_ends() {
    let found: Vec<String> = sources()
        .iter()
        .filter(|p| {
            let s = shown(p);
            !s.starts_with("crates/seatdyn-cli/")
                && !s.starts_with("python/src/")
                && !s.starts_with("xtask/")
        })
        .flat_map(|p| {
            let text = std::fs::read_to_string(p).unwrap();
            let code = String::from_utf8_lossy(&code_only(&text)).into_owned();
            code.lines()
                .enumerate()
                .filter(|(_, l)| string_error(l))
                .map(|(i, _)| format!("{}:{}", shown(p), i + 1))
                .collect::<Vec<_>>()
        })
        .collect();
    assert!(
        found.is_empty(),
        "`Result<_, String>` in a library crate (use the crate's error type):\n{}",
        found.join("\n")
    );
}

/// Whether a line names a `Result` whose error type is `String`.
fn string_error(line: &str) -> bool {
    let mut rest = line;
    while let Some(i) = rest.find("Result<") {
        let after = &rest[i + "Result<".len()..];
        let mut depth = 1;
        let mut last_comma = None;
        for (j, c) in after.char_indices() {
            match c {
                '<' | '(' | '[' => depth += 1,
                '>' | ')' | ']' => depth -= 1,
                ',' if depth == 1 => last_comma = Some(j),
                _ => {}
            }
            if depth == 0 {
                if let Some(k) = last_comma {
                    if after[k + 1..j].trim() == "String" {
                        return true;
                    }
                }
                break;
            }
        }
        rest = after;
    }
    false
}

#[test]
fn the_string_error_scanner_reads_nested_types() {
    assert!(string_error("fn f() -> Result<Vec<(u8, f64)>, String> {"));
    assert!(string_error("let r: std::result::Result<(), String> = x;"));
    assert!(!string_error("fn f() -> Result<String> {"));
    assert!(!string_error("fn f() -> Result<(String, u8), Error> {"));
    assert!(!string_error("fn f() -> io::Result<String> {"));
}

/// The application layer's rules (issue 21 item 1): what the CLI and Python may compute.
#[path = "house_rules/app_layer.rs"]
mod app_layer;
