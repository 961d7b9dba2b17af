//! The models `seatdyn seat-test` composes from the one the user names: the seat with
//! another occupant (`--occupant`), and the seat with the 75 kg inert mass of the damping
//! test. Both keep the model's parts that are not `role: occupant` (its seat and any
//! vehicle, with their `set:`/`edit:` as written) and add one part file, by writing a
//! model file in memory beside the original (so its relative paths resolve as before).

use crate::error::{Error, Result};
use crate::specs::{self, Read};
use seatdyn_core::ModelDescription;
use std::path::{Path, PathBuf};

/// The shipped inert mass (docs/spec.md; `model-spec/parts/inert-mass-75kg.yaml`).
pub const INERT_MASS: &str = "model-spec/parts/inert-mass-75kg.yaml";

type Reader<'a> = &'a Read<'a>;

/// The model file of `arg` (a built-in name's embedded spec, or the path itself); the
/// caller reads it through [`specs::for_model`].
fn source(arg: &str) -> PathBuf {
    PathBuf::from(specs::path_of(arg))
}

/// A part file named by `--occupant`: a shipped occupant by name (`human` or one of
/// `model-spec/parts/occupants/`), else a file the front end gave as an absolute path
/// (`canonical`, the CLI's resolution of what the user typed, when it is a file).
pub fn occupant_part(name: &str, canonical: Option<&str>) -> Result<String> {
    let shipped: Vec<(&str, String)> =
        std::iter::once(("human", "model-spec/parts/human.yaml".to_string()))
            .chain(specs::FILES.iter().filter_map(|(f, _)| {
                let stem = f
                    .strip_prefix("model-spec/parts/occupants/")?
                    .strip_suffix(".yaml")?;
                Some((stem, f.to_string()))
            }))
            .collect();
    match (shipped.iter().find(|(n, _)| *n == name), canonical) {
        // Absolute, so it resolves from any model's folder; not on disk, the reader serves
        // the embedded copy.
        (Some((_, f)), _) => Ok(format!("/{f}")),
        (None, Some(file)) => Ok(file.to_string()),
        (None, None) => Err(Error::option(
            "--occupant",
            format!(
                "--occupant {name}: neither a part file nor a shipped occupant{} (shipped: {})",
                seatdyn_core::suggest::did_you_mean(name, shipped.iter().map(|(n, _)| *n)),
                shipped
                    .iter()
                    .map(|(n, _)| *n)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )),
    }
}

/// The top-level `role:` of the part file at `path`.
fn part_role(path: &Path, read: Reader) -> Result<Option<String>> {
    let at = |e: &dyn std::fmt::Display| Error::Spec(format!("{}: {e}", path.display()));
    let text = read(path).map_err(|e| at(&e))?;
    let node = marked_yaml::parse_yaml(0, &text).map_err(|e| at(&e))?;
    Ok(node
        .as_mapping()
        .and_then(|m| m.get_scalar("role"))
        .map(|s| s.as_str().to_string()))
}

/// The text of a model with `arg`'s non-occupant parts and `part` (a path) instead.
fn model_text(model: &Path, read: Reader, part: &str, suffix: &str) -> Result<String> {
    let where_ = model.display();
    let at = |m: String| Error::Spec(format!("{where_}{m}"));
    let text = read(model).map_err(|e| at(format!(": {e}")))?;
    let root = marked_yaml::parse_yaml(0, &text).map_err(|e| at(format!(": {e}")))?;
    let map = root
        .as_mapping()
        .ok_or_else(|| at(": not a model file".into()))?;
    let name = map.get_scalar("model").map_or("model", |s| s.as_str());
    let parts = map
        .get_sequence("parts")
        .ok_or_else(|| at(": no `parts:` list".into()))?;
    let lines: Vec<&str> = text.lines().collect();
    let starts: Vec<usize> = parts
        .iter()
        .map(|n| n.span().start().map_or(0, |m| m.line()))
        .collect();
    if starts.contains(&0) || starts.windows(2).any(|w| w[0] >= w[1]) {
        return Err(at(
            ": seat-test needs `parts:` as a block list, one part per item".into(),
        ));
    }
    // The block ends at the next line starting in column 1 (another top-level key).
    let last = *starts.last().unwrap_or(&1);
    let end = (last..lines.len())
        .find(|&i| {
            let l = lines[i];
            !l.is_empty() && !l.starts_with([' ', '#', '-', '\t'])
        })
        .unwrap_or(lines.len());
    let dir = model.parent().unwrap_or(Path::new(""));
    let mut out = format!("model: {name}-{suffix}\nparts:\n");
    let mut indent = String::from("  ");
    for (i, item) in parts.iter().enumerate() {
        let file = item
            .as_mapping()
            .and_then(|m| m.get_scalar("file"))
            .ok_or_else(|| at(format!(":{}: a part without `file:`", starts[i])))?;
        let (from, to) = (starts[i] - 1, starts.get(i + 1).map_or(end, |s| s - 1));
        let first = lines[from];
        indent = first[..first.find('-').unwrap_or(0)].to_string();
        if part_role(&dir.join(file.as_str()), read)?.as_deref() == Some("occupant") {
            continue;
        }
        for l in &lines[from..to] {
            out.push_str(l);
            out.push('\n');
        }
    }
    out.push_str(&format!("{indent}- file: {part}\n"));
    Ok(out)
}

/// `arg`'s seat (and vehicle) parts with the part file `part` instead of its occupant,
/// about the drawn reference with the laws kept; `suffix` names the composed model.
pub fn with_part(arg: &str, part: &str, suffix: &str, read: Reader) -> Result<ModelDescription> {
    let model = source(arg);
    let text = model_text(&model, read, part, suffix)?;
    let virtual_path = model.with_file_name(format!("{suffix}.seat-test.yaml"));
    let vp = virtual_path.clone();
    let reader = move |p: &Path| -> std::io::Result<String> {
        if p == vp {
            Ok(text.clone())
        } else {
            read(p)
        }
    };
    let resolved = seatdyn_spec::load_model_with(&virtual_path, &reader)
        .map_err(|e| Error::Spec(e.to_string()))?;
    Ok(seatdyn_derive::derive(&resolved)
        .map_err(|e| Error::Spec(e.to_string()))?
        .description)
}
