//! User-given acceptance limits (`--limits FILE.yaml`). The standards' acceptance values
//! are not public here, so seatdyn ships none: a file names, per class, the largest SEAT
//! (a ratio) and the largest damping-test transmissibility the user accepts. Model-free.
//!
//! ```yaml
//! EM6: {seat_value: 0.9, damping_transmissibility: 1.5}
//! EM3: {seat_value: 0.8}
//! ```

use super::classes::{at, number};
use crate::Error;

/// The largest limit accepted: SEAT and the damping test's transmissibility are ratios,
/// and a seat that amplifies fivefold needs no limit to fail.
pub const MAX_RATIO: f64 = 5.0;

/// The limits of one class; `None` where the user gave none (pass is then `null`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Limits {
    pub seat_value: Option<f64>,
    pub damping_transmissibility: Option<f64>,
}

/// A verdict against a limit: pass, and the margin `limit − value` (positive = passed by).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Verdict {
    pub pass: bool,
    pub margin: f64,
}

impl Limits {
    /// The verdict of `value` against an upper limit, if there is one.
    pub fn judge(limit: Option<f64>, value: f64) -> Option<Verdict> {
        limit.map(|l| Verdict {
            pass: value <= l,
            margin: l - value,
        })
    }
}

/// The limits for `class` in the file `text` (named `file` in messages). A file that does
/// not list the class is refused: a test run against limits the user did not mean.
pub fn parse(text: &str, file: &str, class: &str) -> Result<Limits, Error> {
    let root = super::classes::yaml(text, file)?;
    let map = root.as_mapping().ok_or_else(|| {
        Error::Invalid(format!(
            "{file}: expected a mapping of class names to limits, e.g. `EM6: {{seat_value: 0.9}}`"
        ))
    })?;
    let mut names = Vec::new();
    let mut found = None;
    for (key, node) in map.iter() {
        names.push(key.as_str().to_string());
        let m = node.as_mapping().ok_or_else(|| {
            Error::Invalid(format!(
                "{}: limits of {} must be a mapping `{{seat_value, damping_transmissibility}}`",
                at(file, node),
                key.as_str()
            ))
        })?;
        for (k, v) in m.iter() {
            if !matches!(k.as_str(), "seat_value" | "damping_transmissibility") {
                return Err(Error::Invalid(format!(
                    "{}: unknown limit `{}`{} (limits: seat_value, damping_transmissibility)",
                    at(file, v),
                    k.as_str(),
                    seatdyn_core::suggest::did_you_mean(
                        k.as_str(),
                        ["seat_value", "damping_transmissibility"]
                    )
                )));
            }
        }
        let get = |k: &str| -> Result<Option<f64>, Error> {
            let Some(node) = m.get_node(k) else {
                return Ok(None);
            };
            let v = number(file, m, k)?;
            // Both are ratios (1.0 = 100 %); a SEAT limit of 70 meant 70 % could never fail.
            if v > MAX_RATIO {
                return Err(Error::Invalid(format!(
                    "{}: `{k}: {v}` is a ratio (1.0 = 100 %), at most {MAX_RATIO}: did you mean {}?",
                    at(file, node),
                    v / 100.0
                )));
            }
            Ok(Some(v))
        };
        let limits = Limits {
            seat_value: get("seat_value")?,
            damping_transmissibility: get("damping_transmissibility")?,
        };
        if key.as_str().eq_ignore_ascii_case(class) {
            found = Some(limits);
        }
    }
    found.ok_or_else(|| {
        Error::Invalid(format!(
            "{file}: no limits for class {class}{} (it lists: {})",
            seatdyn_core::suggest::did_you_mean(class, names.iter().map(|s| s.as_str())),
            names.join(", ")
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A limit given as a percentage, a class written twice, a byte-order mark: refused
    /// with the place, or read as meant (hostile-input round, session 8).
    #[test]
    fn limits_are_ratios_each_class_once_and_a_bom_is_not_a_key() {
        let e = parse("EM6: {seat_value: 70}\n", "l.yaml", "EM6").unwrap_err();
        assert!(
            e.to_string()
                .contains("l.yaml:1:19: `seat_value: 70` is a ratio"),
            "{e}"
        );
        assert!(e.to_string().contains("did you mean 0.7?"), "{e}");
        let e = parse(
            "EM6: {seat_value: 0.9}\nEM6: {seat_value: 0.1}\n",
            "l.yaml",
            "EM6",
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("l.yaml:2:1: `EM6` is given twice"),
            "{e}"
        );
        let l = parse(
            "\u{feff}EM6: {seat_value: 0.9, damping_transmissibility: 1.5}\n",
            "l",
            "EM6",
        )
        .unwrap();
        assert_eq!(l.seat_value, Some(0.9));
        assert_eq!(l.damping_transmissibility, Some(1.5));
        let e = super::super::classes::parse(
            "classes:\n  X: {same_as: EM6}\n  X: {same_as: EM5}\n",
            "c.yaml",
        )
        .unwrap_err();
        assert!(
            e.to_string().contains("c.yaml:3:3: `X` is given twice"),
            "{e}"
        );
    }
}
