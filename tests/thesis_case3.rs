//! The generated `case3-21` against the thesis's printed Case 3 C, K and f_c (section 2.5),
//! term by term.
//!
//! Every printed coefficient must match the generated one to its printed rounding (±0.5 in
//! the last printed digit, summed over the terms merged for a repeated parameter; integer
//! coefficients are exact), or the (entry, parameter) pair must be listed in
//! `tests/fixtures/thesis-errata.yaml` with the printed and generated values and a reason.
//! Generated non-zeros the print lacks must be listed too. A listed pair that actually
//! matches fails the test, so the errata cannot go stale.

use marked_yaml::Spanned;
use seatdyn_suite::*;
use serde::Deserialize;
use std::collections::BTreeMap;

#[derive(Deserialize)]
struct Printed {
    #[serde(rename = "C")]
    c: Vec<PrintedEntry>,
    #[serde(rename = "K")]
    k: Vec<PrintedEntry>,
    f_c: Vec<PrintedEntry>,
}

#[derive(Deserialize)]
struct PrintedEntry {
    row: usize,
    col: usize,
    terms: Vec<(Spanned<String>, String)>,
}

#[derive(Deserialize)]
struct Errata {
    kinds: BTreeMap<String, String>,
    entries: Vec<Erratum>,
}

#[derive(Deserialize)]
struct Erratum {
    entry: String,
    param: String,
    printed: String,
    generated: String,
    kind: String,
    reason: String,
}

/// Printed coefficient and its rounding half-width.
fn parse_coef(s: &str) -> (f64, f64) {
    let v: f64 = s
        .trim()
        .parse()
        .unwrap_or_else(|_| panic!("bad printed coefficient {s}"));
    let tol = match s.split_once('.') {
        None => 0.0,
        Some((_, frac)) => 0.5 * 10f64.powi(-(frac.trim().len() as i32)),
    };
    (v, tol)
}

/// `(matrix, row, col, param)` → (printed coefficient, tolerance). Rows/cols 1-based.
type Key = (String, usize, usize, String);

#[test]
fn generated_case3_matches_the_print_or_is_listed_in_the_errata() {
    let printed: Printed = marked_yaml::from_yaml(0, &fixture("case3-printed.yaml")).unwrap();
    let errata: Errata = marked_yaml::from_yaml(0, &fixture("thesis-errata.yaml")).unwrap();
    let d = derive_spec(std::path::Path::new("model-spec/models/case3-21.yaml"));
    let desc = &d.description;

    let mut want: BTreeMap<Key, (f64, f64)> = BTreeMap::new();
    for (m, list) in [("C", &printed.c), ("K", &printed.k), ("f_c", &printed.f_c)] {
        for e in list {
            for (coef, param) in &e.terms {
                let (v, tol) = parse_coef(coef.as_str());
                let slot = want
                    .entry((m.to_string(), e.row, e.col, param.clone()))
                    .or_insert((0.0, 0.0));
                slot.0 += v;
                slot.1 += tol;
            }
        }
    }
    let mut have: BTreeMap<Key, f64> = BTreeMap::new();
    for (m, sym) in [("C", &d.damping), ("K", &d.stiffness), ("f_c", &d.input)] {
        for e in &sym.entries {
            for (pi, c) in &e.terms {
                have.insert(
                    (
                        m.to_string(),
                        e.row + 1,
                        e.col + 1,
                        desc.params[*pi].name.clone(),
                    ),
                    *c,
                );
            }
        }
    }

    let listed: BTreeMap<(String, String), &Erratum> = errata
        .entries
        .iter()
        .map(|e| ((e.entry.clone(), e.param.clone()), e))
        .collect();
    for e in &errata.entries {
        assert!(
            errata.kinds.contains_key(&e.kind),
            "erratum {} {} has unknown kind {}",
            e.entry,
            e.param,
            e.kind
        );
        assert!(
            !e.reason.trim().is_empty(),
            "erratum {} {} has no reason",
            e.entry,
            e.param
        );
    }

    let mut keys: Vec<Key> = want.keys().cloned().collect();
    for k in have.keys() {
        if !want.contains_key(k) {
            keys.push(k.clone());
        }
    }
    keys.sort();
    keys.dedup();
    if std::env::var_os("SEATDYN_BLESS").is_some() {
        bless(&errata, &keys, &want, &have);
        return;
    }

    let mut unlisted = Vec::new();
    let mut stale = Vec::new();
    let mut matched = 0;
    for key in &keys {
        let (m, r, c, p) = key;
        let (pv, tol) = want.get(key).copied().unwrap_or((0.0, 0.0));
        let g = have.get(key).copied().unwrap_or(0.0);
        let agree = agrees(pv, tol, g);
        let label = format!("{m}({r},{c})");
        match (agree, listed.get(&(label.clone(), p.clone()))) {
            (true, None) => matched += 1,
            (true, Some(_)) => stale.push(format!("{label} {p}: listed in the errata but matches (printed {pv}, generated {g})")),
            (false, None) => unlisted.push(format!(
                "  - {{entry: \"{label}\", param: {p}, printed: \"{}\", generated: \"{g:.6}\", kind: TODO, reason: TODO}}",
                if want.contains_key(key) { format!("{pv}") } else { "absent".to_string() }
            )),
            (false, Some(e)) => {
                // The listed values must be the true ones.
                let lp = if e.printed == "absent" { 0.0 } else { e.printed.parse::<f64>().expect("printed is a number or `absent`") };
                let lg: f64 = e.generated.parse().expect("generated is a number");
                assert!((lp - pv).abs() <= 1e-9, "{label} {p}: errata says printed {lp}, print has {pv}");
                assert!((lg - g).abs() <= 5e-7 * g.abs().max(1.0), "{label} {p}: errata says generated {lg}, generator gives {g}");
                assert_eq!(e.printed == "absent", !want.contains_key(key), "{label} {p}: `absent` must mean the print has no such term");
            }
        }
    }
    for k in listed.keys() {
        assert!(
            keys.iter()
                .any(|(m, r, c, p)| format!("{m}({r},{c})") == k.0 && *p == k.1),
            "errata entry {} {} names no printed or generated term",
            k.0,
            k.1
        );
    }
    assert!(
        stale.is_empty(),
        "stale errata entries:\n{}",
        stale.join("\n")
    );
    assert!(
        unlisted.is_empty(),
        "{} differences not in tests/fixtures/thesis-errata.yaml ({matched} terms match):\n{}",
        unlisted.len(),
        unlisted.join("\n")
    );
    assert!(matched > 250, "only {matched} printed terms match");
}

/// A generated coefficient `g` matches the printed `pv` to its printed rounding `tol`.
fn agrees(pv: f64, tol: f64, g: f64) -> bool {
    (pv - g).abs() <= tol + 1e-12 * g.abs().max(1.0)
}

/// The kind `cargo xtask bless` gives a difference that an edit of `model-spec` made.
const EDITED: &str = "edited-geometry";

/// `cargo xtask bless` after a deliberate edit of the model: the errata's generated values
/// follow the model, a term the edit made differ from the print is listed as
/// `edited-geometry` (an edit, not an error of the thesis), a listed term that now matches
/// is dropped — and each change is printed. The printed values never change: they are the
/// thesis's.
fn bless(
    errata: &Errata,
    keys: &[Key],
    want: &BTreeMap<Key, (f64, f64)>,
    have: &BTreeMap<Key, f64>,
) {
    let path = root().join("tests/fixtures/thesis-errata.yaml");
    let text = std::fs::read_to_string(&path).unwrap();
    let (head, _) = text
        .split_once("\nentries:\n")
        .expect("the errata file has `entries:`");
    let mut lines = Vec::new();
    let mut edited = false;
    for key in keys {
        let (m, r, c, p) = key;
        let label = format!("{m}({r},{c})");
        let (pv, tol) = want.get(key).copied().unwrap_or((0.0, 0.0));
        let g = have.get(key).copied().unwrap_or(0.0);
        let agree = agrees(pv, tol, g);
        let old = errata
            .entries
            .iter()
            .find(|e| e.entry == label && e.param == *p);
        // A sum of printed terms, in the digits the print has (no binary-sum tail).
        let printed = if want.contains_key(key) {
            let s = format!("{pv:.12}");
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            "absent".into()
        };
        let generated = format!("{g:.6}");
        match (agree, old) {
            (true, Some(_)) => println!("  {label} {p}: now matches the print, dropped"),
            (true, None) => {}
            (false, Some(e)) => {
                if e.generated != generated {
                    println!("  {label} {p}: generated {} -> {generated}", e.generated);
                }
                lines.push(erratum_line(
                    &label, p, &e.printed, &generated, &e.kind, &e.reason,
                ));
            }
            (false, None) => {
                println!(
                    "  {label} {p}: differs from the print ({printed}) after the edit: {generated}"
                );
                edited = true;
                let why = "the model's geometry differs here from the thesis's (an edit of model-spec, recorded by cargo xtask bless)";
                lines.push(erratum_line(&label, p, &printed, &generated, EDITED, why));
            }
        }
    }
    let mut out = head.to_string();
    if edited && !errata.kinds.contains_key(EDITED) {
        let kinds_end = out.len();
        out.insert_str(kinds_end, &format!("\n  {EDITED}: \"Not an error of the thesis: model-spec was edited away from the thesis's geometry or parameters, so the derivation no longer reproduces this printed coefficient.\""));
    }
    out.push_str("\nentries:\n");
    for l in lines {
        out.push_str(&l);
        out.push('\n');
    }
    std::fs::write(&path, out).unwrap();
}

fn erratum_line(
    entry: &str,
    param: &str,
    printed: &str,
    generated: &str,
    kind: &str,
    reason: &str,
) -> String {
    format!("  - {{entry: \"{entry}\", param: {param}, printed: \"{printed}\", generated: \"{generated}\", kind: {kind}, reason: \"{reason}\"}}")
}

#[test]
fn errata_doc_renders_every_fixture_entry() {
    let errata: Errata = marked_yaml::from_yaml(0, &fixture("thesis-errata.yaml")).unwrap();
    let doc = std::fs::read_to_string(root().join("docs/thesis-errata.md")).unwrap();
    for e in &errata.entries {
        let row = format!(
            "| {} | {} | {} | {} |",
            e.entry, e.param, e.printed, e.generated
        );
        assert!(
            doc.contains(&row),
            "docs/thesis-errata.md lacks `{row}`: run `cargo xtask errata`"
        );
    }
}
