//! Grouped bar charts: hatched fills, wrapped or rotated category labels, value labels.

use crate::axis::*;
use crate::legend::BarLegend;
use crate::svg::*;
use crate::*;
use std::fmt::Write as _;

// ---------------------------------------------------------------------------

/// A fill pattern for bar series `i`: solid, or the series colour hatched
/// with white lines (so series stay apart in grayscale).
pub(crate) fn hatch_def(prefix: &str, i: usize) -> Option<String> {
    let color = COLORS[i % COLORS.len()];
    let kind = i % N_HATCHES;
    if kind == 0 {
        return None;
    }
    let id = format!("{prefix}-h{i}");
    let body = match kind {
        1 => "<path d=\"M0 0V8\" stroke=\"#ffffff\" stroke-width=\"2.5\"/>".to_string(), // rotated 45
        2 => "<path d=\"M0 0V8\" stroke=\"#ffffff\" stroke-width=\"2.5\"/>".to_string(), // rotated -45
        3 => "<path d=\"M0 0V8M0 0H8\" stroke=\"#ffffff\" stroke-width=\"2\"/>".to_string(), // rotated 45
        4 => "<path d=\"M0 4H8\" stroke=\"#ffffff\" stroke-width=\"2.5\"/>".to_string(),
        5 => "<path d=\"M4 0V8\" stroke=\"#ffffff\" stroke-width=\"2.5\"/>".to_string(),
        _ => "<circle cx=\"4\" cy=\"4\" r=\"1.6\" fill=\"#ffffff\"/>".to_string(),
    };
    let rot = match kind {
        1 | 3 => " patternTransform=\"rotate(45)\"",
        2 => " patternTransform=\"rotate(-45)\"",
        _ => "",
    };
    Some(format!(
        "<pattern id=\"{id}\" patternUnits=\"userSpaceOnUse\" width=\"8\" height=\"8\"{rot}>\
         <rect x=\"0\" y=\"0\" width=\"8\" height=\"8\" fill=\"{color}\"/>{body}</pattern>"
    ))
}

pub(crate) fn bar_fill(prefix: &str, i: usize) -> String {
    if i.is_multiple_of(N_HATCHES) {
        COLORS[i % COLORS.len()].to_string()
    } else {
        format!("url(#{prefix}-h{i})")
    }
}

/// Greedy word wrap to lines no wider than `max_w` (a word wider than that
/// stays on its own line).
pub(crate) fn wrap_words(s: &str, size: f64, max_w: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in s.split_whitespace() {
        match lines.last_mut() {
            Some(last) if text_width(&format!("{last} {word}"), size) <= max_w => {
                last.push(' ');
                last.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// Category labels under the groups: wrapped to the slot, or rotated when a word does not
/// fit; `block` is the height they take.
struct CategoryLabels {
    wrapped: Vec<Vec<String>>,
    rotate: bool,
    block: f64,
}

/// Value labels over the bars: horizontal if they fit on the bars, else vertical, smaller
/// still on thin bars, or none when too small to read; `room` is the headroom in px.
struct ValueLabels {
    text: Vec<Vec<String>>,
    vertical: bool,
    size: f64,
    show: bool,
    room: f64,
}

/// Where the groups and bars sit in the plot.
#[derive(Clone, Copy)]
struct Slots {
    slot: f64,
    group_w: f64,
    bar_w: f64,
}

impl BarChart {
    /// Renders the chart as a standalone SVG document of `width` × `height`
    /// px (clamped to 160×120 .. 20000×20000).
    pub fn to_svg(&self, width: u32, height: u32) -> String {
        let (w, h) = dims(width, height);
        let (n_ser, n_cat) = (self.series.len(), self.n_categories());
        let data =
            extent((0..n_ser).flat_map(|s| (0..n_cat).filter_map(move |c| self.value(s, c))));
        let prefix = self.id_prefix(w, h);
        let legend = BarLegend::new(&self.series, w);
        let title_h = title_block(&self.title);
        let top = title_h + legend.height();

        let left_guess =
            10.0 + if self.y_label.is_empty() {
                0.0
            } else {
                LABEL_SIZE + 8.0
            } + 50.0;
        let slot_guess = ((w - left_guess - 16.0) / n_cat.max(1) as f64).max(1.0);
        let cats = self.category_labels(slot_guess, h);
        let bottom = TICK_LEN + 4.0 + cats.block + 12.0;
        let plot_h = (h - top - bottom).max(20.0);
        let group_frac = if n_ser <= 1 { 0.6 } else { 0.8 };
        let values = self.value_labels(slot_guess * group_frac / n_ser.max(1) as f64);
        let ya = plan_axis(&self.y_spec(data, &values, plot_h), plot_h, false);
        let left =
            10.0 + if self.y_label.is_empty() {
                0.0
            } else {
                LABEL_SIZE + 8.0
            } + y_label_width(&ya)
                + 4.0
                + TICK_LEN;
        let plot = Rect {
            x: left,
            y: top,
            w: (w - left - 16.0).max(20.0),
            h: plot_h,
        };
        let slot = plot.w / n_cat.max(1) as f64;
        let group_w = slot * group_frac;
        let slots = Slots {
            slot,
            group_w,
            bar_w: group_w / n_ser.max(1) as f64,
        };

        let mut svg = Svg::new(w, h, &self.title);
        let defs: Vec<String> = (0..n_ser).filter_map(|i| hatch_def(&prefix, i)).collect();
        if !defs.is_empty() {
            svg.raw("<defs>\n");
            for d in &defs {
                svg.raw(d);
                svg.raw("\n");
            }
            svg.raw("</defs>\n");
        }
        draw_axes(&mut svg, &plot, None, &ya);
        // Baseline: 0 on a linear axis, the bottom of a log axis.
        let base_frac = match self.y_scale {
            Scale::Linear => ya.frac(0.0).unwrap_or(0.0).clamp(0.0, 1.0),
            Scale::Log => 0.0,
        };
        let base_y = plot.bottom() - base_frac * plot.h;
        self.draw_bars(&mut svg, &plot, &ya, &slots, &values, base_y, &prefix);
        // Zero line when the axis crosses zero.
        if self.y_scale == Scale::Linear && base_frac > 1e-6 && base_frac < 1.0 - 1e-6 {
            svg.line(plot.x, base_y, plot.right(), base_y, "#444444", 1.2);
        }
        draw_frame(&mut svg, &plot);
        self.draw_categories(&mut svg, &plot, slots.slot, &cats);
        if data.is_none() {
            svg.text(
                plot.x + plot.w / 2.0,
                plot.y + plot.h / 2.0,
                "no data",
                LABEL_SIZE,
                "middle",
                " fill=\"#888888\"",
            );
        }
        legend.draw(&mut svg, w, title_h, &prefix);
        draw_titles(
            &mut svg,
            w,
            &self.title,
            None,
            Some((
                &self.y_label,
                10.0 + LABEL_SIZE * 0.8,
                plot.y + plot.h / 2.0,
                plot.h,
            )),
        );
        svg.finish()
    }

    fn n_categories(&self) -> usize {
        self.series
            .iter()
            .map(|s| s.1.len())
            .max()
            .unwrap_or(0)
            .max(self.categories.len())
    }

    /// The value of series `s` in category `c`, if drawable on the scale.
    fn value(&self, s: usize, c: usize) -> Option<f64> {
        self.series
            .get(s)?
            .1
            .get(c)
            .copied()
            .filter(|&v| valid(v, self.y_scale))
    }

    fn category_name(&self, c: usize) -> &str {
        self.categories.get(c).map(String::as_str).unwrap_or("")
    }

    /// Ids of the chart's hatch patterns, from a hash of its content, so two charts inlined
    /// in one HTML page never share an id.
    fn id_prefix(&self, w: f64, h: f64) -> String {
        let mut prefix_hash = Fnv::new();
        prefix_hash.str(&self.title);
        prefix_hash.str(&self.y_label);
        for c in &self.categories {
            prefix_hash.str(c);
        }
        for (name, vals) in &self.series {
            prefix_hash.str(name);
            for &v in vals {
                prefix_hash.f64(v);
            }
        }
        prefix_hash.f64(w);
        prefix_hash.f64(h);
        format!("sdb{:012x}", prefix_hash.0 & 0xffff_ffff_ffff)
    }

    fn category_labels(&self, slot_guess: f64, h: f64) -> CategoryLabels {
        let n_cat = self.n_categories();
        let wrapped: Vec<Vec<String>> = (0..n_cat)
            .map(|c| wrap_words(self.category_name(c), TICK_SIZE, slot_guess - 6.0))
            .collect();
        let rotate = wrapped
            .iter()
            .flatten()
            .any(|l| text_width(l, TICK_SIZE) > slot_guess - 6.0)
            || wrapped.iter().any(|l| l.len() > 3);
        let block = if rotate {
            let longest = (0..n_cat)
                .map(|c| text_width(self.category_name(c), TICK_SIZE))
                .fold(0.0, f64::max);
            (longest * 0.574 + TICK_SIZE).min(h * 0.35) // sin(35°)
        } else {
            wrapped.iter().map(|l| l.len()).max().unwrap_or(1).max(1) as f64 * (TICK_SIZE + 3.0)
        };
        CategoryLabels {
            wrapped,
            rotate,
            block,
        }
    }

    fn value_labels(&self, bar_w_guess: f64) -> ValueLabels {
        let (n_ser, n_cat) = (self.series.len(), self.n_categories());
        let text: Vec<Vec<String>> = (0..n_ser)
            .map(|s| {
                (0..n_cat)
                    .map(|c| {
                        self.value(s, c)
                            .map(format_value)
                            .unwrap_or_else(|| "n/a".to_string())
                    })
                    .collect()
            })
            .collect();
        let longest_label = text
            .iter()
            .flatten()
            .map(|l| text_width(l, VALUE_SIZE))
            .fold(0.0, f64::max);
        let vertical = longest_label > bar_w_guess + 4.0;
        let mut size = VALUE_SIZE;
        if vertical && bar_w_guess < VALUE_SIZE + 1.0 {
            size = (bar_w_guess - 1.0).max(0.0);
        }
        let show = size >= 7.0;
        let room = if !show {
            4.0
        } else if vertical {
            longest_label * size / VALUE_SIZE + 8.0
        } else {
            size + 8.0
        };
        ValueLabels {
            text,
            vertical,
            size,
            show,
            room,
        }
    }

    /// The y range: the data, zero, and headroom (as a fraction of the span) that keeps the
    /// value labels inside the plot.
    fn y_spec(&self, data: Option<(f64, f64)>, values: &ValueLabels, plot_h: f64) -> RangeSpec {
        let label_px = values.room;
        let frac = (label_px / (plot_h - label_px).max(10.0)).min(3.0);
        let has_neg = data.is_some_and(|(a, _)| a < 0.0);
        let has_pos = data.is_some_and(|(_, b)| b > 0.0);
        RangeSpec {
            scale: self.y_scale,
            explicit: None,
            data,
            pad_lo: match self.y_scale {
                Scale::Linear if has_neg => frac,
                Scale::Linear => 0.0,
                Scale::Log => 0.05,
            },
            pad_hi: match self.y_scale {
                Scale::Linear if has_pos || !has_neg => frac,
                Scale::Linear => 0.0,
                Scale::Log => frac,
            },
            include_zero: true,
        }
    }

    #[allow(clippy::too_many_arguments, clippy::needless_range_loop)]
    fn draw_bars(
        &self,
        svg: &mut Svg,
        plot: &Rect,
        ya: &AxisPlan,
        slots: &Slots,
        values: &ValueLabels,
        base_y: f64,
        prefix: &str,
    ) {
        let n_ser = self.series.len();
        let Slots {
            slot,
            group_w,
            bar_w,
        } = *slots;
        svg.raw("<g class=\"bars\">\n");
        for c in 0..self.n_categories() {
            let gx = plot.x + slot * c as f64 + (slot - group_w) / 2.0;
            for s in 0..n_ser {
                let x = gx + bar_w * s as f64;
                let inset = if bar_w > 6.0 { 1.0 } else { 0.0 };
                let cx = x + bar_w / 2.0;
                let label = &values.text[s][c];
                match self.value(s, c).and_then(|v| ya.frac(v)) {
                    Some(f) => {
                        let vy = plot.bottom() - f.clamp(0.0, 1.0) * plot.h;
                        let (y0, y1) = if vy < base_y {
                            (vy, base_y)
                        } else {
                            (base_y, vy)
                        };
                        let _ = writeln!(
                            svg.out,
                            "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\" stroke=\"#333333\" stroke-width=\"0.8\"><title>{}</title></rect>",
                            num(x + inset / 2.0),
                            num(y0),
                            num((bar_w - inset).max(0.5)),
                            num((y1 - y0).max(0.0)),
                            bar_fill(prefix, s),
                            escape_xml(&format!("{}, {}: {}", self.series[s].0, self.category_name(c), label))
                        );
                        if values.show {
                            draw_value(svg, values, cx, (y0, y1), vy <= base_y, label);
                        }
                    }
                    None => {
                        if values.show && n_ser > 0 {
                            draw_missing(svg, values, cx, base_y);
                        }
                    }
                }
            }
        }
        svg.raw("</g>\n");
    }

    fn draw_categories(&self, svg: &mut Svg, plot: &Rect, slot: f64, cats: &CategoryLabels) {
        svg.raw("<g class=\"categories\" fill=\"#222222\">\n");
        for c in 0..self.n_categories() {
            let cx = plot.x + slot * (c as f64 + 0.5);
            svg.line(
                cx,
                plot.bottom(),
                cx,
                plot.bottom() + TICK_LEN,
                "#444444",
                1.0,
            );
            let y0 = plot.bottom() + TICK_LEN + 4.0 + TICK_SIZE * 0.8;
            if cats.rotate {
                let name = self.category_name(c);
                svg.text_rotated(cx + 3.0, y0 - 4.0, -35.0, name, TICK_SIZE, "end", "");
            } else {
                for (k, line) in cats.wrapped[c].iter().enumerate() {
                    svg.text(
                        cx,
                        y0 + k as f64 * (TICK_SIZE + 3.0),
                        line,
                        TICK_SIZE,
                        "middle",
                        "",
                    );
                }
            }
        }
        svg.raw("</g>\n");
    }
}

/// A bar's value label, beyond its end: above a bar going up, below one going down.
fn draw_value(
    svg: &mut Svg,
    v: &ValueLabels,
    cx: f64,
    (y0, y1): (f64, f64),
    up: bool,
    label: &str,
) {
    if v.vertical {
        let (y, anchor) = if up {
            (y0 - 4.0, "start")
        } else {
            (y1 + 4.0, "end")
        };
        svg.text_rotated(
            cx + v.size * 0.35,
            y,
            -90.0,
            label,
            v.size,
            anchor,
            " fill=\"#222222\"",
        );
    } else {
        let y = if up { y0 - 4.0 } else { y1 + v.size + 2.0 };
        svg.text(cx, y, label, v.size, "middle", " fill=\"#222222\"");
    }
}

/// "n/a" where a value cannot be drawn.
fn draw_missing(svg: &mut Svg, v: &ValueLabels, cx: f64, base_y: f64) {
    if v.vertical {
        svg.text_rotated(
            cx + v.size * 0.35,
            base_y - 4.0,
            -90.0,
            "n/a",
            v.size,
            "start",
            " fill=\"#888888\"",
        );
    } else {
        svg.text(
            cx,
            base_y - 4.0,
            "n/a",
            v.size,
            "middle",
            " fill=\"#888888\"",
        );
    }
}

// ---------------------------------------------------------------------------
// Tests
// ---------------------------------------------------------------------------

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::*;

    fn sample_bar_chart() -> BarChart {
        BarChart {
            title: "Absorbed power per seat".into(),
            y_label: "Absorbed power (W)".into(),
            categories: vec![
                "Seat A".into(),
                "Seat B (air spring)".into(),
                "Seat C".into(),
            ],
            series: vec![
                ("1 m/s² white noise".into(), vec![1.23, 0.98, 1.61]),
                ("ISO 2631 road".into(), vec![2.4, 1.7, 3.05]),
                ("Off-road".into(), vec![5.2, f64::NAN, 6.8]),
            ],
            y_scale: Scale::Linear,
        }
    }

    #[test]
    fn bar_chart_svg_is_well_formed_and_labelled() {
        let svg = sample_bar_chart().to_svg(800, 500);
        assert_well_formed(&svg);
        for s in [
            "Absorbed power per seat",
            "Absorbed power (W)",
            "Seat A",
            "ISO 2631 road",
            "Off-road",
            "1.23",
            "6.8",
            "n/a",
        ] {
            assert!(svg.contains(s), "missing {s}");
        }
        assert!(svg.contains("<pattern id=\"sdb"), "hatched fills");
        assert!(svg.contains("fill=\"url(#sdb"));
    }

    #[test]
    fn bar_chart_edge_cases() {
        let mut chart = sample_bar_chart();
        chart.series[0].1 = vec![-1.5, 0.0, 2.0, 7.0]; // negative, zero, extra value
        assert_well_formed(&chart.to_svg(800, 500));
        chart.y_scale = Scale::Log;
        let svg = chart.to_svg(800, 500);
        assert_well_formed(&svg);
        assert!(
            svg.contains("n/a"),
            "non-positive values on a log axis are skipped"
        );
        let empty = BarChart::default();
        let svg = empty.to_svg(400, 300);
        assert_well_formed(&svg);
        assert!(svg.contains("no data"));
        let many = BarChart {
            title: "Many".into(),
            y_label: "x".into(),
            categories: (0..30).map(|i| format!("Category number {i}")).collect(),
            series: (0..8)
                .map(|s| {
                    (
                        format!("s{s}"),
                        (0..30).map(|i| (i * s) as f64 * 1234.5).collect(),
                    )
                })
                .collect(),
            y_scale: Scale::Linear,
        };
        assert_well_formed(&many.to_svg(600, 400));
        assert_well_formed(&many.to_svg(0, 0));
    }

    #[test]
    fn ids_differ_between_charts() {
        let a = sample_bar_chart().to_svg(800, 500);
        let mut other = sample_bar_chart();
        other.title = "Other".into();
        let b = other.to_svg(800, 500);
        let id = |s: &str| {
            s.split("<pattern id=\"")
                .nth(1)
                .map(|r| r[..15].to_string())
        };
        assert_ne!(id(&a), id(&b));
    }
}
