//! Drawing an axis: frame, grid lines, ticks and their labels.

use super::*;
use std::fmt::Write as _;

/// Draws the frame, grid, ticks and tick labels of a plot area.
pub(crate) fn draw_axes(svg: &mut Svg, plot: &Rect, xa: Option<&AxisPlan>, ya: &AxisPlan) {
    draw_grid(svg, plot, xa, ya);
    draw_ticks(svg, plot, xa, ya);
}

/// Grid lines: minor first, then major, under everything else.
fn draw_grid(svg: &mut Svg, plot: &Rect, xa: Option<&AxisPlan>, ya: &AxisPlan) {
    let mut grid = String::new();
    for t in &ya.ticks {
        if let Some(f) = ya.frac(t.value) {
            let y = plot.bottom() - f * plot.h;
            if f > 1e-6 && f < 1.0 - 1e-6 && !t.major {
                let _ = writeln!(
                    grid,
                    "<line x1=\"{}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"#ececec\" stroke-width=\"0.7\"/>",
                    num(plot.x),
                    num(plot.right()),
                    y = num(y)
                );
            }
        }
    }
    if let Some(xa) = xa {
        for t in &xa.ticks {
            if let Some(f) = xa.frac(t.value) {
                let x = plot.x + f * plot.w;
                if f > 1e-6 && f < 1.0 - 1e-6 && !t.major {
                    let _ = writeln!(
                        grid,
                        "<line x1=\"{x}\" y1=\"{}\" x2=\"{x}\" y2=\"{}\" stroke=\"#ececec\" stroke-width=\"0.7\"/>",
                        num(plot.y),
                        num(plot.bottom()),
                        x = num(x)
                    );
                }
            }
        }
    }
    for t in ya.ticks.iter().filter(|t| t.major) {
        if let Some(f) = ya.frac(t.value) {
            if f > 1e-6 && f < 1.0 - 1e-6 {
                let y = plot.bottom() - f * plot.h;
                let _ = writeln!(
                    grid,
                    "<line x1=\"{}\" y1=\"{y}\" x2=\"{}\" y2=\"{y}\" stroke=\"#c8c8c8\" stroke-width=\"1\"/>",
                    num(plot.x),
                    num(plot.right()),
                    y = num(y)
                );
            }
        }
    }
    if let Some(xa) = xa {
        for t in xa.ticks.iter().filter(|t| t.major) {
            if let Some(f) = xa.frac(t.value) {
                if f > 1e-6 && f < 1.0 - 1e-6 {
                    let x = plot.x + f * plot.w;
                    let _ = writeln!(
                        grid,
                        "<line x1=\"{x}\" y1=\"{}\" x2=\"{x}\" y2=\"{}\" stroke=\"#c8c8c8\" stroke-width=\"1\"/>",
                        num(plot.y),
                        num(plot.bottom()),
                        x = num(x)
                    );
                }
            }
        }
    }
    svg.raw("<g class=\"grid\">\n");
    svg.raw(&grid);
    svg.raw("</g>\n");
}

/// Tick marks and tick labels, left of and below the plot.
fn draw_ticks(svg: &mut Svg, plot: &Rect, xa: Option<&AxisPlan>, ya: &AxisPlan) {
    svg.raw("<g class=\"ticks\" fill=\"#222222\">\n");
    for t in &ya.ticks {
        let Some(f) = ya.frac(t.value) else { continue };
        if !(-1e-6..=1.0 + 1e-6).contains(&f) {
            continue;
        }
        let y = plot.bottom() - f * plot.h;
        let len = if t.major { TICK_LEN } else { MINOR_TICK_LEN };
        svg.line(plot.x - len, y, plot.x, y, "#444444", 1.0);
        if let Some(l) = &t.label {
            svg.text(
                plot.x - TICK_LEN - 4.0,
                y + TICK_SIZE * 0.35,
                l,
                TICK_SIZE,
                "end",
                "",
            );
        }
    }
    if let Some(xa) = xa {
        for t in &xa.ticks {
            let Some(f) = xa.frac(t.value) else { continue };
            if !(-1e-6..=1.0 + 1e-6).contains(&f) {
                continue;
            }
            let x = plot.x + f * plot.w;
            let len = if t.major { TICK_LEN } else { MINOR_TICK_LEN };
            svg.line(x, plot.bottom(), x, plot.bottom() + len, "#444444", 1.0);
            if let Some(l) = &t.label {
                svg.text(
                    x,
                    plot.bottom() + TICK_LEN + 4.0 + TICK_SIZE * 0.8,
                    l,
                    TICK_SIZE,
                    "middle",
                    "",
                );
            }
        }
    }
    svg.raw("</g>\n");
}

pub(crate) fn draw_frame(svg: &mut Svg, plot: &Rect) {
    let _ = writeln!(
        svg.out,
        "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444444\" stroke-width=\"1\"/>",
        num(plot.x),
        num(plot.y),
        num(plot.w),
        num(plot.h)
    );
}

pub(crate) fn y_label_width(plan: &AxisPlan) -> f64 {
    plan.ticks
        .iter()
        .filter_map(|t| t.label.as_ref())
        .map(|l| text_width(l, TICK_SIZE))
        .fold(0.0, f64::max)
}
