//! `simulate`: a model with nonlinear laws in the time domain, from its static equilibrium
//! under gravity. The `--input` grammar and the bounds live here; the front end reads a
//! record's file (`record:FILE`) and hands its samples over, and renders the result (the
//! JSON of docs/json.md, the text, the history CSV from [`Simulation::outcome`]).

use crate::error::{analysis, Error, Result};
use crate::{LoadRequest, Named, Session, Vehicle};
use seatdyn::iso2631::Axis;
use seatdyn::road::RoadClass;
use seatdyn::simulate::{self, Equations, Evaluation, Excitation, Outcome};
use seatdyn_core::ElementKind;
use serde::Serialize;

/// Output sample interval (s): 1 kHz.
pub const OUTPUT_DT: f64 = 1e-3;
/// The integrator's longest step (s): the trapezoidal rule's relative frequency error is
/// `(ωh)²/12`, 3e-4 at 20 Hz (docs/decisions.md).
pub const MAX_STEP: f64 = 5e-4;
/// The longest simulated time (s).
pub const MAX_DURATION_S: f64 = 3600.0;

/// What moves the floor, as `--input` names it.
#[derive(Clone, Debug, PartialEq)]
pub enum Input {
    /// `sine:F_HZ:A_M_S2`: vertical floor acceleration of amplitude A at F Hz.
    Sine { f_hz: f64, a_m_s2: f64 },
    /// `road:CLASS:KMH`: an ISO 8608 road through the built-in quarter car.
    Road { class: RoadClass, speed_kmh: f64 },
    /// `record:FILE`: a measured floor acceleration (m/s²) sampled at `dt` (s); the front
    /// end reads the file ([`Parsed::RecordFile`]).
    Record { dt: f64, ax: Vec<f64>, az: Vec<f64> },
    /// `class:NAME`: a seat-test input class's platform acceleration (seeded).
    Class(String),
}

/// `--input` parsed: an input, or a record file for the front end to read.
#[derive(Clone, Debug, PartialEq)]
pub enum Parsed {
    Ready(Input),
    RecordFile(String),
}

/// The one excitation grammar's `--excitation` (docs/cli.md; [`crate::excitation::SIMULATE`]
/// lists the kinds) as `simulate`'s input: a sine, a class road, a record file or a seat-test
/// class. A road-profile file has no quarter-car synthesis here and is refused.
pub fn from_excitation(e: &crate::excitation::Excitation) -> Result<Parsed> {
    use crate::excitation::{Excitation as E, RoadProfile};
    match e {
        E::Sine {
            freq_hz,
            amplitude_m_s2,
        } => Ok(Parsed::Ready(Input::Sine {
            f_hz: *freq_hz,
            a_m_s2: *amplitude_m_s2,
        })),
        E::Road {
            profile: RoadProfile::Class(c),
            speed_kmh,
        } => {
            let class = RoadClass::parse(&c.to_string())
                .map_err(|m| Error::option("--excitation", format!("--excitation road: {m}")))?;
            Ok(Parsed::Ready(Input::Road {
                class,
                speed_kmh: *speed_kmh,
            }))
        }
        E::Record { path } => Ok(Parsed::RecordFile(path.clone())),
        E::Class { name } => Ok(Parsed::Ready(Input::Class(name.clone()))),
        other => Err(Error::option(
            "--excitation",
            format!(
                "--excitation {}: simulate takes sine:F_HZ:A_M_S2, road:CLASS:KMH, \
                 record:FILE or class:NAME",
                other.text()
            ),
        )),
    }
}

/// A record's columns as `simulate` takes them: fore-aft and vertical (zero where absent).
pub fn record_input(rec: &crate::iso2631::Record) -> Result<Input> {
    let n = rec.axes.first().map_or(0, |(_, v)| v.len());
    let col = |a: Axis| {
        rec.axes
            .iter()
            .find(|(b, _)| *b == a)
            .map_or_else(|| vec![0.0; n], |(_, v)| v.clone())
    };
    if !(rec.fs_hz > 0.0 && rec.fs_hz.is_finite()) || n < 2 {
        return Err(Error::option(
            "--excitation",
            "--excitation record: the record needs a positive sample rate and two samples",
        ));
    }
    if rec.axes.iter().all(|(_, v)| v.iter().all(|x| *x == 0.0)) {
        return Err(Error::option(
            "--excitation",
            "--excitation record: the floor does not move (every sample equals its axis's mean)",
        ));
    }
    let (min_fs, _) = crate::bounds::RIDE_FS_RANGE;
    if rec.fs_hz <= min_fs {
        return Err(Error::option(
            "--excitation",
            format!(
                "--excitation record: the record is sampled at {} Hz; ISO 2631-1's weightings \
                 need more than {min_fs} Hz (twice their 100 Hz band-limiting corner)",
                rec.fs_hz
            ),
        ));
    }
    // The model is planar (x, z): a lateral column would be dropped without a word, and a
    // record of lateral motion alone would run as a still floor (as `ride` refuses it).
    if rec.axes.iter().any(|(a, _)| *a == Axis::Y) {
        return Err(Error::option(
            "--excitation",
            "--excitation record: the model is planar (x, z): drop the lateral `ay_*` column",
        ));
    }
    if !rec.axes.iter().any(|(a, _)| matches!(a, Axis::X | Axis::Z)) {
        return Err(Error::option(
            "--excitation",
            "--excitation record: the record has no fore-aft (`ax_*`) or vertical (`az_*`) column",
        ));
    }
    Ok(Input::Record {
        dt: 1.0 / rec.fs_hz,
        ax: col(Axis::X),
        az: col(Axis::Z),
    })
}

/// A validated simulation request.
#[derive(Clone, Debug)]
pub struct SimulateRequest {
    pub input: Input,
    /// `--input` as written, for messages.
    pub input_text: String,
    pub duration_s: f64,
    pub seed: u64,
    /// Exact finite-rotation kinematics (`--large-motion`) instead of the linear rows.
    pub large_motion: bool,
    /// Keep the equations integrated ([`Simulation::equations`], `--equations`).
    pub equations: bool,
}

impl SimulateRequest {
    /// Check the bounds: a duration in [1, 3600] s (ISO 2631-1's metrics need at least one
    /// second of record, as `ride` says; 0.5 ms ran as two samples and printed figures).
    pub fn new(input: Input, input_text: &str, duration_s: f64, seed: u64) -> Result<Self> {
        if !(1.0..=MAX_DURATION_S).contains(&duration_s) {
            return Err(Error::option(
                "--duration-s",
                format!(
                    "--duration-s {duration_s}: must be in [1, {MAX_DURATION_S}] s (ISO 2631-1's \
                     metrics need at least one second of record)"
                ),
            ));
        }
        Ok(SimulateRequest {
            input,
            input_text: input_text.to_string(),
            duration_s,
            seed,
            large_motion: false,
            equations: false,
        })
    }

    /// How to load the model: about its drawn reference with its laws kept, on the
    /// built-in quarter car for a road.
    pub fn load<'a>(&self, model: &'a str, params: &'a [String]) -> LoadRequest<'a> {
        LoadRequest {
            model,
            params,
            vehicle: match self.input {
                Input::Road { .. } => Vehicle::QuarterCar,
                _ => Vehicle::None,
            },
            reference: true,
            ..Default::default()
        }
    }
}

/// One logged change of state.
#[derive(Clone, Debug, Serialize)]
pub struct Event {
    pub t_s: f64,
    pub element: String,
    pub kind: &'static str,
}

/// The result: exactly `simulate --json` (docs/json.md), with the histories for the
/// renderers beside it.
#[derive(Clone, Debug, Serialize)]
pub struct Simulation {
    pub duration_s: f64,
    /// `linear` (the element rows about the drawn reference) or `large_motion`.
    pub kinematics: &'static str,
    pub a_w_m_s2: Named<f64>,
    pub vdv_m_s1_75: Named<f64>,
    pub mtvv_m_s2: Named<f64>,
    pub crest_factor: Named<f64>,
    pub seat_value_percent: Named<f64>,
    pub peak_travel_m: Named<f64>,
    pub absorbed_power_w: f64,
    pub events: Vec<Event>,
    pub wall_s: f64,
    #[serde(skip)]
    pub outcome: Outcome,
    #[serde(skip)]
    pub evaluation: Evaluation,
    /// The equations integrated (when asked for; linear kinematics).
    #[serde(skip)]
    pub equations: Option<Equations>,
}

/// Simulate the session's model (loaded by [`SimulateRequest::load`]).
pub fn run(s: &Session, req: &SimulateRequest) -> Result<Simulation> {
    let desc = &s.desc;
    let model_err = |e: seatdyn::Error| Error::Model(format!("model `{}`: {e}", desc.name));
    let exc = excitation(req)?;
    let start = std::time::Instant::now();
    let (dt, inputs) = simulate::histories(desc, &exc, req.duration_s, OUTPUT_DT, req.seed)
        .map_err(|e| {
            Error::option(
                "--excitation",
                format!("--excitation {}: {e}", req.input_text),
            )
        })?;
    let sim = simulate::Request {
        params: &s.params,
        gravity: seatdyn::statics::STANDARD_GRAVITY,
        inputs,
        dt,
        substeps: (dt / MAX_STEP).ceil().max(1.0) as usize,
    };
    let equations = if req.equations {
        Some(simulate::equations(desc, &sim).map_err(model_err)?)
    } else {
        None
    };
    let out = if req.large_motion {
        simulate::simulate_large_motion(desc, &sim).map_err(model_err)?
    } else {
        simulate::simulate(desc, &sim).map_err(model_err)?
    };
    let ev = simulate::evaluate(desc, &s.params, &out).map_err(analysis)?;
    let wall_s = start.elapsed().as_secs_f64();
    Ok(result(s, req, out, ev, equations, wall_s))
}

fn result(
    s: &Session,
    req: &SimulateRequest,
    out: Outcome,
    ev: Evaluation,
    equations: Option<Equations>,
    wall_s: f64,
) -> Simulation {
    let desc = &s.desc;
    let per = |f: fn(&simulate::Metrics) -> f64| -> Named<f64> {
        ev.channels.iter().map(|(n, m)| (n.clone(), f(m))).collect()
    };
    let n = out.q.first().map_or(0, |q| q.len());
    Simulation {
        duration_s: n.saturating_sub(1) as f64 * out.dt,
        kinematics: if req.large_motion {
            "large_motion"
        } else {
            "linear"
        },
        a_w_m_s2: per(|m| m.a_w),
        vdv_m_s1_75: per(|m| m.vdv),
        mtvv_m_s2: per(|m| m.mtvv),
        crest_factor: per(|m| m.crest_factor),
        seat_value_percent: ev.seat_value_percent.iter().cloned().collect(),
        peak_travel_m: desc
            .elements
            .iter()
            .zip(&ev.peak_travel)
            .filter(|(e, _)| e.kind == ElementKind::Translational)
            .map(|(e, t)| (e.name.clone(), *t))
            .collect(),
        absorbed_power_w: ev.absorbed_power_w,
        events: out
            .events
            .iter()
            .map(|e| Event {
                t_s: e.t_s,
                element: desc.elements[e.element].name.clone(),
                kind: e.kind.name(),
            })
            .collect(),
        wall_s,
        outcome: out,
        evaluation: ev,
        equations,
    }
}

/// The runtime's excitation of `req.input` (a class's record synthesised here).
fn excitation(req: &SimulateRequest) -> Result<Excitation> {
    Ok(match &req.input {
        Input::Sine { f_hz, a_m_s2 } => Excitation::Sine {
            f_hz: *f_hz,
            a_m_s2: *a_m_s2,
        },
        Input::Road { class, speed_kmh } => Excitation::Road {
            class: *class,
            speed_m_s: speed_kmh / 3.6,
        },
        Input::Record { dt, ax, az } => Excitation::Record {
            dt: *dt,
            ax: ax.clone(),
            az: az.clone(),
        },
        Input::Class(name) => class_record(name, req.duration_s, req.seed)?,
    })
}

/// `class:NAME`: the class's platform acceleration as `seat-test` synthesises it (seed
/// `--seed`), at least `duration_s` long, as a vertical floor record.
fn class_record(name: &str, duration_s: f64, seed: u64) -> Result<Excitation> {
    use seatdyn::seat_test::{classes, synthesis};
    let bad = |m: String| Error::option("--excitation", m);
    let table = classes::builtin().map_err(analysis)?;
    let class = classes::find(&table, name).map_err(|e| {
        bad(format!(
            "--excitation class:{name}: {}",
            e.message().trim_start_matches("--class ")
        ))
    })?;
    let s = synthesis::synthesize(class, duration_s.max(8.0), seed)
        .map_err(|e| bad(format!("--excitation class:{name}: {e}")))?;
    Ok(Excitation::Record {
        dt: s.dt,
        ax: vec![0.0; s.accel.len()],
        az: s.accel,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grammar_s_excitations_become_simulate_s_inputs_and_bounds_name_the_option() {
        use crate::excitation::Excitation as E;
        let parse = |t: &str| E::parse_as("--excitation", t).and_then(|e| from_excitation(&e));
        let e = parse("sine:0:1").unwrap_err();
        assert_eq!(e.option_name(), Some("--excitation"));
        assert!(e.to_string().contains("must be finite and positive"), "{e}");
        // 81 Hz would alias in the 1 kHz input history.
        assert!(parse("sine:81:1")
            .unwrap_err()
            .to_string()
            .contains("at most 80 Hz"));
        assert!(parse("road:C:600").unwrap_err().to_string().contains("500"));
        assert_eq!(
            parse("sine:2:1.5").unwrap(),
            Parsed::Ready(Input::Sine {
                f_hz: 2.0,
                a_m_s2: 1.5
            })
        );
        assert_eq!(
            parse("record:a:b.csv").unwrap(),
            Parsed::RecordFile("a:b.csv".into())
        );
        let e = parse("white:1").unwrap_err().to_string();
        assert!(e.contains("simulate takes"), "{e}");
        let e = SimulateRequest::new(Input::Class("EM6".into()), "class:EM6", 0.0, 1).unwrap_err();
        assert_eq!(e.option_name(), Some("--duration-s"));
        assert!(SimulateRequest::new(Input::Class("EM6".into()), "", f64::NAN, 1).is_err());
        // Less than a second of record has no ISO 2631-1 figures (0.5 ms ran as two samples).
        let e = SimulateRequest::new(Input::Class("EM6".into()), "", 0.0005, 1).unwrap_err();
        assert!(e.to_string().contains("at least one second"), "{e}");
        assert!(SimulateRequest::new(Input::Class("EM6".into()), "", 1.0, 1).is_ok());
    }
}
