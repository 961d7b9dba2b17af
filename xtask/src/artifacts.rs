//! The one path every generated artifact takes (rust-analyzer's `ensure_file_contents`):
//! given the contents its sources produce, either write the file if it differs, or — in
//! check mode — report it as stale without touching it.

use std::fmt;
use std::path::{Path, PathBuf};

/// What happened to (or, in check mode, would happen to) one file.
pub enum Ensured {
    Updated(PathBuf),
    Removed(PathBuf),
    Stale(PathBuf),
    Missing(PathBuf),
    /// In check mode: a file in a generated folder that nothing produces.
    Extra(PathBuf),
}

impl fmt::Display for Ensured {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Ensured::Updated(p) => write!(f, "updated {}", p.display()),
            Ensured::Removed(p) => write!(f, "removed {}", p.display()),
            Ensured::Stale(p) => write!(f, "{} is stale", p.display()),
            Ensured::Missing(p) => write!(f, "{} is missing", p.display()),
            Ensured::Extra(p) => write!(f, "{} is not produced by any source", p.display()),
        }
    }
}

/// Makes `root/rel` hold `contents`; with `check`, only reports whether it does.
/// `None`: already up to date.
pub fn ensure_file_contents(
    root: &Path,
    rel: &Path,
    contents: &str,
    check: bool,
) -> Result<Option<Ensured>, String> {
    let path = root.join(rel);
    let current = std::fs::read_to_string(&path).ok();
    if current.as_deref() == Some(contents) {
        return Ok(None);
    }
    if check {
        return Ok(Some(match current {
            Some(_) => Ensured::Stale(rel.to_path_buf()),
            None => Ensured::Missing(rel.to_path_buf()),
        }));
    }
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(&path, contents).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(Some(Ensured::Updated(rel.to_path_buf())))
}

/// Files in the generated folder `dir` that are not in `produced` are removed (or, with
/// `check`, reported).
pub fn ensure_no_extra_files(
    root: &Path,
    dir: &Path,
    produced: &[&Path],
    check: bool,
) -> Result<Vec<Ensured>, String> {
    let mut out = Vec::new();
    let Ok(entries) = std::fs::read_dir(root.join(dir)) else {
        return Ok(out);
    };
    let mut extra: Vec<PathBuf> = entries
        .flatten()
        .map(|e| dir.join(e.file_name()))
        .filter(|p| !produced.contains(&p.as_path()))
        .collect();
    extra.sort();
    for p in extra {
        if check {
            out.push(Ensured::Extra(p));
        } else {
            std::fs::remove_file(root.join(&p)).map_err(|e| format!("{}: {e}", p.display()))?;
            out.push(Ensured::Removed(p));
        }
    }
    Ok(out)
}
