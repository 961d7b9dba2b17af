//! Line charts: series clipped and projected onto the plot, markers, and the layout that
//! makes room for the axis labels and the legend.

use crate::axis::*;
use crate::legend::*;
use crate::svg::*;
use crate::*;
use std::fmt::Write as _;

/// Liang–Barsky: the part of segment `a`-`b` inside `r`.
pub(crate) fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    r: &Rect,
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for (p, q) in [
        (-dx, a.0 - r.x),
        (dx, r.right() - a.0),
        (-dy, a.1 - r.y),
        (dy, r.bottom() - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                if t > t1 {
                    return None;
                }
                t0 = t0.max(t);
            } else {
                if t < t0 {
                    return None;
                }
                t1 = t1.min(t);
            }
        }
    }
    Some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}

/// A series projected to the screen: clipped polylines, and the visible
/// points (for markers), with a flag for points that have no visible
/// neighbour (drawn with a marker in any case).
#[derive(Debug, Default)]
pub(crate) struct Projected {
    pub(crate) lines: Vec<Vec<(f64, f64)>>,
    pub(crate) points: Vec<((f64, f64), bool)>,
}

pub(crate) fn project(s: &Series, xa: &AxisPlan, ya: &AxisPlan, plot: &Rect) -> Projected {
    let n = s.x.len().min(s.y.len());
    let pts: Vec<Option<(f64, f64)>> = (0..n)
        .map(|i| {
            let fx = xa.frac(s.x[i])?;
            let fy = ya.frac(s.y[i])?;
            let p = (plot.x + fx * plot.w, plot.bottom() - fy * plot.h);
            // Keep coordinates in a sane range; far-away points still clip
            // correctly since only their direction matters.
            (p.0.abs() < 1e12 && p.1.abs() < 1e12).then_some(p)
        })
        .collect();
    let mut out = Projected::default();
    let mut current: Vec<(f64, f64)> = Vec::new();
    for i in 0..n {
        let Some(p) = pts[i] else { continue };
        let prev = if i > 0 { pts[i - 1] } else { None };
        let next = pts.get(i + 1).copied().flatten();
        if plot.contains(p) {
            out.points.push((p, prev.is_none() && next.is_none()));
        }
        if let Some(q) = next {
            if let Some((a, b)) = clip_segment(p, q, plot) {
                let joined = current
                    .last()
                    .is_some_and(|l| (l.0 - a.0).abs() < 1e-6 && (l.1 - a.1).abs() < 1e-6);
                if !joined {
                    if current.len() >= 2 {
                        out.lines.push(std::mem::take(&mut current));
                    }
                    current.clear();
                    current.push(a);
                }
                current.push(b);
                continue;
            }
        }
        if current.len() >= 2 {
            out.lines.push(std::mem::take(&mut current));
        }
        current.clear();
    }
    if current.len() >= 2 {
        out.lines.push(current);
    }
    out
}

/// How many sampled points of the projected series fall inside `r`.
pub(crate) fn crowding(projected: &[Projected], r: &Rect) -> usize {
    let mut count = 0;
    for p in projected {
        for line in &p.lines {
            for w in line.windows(2) {
                let (a, b) = (w[0], w[1]);
                let len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
                let steps = (len / 3.0).ceil().clamp(1.0, 10_000.0) as usize;
                for k in 0..=steps {
                    let t = k as f64 / steps as f64;
                    if r.contains((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1))) {
                        count += 1;
                    }
                }
            }
        }
        count += p.points.iter().filter(|(q, _)| r.contains(*q)).count();
    }
    count
}

/// The chart's vertical layout and y axis, fixed before the legend is placed; the x axis
/// and the right margin follow from where the legend goes.
struct Frame {
    w: f64,
    top: f64,
    left: f64,
    plot_h: f64,
    x_spec: RangeSpec,
    ya: AxisPlan,
}

impl Frame {
    /// The plot area and x axis for a right margin of at least `right`, widened to hold
    /// half of the last x label.
    fn layout(&self, right: f64) -> (Rect, AxisPlan) {
        let (w, left) = (self.w, self.left);
        let mut right = right;
        let mut plot = Rect {
            x: left,
            y: self.top,
            w: (w - left - right).max(20.0),
            h: self.plot_h,
        };
        let mut xa = plan_axis(&self.x_spec, plot.w, true);
        // Room for half of the last x label.
        if let Some(last) = xa
            .ticks
            .iter()
            .rev()
            .find(|t| t.label.is_some() && xa.frac(t.value).is_some_and(|f| f > 0.98))
        {
            let half = text_width(last.label.as_deref().unwrap_or(""), TICK_SIZE) / 2.0 + 4.0;
            if half > right {
                right = half;
                plot.w = (w - left - right).max(20.0);
                xa = plan_axis(&self.x_spec, plot.w, true);
            }
        }
        (plot, xa)
    }
}

impl LineChart {
    /// Renders the chart as a standalone SVG document of `width` × `height`
    /// px (clamped to 160×120 .. 20000×20000).
    pub fn to_svg(&self, width: u32, height: u32) -> String {
        let (w, h) = dims(width, height);
        let (x_spec, y_spec, has_data) = self.range_specs();
        let legend = LineLegend::new(&self.series, self.x_scale, self.y_scale);
        let frame = self.frame(w, h, x_spec, &y_spec);
        let (plot, xa, place) = self.place_legend(&frame, &legend);
        let ya = &frame.ya;

        let mut svg = Svg::new(w, h, &self.title);
        draw_axes(&mut svg, &plot, Some(&xa), ya);
        draw_frame(&mut svg, &plot);
        self.draw_series(&mut svg, &xa, ya, &plot);
        if !has_data {
            svg.text(
                plot.x + plot.w / 2.0,
                plot.y + plot.h / 2.0,
                "no data",
                LABEL_SIZE,
                "middle",
                " fill=\"#888888\"",
            );
        }
        if let Some(place) = place {
            legend.draw(&mut svg, place);
        }
        let x_label_y = plot.bottom() + TICK_LEN + 4.0 + TICK_SIZE + 8.0 + LABEL_SIZE;
        draw_titles(
            &mut svg,
            w,
            &self.title,
            Some((&self.x_label, plot.x + plot.w / 2.0, x_label_y)),
            Some((
                &self.y_label,
                10.0 + LABEL_SIZE * 0.8,
                plot.y + plot.h / 2.0,
                plot.h,
            )),
        );
        svg.finish()
    }

    /// Axis ranges from the data. With a fixed x range, the y extent only covers the points
    /// inside it. The flag says whether any point can be drawn.
    fn range_specs(&self) -> (RangeSpec, RangeSpec, bool) {
        let x_fixed = usable_range(self.x_range, self.x_scale);
        let pairs = || {
            self.series.iter().flat_map(|s| {
                s.x.iter()
                    .zip(s.y.iter())
                    .map(|(&x, &y)| (x, y))
                    .filter(|&(x, y)| valid(x, self.x_scale) && valid(y, self.y_scale))
            })
        };
        let x_data = extent(pairs().map(|p| p.0));
        let y_data = extent(
            pairs()
                .filter(|&(x, _)| x_fixed.is_none_or(|(lo, hi)| x >= lo && x <= hi))
                .map(|p| p.1),
        );
        let x_spec = RangeSpec {
            scale: self.x_scale,
            explicit: self.x_range,
            data: x_data,
            pad_lo: 0.0,
            pad_hi: 0.0,
            include_zero: false,
        };
        let y_spec = RangeSpec {
            scale: self.y_scale,
            explicit: self.y_range,
            data: y_data,
            pad_lo: 0.04,
            pad_hi: 0.04,
            include_zero: false,
        };
        (x_spec, y_spec, x_data.is_some())
    }

    /// Title block on top, tick labels and x label below, y label and tick labels left.
    fn frame(&self, w: f64, h: f64, x_spec: RangeSpec, y_spec: &RangeSpec) -> Frame {
        let top = title_block(&self.title);
        let bottom = TICK_LEN
            + 4.0
            + TICK_SIZE
            + 8.0
            + if self.x_label.is_empty() {
                0.0
            } else {
                LABEL_SIZE + 8.0
            }
            + 6.0;
        let plot_h = (h - top - bottom).max(20.0);
        let ya = plan_axis(y_spec, plot_h, false);
        let left =
            10.0 + if self.y_label.is_empty() {
                0.0
            } else {
                LABEL_SIZE + 8.0
            } + y_label_width(&ya)
                + 4.0
                + TICK_LEN;
        Frame {
            w,
            top,
            left,
            plot_h,
            x_spec,
            ya,
        }
    }

    /// The legend goes into the emptiest corner of the plot if no line crosses it; else right
    /// of the plot if that leaves the plot half the width; else into the emptiest corner.
    fn place_legend(
        &self,
        frame: &Frame,
        legend: &LineLegend,
    ) -> (Rect, AxisPlan, Option<LegendPlace>) {
        let (plot, xa) = frame.layout(16.0);
        if legend.is_empty() {
            return (plot, xa, None);
        }
        let projected: Vec<Projected> = self
            .series
            .iter()
            .map(|s| project(s, &xa, &frame.ya, &plot))
            .collect();
        let m = 8.0;
        let corners = legend.corners(&plot, m);
        let fits_inside = legend.w + 2.0 * m <= plot.w && legend.h + 2.0 * m <= plot.h;
        let scored: Vec<(usize, Rect)> = corners
            .iter()
            .map(|r| {
                let grown = Rect {
                    x: r.x - 4.0,
                    y: r.y - 4.0,
                    w: r.w + 8.0,
                    h: r.h + 8.0,
                };
                (crowding(&projected, &grown), *r)
            })
            .collect();
        let best = scored.iter().min_by_key(|(c, _)| *c).copied();
        match best {
            Some((0, r)) if fits_inside => (plot, xa, Some(LegendPlace::Inside(r))),
            _ => {
                let right = legend.w + 24.0;
                if frame.w - frame.left - right >= 0.5 * frame.w {
                    let (plot, xa) = frame.layout(right);
                    let ly = plot.y.max(frame.top);
                    let r = Rect {
                        x: plot.right() + 12.0,
                        y: ly,
                        w: legend.w,
                        h: legend.h,
                    };
                    (plot, xa, Some(LegendPlace::Right(r)))
                } else {
                    (plot, xa, best.map(|(_, r)| LegendPlace::Inside(r)))
                }
            }
        }
    }

    /// Lines, and markers: all points when few, otherwise about every plot.w/10 px,
    /// staggered between series so markers do not sit on each other.
    fn draw_series(&self, svg: &mut Svg, xa: &AxisPlan, ya: &AxisPlan, plot: &Rect) {
        svg.raw("<g class=\"series\">\n");
        let nser = self.series.len().max(1);
        for (i, s) in self.series.iter().enumerate() {
            let pr = project(s, xa, ya, plot);
            let k = s.style_at(i);
            let color = COLORS[k % COLORS.len()];
            let _ = writeln!(svg.out, "<g class=\"series-{i}\">");
            if !pr.lines.is_empty() {
                let d: String = pr.lines.iter().map(|l| polyline_d(l)).collect();
                let _ = writeln!(svg.out, "<path d=\"{d}\" {}/>", line_style(k));
            }
            let few = pr.points.len() <= 15;
            let spacing = plot.w / 10.0;
            let mut target = plot.x + spacing * (i as f64 + 0.5) / nser as f64;
            for &((x, y), isolated) in &pr.points {
                let place = few || isolated || x >= target;
                if place {
                    draw_marker(svg, k, color, x, y);
                    if !few && x >= target {
                        while target <= x {
                            target += spacing;
                        }
                    }
                }
            }
            svg.raw("</g>\n");
        }
        svg.raw("</g>\n");
    }
}

// ---------------------------------------------------------------------------

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::*;

    #[test]
    fn log_axis_skips_zero_and_negative_values() {
        let chart = LineChart {
            title: "Zeros".into(),
            x_label: "f (Hz)".into(),
            y_label: "P (W)".into(),
            x_scale: Scale::Log,
            y_scale: Scale::Log,
            x_range: None,
            y_range: None,
            series: vec![Series::new(
                "s",
                vec![0.0, -1.0, 1.0, 2.0, 5.0, 10.0, f64::NAN],
                vec![1.0, 1.0, 0.0, 0.5, -3.0, 2.0, 1.0],
            )],
        };
        let svg = chart.to_svg(640, 400);
        assert_well_formed(&svg);
        // Valid points: (2, 0.5) and (10, 2): x range snaps to 2..10,
        // y to 1-2-5 values around 0.5..2.
        let x_spec = RangeSpec {
            scale: Scale::Log,
            explicit: None,
            data: Some((2.0, 10.0)),
            pad_lo: 0.0,
            pad_hi: 0.0,
            include_zero: false,
        };
        let p = plan_axis(&x_spec, 500.0, true);
        assert_eq!((p.lo, p.hi), (2.0, 10.0));
        // A zero-only series yields "no data" and an explicit log range with
        // a zero end falls back to auto.
        let chart = LineChart {
            series: vec![Series::new("zeros", vec![0.0, 0.0], vec![0.0, 0.0])],
            y_range: Some((0.0, 10.0)),
            ..chart
        };
        let svg = chart.to_svg(640, 400);
        assert_well_formed(&svg);
        assert!(svg.contains("no data"));
        assert!(svg.contains("zeros (no data)"));
    }

    #[test]
    fn line_chart_svg_is_well_formed_and_labelled() {
        let svg = sample_line_chart().to_svg(800, 500);
        assert_well_formed(&svg);
        assert!(svg.contains("width=\"800\" height=\"500\" viewBox=\"0 0 800 500\""));
        assert!(svg.contains(FONT_FAMILY));
        assert!(svg.contains("Seat transmissibility"));
        assert!(svg.contains("Frequency (Hz)"));
        assert!(svg.contains("Transmissibility |T| (–)"));
        assert!(svg.contains("Seat A &lt;foam&gt;"), "names are escaped");
        assert!(svg.contains("Seat B &amp; spring"));
        assert!(svg.contains("Seat C"));
        assert!(
            svg.contains(">1</text>") && svg.contains(">10</text>"),
            "decade labels"
        );
        // Three distinct dash patterns (solid has none) and colours.
        assert!(
            svg.contains("stroke-dasharray=\"9,4\"") && svg.contains("stroke-dasharray=\"2,3\"")
        );
        for c in &COLORS[..3] {
            assert!(svg.contains(c));
        }
    }

    #[test]
    fn line_chart_survives_garbage() {
        let mut chart = sample_line_chart();
        chart.series.push(Series::new("empty", vec![], vec![]));
        chart
            .series
            .push(Series::new("mismatched", vec![1.0, 2.0, 3.0], vec![1.0]));
        chart.series.push(Series::new(
            "junk",
            vec![f64::NAN, f64::INFINITY, 3.0, 4.0],
            vec![1.0, 2.0, f64::NEG_INFINITY, 1e308],
        ));
        chart.x_range = Some((f64::NAN, 3.0));
        for (xs, ys) in [
            (Scale::Log, Scale::Log),
            (Scale::Linear, Scale::Linear),
            (Scale::Linear, Scale::Log),
        ] {
            chart.x_scale = xs;
            chart.y_scale = ys;
            for (w, h) in [(800, 500), (0, 0), (100_000, 50), (300, 200)] {
                assert_well_formed(&chart.to_svg(w, h));
            }
        }
        let empty = LineChart::default();
        let svg = empty.to_svg(400, 300);
        assert_well_formed(&svg);
        assert!(svg.contains("no data"));
    }

    #[test]
    fn explicit_ranges_clip_lines() {
        let mut chart = sample_line_chart();
        chart.x_range = Some((1.0, 20.0));
        chart.y_range = Some((0.1, 10.0));
        let svg = chart.to_svg(700, 450);
        assert_well_formed(&svg);
        assert!(svg.contains(">20</text>") || svg.contains(">10</text>"));
    }

    #[test]
    fn clip_segment_works() {
        let r = Rect {
            x: 0.0,
            y: 0.0,
            w: 10.0,
            h: 10.0,
        };
        assert_eq!(
            clip_segment((-5.0, 5.0), (15.0, 5.0), &r),
            Some(((0.0, 5.0), (10.0, 5.0)))
        );
        assert_eq!(clip_segment((-5.0, -5.0), (-1.0, 20.0), &r), None);
        assert_eq!(
            clip_segment((2.0, 2.0), (3.0, 3.0), &r),
            Some(((2.0, 2.0), (3.0, 3.0)))
        );
    }

    #[test]
    fn a_styled_series_looks_the_same_wherever_it_stands() {
        let s = |name: &str| Series::new(name, vec![1.0, 2.0], vec![1.0, 2.0]);
        let alone = LineChart {
            series: vec![s("a").with_style(3)],
            ..Default::default()
        }
        .to_svg(400, 300);
        let fourth = LineChart {
            series: vec![s("x"), s("y"), s("z"), s("a")],
            ..Default::default()
        }
        .to_svg(400, 300);
        let style = line_style(3);
        assert!(alone.contains(&style) && fourth.contains(&style));
        assert!(
            !alone.contains(&line_style(0)),
            "position 0 does not set the style"
        );
    }
}
