//! Where a `Model` came from, kept so it can be rebuilt elsewhere: a built-in name, or a spec
//! path with the text of every file the spec loader read for it (recorded through the
//! loader's `read` callback). A pickled model is this source plus its parameter overrides —
//! no memory — so a worker on another machine rebuilds it without the files.

use crate::{app_msg, err};
use seatdyn_app::{LoadRequest, Session, Vehicle};
use seatdyn_core::ModelDescription;
use std::path::Path;
use std::sync::Mutex;

/// The largest spec file read (as the CLI's bound): the shipped human model is 20 kB.
const MAX_SPEC_BYTES: u64 = 4 << 20;

/// Python's file reader: a regular file of at most [`MAX_SPEC_BYTES`], as UTF-8 (the
/// application layer combines it with the embedded specs).
pub fn read_disk(p: &Path) -> std::io::Result<String> {
    use std::io::{Error, ErrorKind};
    let meta = std::fs::metadata(p)?;
    if !meta.is_file() || meta.len() > MAX_SPEC_BYTES {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            "not a regular file of at most 4 MiB",
        ));
    }
    std::fs::read_to_string(p)
}

/// A model resolved by the application layer, as the CLI resolves it (no overrides:
/// the Python `Model` keeps its own, for pickling).
pub fn session(
    model: &str,
    vehicle: Vehicle,
    read: &seatdyn_app::specs::Read,
) -> Result<Session, String> {
    let req = LoadRequest {
        model,
        vehicle,
        ..Default::default()
    };
    Session::load(&req, read).map_err(app_msg)
}

/// What `load` was given, and for a spec path every file read, in the order read.
#[derive(Clone, Debug)]
pub enum Source {
    Builtin(String),
    Spec {
        path: String,
        files: Vec<(String, String)>,
    },
}

impl Source {
    /// The name or path `load` was given.
    pub fn given(&self) -> &str {
        match self {
            Source::Builtin(n) => n,
            Source::Spec { path, .. } => path,
        }
    }

    /// A recorded file's text (spec sources only).
    fn recorded(&self, p: &Path) -> Option<String> {
        let Source::Spec { files, .. } = self else {
            return None;
        };
        let key = p.to_string_lossy();
        files
            .iter()
            .find(|(f, _)| *f == key)
            .map(|(_, t)| t.clone())
    }

    /// Read `p` as the model's loader did: a recorded file's text, else from disk.
    pub fn read(&self, p: &Path) -> std::io::Result<String> {
        match self.recorded(p) {
            Some(t) => Ok(t),
            None => read_disk(p),
        }
    }

    /// The model composed with the built-in quarter car below the seat: a built-in seat from
    /// the embedded specs, a spec seat from its recorded files (the vehicle, not recorded,
    /// from disk or the embedded copy, as the CLI reads it).
    pub fn on_quarter_car(&self) -> Result<Session, String> {
        let replay = |p: &Path| match self.recorded(p) {
            Some(t) => Ok(t),
            None => read_disk(p),
        };
        session(self.given(), Vehicle::QuarterCar, &replay)
    }
}

/// Load and derive a spec from disk, recording every file the loader reads.
pub fn load_spec(path: &str) -> Result<(ModelDescription, Source), String> {
    let files = Mutex::new(Vec::new());
    let read = |p: &Path| {
        let text = read_disk(p)?;
        let mut f = files.lock().expect("the recorder is not poisoned");
        f.push((p.to_string_lossy().into_owned(), text.clone()));
        Ok(text)
    };
    let desc = session(path, Vehicle::None, &read)?.desc;
    let files = files.into_inner().expect("the recorder is not poisoned");
    let source = Source::Spec {
        path: path.to_string(),
        files,
    };
    Ok((desc, source))
}

/// Rebuild a spec model from its recorded files alone (no file system).
pub fn rebuild_spec(path: &str, files: &[(String, String)]) -> Result<ModelDescription, String> {
    let read = |p: &Path| {
        let key = p.to_string_lossy();
        match files.iter().find(|(f, _)| *f == key) {
            Some((_, t)) => Ok(t.clone()),
            // Not `NotFound`: the file existed when pickled, it is the record that lacks it.
            None => Err(std::io::Error::other(
                "not among the files recorded in the pickled model",
            )),
        }
    };
    Ok(session(path, Vehicle::None, &read)?.desc)
}

/// A pickled source's tuple back into a source (the inverse of `Model.__reduce__`'s state).
pub fn source_from_state(
    kind: &str,
    given: String,
    files: Vec<(String, String)>,
) -> pyo3::PyResult<(ModelDescription, Source)> {
    match kind {
        "builtin" => {
            if seatdyn_app::specs::model_path(&given).is_none() {
                return Err(err(format!(
                    "pickled model: `{given}` is not a built-in model of this seatdyn"
                )));
            }
            let desc = session(&given, Vehicle::None, &read_disk)
                .map_err(err)?
                .desc;
            Ok((desc, Source::Builtin(given)))
        }
        "spec" => {
            let desc = rebuild_spec(&given, &files)
                .map_err(|e| err(format!("pickled model `{given}`: {e}")))?;
            Ok((desc, Source::Spec { path: given, files }))
        }
        other => Err(err(format!("pickled model: unknown source kind `{other}`"))),
    }
}
