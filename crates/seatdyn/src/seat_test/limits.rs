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
    let root = marked_yaml::parse_yaml(0, text)
        .map_err(|e| Error::Invalid(format!("{file}: not YAML: {e}")))?;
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
        let get = |k: &str| m.get_node(k).map(|_| number(file, m, k)).transpose();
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
