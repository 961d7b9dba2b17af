//! `seatdyn export`: the model for another tool (Octave/MATLAB, Python, an FMI 2.0 FMU, JSON,
//! CSV), computed by `seatdyn_app::export`; this module writes the files (atomically, never
//! over a file the model was read from) and, for an FMU, compiles its C source with the
//! system's C compiler.

use seatdyn_app::export::{Exported, FmuBuild, Format, Request};
use std::path::{Path, PathBuf};

/// Export `model` (with `--param` overrides as the defaults) as `format` into `out`; returns
/// the paths written.
pub fn run(
    model: &str,
    params: &[String],
    format: &str,
    out: &Path,
) -> Result<Vec<PathBuf>, String> {
    let req = Request {
        model,
        params,
        format: Format::parse(format)?,
        gravity: crate::model::gravity_requested(),
    };
    let e = seatdyn_app::export::run(&req, &crate::files::read_spec)?;
    write_all(&e, out)
}

fn write_all(e: &Exported, out: &Path) -> Result<Vec<PathBuf>, String> {
    let sources = &e.sources;
    match e.format {
        Format::Matlab => {
            if out == Path::new("-") {
                return Err("--out: matlab writes three function files; name a folder".into());
            }
            std::fs::create_dir_all(out)
                .map_err(|err| format!("--out {}: {err}", out.display()))?;
            e.files
                .iter()
                .map(|f| write(&out.join(&f.name), &f.bytes, sources))
                .collect()
        }
        Format::Json => {
            let json = e.json.as_ref().expect("a json export has its content");
            let text = serde_json::to_string_pretty(json).map_err(|err| err.to_string())?;
            emit(
                out,
                &format!("{}.json", e.module),
                format!("{text}\n").as_bytes(),
                sources,
            )
        }
        Format::Python | Format::Csv => {
            let f = &e.files[0];
            emit(out, &f.name, &f.bytes, sources)
        }
        Format::Fmu => {
            if out == Path::new("-") {
                return Err("--out: an FMU is a binary archive; name a file".into());
            }
            let build = e.fmu.as_ref().expect("an fmu export has its sources");
            let bytes = build_fmu(build)?;
            let path = target(out, &build.file_name());
            write(&path, &bytes, sources).map(|p| vec![p])
        }
    }
}

/// `out` itself, or `out/default` when `out` is a folder.
fn target(out: &Path, default: &str) -> PathBuf {
    if out.is_dir() {
        out.join(default)
    } else {
        out.to_path_buf()
    }
}

/// Write a one-file export to `out` (`-`: standard output).
fn emit(
    out: &Path,
    default: &str,
    bytes: &[u8],
    sources: &[String],
) -> Result<Vec<PathBuf>, String> {
    if out == Path::new("-") {
        use std::io::Write;
        std::io::stdout()
            .write_all(bytes)
            .map_err(|err| format!("stdout: {err}"))?;
        return Ok(Vec::new());
    }
    write(&target(out, default), bytes, sources).map(|p| vec![p])
}

/// One file, whole or not at all, never over a file the model was read from.
fn write(path: &Path, bytes: &[u8], sources: &[String]) -> Result<PathBuf, String> {
    crate::outdir::refuse_sources(path, "--out", sources)?;
    crate::outdir::write_file(path, "--out", bytes)?;
    Ok(path.to_path_buf())
}

/// The FMU: C source and description from `seatdyn_app::export`, the library compiled by
/// `cc` (or `$CC`) in a temporary folder.
fn build_fmu(build: &FmuBuild) -> Result<Vec<u8>, String> {
    let src = &build.sources;
    let os = std::env::consts::OS;
    let ext = FmuBuild::library_extension(os);
    let dir = std::env::temp_dir().join(format!(
        "seatdyn-fmu-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos())
    ));
    std::fs::create_dir_all(&dir).map_err(|err| format!("{}: {err}", dir.display()))?;
    let result = compile(src, &dir, ext);
    let _ = std::fs::remove_dir_all(&dir);
    Ok(build.package(os, result?)?)
}

fn compile(src: &seatdyn_export::fmu::Sources, dir: &Path, ext: &str) -> Result<Vec<u8>, String> {
    let c = dir.join(format!("{}.c", src.id));
    let lib = dir.join(format!("{}.{ext}", src.id));
    std::fs::write(&c, &src.c_source).map_err(|err| format!("{}: {err}", c.display()))?;
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".to_string());
    let run = std::process::Command::new(&cc)
        .args(["-shared", "-fPIC", "-O2", "-o"])
        .arg(&lib)
        .arg(&c)
        .arg("-lm")
        .output()
        .map_err(|err| {
            format!(
                "--format fmu compiles the model's C source at export time, but the C compiler `{cc}` could not be run ({err}); install one (e.g. gcc) or name it in CC"
            )
        })?;
    if !run.status.success() {
        return Err(format!(
            "--format fmu: the C compiler `{cc}` failed on the generated source:\n{}",
            String::from_utf8_lossy(&run.stderr)
        ));
    }
    std::fs::read(&lib).map_err(|err| format!("{}: {err}", lib.display()))
}
