//! `seatdyn report`: the shell around `seatdyn-report`. The report crate computes and
//! renders the documents; this module supplies what needs files (the built-in models on
//! the quarter car, from the embedded specs), shows progress and writes the documents.

use std::path::{Path, PathBuf};
use std::time::Instant;

/// What wrote the report, for its footer: version, commit (embedded at build time by
/// `build.rs`) and today's date (UTC).
pub fn provenance() -> String {
    let days = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs() / 86_400) as i64;
    let (y, m, d) = civil_from_days(days);
    format!(
        "seatdyn {}, commit {}, {y:04}-{m:02}-{d:02}",
        env!("CARGO_PKG_VERSION"),
        env!("SEATDYN_COMMIT")
    )
}

/// The proleptic Gregorian date of a day count from 1970-01-01 (H. Hinnant's algorithm).
fn civil_from_days(z: i64) -> (i64, u32, u32) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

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
    // A shipped example by its repository path, from the embedded copy.
    let model_spec = |path: &str| {
        seatdyn_app::specs::shipped_model(path, &crate::files::read_spec).map_err(Into::into)
    };
    let provenance = provenance();
    let docs = seatdyn_report::build(&seatdyn_report::Inputs {
        on_quarter_car: &on_quarter_car,
        model_spec: &model_spec,
        progress: &progress,
        provenance: &provenance,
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
            provenance: &provenance(),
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
    // `out` is the hidden folder the report is written into before it is moved into place;
    // the caller names the real one once it is there.
    progress(&format!("wrote {} files", written.len()));
    Ok(written)
}

#[cfg(test)]
mod tests {
    #[test]
    fn civil_dates_follow_the_calendar() {
        // 1970-01-01 is day 0; 2000-02-29 (a leap day of a century divisible by 400) is
        // day 11 016; 2026-12-19 is day 20 806.
        assert_eq!(super::civil_from_days(0), (1970, 1, 1));
        assert_eq!(super::civil_from_days(11_016), (2000, 2, 29));
        assert_eq!(super::civil_from_days(20_806), (2026, 12, 19));
        assert_eq!(super::civil_from_days(-1), (1969, 12, 31));
    }
}
