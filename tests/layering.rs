//! The layering of the runtime (docs/architecture.md, invariant (j)): the leaf crates know
//! no model, and the runtime's folders depend on each other without cycles.
//!
//! - `seatdyn-signal` and `seatdyn-design` depend on no seatdyn crate but the shared
//!   generator `seatdyn-rng`, which depends on none: their `Cargo.toml` and every path in
//!   their sources are checked.
//! - Inside `crates/seatdyn/src`, every `crate::NAME` of a file (in `use` lines and inline
//!   paths, comments ignored) is an edge from the file's top-level module (its folder, or
//!   its file for a flat file) to NAME's. Names `lib.rs` re-exports from a folder count as
//!   that folder (`crate::spectral_power` is `power`); names re-exported from a leaf crate
//!   are outside the runtime. The flat linear kernels (`system`, `frf`, `eig`, `modes`,
//!   `transfer`) are one layer, `linear`, as they will be one folder. The graph of these
//!   modules must have no cycle. Test code (`#[cfg(test)]` modules, `*_tests.rs` files) is
//!   not part of the layering.
//! - Standard gravity is written once (`seatdyn_signal::STANDARD_GRAVITY`); every other name
//!   for it re-exports that constant. (The 600-line bound on files is `tests/house_rules.rs`'s,
//!   for every hand-written file.)

use seatdyn_suite::root;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The leaf crates and the only seatdyn crates each may depend on.
const LEAVES: &[(&str, &[&str])] = &[
    ("seatdyn-rng", &[]),
    ("seatdyn-signal", &["seatdyn-rng"]),
    ("seatdyn-design", &["seatdyn-rng"]),
];

/// The flat linear kernels: one layer.
const LINEAR: &[&str] = &["system", "frf", "eig", "modes", "transfer"];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
    out.sort();
}

/// The text without comments (line comments, doc comments and block comments), so that a
/// doc link such as `[crate::ride]` is not a dependency.
fn without_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut in_block = 0usize;
    for line in text.lines() {
        let mut rest = line;
        let mut kept = String::new();
        loop {
            if in_block > 0 {
                match rest.find("*/") {
                    Some(i) => {
                        in_block -= 1;
                        rest = &rest[i + 2..];
                    }
                    None => break,
                }
            } else {
                let lc = rest.find("//");
                let bc = rest.find("/*");
                match (lc, bc) {
                    (Some(l), b) if b.is_none_or(|b| l < b) => {
                        kept.push_str(&rest[..l]);
                        break;
                    }
                    (_, Some(b)) => {
                        kept.push_str(&rest[..b]);
                        in_block += 1;
                        rest = &rest[b + 2..];
                    }
                    _ => {
                        kept.push_str(rest);
                        break;
                    }
                }
            }
        }
        out.push_str(&kept);
        out.push('\n');
    }
    out
}

fn ident_at(s: &str) -> &str {
    let end = s
        .find(|c: char| !(c.is_alphanumeric() || c == '_'))
        .unwrap_or(s.len());
    &s[..end]
}

/// The first segment of every `crate::…` path in `code`, groups included
/// (`crate::{a::b, c}` gives `a` and `c`).
fn crate_paths(code: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = code;
    while let Some(i) = rest.find("crate::") {
        let before = rest[..i].chars().last();
        rest = &rest[i + "crate::".len()..];
        if before.is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue; // `seatdyn_crate::` or similar, not the keyword
        }
        let r = rest.trim_start();
        if let Some(group) = r.strip_prefix('{') {
            let mut depth = 0;
            let mut start = true;
            for (k, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => start = true,
                    c if start && (c.is_alphanumeric() || c == '_') => {
                        out.insert(ident_at(&group[k..]).to_string());
                        start = false;
                    }
                    _ => {}
                }
            }
        } else {
            let name = ident_at(r);
            if !name.is_empty() {
                out.insert(name.to_string());
            }
        }
    }
    out
}

/// The top-level module a `crate::NAME` refers to, through `lib.rs`'s re-exports: `None`
/// for a name re-exported from another crate.
struct Names {
    alias: BTreeMap<String, Option<String>>,
}

impl Names {
    fn read(lib_rs: &str) -> Names {
        let mut alias = BTreeMap::new();
        let code = without_comments(lib_rs);
        for stmt in code.split(';') {
            let s = stmt.trim();
            let Some(path) = s.strip_prefix("pub use ") else {
                continue;
            };
            let root = ident_at(path).to_string();
            let target = (!root.starts_with("seatdyn")).then(|| root.clone());
            let tail = &path[root.len()..];
            let names: Vec<String> = if let Some(g) = tail.find('{') {
                tail[g + 1..]
                    .trim_end_matches('}')
                    .split(',')
                    .map(|n| n.trim())
                    .filter(|n| !n.is_empty())
                    .map(|n| n.rsplit(" as ").next().unwrap().trim().to_string())
                    .collect()
            } else {
                let last = path.rsplit("::").next().unwrap();
                vec![last.rsplit(" as ").next().unwrap().trim().to_string()]
            };
            for n in names {
                alias.insert(n, target.clone());
            }
        }
        Names { alias }
    }

    /// The layer of a top-level name: its folder or file, `linear` for the kernels.
    fn layer(&self, name: &str) -> Option<String> {
        let module = match self.alias.get(name) {
            Some(target) => target.clone()?,
            None => name.to_string(),
        };
        Some(if LINEAR.contains(&module.as_str()) {
            "linear".to_string()
        } else {
            module
        })
    }
}

/// The layer of a runtime source file (`None` for `lib.rs`, the root that re-exports).
fn layer_of_file(src: &Path, file: &Path, names: &Names) -> Option<String> {
    let rel = file.strip_prefix(src).unwrap();
    let first = rel.components().next()?.as_os_str().to_str()?.to_string();
    let top = first.strip_suffix(".rs").unwrap_or(&first).to_string();
    if top == "lib" {
        return None;
    }
    names.layer(&top)
}

/// The library part of comment-free code: without its `#[cfg(test)]` modules. Tests may
/// call a higher layer (a power test picks the seat's parameters with `design`); the
/// layering is that of the library.
fn library_part(code: &str) -> String {
    let mut out = String::new();
    let mut rest = code;
    while let Some(i) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..i]);
        let item = &rest[i..];
        let (brace, semi) = (item.find('{'), item.find(';'));
        match brace {
            Some(b) if semi.is_none_or(|s| b < s) => {
                let mut depth = 0;
                let mut end = item.len();
                for (k, c) in item[b..].char_indices() {
                    match c {
                        '{' => depth += 1,
                        '}' => {
                            depth -= 1;
                            if depth == 0 {
                                end = b + k + 1;
                                break;
                            }
                        }
                        _ => {}
                    }
                }
                rest = &item[end..];
            }
            // `#[cfg(test)] mod x;`: the file itself is skipped by its name.
            _ => rest = &item["#[cfg(test)]".len()..],
        }
    }
    out.push_str(rest);
    out
}

/// The module graph of a runtime crate: layer → layers it names, with the file of one
/// example edge.
fn runtime_graph(src: &Path) -> BTreeMap<String, BTreeMap<String, String>> {
    let names = Names::read(&std::fs::read_to_string(src.join("lib.rs")).unwrap());
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut graph: BTreeMap<String, BTreeMap<String, String>> = BTreeMap::new();
    for f in files {
        let Some(from) = layer_of_file(src, &f, &names) else {
            continue;
        };
        if f.file_stem()
            .is_some_and(|s| s.to_string_lossy().ends_with("_tests"))
        {
            continue;
        }
        let code = library_part(&without_comments(&std::fs::read_to_string(&f).unwrap()));
        let edges = graph.entry(from.clone()).or_default();
        for name in crate_paths(&code) {
            if let Some(to) = names.layer(&name) {
                if to != from {
                    let shown = f.strip_prefix(root()).unwrap_or(&f).display().to_string();
                    edges.entry(to).or_insert(shown);
                }
            }
        }
    }
    graph
}

/// One cycle of `graph`, as the layers along it and the file of each edge, if any.
fn find_cycle(graph: &BTreeMap<String, BTreeMap<String, String>>) -> Option<Vec<String>> {
    fn visit(
        g: &BTreeMap<String, BTreeMap<String, String>>,
        n: &str,
        state: &mut BTreeMap<String, u8>,
        stack: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        state.insert(n.to_string(), 1);
        stack.push(n.to_string());
        for (m, file) in g.get(n).into_iter().flatten() {
            match state.get(m.as_str()).copied().unwrap_or(0) {
                1 => {
                    let at = stack.iter().position(|s| s == m).unwrap();
                    let mut cycle: Vec<String> = stack[at..].to_vec();
                    cycle.push(format!("{m} (last edge in {file})"));
                    return Some(cycle);
                }
                0 => {
                    if let Some(c) = visit(g, m, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for n in graph.keys() {
        if state.get(n.as_str()).copied().unwrap_or(0) == 0 {
            if let Some(c) = visit(graph, n, &mut state, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

#[test]
fn the_runtime_folders_have_no_cycle() {
    let graph = runtime_graph(&root().join("crates/seatdyn/src"));
    // The test sees the modules it guards: the layers named in the architecture.
    for layer in [
        "linear", "power", "ride", "design", "statics", "fit", "error",
    ] {
        assert!(graph.contains_key(layer), "no layer `{layer}` in {graph:?}");
    }
    // And the edges it must see: the ride weighs power, the design evaluates it.
    assert!(graph["ride"].contains_key("power"), "{graph:?}");
    assert!(graph["design"].contains_key("power"), "{graph:?}");
    if let Some(cycle) = find_cycle(&graph) {
        panic!(
            "module cycle in the runtime: {} (docs/architecture.md, invariant (j))",
            cycle.join(" -> ")
        );
    }
}

#[test]
fn the_cycle_finder_finds_cycles() {
    let edge = |a: &str, b: &[&str]| {
        (
            a.to_string(),
            b.iter()
                .map(|m| (m.to_string(), "f.rs".to_string()))
                .collect::<BTreeMap<_, _>>(),
        )
    };
    let acyclic: BTreeMap<_, _> = [edge("ride", &["power"]), edge("power", &["linear"])].into();
    assert_eq!(find_cycle(&acyclic), None);
    let cyclic: BTreeMap<_, _> = [
        edge("ride", &["power"]),
        edge("power", &["linear", "ride"]),
        edge("linear", &[]),
    ]
    .into();
    let c = find_cycle(&cyclic).expect("ride -> power -> ride");
    assert_eq!(c[0], "power");
    assert!(c.last().unwrap().starts_with("power"), "{c:?}");
}

#[test]
fn paths_are_read_through_groups_comments_and_reexports() {
    let code = without_comments(
        "use crate::{frf::{FrfSolver, Input}, power::element_delta};\n\
         /// [`crate::ride`] is a doc link\n\
         let x = crate::design::optimize(); // crate::fit\n\
         use seatdyn_signal::weighting; /* crate::statics */\n\
         #[cfg(test)]\nmod tests { use crate::ride::{x}; fn f() { if a { crate::fit(); } } }\n\
         use crate::error::Error;",
    );
    let got: Vec<String> = crate_paths(&library_part(&code)).into_iter().collect();
    assert_eq!(got, ["design", "error", "frf", "power"]);
    let names = Names::read(
        "pub use design::{robust, sweep};\npub use seatdyn_signal::conditioning as signal;\n\
         pub use seatdyn_signal::{digital, iso2631};",
    );
    assert_eq!(names.layer("sweep").as_deref(), Some("design"));
    assert_eq!(names.layer("iso2631"), None);
    assert_eq!(names.layer("signal"), None);
    assert_eq!(names.layer("eig").as_deref(), Some("linear"));
    assert_eq!(names.layer("ride").as_deref(), Some("ride"));
}

/// The `[dependencies]` (and `[dev-dependencies]`) names of a manifest that are seatdyn
/// crates, by section.
fn seatdyn_dependencies(manifest: &str) -> Vec<(String, String)> {
    let mut section = String::new();
    let mut out = Vec::new();
    for line in manifest.lines() {
        let l = line.trim();
        if l.starts_with('[') {
            section = l.trim_matches(|c| c == '[' || c == ']').to_string();
            continue;
        }
        if !section.ends_with("dependencies") || l.starts_with('#') {
            continue;
        }
        let name = l.split(['=', '.', ' ']).next().unwrap_or("").trim();
        if name.starts_with("seatdyn") {
            out.push((section.clone(), name.to_string()));
        }
    }
    out
}

#[test]
fn the_leaf_crates_know_no_model() {
    for (leaf, allowed) in LEAVES {
        let dir = root().join("crates").join(leaf);
        let manifest = std::fs::read_to_string(dir.join("Cargo.toml")).unwrap();
        for (section, dep) in seatdyn_dependencies(&manifest) {
            assert!(
                allowed.contains(&dep.as_str()),
                "{leaf} depends on {dep} ([{section}]): a leaf crate knows no model \
                 (docs/architecture.md, invariant (j))"
            );
        }
        let own = leaf.replace('-', "_");
        let mut files = Vec::new();
        rust_files(&dir.join("src"), &mut files);
        for f in files {
            let code = without_comments(&std::fs::read_to_string(&f).unwrap());
            for (at, _) in code.match_indices("seatdyn") {
                let name = ident_at(&code[at..]);
                let ok = name == own
                    || allowed.iter().any(|a| a.replace('-', "_") == name)
                    || !code[at + name.len()..].starts_with("::");
                assert!(ok, "{}: names `{name}::`", f.display());
            }
        }
    }
}

#[test]
fn the_manifest_reader_sees_dependencies() {
    let m = "[package]\nname = \"x\"\n[dependencies]\nseatdyn-rng.workspace = true\n\
             rayon.workspace = true\n[dev-dependencies]\nseatdyn = { path = \"..\" }\n";
    assert_eq!(
        seatdyn_dependencies(m),
        [
            ("dependencies".to_string(), "seatdyn-rng".to_string()),
            ("dev-dependencies".to_string(), "seatdyn".to_string())
        ]
    );
}

#[test]
fn standard_gravity_is_written_once() {
    let one = "crates/seatdyn-signal/src/lib.rs";
    let mut copies = Vec::new();
    for krate in ["seatdyn", "seatdyn-signal", "seatdyn-design", "seatdyn-rng"] {
        let mut files = Vec::new();
        rust_files(&root().join("crates").join(krate).join("src"), &mut files);
        for f in files {
            let shown = f
                .strip_prefix(root())
                .unwrap()
                .to_string_lossy()
                .replace('\\', "/");
            let code = library_part(&without_comments(&std::fs::read_to_string(&f).unwrap()));
            if code.contains("9.80665") && shown != one {
                copies.push(shown);
            }
        }
    }
    assert!(
        copies.is_empty(),
        "standard gravity written out again (use seatdyn_signal::STANDARD_GRAVITY): {copies:?}"
    );
    // Every name it goes by is the one constant.
    assert_eq!(seatdyn::STANDARD_GRAVITY, 9.80665);
    assert_eq!(
        seatdyn::statics::STANDARD_GRAVITY,
        seatdyn::STANDARD_GRAVITY
    );
    assert_eq!(seatdyn::power::G, seatdyn::STANDARD_GRAVITY);
    assert_eq!(seatdyn::record_csv::G, seatdyn::STANDARD_GRAVITY);
}
