//! Architecture invariant: the runtime and core know no part, element, body, point or model
//! name. Roles and tags in the spec drive the analysis, so a seat written only in YAML gets
//! every command.
//!
//! The names come from loading every shipped spec (and the vehicle), so a new shipped part
//! is covered without editing this test. Every string literal of `crates/seatdyn/src` and
//! `crates/seatdyn-core/src` is checked: whole, and every `backticked` name inside it (the
//! way messages quote names). Words of the spec language itself — roles, site tags,
//! `ground`, `floor`, the implicit point `cg` — are vocabulary, not names, and may appear.

use seatdyn_suite::*;
use std::collections::BTreeSet;
use std::path::Path;

/// Words of the spec language that a shipped spec may also use as a name.
fn vocabulary() -> BTreeSet<String> {
    let mut v: BTreeSet<String> = ["ground", "floor", "world", "cg"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for r in [
        seatdyn_core::PartRole::Occupant,
        seatdyn_core::PartRole::Seat,
        seatdyn_core::PartRole::Vehicle,
    ] {
        v.insert(r.name().to_string());
    }
    for t in seatdyn_core::SiteTag::ALL {
        v.insert(t.name().to_string());
    }
    v
}

fn shipped_names() -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    let vehicle = root().join("model-spec/vehicles/quarter-car.yaml");
    // The spec-language examples (run by path, not built in) are shipped too.
    let examples = std::fs::read_dir(root().join("model-spec/examples"))
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"));
    for rel in shipped_specs().into_iter().chain(examples) {
        let path = root().join(&rel);
        for extra in [vec![], vec![vehicle.clone()]] {
            let loaded = seatdyn_spec::load_model_composed(&path, &extra, &|p: &Path| {
                std::fs::read_to_string(p)
            });
            let m = match loaded {
                Ok(m) => m,
                // A model with its own vehicle (the half car) takes no quarter car below it.
                Err(_) if !extra.is_empty() => continue,
                Err(e) => panic!("{e}"),
            };
            names.insert(m.name.clone());
            for b in &m.bodies {
                names.insert(b.name.clone());
                names.insert(b.part.clone());
                for (p, _) in &b.points {
                    names.insert(p.clone());
                    names.insert(format!("{}.{p}", b.name));
                }
            }
            for e in &m.elements {
                names.insert(e.name.clone());
                names.insert(e.group.clone());
                names.insert(e.part.clone());
            }
            for p in &m.params {
                names.insert(p.part.clone());
            }
            for j in &m.joints {
                names.insert(j.name.clone());
            }
        }
    }
    let vocab = vocabulary();
    names.retain(|n| !vocab.contains(n));
    names
}

/// String literals of a Rust source file (comments skipped), with their line numbers.
fn string_literals(src: &str) -> Vec<(usize, String)> {
    let c: Vec<char> = src.chars().collect();
    let (mut i, mut line, mut out) = (0, 1, Vec::new());
    while i < c.len() {
        match c[i] {
            '\n' => line += 1,
            '/' if c.get(i + 1) == Some(&'/') => {
                while i < c.len() && c[i] != '\n' {
                    i += 1;
                }
                continue;
            }
            '/' if c.get(i + 1) == Some(&'*') => {
                while i + 1 < c.len() && !(c[i] == '*' && c[i + 1] == '/') {
                    line += usize::from(c[i] == '\n');
                    i += 1;
                }
                i += 2;
                continue;
            }
            '\'' => {
                // A char literal ('x', '\n', '\'') — not a lifetime.
                if c.get(i + 1) == Some(&'\\') {
                    i += 3;
                    while i < c.len() && c[i] != '\'' {
                        i += 1;
                    }
                } else if c.get(i + 2) == Some(&'\'') {
                    i += 2;
                }
            }
            '"' => {
                let (start, mut s) = (line, String::new());
                i += 1;
                while i < c.len() && c[i] != '"' {
                    if c[i] == '\\' {
                        i += 1;
                    }
                    line += usize::from(c[i] == '\n');
                    s.push(c[i]);
                    i += 1;
                }
                out.push((start, s));
            }
            _ => {}
        }
        i += 1;
    }
    out
}

fn backticked(s: &str) -> Vec<&str> {
    s.split('`').skip(1).step_by(2).collect()
}

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn the_lexer_finds_literals_and_skips_comments() {
    let src =
        "// \"c2\" in a comment\nlet a = \"c2\"; /* \"J1\" */ let b = 'x'; let c = \"a `J1` b\";";
    let lits = string_literals(src);
    assert_eq!(
        lits,
        vec![(2, "c2".to_string()), (2, "a `J1` b".to_string())]
    );
    assert_eq!(backticked("no `c2` here `J1`"), vec!["c2", "J1"]);
}

#[test]
fn runtime_and_core_name_no_shipped_part_element_body_point_or_model() {
    let names = shipped_names();
    // Sanity: the set holds the thesis's names and a literature model's.
    for n in [
        "human",
        "c2",
        "J1",
        "cushion.cv1",
        "case3-21",
        "boileau-rakheja4-suspension",
    ] {
        assert!(names.contains(n), "{n} should be a shipped name");
    }
    let mut files = Vec::new();
    rust_files(&root().join("crates/seatdyn/src"), &mut files);
    rust_files(&root().join("crates/seatdyn-core/src"), &mut files);
    rust_files(&root().join("crates/seatdyn-signal/src"), &mut files);
    rust_files(&root().join("crates/seatdyn-design/src"), &mut files);
    assert!(files.len() > 10);
    let mut hits = Vec::new();
    for f in &files {
        let src = std::fs::read_to_string(f).unwrap();
        for (line, lit) in string_literals(&src) {
            let found = std::iter::once(lit.as_str())
                .chain(backticked(&lit))
                .find(|t| names.contains(*t));
            if let Some(n) = found {
                hits.push(format!("{}:{line}: \"{lit}\" names `{n}`", f.display()));
            }
        }
    }
    assert!(
        hits.is_empty(),
        "names in the runtime:\n{}",
        hits.join("\n")
    );
}
