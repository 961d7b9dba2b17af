//! The shaker's drive: a seeded platform acceleration record of an input class, checked
//! against the class before any run. Model-free.
//!
//! Method: a random-phase multisine on the lines `f_k = k/T` inside the class band, each of
//! amplitude `A_k = √(2 G(f_k) Δf)`, rendered by one inverse FFT over `N = 2^m` samples at
//! [`FS_HZ`]. The record is periodic with period `T = N/fs`, so its periodogram over `T`
//! is the target PSD line by line (no leakage), a run measured over one period after a
//! lead-in taken from the end of the same period is in its periodic steady state, and the
//! displacement `−Σ A_k/ω_k² cos(…)` is bounded and has no mean or drift: a shaker with
//! that stroke can follow it. Seeds change only the phases.

use super::classes::InputClass;
use crate::Error;
use seatdyn_rng::Rng;
use seatdyn_signal::fft::fft_in_place as fft;
use std::f64::consts::PI;

/// Sample rate of the synthesis and of every run (Hz): 1024, so a run of 64 s is 2^16
/// samples; 57 samples per period at the highest band edge (17.78 Hz).
pub const FS_HZ: f64 = 1024.0;
/// The PSD tolerance: each one-third-octave band's mean PSD within this fraction of the
/// class's peak PSD of the target's mean over the same lines.
pub const PSD_TOLERANCE: f64 = 0.10;
/// The r.m.s. tolerance: within this fraction of the printed target.
pub const RMS_TOLERANCE: f64 = 0.05;

/// A synthesised platform record and its check.
#[derive(Clone, Debug)]
pub struct Synthesis {
    pub dt: f64,
    /// Vertical platform acceleration (m/s²) and displacement (m), one period.
    pub accel: Vec<f64>,
    pub displacement: Vec<f64>,
    pub check: InputCheck,
}

/// What the record was checked for before the run.
#[derive(Clone, Debug)]
pub struct InputCheck {
    /// Unweighted r.m.s. over the band (m/s²), and the class's printed target.
    pub rms_m_s2: f64,
    pub rms_target_m_s2: f64,
    /// Every band's PSD within [`PSD_TOLERANCE`] of the peak, and the r.m.s. within
    /// [`RMS_TOLERANCE`] of its target.
    pub psd_within_tolerance: bool,
    /// Largest band deviation over the peak PSD (fraction).
    pub worst_band_deviation: f64,
    pub bands: Vec<BandPsd>,
    /// Largest |displacement| (m): the shaker's stroke is twice this.
    pub displacement_peak_m: f64,
}

/// One one-third-octave band: its centre, edges and mean PSD ((m/s²)²/Hz).
#[derive(Clone, Copy, Debug)]
pub struct BandPsd {
    pub centre_hz: f64,
    pub low_hz: f64,
    pub high_hz: f64,
    pub target: f64,
    pub measured: f64,
}

/// Synthesise `class` over at least `duration_s` (rounded up to a power-of-two number of
/// samples at [`FS_HZ`]) with phases from `seed`, and check it.
pub fn synthesize(class: &InputClass, duration_s: f64, seed: u64) -> Result<Synthesis, Error> {
    if !(8.0..=2048.0).contains(&duration_s) {
        return Err(Error::Invalid(format!(
            "run duration {duration_s} s: must be 8-2048 s"
        )));
    }
    let n = ((duration_s * FS_HZ).ceil() as usize).next_power_of_two();
    let dt = 1.0 / FS_HZ;
    let df = FS_HZ / n as f64;
    let (lo, hi) = class.band_hz;
    let mut rng = Rng::new(seed);
    let (mut re, mut im) = (vec![0.0; n], vec![0.0; n]);
    let (mut dre, mut dim) = (vec![0.0; n], vec![0.0; n]);
    for k in 1..n / 2 {
        let f = k as f64 * df;
        // A phase for every line, so a line's phase does not depend on the band.
        let phi = 2.0 * PI * rng.uniform();
        if f < lo || f >= hi {
            continue;
        }
        let a = (2.0 * class.psd(f) * df).sqrt();
        let w2 = (2.0 * PI * f).powi(2);
        re[k] = a * phi.cos();
        im[k] = a * phi.sin();
        dre[k] = -re[k] / w2;
        dim[k] = -im[k] / w2;
    }
    fft(&mut re, &mut im, true);
    fft(&mut dre, &mut dim, true);
    let check = check(class, &re, dt);
    let displacement_peak_m = dre.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    Ok(Synthesis {
        dt,
        accel: re,
        displacement: dre,
        check: InputCheck {
            displacement_peak_m,
            ..check
        },
    })
}

/// One-sided periodogram of a record of one period (power-of-two length): the PSD line
/// `k` ((unit)²/Hz) at `k Δf`, `Δf = 1/(N dt)`, from 0 to the Nyquist frequency.
pub fn periodogram(x: &[f64], dt: f64) -> Result<(f64, Vec<f64>), Error> {
    let n = x.len();
    if !n.is_power_of_two() || n < 16 {
        return Err(Error::Invalid(format!(
            "periodogram of {n} samples: needs a power of two, at least 16"
        )));
    }
    let (mut re, mut im) = (x.to_vec(), vec![0.0; n]);
    fft(&mut re, &mut im, false);
    let df = 1.0 / (n as f64 * dt);
    let scale = 2.0 / ((n as f64).powi(2) * df);
    let lines = (0..=n / 2)
        .map(|k| (re[k] * re[k] + im[k] * im[k]) * scale)
        .collect();
    Ok((df, lines))
}

/// The one-third-octave bands (base 10, centres `10^(i/10)` Hz) whose centres lie in `band`.
pub fn third_octaves(band: (f64, f64)) -> Vec<(f64, f64, f64)> {
    (-10..=25)
        .map(|i| 10f64.powf(i as f64 / 10.0))
        .filter(|c| *c >= band.0 && *c <= band.1)
        .map(|c| (c, c * 10f64.powf(-0.05), c * 10f64.powf(0.05)))
        .collect()
}

/// The mean of periodogram `lines` (spacing `df`) over `[lo, hi)`, and of `target` there.
pub fn band_mean(
    lines: &[f64],
    df: f64,
    lo: f64,
    hi: f64,
    target: impl Fn(f64) -> f64,
) -> (f64, f64) {
    let (mut m, mut t, mut n) = (0.0, 0.0, 0usize);
    for (k, v) in lines.iter().enumerate() {
        let f = k as f64 * df;
        if f >= lo && f < hi {
            m += v;
            t += target(f);
            n += 1;
        }
    }
    let n = n.max(1) as f64;
    (m / n, t / n)
}

fn check(class: &InputClass, accel: &[f64], dt: f64) -> InputCheck {
    let (df, lines) = periodogram(accel, dt).unwrap_or((1.0, vec![]));
    let peak = class.peak_psd();
    let mut worst = 0.0f64;
    let bands: Vec<BandPsd> = third_octaves(class.band_hz)
        .into_iter()
        .map(|(c, lo, hi)| {
            let (measured, target) = band_mean(&lines, df, lo, hi, |f| class.psd(f));
            worst = worst.max((measured - target).abs() / peak);
            BandPsd {
                centre_hz: c,
                low_hz: lo,
                high_hz: hi,
                target,
                measured,
            }
        })
        .collect();
    let rms = (accel.iter().map(|a| a * a).sum::<f64>() / accel.len() as f64).sqrt();
    let rms_ok = (rms / class.rms_target - 1.0).abs() <= RMS_TOLERANCE;
    InputCheck {
        rms_m_s2: rms,
        rms_target_m_s2: class.rms_target,
        psd_within_tolerance: rms_ok && worst <= PSD_TOLERANCE && !bands.is_empty(),
        worst_band_deviation: worst,
        bands,
        displacement_peak_m: 0.0,
    }
}
