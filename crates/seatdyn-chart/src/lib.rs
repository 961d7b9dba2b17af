//! Dependency-free SVG charts for the engineering report.
//!
//! Two chart kinds cover the report's figures:
//!
//! * [`LineChart`]: overlaid series on linear or logarithmic axes
//!   (transmissibility, ISO weighting curves, absorbed power vs frequency);
//! * [`BarChart`]: grouped bars with value labels (totals per seat, per case).
//!
//! Both render to a standalone SVG string (`xmlns`, `width`, `height`,
//! `viewBox`) that can be inlined in HTML or written to a `.svg` file, and that
//! the report rasterises to PNG. Everything here is a pure function:
//! no I/O, no global state, and no input (NaN, infinities, empty series,
//! non-positive values on a log axis, mismatched lengths) makes it panic;
//! such points are skipped.
//!
//! Readability rules: ticks at 1-2-5 steps on linear axes and at decades with
//! 2..9 minor ticks on log axes, grid lines, a legend placed in an empty corner
//! of the plot or else outside on the right, and series that differ in colour
//! (Okabe-Ito palette), dash pattern and marker shape (bars: colour and
//! hatching) so that the figures survive grayscale printing.
//!
//! Layers, as in plotters: [`axis`] maps data to coordinates (ranges, ticks, labels);
//! `svg` writes the document and owns the style; `legend` sizes, places and draws
//! legends; `line` and `bar` compose those into the two chart kinds.
//!
//! ```
//! use seatdyn_chart::{LineChart, Scale, Series};
//!
//! let f: Vec<f64> = (1..=20).map(f64::from).collect();
//! let h: Vec<f64> = f.iter().map(|f| 1.0 / (1.0 + (f / 4.0).powi(2))).collect();
//! let svg = LineChart {
//!     title: "A low-pass transmissibility".into(),
//!     x_label: "Frequency (Hz)".into(),
//!     y_label: "|H| (-)".into(),
//!     x_scale: Scale::Log,
//!     series: vec![Series::new("H", f, h)],
//!     ..Default::default()
//! }
//! .to_svg(640, 400);
//! assert!(svg.starts_with("<svg") && svg.contains("A low-pass transmissibility"));
//! ```

/// The font stack used by every text element (inherited from the root).
pub const FONT_FAMILY: &str = "DejaVu Sans, Arial, sans-serif";

/// One data series of a [`LineChart`]. Points are paired by index; extra
/// values in the longer vector are ignored. A point whose x or y is not finite
/// (or not positive on a log axis) is skipped and breaks the line.
///
/// `style` picks the series' colour, dash and marker. `None` takes the series' position in
/// the chart; a report that shows the same thing (one occupant, one seat) in several figures
/// gives it the same `Some(k)` everywhere, so it keeps its look from figure to figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    pub name: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub style: Option<usize>,
}

impl Series {
    pub fn new(name: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Self {
        Series {
            name: name.into(),
            x,
            y,
            style: None,
        }
    }

    /// The same series drawn in style `k` whatever its position (see [`Series::style`]).
    pub fn with_style(mut self, k: usize) -> Self {
        self.style = Some(k);
        self
    }

    /// The style this series is drawn in when it is the `i`-th of its chart.
    pub(crate) fn style_at(&self, i: usize) -> usize {
        self.style.unwrap_or(i)
    }
}

/// Axis scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scale {
    #[default]
    Linear,
    Log,
}

/// An x-y line chart with any number of overlaid series.
///
/// `x_range` / `y_range` fix an axis exactly (given in either order); `None`,
/// or a range that is unusable for the scale (non-finite, empty, not positive
/// on a log axis), picks a range from the data with a little headroom, snapped
/// to nice tick values.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LineChart {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_scale: Scale,
    pub y_scale: Scale,
    pub x_range: Option<(f64, f64)>,
    pub y_range: Option<(f64, f64)>,
    pub series: Vec<Series>,
}

/// A grouped bar chart: one group per category, one bar per series in each
/// group, each bar labelled with its value. `series[i].1[j]` is the value of
/// series `i` in category `j`; missing or unusable values (NaN, infinite,
/// non-positive on a log axis) draw no bar and are labelled "n/a".
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BarChart {
    pub title: String,
    pub y_label: String,
    pub categories: Vec<String>,
    pub series: Vec<(String, Vec<f64>)>,
    pub y_scale: Scale,
}
mod axis;
mod bar;
mod legend;
mod line;
mod svg;
#[cfg(test)]
mod test_support;

pub use axis::{linear_ticks, log_axis_ticks, nice_step, Tick};
pub use svg::escape_xml;
