//! The names an export writes, checked for every target language before anything is
//! written: a name with a quote, a comma, a control character or non-ASCII text breaks a
//! Python, MATLAB, C or CSV file; two names equal once spelled as identifiers collide; a
//! model named like a keyword gives a module that cannot be imported.

use crate::{identifier, Export};
use std::fmt;

/// Why a model cannot be exported as it is named.
#[derive(Clone, Debug, PartialEq)]
pub struct NameError(pub String);

impl fmt::Display for NameError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for NameError {}

/// Keywords of Python, MATLAB and C a module or function name must not be.
const KEYWORDS: &[&str] = &[
    "and",
    "as",
    "assert",
    "async",
    "await",
    "break",
    "case",
    "catch",
    "char",
    "class",
    "classdef",
    "const",
    "continue",
    "def",
    "default",
    "del",
    "do",
    "double",
    "elif",
    "else",
    "elseif",
    "end",
    "enum",
    "except",
    "extern",
    "false",
    "finally",
    "float",
    "for",
    "from",
    "function",
    "global",
    "goto",
    "if",
    "import",
    "in",
    "int",
    "is",
    "lambda",
    "long",
    "none",
    "nonlocal",
    "not",
    "or",
    "otherwise",
    "parfor",
    "pass",
    "persistent",
    "raise",
    "register",
    "return",
    "short",
    "signed",
    "sizeof",
    "spmd",
    "static",
    "struct",
    "switch",
    "true",
    "try",
    "typedef",
    "union",
    "unsigned",
    "void",
    "volatile",
    "while",
    "with",
    "yield",
];

fn printable(what: &str, name: &str) -> Result<(), NameError> {
    let bad = name
        .chars()
        .find(|c| !c.is_ascii_graphic() || matches!(c, ',' | '"' | '\'' | '\\' | '`'));
    match (name.is_empty(), bad) {
        (true, _) => Err(NameError(format!("{what} has an empty name"))),
        (_, Some(c)) => Err(NameError(format!(
            "{what} `{}` holds {:?}, which a Python, MATLAB, C or CSV export cannot carry; \
             rename it with letters, digits, `_` and `.`",
            name.escape_debug(),
            c
        ))),
        _ => Ok(()),
    }
}

/// Whether `name` is an FMI 2.0 structured name without array subscripts (FMI 2.0.4
/// §2.2.9: `B-name {"." B-name}`, `B-name = nondigit {digit | nondigit}`, nondigit a letter
/// or `_`): `seat_pan.z` is the component `z` of `seat_pan`.
fn fmi_structured(name: &str) -> bool {
    name.split('.').all(|b| {
        b.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_')
            && b.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
    })
}

impl Export<'_> {
    /// Check every name the exports write ([`NameError`] says which and why).
    pub fn check_names(&self) -> Result<(), NameError> {
        let d = self.desc();
        printable("the model", &d.name)?;
        let module = self.module_name();
        if KEYWORDS.contains(&module.to_ascii_lowercase().as_str()) {
            return Err(NameError(format!(
                "the model name `{}` is a keyword of Python, MATLAB or C (`{module}`); rename \
                 the model",
                d.name
            )));
        }
        let states = self.state_names();
        let outputs: Vec<String> = self.outputs().into_iter().map(|o| o.name).collect();
        let params: Vec<String> = d.params.iter().map(|p| p.name.clone()).collect();
        for (what, names) in [
            ("DOF or state", &states),
            ("output", &outputs),
            ("parameter", &params),
        ] {
            for n in names.iter() {
                printable(what, n)?;
                if !fmi_structured(n) {
                    return Err(NameError(format!(
                        "{what} `{n}` is not an FMI 2.0 structured name (letters, digits and \
                         `_`, not starting with a digit, parts joined by `.`); rename it"
                    )));
                }
            }
        }
        // Structured names are a hierarchy: `seat_pan.z` makes `seat_pan` a record, which
        // no scalar may also be called.
        let all: Vec<&String> = states.iter().chain(&outputs).chain(&params).collect();
        for n in &all {
            if let Some(record) = all.iter().find(|m| {
                m.len() > n.len() && m.starts_with(n.as_str()) && m[n.len()..].starts_with('.')
            }) {
                return Err(NameError(format!(
                    "`{n}` is a name and also the record of `{record}` in the FMU's structured \
                     names; rename one"
                )));
            }
        }
        // Within one namespace (states and outputs; parameters), identifiers are distinct.
        let spaces: [Vec<&String>; 2] = [
            states.iter().chain(&outputs).collect(),
            params.iter().collect(),
        ];
        for names in spaces {
            let mut seen: Vec<(&String, String)> = Vec::new();
            for n in names {
                let id = identifier(n);
                match seen.iter().find(|(_, i)| *i == id) {
                    Some((other, _)) if *other != n => {
                        return Err(NameError(format!(
                            "`{n}` and `{other}` are both `{id}` as identifiers in the export; \
                             rename one"
                        )))
                    }
                    Some(_) => {}
                    None => seen.push((n, id)),
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::fmi_structured;

    #[test]
    fn structured_names_follow_fmi_2() {
        for ok in ["x0", "seat_pan.z", "K_sv1", "_a.b_2", "x1_v"] {
            assert!(fmi_structured(ok), "{ok}");
        }
        for bad in ["1x", "a..b", "a.", ".a", "a-b", "der(x)", "seat pan", ""] {
            assert!(!fmi_structured(bad), "{bad}");
        }
    }
}
