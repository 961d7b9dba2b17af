//! The registry of report sections: one entry per chapter or topic, in page order. This
//! list alone decides what the report computes, which files it writes
//! ([`crate::files`], `seatdyn report --list-files`) and how `index.html` is laid out.

mod biodynamics;
mod design_space;
mod gravity;
mod modes;
mod optimization;
mod power;
mod ride;
mod seat_test;
mod transmissibility;
pub mod validation;

use crate::document::{Figure, Table};
use crate::{Inputs, ReportError};

/// Parameter values by name that differ from a model's defaults.
pub type Overrides = Vec<(String, f64)>;

/// What a section produced: its tables, then its figures, in page order.
#[derive(Default)]
pub struct Contents {
    pub tables: Vec<Table>,
    pub figures: Vec<Figure>,
}

/// Results of earlier sections that later ones build on (the ride section evaluates the
/// optima of the optimisation section).
#[derive(Default)]
pub struct Findings {
    /// Constrained optima for acceleration input: (case prefix, parameter values).
    pub optimized: Vec<(String, Overrides)>,
}

/// One section of the report.
pub struct Section {
    /// HTML id of the section's heading, and its label in the page's navigation.
    pub anchor: &'static str,
    pub nav: &'static str,
    pub heading: &'static str,
    /// HTML after the heading (paragraphs), may be empty.
    pub intro: &'static str,
    /// Ids of the figures and tables the section produces, known without computing them.
    pub figure_ids: fn() -> Vec<String>,
    pub table_ids: fn() -> Vec<String>,
    /// Computes the section; `findings` carries results between sections.
    pub build: fn(&Inputs, &mut Findings) -> Result<Contents, ReportError>,
}

/// Every section, in page order (and computation order: ride needs optimisation's findings).
pub const SECTIONS: [&Section; 10] = [
    &transmissibility::SECTION,
    &biodynamics::SECTION,
    &validation::SECTION,
    &power::SECTION,
    &optimization::SECTION,
    &ride::SECTION,
    &modes::SECTION,
    &gravity::SECTION,
    &design_space::SECTION,
    &seat_test::SECTION,
];

/// `prefix` followed by two-digit numbers in `range`: `fig-3-03`, `fig-3-04`, …
pub(crate) fn numbered(prefix: &str, range: std::ops::RangeInclusive<u32>) -> Vec<String> {
    range.map(|n| format!("{prefix}{n:02}")).collect()
}

pub(crate) fn ids(names: &[&str]) -> Vec<String> {
    names.iter().map(|s| s.to_string()).collect()
}
