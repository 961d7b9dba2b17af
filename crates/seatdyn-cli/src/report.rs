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
    let mut written = Vec::new();
    for doc in &docs {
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
