//! The workspace's `rust-version` is true: no dependency in Cargo.lock needs a newer Rust
//! (read from the crates' own manifests in cargo's registry sources), and every crate of
//! the workspace inherits it, so clippy's `incompatible_msrv` lint checks our own code
//! against it too.

use seatdyn_suite::root;
use std::path::PathBuf;

/// `"1.89"` / `"1.89.0"` → (1, 89, 0).
fn version(s: &str) -> (u32, u32, u32) {
    let mut it = s.trim().split('.').map(|x| x.parse::<u32>().unwrap_or(0));
    (
        it.next().unwrap_or(0),
        it.next().unwrap_or(0),
        it.next().unwrap_or(0),
    )
}

/// The value of `key = "…"` in the `[section]` of a TOML text (flat, as cargo writes it).
fn toml_value(text: &str, section: &str, key: &str) -> Option<String> {
    let mut inside = false;
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            inside = line == section;
        } else if inside {
            if let Some((k, v)) = line.split_once('=') {
                if k.trim() == key {
                    return Some(v.trim().trim_matches('"').to_string());
                }
            }
        }
    }
    None
}

/// (name, version) of every registry package in Cargo.lock.
fn locked_registry_packages(lock: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for block in lock.split("[[package]]").skip(1) {
        let field = |k: &str| {
            block.lines().find_map(|l| {
                let (a, b) = l.split_once('=')?;
                (a.trim() == k).then(|| b.trim().trim_matches('"').to_string())
            })
        };
        if field("source").is_some_and(|s| s.starts_with("registry+")) {
            out.push((field("name").unwrap(), field("version").unwrap()));
        }
    }
    out
}

fn registry_sources() -> Vec<PathBuf> {
    let home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cargo")));
    let Some(src) = home.map(|h| h.join("registry/src")) else {
        return Vec::new();
    };
    std::fs::read_dir(src)
        .map(|rd| rd.flatten().map(|e| e.path()).collect())
        .unwrap_or_default()
}

#[test]
fn rust_version_covers_every_dependency() {
    let root = root();
    let manifest = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    let ours = toml_value(&manifest, "[workspace.package]", "rust-version")
        .expect("[workspace.package] rust-version");
    let lock = std::fs::read_to_string(root.join("Cargo.lock")).unwrap();
    let sources = registry_sources();
    let mut checked = 0;
    let mut too_new = Vec::new();
    for (name, ver) in locked_registry_packages(&lock) {
        // Only the packages built on this platform are unpacked; the others (e.g. Windows
        // bindings) cannot be read and are not built here.
        let Some(text) = sources
            .iter()
            .find_map(|s| std::fs::read_to_string(s.join(format!("{name}-{ver}/Cargo.toml"))).ok())
        else {
            continue;
        };
        checked += 1;
        if let Some(rv) = toml_value(&text, "[package]", "rust-version") {
            if version(&rv) > version(&ours) {
                too_new.push(format!("{name} {ver} needs Rust {rv}"));
            }
        }
    }
    assert!(
        too_new.is_empty(),
        "rust-version = \"{ours}\" in Cargo.toml is too old:\n{}",
        too_new.join("\n")
    );
    // Without registry sources (a vendored build) there is nothing to compare against.
    if !sources.is_empty() {
        assert!(checked > 20, "only {checked} dependency manifests found");
    }
}

#[test]
fn every_crate_inherits_the_rust_version() {
    let root = root();
    let mut manifests = vec![root.join("Cargo.toml"), root.join("xtask/Cargo.toml")];
    for e in std::fs::read_dir(root.join("crates")).unwrap().flatten() {
        manifests.push(e.path().join("Cargo.toml"));
    }
    for m in manifests {
        let text = std::fs::read_to_string(&m).unwrap();
        assert!(
            toml_value(&text, "[package]", "rust-version.workspace").as_deref() == Some("true"),
            "{} does not say `rust-version.workspace = true`",
            m.display()
        );
    }
}
