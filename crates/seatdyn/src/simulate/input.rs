//! The floor input of a simulation as one history per model input: a sine of floor
//! acceleration, an ISO 8608 road profile under the wheel, or a measured floor record.

use crate::road::{synthesize, RoadClass, RoadPsd};
use crate::Error;
use seatdyn_core::{ModelDescription, ModelInput};

/// What moves the floor (or the road under the wheel).
#[derive(Clone, Debug, PartialEq)]
pub enum Excitation {
    /// Vertical floor acceleration `a sin 2πft` (m/s²), from rest: the floor displacement
    /// is `−a/ω² s(t) sin ωt`, its envelope `s` rising smoothly from 0 to 1 over the first
    /// [`SINE_RAMP_PERIODS`] periods ([`smoothstep`]), then exactly the sine.
    Sine { f_hz: f64, a_m_s2: f64 },
    /// An ISO 8608 road of this class at this speed (m/s), under the model's ground.
    Road { class: RoadClass, speed_m_s: f64 },
    /// A measured floor acceleration (fore-aft and vertical, m/s²) sampled at `dt`.
    Record { dt: f64, ax: Vec<f64>, az: Vec<f64> },
}

/// Periods over which a sine's envelope rises from 0 to 1. The model starts at rest; the
/// bare sine's floor starts moving at `−a/ω`, a velocity step that shook the occupant far
/// harder than the sine does (SEAT 3834 % at 0.1 Hz on case3-21, 865 677 % at 0.01 Hz, the
/// transient in every figure). The ramp's spectrum lies within about `f/2` of the tone
/// (falling as the cube beyond), so it rings the model's resonances little; two periods
/// keep the record short. The figures cover the whole record, ramp included, on seat and
/// floor alike (the floor's acceleration is the history's own), so SEAT still compares
/// like with like.
pub const SINE_RAMP_PERIODS: f64 = 2.0;

/// `6x⁵ − 15x⁴ + 10x³` on [0, 1], 0 before, 1 after: value, slope and curvature 0 at the
/// start and 1, 0, 0 at the end, so displacement, velocity and acceleration start at 0
/// and join the sine without a step.
pub fn smoothstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * x * (x * (6.0 * x - 15.0) + 10.0)
}

/// The input histories of `exc` over `duration_s` at sample interval `dt` (a record keeps
/// its own interval and is cut to the duration), and that interval. The floor moves the
/// model's grounds rigidly ([`ModelDescription::rigid_input`]); a road needs the default
/// inputs (one ground: the wheel's road).
pub fn histories(
    desc: &ModelDescription,
    exc: &Excitation,
    duration_s: f64,
    dt: f64,
    seed: u64,
) -> Result<(f64, Vec<Vec<f64>>), Error> {
    if !(duration_s > 0.0 && duration_s.is_finite() && dt > 0.0 && dt.is_finite()) {
        return Err(Error::Invalid(format!(
            "duration {duration_s} s and sample interval {dt} s must be positive"
        )));
    }
    let steps = (duration_s / dt).round() as usize;
    let (dt, x, z) = match exc {
        Excitation::Sine { f_hz, a_m_s2 } => {
            if !(f_hz.is_finite() && *f_hz > 0.0 && a_m_s2.is_finite()) {
                return Err(Error::Invalid(format!(
                    "sine: frequency {f_hz} Hz must be positive and amplitude {a_m_s2} m/s^2 finite"
                )));
            }
            let w = 2.0 * std::f64::consts::PI * f_hz;
            let ramp = SINE_RAMP_PERIODS / f_hz;
            let z: Vec<f64> = (0..=steps)
                .map(|k| {
                    let t = k as f64 * dt;
                    -a_m_s2 / (w * w) * smoothstep(t / ramp) * (w * t).sin()
                })
                .collect();
            (dt, vec![0.0; z.len()], z)
        }
        Excitation::Road { class, speed_m_s } => {
            if desc.inputs != ModelInput::defaults() {
                return Err(Error::Invalid(format!(
                    "model `{}` declares named inputs: simulate drives a road through the \
                     default ground only (wheelbase delays are `seatdyn ride`'s)",
                    desc.name
                )));
            }
            let z = synthesize(
                &RoadPsd::class(*class),
                *speed_m_s,
                duration_s + dt,
                dt,
                seed,
            )?;
            (dt, vec![0.0; z.len()], z)
        }
        Excitation::Record { dt, ax, az } => {
            let n = ((duration_s / dt).round() as usize + 1)
                .min(ax.len())
                .min(az.len());
            if n < 2 {
                return Err(Error::Invalid(
                    "the record has fewer than two samples".into(),
                ));
            }
            let x = crate::signal::displacement_from_acceleration(&ax[..n], *dt);
            let z = crate::signal::displacement_from_acceleration(&az[..n], *dt);
            (*dt, x, z)
        }
    };
    let (rx, rz) = (desc.rigid_input(0), desc.rigid_input(1));
    let inputs = rx
        .iter()
        .zip(&rz)
        .map(|(a, b)| x.iter().zip(&z).map(|(xi, zi)| a * xi + b * zi).collect())
        .collect();
    Ok((dt, inputs))
}
