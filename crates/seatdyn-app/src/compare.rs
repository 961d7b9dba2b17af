//! `compare`: a model's biodynamic curves against measured or published targets — the
//! error measures of `seatdyn::fit::measures` (NRMSE, peaks). The targets are built-in
//! curves (ISO 5982's STHT) or CSV text the front end read; parsing is
//! `seatdyn::fit::target_csv`'s.

use crate::error::{analysis, Error, Result};
use crate::Session;
use seatdyn::fit::measures::{compare, Compared, Comparison as Measures};
use seatdyn::fit::{reference, target_csv, Target};
use serde::Serialize;

/// What the front end's reader says of a `--target` that is not a built-in curve: its text,
/// `None` when there is no such file, or why it could not be read.
pub type ReadTarget<'a> = dyn Fn(&str) -> std::io::Result<Option<String>> + 'a;

/// The targets named by `--target` (each a built-in curve on `freq`, or a CSV file read
/// through `read`), in order; a file may hold several curves.
pub fn targets(names: &[String], freq: &str, read: &ReadTarget) -> Result<Vec<Target>> {
    let grid = crate::grid::parse("--freq", freq)?;
    let mut out = Vec::new();
    for n in names {
        if let Some(t) = reference::builtin(n, &grid).map_err(analysis)? {
            out.push(t);
            continue;
        }
        let text = match read(n) {
            Ok(Some(text)) => text,
            Ok(None) => {
                return Err(Error::option(
                    "--target",
                    format!(
                        "--target `{n}`: neither a built-in curve ({}) nor a file",
                        reference::BUILTIN.join(", ")
                    ),
                ))
            }
            Err(e) => return Err(Error::option("--target", format!("--target {n}: {e}"))),
        };
        out.extend(target_csv::parse(n, &text).map_err(|e| Error::option("--target", e))?);
    }
    Ok(out)
}

/// One target's measures (docs/json.md, `seatdyn compare --json`'s `targets`).
#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    pub name: String,
    pub nrmse: f64,
    pub nrmse_magnitude: f64,
    pub peak_hz_model: f64,
    pub peak_hz_target: f64,
    pub peak_model: f64,
    pub peak_target: f64,
    /// When the target has a phase.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nrmse_complex: Option<f64>,
}

impl From<&Measures> for Comparison {
    fn from(c: &Measures) -> Self {
        Comparison {
            name: c.name.clone(),
            nrmse: c.nrmse,
            nrmse_magnitude: c.nrmse_magnitude,
            peak_hz_model: c.peak_hz_model,
            peak_hz_target: c.peak_hz_target,
            peak_model: c.peak_model,
            peak_target: c.peak_target,
            nrmse_complex: c.nrmse_complex,
        }
    }
}

/// `seatdyn compare --json`.
#[derive(Clone, Debug, Serialize)]
pub struct Compare {
    pub model: String,
    pub targets: Vec<Comparison>,
    /// The targets compared against, in order (for the text table and the overlay).
    #[serde(skip)]
    pub against: Vec<Target>,
    /// The runtime's result per target: the measures and the model's curve.
    #[serde(skip)]
    pub compared: Vec<Compared>,
}

/// The model of `s` against `targets`.
pub fn run(s: &Session, targets: Vec<Target>) -> Result<Compare> {
    let compared = compare(&s.desc, &s.params, &targets).map_err(analysis)?;
    Ok(Compare {
        model: s.desc.name.clone(),
        targets: compared.iter().map(|c| (&c.comparison).into()).collect(),
        against: targets,
        compared,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn targets_come_from_the_builtins_or_the_reader_and_errors_name_the_option() {
        let none = |_: &str| Ok(None);
        let t = targets(&["iso5982-stht".into()], "1:4:1", &none).unwrap();
        assert_eq!(t.len(), 1);
        assert_eq!(t[0].freq_hz, [1.0, 2.0, 3.0, 4.0]);
        let e = targets(&["nope.csv".into()], "1:4:1", &none).unwrap_err();
        assert_eq!(e.option_name(), Some("--target"));
        assert!(e.to_string().contains("neither a built-in curve"), "{e}");
        let denied = |_: &str| {
            Err(std::io::Error::new(
                std::io::ErrorKind::PermissionDenied,
                "permission denied",
            ))
        };
        let e = targets(&["t.csv".into()], "1:4:1", &denied).unwrap_err();
        assert_eq!(e.to_string(), "--target t.csv: permission denied");
        // A file's text is parsed by the runtime's reader: two curves from one file.
        let text = "freq_hz,stht_zz_mag,apparent_mass_kg_mag\n1,1.1,60\n2,1.3,70\n";
        let read = |_: &str| Ok(Some(text.to_string()));
        let t = targets(&["m.csv".into()], "1:4:1", &read).unwrap();
        assert_eq!(t.len(), 2);
        assert_eq!(t[0].freq_hz, [1.0, 2.0]);
    }
}
