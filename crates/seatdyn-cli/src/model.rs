//! Model arguments: a built-in model name or a path to a model spec, plus `--param` overrides.

use seatdyn_core::ModelDescription;
use std::sync::atomic::{AtomicBool, Ordering};

/// `--gravity` (a global flag): every model loaded is linearised about its static
/// equilibrium under gravity. The one place the flag acts, so every command gets it.
static GRAVITY: AtomicBool = AtomicBool::new(false);

pub fn set_gravity(on: bool) {
    GRAVITY.store(on, Ordering::Relaxed);
}

pub fn gravity_requested() -> bool {
    GRAVITY.load(Ordering::Relaxed)
}

/// A model ready for analysis: its description and parameter vector (SI).
pub struct Loaded {
    pub desc: ModelDescription,
    pub params: Vec<f64>,
}

/// Resolve `arg` (built-in name or spec path) with `vehicle` (a part file, or the embedded
/// quarter car for `Some("")`) composed below the seat, and apply overrides.
pub fn load_on_vehicle(
    arg: &str,
    vehicle: Option<&str>,
    overrides: &[String],
) -> Result<Loaded, String> {
    let Some(v) = vehicle else {
        return load(arg, overrides);
    };
    // A model that already stands on its own vehicle (a half car with axle inputs) is not
    // put on the default quarter car as well.
    let own = load(arg, overrides)?;
    if own.desc.has_role(seatdyn_core::PartRole::Vehicle) {
        if !v.is_empty() {
            // Two vehicles would clash on their names (a duplicate-parameter message that
            // named neither).
            return Err(format!(
                "--vehicle {v}: model `{}` has its own vehicle part (role vehicle); ride it \
                 without --vehicle",
                own.desc.name
            ));
        }
        return Ok(own);
    }
    let model_path = match crate::specs::model_path(arg) {
        Some(p) => p,
        None if std::path::Path::new(arg).exists() => arg.to_string(),
        None => return Err(not_a_model(arg)),
    };
    let vpath = if v.is_empty() {
        crate::specs::QUARTER_CAR
    } else {
        v
    };
    // A built-in name reads the embedded specs its compiled model came from; a path reads
    // the files on disk (relative or absolute alike).
    let builtin = crate::specs::model_path(arg).is_some();
    let reader: &dyn Fn(&std::path::Path) -> std::io::Result<String> = if builtin {
        &crate::specs::read
    } else {
        &crate::specs::read_disk_first
    };
    let model = seatdyn_spec::load_model_composed(
        std::path::Path::new(&model_path),
        &[std::path::PathBuf::from(vpath)],
        reader,
    )
    .map_err(|e| e.to_string())?;
    let desc = seatdyn_derive::derive(&model)
        .map_err(|e| e.to_string())?
        .description;
    finish(desc, overrides)
}

/// As [`load_on_vehicle`] with the built-in quarter car, about the drawn reference and
/// with the nonlinear laws kept (for `seatdyn simulate`); a model with its own vehicle is
/// loaded alone.
pub fn load_reference_on_quarter_car(arg: &str, overrides: &[String]) -> Result<Loaded, String> {
    let own = load_reference(arg, overrides)?;
    if own.desc.has_role(seatdyn_core::PartRole::Vehicle) {
        return Ok(own);
    }
    let model_path = crate::specs::model_path(arg).unwrap_or_else(|| arg.to_string());
    let reader: &dyn Fn(&std::path::Path) -> std::io::Result<String> =
        if crate::specs::model_path(arg).is_some() {
            &crate::specs::read
        } else {
            &crate::specs::read_disk_first
        };
    let model = seatdyn_spec::load_model_composed(
        std::path::Path::new(&model_path),
        &[std::path::PathBuf::from(crate::specs::QUARTER_CAR)],
        reader,
    )
    .map_err(|e| e.to_string())?;
    let desc = seatdyn_derive::derive(&model)
        .map_err(|e| e.to_string())?
        .description;
    finish_reference(desc, overrides)
}

/// Resolve `arg` (built-in name or spec path) and apply `NAME=VALUE` overrides (SI units);
/// linearised about the loaded equilibrium with `--gravity` or `gravity: true`.
pub fn load(arg: &str, overrides: &[String]) -> Result<Loaded, String> {
    let l = load_reference(arg, overrides)?;
    if l.desc.gravity || gravity_requested() {
        return linearise_loaded(l.desc, l.params);
    }
    Ok(tangent(l, None))
}

/// A model with nonlinear force laws, for the frequency-domain commands: the linear model
/// tangent to its laws at `deflection` (the reference, or the loaded equilibrium), what
/// was linearised and how on stderr (docs/spec.md §2.6.1).
fn tangent(l: Loaded, deflection: Option<&[f64]>) -> Loaded {
    if !l.desc.is_nonlinear() {
        return l;
    }
    let at = if deflection.is_some() {
        "the loaded equilibrium"
    } else {
        "the drawn reference"
    };
    let (desc, params, notes) = l.desc.tangent(&l.params, deflection);
    for n in &notes {
        eprintln!(
            "note: model `{}`: `{}` linearised at {at}: {}",
            desc.name, n.element, n.how
        );
    }
    Loaded { desc, params }
}

/// As [`load`], but always about the drawn reference (for `seatdyn statics`).
pub fn load_reference(arg: &str, overrides: &[String]) -> Result<Loaded, String> {
    let desc = match seatdyn_models::by_name(arg) {
        Some(d) => d,
        None => {
            let path = std::path::Path::new(arg);
            if !path.exists() {
                return Err(not_a_model(arg));
            }
            let model = seatdyn_spec::load_model_with(path, &crate::specs::read_disk_first)
                .map_err(|e| e.to_string())?;
            seatdyn_derive::derive(&model)
                .map_err(|e| e.to_string())?
                .description
        }
    };
    finish_reference(desc, overrides)
}

/// Above this many DOF a command takes long enough that the user should know why.
pub const LARGE_DOF: usize = 200;
/// Beyond this the dense solvers (O(N³) time, O(N²) memory per frequency) need hours.
pub const MAX_DOF: usize = 5000;

/// Warn about (or refuse) models whose size makes the dense solvers slow: `modes` grows as
/// N³ and on a 600-DOF chain takes about a second when the damping is classical (poles
/// mode by mode from the undamped modes) and 5–10 s otherwise (dense eigen-decomposition of
/// the 2N state matrix); the frequency response and the power choose a banded path where
/// the DOF order allows (a chain: well under a second).
fn check_size(desc: &ModelDescription) -> Result<(), String> {
    let n = desc.n_dof();
    if n > MAX_DOF {
        return Err(format!(
            "model `{}` has {n} DOF; at most {MAX_DOF} are supported (the dense solvers would need hours)",
            desc.name
        ));
    }
    if n > LARGE_DOF {
        let cube = (n as f64 / 600.0).powi(3);
        let (classical, general) = (cube, 10.0 * cube);
        eprintln!(
            "warning: model `{}` has {n} DOF; modes scale as N³ and may take about {classical:.1} s with classical (proportional) damping, {general:.0} s or more otherwise (frequency response and power take a banded path where the DOF order allows)",
            desc.name
        );
    }
    Ok(())
}

/// `load_on_vehicle`'s end: overrides, then the loaded equilibrium if asked for.
fn finish(desc: ModelDescription, overrides: &[String]) -> Result<Loaded, String> {
    let l = finish_reference(desc, overrides)?;
    if l.desc.gravity || gravity_requested() {
        return linearise_loaded(l.desc, l.params);
    }
    Ok(tangent(l, None))
}

fn finish_reference(desc: ModelDescription, overrides: &[String]) -> Result<Loaded, String> {
    check_size(&desc)?;
    let mut params = desc.defaults();
    for o in overrides {
        let (name, value) = o
            .split_once('=')
            .ok_or_else(|| format!("--param `{o}`: expected NAME=VALUE"))?;
        let i = desc.param_index(name.trim()).ok_or_else(|| {
            let names: Vec<&str> = desc.params.iter().map(|p| p.name.as_str()).collect();
            format!(
                "--param: model `{}` has no parameter `{name}`{} (it has: {})",
                desc.name,
                seatdyn_core::suggest::did_you_mean(name.trim(), names.iter().copied()),
                names.join(", ")
            )
        })?;
        let v: f64 = value
            .trim()
            .parse()
            .map_err(|_| format!("--param {name}: `{value}` is not a number"))?;
        let role = desc.params[i].role;
        // `1e-400` parses to 0 without a word: a value is zero only when written as zero
        // (as spec literals, issue 27 item 10).
        let mantissa = value.trim().split(['e', 'E']).next().unwrap_or("");
        if v == 0.0 && mantissa.chars().any(|c| c.is_ascii_digit() && c != '0') {
            return Err(format!(
                "--param {name}={value}: below the smallest normal number (2.2e-308), it would \
                 be read as 0; write 0 for zero"
            ));
        }
        if v != 0.0 && !v.is_normal() && v.is_finite() {
            return Err(format!(
                "--param {name}={value}: below the smallest normal number (2.2e-308); no {} is",
                role.describe()
            ));
        }
        if !v.is_finite()
            || v < 0.0
            || ((role == seatdyn_core::ParamRole::Mass || role == seatdyn_core::ParamRole::Inertia)
                && v <= 0.0)
        {
            return Err(format!(
                "--param {name}={value}: a {} must be {}",
                role.describe(),
                if role.is_stiffness() || role.is_damping() {
                    "finite and not negative"
                } else {
                    "positive"
                }
            ));
        }
        params[i] = v;
    }
    if let Some(msg) = seatdyn_derive::ill_posed(&desc, &params) {
        return Err(format!(
            "model `{}` with these parameters: {msg}",
            desc.name
        ));
    }
    Ok(Loaded { desc, params })
}

/// The model linearised about its static equilibrium under standard gravity, warnings
/// (pulling contacts, implausible postures) on stderr.
fn linearise_loaded(desc: ModelDescription, params: Vec<f64>) -> Result<Loaded, String> {
    let g = seatdyn::statics::STANDARD_GRAVITY;
    let (desc, eq) = seatdyn::statics::linearise(&desc, &params, g)
        .map_err(|e| format!("model `{}` under gravity: {e}", desc.name))?;
    for w in &eq.warnings {
        eprintln!("warning: model `{}` under gravity: {w}", desc.name);
    }
    Ok(tangent(Loaded { desc, params }, Some(&eq.deflection)))
}

/// What a design study over a model loaded under gravity is linearised about: once, about
/// the equilibrium of the starting parameters, kept for every design (docs/decisions.md,
/// "The optimiser keeps one operating point").
pub const ONE_OPERATING_POINT: &str = "under gravity, every design is linearised about the \
    static equilibrium of the starting parameters (not its own); `seatdyn statics --param ...` \
    or `power --gravity --param ...` gives a design's own";

/// Mark a design study's JSON with [`ONE_OPERATING_POINT`] when the model is loaded under
/// gravity (key `linearised_about`).
pub fn mark_operating_point(l: &Loaded, out: &mut serde_json::Value) {
    if l.desc.operating_point.is_some() {
        out["linearised_about"] = serde_json::json!(ONE_OPERATING_POINT);
    }
}

/// Why `arg` names no model: a link that resolves to nothing (a loop, a missing target) is
/// said to be one, not called an unknown name.
fn not_a_model(arg: &str) -> String {
    let path = std::path::Path::new(arg);
    if std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink()) {
        let why = match std::fs::metadata(path) {
            Err(e) => e.to_string(),
            Ok(_) => "it cannot be read".into(),
        };
        return format!("`{arg}` is a symbolic link that does not resolve to a spec file: {why}");
    }
    format!(
        "`{arg}` is neither a built-in model nor a spec file{}; built-in models: {}",
        seatdyn_core::suggest::did_you_mean(arg, seatdyn_models::names()),
        seatdyn_models::names().join(", ")
    )
}
