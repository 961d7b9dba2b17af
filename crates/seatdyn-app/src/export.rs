//! `export`: the model for another tool (Octave/MATLAB function files, a numpy module, an
//! FMI 2.0 FMU, JSON, CSV). This module validates the request (`--format`, `--param`,
//! `--gravity`), derives the model (every matrix entry stays `Σ coef · param`) and refuses
//! what the exports cannot hold; the file formats are `seatdyn-export`'s emitters, which
//! the front end calls on [`Exportable`] (the app knows no format), writes (never over a
//! file the model was read from: [`Exportable::sources`]) and, for an FMU, compiles.

use crate::error::{Error, Result};
use crate::session::{LoadRequest, Session};
use crate::specs::{self, Read};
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

/// A model ready to export: its derivation (every entry `Σ coef · param`), the parameter
/// values written as the defaults, and every file it was read from (no output may overwrite
/// one). The front end hands it to the `seatdyn-export` emitter of [`Request::format`].
#[derive(Clone, Debug)]
pub struct Exportable {
    pub format: Format,
    pub derived: seatdyn_derive::Derived,
    /// SI, in `derived.description.params` order.
    pub values: Vec<f64>,
    pub sources: Vec<String>,
    /// `seatdyn <version>`, for the files' headers.
    pub generator: String,
}

/// Derive `req.model` for export (through `read`, the front end's file reader), or say why
/// it cannot be exported: `--gravity`, a nonlinear law, named inputs, a stale built-in.
pub fn run(req: &Request, read: &Read) -> Result<Exportable> {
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
    exportable(req.model, &derived, &session)?;
    Ok(Exportable {
        format: req.format,
        derived,
        values: session.params,
        sources,
        generator: format!("seatdyn {}", env!("CARGO_PKG_VERSION")),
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
fn exportable(model: &str, derived: &seatdyn_derive::Derived, session: &Session) -> Result<()> {
    if let Some(e) = derived.description.elements.iter().find(|e| !e.is_linear()) {
        // The exporters write M, C, K and f_c; a stop, friction or a measured curve has no
        // place in them, and a tangent would silently be a different seat.
        let laws: Vec<&str> = e.terms().iter().map(|l| l.name()).collect();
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
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn no_disk(p: &Path) -> std::io::Result<String> {
        Err(std::io::Error::other(format!("no disk: {}", p.display())))
    }

    #[test]
    fn requests_are_checked_and_a_built_in_derives_with_its_sources() {
        let e = Format::parse("pdf").unwrap_err();
        assert_eq!(e.option_name(), Some("--format"));
        assert!(e.to_string().contains(FORMATS), "{e}");
        let req = |format, gravity| Request {
            model: "case3-21",
            params: &[],
            format,
            gravity,
        };
        let e = run(&req(Format::Fmu, true), &no_disk).unwrap_err();
        assert_eq!(e.option_name(), Some("--gravity"));
        let x = run(&req(Format::Json, false), &no_disk).unwrap();
        assert_eq!(x.format, Format::Json);
        assert_eq!(x.derived.description.n_dof(), 20);
        assert_eq!(x.values, x.derived.description.defaults());
        assert!(
            x.sources.iter().any(|s| s.ends_with("human.yaml")),
            "{:?}",
            x.sources
        );
        let params = ["K_sv1=4000".to_string()];
        let x = run(
            &Request {
                params: &params,
                ..req(Format::Csv, false)
            },
            &no_disk,
        )
        .unwrap();
        let i = x.derived.description.param_index("K_sv1").unwrap();
        assert_eq!(x.values[i], 4000.0);
    }
}
