//! Where a `Model` came from, kept so it can be rebuilt elsewhere: a built-in name, or a spec
//! path with the text of every file the spec loader read for it (recorded through the
//! loader's `read` callback). A pickled model is this source plus its parameter overrides —
//! no memory — so a worker on another machine rebuilds it without the files.

use crate::{err, specs};
use seatdyn_core::ModelDescription;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// What `load` was given, and for a spec path every file read, in the order read.
#[derive(Clone, Debug)]
pub enum Source {
    Builtin(String),
    Spec {
        path: String,
        files: Vec<(String, String)>,
    },
}

type Reader<'a> = dyn Fn(&Path) -> std::io::Result<String> + Sync + 'a;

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

    /// The model composed with the built-in quarter car below the seat: a built-in seat from
    /// the embedded specs, a spec seat from its recorded files (the vehicle, not recorded,
    /// from disk or the embedded copy, as the CLI reads it).
    pub fn on_quarter_car(&self) -> Result<ModelDescription, String> {
        let (path, reader): (String, Box<Reader>) = match self {
            Source::Builtin(name) => {
                let p = specs::model_path(name)
                    .ok_or_else(|| format!("built-in model `{name}` has no embedded spec"))?;
                (p, Box::new(specs::read))
            }
            Source::Spec { path, .. } => (
                path.clone(),
                Box::new(|p: &Path| match self.recorded(p) {
                    Some(t) => Ok(t),
                    None => specs::read_disk_first(p),
                }),
            ),
        };
        let model = seatdyn_spec::load_model_composed(
            Path::new(&path),
            &[PathBuf::from(specs::QUARTER_CAR)],
            &*reader,
        )
        .map_err(|e| e.to_string())?;
        Ok(seatdyn_derive::derive(&model)
            .map_err(|e| e.to_string())?
            .description)
    }
}

/// Load and derive a spec from disk, recording every file the loader reads.
pub fn load_spec(path: &str) -> Result<(ModelDescription, Source), String> {
    let files = Mutex::new(Vec::new());
    let read = |p: &Path| {
        let text = specs::read_disk_first(p)?;
        let mut f = files.lock().expect("the recorder is not poisoned");
        f.push((p.to_string_lossy().into_owned(), text.clone()));
        Ok(text)
    };
    let desc = derive_with(path, &read)?;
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
            None => Err(std::io::Error::new(
                std::io::ErrorKind::NotFound,
                "not among the files recorded in the pickled model",
            )),
        }
    };
    derive_with(path, &read)
}

fn derive_with(path: &str, read: &Reader) -> Result<ModelDescription, String> {
    let model = seatdyn_spec::load_model_with(Path::new(path), read).map_err(|e| e.to_string())?;
    Ok(seatdyn_derive::derive(&model)
        .map_err(|e| e.to_string())?
        .description)
}

/// A pickled source's tuple back into a source (the inverse of `Model.__reduce__`'s state).
pub fn source_from_state(
    kind: &str,
    given: String,
    files: Vec<(String, String)>,
) -> pyo3::PyResult<(ModelDescription, Source)> {
    match kind {
        "builtin" => {
            let desc = seatdyn_models::by_name(&given).ok_or_else(|| {
                err(format!(
                    "pickled model: `{given}` is not a built-in model of this seatdyn"
                ))
            })?;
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
