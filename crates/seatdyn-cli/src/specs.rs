//! The shipped specs, embedded so the binary can compose built-in models with a vehicle (or
//! derive them at run time) without the repository at hand. `tests/cli.rs` checks that
//! every file under `model-spec/` is listed here.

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

/// Read a spec: an embedded file by its repository path, else the file system. For the
/// built-in models, whose compiled code was generated from the embedded copies.
pub fn read(p: &Path) -> std::io::Result<String> {
    let n = normalise(p);
    match FILES.iter().find(|(f, _)| Path::new(f) == n) {
        Some((_, text)) => Ok(text.to_string()),
        None if !p.exists() => match FILES.iter().find(|(f, _)| n.ends_with(f)) {
            // A shipped path written under another folder (a model file `seatdyn fit
            // --write-edit` wrote for a built-in model): the embedded copy.
            Some((_, text)) => Ok(text.to_string()),
            None => read_bounded(p, MAX_SPEC_BYTES),
        },
        None => read_bounded(p, MAX_SPEC_BYTES),
    }
}

/// The repository path of a shipped spec file `p` names (`model-spec/…`), if it does.
pub fn shipped_path(p: &Path) -> Option<String> {
    let n = normalise(p);
    FILES
        .iter()
        .find(|(f, _)| n.ends_with(f))
        .map(|(f, _)| f.to_string())
}

/// Read a spec the user named by path: the file on disk, however it is spelled (relative
/// or absolute), so an edited copy is what runs; the embedded copy only for a shipped
/// file that is not on disk (the default vehicle outside the repository).
pub fn read_disk_first(p: &Path) -> std::io::Result<String> {
    if p.exists() {
        read_bounded(p, MAX_SPEC_BYTES)
    } else {
        read(p)
    }
}

/// The largest spec file read: the shipped human model is 20 kB.
pub const MAX_SPEC_BYTES: u64 = 4 << 20;
/// The largest CSV (road PSD, measured record) read: 16 Mi samples of three columns.
pub const MAX_CSV_BYTES: u64 = 1 << 30;

/// Read a regular file of at most `limit` bytes as UTF-8. Devices, pipes and folders are
/// refused before reading (`/dev/zero` would never end), and a file that grows past the
/// limit while read is refused too.
pub fn read_bounded(p: &Path, limit: u64) -> std::io::Result<String> {
    use std::io::{Error, ErrorKind, Read};
    let meta = std::fs::metadata(p)?;
    if !meta.is_file() {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            "not a regular file (a device, pipe or folder)",
        ));
    }
    let too_big = || {
        Error::new(
            ErrorKind::InvalidInput,
            format!("larger than {} MiB", limit >> 20),
        )
    };
    if meta.len() > limit {
        return Err(too_big());
    }
    let mut bytes = Vec::new();
    std::fs::File::open(p)?
        .take(limit + 1)
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(too_big());
    }
    String::from_utf8(bytes)
        .map_err(|e| Error::new(ErrorKind::InvalidData, format!("not UTF-8 text: {e}")))
}
