//! `seatdyn export`: the model for another tool (Octave/MATLAB, Python, an FMI 2.0 FMU, JSON,
//! CSV). The emitters are pure (`seatdyn-export`); this module derives the model, writes the
//! files and, for an FMU, compiles its C source with the system's C compiler.

use crate::matrices_cmd::rows;
use seatdyn_export::{
    fmu, matlab, python, tables, Export, F_C_COLUMNS, F_C_COLUMN_UNITS, INPUT_NAMES, INPUT_UNITS,
};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

pub const FORMATS: &str = "matlab, python, fmu, json or csv";

/// Export `model` (with `--param` overrides as the defaults) as `format` into `out`; returns
/// the paths written.
pub fn run(
    model: &str,
    params: &[String],
    format: &str,
    out: &Path,
) -> Result<Vec<PathBuf>, String> {
    if !["matlab", "python", "fmu", "json", "csv"].contains(&format) {
        return Err(format!("--format: `{format}` is not one of {FORMATS}"));
    }
    if crate::model::gravity_requested() {
        // The exporters write the symbolic matrices of the drawn reference; the loaded
        // equilibrium's tangent is numeric and belongs to one parameter vector.
        return Err(
            "--gravity: export writes the linear model about the drawn reference, with the \
             parameters symbolic; take the loaded model from `seatdyn matrices --gravity --json`"
                .into(),
        );
    }
    let loaded = crate::model::load(model, params)?;
    let (derived, sources) = derive(model)?;
    let write = |path: &Path, bytes: &[u8]| write(path, bytes, &sources);
    if let Some(e) = derived.description.elements.iter().find(|e| !e.is_linear()) {
        // The exporters write M, C, K and f_c; a stop, friction or a measured curve has no
        // place in them, and a tangent would silently be a different seat.
        let laws: Vec<&str> = e.terms().iter().map(|l| l.name()).collect();
        return Err(format!(
            "model `{model}`: element `{}` has a nonlinear force law ({}), which export cannot \
             write (the FMU and the modules are linear state spaces); simulate it with \
             `seatdyn simulate`, or export a model with linear elements only",
            e.name,
            laws.join(", ")
        ));
    }
    let same = derived.description.params.len() == loaded.desc.params.len()
        && derived
            .description
            .params
            .iter()
            .zip(&loaded.desc.params)
            .all(|(a, b)| a.name == b.name);
    if !same {
        return Err(format!(
            "model `{model}`: the compiled model and its embedded spec disagree (run `cargo xtask codegen`)"
        ));
    }
    if derived.description.inputs != seatdyn_core::ModelInput::defaults() {
        // The exporters write the fixed inputs x0, z0 (the FMU's contract); a model with
        // named inputs has other columns.
        return Err(format!(
            "model `{model}` declares named inputs: export writes the default floor inputs \
             x0, z0 and their rates only; export a model without an `inputs:` section"
        ));
    }
    let e = Export {
        derived: &derived,
        values: loaded.params,
        generator: format!("seatdyn {}", env!("CARGO_PKG_VERSION")),
    };
    e.check_names()
        .map_err(|err| format!("--format {format}: {err}"))?;
    let m = e.module_name();
    match format {
        "matlab" => {
            if out == Path::new("-") {
                return Err("--out: matlab writes three function files; name a folder".into());
            }
            std::fs::create_dir_all(out)
                .map_err(|err| format!("--out {}: {err}", out.display()))?;
            matlab::files(&e)
                .into_iter()
                .map(|(name, text)| write(&out.join(name), text.as_bytes()))
                .collect()
        }
        "python" => emit(
            out,
            &format!("{m}.py"),
            python::module(&e).as_bytes(),
            &sources,
        ),
        "json" => {
            let text = serde_json::to_string_pretty(&to_json(&e)).map_err(|err| err.to_string())?;
            emit(
                out,
                &format!("{m}.json"),
                format!("{text}\n").as_bytes(),
                &sources,
            )
        }
        "csv" => emit(
            out,
            &format!("{m}.csv"),
            tables::csv(&tables::tables(&e)).as_bytes(),
            &sources,
        ),
        _ => {
            if out == Path::new("-") {
                return Err("--out: an FMU is a binary archive; name a file".into());
            }
            let bytes = build_fmu(&e)?;
            let path = target(out, &format!("{m}.fmu"));
            write(&path, &bytes).map(|p| vec![p])
        }
    }
}

/// The derivation of a built-in model (from its embedded spec) or of a spec file, and
/// every file it was read from (no output may overwrite them).
fn derive(model: &str) -> Result<(seatdyn_derive::Derived, Vec<String>), String> {
    let read = seatdyn_app::specs::for_model(model, &crate::files::read_spec);
    let path = seatdyn_app::specs::path_of(model);
    let resolved =
        seatdyn_spec::load_model_with(Path::new(&path), &*read).map_err(|err| err.to_string())?;
    let d = seatdyn_derive::derive(&resolved).map_err(|err| err.to_string())?;
    Ok((d, resolved.files.clone()))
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

/// The JSON export: names, units, parameters, M, C, K, f_c, the state space and the
/// symbolic matrices (docs/json.md, "seatdyn export --format json").
fn to_json(e: &Export) -> Value {
    let desc = e.desc();
    let outputs = e.outputs();
    let tables = tables::tables(e);
    let mut numeric = serde_json::Map::new();
    let mut state_space = serde_json::Map::new();
    let mut units = serde_json::Map::new();
    for t in &tables {
        match t.name.strip_prefix("state_space.") {
            Some(k) => state_space.insert(k.to_string(), rows(&t.values)),
            None => numeric.insert(t.name.to_string(), rows(&t.values)),
        };
        units.insert(t.name.to_string(), json!(t.units));
    }
    let mut symbolic = serde_json::Map::new();
    for (name, sym) in e.symbolic() {
        let entries: Vec<Value> = sym
            .entries
            .iter()
            .map(|en| {
                json!({
                    "row": en.row,
                    "col": en.col,
                    "terms": en.terms.iter().map(|(p, c)| json!({"param": desc.params[*p].name, "coef": c})).collect::<Vec<_>>(),
                })
            })
            .collect();
        symbolic.insert(
            name.to_string(),
            json!({"rows": sym.rows, "cols": sym.cols, "entries": entries}),
        );
    }
    let mut out = json!({
        "model": desc.name,
        "description": desc.description,
        "source": desc.source,
        "generator": e.generator,
        "convention": "M q'' + C q' + K q = f_c [x0, z0, x0_dot, z0_dot]; x' = A x + B u, y = C x + D u; u = [x0, z0] (floor displacements); G = M^-1 f_c[:, x0_dot, z0_dot], x = [q; v], v = q' - G u; A = [[0, I], [-M^-1 K, -M^-1 C]], B = [[G], [M^-1 (f_c[:, x0, z0] - C G)]], D = 0",
        "dof": e.dof_names(),
        "dof_units": e.state_units()[..e.n()],
        "inputs": INPUT_NAMES,
        "input_units": INPUT_UNITS,
        "f_c_columns": F_C_COLUMNS,
        "f_c_column_units": F_C_COLUMN_UNITS,
        "states": e.state_names(),
        "state_units": e.state_units(),
        "outputs": outputs.iter().map(|o| o.name.as_str()).collect::<Vec<_>>(),
        "output_units": outputs.iter().map(|o| o.unit).collect::<Vec<_>>(),
        "params": e.params().map(|(p, v)| json!({
            "name": p.name,
            "value": v,
            "default": p.default,
            "unit": p.role.si_unit(),
            "role": p.role.describe(),
            "description": p.description,
        })).collect::<Vec<_>>(),
    });
    let obj = out.as_object_mut().expect("an object");
    obj.extend(numeric);
    state_space.insert("inputs".into(), json!(INPUT_NAMES));
    state_space.insert("states".into(), json!(e.state_names()));
    state_space.insert(
        "outputs".into(),
        json!(outputs.iter().map(|o| o.name.as_str()).collect::<Vec<_>>()),
    );
    obj.insert("state_space".into(), Value::Object(state_space));
    obj.insert("units".into(), Value::Object(units));
    obj.insert("symbolic".into(), Value::Object(symbolic));
    out
}
