//! A model file that `edit:`s parameter values of another model (§1.2), so a fitted or
//! tuned model is a spec every command takes. The original model file is copied key by
//! key; each part reference's `file:` is rewritten by the caller's `relocate` (so it
//! resolves from where the new file will be), and the new values are merged into the
//! `edit: parameters:` of the part reference that defines them. Files are read through the
//! caller's `read`, as by [`crate::load_model_with`]; nothing is written here.

use crate::error::SpecError;
use marked_yaml::{LoaderOptions, Node};
use std::path::Path;

/// A parameter's new value, in `unit` (a spec unit, e.g. `N/m`).
#[derive(Clone, Debug, PartialEq)]
pub struct NewValue {
    /// The model's parameter name (after any `as:` prefix).
    pub name: String,
    /// The part that defines it (after any `as:` prefix): `seatdyn_core::Param::part`.
    pub part: String,
    pub value: f64,
    pub unit: String,
}

fn parse(shown: &str, text: &str) -> Result<Node, SpecError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let opts = LoaderOptions::default().toplevel_mapping();
    marked_yaml::parse_yaml_with_options(0, text, opts)
        .map_err(|e| SpecError::in_file(shown, format!("YAML syntax error: {e}")))
}

/// A scalar as YAML: plain when it reads back as itself, else double-quoted.
fn scalar(s: &str) -> String {
    let plain = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || " _.+-$*/()^".contains(c))
        && !s.starts_with([' ', '*'])
        && (!s.starts_with('-') || s[1..].starts_with(|c: char| c.is_ascii_digit() || c == '.'))
        && !s.ends_with(' ');
    if plain {
        s.to_string()
    } else {
        let mut q = String::from("\"");
        for c in s.chars() {
            match c {
                '"' => q.push_str("\\\""),
                '\\' => q.push_str("\\\\"),
                '\n' => q.push_str("\\n"),
                c => q.push(c),
            }
        }
        q + "\""
    }
}

/// Any node in flow style.
fn flow(n: &Node) -> String {
    match n {
        Node::Scalar(s) => scalar(s.as_str()),
        Node::Sequence(v) => format!("[{}]", v.iter().map(flow).collect::<Vec<_>>().join(", ")),
        Node::Mapping(m) => format!(
            "{{{}}}",
            m.iter()
                .map(|(k, v)| format!("{}: {}", scalar(k.as_str()), flow(v)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The part name a part reference composes: the part file's `part:` with the `as:` prefix.
fn part_name(
    file: &Path,
    prefix: Option<&str>,
    read: &dyn Fn(&Path) -> std::io::Result<String>,
) -> Result<String, SpecError> {
    let shown = file.display().to_string();
    let text =
        read(file).map_err(|e| SpecError::in_file(&shown, format!("cannot read file: {e}")))?;
    let node = parse(&shown, &text)?;
    let name = node
        .as_mapping()
        .and_then(|m| m.get_scalar("part"))
        .map(|s| s.as_str().to_string())
        .ok_or_else(|| SpecError::in_file(&shown, "not a part file: no `part:` key"))?;
    Ok(match prefix {
        Some(p) => format!("{p}_{name}"),
        None => name,
    })
}

/// One part reference, its file relocated and the values of its part merged into its edit.
fn part_entry(
    entry: &Node,
    dir: &Path,
    read: &dyn Fn(&Path) -> std::io::Result<String>,
    relocate: &dyn Fn(&Path) -> String,
    values: &[NewValue],
    used: &mut [bool],
) -> Result<String, SpecError> {
    let m = entry
        .as_mapping()
        .ok_or_else(|| SpecError::in_file("model", "a part reference is not a mapping"))?;
    let file = m
        .get_scalar("file")
        .ok_or_else(|| SpecError::in_file("model", "a part reference has no `file:`"))?;
    let path = dir.join(file.as_str());
    let prefix = m.get_scalar("as").map(|s| s.as_str());
    let name = part_name(&path, prefix, read)?;
    let mine: Vec<usize> = (0..values.len())
        .filter(|&i| values[i].part == name)
        .collect();
    let mut lines = vec![format!("  - file: {}", scalar(&relocate(&path)))];
    for (k, v) in m
        .iter()
        .filter(|(k, _)| !matches!(k.as_str(), "file" | "edit"))
    {
        lines.push(format!("    {}: {}", scalar(k.as_str()), flow(v)));
    }
    let edit = m.get_mapping("edit");
    let mut parts: Vec<String> = Vec::new();
    let mut params: Vec<String> = Vec::new();
    if let Some(e) = edit {
        for (k, v) in e.iter() {
            if k.as_str() == "parameters" {
                for (pk, pv) in v.as_mapping().into_iter().flat_map(|pm| pm.iter()) {
                    if !mine.iter().any(|&i| values[i].name == pk.as_str()) {
                        params.push(format!("{}: {}", scalar(pk.as_str()), flow(pv)));
                    }
                }
            } else {
                parts.push(format!("{}: {}", scalar(k.as_str()), flow(v)));
            }
        }
    }
    for &i in &mine {
        let v = &values[i];
        used[i] = true;
        params.push(format!(
            "{}: {{value: {}, unit: {}}}",
            scalar(&v.name),
            v.value,
            scalar(&v.unit)
        ));
    }
    if !params.is_empty() {
        parts.insert(0, format!("parameters: {{{}}}", params.join(", ")));
    }
    if !parts.is_empty() {
        lines.push(format!("    edit: {{{}}}", parts.join(", ")));
    }
    Ok(lines.join("\n"))
}

/// The text of a model file named `name` that is the model at `model` with `values`
/// edited in; `header` is written as a comment above it.
pub fn parameter_edit(
    model: &Path,
    read: &dyn Fn(&Path) -> std::io::Result<String>,
    relocate: &dyn Fn(&Path) -> String,
    name: &str,
    header: &str,
    values: &[NewValue],
) -> Result<String, SpecError> {
    let shown = model.display().to_string();
    let text =
        read(model).map_err(|e| SpecError::in_file(&shown, format!("cannot read file: {e}")))?;
    let node = parse(&shown, &text)?;
    let top = node.as_mapping().expect("a top-level mapping");
    let dir = model.parent().unwrap_or(Path::new(""));
    let mut out: String = header.lines().map(|l| format!("# {l}\n")).collect();
    let mut used = vec![false; values.len()];
    for (k, v) in top.iter() {
        match k.as_str() {
            "model" => out += &format!("model: {}\n", scalar(name)),
            "parts" => {
                out += "parts:\n";
                let seq = v
                    .as_sequence()
                    .ok_or_else(|| SpecError::in_file(&shown, "`parts:` is not a list"))?;
                for e in seq.iter() {
                    out += &part_entry(e, dir, read, relocate, values, &mut used)?;
                    out += "\n";
                }
            }
            key => out += &format!("{}: {}\n", scalar(key), flow(v)),
        }
    }
    if let Some(i) = used.iter().position(|u| !u) {
        return Err(SpecError::in_file(
            &shown,
            format!(
                "parameter `{}` belongs to part `{}`, which no part reference of the model composes",
                values[i].name, values[i].part
            ),
        ));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scalars_stay_plain_only_when_they_read_back_as_themselves() {
        assert_eq!(scalar("$recline + 90"), "$recline + 90");
        assert_eq!(scalar("21"), "21");
        assert_eq!(scalar("Case 1: hard"), "\"Case 1: hard\"");
        assert_eq!(scalar("-3"), "-3");
        assert_eq!(scalar("- x"), "\"- x\"");
        assert_eq!(scalar(""), "\"\"");
    }
}
