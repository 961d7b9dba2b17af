//! The coordinate layer: axis ranges, 1-2-5 linear and decade log ticks, their labels, the
//! mapping of data values to a fraction of the axis, and drawing the grid and tick labels.
//!
//! Ticks and their labels are here; `plan` lays an axis out on a given length (range, tick
//! density, labels that fit); `draw` writes the frame, grid and tick labels.

use crate::svg::*;
use crate::*;

mod draw;
mod plan;

pub(crate) use draw::*;
pub(crate) use plan::*;

/// Largest magnitude accepted on a linear axis (keeps spans finite).
pub(crate) const LIN_LIMIT: f64 = 1e300;

pub(crate) fn valid(v: f64, scale: Scale) -> bool {
    match scale {
        Scale::Linear => v.is_finite() && v.abs() <= LIN_LIMIT,
        Scale::Log => v.is_finite() && v > 1e-300 && v <= LIN_LIMIT,
    }
}

/// The smallest of 1, 2, 5 × 10ⁿ that is >= `raw`.
pub fn nice_step(raw: f64) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let e = 10f64.powi(raw.log10().floor() as i32);
    let f = raw / e;
    let m = if f <= 1.0 + 1e-9 {
        1.0
    } else if f <= 2.0 + 1e-9 {
        2.0
    } else if f <= 5.0 + 1e-9 {
        5.0
    } else {
        10.0
    };
    clean(m * e)
}

/// The next 1-2-5 step above `step` (1 -> 2 -> 5 -> 10).
pub(crate) fn next_step(step: f64) -> f64 {
    nice_step(step * 1.01)
}

/// Multiples of `step` within `[lo, hi]` (inclusive, with a small tolerance).
pub fn linear_ticks(lo: f64, hi: f64, step: f64) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite() && step.is_finite() && step > 0.0 && hi >= lo) {
        return Vec::new();
    }
    let k0 = (lo / step - 1e-9).ceil();
    let k1 = (hi / step + 1e-9).floor();
    if !(k0.is_finite() && k1.is_finite()) || k1 - k0 > 1000.0 {
        return Vec::new();
    }
    let mut out = Vec::new();
    let mut k = k0;
    while k <= k1 {
        let v = clean(k * step);
        out.push(if v.abs() < step * 1e-9 { 0.0 } else { v });
        k += 1.0;
    }
    out
}

/// Labels for linear ticks spaced `step` apart.
pub(crate) fn linear_labels(ticks: &[f64], step: f64) -> Vec<String> {
    let max_abs = ticks.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if max_abs >= 1e6 || (step < 1e-4 && max_abs < 1e-2) {
        // Scientific: as many mantissa digits as the step needs.
        return ticks
            .iter()
            .map(|&v| {
                if v == 0.0 {
                    "0".to_string()
                } else {
                    let sig = (v.abs().log10().floor() - step.log10().floor()) as i64 + 1;
                    format_sci(v, sig.clamp(1, 6) as usize)
                }
            })
            .collect();
    }
    let decimals = (-step.log10() - 1e-9).ceil().clamp(0.0, 12.0) as usize;
    ticks
        .iter()
        .map(|&v| {
            if v == 0.0 {
                "0".to_string()
            } else {
                minus(format!("{:.*}", decimals, v))
            }
        })
        .collect()
}

/// Label for a value on a log axis (plain between 1e-4 and 1e5).
pub(crate) fn log_label(v: f64) -> String {
    let v = clean(v);
    if (1e-4..1e5).contains(&v) {
        let mut s = format!("{}", v);
        if s.ends_with(".0") {
            s.truncate(s.len() - 2);
        }
        s
    } else {
        format_sci(v, 2)
    }
}

/// A tick on an axis: its value, whether it is a major tick (drawn longer,
/// with a stronger grid line) and its label, if it has one.
#[derive(Debug, Clone, PartialEq)]
pub struct Tick {
    pub value: f64,
    pub major: bool,
    pub label: Option<String>,
}

/// How densely a log axis is labelled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum LogLabels {
    /// Every tick 1..9 × 10ⁿ.
    All,
    /// 1, 2 and 5 × 10ⁿ.
    OneTwoFive,
    /// Every `n`-th decade.
    Decades(i32),
}

/// Ticks of a log axis over `[lo, hi]`: decades as major ticks, 2..9 × 10ⁿ as
/// minor ticks (left out when the axis spans more than 12 decades).
pub(crate) fn log_ticks(lo: f64, hi: f64, labels: LogLabels) -> Vec<Tick> {
    let mut out = Vec::new();
    if !(lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite()) {
        return out;
    }
    let a = lo.log10();
    let b = hi.log10();
    let d0 = (a - 1e-9).floor() as i32;
    let d1 = (b + 1e-9).ceil() as i32;
    let minors = b - a <= 12.0;
    let in_range = |v: f64| v >= lo * (1.0 - 1e-9) && v <= hi * (1.0 + 1e-9);
    for d in d0..=d1 {
        let e = 10f64.powi(d);
        for m in 1..=9 {
            if m > 1 && !minors {
                break;
            }
            let v = clean(m as f64 * e);
            if !in_range(v) {
                continue;
            }
            let labelled = match labels {
                LogLabels::All => true,
                LogLabels::OneTwoFive => matches!(m, 1 | 2 | 5),
                LogLabels::Decades(n) => m == 1 && d.rem_euclid(n.max(1)) == 0,
            };
            out.push(Tick {
                value: v,
                major: m == 1,
                label: labelled.then(|| log_label(v)),
            });
        }
    }
    out
}

/// Public for tests and callers: ticks of a log axis with the default label
/// density (decades when the axis spans two or more, else 1-2-5, else all).
#[allow(dead_code)] // public helper, used by tests and callers that draw their own axes
pub fn log_axis_ticks(lo: f64, hi: f64) -> Vec<Tick> {
    log_ticks(lo, hi, default_log_labels(lo, hi))
}

pub(crate) fn default_log_labels(lo: f64, hi: f64) -> LogLabels {
    let majors = log_ticks(lo, hi, LogLabels::Decades(1))
        .iter()
        .filter(|t| t.major)
        .count();
    if majors >= 3 {
        LogLabels::Decades(1)
    } else if log_ticks(lo, hi, LogLabels::OneTwoFive)
        .iter()
        .filter(|t| t.label.is_some())
        .count()
        >= 3
    {
        LogLabels::OneTwoFive
    } else {
        LogLabels::All
    }
}

pub(crate) fn snap_down_125(v: f64) -> f64 {
    let e = 10f64.powi(v.log10().floor() as i32);
    let m = v / e;
    let s = if m >= 5.0 * (1.0 - 1e-9) {
        5.0
    } else if m >= 2.0 * (1.0 - 1e-9) {
        2.0
    } else {
        1.0
    };
    clean(s * e)
}

/// A laid-out axis: range, scale and ticks.
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_steps_are_1_2_5() {
        assert_eq!(nice_step(0.7), 1.0);
        assert_eq!(nice_step(1.0), 1.0);
        assert_eq!(nice_step(1.3), 2.0);
        assert_eq!(nice_step(3.0), 5.0);
        assert_eq!(nice_step(7.0), 10.0);
        assert_eq!(nice_step(0.031), 0.05);
        assert_eq!(nice_step(1234.0), 2000.0);
        assert_eq!(nice_step(f64::NAN), 1.0);
        assert_eq!(nice_step(0.0), 1.0);
        assert_eq!(next_step(1.0), 2.0);
        assert_eq!(next_step(2.0), 5.0);
        assert_eq!(next_step(5.0), 10.0);
        assert_eq!(next_step(0.5), 1.0);
    }

    #[test]
    fn linear_ticks_are_clean_multiples() {
        assert_eq!(
            linear_ticks(0.0, 1.0, 0.2),
            vec![0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
        );
        assert_eq!(
            linear_ticks(-0.3, 0.3, 0.1),
            vec![-0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3]
        );
        assert_eq!(linear_ticks(0.05, 0.95, 0.5), vec![0.5]);
        assert!(linear_ticks(0.0, 1.0, 0.0).is_empty());
        assert!(linear_ticks(f64::NAN, 1.0, 0.1).is_empty());
        assert!(
            linear_ticks(0.0, 1e300, 1e-300).is_empty(),
            "absurd tick counts are refused"
        );
        let labels = linear_labels(&linear_ticks(-1.0, 1.0, 0.5), 0.5);
        assert_eq!(
            labels,
            vec!["\u{2212}1.0", "\u{2212}0.5", "0", "0.5", "1.0"]
        );
        assert_eq!(
            linear_labels(&[0.0, 2e6, 4e6], 2e6),
            vec!["0", "2×10⁶", "4×10⁶"]
        );
    }

    #[test]
    fn auto_linear_range_has_headroom_and_nice_ends() {
        let spec = RangeSpec {
            scale: Scale::Linear,
            explicit: None,
            data: Some((0.2, 4.8)),
            pad_lo: 0.04,
            pad_hi: 0.04,
            include_zero: false,
        };
        let p = plan_axis(&spec, 300.0, false);
        assert_eq!((p.lo, p.hi), (0.0, 5.0));
        let values: Vec<f64> = p.ticks.iter().map(|t| t.value).collect();
        assert_eq!(values, vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0]);
        // Constant data still gives a usable range.
        let spec = RangeSpec {
            data: Some((3.0, 3.0)),
            ..spec
        };
        let p = plan_axis(&spec, 300.0, false);
        assert!(p.lo < 3.0 && p.hi > 3.0 && p.ticks.len() >= 2);
        // Explicit ranges are kept exactly, in either order.
        let spec = RangeSpec {
            explicit: Some((10.0, -10.0)),
            ..spec
        };
        let p = plan_axis(&spec, 300.0, false);
        assert_eq!((p.lo, p.hi), (-10.0, 10.0));
    }

    #[test]
    fn the_top_end_of_a_log_axis_is_labelled() {
        // 0.1–20 Hz: decades label 0.1, 1 and 10; 20 stands far from 10 and gets a label.
        let t = label_top_end(log_ticks(0.1, 20.0, LogLabels::Decades(1)), 0.1, 20.0);
        assert!(t
            .iter()
            .any(|t| t.value == 20.0 && t.label.as_deref() == Some("20")));
        // 0.1–10: the top end is a decade and already labelled; nothing is added.
        let t0 = log_ticks(0.1, 10.0, LogLabels::Decades(1));
        assert_eq!(label_top_end(t0.clone(), 0.1, 10.0), t0);
    }

    #[test]
    fn log_ticks_are_decades_with_minors() {
        let t = log_axis_ticks(0.1, 100.0);
        let majors: Vec<f64> = t.iter().filter(|t| t.major).map(|t| t.value).collect();
        assert_eq!(majors, vec![0.1, 1.0, 10.0, 100.0]);
        assert_eq!(t.iter().filter(|t| !t.major).count(), 3 * 8);
        assert!(
            t.iter().any(|t| (t.value - 0.3).abs() < 1e-12 && !t.major),
            "0.3 is exact, not 0.30000000000000004"
        );
        let labels: Vec<&str> = t.iter().filter_map(|t| t.label.as_deref()).collect();
        assert_eq!(labels, vec!["0.1", "1", "10", "100"]);
        // One decade: 1-2-5 labels.
        let labels: Vec<String> = log_axis_ticks(1.0, 10.0)
            .into_iter()
            .filter_map(|t| t.label)
            .collect();
        assert_eq!(labels, vec!["1", "2", "5", "10"]);
        // Less than a decade: every minor tick is labelled.
        let labels: Vec<String> = log_axis_ticks(2.0, 8.0)
            .into_iter()
            .filter_map(|t| t.label)
            .collect();
        assert_eq!(labels, vec!["2", "3", "4", "5", "6", "7", "8"]);
        // Far decades use powers of ten.
        let labels: Vec<String> = log_axis_ticks(1e-6, 1e-4)
            .into_iter()
            .filter_map(|t| t.label)
            .collect();
        assert_eq!(labels, vec!["10⁻⁶", "10⁻⁵", "0.0001"]);
        // Bad ranges give no ticks rather than panicking.
        assert!(log_axis_ticks(0.0, 10.0).is_empty());
        assert!(log_axis_ticks(-1.0, 10.0).is_empty());
        assert!(log_axis_ticks(10.0, 1.0).is_empty());
    }
}
