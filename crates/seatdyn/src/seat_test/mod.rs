//! The virtual seat-test lab (issue 23): the ISO 10326-1 procedure of EN ISO 7096, EN 13490
//! and ISO 5007 run on a model.
//!
//! For each test person (the occupant scaled to the person's mass, [`person`]) the seat is
//! run on the shaker ([`run`]) with a fresh synthesised record of the input class
//! ([`synthesis`], checked against the class first) until `runs` consecutive runs agree:
//! each SEAT within ±5 % of their mean ([`repeat_runs`]), else the person is refused. The
//! SEAT value is their mean; the corrected seat value is `a*_wS = SEAT · a*_wP` with `a*_wP`
//! the class's intended W_k-weighted r.m.s. ISO 2631-5 spinal dose of the seat channel
//! ([`spinal`]), the damping test with an inert mass ([`damping`]) and user limits
//! ([`limits`]) complete the test sheet.
//!
//! `classes`, `synthesis`, `spinal` and `limits` use no model type (signal-only).

pub mod classes;
pub mod damping;
pub mod limits;
pub mod person;
pub mod run;
pub mod spinal;
pub mod synthesis;

use crate::Error;
use classes::InputClass;
use damping::DampingTest;
use limits::{Limits, Verdict};
use seatdyn_core::ModelDescription;
use spinal::{Exposure, SpinalDose};
use synthesis::{BandPsd, InputCheck, Synthesis};

/// Each run's SEAT within this fraction of the runs' mean (ISO 10326-1).
pub const RUN_TOLERANCE: f64 = 0.05;
/// The measured window of a run (s): 2^16 samples at 1024 Hz.
pub const DEFAULT_DURATION_S: f64 = 64.0;
/// The lead-in before each window (s), cut from the record's own end.
pub const LEAD_IN_S: f64 = 16.0;

/// What to test.
#[derive(Clone, Debug)]
pub struct Request<'a> {
    pub class: &'a InputClass,
    /// Test persons' masses (kg).
    pub persons_kg: &'a [f64],
    /// Runs per person that must agree (ISO 10326-1: 3).
    pub runs: usize,
    pub seed: u64,
    /// Measured window per run (s), rounded up to a power-of-two number of samples.
    pub duration_s: f64,
    pub limits: Limits,
    pub exposure: Exposure,
    /// Damping test platform displacement amplitude (m).
    pub damping_amplitude_m: f64,
}

/// One test person's result.
#[derive(Clone, Debug)]
pub struct PersonResult {
    pub mass_kg: f64,
    /// Mean SEAT of the accepted runs (ratio) and each accepted run's.
    pub seat_value: f64,
    pub seat_value_runs: Vec<f64>,
    /// Runs discarded by the three-run rule before the accepted ones.
    pub rejected_runs: Vec<f64>,
    /// Corrected seat value `a*_wS = SEAT · a*_wP` (m/s²), and the mean measured one.
    pub a_w_seat_m_s2: f64,
    pub a_w_seat_measured_m_s2: f64,
    /// Mean VDV of the seat channel over a run (m/s^1.75).
    pub vdv_seat_m_s1_75: f64,
    /// The spinal dose of the accepted run with the largest dose.
    pub spinal: SpinalDose,
    pub verdict: Option<Verdict>,
    /// One-third-octave PSD of the first accepted run's seat acceleration.
    pub seat_psd: Vec<BandPsd>,
}

/// The whole test.
#[derive(Clone, Debug)]
pub struct SeatTest {
    pub class: InputClass,
    /// The first run's input check and record.
    pub input: InputCheck,
    pub first_record: Synthesis,
    /// `a*_wP`: the class's intended W_k-weighted platform r.m.s. (m/s²).
    pub a_w_platform_target_m_s2: f64,
    pub persons: Vec<PersonResult>,
    pub damping: Option<DampingTest>,
    pub damping_verdict: Option<Verdict>,
}

/// Run until `runs` consecutive results agree within [`RUN_TOLERANCE`] of their mean, at
/// most `2 runs` in all; the accepted results and the rejected ones before them, or the
/// refusal naming every value.
pub fn repeat_runs<T>(
    runs: usize,
    value: impl Fn(&T) -> f64,
    mut one: impl FnMut(usize) -> Result<T, Error>,
) -> Result<(Vec<T>, Vec<T>), Error> {
    if runs == 0 || runs > 10 {
        return Err(Error::Invalid(format!("--runs {runs}: must be 1-10")));
    }
    let mut all: Vec<T> = Vec::new();
    for i in 0..2 * runs {
        all.push(one(i)?);
        if all.len() < runs {
            continue;
        }
        let last: Vec<f64> = all[all.len() - runs..].iter().map(&value).collect();
        let mean = last.iter().sum::<f64>() / runs as f64;
        if last.iter().all(|v| (v / mean - 1.0).abs() <= RUN_TOLERANCE) {
            let accepted = all.split_off(all.len() - runs);
            return Ok((accepted, all));
        }
    }
    let vals: Vec<String> = all.iter().map(|t| format!("{:.4}", value(t))).collect();
    Err(Error::Invalid(format!(
        "no {runs} consecutive runs within ±{:.0} % of their mean after {} runs (SEAT {}): \
         the test is refused (ISO 10326-1)",
        RUN_TOLERANCE * 100.0,
        all.len(),
        vals.join(", ")
    )))
}

/// The synthesised record of run `i` (seed + i), checked.
fn record(req: &Request, i: usize) -> Result<Synthesis, Error> {
    let s = synthesis::synthesize(req.class, req.duration_s, req.seed.wrapping_add(i as u64))?;
    if !s.check.psd_within_tolerance {
        return Err(Error::Invalid(format!(
            "class {}: the synthesised record (seed {}) misses the class: r.m.s. {:.3} m/s^2 \
             against {:.3} (±{:.0} %), worst band {:.1} % of the peak PSD (±{:.0} %)",
            req.class.name,
            req.seed.wrapping_add(i as u64),
            s.check.rms_m_s2,
            s.check.rms_target_m_s2,
            synthesis::RMS_TOLERANCE * 100.0,
            s.check.worst_band_deviation * 100.0,
            synthesis::PSD_TOLERANCE * 100.0
        )));
    }
    Ok(s)
}

/// One person through the three-run rule.
fn person(
    desc: &ModelDescription,
    params: &[f64],
    req: &Request,
    records: &mut Vec<Synthesis>,
    mass_kg: f64,
) -> Result<PersonResult, Error> {
    let p = person::scaled_to(desc, params, mass_kg)?;
    let lead = (LEAD_IN_S * synthesis::FS_HZ) as usize;
    let (accepted, rejected) = repeat_runs(
        req.runs,
        |r: &run::RunResult| r.seat_value,
        |i| {
            while records.len() <= i {
                records.push(record(req, records.len())?);
            }
            let s = &records[i];
            let platform = run::Platform {
                dt: s.dt,
                accel: &s.accel,
                displacement: &s.displacement,
                lead_in: lead.min(s.accel.len()),
            };
            run::run(desc, &p, &platform)
        },
    )
    .map_err(|e| Error::Invalid(format!("test person {mass_kg} kg: {}", e.message())))?;
    let n = accepted.len() as f64;
    let mean = |f: &dyn Fn(&run::RunResult) -> f64| accepted.iter().map(f).sum::<f64>() / n;
    let seat_value = mean(&|r| r.seat_value);
    let fs = synthesis::FS_HZ;
    let mut spinal: Option<SpinalDose> = None;
    for r in &accepted {
        let d = spinal::spinal_dose(&r.seat_accel, fs, &req.exposure)?;
        if spinal.is_none_or(|s| d.d_z_m_s2 > s.d_z_m_s2) {
            spinal = Some(d);
        }
    }
    let (df, lines) = synthesis::periodogram(&accepted[0].seat_accel, 1.0 / fs)?;
    let seat_psd = synthesis::third_octaves(req.class.band_hz)
        .into_iter()
        .map(|(c, lo, hi)| {
            let (measured, target) = synthesis::band_mean(&lines, df, lo, hi, |f| req.class.psd(f));
            BandPsd {
                centre_hz: c,
                low_hz: lo,
                high_hz: hi,
                target,
                measured,
            }
        })
        .collect();
    Ok(PersonResult {
        mass_kg,
        seat_value,
        seat_value_runs: accepted.iter().map(|r| r.seat_value).collect(),
        rejected_runs: rejected.iter().map(|r| r.seat_value).collect(),
        a_w_seat_m_s2: seat_value * req.class.weighted_rms(),
        a_w_seat_measured_m_s2: mean(&|r| r.a_w_seat_m_s2),
        vdv_seat_m_s1_75: mean(&|r| r.vdv_seat_m_s1_75),
        spinal: spinal.ok_or_else(|| Error::Numerical("no accepted run".into()))?,
        verdict: Limits::judge(req.limits.seat_value, seat_value),
        seat_psd,
    })
}

/// The seat test of `desc` (parameters `params`) and, when given, the damping test of the
/// same seat loaded with the inert mass (`damping_model`).
pub fn seat_test(
    desc: &ModelDescription,
    params: &[f64],
    damping_model: Option<(&ModelDescription, &[f64])>,
    req: &Request,
) -> Result<SeatTest, Error> {
    run::check_model(desc)?;
    person::occupant_mass(desc, params)?;
    if req.persons_kg.is_empty() || req.persons_kg.len() > 10 {
        return Err(Error::Invalid(format!(
            "--persons: give 1-10 test persons' masses, got {}",
            req.persons_kg.len()
        )));
    }
    for &m in req.persons_kg {
        person::scaled_to(desc, params, m)?;
    }
    let mut records = vec![record(req, 0)?];
    let mut persons = Vec::new();
    for &m in req.persons_kg {
        persons.push(person(desc, params, req, &mut records, m)?);
    }
    let damping = match damping_model {
        Some((d, p)) => damping::damping_test(d, p, req.damping_amplitude_m)?,
        None => None,
    };
    let damping_verdict = damping
        .as_ref()
        .and_then(|d| Limits::judge(req.limits.damping_transmissibility, d.transmissibility));
    let first = records.swap_remove(0);
    Ok(SeatTest {
        class: req.class.clone(),
        input: first.check.clone(),
        first_record: first,
        a_w_platform_target_m_s2: req.class.weighted_rms(),
        persons,
        damping,
        damping_verdict,
    })
}
