//! Model arguments: a built-in model name or a path to a model spec, plus `--param`
//! overrides, resolved by `seatdyn_app::Session` through the CLI's file reader; this file
//! holds the `--gravity` flag and prints the session's diagnostics on stderr.

use seatdyn_app::{Diagnostic, LoadRequest, Progress, Session, Vehicle};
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
pub type Loaded = Session;

/// Load through the application layer and show what it noted.
pub fn open(req: &LoadRequest) -> Result<Loaded, String> {
    open_with(req, false)
}

/// As [`open`]; with `quiet` the notes and warnings are not printed (`--quiet`).
pub fn open_with(req: &LoadRequest, quiet: bool) -> Result<Loaded, String> {
    let req = LoadRequest {
        gravity: gravity_requested(),
        ..req.clone()
    };
    if let Some(why) = dangling_link(req.model) {
        return Err(why);
    }
    let loaded = crate::progress::during_load(req.model, |say| {
        let req = LoadRequest {
            progress: Progress(Some(say)),
            ..req.clone()
        };
        Session::load(&req, &crate::files::read_spec)
    });
    match loaded {
        Ok(s) => {
            for d in s.diagnostics.iter().filter(|_| !quiet) {
                match d {
                    Diagnostic::Note(n) => eprintln!("note: {n}"),
                    Diagnostic::Warning(w) => eprintln!("warning: {w}"),
                }
            }
            Ok(s)
        }
        Err(e) => Err(e.to_string()),
    }
}

/// Resolve `arg` (built-in name or spec path) with `vehicle` (a part file, or the embedded
/// quarter car for `Some("")`) composed below the seat, and apply overrides.
pub fn load_on_vehicle(
    arg: &str,
    vehicle: Option<&str>,
    overrides: &[String],
) -> Result<Loaded, String> {
    let vehicle = match vehicle {
        None => Vehicle::None,
        Some("") => Vehicle::QuarterCar,
        Some(v) => Vehicle::File(v),
    };
    open(&LoadRequest {
        model: arg,
        params: overrides,
        vehicle,
        ..Default::default()
    })
}

/// Resolve `arg` (built-in name or spec path) and apply `NAME=VALUE` overrides (SI units);
/// linearised about the loaded equilibrium with `--gravity` or `gravity: true`.
pub fn load(arg: &str, overrides: &[String]) -> Result<Loaded, String> {
    load_on_vehicle(arg, None, overrides)
}

/// As [`load`], but always about the drawn reference (for `seatdyn statics`).
pub fn load_reference(arg: &str, overrides: &[String]) -> Result<Loaded, String> {
    open(&LoadRequest {
        model: arg,
        params: overrides,
        reference: true,
        ..Default::default()
    })
}

/// A link that resolves to nothing (a loop, a missing target) is said to be one, not
/// called an unknown name (only the CLI looks at the file system).
fn dangling_link(arg: &str) -> Option<String> {
    let path = std::path::Path::new(arg);
    if !std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink()) {
        return None;
    }
    let why = std::fs::metadata(path).err()?;
    Some(format!(
        "`{arg}` is a symbolic link that does not resolve to a spec file: {why}"
    ))
}
