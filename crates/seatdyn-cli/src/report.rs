//! `seatdyn report`: the shell around `seatdyn-report`. The report crate computes and
//! renders the documents; this module supplies what needs files (the built-in models on
//! the quarter car, from the embedded specs), shows progress and writes the documents.

use std::path::{Path, PathBuf};
use std::time::Instant;

/// Files the report writes, relative to the output folder (`seatdyn report --list-files`).
pub fn expected_files() -> Vec<String> {
    seatdyn_report::files()
}

/// Run every analysis and write the report into `out`.
pub fn run(out: &Path, quiet: bool) -> Result<Vec<PathBuf>, String> {
    if crate::model::gravity_requested() {
        return Err("--gravity: the thesis report keeps the thesis's unloaded convention (its `gravity` section compares both); use `report --model NAME --gravity` for one model about its loaded equilibrium".into());
    }
    let start = Instant::now();
    let progress = |what: &str| {
        if !quiet {
            eprintln!("[{:6.2} s] {what}", start.elapsed().as_secs_f64());
        }
    };
    let on_quarter_car = |name: &str| {
        crate::model::load_on_vehicle(name, Some(""), &[])
            .map(|l| l.desc)
            .map_err(Into::into)
    };
    let docs = seatdyn_report::build(&seatdyn_report::Inputs {
        on_quarter_car: &on_quarter_car,
        progress: &progress,
    })
    .map_err(|e| e.to_string())?;
    write_documents(&docs, out, &progress)
}

/// A model's report: what it is, and its composition on the quarter car when it has one
/// (a model whose seat cannot stand on the car gets no ride section).
pub struct ModelReport {
    pub loaded: crate::model::Loaded,
    pub on_vehicle: Option<seatdyn_core::ModelDescription>,
}

impl ModelReport {
    pub fn load(arg: &str) -> Result<Self, String> {
        let loaded = crate::model::load(arg, &[])?;
        let on_vehicle = crate::model::load_on_vehicle(arg, Some(""), &[])
            .ok()
            .map(|l| l.desc)
            .filter(|v| v.site(seatdyn_core::SiteTag::SeatPan).is_some());
        Ok(ModelReport { loaded, on_vehicle })
    }

    pub fn files(&self) -> Vec<String> {
        seatdyn_report::model_report::files(&self.loaded.desc, self.on_vehicle.is_some())
    }
}

/// Write the report of one model into `out`.
pub fn run_model(m: &ModelReport, out: &Path, quiet: bool) -> Result<Vec<PathBuf>, String> {
    let start = Instant::now();
    let progress = |what: &str| {
        if !quiet {
            eprintln!("[{:6.2} s] {what}", start.elapsed().as_secs_f64());
        }
    };
    let docs =
        seatdyn_report::model_report::build_model(&seatdyn_report::model_report::ModelInputs {
            desc: &m.loaded.desc,
            on_vehicle: m.on_vehicle.as_ref(),
            progress: &progress,
        })
        .map_err(|e| e.to_string())?;
    write_documents(&docs, out, &progress)
}

fn write_documents(
    docs: &[seatdyn_report::Document],
    out: &Path,
    progress: &dyn Fn(&str),
) -> Result<Vec<PathBuf>, String> {
    let mut written = Vec::new();
    for doc in docs {
        let path = out.join(&doc.path);
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        std::fs::write(&path, &doc.contents).map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
    }
    progress(&format!(
        "done: {} files in {}",
        written.len(),
        out.display()
    ));
    Ok(written)
}
