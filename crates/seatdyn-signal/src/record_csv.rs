//! The one reader of acceleration records (`seatdyn iso2631` and `seatdyn ride
//! --floor-accel`): CSV text whose header names every column with its unit, `time_s` first,
//! then any of `ax_m_s2`, `ay_m_s2`, `az_m_s2` (or `ax_g`, `ay_g`, `az_g` in standard
//! gravity); `t_s` is read as `time_s`. Columns are read by their names, so their order is free and a value in g is
//! never read as m/s². Pure: the caller reads the file and names it (`origin`) for the
//! messages, which point at `origin:line`.

use crate::iso2631::Axis;

/// Standard gravity (m/s²), for columns given in g.
pub use crate::STANDARD_GRAVITY as G;

/// Largest |acceleration| a record may hold (m/s², about 100 000 g): beyond any vibration
/// measurement, and far below where squares and fourth powers of the metrics overflow.
pub const MAX_ACCEL: f64 = 1e6;

/// A uniformly sampled acceleration record in m/s², one column per axis.
#[derive(Clone, Debug, PartialEq)]
pub struct AccelRecord {
    pub fs_hz: f64,
    /// In the order of the header.
    pub axes: Vec<(Axis, Vec<f64>)>,
}

impl AccelRecord {
    /// The samples of `axis`, if the record has that column.
    pub fn axis(&self, axis: Axis) -> Option<&[f64]> {
        self.axes
            .iter()
            .find(|(a, _)| *a == axis)
            .map(|(_, v)| v.as_slice())
    }

    /// Subtract each axis's mean (a static offset such as gravity in a vertical record,
    /// or a sensor's bias: not vibration) and return the means removed, per axis.
    pub fn remove_means(&mut self) -> Vec<(Axis, f64)> {
        self.axes
            .iter_mut()
            .map(|(a, v)| {
                // About the first sample, so a constant record leaves exactly zero.
                let x0 = v.first().copied().unwrap_or(0.0);
                let mean = x0 + v.iter().map(|x| x - x0).sum::<f64>() / v.len().max(1) as f64;
                v.iter_mut().for_each(|x| *x -= mean);
                (*a, mean)
            })
            .collect()
    }
}

/// A field as quoted in a message: whole up to 40 characters.
fn quote(s: &str) -> String {
    let n = s.chars().count();
    if n <= 40 {
        s.to_string()
    } else {
        format!(
            "{}… ({n} characters)",
            s.chars().take(24).collect::<String>()
        )
    }
}

fn column(name: &str) -> Option<(Axis, f64)> {
    let (ax, unit) = name.split_once('_')?;
    let axis = match ax {
        "ax" => Axis::X,
        "ay" => Axis::Y,
        "az" => Axis::Z,
        _ => return None,
    };
    let scale = match unit {
        "m_s2" => 1.0,
        "g" => G,
        _ => return None,
    };
    Some((axis, scale))
}

const HEADER: &str = "time_s,ax_m_s2,ay_m_s2,az_m_s2 (or ax_g, ay_g, az_g)";

/// The header's acceleration columns: axis and scale to m/s².
fn header(origin: &str, line: usize, names: &[&str]) -> crate::error::Result<Vec<(Axis, f64)>> {
    let first = names.first().copied().unwrap_or("");
    // `t_s` is what `ride --floor-accel` documented before the readers were one.
    if first != "time_s" && first != "t_s" {
        let why = match first {
            "time" | "t" => "; name the time column `time_s`".to_string(),
            "t_ms" | "time_ms" => "; time in milliseconds is not read: give seconds".into(),
            f if f.parse::<f64>().is_ok() => {
                "; the first line is data: the header naming each column with its unit is \
                 required"
                    .into()
            }
            _ => String::new(),
        };
        return Err(crate::Error::Invalid(format!(
            "{origin}:{line}: the first column must be `time_s`, got `{}`{why} (header with units: {HEADER})",
            quote(first)
        )));
    }
    let mut cols: Vec<(Axis, f64)> = Vec::new();
    for n in &names[1..] {
        let c = column(n).ok_or(format!(
            "{origin}:{line}: unknown column `{}` (use {HEADER})",
            quote(n)
        ))?;
        if cols.iter().any(|(b, _)| *b == c.0) {
            return Err(crate::Error::Invalid(format!(
                "{origin}:{line}: axis of `{n}` appears twice"
            )));
        }
        cols.push(c);
    }
    if cols.is_empty() {
        return Err(crate::Error::Invalid(format!(
            "{origin}:{line}: no acceleration column ({HEADER})"
        )));
    }
    Ok(cols)
}

/// Parse a record; every problem is a message naming `origin:line` and the column.
pub fn parse(text: &str, origin: &str) -> crate::error::Result<AccelRecord> {
    parse_text(text, origin)
}

fn parse_text(text: &str, origin: &str) -> crate::error::Result<AccelRecord> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'));
    let (h, head) = lines.next().ok_or(format!("{origin}: the file is empty"))?;
    let names: Vec<&str> = head
        .trim_start_matches('\u{feff}')
        .split(',')
        .map(str::trim)
        .collect();
    let cols = header(origin, h + 1, &names)?;
    let mut t = Vec::new();
    let mut data: Vec<Vec<f64>> = vec![Vec::new(); cols.len()];
    for (i, line) in lines {
        let v: Vec<&str> = line.split(',').map(str::trim).collect();
        if v.len() != names.len() {
            return Err(crate::Error::Invalid(format!(
                "{origin}:{}: expected {} columns ({}), got {}",
                i + 1,
                names.len(),
                names.join(","),
                v.len()
            )));
        }
        let num = |s: &str, k: usize, scale: f64| -> crate::error::Result<f64> {
            let x = s
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or(format!(
                    "{origin}:{}: `{}` in column `{}` is not a finite number",
                    i + 1,
                    quote(s),
                    names[k]
                ))?;
            if (x * scale).abs() > MAX_ACCEL && k > 0 {
                return Err(crate::Error::Invalid(format!(
                    "{origin}:{}: `{}` in column `{}` is beyond any vibration record \
                     (|a| <= {MAX_ACCEL:e} m/s2)",
                    i + 1,
                    quote(s),
                    names[k]
                )));
            }
            Ok(x * scale)
        };
        t.push(num(v[0], 0, 1.0)?);
        for (k, d) in data.iter_mut().enumerate() {
            d.push(num(v[k + 1], k + 1, cols[k].1)?);
        }
    }
    if t.len() < 2 {
        return Err(crate::Error::Invalid(format!(
            "{origin}: needs at least two samples"
        )));
    }
    let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    let uniform = t
        .windows(2)
        .all(|w| ((w[1] - w[0]) - dt).abs() <= 1e-6 * dt);
    if !(dt > 0.0) || !uniform {
        return Err(crate::Error::Invalid(format!(
            "{origin}: `time_s` must increase in uniform steps"
        )));
    }
    Ok(AccelRecord {
        fs_hz: 1.0 / dt,
        axes: cols.iter().map(|c| c.0).zip(data).collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows(head: &str, f: impl Fn(f64) -> String) -> String {
        let mut s = format!("{head}\n");
        for i in 0..8 {
            s += &format!("{},{}\n", i as f64 * 0.01, f(i as f64));
        }
        s
    }

    /// Issue 27 item 6: columns are read by name and unit (g scaled, order free), and a
    /// header that does not name them is refused.
    #[test]
    fn columns_are_read_by_name_and_unit() {
        let r = parse(&rows("time_s,az_g,ax_m_s2", |x| format!("{x},2")), "r.csv").unwrap();
        assert_eq!(r.axis(Axis::Z).unwrap()[3], 3.0 * G);
        assert_eq!(r.axis(Axis::X).unwrap()[3], 2.0);
        assert!((r.fs_hz - 100.0).abs() < 1e-9);
        for (head, why) in [
            (
                "hello world",
                "the first column must be `time_s`, got `hello world`",
            ),
            ("time_s,az_furlongs", "unknown column `az_furlongs`"),
            ("t_ms,az_m_s2", "time in milliseconds is not read"),
            ("time_s,az_g,az_m_s2", "axis of `az_m_s2` appears twice"),
            ("0,1", "the first line is data"),
        ] {
            let e = parse(&rows(head, |x| format!("{x}")), "r.csv")
                .unwrap_err()
                .to_string();
            assert!(e.starts_with("r.csv:1: ") && e.contains(why), "{head}: {e}");
        }
    }

    /// Issue 27 item 19: a bad sample names its line and column (not a header message),
    /// a huge value is refused before it overflows to NaN, a huge field is abbreviated.
    #[test]
    fn bad_samples_name_their_place() {
        let nan = parse(
            &rows("time_s,az_m_s2", |x| {
                if x == 4.0 {
                    "NaN".into()
                } else {
                    "1".into()
                }
            }),
            "r.csv",
        )
        .unwrap_err()
        .to_string();
        assert_eq!(
            nan,
            "r.csv:6: `NaN` in column `az_m_s2` is not a finite number"
        );
        let big = parse(
            &rows("time_s,az_m_s2", |x| {
                if x == 2.0 {
                    "1e300".into()
                } else {
                    "1".into()
                }
            }),
            "r.csv",
        )
        .unwrap_err()
        .to_string();
        assert!(
            big.starts_with("r.csv:4: `1e300` in column `az_m_s2` is beyond any vibration record"),
            "{big}"
        );
        let long = "9".repeat(5_000_000);
        let e = parse(&rows("time_s,az_m_s2", |_| long.clone() + "x"), "r.csv")
            .unwrap_err()
            .to_string();
        assert!(e.len() < 200, "{} bytes", e.len());
    }

    #[test]
    fn means_are_removed_and_reported() {
        let mut r = parse(
            &rows("time_s,az_g", |x| {
                format!("{}", 1.0 + if x % 2.0 == 0.0 { 0.1 } else { -0.1 })
            }),
            "r.csv",
        )
        .unwrap();
        let m = r.remove_means();
        assert!((m[0].1 - G).abs() < 1e-12, "{m:?}");
        assert!(r
            .axis(Axis::Z)
            .unwrap()
            .iter()
            .all(|x| (x.abs() - 0.1 * G).abs() < 1e-12));
    }
}
