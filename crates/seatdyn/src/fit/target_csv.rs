//! Measured biodynamic curves from CSV text (the caller reads the file).
//!
//! The header names the columns with their units, as everywhere in seatdyn: `freq_hz`
//! first, then per quantity (stems in [`Quantity::ALL`]: `apparent_mass_kg`,
//! `impedance_n_s_m`, `stht_zz`, `stht_xz`, `transmissibility`) either `STEM_re` and
//! `STEM_im`, or `STEM_mag` with an optional `STEM_phase_deg`, and optionally `STEM_sd`,
//! the standard deviation of each point in the same unit (it weights the fit). Several
//! quantities in one file give several targets. Blank lines and lines starting with `#`
//! are skipped. Every refusal names the line (and the column).

use super::{Quantity, Target};
use crate::error::{Error, Result};
use crate::system::C64;

/// The columns one quantity takes.
#[derive(Default)]
struct Cols {
    re: Option<usize>,
    im: Option<usize>,
    mag: Option<usize>,
    phase: Option<usize>,
    sd: Option<usize>,
}

fn bad(name: &str, line: usize, msg: impl std::fmt::Display) -> Error {
    Error::Invalid(format!("{name}:{line}: {msg}"))
}

fn accepted() -> String {
    let stems: Vec<&str> = Quantity::ALL.iter().map(|(_, s)| *s).collect();
    format!(
        "freq_hz, then STEM_re and STEM_im, or STEM_mag [and STEM_phase_deg], [and STEM_sd], \
         STEM one of {}",
        stems.join(", ")
    )
}

/// Map header columns to quantities.
fn header(name: &str, line: usize, fields: &[&str]) -> Result<Vec<(Quantity, Cols)>> {
    if fields.first().map(|f| f.trim()) != Some("freq_hz") {
        let why = if fields[0].trim().parse::<f64>().is_ok() {
            "no header: the first line must name the columns".to_string()
        } else {
            format!(
                "the first column must be `freq_hz`, not `{}`",
                fields[0].trim()
            )
        };
        return Err(bad(name, line, format!("{why} ({})", accepted())));
    }
    let mut out: Vec<(Quantity, Cols)> = Vec::new();
    for (j, f) in fields.iter().enumerate().skip(1) {
        let f = f.trim();
        let hit = Quantity::ALL.iter().find_map(|(q, stem)| {
            let suffix = f.strip_prefix(stem)?.strip_prefix('_')?;
            Some((*q, suffix))
        });
        let Some((q, suffix)) = hit else {
            return Err(bad(
                name,
                line,
                format!("unknown column `{f}` ({})", accepted()),
            ));
        };
        let k = match out.iter().position(|(x, _)| *x == q) {
            Some(k) => k,
            None => {
                out.push((q, Cols::default()));
                out.len() - 1
            }
        };
        let c = &mut out[k].1;
        let slot = match suffix {
            "re" => &mut c.re,
            "im" => &mut c.im,
            "mag" => &mut c.mag,
            "phase_deg" => &mut c.phase,
            "sd" => &mut c.sd,
            _ => {
                return Err(bad(
                    name,
                    line,
                    format!("unknown column `{f}` ({})", accepted()),
                ))
            }
        };
        if slot.replace(j).is_some() {
            return Err(bad(name, line, format!("column `{f}` appears twice")));
        }
    }
    for (q, c) in &out {
        let stem = q.stem();
        let complex = c.re.is_some() || c.im.is_some();
        let ok = if complex {
            c.re.is_some() && c.im.is_some() && c.mag.is_none() && c.phase.is_none()
        } else {
            c.mag.is_some()
        };
        if !ok {
            return Err(bad(
                name,
                line,
                format!(
                    "`{stem}` needs either {stem}_re and {stem}_im, or {stem}_mag (with an \
                     optional {stem}_phase_deg), not a mixture"
                ),
            ));
        }
    }
    if out.is_empty() {
        return Err(bad(
            name,
            line,
            format!("no quantity column ({})", accepted()),
        ));
    }
    Ok(out)
}

fn number(name: &str, line: usize, col: &str, s: &str) -> Result<f64> {
    let v: f64 = s.trim().parse().map_err(|_| {
        bad(
            name,
            line,
            format!("`{col}`: `{}` is not a number", s.trim()),
        )
    })?;
    if !v.is_finite() {
        return Err(bad(
            name,
            line,
            format!("`{col}`: {} is not a finite number", s.trim()),
        ));
    }
    Ok(v)
}

/// Parse target CSV `text`; `name` (the file's name) prefixes every error and names the
/// targets (`name` alone for one quantity, `name:stem` for several).
pub fn parse(name: &str, text: &str) -> Result<Vec<Target>> {
    // A byte-order mark (spreadsheets write one) is not part of the first column's name.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l))
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let Some((hline, h)) = lines.next() else {
        return Err(bad(
            name,
            1,
            format!("empty: no header and no data ({})", accepted()),
        ));
    };
    let head: Vec<&str> = h.split(',').collect();
    let quantities = header(name, hline, &head)?;
    let col_names: Vec<&str> = head.iter().map(|s| s.trim()).collect();
    let mut freq: Vec<f64> = Vec::new();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut last_line = hline;
    for (ln, l) in lines {
        last_line = ln;
        let fields: Vec<&str> = l.split(',').collect();
        if fields.len() != head.len() {
            return Err(bad(
                name,
                ln,
                format!("{} fields, the header has {}", fields.len(), head.len()),
            ));
        }
        let vals: Vec<f64> = fields
            .iter()
            .zip(&col_names)
            .map(|(s, c)| number(name, ln, c, s))
            .collect::<Result<_>>()?;
        let f = vals[0];
        if !(f > 0.0) {
            return Err(bad(name, ln, format!("freq_hz must be positive, got {f}")));
        }
        if let Some(&prev) = freq.last() {
            if f == prev {
                return Err(bad(name, ln, format!("duplicate frequency {f} Hz")));
            }
            if f < prev {
                return Err(bad(
                    name,
                    ln,
                    format!("frequencies must increase: {f} Hz after {prev} Hz"),
                ));
            }
        }
        freq.push(f);
        rows.push(vals);
    }
    if freq.len() < 2 {
        return Err(bad(
            name,
            last_line,
            format!(
                "{} data row(s): a curve needs at least two frequencies",
                freq.len()
            ),
        ));
    }
    let several = quantities.len() > 1;
    quantities
        .iter()
        .map(|(q, c)| target(name, several, *q, c, &rows, &col_names))
        .collect()
}

/// One quantity's target from the parsed rows; values are checked (non-negative
/// magnitudes, positive standard deviations).
fn target(
    name: &str,
    several: bool,
    q: Quantity,
    c: &Cols,
    rows: &[Vec<f64>],
    cols: &[&str],
) -> Result<Target> {
    // Data rows are numbered after the header: errors name the column and the frequency.
    let at = |r: &[f64]| format!("{} Hz", r[0]);
    let mut value = Vec::with_capacity(rows.len());
    let mut sd = c.sd.map(|_| Vec::with_capacity(rows.len()));
    for r in rows {
        let v = match (c.re, c.im, c.mag) {
            (Some(i), Some(j), _) => C64::new(r[i], r[j]),
            (_, _, Some(m)) => {
                if r[m] < 0.0 {
                    return Err(Error::Invalid(format!(
                        "{name}: `{}` at {} is negative; a magnitude is not",
                        cols[m],
                        at(r)
                    )));
                }
                C64::from_polar(r[m], c.phase.map_or(0.0, |p| r[p].to_radians()))
            }
            _ => unreachable!("the header check requires re and im, or mag"),
        };
        value.push(v);
        if let (Some(k), Some(s)) = (c.sd, sd.as_mut()) {
            if !(r[k] > 0.0) {
                return Err(Error::Invalid(format!(
                    "{name}: `{}` at {} must be positive (a standard deviation weights the \
                     point by its inverse)",
                    cols[k],
                    at(r)
                )));
            }
            s.push(r[k]);
        }
    }
    Ok(Target {
        name: if several {
            format!("{name}:{}", q.stem())
        } else {
            name.to_string()
        },
        quantity: q,
        freq_hz: rows.iter().map(|r| r[0]).collect(),
        value,
        has_phase: c.re.is_some() || c.phase.is_some(),
        sd,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn err(text: &str) -> String {
        parse("t.csv", text).unwrap_err().to_string()
    }

    #[test]
    fn complex_and_polar_columns_read_alike() {
        let a = parse("a", "freq_hz,stht_zz_re,stht_zz_im\n1,0,1\n2,1,0\n").unwrap();
        let b = parse(
            "b",
            "freq_hz,stht_zz_mag,stht_zz_phase_deg\n1,1,90\n2,1,0\n",
        )
        .unwrap();
        assert_eq!(a[0].quantity, Quantity::Stht { head_axis: 1 });
        for (x, y) in a[0].value.iter().zip(&b[0].value) {
            assert!((x - y).norm() < 1e-15);
        }
        assert!(a[0].has_phase && b[0].has_phase);
        let m = parse(
            "m",
            "freq_hz,apparent_mass_kg_mag,apparent_mass_kg_sd\n1,50,2\n2,60,3\n",
        )
        .unwrap();
        assert!(!m[0].has_phase);
        assert_eq!(m[0].sd.as_deref(), Some(&[2.0, 3.0][..]));
    }

    /// A spreadsheet's byte-order mark before the header: read as without it (it was
    /// refused as "the first column must be `freq_hz`, not `\u{feff}freq_hz`").
    #[test]
    fn a_byte_order_mark_is_not_part_of_the_header() {
        let plain = parse("a", "freq_hz,stht_zz_mag\n1,1.1\n2,1.3\n").unwrap();
        let bom = parse("a", "\u{feff}freq_hz,stht_zz_mag\n1,1.1\n2,1.3\n").unwrap();
        assert_eq!(plain[0].value, bom[0].value);
        assert_eq!(plain[0].freq_hz, bom[0].freq_hz);
    }

    #[test]
    fn several_quantities_give_several_targets() {
        let t = parse(
            "s.csv",
            "# measured\nfreq_hz,stht_zz_mag,apparent_mass_kg_mag\n\n1,1,50\n2,1.2,60\n",
        )
        .unwrap();
        assert_eq!(t.len(), 2);
        assert_eq!(t[1].name, "s.csv:apparent_mass_kg");
    }

    #[test]
    fn bad_csvs_are_refused_with_the_line() {
        assert!(
            err("1,2\n3,4\n").starts_with("t.csv:1: no header"),
            "{}",
            err("1,2\n")
        );
        assert!(err("").starts_with("t.csv:1: empty"));
        let unsorted = err("freq_hz,stht_zz_mag\n1,1\n3,1\n2,1\n");
        assert!(
            unsorted.starts_with("t.csv:4: frequencies must increase"),
            "{unsorted}"
        );
        let dup = err("freq_hz,stht_zz_mag\n1,1\n2,1\n2,1.1\n");
        assert!(
            dup.starts_with("t.csv:4: duplicate frequency 2 Hz"),
            "{dup}"
        );
        let nan = err("freq_hz,stht_zz_mag\n1,1\n2,NaN\n");
        assert!(
            nan.starts_with("t.csv:3: `stht_zz_mag`: NaN is not a finite"),
            "{nan}"
        );
        let one = err("freq_hz,stht_zz_mag\n1,1\n");
        assert!(one.starts_with("t.csv:2: 1 data row(s)"), "{one}");
        let word = err("freq_hz,stht_zz_mag\n1,x\n");
        assert!(
            word.starts_with("t.csv:2: `stht_zz_mag`: `x` is not a number"),
            "{word}"
        );
        let short = err("freq_hz,stht_zz_mag\n1\n");
        assert!(
            short.starts_with("t.csv:2: 1 fields, the header has 2"),
            "{short}"
        );
        let unknown = err("freq_hz,head_mag\n1,1\n2,1\n");
        assert!(
            unknown.starts_with("t.csv:1: unknown column `head_mag`"),
            "{unknown}"
        );
        let half = err("freq_hz,stht_zz_re\n1,1\n2,1\n");
        assert!(
            half.contains("needs either stht_zz_re and stht_zz_im"),
            "{half}"
        );
        let zero = err("freq_hz,stht_zz_mag\n0,1\n2,1\n");
        assert!(
            zero.starts_with("t.csv:2: freq_hz must be positive"),
            "{zero}"
        );
        let sd = err("freq_hz,stht_zz_mag,stht_zz_sd\n1,1,0\n2,1,1\n");
        assert!(sd.contains("`stht_zz_sd` at 1 Hz must be positive"), "{sd}");
        let neg = err("freq_hz,stht_zz_mag\n1,-1\n2,1\n");
        assert!(neg.contains("negative"), "{neg}");
    }
}
