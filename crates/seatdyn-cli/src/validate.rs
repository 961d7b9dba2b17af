//! The JSON gate: every number a command prints must be finite. The bounds every option
//! is checked against before anything is computed moved to `seatdyn_app::bounds` (so the
//! Python package checks the same ones); they are re-exported here for the commands not
//! yet moved into the application layer.

pub use seatdyn_app::bounds::*;

/// The first place in `v` that holds no finite number (serde_json turns NaN and ±inf into
/// `null`), as a JSON path.
pub fn first_null(v: &serde_json::Value) -> Option<String> {
    use serde_json::Value;
    match v {
        Value::Null => Some(String::new()),
        Value::Array(a) => a
            .iter()
            .enumerate()
            .find_map(|(i, x)| first_null(x).map(|p| format!("[{i}]{p}"))),
        Value::Object(m) => m
            .iter()
            .find_map(|(k, x)| first_null(x).map(|p| format!(".{k}{p}"))),
        Value::Number(n) if n.as_f64().is_some_and(|x| !x.is_finite()) => Some(String::new()),
        _ => None,
    }
}

/// Refuse a result that is not whole: every number the commands print must be finite.
/// The gates above are meant to make this unreachable; if it is reached, the user gets a
/// clean error naming the quantity instead of a `null` that a program would misread.
pub fn whole(v: &serde_json::Value) -> Result<(), String> {
    match first_null(v) {
        None => Ok(()),
        Some(p) => Err(not_finite(p.trim_start_matches('.'))),
    }
}

/// The message for a result whose number at JSON path `p` is not finite.
pub fn not_finite(p: &str) -> String {
    format!(
        "the result `{p}` is not a finite number for these inputs; nothing was printed              (the model or the options are beyond what double precision resolves)"
    )
}

/// Print `v` as one line of JSON, or pretty, after [`whole`].
pub fn print_json(v: &serde_json::Value, pretty: bool) -> Result<(), String> {
    whole(v)?;
    crate::stdout::json(v, pretty)
}
