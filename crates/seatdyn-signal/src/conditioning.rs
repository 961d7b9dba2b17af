//! Signal helpers the ride evaluation shares with its callers: a measured acceleration
//! record turned into the floor displacement the model is driven with, and log-log
//! interpolation in a PSD table.

/// Removes the mean and the least-squares linear trend of `v`, in place.
fn detrend(v: &mut [f64]) {
    let n = v.len() as f64;
    let mx = (n - 1.0) / 2.0;
    let my = v.iter().sum::<f64>() / n;
    let sxy: f64 = v
        .iter()
        .enumerate()
        .map(|(i, y)| (i as f64 - mx) * (y - my))
        .sum();
    let sxx: f64 = (0..v.len()).map(|i| (i as f64 - mx).powi(2)).sum();
    let b = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    for (i, y) in v.iter_mut().enumerate() {
        *y -= my + b * (i as f64 - mx);
    }
}

/// Double integration (trapezoidal) of an acceleration record sampled every `dt` to
/// displacement, with mean and linear-trend removal before and after each step: the usual
/// drift control for measured records, whose offset and slow drift would otherwise grow
/// quadratically.
///
/// The detrending also removes the slow content of a record (a few cycles' worth of the
/// lowest frequencies); the ISO weightings, which fall off below 0.4 Hz, hardly see it.
///
/// ```
/// // A sensor offset (constant acceleration) is drift, not motion: it integrates to rest.
/// let x = seatdyn_signal::conditioning::displacement_from_acceleration(&vec![0.3; 5_000], 1e-3);
/// assert!(x.iter().all(|v| v.abs() < 1e-12));
/// ```
pub fn displacement_from_acceleration(a: &[f64], dt: f64) -> Vec<f64> {
    let mut acc = a.to_vec();
    detrend(&mut acc);
    let integrate = |y: &[f64]| {
        let mut out = vec![0.0; y.len()];
        for k in 1..y.len() {
            out[k] = out[k - 1] + 0.5 * (y[k] + y[k - 1]) * dt;
        }
        out
    };
    let mut v = integrate(&acc);
    detrend(&mut v);
    let mut x = integrate(&v);
    detrend(&mut x);
    x
}

/// Log-log interpolation in a table of `(x, psd)` points sorted by `x`, zero outside it
/// (linear between points where a value is zero).
pub fn log_log_table(t: Vec<(f64, f64)>) -> impl Fn(f64) -> f64 {
    move |f: f64| {
        if t.is_empty() || f < t[0].0 || f > t[t.len() - 1].0 {
            return 0.0;
        }
        if t.len() == 1 {
            return t[0].1;
        }
        let i = t.partition_point(|p| p.0 < f).clamp(1, t.len() - 1);
        let (a, b) = (t[i - 1], t[i]);
        if a.1 <= 0.0 || b.1 <= 0.0 {
            return a.1 + (b.1 - a.1) * (f - a.0) / (b.0 - a.0);
        }
        let r = (f / a.0).ln() / (b.0 / a.0).ln();
        (a.1.ln() + r * (b.1 / a.1).ln()).exp()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_power_law_is_interpolated_exactly() {
        // S = f⁻² through two points: log-log interpolation reproduces it in between.
        let s = log_log_table(vec![(1.0, 1.0), (10.0, 0.01)]);
        assert!((s(3.0) - 1.0 / 9.0).abs() < 1e-12);
        assert_eq!(s(0.5), 0.0);
        assert_eq!(s(11.0), 0.0);
    }
}
