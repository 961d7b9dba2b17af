//! The seatdyn report: every table and figure of thesis chapters 3–5 (and the seats on
//! real roads) for the corrected models, as documents — `index.html`, each figure as SVG,
//! CSV and (with the `png` feature, off by default) PNG, each table as CSV.
//!
//! The report is a registry of [sections](sections::SECTIONS), one per chapter or topic.
//! Each section declares the ids of its figures and tables and builds them as data
//! ([`Figure`], [`Table`]); [`build`] runs the sections in order and renders the documents,
//! and [`files`] lists the same paths without computing anything. Thesis data (printed
//! values, bounds, limits) come from [`thesis_data`] only.
//!
//! No I/O: [`build`] returns paths and bytes; the caller (the `seatdyn` CLI) writes them,
//! supplies the vehicle models (which need spec files) and shows the progress messages.

mod document;
mod errata;
mod html;
pub mod model_report;
#[cfg(feature = "png")]
mod png;
pub mod seat_test_sheet;
pub mod sections;
pub mod thesis_data;

pub use document::{transcribed, Figure, Table};
use seatdyn_core::ModelDescription;
use sections::{Findings, SECTIONS};
use std::fmt;

/// Whether this build writes PNG copies of the figures (the `png` feature).
pub const PNG: bool = cfg!(feature = "png");

/// What the caller supplies.
pub struct Inputs<'a> {
    /// A built-in model (`case2-21`, …) composed on the quarter car
    /// (`model-spec/vehicles/quarter-car.yaml`) and derived: the ride section's models.
    #[allow(clippy::type_complexity)]
    pub on_quarter_car:
        &'a dyn Fn(&str) -> Result<ModelDescription, Box<dyn std::error::Error + Send + Sync>>,
    /// A shipped spec file by its repository path (`model-spec/examples/…`), derived about
    /// its drawn reference with its nonlinear laws kept: the seat-test section's nonlinear seat.
    #[allow(clippy::type_complexity)]
    pub model_spec:
        &'a dyn Fn(&str) -> Result<ModelDescription, Box<dyn std::error::Error + Send + Sync>>,
    /// Called with a line saying what is being computed, before each step.
    pub progress: &'a dyn Fn(&str),
    /// What wrote the report, for the page's footer (version, commit, date), e.g.
    /// `seatdyn 0.1.0, commit 51ca3f5, 2026-12-19`: the caller knows, the report does no I/O.
    pub provenance: &'a str,
}

/// One file of the report: its path relative to the output folder, and its bytes.
pub struct Document {
    pub path: String,
    pub contents: Vec<u8>,
}

/// Why the report could not be built.
#[derive(Debug)]
pub enum ReportError {
    /// A model on the quarter car could not be loaded or derived.
    Vehicle { model: String, message: String },
    /// An analysis refused its input; `step` names the section.
    Analysis { step: &'static str, message: String },
    /// A figure could not be rasterised.
    Png { figure: String, message: String },
}

impl fmt::Display for ReportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ReportError::Vehicle { model, message } => {
                write!(f, "{model} on the quarter car: {message}")
            }
            ReportError::Analysis { step, message } => write!(f, "{step}: {message}"),
            ReportError::Png { figure, message } => write!(f, "{figure}: {message}"),
        }
    }
}

impl std::error::Error for ReportError {}

/// The paths of a figure's files.
pub(crate) fn figure_files(id: &str) -> Vec<String> {
    let mut v = vec![format!("figures/{id}.svg")];
    if PNG {
        v.push(format!("figures/{id}.png"));
    }
    v.push(format!("figures/{id}.csv"));
    v
}

/// Every file the report writes, relative to the output folder, in the order [`build`]
/// returns them: per section its figures (SVG, PNG, CSV) and tables (CSV), then
/// `index.html`.
pub fn files() -> Vec<String> {
    let mut v = Vec::new();
    for s in SECTIONS {
        for f in (s.figure_ids)() {
            v.extend(figure_files(&f));
        }
        for t in (s.table_ids)() {
            v.push(format!("tables/{t}.csv"));
        }
    }
    v.push("errata.html".into());
    v.push("index.html".into());
    v
}

/// A figure's files: SVG, PNG (with the feature) and the CSV behind it.
pub(crate) fn figure_documents(f: &Figure) -> Result<Vec<Document>, ReportError> {
    let mut docs = vec![Document {
        path: format!("figures/{}.svg", f.id),
        contents: f.svg.clone().into_bytes(),
    }];
    #[cfg(feature = "png")]
    docs.push(Document {
        path: format!("figures/{}.png", f.id),
        contents: png::svg_to_png(&f.svg, 1.5).map_err(|e| ReportError::Png {
            figure: f.id.clone(),
            message: e.to_string(),
        })?,
    });
    docs.push(Document {
        path: format!("figures/{}.csv", f.id),
        contents: document::ascii(&f.csv).into_bytes(),
    });
    Ok(docs)
}

/// Runs every section and renders the report.
pub fn build(inputs: &Inputs) -> Result<Vec<Document>, ReportError> {
    let mut findings = Findings::default();
    let mut parts = Vec::new();
    for s in SECTIONS {
        parts.push((s, (s.build)(inputs, &mut findings)?));
    }
    (inputs.progress)(if PNG {
        "rendering SVG, PNG, CSV and HTML"
    } else {
        "rendering SVG, CSV and HTML"
    });
    let mut docs = Vec::new();
    for (_, c) in &parts {
        for f in &c.figures {
            docs.extend(figure_documents(f)?);
        }
        for t in &c.tables {
            docs.push(Document {
                path: format!("tables/{}.csv", t.id),
                contents: document::ascii(&t.csv()).into_bytes(),
            });
        }
    }
    docs.push(Document {
        path: "errata.html".into(),
        contents: errata::page(html::STYLE).into_bytes(),
    });
    docs.push(Document {
        path: "index.html".into(),
        contents: html::page(&parts, PNG, inputs.provenance).into_bytes(),
    });
    Ok(docs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    /// The registry is consistent without computing anything: unique anchors and ids,
    /// every figure with its SVG and CSV (and PNG with the feature), index.html last.
    #[test]
    fn the_registry_lists_each_file_once() {
        let files = files();
        let unique: HashSet<&String> = files.iter().collect();
        assert_eq!(unique.len(), files.len(), "a file is listed twice");
        assert_eq!(files.last().map(String::as_str), Some("index.html"));
        let anchors: HashSet<&str> = SECTIONS.iter().map(|s| s.anchor).collect();
        assert_eq!(
            anchors.len(),
            SECTIONS.len(),
            "two sections share an anchor"
        );
        for s in SECTIONS {
            for id in (s.figure_ids)() {
                for f in figure_files(&id) {
                    assert!(files.contains(&f), "{f} missing");
                }
                assert_eq!(figure_files(&id).len(), if PNG { 3 } else { 2 });
            }
        }
    }
}
