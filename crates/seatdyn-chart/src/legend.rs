//! Legends: which series get an entry, how much room the entries take, where they may go,
//! and drawing them. A line chart's legend is a box inside an empty corner of the plot (or
//! right of it); a bar chart's legend is rows of swatches under the title.

use crate::axis::valid;
use crate::bar::bar_fill;
use crate::svg::*;
use crate::*;
use std::fmt::Write as _;

/// The legend box of a line chart: one row per named series, a line sample with its marker
/// and the name ("(no data)" appended when nothing of the series can be drawn).
pub(crate) struct LineLegend {
    pub(crate) entries: Vec<(usize, String)>,
    pub(crate) row_h: f64,
    pub(crate) w: f64,
    pub(crate) h: f64,
}

/// Where the legend of a line chart went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum LegendPlace {
    Inside(Rect),
    Right(Rect),
}

impl LineLegend {
    pub(crate) fn new(series: &[Series], x_scale: Scale, y_scale: Scale) -> Self {
        let entries: Vec<(usize, String)> = series
            .iter()
            .enumerate()
            .filter(|(_, s)| !s.name.is_empty())
            .map(|(i, s)| {
                let has =
                    s.x.iter()
                        .zip(s.y.iter())
                        .any(|(&x, &y)| valid(x, x_scale) && valid(y, y_scale));
                (
                    s.style_at(i),
                    if has {
                        s.name.clone()
                    } else {
                        format!("{} (no data)", s.name)
                    },
                )
            })
            .collect();
        let row_h = LEGEND_SIZE + 7.0;
        let w = if entries.is_empty() {
            0.0
        } else {
            8.0 + 34.0
                + 6.0
                + entries
                    .iter()
                    .map(|(_, n)| text_width(n, LEGEND_SIZE))
                    .fold(0.0, f64::max)
                + 10.0
        };
        let h = if entries.is_empty() {
            0.0
        } else {
            8.0 + entries.len() as f64 * row_h + 2.0
        };
        LineLegend {
            entries,
            row_h,
            w,
            h,
        }
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The four candidate boxes inside `plot`, in order of preference: top right, top left,
    /// bottom right, bottom left, each `margin` from the frame.
    pub(crate) fn corners(&self, plot: &Rect, margin: f64) -> [Rect; 4] {
        let (w, h, m) = (self.w, self.h, margin);
        [
            Rect {
                x: plot.right() - w - m,
                y: plot.y + m,
                w,
                h,
            },
            Rect {
                x: plot.x + m,
                y: plot.y + m,
                w,
                h,
            },
            Rect {
                x: plot.right() - w - m,
                y: plot.bottom() - h - m,
                w,
                h,
            },
            Rect {
                x: plot.x + m,
                y: plot.bottom() - h - m,
                w,
                h,
            },
        ]
    }

    pub(crate) fn draw(&self, svg: &mut Svg, place: LegendPlace) {
        let r = match place {
            LegendPlace::Inside(r) | LegendPlace::Right(r) => r,
        };
        let _ = writeln!(
            svg.out,
            "<g class=\"legend\">\n<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\" fill-opacity=\"0.9\" stroke=\"#999999\" stroke-width=\"0.8\"/>",
            num(r.x),
            num(r.y),
            num(r.w),
            num(r.h)
        );
        for (row, (i, name)) in self.entries.iter().enumerate() {
            let yc = r.y + 8.0 + self.row_h * (row as f64 + 0.5);
            let x0 = r.x + 8.0;
            let _ = writeln!(
                svg.out,
                "<path d=\"M{} {}L{} {}\" {}/>",
                num(x0),
                num(yc),
                num(x0 + 34.0),
                num(yc),
                line_style(*i)
            );
            draw_marker(svg, *i, COLORS[*i % COLORS.len()], x0 + 17.0, yc);
            svg.text(
                x0 + 40.0,
                yc + LEGEND_SIZE * 0.35,
                name,
                LEGEND_SIZE,
                "start",
                "",
            );
        }
        svg.raw("</g>\n");
    }
}

/// The legend of a bar chart: swatch and name per named series, wrapped into centred rows
/// that fit the chart's width.
pub(crate) struct BarLegend<'a> {
    pub(crate) rows: Vec<Vec<(usize, &'a str)>>,
    pub(crate) row_h: f64,
}

/// Width of one bar-legend entry including the gap after it.
fn entry_w(name: &str) -> f64 {
    14.0 + 6.0 + text_width(name, LEGEND_SIZE) + 18.0
}

impl<'a> BarLegend<'a> {
    pub(crate) fn new(series: &'a [(String, Vec<f64>)], chart_w: f64) -> Self {
        let named: Vec<(usize, &str)> = series
            .iter()
            .enumerate()
            .filter(|(_, s)| !s.0.is_empty())
            .map(|(i, s)| (i, s.0.as_str()))
            .collect();
        let mut rows: Vec<Vec<(usize, &str)>> = Vec::new();
        let mut row_w = 0.0;
        for &(i, name) in &named {
            let ew = entry_w(name);
            if rows.is_empty() || row_w + ew > chart_w - 40.0 {
                rows.push(Vec::new());
                row_w = 0.0;
            }
            row_w += ew;
            if let Some(r) = rows.last_mut() {
                r.push((i, name));
            }
        }
        BarLegend {
            rows,
            row_h: LEGEND_SIZE + 8.0,
        }
    }

    /// Vertical room the rows take under the title.
    pub(crate) fn height(&self) -> f64 {
        self.rows.len() as f64 * self.row_h + if self.rows.is_empty() { 0.0 } else { 6.0 }
    }

    /// Draws the rows, centred on a chart `w` wide, starting at `top`; `prefix` names the
    /// chart's hatch patterns.
    pub(crate) fn draw(&self, svg: &mut Svg, w: f64, top: f64, prefix: &str) {
        if self.rows.is_empty() {
            return;
        }
        svg.raw("<g class=\"legend\">\n");
        for (r, row) in self.rows.iter().enumerate() {
            let row_w: f64 = row.iter().map(|(_, n)| entry_w(n)).sum::<f64>() - 18.0;
            let mut x = (w - row_w) / 2.0;
            let yc = top + self.row_h * (r as f64 + 0.5);
            for &(i, name) in row {
                let _ = writeln!(
                    svg.out,
                    "<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"14\" fill=\"{}\" stroke=\"#333333\" stroke-width=\"0.8\"/>",
                    num(x),
                    num(yc - 7.0),
                    bar_fill(prefix, i)
                );
                svg.text(
                    x + 20.0,
                    yc + LEGEND_SIZE * 0.35,
                    name,
                    LEGEND_SIZE,
                    "start",
                    "",
                );
                x += entry_w(name);
            }
        }
        svg.raw("</g>\n");
    }
}
