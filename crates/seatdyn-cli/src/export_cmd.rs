//! `seatdyn export`: the model for another tool (Octave/MATLAB, Python, an FMI 2.0 FMU, JSON,
//! CSV). `seatdyn_app::export` validates the request and derives the model; this module
//! renders it with `seatdyn-export`'s emitters, writes the files (atomically, never over a
//! file the model was read from) and, for an FMU, compiles its C source with the system's C
//! compiler.

use seatdyn_app::export::{Exportable, Format, Request};
use seatdyn_export::{document, fmu, matlab, python, tables, Export};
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
    let x = seatdyn_app::export::run(&req, &crate::files::read_spec)?;
    let e = Export {
        derived: &x.derived,
        values: x.values.clone(),
        generator: x.generator.clone(),
    };
    e.check_names()
        .map_err(|err| format!("--format {format}: {err}"))?;
    write_all(&x, &e, out)
}

fn write_all(x: &Exportable, e: &Export, out: &Path) -> Result<Vec<PathBuf>, String> {
    let sources = &x.sources;
    let m = e.module_name();
    match x.format {
        Format::Matlab => {
            if out == Path::new("-") {
                return Err("--out: matlab writes three function files; name a folder".into());
            }
            std::fs::create_dir_all(out)
                .map_err(|err| format!("--out {}: {err}", out.display()))?;
            matlab::files(e)
                .into_iter()
                .map(|(name, text)| write(&out.join(name), text.as_bytes(), sources))
                .collect()
        }
        Format::Python => emit(
            out,
            &format!("{m}.py"),
            python::module(e).as_bytes(),
            sources,
        ),
        Format::Json => {
            let text = serde_json::to_string_pretty(&document::document(e))
                .map_err(|err| err.to_string())?;
            let bytes = format!("{text}\n");
            emit(out, &format!("{m}.json"), bytes.as_bytes(), sources)
        }
        Format::Csv => {
            let text = tables::csv(&tables::tables(e));
            emit(out, &format!("{m}.csv"), text.as_bytes(), sources)
        }
        Format::Fmu => {
            if out == Path::new("-") {
                return Err("--out: an FMU is a binary archive; name a file".into());
            }
            let bytes = build_fmu(e)?;
            let path = target(out, &format!("{m}.fmu"));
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

/// The FMU: C source and description from `seatdyn-export`, the library compiled by `cc`
/// (or `$CC`) in a temporary folder.
fn build_fmu(e: &Export) -> Result<Vec<u8>, String> {
    let src = fmu::sources(e);
    let os = std::env::consts::OS;
    let ext = fmu::library_extension(os);
    let dir = std::env::temp_dir().join(format!(
        "seatdyn-fmu-{}-{}",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos())
    ));
    std::fs::create_dir_all(&dir).map_err(|err| format!("{}: {err}", dir.display()))?;
    let result = compile(&src, &dir, ext);
    let _ = std::fs::remove_dir_all(&dir);
    let library = result?;
    fmu::package(&src, &fmu::platform(os, usize::BITS as usize), ext, library)
        .map_err(|_| "the FMU would exceed the ZIP format's 4 GiB".to_string())
}

fn compile(src: &fmu::Sources, dir: &Path, ext: &str) -> Result<Vec<u8>, String> {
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
