//! `export`: the model for another tool (Octave/MATLAB function files, a numpy module, an
//! FMI 2.0 FMU, JSON, CSV) as file contents. The emitters are `seatdyn-export`'s; this
//! module validates the request, derives the model (every matrix entry stays `Σ coef ·
//! param`), checks its names for every target language and returns what to write. The front
//! end writes the files (never over one the model was read from: [`Exported::sources`]) and,
//! for an FMU, compiles [`FmuBuild::sources`]' C with the system's compiler, then calls
//! [`FmuBuild::package`].

use crate::error::{Error, Result};
use crate::session::{LoadRequest, Session};
use crate::specs::{self, Read};
use seatdyn_export::{
    fmu, matlab, python, tables, Export, F_C_COLUMNS, F_C_COLUMN_UNITS, INPUT_NAMES, INPUT_UNITS,
};
use serde::Serialize;
use std::path::Path;

/// The formats, as `--format` lists them.
pub const FORMATS: &str = "matlab, python, fmu, json or csv";

/// What to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Three Octave/MATLAB function files.
    Matlab,
    /// One numpy-only Python module.
    Python,
    /// An FMI 2.0 model exchange and co-simulation FMU.
    Fmu,
    /// Names, units, the numeric and symbolic matrices and the state space ([`Json`]).
    Json,
    /// The numeric matrices and state space, one entry a line.
    Csv,
}

impl Format {
    /// `--format NAME`.
    pub fn parse(s: &str) -> Result<Format> {
        Ok(match s {
            "matlab" => Format::Matlab,
            "python" => Format::Python,
            "fmu" => Format::Fmu,
            "json" => Format::Json,
            "csv" => Format::Csv,
            _ => {
                return Err(Error::option(
                    "--format",
                    format!("--format: `{s}` is not one of {FORMATS}"),
                ))
            }
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            Format::Matlab => "matlab",
            Format::Python => "python",
            Format::Fmu => "fmu",
            Format::Json => "json",
            Format::Csv => "csv",
        }
    }
}

/// A validated export request.
#[derive(Clone, Debug)]
pub struct Request<'a> {
    /// A built-in model name or a spec path.
    pub model: &'a str,
    /// `--param NAME=VALUE` overrides, written as the defaults.
    pub params: &'a [String],
    pub format: Format,
    /// `--gravity` was asked for (refused: the exports are symbolic in the parameters).
    pub gravity: bool,
}

/// One file of an export: its default name (`case3_21.py`) and contents.
#[derive(Clone, Debug)]
pub struct File {
    pub name: String,
    pub bytes: Vec<u8>,
}

/// An FMU still to be compiled: the C source and `modelDescription.xml`.
#[derive(Clone, Debug)]
pub struct FmuBuild {
    pub sources: fmu::Sources,
}

impl FmuBuild {
    /// The FMU archive around `library`, the C source compiled for `os` (`linux`, …) as a
    /// shared library.
    pub fn package(&self, os: &str, library: Vec<u8>) -> Result<Vec<u8>> {
        let ext = fmu::library_extension(os);
        fmu::package(
            &self.sources,
            &fmu::platform(os, usize::BITS as usize),
            ext,
            library,
        )
        .map_err(|_| Error::Model("the FMU would exceed the ZIP format's 4 GiB".into()))
    }

    /// The shared library's file extension on `os` (`so`, `dylib`, `dll`).
    pub fn library_extension(os: &str) -> &'static str {
        fmu::library_extension(os)
    }

    /// The default file name (`case3_21.fmu`).
    pub fn file_name(&self) -> String {
        format!("{}.fmu", self.sources.id)
    }
}

/// What an export gives the front end to write.
#[derive(Clone, Debug)]
pub struct Exported {
    pub format: Format,
    /// The model's name as an identifier (`case3_21`): the stem of the default file names.
    pub module: String,
    /// The files, for matlab (three), python and csv (one each).
    pub files: Vec<File>,
    /// The JSON export's content, for `json` (the front end serialises it to
    /// `<module>.json`).
    pub json: Option<Json>,
    /// The FMU's sources, for `fmu`.
    pub fmu: Option<FmuBuild>,
    /// Every file the model was read from: no output may overwrite one.
    pub sources: Vec<String>,
}

/// Derive `req.model` and write it as `req.format` (through `read`, the front end's file
/// reader).
pub fn run(req: &Request, read: &Read) -> Result<Exported> {
    if req.gravity {
        // The exporters write the symbolic matrices of the drawn reference; the loaded
        // equilibrium's tangent is numeric and belongs to one parameter vector.
        return Err(Error::option(
            "--gravity",
            "--gravity: export writes the linear model about the drawn reference, with the \
             parameters symbolic; take the loaded model from `seatdyn matrices --gravity --json`",
        ));
    }
    let session = Session::load(
        &LoadRequest {
            model: req.model,
            params: req.params,
            reference: true,
            ..Default::default()
        },
        read,
    )?;
    let (derived, sources) = derive(req.model, read)?;
    let e = exportable(req.model, &derived, session)?;
    e.check_names()
        .map_err(|err| Error::Model(format!("--format {}: {err}", req.format.name())))?;
    let m = e.module_name();
    let one = |ext: &str, bytes: Vec<u8>| {
        vec![File {
            name: format!("{m}.{ext}"),
            bytes,
        }]
    };
    let (files, fmu) = match req.format {
        Format::Matlab => (
            matlab::files(&e)
                .into_iter()
                .map(|(name, text)| File {
                    name,
                    bytes: text.into_bytes(),
                })
                .collect(),
            None,
        ),
        Format::Python => (one("py", python::module(&e).into_bytes()), None),
        Format::Json => (Vec::new(), None),
        Format::Csv => (
            one("csv", tables::csv(&tables::tables(&e)).into_bytes()),
            None,
        ),
        Format::Fmu => (
            Vec::new(),
            Some(FmuBuild {
                sources: fmu::sources(&e),
            }),
        ),
    };
    Ok(Exported {
        format: req.format,
        module: m.clone(),
        json: (req.format == Format::Json).then(|| json(&e)),
        files,
        fmu,
        sources,
    })
}

/// The derivation of a built-in model (from its embedded spec) or of a spec file, and
/// every file it was read from.
fn derive(model: &str, read: &Read) -> Result<(seatdyn_derive::Derived, Vec<String>)> {
    let read = specs::for_model(model, read);
    let path = specs::path_of(model);
    let resolved = seatdyn_spec::load_model_with(Path::new(&path), &*read)
        .map_err(|err| Error::Spec(err.to_string()))?;
    let d = seatdyn_derive::derive(&resolved).map_err(|err| Error::Spec(err.to_string()))?;
    Ok((d, resolved.files.clone()))
}

/// Every file `model` is read from (its spec and part files; a built-in model's are
/// embedded), so a front end can refuse to write over one.
pub fn sources(model: &str, read: &Read) -> Result<Vec<String>> {
    let read = specs::for_model(model, read);
    let path = specs::path_of(model);
    let resolved = seatdyn_spec::load_model_with(Path::new(&path), &*read)
        .map_err(|err| Error::Spec(err.to_string()))?;
    Ok(resolved.files)
}

/// The derivation as an export at the session's parameter values, or why it cannot be one.
fn exportable<'a>(
    model: &str,
    derived: &'a seatdyn_derive::Derived,
    session: Session,
) -> Result<Export<'a>> {
    if let Some(e) = derived.description.elements.iter().find(|e| !e.is_linear()) {
        // The exporters write M, C, K and f_c; a stop, friction or a measured curve has no
        // place in them, and a tangent would silently be a different seat.
        let laws: Vec<&str> = e.laws.iter().map(|l| l.name()).collect();
        return Err(Error::Model(format!(
            "model `{model}`: element `{}` has a nonlinear force law ({}), which export cannot \
             write (the FMU and the modules are linear state spaces); simulate it with \
             `seatdyn simulate`, or export a model with linear elements only",
            e.name,
            laws.join(", ")
        )));
    }
    let same = derived.description.params.len() == session.desc.params.len()
        && derived
            .description
            .params
            .iter()
            .zip(&session.desc.params)
            .all(|(a, b)| a.name == b.name);
    if !same {
        return Err(Error::Model(format!(
            "model `{model}`: the compiled model and its embedded spec disagree (run `cargo xtask codegen`)"
        )));
    }
    if derived.description.inputs != seatdyn_core::ModelInput::defaults() {
        // The exporters write the fixed inputs x0, z0 (the FMU's contract); a model with
        // named inputs has other columns.
        return Err(Error::Model(format!(
            "model `{model}` declares named inputs: export writes the default floor inputs \
             x0, z0 and their rates only; export a model without an `inputs:` section"
        )));
    }
    Ok(Export {
        derived,
        values: session.params,
        generator: format!("seatdyn {}", env!("CARGO_PKG_VERSION")),
    })
}

/// One symbolic entry `Σ coef · param`.
#[derive(Clone, Debug, Serialize)]
pub struct Term {
    pub param: String,
    pub coef: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct Entry {
    pub row: usize,
    pub col: usize,
    pub terms: Vec<Term>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Symbolic {
    pub rows: usize,
    pub cols: usize,
    pub entries: Vec<Entry>,
}

#[derive(Clone, Debug, Serialize)]
pub struct ParamOut {
    pub name: String,
    pub value: f64,
    pub default: f64,
    pub unit: &'static str,
    pub role: &'static str,
    pub description: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct StateSpace {
    #[serde(rename = "A")]
    pub a: Vec<Vec<f64>>,
    #[serde(rename = "B")]
    pub b: Vec<Vec<f64>>,
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    #[serde(rename = "D")]
    pub d: Vec<Vec<f64>>,
    pub inputs: Vec<String>,
    pub states: Vec<String>,
    pub outputs: Vec<String>,
}

/// `export --format json` (docs/json.md, "seatdyn export --format json").
#[derive(Clone, Debug, Serialize)]
pub struct Json {
    pub model: String,
    pub description: String,
    pub source: String,
    pub generator: String,
    pub convention: &'static str,
    pub dof: Vec<String>,
    pub dof_units: Vec<&'static str>,
    pub inputs: Vec<String>,
    pub input_units: Vec<&'static str>,
    pub f_c_columns: Vec<String>,
    pub f_c_column_units: Vec<&'static str>,
    pub states: Vec<String>,
    pub state_units: Vec<&'static str>,
    pub outputs: Vec<String>,
    pub output_units: Vec<&'static str>,
    pub params: Vec<ParamOut>,
    #[serde(rename = "M")]
    pub m: Vec<Vec<f64>>,
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    #[serde(rename = "K")]
    pub k: Vec<Vec<f64>>,
    pub f_c: Vec<Vec<f64>>,
    pub state_space: StateSpace,
    /// Each table's entry units, by table name (`M`, …, `state_space.D`).
    pub units: crate::Named<Vec<Vec<String>>>,
    /// `M`, `C`, `K`, `f_c` as `Σ coef · param`.
    pub symbolic: crate::Named<Symbolic>,
}

const CONVENTION: &str = "M q'' + C q' + K q = f_c [x0, z0, x0_dot, z0_dot]; x' = A x + B u, y = C x + D u; u = [x0, z0] (floor displacements); G = M^-1 f_c[:, x0_dot, z0_dot], x = [q; v], v = q' - G u; A = [[0, I], [-M^-1 K, -M^-1 C]], B = [[G], [M^-1 (f_c[:, x0, z0] - C G)]], D = 0";

fn rows(m: &nalgebra::DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

fn strings(s: &[&str]) -> Vec<String> {
    s.iter().map(|s| s.to_string()).collect()
}

/// The JSON export's content.
pub fn json(e: &Export) -> Json {
    let desc = e.desc();
    let outputs = e.outputs();
    let tables = tables::tables(e);
    let table = |name: &str| {
        rows(
            &tables
                .iter()
                .find(|t| t.name == name)
                .expect("every table is built")
                .values,
        )
    };
    let units = tables
        .iter()
        .map(|t| (t.name.to_string(), t.units.clone()))
        .collect();
    let symbolic = e
        .symbolic()
        .into_iter()
        .map(|(name, sym)| {
            let entries = sym
                .entries
                .iter()
                .map(|en| Entry {
                    row: en.row,
                    col: en.col,
                    terms: en
                        .terms
                        .iter()
                        .map(|(p, c)| Term {
                            param: desc.params[*p].name.clone(),
                            coef: *c,
                        })
                        .collect(),
                })
                .collect();
            let s = Symbolic {
                rows: sym.rows,
                cols: sym.cols,
                entries,
            };
            (name.to_string(), s)
        })
        .collect();
    let out_names: Vec<String> = outputs.iter().map(|o| o.name.clone()).collect();
    Json {
        model: desc.name.clone(),
        description: desc.description.clone(),
        source: desc.source.clone(),
        generator: e.generator.clone(),
        convention: CONVENTION,
        dof: e.dof_names(),
        dof_units: e.state_units()[..e.n()].to_vec(),
        inputs: strings(&INPUT_NAMES),
        input_units: INPUT_UNITS.to_vec(),
        f_c_columns: strings(&F_C_COLUMNS),
        f_c_column_units: F_C_COLUMN_UNITS.to_vec(),
        states: e.state_names(),
        state_units: e.state_units(),
        outputs: out_names.clone(),
        output_units: outputs.iter().map(|o| o.unit).collect(),
        params: e
            .params()
            .map(|(p, v)| ParamOut {
                name: p.name.clone(),
                value: v,
                default: p.default,
                unit: p.role.si_unit(),
                role: p.role.describe(),
                description: p.description.clone(),
            })
            .collect(),
        m: table("M"),
        c: table("C"),
        k: table("K"),
        f_c: table("f_c"),
        state_space: StateSpace {
            a: table("state_space.A"),
            b: table("state_space.B"),
            c: table("state_space.C"),
            d: table("state_space.D"),
            inputs: strings(&INPUT_NAMES),
            states: e.state_names(),
            outputs: out_names,
        },
        units,
        symbolic,
    }
}
