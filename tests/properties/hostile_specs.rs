//! Issue 27: generated hostile specs — expression depth and sign runs, names (Unicode,
//! emoji, NUL, reserved words, keywords, separators), encodings (byte-order mark, CRLF,
//! tabs, zero-width and NUL characters) and numbers at the edges of `f64` — through the
//! in-process loader and derivation. Nothing may panic; a refusal names a place or a
//! reason; an accepted spec has only normal (or zero) parameters, finite symmetric
//! matrices, and never an expression nested past the limit or an angle beyond one turn.
//! 10 000 seeded cases (a few seconds: small specs, no binary).

use proptest::prelude::*;
use std::path::Path;

/// Literals at and beyond the edges of `f64`, and spellings a YAML or Rust reader might
/// take differently.
const EDGE_NUMBERS: &[&str] = &[
    "1e308",
    "1.7976931348623157e308",
    "1.7976931348623159e308",
    "1e309",
    "2.2250738585072014e-308",
    "2.225e-308",
    "2.2250738585072011e-308",
    "1e-308",
    "4.9e-324",
    "5e-324",
    "1e-400",
    "0",
    "-0",
    "-0.0",
    "0e-999",
    "nan",
    "NaN",
    ".nan",
    "inf",
    "-inf",
    ".inf",
    "1e3",
    "0.5",
    ".5",
    "5.",
    "1_000",
    "0x10",
    "+1e3",
    "1e+3",
    "١٢٣",
    "1e",
    "e3",
    "--1",
    "1 000",
    "9007199254740993",
    "~",
    "null",
    "true",
    "[1]",
    "{a: 1}",
    "'1'",
    "\"2\"",
    "1e-5",
    "3",
    "12.5",
];

/// Names a spec author (or an attacker) might write.
const NAMES: &[&str] = &[
    "box",
    "b_1",
    "Box",
    "a",
    "😀",
    "na\u{0}me",
    "class",
    "ground",
    "floor",
    "world",
    "x0",
    "a_dot",
    "",
    "1abc",
    "a.b",
    "a,b",
    "ä",
    "名前",
    "self",
    "def",
    "end",
    "z",
    "x",
    "theta",
    "a b",
    "a-b",
    "a\tb",
    "\u{200b}",
    "cg",
    "_",
    "__init__",
    "NaN",
];

fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        4 => proptest::sample::select(EDGE_NUMBERS).prop_map(str::to_string),
        2 => (1e-3f64..1e6).prop_map(|x| format!("{x}")),
        2 => (0usize..130, 0usize..6, proptest::sample::select(&["2", "1e3", "$v", "1e308 * 10", "1e-300 / 1e10"][..]))
            .prop_map(|(depth, signs, inner)| {
                format!("\"{}{}{}{}\"", "-".repeat(signs * 2), "(".repeat(depth), inner, ")".repeat(depth))
            }),
        // The stack overflows of issue 27 item 18.
        1 => prop_oneof![
            Just(format!("\"{}1{}\"", "(".repeat(10_000), ")".repeat(10_000))),
            Just(format!("\"{}1\"", "-".repeat(100_000))),
        ],
    ]
}

fn name() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => proptest::sample::select(NAMES).prop_map(str::to_string),
        1 => "[a-z][a-z0-9_]{0,12}",
        1 => proptest::string::string_regex("\\PC{1,8}").unwrap(),
        1 => (1usize..400).prop_map(|n| "a".repeat(n)),
    ]
}

/// One small part: a body on a contact to the ground and perhaps a second on the first.
#[derive(Debug, Clone)]
struct Hostile {
    bom: bool,
    crlf: bool,
    junk: Option<&'static str>,
    names: [String; 4],
    numbers: [String; 6],
    angle: String,
    second: bool,
}

/// A valid spec with one or two of its fields made hostile (so both sides of every check
/// are reached): names 0–3, numbers 4–9, the angle 10.
fn hostile() -> impl Strategy<Value = Hostile> {
    let field = prop_oneof![
        (0usize..4, name()),
        (4usize..10, number()),
        (
            10usize..11,
            prop_oneof![number(), (-720.0f64..720.0).prop_map(|a| format!("{a}"))]
        ),
    ];
    let junk =
        proptest::sample::select(&["\u{0}", "\u{200b}", "\t", "\u{feff}", "\r", "\u{2028}"][..]);
    (
        (
            any::<bool>(),
            any::<bool>(),
            proptest::option::weighted(0.15, junk),
        ),
        proptest::collection::vec(field, 0..=2),
        any::<bool>(),
    )
        .prop_map(|((bom, crlf, junk), edits, second)| {
            let mut h = Hostile {
                bom,
                crlf,
                junk,
                names: ["seat_mass", "top", "m1", "mount"].map(String::from),
                numbers: ["80", "20", "30000", "800", "21", "0"].map(String::from),
                angle: "90".into(),
                second,
            };
            for (i, v) in edits {
                match i {
                    0..=3 => h.names[i] = v,
                    4..=9 => h.numbers[i - 4] = v,
                    _ => h.angle = v,
                }
            }
            h
        })
}

fn part_text(h: &Hostile) -> String {
    let [b1, b2, p1, e1] = &h.names;
    let [m1, m2, k1, c1, v, at] = &h.numbers;
    let q = |s: &str| format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""));
    let mut s = format!(
        "part: {}\nvariables:\n  v: {v}\nlength_unit: mm\nparameters:\n  {}: {{value: {m1}, unit: kg}}\n  k: {{value: {k1}, unit: N/m}}\n  c: {{value: {c1}, unit: N*s/m}}\n  m2: {{value: {m2}, unit: kg}}\nbodies:\n  - {{name: {}, mass: {}, cg: [0, {at}]}}\n",
        q(b2), q(p1), q(b1), q(p1)
    );
    if h.second {
        s += &format!("  - {{name: {}, mass: m2, cg: [10, 100]}}\n", q(b2));
    }
    s += &format!(
        "elements:\n  - contact: {{name: {}, point: {}, to: ground, axes: [{{name: x, axis: x, k: k}}, {{name: z, angle_deg: {}, k: k, c: c}}]}}\n",
        q(e1), q(b1), h.angle
    );
    if h.second {
        s += &format!(
            "  - contact: {{name: top, point: {}, to: {}, axes: [{{name: x, axis: x, k: k}}, {{name: z, axis: z, k: k, c: c}}]}}\n",
            q(b2), q(b1)
        );
    }
    if let Some(j) = h.junk {
        let at = s.len() / 2;
        let at = (0..=at).rev().find(|i| s.is_char_boundary(*i)).unwrap_or(0);
        s.insert_str(at, j);
    }
    if h.crlf {
        s = s.replace('\n', "\r\n");
    }
    if h.bom {
        s.insert(0, '\u{feff}');
    }
    s
}

/// The deepest parenthesis nesting of a scalar in the text.
fn deepest(text: &str) -> usize {
    let (mut d, mut max) = (0usize, 0usize);
    for c in text.chars() {
        match c {
            '(' => {
                d += 1;
                max = max.max(d);
            }
            ')' | '\n' => d = 0,
            _ => {}
        }
    }
    max
}

/// What one case came to.
#[derive(PartialEq)]
enum Outcome {
    Refused,
    Derived,
    NotDerived,
}

fn check(h: &Hostile) -> Result<Outcome, TestCaseError> {
    let part = part_text(h);
    let read = |p: &Path| -> std::io::Result<String> {
        if p.ends_with("part.yaml") {
            Ok(part.clone())
        } else {
            Ok("model: hostile\nparts:\n  - file: part.yaml\n".into())
        }
    };
    let loaded =
        std::panic::catch_unwind(|| seatdyn_spec::load_model_with(Path::new("m.yaml"), &read));
    let loaded =
        loaded.map_err(|_| TestCaseError::fail(format!("the loader panicked on:\n{part}")))?;
    let model = match loaded {
        Err(e) => {
            let msg = e.to_string();
            prop_assert!(!msg.trim().is_empty());
            prop_assert!(msg.len() < 2_000, "a {}-byte message", msg.len());
            return Ok(Outcome::Refused);
        }
        Ok(m) => m,
    };
    prop_assert!(
        deepest(&part) <= 64,
        "accepted an expression nested {} deep",
        deepest(&part)
    );
    if let Ok(a) = h.angle.trim().parse::<f64>() {
        prop_assert!(a.abs() <= 360.0, "accepted the angle {a}°");
    }
    for p in &model.params {
        prop_assert!(
            p.value == 0.0 || p.value.is_normal(),
            "parameter {} = {:e}",
            p.name,
            p.value
        );
    }
    let derived = std::panic::catch_unwind(|| seatdyn_derive::derive(&model))
        .map_err(|_| TestCaseError::fail(format!("the derivation panicked on:\n{part}")))?;
    let Ok(d) = derived else {
        return Ok(Outcome::NotDerived);
    };
    let desc = &d.description;
    let m = desc.matrices(&desc.defaults());
    for (name, a) in [("M", &m.m), ("K", &m.k), ("C", &m.c), ("f_c", &m.f_c)] {
        prop_assert!(
            a.iter().all(|x| x.is_finite()),
            "{name} not finite:\n{part}"
        );
    }
    prop_assert!((&m.k - m.k.transpose()).abs().max() <= 1e-12 * m.k.abs().max());
    for e in &desc.elements {
        prop_assert!(e.axis.iter().all(|x| x.abs() <= 1.0 + 1e-12));
    }
    Ok(Outcome::Derived)
}

/// 10 000 seeded cases; the mix must exercise both sides (most refused, some derived).
#[test]
fn hostile_specs_are_refused_with_a_reason_or_derive_whole() {
    use std::cell::Cell;
    let config = ProptestConfig {
        cases: 10_000,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x1550_0027),
        ..ProptestConfig::default()
    };
    let mut runner = proptest::test_runner::TestRunner::new(config);
    let (refused, derived) = (Cell::new(0usize), Cell::new(0usize));
    runner
        .run(&hostile(), |h| {
            match check(&h)? {
                Outcome::Refused => refused.set(refused.get() + 1),
                Outcome::Derived => derived.set(derived.get() + 1),
                Outcome::NotDerived => {}
            }
            Ok(())
        })
        .unwrap_or_else(|e| panic!("{e}"));
    let (r, d) = (refused.get(), derived.get());
    eprintln!("hostile specs: refused {r}, derived {d} of 10 000");
    assert!(
        r + d >= 5_000 && r >= 1_000 && d >= 1_000,
        "refused {r}, derived {d} of 10 000"
    );
}
