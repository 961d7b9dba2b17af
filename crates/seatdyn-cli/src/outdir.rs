//! `report --out DIR`, written whole or not at all.
//!
//! The report is written into a hidden sibling `.<DIR>.partial-<pid>` and renamed onto
//! `DIR` only when every file is in place. An interrupted run leaves the old report as it
//! was and a folder whose name says it is partial; it never leaves a mix of old and new
//! files beside an old `index.html`. `DIR` is checked before anything is computed, so a
//! bad `--out` (a file, `/dev/null`, a folder of someone else's files) costs nothing.

use std::path::{Path, PathBuf};

/// Where the report goes: the final folder and the temporary sibling it is built in.
#[derive(Debug)]
pub struct Target {
    out: PathBuf,
    partial: PathBuf,
}

/// Check `out` and create the temporary sibling (which also proves the parent is writable).
///
/// An existing `out` must be a folder that is empty or holds only files of a previous
/// report (`known`): it is replaced as a whole, so anything else in it would be lost.
pub fn prepare(out: &Path, known: &[String]) -> Result<Target, String> {
    let shown = out.display();
    // A symbolic link to a folder stands for that folder: the report replaces the folder
    // it points to, and the link keeps pointing there (it was "not a folder").
    let resolved;
    let out = match std::fs::symlink_metadata(out) {
        Ok(m) if m.file_type().is_symlink() && out.is_dir() => {
            resolved = std::fs::canonicalize(out).map_err(|e| format!("--out {shown}: {e}"))?;
            resolved.as_path()
        }
        _ => out,
    };
    let name = out
        .file_name()
        .ok_or_else(|| format!("--out {shown}: name a folder (not `.`, `..` or `/`)"))?
        .to_string_lossy()
        .into_owned();
    if let Ok(meta) = std::fs::symlink_metadata(out) {
        if !meta.is_dir() {
            return Err(format!(
                "--out {shown}: exists and is not a folder; choose a new or empty folder"
            ));
        }
        if let Some(stray) = foreign_file(out, Path::new(""), known)? {
            return Err(format!(
                "--out {shown}: holds `{}`, which this report does not write (another \
                 report's file, or someone else's); the folder is replaced as a whole, so \
                 choose a new or empty folder",
                stray.display()
            ));
        }
    }
    let parent = match out.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent)
        .map_err(|e| format!("--out {shown}: cannot create {}: {e}", parent.display()))?;
    let partial = parent.join(format!(".{name}.partial-{}", std::process::id()));
    if partial.exists() {
        std::fs::remove_dir_all(&partial).map_err(|e| format!("{}: {e}", partial.display()))?;
    }
    std::fs::create_dir(&partial)
        .map_err(|e| format!("--out {shown}: cannot write in {}: {e}", parent.display()))?;
    if out.exists() {
        if let Err(e) = can_be_replaced(out, &partial) {
            let _ = std::fs::remove_dir_all(&partial);
            return Err(format!(
                "--out {shown}: the old report cannot be moved aside ({e}), so a new one could \
                 not replace it; choose another folder"
            ));
        }
    }
    Ok(Target {
        out: out.to_path_buf(),
        partial,
    })
}

/// Whether `commit` will be able to move the old report aside: rename it to the name
/// `commit` uses and straight back. A folder that is a mount point, or sits in an
/// append-only or sticky folder it may not leave, was found out only after computing the
/// whole report.
fn can_be_replaced(out: &Path, partial: &Path) -> std::io::Result<()> {
    let name = partial.file_name().unwrap_or_default().to_string_lossy();
    let probe = partial.with_file_name(name.replace(".partial-", ".probe-"));
    std::fs::rename(out, &probe)?;
    std::fs::rename(&probe, out)
}

/// The first file under `dir` (relative path `rel`) that a report does not write.
fn foreign_file(dir: &Path, rel: &Path, known: &[String]) -> Result<Option<PathBuf>, String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for e in entries {
        let e = e.map_err(|e| format!("{}: {e}", dir.display()))?;
        let r = rel.join(e.file_name());
        let is_dir = e.file_type().map(|t| t.is_dir()).unwrap_or(false);
        let key = r.to_string_lossy().replace('\\', "/");
        if is_dir {
            let prefix = format!("{key}/");
            if !known.iter().any(|k| k.starts_with(&prefix)) {
                return Ok(Some(r));
            }
            if let Some(f) = foreign_file(&e.path(), &r, known)? {
                return Ok(Some(f));
            }
        } else if !known.contains(&key) {
            return Ok(Some(r));
        }
    }
    Ok(None)
}

impl Target {
    /// The folder to write into.
    pub fn dir(&self) -> &Path {
        &self.partial
    }

    /// Put the finished report in place of `out` (the old one, if any, is removed after).
    pub fn commit(self) -> Result<(), String> {
        let old = self.partial.with_file_name(
            self.partial
                .file_name()
                .map(|n| n.to_string_lossy().replace(".partial-", ".old-"))
                .unwrap_or_default(),
        );
        let had_old = self.out.exists();
        if had_old {
            std::fs::rename(&self.out, &old)
                .map_err(|e| format!("--out {}: cannot replace: {e}", self.out.display()))?;
        }
        std::fs::rename(&self.partial, &self.out).map_err(|e| {
            format!(
                "--out {}: cannot rename into place: {e}",
                self.out.display()
            )
        })?;
        if had_old {
            let _ = std::fs::remove_dir_all(&old);
        }
        Ok(())
    }

    /// Remove the partial folder after a failed run (the old report stays).
    pub fn abandon(self) {
        let _ = std::fs::remove_dir_all(&self.partial);
    }
}

/// One output file written whole or not at all (every file output but `report --out`'s
/// folder): the bytes go to a hidden sibling `.<name>.partial-<pid>`, which is renamed onto
/// the file only once complete and flushed to disk. An interrupted or failed run leaves
/// the old file as it was (and at most a file whose name says it is partial); a failure
/// removes the partial file. Writing over a file the model was read from is refused
/// before anything is written ([`refuse_sources`]).
pub struct AtomicFile {
    path: PathBuf,
    partial: PathBuf,
    file: Option<std::io::BufWriter<std::fs::File>>,
    option: String,
}

impl AtomicFile {
    /// Start writing `path` for option `option` (named in every message).
    pub fn create(path: &Path, option: &str) -> Result<AtomicFile, String> {
        let shown = format!("{option} {}", path.display());
        if path == Path::new("-") {
            return Err(format!(
                "{shown}: `-` is not standard output here (the result goes there); name a file"
            ));
        }
        let name = path
            .file_name()
            .ok_or_else(|| format!("{shown}: name a file"))?
            .to_string_lossy()
            .into_owned();
        if path.is_dir() {
            return Err(format!("{shown}: is a folder; name a file"));
        }
        let parent = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let partial = parent.join(format!(".{name}.partial-{}", std::process::id()));
        let f = std::fs::File::create(&partial)
            .map_err(|e| format!("{shown}: cannot write in {}: {e}", parent.display()))?;
        Ok(AtomicFile {
            path: path.to_path_buf(),
            partial,
            file: Some(std::io::BufWriter::new(f)),
            option: option.to_string(),
        })
    }

    /// Append bytes.
    pub fn write(&mut self, bytes: &[u8]) -> Result<(), String> {
        use std::io::Write;
        let f = self.file.as_mut().expect("open until commit");
        f.write_all(bytes)
            .map_err(|e| format!("{} {}: {e}", self.option, self.path.display()))
    }

    /// Flush, sync and rename onto the target.
    pub fn commit(mut self) -> Result<(), String> {
        let shown = format!("{} {}", self.option, self.path.display());
        let f = self.file.take().expect("open until commit");
        let f = f
            .into_inner()
            .map_err(|e| format!("{shown}: {}", e.error()))?;
        f.sync_all().map_err(|e| format!("{shown}: {e}"))?;
        drop(f);
        std::fs::rename(&self.partial, &self.path)
            .map_err(|e| format!("{shown}: cannot rename into place: {e}"))
    }
}

impl Drop for AtomicFile {
    /// Not committed (an error, a panic): the partial file goes, the old file stays.
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = std::fs::remove_file(&self.partial);
        }
    }
}

/// Write `bytes` to `path` whole or not at all ([`AtomicFile`]).
pub fn write_file(path: &Path, option: &str, bytes: &[u8]) -> Result<(), String> {
    let mut f = AtomicFile::create(path, option)?;
    f.write(bytes)?;
    f.commit()
}

/// Refuse an output path that is a file this run reads (`reads`: what it is, and its
/// path) or another output of it (`outputs`: option and path): `simulate --excitation
/// record:X.csv --history X.csv` destroyed the measured record, `--history F --equations F`
/// wrote one file over the other.
pub fn refuse_overwrite(
    path: &Path,
    option: &str,
    reads: &[(&str, &str)],
    outputs: &[(&str, &str)],
) -> Result<(), String> {
    let same = |other: &str| {
        Path::new(other) == path
            || std::fs::canonicalize(path)
                .is_ok_and(|t| std::fs::canonicalize(other).is_ok_and(|c| c == t))
    };
    if let Some((what, p)) = reads.iter().find(|(_, p)| same(p)) {
        return Err(format!(
            "{option} {}: is {what} this run reads ({p}); choose another name",
            path.display()
        ));
    }
    if let Some((other, _)) = outputs.iter().find(|(o, p)| *o != option && same(p)) {
        return Err(format!(
            "{option} {}: {other} writes the same file; give each its own",
            path.display()
        ));
    }
    Ok(())
}

/// Refuse an output path that is one of the files the model was read from (its spec, a
/// part file): `export m.yaml --format json --out m.yaml` overwrote the spec.
pub fn refuse_sources(path: &Path, option: &str, sources: &[String]) -> Result<(), String> {
    let Ok(target) = std::fs::canonicalize(path) else {
        return Ok(()); // a new file cannot be a source
    };
    for s in sources {
        if std::fs::canonicalize(s).is_ok_and(|c| c == target) {
            return Err(format!(
                "{option} {}: is a file the model was read from ({s}); choose another name",
                path.display()
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(tag: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("seatdyn-outdir-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn known() -> Vec<String> {
        vec!["index.html".into(), "figures/a.svg".into()]
    }

    #[test]
    fn a_finished_report_replaces_the_old_one_whole() {
        let base = scratch("commit");
        let out = base.join("report");
        std::fs::create_dir_all(out.join("figures")).unwrap();
        std::fs::write(out.join("index.html"), "old").unwrap();
        std::fs::write(out.join("figures/a.svg"), "old").unwrap();
        let t = prepare(&out, &known()).unwrap();
        // While the new report is written, the old one is untouched.
        std::fs::write(t.dir().join("index.html"), "new").unwrap();
        assert_eq!(
            std::fs::read_to_string(out.join("index.html")).unwrap(),
            "old"
        );
        t.commit().unwrap();
        assert_eq!(
            std::fs::read_to_string(out.join("index.html")).unwrap(),
            "new"
        );
        // No old file survives beside the new index, and no temporary folder is left.
        assert!(!out.join("figures/a.svg").exists());
        let left: Vec<_> = std::fs::read_dir(&base).unwrap().flatten().collect();
        assert_eq!(left.len(), 1, "{left:?}");
        let _ = std::fs::remove_dir_all(&base);
    }

    #[test]
    fn an_interrupted_run_leaves_the_old_report_and_a_partial_folder_that_says_so() {
        let base = scratch("abandon");
        let out = base.join("report");
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("index.html"), "old").unwrap();
        let t = prepare(&out, &known()).unwrap();
        std::fs::write(t.dir().join("index.html"), "half").unwrap();
        let partial = t.dir().to_path_buf();
        // An interrupt is the process dying here: nothing renames the partial folder.
        std::mem::forget(t);
        assert_eq!(
            std::fs::read_to_string(out.join("index.html")).unwrap(),
            "old"
        );
        assert!(partial
            .file_name()
            .unwrap()
            .to_string_lossy()
            .contains(".partial-"));
        let _ = std::fs::remove_dir_all(&base);
    }

    #[test]
    fn an_old_report_that_cannot_be_moved_is_refused_before_computing() {
        // An append-only parent lets the partial folder be created but not the old report
        // be renamed: `commit` would fail after the whole report was computed.
        let root = scratch("append-only");
        let out = root.join("report");
        std::fs::create_dir_all(out.join("figures")).unwrap();
        std::fs::write(out.join("index.html"), "old").unwrap();
        let chattr = |flag: &str| {
            std::process::Command::new("chattr")
                .args([flag, root.to_str().unwrap()])
                .status()
                .is_ok_and(|s| s.success())
        };
        if !chattr("+a") {
            eprintln!("skipped: chattr +a needs CAP_LINUX_IMMUTABLE");
            return;
        }
        let r = prepare(&out, &known());
        chattr("-a");
        let e = r.expect_err("refused");
        assert!(e.contains("cannot be moved aside"), "{e}");
        assert_eq!(
            std::fs::read_to_string(out.join("index.html")).unwrap(),
            "old"
        );
        let left: Vec<_> = std::fs::read_dir(&root).unwrap().collect();
        // The partial folder (which the append-only folder would not let go) may stay;
        // the old report is untouched.
        assert!(left.len() <= 2, "{left:?}");
        let _ = std::fs::remove_dir_all(&root);
    }

    #[test]
    fn a_bad_out_is_refused_before_anything_is_written() {
        let base = scratch("bad");
        let file = base.join("file");
        std::fs::write(&file, "x").unwrap();
        assert!(prepare(&file, &known())
            .unwrap_err()
            .contains("not a folder"));
        let foreign = base.join("mine");
        std::fs::create_dir_all(&foreign).unwrap();
        std::fs::write(foreign.join("notes.txt"), "x").unwrap();
        assert!(prepare(&foreign, &known())
            .unwrap_err()
            .contains("notes.txt"));
        assert!(prepare(Path::new("/"), &known()).is_err());
        assert_eq!(std::fs::read_dir(&base).unwrap().count(), 2);
        let _ = std::fs::remove_dir_all(&base);
    }
}
