//! `--csv` tables: ASCII headers naming the quantity and its unit (`freq_hz`, `x1_mag`,
//! `x1_phase_deg`), one number per numeric cell printed shortest-round-trip (`{:?}` of f64:
//! `0.15`, `1e-7`), never NaN or text in a numeric column.

use serde_json::Value;

/// How a command prints its result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Out {
    Text,
    Json,
    Csv,
}

impl Out {
    /// From the `--json` and `--csv` flags (clap makes them exclusive).
    pub fn from_flags(json: bool, csv: bool) -> Self {
        match (json, csv) {
            (_, true) => Out::Csv,
            (true, _) => Out::Json,
            _ => Out::Text,
        }
    }
}

/// A result of the application layer as JSON (the one place the CLI turns a result type
/// into a document; `validate::whole` then refuses any non-finite number in it).
pub fn value<T: serde::Serialize>(r: &T) -> Result<Value, String> {
    serde_json::to_value(r).map_err(|e| format!("internal error: the result is not JSON: {e}"))
}

/// A numeric cell; non-finite values are refused (nothing is printed).
pub fn num(x: f64) -> Result<String, String> {
    if x.is_finite() {
        Ok(format!("{x:?}"))
    } else {
        Err("a result is not a finite number for these inputs; nothing was printed".into())
    }
}

/// A header cell: ASCII letters, digits, `_` and `.` (the names come from specs, which
/// allow no other character, and from the runtime's `<site>.<axis>`/`<joint>.<axis>`
/// names; docs/json.md "Names": a CSV header keeps the dot, so a CSV column and its JSON
/// key are one string). Anything else, which no spec can write, becomes `_`.
pub fn name(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' || c == '.' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// Header and numeric rows as CSV text.
pub fn table(head: &[String], rows: &[Vec<f64>]) -> Result<String, String> {
    let mut s = head.join(",") + "\n";
    for r in rows {
        let cells: Vec<String> = r.iter().map(|x| num(*x)).collect::<Result<_, _>>()?;
        s += &(cells.join(",") + "\n");
    }
    Ok(s)
}

/// The numeric leaves of a JSON document as `quantity,value` rows, the quantity its path
/// (`a_w_m_s2.seat.z`, `per_freq_w.3`); strings and booleans are left out (the JSON has them).
pub fn leaves(v: &Value) -> Result<String, String> {
    fn walk(v: &Value, path: &str, out: &mut Vec<(String, f64)>) {
        let join = |k: &str| {
            if path.is_empty() {
                k.to_string()
            } else {
                format!("{path}.{k}")
            }
        };
        match v {
            Value::Number(n) => out.push((path.to_string(), n.as_f64().unwrap_or(f64::NAN))),
            Value::Object(m) => m.iter().for_each(|(k, x)| walk(x, &join(k), out)),
            Value::Array(a) => a
                .iter()
                .enumerate()
                .for_each(|(i, x)| walk(x, &join(&i.to_string()), out)),
            _ => {}
        }
    }
    let mut rows = Vec::new();
    walk(v, "", &mut rows);
    // Integers (a seed, a count) print as integers.
    let cell = |x: f64| {
        if x.fract() == 0.0 && x.abs() < 9.007_199_254_740_992e15 {
            Ok(format!("{}", x as i64))
        } else {
            num(x)
        }
    };
    let mut s = String::from("quantity,value\n");
    for (k, x) in rows {
        // A path may hold a spec name; keep it one CSV cell.
        let k: String = k
            .chars()
            .map(|c| {
                if c == ',' || c == '"' || !c.is_ascii() {
                    '_'
                } else {
                    c
                }
            })
            .collect();
        s += &format!("{k},{}\n", cell(x)?);
    }
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_shortest() {
        assert_eq!(num(0.15).unwrap(), "0.15");
        assert_eq!(num(0.05 + 0.1).unwrap(), "0.15000000000000002");
        assert_eq!(num(1e-7).unwrap(), "1e-7");
        assert_eq!(num(2.0).unwrap(), "2.0");
        for x in [1.0 / 3.0, 6.02214076e23, -2.5e-300] {
            assert_eq!(num(x).unwrap().parse::<f64>().unwrap(), x);
        }
        assert!(num(f64::NAN).is_err() && num(f64::INFINITY).is_err());
    }

    #[test]
    fn leaves_flatten_numbers_only() {
        let v = serde_json::json!({"a": {"b": 1.5, "s": "text"}, "l": [2, 3], "t": true});
        assert_eq!(
            leaves(&v).unwrap(),
            "quantity,value\na.b,1.5\nl.0,2\nl.1,3\n"
        );
    }
}
