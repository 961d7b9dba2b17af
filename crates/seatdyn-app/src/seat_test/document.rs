//! `seat-test`'s result as the front ends print it (docs/json.md, issue 23's contract): a
//! `Serialize` document built once from the procedure's [`SeatTest`], every computed
//! number checked finite, so the CLI's JSON, Python and a report read the same keys.

use crate::error::{Error, Result};
use seatdyn::seat_test::SeatTest;
use serde::Serialize;

#[derive(Serialize)]
pub struct Document {
    pub class: String,
    pub input: Input,
    pub persons: Vec<Person>,
    pub damping_test: DampingTest,
}

#[derive(Serialize)]
pub struct Input {
    pub rms_m_s2: f64,
    pub psd_within_tolerance: bool,
    pub rms_target_m_s2: f64,
    pub a_w_target_m_s2: f64,
    pub worst_band_deviation: f64,
    pub displacement_peak_m: f64,
    pub duration_s: f64,
}

#[derive(Serialize)]
pub struct Person {
    pub mass_kg: f64,
    pub seat_value: f64,
    pub seat_value_runs: Vec<f64>,
    pub rejected_runs: Vec<f64>,
    pub a_w_seat_m_s2: f64,
    pub a_w_seat_measured_m_s2: f64,
    pub vdv_seat_m_s1_75: f64,
    pub spinal_dose: SpinalDose,
    /// `null` without `--limits`.
    pub pass: Option<bool>,
    pub margin: Option<f64>,
}

#[derive(Serialize)]
pub struct SpinalDose {
    pub d_z_m_s2: f64,
    pub r_factor: f64,
    pub d_zd_m_s2: f64,
    pub r_factor_female: f64,
    pub probability_male: f64,
    pub probability_female: f64,
}

/// The damping test's resonance, or why there is none (the keys of each as documented).
#[derive(Serialize)]
#[serde(untagged)]
pub enum DampingTest {
    Measured {
        resonance_hz: f64,
        transmissibility: f64,
        amplitude_m: f64,
        pass: Option<bool>,
        margin: Option<f64>,
    },
    Absent {
        resonance_hz: Option<f64>,
        transmissibility: Option<f64>,
        pass: Option<bool>,
        reason: &'static str,
    },
}

/// `x`, or the refusal naming the result that is not a finite number.
fn finite(x: f64, what: &str) -> Result<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::Analysis(format!(
            "the result `{what}` is not a finite number; nothing was printed"
        )))
    }
}

fn person(p: &seatdyn::seat_test::PersonResult) -> Result<Person> {
    let s = &p.spinal;
    Ok(Person {
        mass_kg: finite(p.mass_kg, "mass_kg")?,
        seat_value: finite(p.seat_value, "seat_value")?,
        seat_value_runs: p
            .seat_value_runs
            .iter()
            .map(|v| finite(*v, "seat_value_runs"))
            .collect::<Result<_>>()?,
        rejected_runs: p.rejected_runs.clone(),
        a_w_seat_m_s2: finite(p.a_w_seat_m_s2, "a_w_seat_m_s2")?,
        a_w_seat_measured_m_s2: finite(p.a_w_seat_measured_m_s2, "a_w_seat_measured_m_s2")?,
        vdv_seat_m_s1_75: finite(p.vdv_seat_m_s1_75, "vdv_seat_m_s1_75")?,
        spinal_dose: SpinalDose {
            d_z_m_s2: finite(s.d_z_m_s2, "d_z_m_s2")?,
            r_factor: finite(s.r_factor, "r_factor")?,
            d_zd_m_s2: finite(s.d_zd_m_s2, "d_zd_m_s2")?,
            r_factor_female: finite(s.r_factor_female, "r_factor_female")?,
            probability_male: finite(s.probability_male, "probability_male")?,
            probability_female: finite(s.probability_female, "probability_female")?,
        },
        pass: p.verdict.map(|v| v.pass),
        margin: p.verdict.map(|v| v.margin),
    })
}

/// The document of a finished test; `hard`: the seat pan is the floor (no damping test).
pub fn document(t: &SeatTest, hard: bool) -> Result<Document> {
    let damping_test = match &t.damping {
        Some(d) => DampingTest::Measured {
            resonance_hz: finite(d.resonance_hz, "resonance_hz")?,
            transmissibility: finite(d.transmissibility, "transmissibility")?,
            amplitude_m: d.amplitude_m,
            pass: t.damping_verdict.map(|v| v.pass),
            margin: t.damping_verdict.map(|v| v.margin),
        },
        None => DampingTest::Absent {
            resonance_hz: None,
            transmissibility: None,
            pass: None,
            reason: if hard {
                "a hard seat: the inert mass rests on the floor, there is no suspension to test"
            } else {
                "the loaded seat shows no resonance between 0.3 and 30 Hz"
            },
        },
    };
    let i = &t.input;
    Ok(Document {
        class: t.class.name.clone(),
        input: Input {
            rms_m_s2: finite(i.rms_m_s2, "rms_m_s2")?,
            psd_within_tolerance: i.psd_within_tolerance,
            rms_target_m_s2: i.rms_target_m_s2,
            a_w_target_m_s2: finite(t.a_w_platform_target_m_s2, "a_w_target_m_s2")?,
            worst_band_deviation: i.worst_band_deviation,
            displacement_peak_m: i.displacement_peak_m,
            duration_s: t.first_record.accel.len() as f64 * t.first_record.dt,
        },
        persons: t.persons.iter().map(person).collect::<Result<_>>()?,
        damping_test,
    })
}
