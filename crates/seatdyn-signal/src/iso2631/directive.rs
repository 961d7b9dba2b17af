//! The EU whole-body vibration values of Directive 2002/44/EC: daily exposure `A(8)`, the
//! daily VDV, and the action and limit values.

/// Daily exposure action value, `A(8)` = 0.5 m/s² (Directive 2002/44/EC, Article 3(2)).
pub const EU_A8_ACTION: f64 = 0.5;
/// Daily exposure limit value, `A(8)` = 1.15 m/s² (Article 3(2)).
pub const EU_A8_LIMIT: f64 = 1.15;
/// Alternative action value as a daily VDV, 9.1 m/s^1.75 (Article 3(2)).
pub const EU_VDV_ACTION: f64 = 9.1;
/// Alternative limit value as a daily VDV, 21 m/s^1.75 (Article 3(2)).
pub const EU_VDV_LIMIT: f64 = 21.0;
/// Reference period of `A(8)` (Article 3(2); Annex, Part B, 1), hours.
pub const EU_REFERENCE_HOURS: f64 = 8.0;

/// Daily exposure `A(8) = a_w √(T / 8 h)` (Directive Annex, Part B, 1), with `a_w` the
/// governing axis value ([`health_axis_value`](super::health_axis_value)) and `T` the daily exposure in hours.
/// NaN for negative or non-finite input.
pub fn daily_exposure_a8(a_w: f64, hours: f64) -> f64 {
    if !(a_w >= 0.0 && a_w.is_finite() && hours >= 0.0 && hours.is_finite()) {
        return f64::NAN;
    }
    a_w * (hours / EU_REFERENCE_HOURS).sqrt()
}

/// Hours of exposure at constant `a_w` after which `A(8)` reaches `target` (e.g.
/// [`EU_A8_ACTION`]): `8 h (target / a_w)²`. NaN for non-positive or non-finite input.
pub fn hours_to_a8(a_w: f64, target: f64) -> f64 {
    if !(a_w > 0.0 && a_w.is_finite() && target > 0.0 && target.is_finite()) {
        return f64::NAN;
    }
    EU_REFERENCE_HOURS * (target / a_w) * (target / a_w)
}

/// A day's VDV from one measured over `t_meas_s`, assuming the measured conditions last
/// the whole `t_day_s`: `VDV_day = VDV_meas (T_day / T_meas)^¼` (the fourth-power dose adds
/// linearly in time, ISO 2631-1 6.3.2). NaN for bad input.
pub fn daily_vdv(vdv_meas: f64, t_meas_s: f64, t_day_s: f64) -> f64 {
    if !(vdv_meas >= 0.0
        && vdv_meas.is_finite()
        && t_meas_s > 0.0
        && t_meas_s.is_finite()
        && t_day_s >= 0.0
        && t_day_s.is_finite())
    {
        return f64::NAN;
    }
    vdv_meas * (t_day_s / t_meas_s).powf(0.25)
}

/// A daily exposure against the Directive's two values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum DirectiveLevel {
    /// At or below the action value.
    BelowAction,
    /// Above the action value, at or below the limit value (Article 5 duties apply).
    AboveAction,
    /// Above the limit value (Article 7: must not be exceeded).
    AboveLimit,
}

fn level(v: f64, action: f64, limit: f64) -> Option<DirectiveLevel> {
    if !(v >= 0.0 && v.is_finite()) {
        return None;
    }
    Some(if v > limit {
        DirectiveLevel::AboveLimit
    } else if v > action {
        DirectiveLevel::AboveAction
    } else {
        DirectiveLevel::BelowAction
    })
}

/// `A(8)` against 0.5 / 1.15 m/s². `None` for a negative or non-finite value.
pub fn assess_a8(a8: f64) -> Option<DirectiveLevel> {
    level(a8, EU_A8_ACTION, EU_A8_LIMIT)
}

/// A daily VDV against 9.1 / 21 m/s^1.75. `None` for a negative or non-finite value.
pub fn assess_vdv(vdv_day: f64) -> Option<DirectiveLevel> {
    level(vdv_day, EU_VDV_ACTION, EU_VDV_LIMIT)
}
