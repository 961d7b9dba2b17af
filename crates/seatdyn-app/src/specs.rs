//! The shipped specs, embedded so every front end (the CLI, the Python package) can compose
//! built-in models with a vehicle (or derive them at run time) without the repository at
//! hand. One copy for all of them: before, the Python package compiled the CLI's file by
//! `#[path]`. `crates/seatdyn-cli/tests/cli.rs` checks that every file under `model-spec/`
//! is listed here. No file is read here: the readers below wrap the front end's.

use std::path::{Component, Path, PathBuf};

pub const FILES: &[(&str, &str)] = &[
    (
        "model-spec/parts/human.yaml",
        include_str!("../../../model-spec/parts/human.yaml"),
    ),
    (
        "model-spec/examples/suspension-endstops.yaml",
        include_str!("../../../model-spec/examples/suspension-endstops.yaml"),
    ),
    (
        "model-spec/examples/parts/seat-cushions-foam.yaml",
        include_str!("../../../model-spec/examples/parts/seat-cushions-foam.yaml"),
    ),
    (
        "model-spec/parts/inert-mass-75kg.yaml",
        include_str!("../../../model-spec/parts/inert-mass-75kg.yaml"),
    ),
    (
        "model-spec/seat-test/input-classes.yaml",
        include_str!("../../../model-spec/seat-test/input-classes.yaml"),
    ),
    (
        "model-spec/parts/seat-cushions.yaml",
        include_str!("../../../model-spec/parts/seat-cushions.yaml"),
    ),
    (
        "model-spec/parts/seat-frame-rigid.yaml",
        include_str!("../../../model-spec/parts/seat-frame-rigid.yaml"),
    ),
    (
        "model-spec/parts/seat-hard.yaml",
        include_str!("../../../model-spec/parts/seat-hard.yaml"),
    ),
    (
        "model-spec/parts/seat-suspension.yaml",
        include_str!("../../../model-spec/parts/seat-suspension.yaml"),
    ),
    (
        "model-spec/parts/occupants/allen2.yaml",
        include_str!("../../../model-spec/parts/occupants/allen2.yaml"),
    ),
    (
        "model-spec/parts/occupants/boileau-rakheja4.yaml",
        include_str!("../../../model-spec/parts/occupants/boileau-rakheja4.yaml"),
    ),
    (
        "model-spec/parts/occupants/coermann1.yaml",
        include_str!("../../../model-spec/parts/occupants/coermann1.yaml"),
    ),
    (
        "model-spec/parts/occupants/suggs3.yaml",
        include_str!("../../../model-spec/parts/occupants/suggs3.yaml"),
    ),
    (
        "model-spec/parts/occupants/wan-schimmels4.yaml",
        include_str!("../../../model-spec/parts/occupants/wan-schimmels4.yaml"),
    ),
    (
        "model-spec/parts/occupants/wei-griffin1.yaml",
        include_str!("../../../model-spec/parts/occupants/wei-griffin1.yaml"),
    ),
    (
        "model-spec/parts/occupants/wei-griffin2.yaml",
        include_str!("../../../model-spec/parts/occupants/wei-griffin2.yaml"),
    ),
    (
        "model-spec/models/allen2-cushions.yaml",
        include_str!("../../../model-spec/models/allen2-cushions.yaml"),
    ),
    (
        "model-spec/models/allen2-hard.yaml",
        include_str!("../../../model-spec/models/allen2-hard.yaml"),
    ),
    (
        "model-spec/models/allen2-suspension.yaml",
        include_str!("../../../model-spec/models/allen2-suspension.yaml"),
    ),
    (
        "model-spec/models/boileau-rakheja4-cushions.yaml",
        include_str!("../../../model-spec/models/boileau-rakheja4-cushions.yaml"),
    ),
    (
        "model-spec/models/boileau-rakheja4-hard.yaml",
        include_str!("../../../model-spec/models/boileau-rakheja4-hard.yaml"),
    ),
    (
        "model-spec/models/boileau-rakheja4-suspension.yaml",
        include_str!("../../../model-spec/models/boileau-rakheja4-suspension.yaml"),
    ),
    (
        "model-spec/models/case1-0.yaml",
        include_str!("../../../model-spec/models/case1-0.yaml"),
    ),
    (
        "model-spec/models/case1-21.yaml",
        include_str!("../../../model-spec/models/case1-21.yaml"),
    ),
    (
        "model-spec/models/case2-0.yaml",
        include_str!("../../../model-spec/models/case2-0.yaml"),
    ),
    (
        "model-spec/models/case2-21.yaml",
        include_str!("../../../model-spec/models/case2-21.yaml"),
    ),
    (
        "model-spec/models/case3-0.yaml",
        include_str!("../../../model-spec/models/case3-0.yaml"),
    ),
    (
        "model-spec/models/case3-21.yaml",
        include_str!("../../../model-spec/models/case3-21.yaml"),
    ),
    (
        "model-spec/models/coermann1-cushions.yaml",
        include_str!("../../../model-spec/models/coermann1-cushions.yaml"),
    ),
    (
        "model-spec/models/coermann1-hard.yaml",
        include_str!("../../../model-spec/models/coermann1-hard.yaml"),
    ),
    (
        "model-spec/models/coermann1-suspension.yaml",
        include_str!("../../../model-spec/models/coermann1-suspension.yaml"),
    ),
    (
        "model-spec/models/suggs3-cushions.yaml",
        include_str!("../../../model-spec/models/suggs3-cushions.yaml"),
    ),
    (
        "model-spec/models/suggs3-hard.yaml",
        include_str!("../../../model-spec/models/suggs3-hard.yaml"),
    ),
    (
        "model-spec/models/suggs3-suspension.yaml",
        include_str!("../../../model-spec/models/suggs3-suspension.yaml"),
    ),
    (
        "model-spec/models/wan-schimmels4-cushions.yaml",
        include_str!("../../../model-spec/models/wan-schimmels4-cushions.yaml"),
    ),
    (
        "model-spec/models/wan-schimmels4-hard.yaml",
        include_str!("../../../model-spec/models/wan-schimmels4-hard.yaml"),
    ),
    (
        "model-spec/models/wan-schimmels4-suspension.yaml",
        include_str!("../../../model-spec/models/wan-schimmels4-suspension.yaml"),
    ),
    (
        "model-spec/models/wei-griffin1-cushions.yaml",
        include_str!("../../../model-spec/models/wei-griffin1-cushions.yaml"),
    ),
    (
        "model-spec/models/wei-griffin1-hard.yaml",
        include_str!("../../../model-spec/models/wei-griffin1-hard.yaml"),
    ),
    (
        "model-spec/models/wei-griffin1-suspension.yaml",
        include_str!("../../../model-spec/models/wei-griffin1-suspension.yaml"),
    ),
    (
        "model-spec/models/wei-griffin2-cushions.yaml",
        include_str!("../../../model-spec/models/wei-griffin2-cushions.yaml"),
    ),
    (
        "model-spec/models/wei-griffin2-hard.yaml",
        include_str!("../../../model-spec/models/wei-griffin2-hard.yaml"),
    ),
    (
        "model-spec/models/wei-griffin2-suspension.yaml",
        include_str!("../../../model-spec/models/wei-griffin2-suspension.yaml"),
    ),
    (
        "model-spec/vehicles/quarter-car.yaml",
        include_str!("../../../model-spec/vehicles/quarter-car.yaml"),
    ),
];

/// The embedded path of the default vehicle.
pub const QUARTER_CAR: &str = "model-spec/vehicles/quarter-car.yaml";

/// Spec path of a built-in model.
pub fn model_path(name: &str) -> Option<String> {
    let p = format!("model-spec/models/{name}.yaml");
    FILES.iter().any(|(f, _)| *f == p).then_some(p)
}

fn normalise(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    out
}

/// How a front end reads a file it was asked to (the CLI: the disk, bounded; Python: the
/// disk, recorded for pickling; a pickled model: its recorded copies).
pub type Read<'a> = dyn Fn(&Path) -> std::io::Result<String> + Sync + 'a;

/// The embedded copy of a shipped spec by its repository path, or by a path ending in one
/// (a model file `seatdyn fit --write-edit` wrote for a built-in model, in another folder).
fn embedded(p: &Path, suffix: bool) -> Option<&'static str> {
    let n = normalise(p);
    FILES
        .iter()
        .find(|(f, _)| {
            if suffix {
                n.ends_with(f)
            } else {
                Path::new(f) == n
            }
        })
        .map(|(_, t)| *t)
}

fn not_found(e: &std::io::Error) -> bool {
    e.kind() == std::io::ErrorKind::NotFound
}

/// Read for a built-in model, whose compiled code was generated from the embedded copies:
/// an embedded file by its repository path first, then `read`, then (when `read` finds
/// nothing) a shipped file named under another folder.
pub fn builtin_first<'a>(
    read: &'a Read<'a>,
) -> impl Fn(&Path) -> std::io::Result<String> + Sync + 'a {
    move |p: &Path| {
        if let Some(t) = embedded(p, false) {
            return Ok(t.to_string());
        }
        match read(p) {
            Err(e) if not_found(&e) => embedded(p, true).map(str::to_string).ok_or(e),
            other => other,
        }
    }
}

/// Read a spec the user named by path: `read` first (the file on disk, however it is
/// spelled, so an edited copy is what runs); the embedded copy only for a shipped file
/// `read` does not find (the default vehicle outside the repository).
pub fn disk_first<'a>(read: &'a Read<'a>) -> impl Fn(&Path) -> std::io::Result<String> + Sync + 'a {
    move |p: &Path| match read(p) {
        Err(e) if not_found(&e) => embedded(p, false)
            .or_else(|| embedded(p, true))
            .map(str::to_string)
            .ok_or(e),
        other => other,
    }
}

/// The reader for `model`'s specs: a built-in name's embedded files first, a path's
/// files from `read` first.
pub fn for_model<'a>(model: &str, read: &'a Read<'a>) -> Box<Read<'a>> {
    if model_path(model).is_some() {
        Box::new(builtin_first(read))
    } else {
        Box::new(disk_first(read))
    }
}

/// The spec path of `model`: a built-in model's embedded spec, or the path itself.
pub fn path_of(model: &str) -> String {
    model_path(model).unwrap_or_else(|| model.to_string())
}

/// The repository path of a shipped spec file `p` names (`model-spec/…`), if it does.
pub fn shipped_path(p: &Path) -> Option<String> {
    let n = normalise(p);
    FILES
        .iter()
        .find(|(f, _)| n.ends_with(f))
        .map(|(f, _)| f.to_string())
}

/// A shipped model file by its repository path (an example a report shows), read through
/// [`builtin_first`] and derived about its drawn reference.
pub fn shipped_model(path: &str, read: &Read) -> crate::Result<seatdyn_core::ModelDescription> {
    let spec = |e: &dyn std::fmt::Display| crate::Error::Spec(e.to_string());
    let reader = builtin_first(read);
    let model = seatdyn_spec::load_model_with(Path::new(path), &reader).map_err(|e| spec(&e))?;
    Ok(seatdyn_derive::derive(&model)
        .map_err(|e| spec(&e))?
        .description)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn nothing(_: &Path) -> std::io::Result<String> {
        Err(std::io::Error::new(std::io::ErrorKind::NotFound, "no disk"))
    }

    #[test]
    fn built_in_models_read_their_embedded_specs_without_a_disk() {
        let read = builtin_first(&nothing);
        let text = read(Path::new("model-spec/models/case3-21.yaml")).unwrap();
        let shipped = FILES
            .iter()
            .find(|(f, _)| f.ends_with("case3-21.yaml"))
            .unwrap();
        assert_eq!(text, shipped.1);
        // Under another folder, as `fit --write-edit` names it.
        assert!(read(Path::new("/elsewhere/model-spec/parts/human.yaml")).is_ok());
        assert!(read(Path::new("model-spec/parts/nothing.yaml")).is_err());
    }

    #[test]
    fn a_path_reads_the_disk_first() {
        let disk = |_: &Path| Ok("edited".to_string());
        let read = disk_first(&disk);
        assert_eq!(
            read(Path::new("model-spec/parts/human.yaml")).unwrap(),
            "edited"
        );
        let read = disk_first(&nothing);
        assert_ne!(
            read(Path::new("model-spec/parts/human.yaml")).unwrap(),
            "edited"
        );
    }
}
