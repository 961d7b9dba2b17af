//! docs/json.md describes every `--json` output: each `shape` block is parsed and the real
//! output of its command (in the cases listed here) is checked against it recursively:
//! every documented key present (unless optional), no undocumented key, every type right;
//! every optional key is seen in some case; every command with `--json` has a section.

use crate::common;
use common::{json, seatdyn};
use serde_json::Value;
use std::collections::BTreeSet;

#[derive(Debug, Clone)]
enum Shape {
    Str,
    Num,
    Int,
    Bool,
    Null,
    Array(Box<Shape>),
    Object(Vec<(String, bool, Shape)>),
    Map(Box<Shape>),
    Either(Vec<Shape>),
}

fn tokens(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in text.lines() {
        let line = line.split('#').next().unwrap();
        let mut word = String::new();
        for c in line.chars() {
            if c.is_ascii_alphanumeric() || c == '_' || c == '.' {
                word.push(c);
                continue;
            }
            if !word.is_empty() {
                out.push(std::mem::take(&mut word));
            }
            if "{}[]:,?|<>".contains(c) {
                out.push(c.to_string());
            } else {
                assert!(c.is_whitespace(), "unexpected `{c}` in a shape");
            }
        }
        if !word.is_empty() {
            out.push(word);
        }
    }
    out
}

struct Parser {
    t: Vec<String>,
    i: usize,
}

impl Parser {
    fn next(&mut self) -> String {
        self.i += 1;
        self.t
            .get(self.i - 1)
            .cloned()
            .expect("shape ends too early")
    }
    fn peek(&self) -> Option<&str> {
        self.t.get(self.i).map(String::as_str)
    }
    fn expect(&mut self, s: &str) {
        let n = self.next();
        assert_eq!(n, s, "shape: expected `{s}` at token {}", self.i);
    }
    fn shape(&mut self) -> Shape {
        let mut alts = vec![self.one()];
        while self.peek() == Some("|") {
            self.next();
            alts.push(self.one());
        }
        if alts.len() == 1 {
            alts.pop().unwrap()
        } else {
            Shape::Either(alts)
        }
    }
    fn one(&mut self) -> Shape {
        match self.next().as_str() {
            "string" => Shape::Str,
            "number" => Shape::Num,
            "integer" => Shape::Int,
            "bool" => Shape::Bool,
            "null" => Shape::Null,
            "[" => {
                let s = self.shape();
                self.expect("]");
                Shape::Array(Box::new(s))
            }
            "map" => {
                self.expect("<");
                let s = self.shape();
                self.expect(">");
                Shape::Map(Box::new(s))
            }
            "{" => {
                let mut fields = Vec::new();
                while self.peek() != Some("}") {
                    let key = self.next();
                    let optional = self.peek() == Some("?");
                    if optional {
                        self.next();
                    }
                    self.expect(":");
                    fields.push((key, optional, self.shape()));
                    if self.peek() == Some(",") {
                        self.next();
                    }
                }
                self.expect("}");
                Shape::Object(fields)
            }
            other => panic!("shape: unexpected `{other}`"),
        }
    }
}

/// `(command id, shape)` of every block of docs/json.md.
fn documented() -> Vec<(String, Shape)> {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/json.md"))
        .unwrap();
    let mut out = Vec::new();
    for block in doc.split("```shape\n").skip(1) {
        let body = block.split("```").next().unwrap();
        let (id, rest) = body.split_once('\n').unwrap();
        let mut p = Parser {
            t: tokens(rest),
            i: 0,
        };
        let s = p.shape();
        assert_eq!(p.i, p.t.len(), "{id}: trailing tokens");
        out.push((id.trim().to_string(), s));
    }
    out
}

fn check(v: &Value, s: &Shape, path: &str, seen: &mut BTreeSet<String>) -> Result<(), String> {
    let bad = |what: &str| Err(format!("{path}: expected {what}, got {v}"));
    match s {
        Shape::Str => v.is_string().then_some(()).map_or(bad("string"), Ok),
        Shape::Num => v.is_number().then_some(()).map_or(bad("number"), Ok),
        Shape::Int => (v.is_u64() || v.is_i64())
            .then_some(())
            .map_or(bad("integer"), Ok),
        Shape::Bool => v.is_boolean().then_some(()).map_or(bad("bool"), Ok),
        Shape::Null => v.is_null().then_some(()).map_or(bad("null"), Ok),
        Shape::Array(e) => match v.as_array() {
            Some(a) => a
                .iter()
                .enumerate()
                .try_for_each(|(i, x)| check(x, e, &format!("{path}[{i}]"), seen)),
            None => bad("array"),
        },
        Shape::Map(e) => match v.as_object() {
            Some(m) => m
                .iter()
                .try_for_each(|(k, x)| check(x, e, &format!("{path}.<{k}>"), seen)),
            None => bad("object"),
        },
        Shape::Object(fields) => {
            let Some(m) = v.as_object() else {
                return bad("object");
            };
            for k in m.keys() {
                if !fields.iter().any(|(f, _, _)| f == k) {
                    return Err(format!("{path}.{k}: not documented"));
                }
            }
            for (f, optional, fs) in fields {
                match m.get(f) {
                    Some(x) => {
                        if *optional {
                            seen.insert(format!("{path}.{f}"));
                        }
                        check(x, fs, &format!("{path}.{f}"), seen)?;
                    }
                    None if *optional => {}
                    None => return Err(format!("{path}.{f}: documented but missing")),
                }
            }
            Ok(())
        }
        Shape::Either(alts) => {
            if alts
                .iter()
                .any(|a| check(v, a, path, &mut BTreeSet::new()).is_ok())
            {
                Ok(())
            } else {
                bad("one of the alternatives")
            }
        }
    }
}

/// Optional keys of a shape, as paths (array elements and map values elided as in `check`).
fn optional_keys(s: &Shape, path: &str, out: &mut BTreeSet<String>) {
    match s {
        Shape::Object(fields) => {
            for (f, opt, fs) in fields {
                let p = format!("{path}.{f}");
                if *opt {
                    out.insert(p.clone());
                }
                optional_keys(fs, &p, out);
            }
        }
        Shape::Array(e) | Shape::Map(e) => optional_keys(e, path, out),
        _ => {}
    }
}

/// Strip array indices and map keys from a seen path so it compares with `optional_keys`.
fn generic(path: &str) -> String {
    let mut out = String::new();
    let mut skip = 0;
    for c in path.chars() {
        match c {
            '[' | '<' => skip += 1,
            ']' | '>' => skip -= 1,
            _ if skip > 0 => {}
            _ => out.push(c),
        }
    }
    out.replace("..", ".")
}

/// The command lines each documented output is checked on.
fn cases(id: &str) -> Vec<Vec<&'static str>> {
    let rec = "examples/records/cab-floor.csv";
    match id {
        "seatdyn models --json" => vec![vec!["models", "--json"]],
        "seatdyn matrices --json" => vec![
            vec!["matrices", "case1-21", "--json"],
            vec!["matrices", "boileau-rakheja4-hard", "--json"],
            vec!["matrices", "case3-21", "--gravity", "--json"],
            vec![
                "matrices",
                "model-spec/examples/scissor-pinned.yaml",
                "--json",
            ],
        ],
        "seatdyn statics --json" => vec![
            vec!["statics", "case1-21", "--json"],
            vec!["statics", "case3-21", "--json"],
            vec![
                "statics",
                "model-spec/examples/scissor-pinned.yaml",
                "--json",
            ],
        ],
        "seatdyn frf --json" => vec![vec!["frf", "case1-21", "--json"]],
        "seatdyn simulate --json" => vec![
            vec![
                "simulate",
                "model-spec/examples/suspension-endstops.yaml",
                "--input",
                "sine:2:3",
                "--duration-s",
                "3",
                "--json",
            ],
            vec![
                "simulate",
                "case1-21",
                "--input",
                "sine:4:1",
                "--duration-s",
                "2",
                "--json",
            ],
            vec![
                "simulate",
                "model-spec/examples/scissor-pinned.yaml",
                "--input",
                "sine:2:1",
                "--duration-s",
                "1",
                "--large-motion",
                "--quiet",
                "--json",
            ],
        ],
        "seatdyn seat-test --json" => vec![
            vec![
                "seat-test",
                "case3-21",
                "--class",
                "EM6",
                "--runs",
                "1",
                "--duration-s",
                "16",
                "--limits",
                "examples/seat-test/limits-example.yaml",
                "--json",
            ],
            vec![
                "seat-test",
                "case1-21",
                "--class",
                "EM3",
                "--runs",
                "1",
                "--duration-s",
                "16",
                "--json",
            ],
        ],
        "seatdyn tf --json" => vec![
            vec!["tf", "case3-21", "--output", "z4", "--json"],
            vec![
                "tf",
                "case3-21",
                "--output",
                "seat_pan.z",
                "--json",
                "--coefficients",
            ],
            vec![
                "tf",
                "boileau-rakheja4-cushions",
                "--input",
                "x0",
                "--output",
                "z1",
                "--json",
            ],
        ],
        "seatdyn modes --json" => vec![
            vec!["modes", "case1-21", "--json"],
            vec!["modes", "case3-21", "--json"],
        ],
        "seatdyn power --json" => vec![
            vec!["power", "case3-21", "--json"],
            vec!["power", "case3-21", "--combine", "coherent:30", "--json"],
        ],
        "seatdyn power --excitation RANDOM --json" => vec![
            vec![
                "power",
                "case3-21",
                "--excitation",
                "white:0.1",
                "--weighted",
                "--json",
            ],
            vec!["power", "case3-21", "--excitation", "road:C:60", "--json"],
            vec![
                "power",
                "model-spec/examples/half-car-seat.yaml",
                "--excitation",
                "z_front=white:0.1",
                "--excitation",
                "z_rear=white:0.1",
                "--json",
            ],
        ],
        "seatdyn bio --json" => vec![
            vec!["bio", "case1-21", "--json"],
            vec!["bio", "coermann1-hard", "--json"],
        ],
        "seatdyn compare --json" => vec![
            vec!["compare", "case1-21", "--target", "iso5982-stht", "--json"],
            vec![
                "compare",
                "boileau-rakheja4-hard",
                "--target",
                "examples/targets/stht-magnitude.csv",
                "--json",
            ],
        ],
        "seatdyn fit --json" => vec![vec![
            "fit",
            "case1-21",
            "--target",
            "iso5982-stht",
            "--target",
            "examples/targets/stht-magnitude.csv",
            "--vary",
            "K_v2",
            "--vary",
            "C_v5",
            "--generations",
            "3",
            "--json",
        ]],
        "seatdyn iso2631 --json" => vec![
            vec!["iso2631", rec, "--json"],
            vec![
                "iso2631", rec, "--axis", "x", "--site", "backrest", "--json",
            ],
        ],
        "seatdyn ride --json" => vec![
            vec!["ride", "case3-21", "--duration-s", "5", "--json"],
            vec!["ride", "case3-21", "--floor-accel", rec, "--json"],
            vec![
                "ride",
                "case3-21",
                "--no-vehicle",
                "--duration-s",
                "5",
                "--json",
            ],
            vec![
                "ride",
                "model-spec/examples/half-car-seat.yaml",
                "--duration-s",
                "5",
                "--json",
            ],
        ],
        "seatdyn optimize --json" => vec![
            vec![
                "optimize",
                "case3-21",
                "--generations",
                "3",
                "--quiet",
                "--json",
            ],
            vec![
                "optimize",
                "case2-21",
                "--generations",
                "3",
                "--quiet",
                "--unconstrained",
                "--json",
            ],
            vec![
                "optimize",
                "case2-21",
                "--generations",
                "2",
                "--quiet",
                "--gravity",
                "--json",
            ],
        ],
        "seatdyn optimize --pareto --json" => vec![vec![
            "optimize",
            "case2-21",
            "--pareto",
            "--pareto-levels",
            "2",
            "--generations",
            "3",
            "--quiet",
            "--json",
        ]],
        "seatdyn optimize --occupants --json" => vec![
            vec![
                "optimize",
                "case2-21",
                "--occupants",
                "p5,p95",
                "--generations",
                "3",
                "--quiet",
                "--json",
            ],
            vec![
                "optimize",
                "case2-21",
                "--also-road",
                "C:60",
                "--robust",
                "mean",
                "--generations",
                "3",
                "--quiet",
                "--json",
            ],
        ],
        "seatdyn sweep --json" => vec![
            vec!["sweep", "case3-21", "--samples", "64", "--json", "--quiet"],
            vec![
                "sweep",
                "case3-21",
                "--samples",
                "64",
                "--constrained",
                "--json",
                "--quiet",
            ],
            vec![
                "sweep",
                "case3-21",
                "--samples",
                "16",
                "--gravity",
                "--json",
                "--quiet",
            ],
            // A grid plan (each variable's `levels`) written to a file (`csv`).
            vec![
                "sweep",
                "case2-21",
                "--vary",
                "K_cv1=5000:50000:3",
                "--vary",
                "C_cv1=100:1000:2",
                "--unconstrained",
                "--out",
                Box::leak(
                    std::env::temp_dir()
                        .join(format!("seatdyn-json-doc-{}.csv", std::process::id()))
                        .to_string_lossy()
                        .into_owned()
                        .into_boxed_str(),
                ),
                "--json",
                "--quiet",
            ],
        ],
        other => panic!("docs/json.md documents `{other}`, which this test has no case for"),
    }
}

#[test]
fn every_json_output_matches_its_description() {
    let docs = documented();
    assert!(docs.len() >= 11, "{} sections", docs.len());
    for (id, shape) in &docs {
        let mut seen = BTreeSet::new();
        for args in cases(id) {
            let v = json(&args);
            if let Err(e) = check(&v, shape, "", &mut seen) {
                panic!(
                    "`seatdyn {}` against docs/json.md `{id}`: {e}",
                    args.join(" ")
                );
            }
        }
        let mut optional = BTreeSet::new();
        optional_keys(shape, "", &mut optional);
        let seen: BTreeSet<String> = seen.iter().map(|p| generic(p)).collect();
        for k in optional {
            assert!(
                seen.contains(&k),
                "`{id}`: optional key {k} never appears in the cases"
            );
        }
    }
}

#[test]
fn every_command_with_json_has_a_section() {
    let (ok, help, _) = seatdyn(&["--help"]);
    assert!(ok);
    let commands: Vec<String> = help
        .split("Commands:")
        .nth(1)
        .unwrap()
        .lines()
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split_whitespace().next().map(String::from))
        .filter(|c| c != "help")
        .collect();
    assert!(commands.len() >= 10, "{commands:?}");
    let ids: Vec<String> = documented().into_iter().map(|(id, _)| id).collect();
    for c in commands {
        let (_, sub, _) = seatdyn(&[&c, "--help"]);
        if sub.contains("--json") {
            assert!(
                ids.iter()
                    .any(|id| id.starts_with(&format!("seatdyn {c} "))),
                "`seatdyn {c}` has --json but no section in docs/json.md"
            );
        }
    }
}
