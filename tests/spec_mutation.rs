//! Seeded mutation test of the spec loader (issue #16): 100,000 mutated specs, zero panics.
//!
//! Each case takes one shipped spec file (a model or one of its parts, or a small test
//! spec), applies one to three mutations — byte edits, line deletions, duplications and
//! swaps, indentation shifts, truncation, hostile numbers (`nan`, `1e400`, `4.9e-324`,
//! `-0`), swapped identifiers, stray Unicode — and runs it through load, derivation and the
//! well-posedness check. Nothing may panic; a spec that passes all three must give a finite
//! frequency response and absorbed power. The generator is seeded, so a failure is
//! reproducible from the case number it prints. `SEATDYN_MUTATIONS` changes the count.

use seatdyn::frf::{FrequencyResponse, Input};
use seatdyn::power::{absorbed_power, PowerOptions};
use seatdyn_suite::root;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// SplitMix64: seeded, fast, good enough to pick mutations.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const HOSTILE_NUMBERS: &[&str] = &[
    "0",
    "-0",
    "-1",
    "nan",
    ".nan",
    ".inf",
    "-.inf",
    "1e400",
    "1e308",
    "1e-320",
    "4.9e-324",
    "1e16",
    "1e-16",
    "18446744073709551616",
    "0x10",
    "1_000",
    "$",
    "$missing",
    "[]",
    "{}",
    "~",
    "\"\"",
    "1e",
    "--1",
];
const ALPHABET: &[u8] = b" :-[]{},.$#\n\t0123456789abcxyzJKC_\"'&*!|>%@`";
const STRAY: &[&str] = &[
    "\u{feff}", "\u{0}", "\r", "é", "\u{200b}", "\t", "\\", "\n  - ",
];

/// The files a case may start from: every shipped spec plus the small test specs.
fn corpus() -> (Vec<(PathBuf, PathBuf)>, HashMap<PathBuf, String>) {
    let mut texts = HashMap::new();
    let mut read_dir = |dir: &str| {
        for e in std::fs::read_dir(root().join(dir)).unwrap().flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "yaml") {
                let rel = PathBuf::from(dir).join(e.file_name());
                texts.insert(rel, std::fs::read_to_string(&p).unwrap());
            }
        }
    };
    for d in [
        "model-spec/models",
        "model-spec/parts",
        "model-spec/vehicles",
        "tests/specs-valid",
        "tests/specs-valid/parts",
    ] {
        read_dir(d);
    }
    // (model to load, file to mutate): every model with each file it reads.
    let mut cases = Vec::new();
    for model in [
        "model-spec/models/case1-0.yaml",
        "model-spec/models/case2-21.yaml",
        "model-spec/models/case3-21.yaml",
    ] {
        let m = PathBuf::from(model);
        cases.push((m.clone(), m.clone()));
        for part in [
            "human.yaml",
            "seat-hard.yaml",
            "seat-cushions.yaml",
            "seat-suspension.yaml",
        ] {
            if texts[&m].contains(part) {
                cases.push((m.clone(), PathBuf::from("model-spec/parts").join(part)));
            }
        }
    }
    let twin = PathBuf::from("tests/specs-valid/twin-boxes.yaml");
    // The small spec is cheap: give it half of the cases.
    for _ in 0..cases.len() {
        cases.push((twin.clone(), twin.clone()));
        cases.push((
            twin.clone(),
            PathBuf::from("tests/specs-valid/parts/twin-boxes.yaml"),
        ));
    }
    (cases, texts)
}

fn lines(s: &str) -> Vec<&str> {
    s.split_inclusive('\n').collect()
}

/// Apply one random mutation to `text`.
fn mutate(text: &str, rng: &mut Rng) -> String {
    let mut s = text.to_string();
    if s.is_empty() {
        return "x".into();
    }
    match rng.below(11) {
        0 => {
            let i = rng.below(s.len());
            if s.is_char_boundary(i) && s.is_char_boundary(i + 1) {
                s.remove(i);
            }
        }
        1 | 2 => {
            let mut b = s.into_bytes();
            let i = rng.below(b.len());
            let c = ALPHABET[rng.below(ALPHABET.len())];
            if rng.below(2) == 0 {
                b.insert(i, c);
            } else {
                b[i] = c;
            }
            s = String::from_utf8_lossy(&b).into_owned();
        }
        3..=5 => {
            let mut l = lines(&s);
            let i = rng.below(l.len());
            let j = rng.below(l.len());
            match rng.below(3) {
                0 => {
                    l.remove(i);
                }
                1 => l.insert(i, l[j]),
                _ => l.swap(i, j),
            }
            s = l.concat();
        }
        6 | 7 => {
            // Replace a number (a run of digits) with a hostile one.
            let starts: Vec<usize> = s
                .char_indices()
                .filter(|(i, c)| {
                    c.is_ascii_digit() && (*i == 0 || !s.as_bytes()[i - 1].is_ascii_alphanumeric())
                })
                .map(|(i, _)| i)
                .collect();
            if !starts.is_empty() {
                let a = starts[rng.below(starts.len())];
                let len = s[a..]
                    .find(|c: char| !(c.is_ascii_digit() || c == '.' || c == 'e' || c == '-'))
                    .unwrap_or(s.len() - a);
                let n = HOSTILE_NUMBERS[rng.below(HOSTILE_NUMBERS.len())];
                s.replace_range(a..a + len, n);
            }
        }
        8 => {
            // Swap one identifier for another from the same file.
            let words: Vec<&str> = s
                .split(|c: char| !(c.is_alphanumeric() || c == '_'))
                .filter(|w| w.len() > 1 && !w.chars().next().unwrap().is_ascii_digit())
                .collect();
            if words.len() > 1 {
                let a = words[rng.below(words.len())].to_string();
                let b = words[rng.below(words.len())].to_string();
                if let Some(i) = s.find(&a) {
                    s.replace_range(i..i + a.len(), &b);
                }
            }
        }
        9 => {
            let mut l: Vec<String> = lines(&s).into_iter().map(String::from).collect();
            let i = rng.below(l.len());
            if rng.below(2) == 0 {
                l[i] = format!("  {}", l[i]);
            } else if let Some(t) = l[i].strip_prefix("  ") {
                l[i] = t.to_string();
            }
            s = l.concat();
        }
        _ => {
            if rng.below(2) == 0 {
                let i = rng.below(s.len());
                let i = (0..=i).rev().find(|&k| s.is_char_boundary(k)).unwrap_or(0);
                s.truncate(i);
            } else {
                let i = rng.below(s.len());
                if s.is_char_boundary(i) {
                    s.insert_str(i, STRAY[rng.below(STRAY.len())]);
                }
            }
        }
    }
    s
}

/// Load, derive, check and (if accepted) evaluate one mutated spec. `Err` for a finding.
fn one_case(
    model: &Path,
    text: &str,
    mutated: &Path,
    texts: &HashMap<PathBuf, String>,
) -> Result<bool, String> {
    let read = |p: &Path| -> std::io::Result<String> {
        let n = normalise(p);
        if n == mutated {
            Ok(text.to_string())
        } else {
            texts
                .get(&n)
                .cloned()
                .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"))
        }
    };
    let Ok(m) = seatdyn_spec::load_model_with(model, &read) else {
        return Ok(false);
    };
    let Ok(d) = seatdyn_derive::derive(&m) else {
        return Ok(false);
    };
    let d = d.description;
    let p = d.defaults();
    if seatdyn_derive::ill_posed(&d, &p).is_some() {
        return Ok(false);
    }
    let r = FrequencyResponse::compute(&d, &p, &[0.5, 5.0], Input::z0());
    if !r.q.iter().all(|z| z.is_finite()) {
        return Err("accepted spec gives a non-finite response".into());
    }
    let total = absorbed_power(&d, &p, &[0.5, 5.0], &PowerOptions::default()).total();
    if !total.is_finite() {
        return Err(format!("accepted spec gives absorbed power {total}"));
    }
    Ok(true)
}

fn normalise(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    out
}

#[test]
fn a_hundred_thousand_mutated_specs_never_panic() {
    let n: usize = std::env::var("SEATDYN_MUTATIONS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000);
    let (cases, texts) = corpus();
    let threads = std::thread::available_parallelism()
        .map_or(1, |t| t.get())
        .min(4);
    let accepted = AtomicUsize::new(0);
    let findings: std::sync::Mutex<Vec<String>> = Default::default();
    // Panics are caught and counted; keep the hook from printing 100k traces — on this
    // test's worker threads only: the hook is the process's, and the other tests of the
    // acceptance binary run beside this one and must still say why they fail.
    thread_local!(static MUTED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) });
    let prev = std::sync::Arc::new(std::panic::take_hook());
    let chained = std::sync::Arc::clone(&prev);
    std::panic::set_hook(Box::new(move |info| {
        if !MUTED.with(|m| m.get()) {
            (*chained)(info);
        }
    }));
    let t = std::time::Instant::now();
    std::thread::scope(|s| {
        for w in 0..threads {
            let (cases, texts, accepted, findings) = (&cases, &texts, &accepted, &findings);
            s.spawn(move || {
                MUTED.with(|m| m.set(true));
                for k in (w..n).step_by(threads) {
                    let mut rng = Rng(0x16_0000 + k as u64);
                    let (model, target) = &cases[rng.below(cases.len())];
                    let mut text = texts[target].clone();
                    for _ in 0..1 + rng.below(3) {
                        text = mutate(&text, &mut rng);
                    }
                    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        one_case(model, &text, target, texts)
                    }));
                    let finding = match r {
                        Ok(Ok(true)) => {
                            accepted.fetch_add(1, Ordering::Relaxed);
                            None
                        }
                        Ok(Ok(false)) => None,
                        Ok(Err(e)) => Some(e),
                        Err(_) => Some("panic".to_string()),
                    };
                    if let Some(f) = finding {
                        findings
                            .lock()
                            .unwrap()
                            .push(format!("case {k} ({}): {f}\n{text}", target.display()));
                    }
                }
            });
        }
    });
    drop(std::panic::take_hook());
    if let Ok(prev) = std::sync::Arc::try_unwrap(prev) {
        std::panic::set_hook(prev);
    }
    let findings = findings.into_inner().unwrap();
    let accepted = accepted.into_inner();
    eprintln!(
        "{n} mutated specs in {:.1} s on {threads} threads: {accepted} accepted and evaluated, {} rejected, {} findings",
        t.elapsed().as_secs_f64(),
        n - accepted - findings.len(),
        findings.len()
    );
    assert!(
        findings.is_empty(),
        "{} findings; first:\n{}",
        findings.len(),
        findings[0]
    );
    // The mutations must both break specs and leave some intact (else they test nothing).
    assert!(
        accepted > n / 20 && accepted < n * 19 / 20,
        "{accepted} of {n} accepted"
    );
}
