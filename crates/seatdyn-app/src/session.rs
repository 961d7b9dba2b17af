//! A model resolved once for a command: built-in or spec file, composed on a vehicle,
//! parameters overridden, linearised about its loaded equilibrium or tangent to its
//! nonlinear laws. Moved from the CLI's `model.rs` so the Python package resolves a model
//! the same way (it had its own copy, with weaker parameter checks).

use crate::error::{Error, Result};
use crate::specs::{self, Read};
use seatdyn_core::{ModelDescription, ParamRole, PartRole};
use std::path::{Path, PathBuf};

/// What to load.
#[derive(Clone, Debug, Default)]
pub struct LoadRequest<'a> {
    /// A built-in model name or a spec path.
    pub model: &'a str,
    /// `--param NAME=VALUE` overrides (SI), in order.
    pub params: &'a [String],
    /// `--gravity`: linearise about the static equilibrium under standard gravity (also
    /// when the spec says `gravity: true`).
    pub gravity: bool,
    /// A vehicle below the seat.
    pub vehicle: Vehicle<'a>,
    /// Keep the drawn reference and the nonlinear laws (`statics`, `simulate`).
    pub reference: bool,
    /// Told each phase of the load as it starts (a front end shows the long ones).
    pub progress: Progress<'a>,
}

/// A callback told the name of each phase of a load as it starts: reading the spec, the
/// derivation's stages ([`seatdyn_derive::Stage`]), the static equilibrium. The library
/// never prints; a 2000-DOF chain loads in a fifth of a second, so only models far beyond
/// the shipped ones take long enough for a front end to show it.
#[derive(Clone, Copy, Default)]
pub struct Progress<'a>(pub Option<&'a (dyn Fn(&str) + Sync)>);

impl Progress<'_> {
    fn say(&self, phase: &str) {
        if let Some(f) = self.0 {
            f(phase);
        }
    }
}

impl std::fmt::Debug for Progress<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "Progress(..)"
        } else {
            "Progress(None)"
        })
    }
}

/// The vehicle a model is composed on.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Vehicle<'a> {
    /// The model alone.
    #[default]
    None,
    /// The built-in quarter car (`model-spec/vehicles/quarter-car.yaml`).
    QuarterCar,
    /// A vehicle part file.
    File(&'a str),
}

/// A remark about how the model was prepared, for the front end to show (the CLI on stderr).
#[derive(Clone, Debug, PartialEq)]
pub enum Diagnostic {
    /// How a nonlinear law was linearised.
    Note(String),
    /// Something the user should know (a slow model size, a pulling contact).
    Warning(String),
}

/// A model ready for analysis: its description and parameter vector (SI).
#[derive(Clone, Debug)]
pub struct Session {
    pub desc: ModelDescription,
    pub params: Vec<f64>,
    /// What happened while preparing it, in order.
    pub diagnostics: Vec<Diagnostic>,
}

/// Above this many DOF a command takes long enough that the user should know why.
pub const LARGE_DOF: usize = 200;
/// Beyond this the dense solvers (O(N³) time, O(N²) memory per frequency) need hours.
pub const MAX_DOF: usize = 5000;

impl Session {
    /// Resolve `req.model` through `read` (the front end's file reader; built-in models
    /// read their embedded specs first, paths the disk first).
    pub fn load(req: &LoadRequest, read: &Read) -> Result<Session> {
        let mut notes = Vec::new();
        let desc = resolve(req, read)?;
        check_size(&desc, &mut notes)?;
        let params = overridden(&desc, req.params)?;
        let mut s = Session {
            desc,
            params,
            diagnostics: notes,
        };
        if !req.reference {
            if s.desc.gravity || req.gravity {
                req.progress.say("static equilibrium under gravity");
                s.linearise_loaded()?;
            } else {
                s.tangent(None);
            }
        }
        Ok(s)
    }

    /// A session of an already resolved model at its defaults (a Python model rebuilt
    /// from its pickled description).
    pub fn of(desc: ModelDescription, params: Vec<f64>) -> Session {
        Session {
            desc,
            params,
            diagnostics: Vec::new(),
        }
    }

    /// The same model at other parameter values, checked as `--param` checks them.
    pub fn with_params(&self, overrides: &[(String, f64)]) -> Result<Vec<f64>> {
        let mut p = self.params.clone();
        for (name, v) in overrides {
            set_param(&self.desc, &mut p, name, *v, &v.to_string())?;
        }
        well_posed(&self.desc, &p)?;
        Ok(p)
    }

    /// A model with nonlinear force laws, for the frequency-domain commands: the linear
    /// model tangent to its laws at `deflection` (the reference, or the loaded equilibrium).
    fn tangent(&mut self, deflection: Option<&[f64]>) {
        if !self.desc.is_nonlinear() {
            return;
        }
        let at = if deflection.is_some() {
            "the loaded equilibrium"
        } else {
            "the drawn reference"
        };
        let (desc, params, notes) = self.desc.tangent(&self.params, deflection);
        for n in &notes {
            self.diagnostics.push(Diagnostic::Note(format!(
                "model `{}`: `{}` linearised at {at}: {}",
                desc.name, n.element, n.how
            )));
        }
        self.desc = desc;
        self.params = params;
    }

    /// The model linearised about its static equilibrium under standard gravity.
    fn linearise_loaded(&mut self) -> Result<()> {
        let g = seatdyn::statics::STANDARD_GRAVITY;
        let (desc, eq) = seatdyn::statics::linearise(&self.desc, &self.params, g)
            .map_err(|e| Error::Model(format!("model `{}` under gravity: {e}", self.desc.name)))?;
        for w in &eq.warnings {
            self.diagnostics.push(Diagnostic::Warning(format!(
                "model `{}` under gravity: {w}",
                desc.name
            )));
        }
        self.desc = desc;
        self.tangent(Some(&eq.deflection));
        Ok(())
    }
}

/// The model's description: compiled (a built-in name alone), or derived from its spec
/// (a path, or any model composed on a vehicle).
fn resolve(req: &LoadRequest, read: &Read) -> Result<ModelDescription> {
    let builtin = seatdyn_models::by_name(req.model);
    let vehicle = match req.vehicle {
        Vehicle::None => None,
        Vehicle::QuarterCar => Some(specs::QUARTER_CAR),
        Vehicle::File(f) => Some(f),
    };
    let path = match specs::model_path(req.model) {
        Some(p) => p,
        None => {
            probe(req.model, read)?;
            req.model.to_string()
        }
    };
    let own = match builtin {
        Some(d) => d,
        None => derive(&path, &[], read, false, req.progress)?,
    };
    let Some(v) = vehicle else {
        return Ok(own);
    };
    // A model that already stands on its own vehicle (a half car with axle inputs) is not
    // put on the default quarter car as well; two vehicles would clash on their names.
    if own.has_role(PartRole::Vehicle) {
        if let Vehicle::File(f) = req.vehicle {
            return Err(Error::option(
                "--vehicle",
                format!(
                    "--vehicle {f}: model `{}` has its own vehicle part (role vehicle); ride it \
                     without --vehicle",
                    own.name
                ),
            ));
        }
        return Ok(own);
    }
    derive(
        &path,
        &[PathBuf::from(v)],
        read,
        specs::model_path(req.model).is_some(),
        req.progress,
    )
}

/// A name that is no built-in model must be a file the reader finds.
fn probe(given: &str, read: &Read) -> Result<()> {
    match read(Path::new(given)) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Err(Error::NotAModel {
            given: given.to_string(),
            message: format!(
                "`{given}` is neither a built-in model nor a spec file{}; built-in models: {}",
                seatdyn_core::suggest::did_you_mean(given, seatdyn_models::names()),
                seatdyn_models::names().join(", ")
            ),
        }),
        _ => Ok(()),
    }
}

/// Load, compose and derive a spec: a built-in model's embedded files first, a path's
/// files from the reader first.
fn derive(
    path: &str,
    extra: &[PathBuf],
    read: &Read,
    builtin: bool,
    progress: Progress,
) -> Result<ModelDescription> {
    let spec = |e: &dyn std::fmt::Display| Error::Spec(e.to_string());
    progress.say("reading the spec");
    let model = if builtin {
        let r = specs::builtin_first(read);
        seatdyn_spec::load_model_composed(Path::new(path), extra, &r)
    } else {
        let r = specs::disk_first(read);
        seatdyn_spec::load_model_composed(Path::new(path), extra, &r)
    }
    .map_err(|e| spec(&e))?;
    let mut stage = |st: seatdyn_derive::Stage| progress.say(&st.to_string());
    Ok(seatdyn_derive::derive_with_progress(&model, &mut stage)
        .map_err(|e| spec(&e))?
        .description)
}

/// Refuse (or warn about) models whose size makes the dense solvers slow: `modes` grows as
/// N³ and on a 600-DOF chain takes about a second when the damping is classical and 5–10 s
/// otherwise; the frequency response and the power choose a banded path where they can.
fn check_size(desc: &ModelDescription, notes: &mut Vec<Diagnostic>) -> Result<()> {
    let n = desc.n_dof();
    if n > MAX_DOF {
        return Err(Error::Model(format!(
            "model `{}` has {n} DOF; at most {MAX_DOF} are supported (the dense solvers would need hours)",
            desc.name
        )));
    }
    if n > LARGE_DOF {
        let cube = (n as f64 / 600.0).powi(3);
        let (classical, general) = (cube, 10.0 * cube);
        notes.push(Diagnostic::Warning(format!(
            "model `{}` has {n} DOF; modes scale as N³ and may take about {classical:.1} s with classical (proportional) damping, {general:.0} s or more otherwise (frequency response and power take a banded path where the DOF order allows)",
            desc.name
        )));
    }
    Ok(())
}

/// The defaults with `NAME=VALUE` overrides, checked, and the model well posed at them.
fn overridden(desc: &ModelDescription, overrides: &[String]) -> Result<Vec<f64>> {
    let mut params = desc.defaults();
    for o in overrides {
        let (name, value) = o.split_once('=').ok_or_else(|| {
            Error::option("--param", format!("--param `{o}`: expected NAME=VALUE"))
        })?;
        let v: f64 = value.trim().parse().map_err(|_| {
            Error::option(
                "--param",
                format!("--param {name}: `{value}` is not a number"),
            )
        })?;
        set_param(desc, &mut params, name.trim(), v, value)?;
    }
    well_posed(desc, &params)?;
    Ok(params)
}

/// Why the model cannot be solved at `p`, if it cannot.
pub fn well_posed(desc: &ModelDescription, p: &[f64]) -> Result<()> {
    match seatdyn_derive::ill_posed(desc, p) {
        Some(msg) => Err(Error::Model(format!(
            "model `{}` with these parameters: {msg}",
            desc.name
        ))),
        None => Ok(()),
    }
}

/// Set parameter `name` to `v` (written `text`), as `--param` and Python's keywords take
/// it: a known name, a normal number (not one that underflows to zero), stiffness and
/// damping not negative, mass and inertia positive.
pub fn set_param(
    desc: &ModelDescription,
    params: &mut [f64],
    name: &str,
    v: f64,
    text: &str,
) -> Result<()> {
    let bad = |m: String| Error::option("--param", m);
    let i = desc.param_index(name).ok_or_else(|| {
        let names: Vec<&str> = desc.params.iter().map(|p| p.name.as_str()).collect();
        bad(format!(
            "--param: model `{}` has no parameter `{name}`{} (it has: {})",
            desc.name,
            seatdyn_core::suggest::did_you_mean(name, names.iter().copied()),
            names.join(", ")
        ))
    })?;
    let role = desc.params[i].role;
    // `1e-400` parses to 0 without a word: a value is zero only when written as zero.
    let mantissa = text.trim().split(['e', 'E']).next().unwrap_or("");
    if v == 0.0 && mantissa.chars().any(|c| c.is_ascii_digit() && c != '0') {
        return Err(bad(format!(
            "--param {name}={text}: below the smallest normal number (2.2e-308), it would \
             be read as 0; write 0 for zero"
        )));
    }
    if v != 0.0 && !v.is_normal() && v.is_finite() {
        return Err(bad(format!(
            "--param {name}={text}: below the smallest normal number (2.2e-308); no {} is",
            role.describe()
        )));
    }
    let massive = role == ParamRole::Mass || role == ParamRole::Inertia;
    if !v.is_finite() || v < 0.0 || (massive && v <= 0.0) {
        return Err(bad(format!(
            "--param {name}={text}: a {} must be {}",
            role.describe(),
            if role.is_stiffness() || role.is_damping() {
                "finite and not negative"
            } else {
                "positive"
            }
        )));
    }
    params[i] = v;
    Ok(())
}

/// What a design study over a model loaded under gravity is linearised about: once, about
/// the equilibrium of the starting parameters, kept for every design (docs/decisions.md,
/// "The optimiser keeps one operating point").
pub const ONE_OPERATING_POINT: &str = "under gravity, every design is linearised about the \
    static equilibrium of the starting parameters (not its own); `seatdyn statics --param ...` \
    or `power --gravity --param ...` gives a design's own";

#[cfg(test)]
mod tests {
    use super::*;

    /// A front end with no file system at all: the built-in models still resolve, on the
    /// built-in quarter car too (from the embedded specs), so the app itself reads nothing.
    fn no_disk(_: &Path) -> std::io::Result<String> {
        Err(std::io::Error::new(std::io::ErrorKind::NotFound, "no disk"))
    }

    #[test]
    fn built_in_models_load_on_the_quarter_car_without_a_disk() {
        let alone = Session::load(
            &LoadRequest {
                model: "case3-21",
                ..Default::default()
            },
            &no_disk,
        )
        .unwrap();
        let req = LoadRequest {
            model: "case3-21",
            vehicle: Vehicle::QuarterCar,
            ..Default::default()
        };
        let on = Session::load(&req, &no_disk).unwrap();
        // The quarter car adds its own DOFs below the seat (its spec: body and wheel).
        assert!(on.desc.n_dof() > alone.desc.n_dof());
        assert!(on.desc.has_role(PartRole::Vehicle) && !alone.desc.has_role(PartRole::Vehicle));
    }

    #[test]
    fn errors_name_the_option_and_the_model() {
        let bad = |params: &[String]| {
            let req = LoadRequest {
                model: "case3-21",
                params,
                ..Default::default()
            };
            Session::load(&req, &no_disk).unwrap_err()
        };
        let e = bad(&["K_sv1".into()]);
        assert_eq!(e.option_name(), Some("--param"));
        assert!(e.to_string().contains("expected NAME=VALUE"), "{e}");
        // Written non-zero but below the smallest normal double: refused, not read as 0.
        let e = bad(&["K_sv1=1e-400".into()]);
        assert!(e.to_string().contains("write 0 for zero"), "{e}");
        let e = bad(&["K_svv1=1".into()]);
        assert!(e.to_string().contains("did you mean `K_sv1`"), "{e}");
        let e = Session::load(
            &LoadRequest {
                model: "case3-2l",
                ..Default::default()
            },
            &no_disk,
        )
        .unwrap_err();
        assert!(matches!(e, Error::NotAModel { .. }), "{e:?}");
        assert!(e.to_string().contains("did you mean `case3-21`"), "{e}");
    }
}
