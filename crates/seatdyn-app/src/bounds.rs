//! One gate for every number that enters the runtime from a front end (moved from the CLI's
//! `validate.rs`, so the Python package checks the same bounds): parameters,
//! amplitudes, phases, frequency grids, limits, optimiser and ride settings.
//!
//! Every check runs before anything is allocated or computed, names the option the user
//! typed, and uses the bounds printed in `--help` and docs/reliability.md — so an input is
//! either computed to a finite result or refused here, never turned into a hang, an abort
//! or a `null` further down. The bounds are not physics limits of the model (it is linear);
//! they are the range in which double precision still resolves the answer and the output
//! stays a size a person or a program can read.

use crate::error::{Error, Result};

/// Frequencies (Hz) accepted on a grid. Below 0.01 Hz a constant-acceleration input means
/// floor displacements of kilometres (A/ω²) and the absorbed power grows without bound as
/// f → 0; above 10 kHz a model of a seated body has no meaning and ω² overflows sooner.
pub const FREQ_MIN_HZ: f64 = 0.01;
pub const FREQ_MAX_HZ: f64 = 1e4;
/// Points on one grid: the FRF of a 20-DOF model at this many points is ~35 MB of JSON.
pub const MAX_FREQS: usize = 100_000;
/// Floor amplitudes: up to 1 m of displacement or 1000 m/s² (100 g) of acceleration.
pub const MAX_DISPLACEMENT_M: f64 = 1.0;
pub const MAX_ACCELERATION_M_S2: f64 = 1000.0;
/// Optimiser: the DE population (below 4 the mutation cannot draw distinct partners),
/// generations and restarts.
pub const POPULATION_RANGE: (usize, usize) = (4, 10_000);
pub const MAX_GENERATIONS: usize = 100_000;
pub const MAX_RESTARTS: u64 = 1_000;
/// A sag or travel limit (mm); 0 removes the limit.
pub const MAX_LIMIT_MM: f64 = 10_000.0;
/// Ride: the sample rate must put the 100 Hz band-limiting corner of W_k and W_d below the
/// Nyquist frequency; the record is limited by the road synthesiser's sample count.
pub const RIDE_FS_RANGE: (f64, f64) = (200.0, 20_000.0);
pub const MAX_SPEED_KMH: f64 = 500.0;
/// The slowest speed: at 1 km/h the ISO 8608 road still puts its spectrum inside the ride
/// grid (0.05–80 Hz spans 0.18–290 cycles per metre); slower, the seat sees no motion and
/// ratio metrics (crest factor) have nothing to divide by.
pub const MIN_SPEED_KMH: f64 = 1.0;

/// A number from an option, or the option's name and what was wrong.
fn number(option: &str, text: &str) -> Result<f64> {
    text.trim()
        .parse::<f64>()
        .map_err(|_| Error::option(option, format!("{option}: `{text}` is not a number")))
}

/// `--freq START:STOP:STEP` within [FREQ_MIN_HZ, FREQ_MAX_HZ] and at most MAX_FREQS points.
pub fn freq_grid(option: &str, s: &str) -> Result<(f64, f64, f64)> {
    let shape = || {
        Error::option(
            option,
            format!(
                "{option} `{s}`: expected START:STOP:STEP in Hz with START <= STOP and STEP > 0"
            ),
        )
    };
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() != 3 {
        return Err(shape());
    }
    let v: Vec<f64> = parts
        .iter()
        .map(|p| number(option, p))
        .collect::<Result<_>>()?;
    let (start, stop, step) = (v[0], v[1], v[2]);
    if !(step > 0.0 && stop >= start) || v.iter().any(|x| !x.is_finite()) {
        return Err(shape());
    }
    if !(start >= FREQ_MIN_HZ && stop <= FREQ_MAX_HZ) {
        return Err(Error::option(
            option,
            format!("{option} `{s}`: frequencies must lie in [{FREQ_MIN_HZ}, {FREQ_MAX_HZ}] Hz"),
        ));
    }
    let count = (stop - start) / step;
    if !(count < MAX_FREQS as f64) {
        return Err(Error::option(
            option,
            format!(
            "{option} `{s}`: {} frequencies; at most {MAX_FREQS} are allowed (use a larger STEP)",
            count.floor() + 1.0
        ),
        ));
    }
    Ok((start, stop, step))
}

/// `--input displacement:METRES` or `acceleration:M_PER_S2` within the amplitude bounds.
pub fn amplitude(option: &str, s: &str) -> Result<()> {
    let Some((kind, v)) = s.split_once(':') else {
        return Err(Error::option(option, format!(
            "{option} `{s}`: expected displacement:METRES or acceleration:M_PER_S2 (or per axis, acceleration:AX,AZ)"
        )));
    };
    let (max, unit) = match kind {
        "displacement" | "d" => (MAX_DISPLACEMENT_M, "m"),
        "acceleration" | "a" => (MAX_ACCELERATION_M_S2, "m/s^2"),
        _ => {
            return Err(Error::option(
                option,
                format!("{option} `{kind}`: use displacement or acceleration"),
            ))
        }
    };
    // One amplitude for both axes, or one per axis (x0, z0) where zero switches an axis off.
    let parts: Vec<&str> = v.split(',').collect();
    if parts.len() > 2 {
        return Err(Error::option(
            option,
            format!("{option} {s}: give one amplitude or two (x0,z0)"),
        ));
    }
    let mut any = false;
    for p in &parts {
        let a = number(option, p)?;
        let ok = if parts.len() == 1 { a > 0.0 } else { a >= 0.0 };
        if !(ok && a <= max) {
            return Err(Error::option(
                option,
                format!(
                    "{option} {s}: the amplitude must be in (0, {max}] {unit}{}",
                    if parts.len() == 2 {
                        " (per axis: [0, max], not both 0)"
                    } else {
                        ""
                    }
                ),
            ));
        }
        any |= a > 0.0;
    }
    if !any {
        return Err(Error::option(
            option,
            format!("{option} {s}: at least one axis needs a positive amplitude"),
        ));
    }
    Ok(())
}

/// `--combine coherent:PHASE_DEG`: a finite phase within one turn either way.
pub fn phase_deg(option: &str, s: &str) -> Result<f64> {
    let v = number(option, s)?;
    if !(v.abs() <= 360.0) {
        return Err(Error::option(
            option,
            format!("{option}: the phase must be in [-360, 360] degrees, got `{s}`"),
        ));
    }
    Ok(v)
}

/// `--limit ELEMENT:KIND=MM`: 0 removes the limit, otherwise (0, MAX_LIMIT_MM] mm.
pub fn limit_mm(option: &str, whole: &str, mm: &str) -> Result<f64> {
    let v = mm.trim().parse::<f64>().map_err(|_| {
        Error::option(
            option,
            format!("{option} `{whole}`: `{mm}` is not a number of millimetres"),
        )
    })?;
    if !(v == 0.0 || (v > 0.0 && v <= MAX_LIMIT_MM)) {
        return Err(Error::option(
            option,
            format!(
                "{option} `{whole}`: a limit must be in (0, {MAX_LIMIT_MM}] mm, or 0 to remove it"
            ),
        ));
    }
    Ok(v)
}

/// Optimiser settings: population (0 means automatic), generations and restarts.
pub fn optimizer(population: usize, generations: usize, restarts: u64) -> Result<()> {
    let (lo, hi) = POPULATION_RANGE;
    if population != 0 && !(lo..=hi).contains(&population) {
        return Err(Error::option(
            "--population",
            format!("--population {population}: use 0 (automatic) or {lo} to {hi}"),
        ));
    }
    if !(1..=MAX_GENERATIONS).contains(&generations) {
        return Err(Error::option(
            "--generations",
            format!("--generations {generations}: use 1 to {MAX_GENERATIONS}"),
        ));
    }
    if !(1..=MAX_RESTARTS).contains(&restarts) {
        return Err(Error::option(
            "--restarts",
            format!("--restarts {restarts}: use 1 to {MAX_RESTARTS}"),
        ));
    }
    Ok(())
}

/// Ride settings, all checked against the bounds in `seatdyn ride --help`.
pub fn ride(speed_kmh: f64, duration_s: f64, fs_hz: f64, exposure_h: f64) -> Result<()> {
    if !(MIN_SPEED_KMH..=MAX_SPEED_KMH).contains(&speed_kmh) {
        return Err(Error::option(
            "--speed-kmh",
            format!("--speed-kmh {speed_kmh:?}: use {MIN_SPEED_KMH} to {MAX_SPEED_KMH} km/h"),
        ));
    }
    if !(exposure_h > 0.0 && exposure_h <= 24.0) {
        return Err(Error::option(
            "--exposure-h",
            format!("--exposure-h {exposure_h:?}: use (0, 24] hours"),
        ));
    }
    let (lo, hi) = RIDE_FS_RANGE;
    if !(fs_hz > lo && fs_hz <= hi) {
        return Err(Error::option(
            "--fs",
            format!(
                "--fs {fs_hz:?}: use more than {lo} Hz (twice the 100 Hz band-limiting corner of \
             the ISO 2631-1 weightings) and at most {hi} Hz"
            ),
        ));
    }
    let max = seatdyn::road::MAX_SAMPLES as f64;
    // ISO 2631-1's metrics need at least one second of record.
    if !(duration_s >= 1.0 && duration_s * fs_hz <= max) {
        return Err(Error::option(
            "--duration-s",
            format!(
                "--duration-s {duration_s:?}: use 1 to {} s at --fs {fs_hz:?} (ISO 2631-1 metrics \
             need one second; at most {} samples)",
                (max / fs_hz).floor(),
                seatdyn::road::MAX_SAMPLES
            ),
        ));
    }
    Ok(())
}

/// Every design the optimiser may visit must be one `seatdyn power --param` accepts: the
/// bounds are finite, ordered and normal numbers, and the model is well posed at every
/// corner of the box (all corners up to 10 variables, else each variable's ends alone).
pub fn design_box(l: &crate::Session, vars: &[seatdyn::design::Variable]) -> Result<()> {
    for v in vars {
        if !(v.lower.is_normal() && v.lower > 0.0 && v.upper > v.lower && v.upper.is_finite()) {
            return Err(Error::option(
                "--vary",
                format!(
                    "--vary {}={:e}:{:e}: bounds must be finite with 0 < LOWER < UPPER",
                    v.param, v.lower, v.upper
                ),
            ));
        }
    }
    let idx: Vec<usize> = vars
        .iter()
        .map(|v| {
            l.desc.param_index(&v.param).ok_or_else(|| {
                Error::option(
                    "--vary",
                    format!(
                        "--vary: model `{}` has no parameter `{}`",
                        l.desc.name, v.param
                    ),
                )
            })
        })
        .collect::<Result<_>>()?;
    let corners: Vec<Vec<bool>> = if vars.len() <= 10 {
        (0..1usize << vars.len())
            .map(|m| (0..vars.len()).map(|k| m >> k & 1 == 1).collect())
            .collect()
    } else {
        (0..2 * vars.len())
            .map(|c| (0..vars.len()).map(|k| c == 2 * k + 1).collect())
            .collect()
    };
    for c in corners {
        let mut p = l.params.clone();
        for ((v, &i), &up) in vars.iter().zip(&idx).zip(&c) {
            p[i] = if up { v.upper } else { v.lower };
        }
        if let Some(msg) = seatdyn_derive::ill_posed(&l.desc, &p) {
            let at: Vec<String> = vars
                .iter()
                .zip(&c)
                .map(|(v, &up)| format!("{}={:e}", v.param, if up { v.upper } else { v.lower }))
                .collect();
            return Err(Error::option(
                "--vary",
                format!(
                    "--vary: the design box reaches a model that cannot be solved, at {}: {msg}",
                    at.join(" ")
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_bounds() {
        assert!(freq_grid("--freq", "0.5:20:0.5").is_ok());
        assert!(freq_grid("--freq", "1:10000:0.1").is_ok());
        for bad in [
            "1:1000001:1",
            "1e308:1.7e308:1e302",
            "1e154:1e154:1",
            "1e-50:1:1",
            "0:1:1",
            "1:2:nan",
            "1:2",
            "2:1:1",
        ] {
            assert!(freq_grid("--freq", bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn settings_bounds() {
        assert!(optimizer(0, 300, 1).is_ok());
        assert!(optimizer(1, 300, 1).is_err());
        assert!(optimizer(usize::MAX, 300, 1).is_err());
        assert!(limit_mm("--limit", "a:static=-5", "-5").is_err());
        assert!(limit_mm("--limit", "a:static=nan", "nan").is_err());
        assert!(limit_mm("--limit", "a:static=inf", "inf").is_err());
        assert_eq!(limit_mm("--limit", "a:static=0", "0"), Ok(0.0));
        assert!(phase_deg("--combine", "nan").is_err());
        assert!(amplitude("--input", "acceleration:1e200").is_err());
        assert!(amplitude("--input", "acceleration:1").is_ok());
        assert!(ride(60.0, 600.0, 1000.0, 8.0).is_ok());
        assert!(ride(60.0, 86400.0, 1000.0, 8.0).is_err());
        assert!(ride(60.0, 600.0, 150.0, 8.0).is_err());
        assert!(ride(0.001, 600.0, 1000.0, 8.0).is_err());
        // Issue 27 item 19: 1e-300 s was accepted and echoed with 300 digits.
        let e = ride(60.0, 1e-300, 1000.0, 8.0).unwrap_err().to_string();
        assert!(e.starts_with("--duration-s 1e-300: use 1 to"), "{e}");
    }
}
