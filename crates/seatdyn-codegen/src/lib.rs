//! Emission of the generated model modules.
//!
//! Pipeline per model: spec (`seatdyn-spec`) → derivation (`seatdyn-derive`) → tokens
//! (`quote`) → parsed and validated (`syn`) → printed (`prettyplease`) → normalised by
//! `rustfmt` so that `cargo fmt --check` agrees with the committed files. Files carry a
//! "generated, do not edit" preamble naming their spec; [`check`] reports stale ones.

mod emit;

use seatdyn_derive::{derive, Derived};
use std::fmt;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

pub use emit::module_name;

/// Where model specs live and where generated code goes, relative to the repository root.
pub const MODELS_DIR: &str = "model-spec/models";
pub const GENERATED_DIR: &str = "crates/seatdyn-models/src/generated";

/// A file to be written, path relative to the repository root.
#[derive(Clone, Debug, PartialEq)]
pub struct GeneratedFile {
    pub path: PathBuf,
    pub contents: String,
}

#[derive(Debug)]
pub enum CodegenError {
    Spec(seatdyn_spec::SpecError),
    Derive(seatdyn_derive::DeriveError),
    Io(String),
    Format(String),
}

impl fmt::Display for CodegenError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CodegenError::Spec(e) => write!(f, "{e}"),
            CodegenError::Derive(e) => write!(f, "{e}"),
            CodegenError::Io(e) => write!(f, "{e}"),
            CodegenError::Format(e) => write!(f, "formatting generated code failed: {e}"),
        }
    }
}

impl std::error::Error for CodegenError {}

/// Load and derive one model spec (path relative to `root`, shown relative in messages).
///
/// ```
/// // The repository's own specs (this crate sits two folders below the root).
/// let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
/// let d = seatdyn_codegen::load(&root, "model-spec/models/case3-21.yaml".as_ref()).unwrap();
/// assert_eq!(d.description.name, "case3-21");
/// // Every shipped model is one generated module, named after the model.
/// assert!(seatdyn_codegen::model_specs(&root).unwrap().len() > 10);
/// ```
pub fn load(root: &Path, rel: &Path) -> Result<Derived, CodegenError> {
    let read = |p: &Path| std::fs::read_to_string(root.join(p));
    let model = seatdyn_spec::load_model_with(rel, &read).map_err(CodegenError::Spec)?;
    derive(&model).map_err(CodegenError::Derive)
}

/// Model spec files, sorted, relative to `root`.
pub fn model_specs(root: &Path) -> Result<Vec<PathBuf>, CodegenError> {
    let dir = root.join(MODELS_DIR);
    let mut v = Vec::new();
    let rd =
        std::fs::read_dir(&dir).map_err(|e| CodegenError::Io(format!("{}: {e}", dir.display())))?;
    for entry in rd {
        let entry = entry.map_err(|e| CodegenError::Io(e.to_string()))?;
        let name = entry.file_name().to_string_lossy().to_string();
        if name.ends_with(".yaml") || name.ends_with(".yml") {
            v.push(Path::new(MODELS_DIR).join(name));
        }
    }
    v.sort();
    Ok(v)
}

/// Generate every file under [`GENERATED_DIR`] from the specs under [`MODELS_DIR`].
pub fn generate(root: &Path) -> Result<Vec<GeneratedFile>, CodegenError> {
    let mut files = Vec::new();
    let mut modules = Vec::new();
    for rel in model_specs(root)? {
        let d = load(root, &rel)?;
        let module = module_name(&d.description.name);
        let src = rel.display().to_string();
        let code = format(&emit::model_module(&d, &src))?;
        files.push(GeneratedFile {
            path: Path::new(GENERATED_DIR).join(format!("{module}.rs")),
            contents: code,
        });
        modules.push((d.description.name.clone(), module));
    }
    files.push(GeneratedFile {
        path: Path::new(GENERATED_DIR).join("mod.rs"),
        contents: format(&emit::registry(&modules))?,
    });
    Ok(files)
}

/// A generated file whose committed copy differs from what the specs give.
#[derive(Clone, Debug, PartialEq)]
pub enum Stale {
    Differs(PathBuf),
    Missing(PathBuf),
    /// A file in the generated folder that no spec produces.
    Extra(PathBuf),
}

impl fmt::Display for Stale {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Stale::Differs(p) => write!(f, "{} is stale", p.display()),
            Stale::Missing(p) => write!(f, "{} is missing", p.display()),
            Stale::Extra(p) => write!(f, "{} is not produced by any spec", p.display()),
        }
    }
}

/// Compare the committed generated files with what the specs produce now.
pub fn check(root: &Path) -> Result<Vec<Stale>, CodegenError> {
    let files = generate(root)?;
    let mut stale = Vec::new();
    for f in &files {
        match std::fs::read_to_string(root.join(&f.path)) {
            Ok(s) if s == f.contents => {}
            Ok(_) => stale.push(Stale::Differs(f.path.clone())),
            Err(_) => stale.push(Stale::Missing(f.path.clone())),
        }
    }
    if let Ok(rd) = std::fs::read_dir(root.join(GENERATED_DIR)) {
        for e in rd.flatten() {
            let p = Path::new(GENERATED_DIR).join(e.file_name());
            if !files.iter().any(|f| f.path == p) {
                stale.push(Stale::Extra(p));
            }
        }
    }
    stale.sort_by_key(|s| s.to_string());
    Ok(stale)
}

/// Tokens → validated syntax tree → pretty-printed → rustfmt-normalised source.
fn format(file: &emit::Module) -> Result<String, CodegenError> {
    let tree: syn::File = syn::parse2(file.tokens.clone())
        .map_err(|e| CodegenError::Format(format!("generated tokens do not parse: {e}")))?;
    let pretty = format!("{}{}", file.preamble, prettyplease::unparse(&tree));
    rustfmt(&pretty)
}

fn rustfmt(src: &str) -> Result<String, CodegenError> {
    let mut child = Command::new(std::env::var("RUSTFMT").unwrap_or_else(|_| "rustfmt".into()))
        .args(["--edition", "2021", "--emit", "stdout", "--quiet"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| {
            CodegenError::Format(format!(
                "cannot run rustfmt ({e}); install it with `rustup component add rustfmt`"
            ))
        })?;
    child
        .stdin
        .take()
        .expect("piped")
        .write_all(src.as_bytes())
        .map_err(|e| CodegenError::Format(e.to_string()))?;
    let out = child
        .wait_with_output()
        .map_err(|e| CodegenError::Format(e.to_string()))?;
    if !out.status.success() {
        return Err(CodegenError::Format(
            String::from_utf8_lossy(&out.stderr).into(),
        ));
    }
    String::from_utf8(out.stdout).map_err(|e| CodegenError::Format(e.to_string()))
}
