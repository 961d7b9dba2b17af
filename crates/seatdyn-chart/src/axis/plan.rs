//! Laying out an axis: the range from the data or the user, and ticks that fit the length.

use super::*;

#[derive(Debug, Clone)]
pub(crate) struct AxisPlan {
    pub(crate) scale: Scale,
    pub(crate) lo: f64,
    pub(crate) hi: f64,
    pub(crate) ticks: Vec<Tick>,
}

impl AxisPlan {
    /// Fraction 0..1 of the way from `lo` to `hi`, or `None` if `v` cannot be
    /// placed on this axis.
    pub(crate) fn frac(&self, v: f64) -> Option<f64> {
        if !valid(v, self.scale) {
            return None;
        }
        let t = match self.scale {
            Scale::Linear => (v - self.lo) / (self.hi - self.lo),
            Scale::Log => (v.log10() - self.lo.log10()) / (self.hi.log10() - self.lo.log10()),
        };
        t.is_finite().then_some(t)
    }
}

/// How an axis range is requested.
pub(crate) struct RangeSpec {
    pub(crate) scale: Scale,
    pub(crate) explicit: Option<(f64, f64)>,
    /// Data extent (min, max) of the values to show.
    pub(crate) data: Option<(f64, f64)>,
    /// Headroom below / above the data, as fractions of the span (in log
    /// space on a log axis).
    pub(crate) pad_lo: f64,
    pub(crate) pad_hi: f64,
    /// Whether 0 must stay inside a linear range (bar charts).
    pub(crate) include_zero: bool,
}

pub(crate) fn usable_range(r: Option<(f64, f64)>, scale: Scale) -> Option<(f64, f64)> {
    let (a, b) = r?;
    let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
    (valid(lo, scale) && valid(hi, scale) && hi > lo && (hi - lo).is_finite()).then_some((lo, hi))
}

/// Whether labels at pixel positions `pos` (along an axis of `len` px) fit
/// without overlapping. Horizontal axes compare label widths, vertical ones
/// line heights.
pub(crate) fn labels_fit(
    ticks: &[Tick],
    plan: &AxisPlan,
    len: f64,
    horizontal: bool,
    size: f64,
) -> bool {
    let mut prev: Option<(f64, f64)> = None; // (position, half extent)
    for t in ticks {
        let Some(label) = &t.label else { continue };
        let Some(f) = plan.frac(t.value) else {
            continue;
        };
        let p = f * len;
        let half = if horizontal {
            text_width(label, size) / 2.0
        } else {
            size * 0.6
        };
        if let Some((pp, ph)) = prev {
            let gap = if horizontal { 10.0 } else { 4.0 };
            if p - half < pp + ph + gap {
                return false;
            }
        }
        prev = Some((p, half));
    }
    true
}

/// Chooses range and ticks for an axis `len` px long.
pub(crate) fn plan_axis(spec: &RangeSpec, len: f64, horizontal: bool) -> AxisPlan {
    match spec.scale {
        Scale::Linear => plan_linear(spec, len, horizontal),
        Scale::Log => plan_log(spec, len, horizontal),
    }
}

/// A linear axis: the range with headroom, then the densest 1-2-5 step whose labels fit.
fn plan_linear(spec: &RangeSpec, len: f64, horizontal: bool) -> AxisPlan {
    let scale = spec.scale;
    let explicit = usable_range(spec.explicit, scale);
    let (dmin, dmax) = match (explicit, spec.data) {
        (Some(r), _) => r,
        (None, Some(d)) => d,
        (None, None) => (0.0, 1.0),
    };
    let (mut dmin, mut dmax) = (dmin, dmax);
    if spec.include_zero && explicit.is_none() {
        dmin = dmin.min(0.0);
        dmax = dmax.max(0.0);
    }
    if dmax <= dmin {
        let d = if dmin == 0.0 { 1.0 } else { dmin.abs() * 0.1 };
        dmin -= d;
        dmax += d;
    }
    let span = dmax - dmin;
    let mut plo = dmin - spec.pad_lo * span;
    let mut phi = dmax + spec.pad_hi * span;
    // Do not let headroom push a non-negative quantity below zero.
    if dmin >= 0.0 && plo < 0.0 {
        plo = 0.0;
    }
    if dmax <= 0.0 && phi > 0.0 {
        phi = 0.0;
    }
    let per_tick = if horizontal { 90.0 } else { 45.0 };
    let max_ticks = (len / per_tick).clamp(2.0, 10.0);
    let mut step = nice_step((phi - plo) / max_ticks);
    let mut best: Option<AxisPlan> = None;
    for _ in 0..40 {
        let (lo, hi) = match explicit {
            Some(r) => r,
            None => ((plo / step).floor() * step, (phi / step).ceil() * step),
        };
        let (lo, hi) = (clean(lo), clean(hi));
        let values = linear_ticks(lo, hi, step);
        let labels = linear_labels(&values, step);
        let ticks: Vec<Tick> = values
            .iter()
            .zip(labels)
            .map(|(&v, l)| Tick {
                value: v,
                major: true,
                label: Some(l),
            })
            .collect();
        let plan = AxisPlan {
            scale,
            lo,
            hi,
            ticks,
        };
        if hi > lo && labels_fit(&plan.ticks, &plan, len, horizontal, TICK_SIZE) {
            return plan;
        }
        if best.is_none() && hi > lo {
            best = Some(plan);
        }
        step = next_step(step);
    }
    best.unwrap_or(AxisPlan {
        scale,
        lo: 0.0,
        hi: 1.0,
        ticks: Vec::new(),
    })
}

/// Labels the top end of a log axis when no label stands near it, so a reader sees where
/// the axis stops (a 0.1–20 Hz axis otherwise ends at its last decade label, 10).
pub(crate) fn label_top_end(mut ticks: Vec<Tick>, lo: f64, hi: f64) -> Vec<Tick> {
    let span = hi.log10() - lo.log10();
    let last = ticks
        .iter()
        .filter(|t| t.label.is_some())
        .map(|t| t.value)
        .fold(f64::NAN, f64::max);
    if span.is_nan()
        || span <= 0.0
        || (last.is_finite() && (hi.log10() - last.log10()) < 0.12 * span)
    {
        return ticks;
    }
    match ticks.iter_mut().find(|t| (t.value / hi - 1.0).abs() < 1e-9) {
        Some(t) => t.label = Some(log_label(t.value)),
        None => ticks.push(Tick {
            value: hi,
            major: false,
            label: Some(log_label(hi)),
        }),
    }
    ticks
}

/// A log axis: decades around the data, labelled as densely as the labels fit.
fn plan_log(spec: &RangeSpec, len: f64, horizontal: bool) -> AxisPlan {
    let scale = spec.scale;
    let explicit = usable_range(spec.explicit, scale);
    let (lo, hi) = match (explicit, spec.data) {
        (Some(r), _) => r,
        (None, Some((mut a, mut b))) => {
            if b <= a * (1.0 + 1e-12) {
                a /= 2.0;
                b *= 2.0;
            }
            let (la, lb) = (a.log10(), b.log10());
            let span = lb - la;
            let lo = snap_down_125(10f64.powf(la - spec.pad_lo * span));
            let hi = nice_step(10f64.powf(lb + spec.pad_hi * span));
            (lo.max(1e-300), hi.min(LIN_LIMIT))
        }
        (None, None) => (1.0, 10.0),
    };
    let mut mode = default_log_labels(lo, hi);
    let plan_for = |mode| AxisPlan {
        scale,
        lo,
        hi,
        ticks: label_top_end(log_ticks(lo, hi, mode), lo, hi),
    };
    for _ in 0..12 {
        let plan = plan_for(mode);
        if labels_fit(&plan.ticks, &plan, len, horizontal, TICK_SIZE) {
            return plan;
        }
        mode = match mode {
            LogLabels::All => LogLabels::OneTwoFive,
            LogLabels::OneTwoFive => LogLabels::Decades(1),
            LogLabels::Decades(n) => LogLabels::Decades(match n {
                1 => 2,
                2 => 3,
                3 => 5,
                n => n * 2,
            }),
        };
    }
    plan_for(mode)
}

pub(crate) fn extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((a, b)) => Some((a.min(v), b.max(v))),
    })
}
