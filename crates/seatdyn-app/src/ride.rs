//! `ride`: the driver on a real road — ISO 8608 road, vehicle speed, a vehicle under the
//! seat — or on a measured floor record, evaluated per ISO 2631-1 (comfort, health guidance
//! caution zone, VDV, MTVV) and the EU whole-body vibration directive, with the SEAT value
//! and the absorbed power as fatigue indicator.

pub mod drive;
mod floor;
mod metrics;

use crate::error::{analysis, Error, Result};
use crate::{Named, Session};
use seatdyn::iso2631::{self, Rule};
use seatdyn::ride::{
    random_grid, spectrum, wheel_delays, Channel, History, RandomInput, RideSpectrum, Simulator,
};
use serde::Serialize;

pub use floor::{psd_table, PsdColumns};

/// A file the front end read for the request: its name as the user wrote it and its text.
#[derive(Clone, Debug)]
pub struct Text {
    pub name: String,
    pub text: String,
}

/// What `ride` is asked. The defaults are `seatdyn ride`'s.
#[derive(Clone, Debug)]
pub struct Request {
    /// ISO 8608 class A–H.
    pub road: String,
    /// A user road PSD `n_cycles_per_m,G_d_m3` instead of the class.
    pub road_psd: Option<Text>,
    pub speed_kmh: f64,
    pub duration_s: f64,
    pub seed: u64,
    pub fs_hz: f64,
    /// A fore-aft input PSD `f_hz,psd_m2_per_hz`.
    pub fore_aft_psd: Option<Text>,
    /// A measured floor acceleration record (replaces the road).
    pub floor_accel: Option<Text>,
    pub exposure_h: f64,
    /// Keep the simulated histories in the result (`--history`).
    pub history: bool,
}

impl Default for Request {
    fn default() -> Self {
        Request {
            road: "C".into(),
            road_psd: None,
            speed_kmh: 60.0,
            duration_s: 600.0,
            seed: 1,
            fs_hz: 1000.0,
            fore_aft_psd: None,
            floor_accel: None,
            exposure_h: 8.0,
            history: false,
        }
    }
}

impl Request {
    /// The numbers, checked against the bounds in `seatdyn ride --help` before any model
    /// is loaded.
    pub fn check(&self) -> Result<()> {
        crate::bounds::ride(self.speed_kmh, self.duration_s, self.fs_hz, self.exposure_h)?;
        self.record_options()
    }

    /// A record is the floor's own motion at its own rate and length: the options that
    /// shape a synthesised road would be ignored without a word (hostile-input round,
    /// session 8), so they are refused. An option at its default value cannot be told from
    /// one not given, and changes nothing.
    fn record_options(&self) -> Result<()> {
        if self.floor_accel.is_none() {
            return Ok(());
        }
        let d = Self::default();
        let given = [
            ("--fore-aft-psd", self.fore_aft_psd.is_some()),
            ("--duration-s", self.duration_s != d.duration_s),
            ("--fs", self.fs_hz != d.fs_hz),
            ("--seed", self.seed != d.seed),
        ];
        match given.iter().find(|(_, g)| *g) {
            Some((option, _)) => Err(Error::option(
                option,
                format!(
                    "{option}: the excitation is a record, which is the floor's own motion at \
                     its own sample rate and length; {option} shapes a synthesised road (drop \
                     it, or cut the record)"
                ),
            )),
            None => Ok(()),
        }
    }

    /// Whether the ride is on a vehicle (not on a measured floor record).
    pub fn on_road(&self) -> bool {
        self.floor_accel.is_none()
    }
}

/// A number, or why there is none (`"floor does not move"`, `"no health-relevant vibration"`).
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum Value {
    Number(f64),
    Why(&'static str),
}

#[derive(Clone, Debug, Serialize)]
pub struct Span {
    pub lower: Value,
    pub upper: Value,
}

#[derive(Clone, Copy, Debug, Serialize)]
pub struct Axes<T> {
    pub x: T,
    pub z: T,
}

#[derive(Clone, Debug, Serialize)]
pub struct Eu200244 {
    pub a8_m_s2: f64,
    pub a8_level: &'static str,
    pub hours_to_action: f64,
    pub hours_to_limit: f64,
    pub vdv_day_m_s1_75: f64,
    pub vdv_level: &'static str,
}

#[derive(Clone, Debug, Serialize)]
pub struct DofRms {
    pub displacement: f64,
    pub acceleration: f64,
}

/// What the ride was given: a road at a speed, or a measured floor record.
#[derive(Clone, Debug, Serialize)]
#[serde(untagged)]
pub enum Input {
    Measured {
        kind: &'static str,
        file: String,
        samples: usize,
        fs_hz: f64,
    },
    Road {
        kind: &'static str,
        road: String,
        speed_kmh: f64,
        simulated_s: f64,
        fs_hz: f64,
        seed: u64,
    },
}

/// The simulated histories: floor displacements and each channel's acceleration.
#[derive(Clone, Debug)]
pub struct Histories {
    pub dt: f64,
    pub x0: Vec<f64>,
    pub z0: Vec<f64>,
    /// Channel names (`seat.z`, …) and their unweighted accelerations (m/s²).
    pub channels: Vec<(String, Vec<f64>)>,
}

/// The ride, as `seatdyn ride --json` prints it (docs/json.md).
#[derive(Clone, Debug, Serialize)]
pub struct Ride {
    pub model: String,
    pub input: Input,
    pub duration_s: f64,
    pub a_w_m_s2: Named<f64>,
    pub a_w_time_domain_m_s2: Named<f64>,
    pub vtv_m_s2: f64,
    pub health_a_w_m_s2: f64,
    pub vdv_m_s1_75: Named<f64>,
    pub mtvv_m_s2: f64,
    pub mtvv_per_channel_m_s2: Named<f64>,
    pub crest_factor: f64,
    pub crest_factor_per_channel: Named<f64>,
    pub channels_without_motion: Vec<String>,
    pub additional_methods_needed: bool,
    pub comfort: &'static str,
    pub comfort_matching: Vec<&'static str>,
    pub hgcz_hours: Span,
    pub hgcz_hours_eq_b2: Span,
    pub exposure_h: f64,
    pub eu_2002_44: Eu200244,
    pub dof_rms: Named<DofRms>,
    pub absorbed_power_w: f64,
    pub absorbed_power_time_domain_w: f64,
    pub absorbed_energy_over_exposure_j: f64,
    pub seat_value_percent: Axes<Value>,
    pub absorbed_power_definition: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub road: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed_kmh: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub wheel_delays_s: Option<Named<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub floor_mean_removed_m_s2: Option<Axes<f64>>,
    /// The exact random response to the road (none for a measured record).
    #[serde(skip)]
    pub spectrum: Option<RideSpectrum>,
    /// With `Request::history`.
    #[serde(skip)]
    pub history: Option<Histories>,
}

/// Evaluate the ride on the session's model (on its vehicle already, unless the ride is
/// on a measured floor): the floor motion, a time-domain simulation, per-channel metrics
/// and the ISO 2631-1 / EU 2002/44/EC assessment.
pub fn run(s: &Session, r: &Request) -> Result<Ride> {
    r.check()?;
    let v = r.speed_kmh / 3.6;
    let f = floor::floor_input(s, r, v)?;
    let (sim, hist) = simulate(s, f.dt, &f.x0, &f.z0, f.wheels.as_deref())?;
    let fs = 1.0 / f.dt;
    let m = metrics::channel_metrics(&sim, &hist, f.spec.as_ref(), fs)?;
    let (vtv, health_a_w) = combined(m.aw_vals.iter().map(|(c, a)| (c, *a)));
    let power = f
        .spec
        .as_ref()
        .map_or(hist.absorbed_power_w, |s| s.absorbed_power_w);
    let dof_rms = match &f.spec {
        Some(sp) => s
            .desc
            .dofs
            .iter()
            .zip(&sp.dof_rms)
            .map(|(d, &(x, a))| {
                (
                    d.name.clone(),
                    DofRms {
                        displacement: x,
                        acceleration: a,
                    },
                )
            })
            .collect(),
        None => Named::default(),
    };
    let (sz, sz_aw) = m
        .seat_z
        .ok_or_else(|| Error::Model("no seat.z channel".into()))?;
    let seat = metrics::seat_values_percent(
        &sim,
        f.spec.as_ref(),
        f.measured_floor.as_ref(),
        &m.aw_vals,
        fs,
    )?;
    let seat_value = |v: Option<f64>| v.map_or(Value::Why("floor does not move"), Value::Number);
    let comfort = iso2631::comfort_reaction(vtv).map_err(analysis)?;
    let extra = iso2631::additional_methods(sz.crest_factor, sz_aw, sz.mtvv, sz.vdv, sz.duration_s)
        .map_err(analysis)?;
    let exposure_s = r.exposure_h * 3600.0;
    let history = r.history.then(|| histories(&f, &sim, &hist));
    Ok(Ride {
        model: s.desc.name.clone(),
        input: input_record(r, f.x0.len(), fs),
        duration_s: sz.duration_s,
        a_w_m_s2: m.a_w,
        a_w_time_domain_m_s2: m.a_w_time,
        vtv_m_s2: vtv,
        health_a_w_m_s2: health_a_w,
        vdv_m_s1_75: m.vdv,
        mtvv_m_s2: sz.mtvv,
        mtvv_per_channel_m_s2: m.mtvv,
        crest_factor: sz.crest_factor,
        crest_factor_per_channel: m.crest,
        channels_without_motion: m.still,
        additional_methods_needed: extra.any(),
        comfort: comfort.primary.label(),
        comfort_matching: comfort.matching.iter().map(|c| c.label()).collect(),
        hgcz_hours: reach(health_a_w, Rule::B1)?,
        hgcz_hours_eq_b2: reach(health_a_w, Rule::B2)?,
        exposure_h: r.exposure_h,
        eu_2002_44: directive(&m.vdv_vals, health_a_w, sz.duration_s, r.exposure_h),
        dof_rms,
        absorbed_power_w: power,
        absorbed_power_time_domain_w: hist.absorbed_power_w,
        absorbed_energy_over_exposure_j: power * exposure_s,
        seat_value_percent: Axes {
            x: seat_value(seat[0]),
            z: seat_value(seat[1]),
        },
        absorbed_power_definition: if f.spec.is_some() {
            "mean power of the occupant's translational dampers (W, unweighted), from the road PSD"
        } else {
            "mean power of the occupant's translational dampers (W, unweighted), over the simulated record"
        },
        road: r.on_road().then(|| road_name(r)),
        speed_kmh: r.on_road().then_some(r.speed_kmh),
        wheel_delays_s: f.wheels.is_some().then(|| delays(s, v)).transpose()?,
        floor_mean_removed_m_s2: f.floor_means.map(|[x, z]| Axes { x, z }),
        spectrum: f.spec,
        history,
    })
}

/// The vibration total value (ISO 2631-1 eq. 10, comfort factors) and the health value
/// (the largest `k a_w` of the health channels) from each channel's weighted r.m.s.
pub fn combined<'a>(aw: impl Iterator<Item = (&'a Channel, f64)> + Clone) -> (f64, f64) {
    let vtv = aw
        .clone()
        .map(|(c, a)| (c.k_comfort * a).powi(2))
        .sum::<f64>()
        .sqrt();
    let health = aw
        .filter_map(|(c, a)| c.k_health.map(|k| k * a))
        .fold(0.0, f64::max);
    (vtv, health)
}

/// The simulated histories kept for `--history`.
fn histories(f: &floor::FloorInput, sim: &Simulator, hist: &History) -> Histories {
    Histories {
        dt: f.dt,
        x0: f.x0.clone(),
        z0: f.z0.clone(),
        channels: sim
            .channels()
            .iter()
            .zip(&hist.accel)
            .map(|(c, a)| (c.name.clone(), a.clone()))
            .collect(),
    }
}

/// The frequency-domain part of the ride alone (exact from the road PSD, no simulation):
/// what a batch of designs needs (Python's `ride_batch`). Floor axes only.
pub fn spectrum_only(s: &Session, r: &Request) -> Result<RideSpectrum> {
    r.check()?;
    let road = floor::road(r)?;
    let v = r.speed_kmh / 3.6;
    let zero = |_: f64| 0.0;
    let z_fn = |f: f64| road.temporal(f, v);
    let input = RandomInput {
        x0: &zero,
        z0: &z_fn,
    };
    spectrum(&s.desc, &s.params, &input, &random_grid(400)).map_err(analysis)
}

fn road_name(r: &Request) -> String {
    r.road_psd
        .as_ref()
        .map_or_else(|| r.road.clone(), |f| f.name.clone())
}

/// Directive 2002/44/EC: the daily exposure A(8) and the daily VDV (the highest of 1.4
/// VDV_x, 1.4 VDV_y, VDV_z at the seat pan), against the action and limit values.
fn directive(
    vdv: &[(Channel, f64)],
    health_a_w: f64,
    measured_s: f64,
    exposure_h: f64,
) -> Eu200244 {
    let vdv_health = vdv
        .iter()
        .filter_map(|(c, v)| c.k_health.map(|k| k * v))
        .fold(0.0, f64::max);
    let vdv_day = iso2631::daily_vdv(vdv_health, measured_s, exposure_h * 3600.0);
    let a8 = iso2631::daily_exposure_a8(health_a_w, exposure_h);
    Eu200244 {
        a8_m_s2: a8,
        a8_level: level(iso2631::assess_a8(a8)),
        hours_to_action: iso2631::hours_to_a8(health_a_w, iso2631::EU_A8_ACTION),
        hours_to_limit: iso2631::hours_to_a8(health_a_w, iso2631::EU_A8_LIMIT),
        vdv_day_m_s1_75: vdv_day,
        vdv_level: level(iso2631::assess_vdv(vdv_day)),
    }
}

/// Hours to the health guidance caution zone's lower and upper bound.
fn reach(health_a_w: f64, rule: Rule) -> Result<Span> {
    if health_a_w <= 0.0 {
        let none = Value::Why("no health-relevant vibration");
        return Ok(Span {
            lower: none.clone(),
            upper: none,
        });
    }
    let (lo, hi) = iso2631::hours_to_caution_zone(health_a_w, rule).map_err(analysis)?;
    let one = |x: iso2631::Reach| match x.hours() {
        Some(h) => Value::Number(h),
        None => Value::Why(x.reason().unwrap_or("")),
    };
    Ok(Span {
        lower: one(lo),
        upper: one(hi),
    })
}

/// The time-domain simulation: of the floor axes, or of every named input (each wheel on
/// the road, the later ones delayed by the wheelbase).
fn simulate(
    s: &Session,
    dt: f64,
    x0: &[f64],
    z0: &[f64],
    wheels: Option<&[Vec<f64>]>,
) -> Result<(Simulator, History)> {
    Ok(match wheels {
        Some(u) => {
            let sim = Simulator::with_inputs(&s.desc, &s.params, dt).map_err(analysis)?;
            let refs: Vec<&[f64]> = u.iter().map(|h| h.as_slice()).collect();
            let hist = sim.run_inputs(&refs).map_err(analysis)?;
            (sim, hist)
        }
        None => {
            let sim = Simulator::new(&s.desc, &s.params, dt).map_err(analysis)?;
            let hist = sim.run(x0, z0).map_err(analysis)?;
            (sim, hist)
        }
    })
}

/// Each wheel input's road delay behind the most forward wheel (s), by input name.
fn delays(s: &Session, v: f64) -> Result<Named<f64>> {
    Ok(s.desc
        .inputs
        .iter()
        .zip(wheel_delays(&s.desc, v).map_err(analysis)?)
        .filter_map(|(u, t)| t.map(|t| (u.name.clone(), t)))
        .collect())
}

fn input_record(r: &Request, samples: usize, fs_hz: f64) -> Input {
    match &r.floor_accel {
        Some(f) => Input::Measured {
            kind: "measured floor acceleration",
            file: f.name.clone(),
            samples,
            fs_hz,
        },
        None => Input::Road {
            kind: "road",
            road: road_name(r),
            speed_kmh: r.speed_kmh,
            simulated_s: r.duration_s,
            fs_hz,
            seed: r.seed,
        },
    }
}

fn level(l: Option<iso2631::DirectiveLevel>) -> &'static str {
    match l {
        Some(iso2631::DirectiveLevel::BelowAction) => "below the action value",
        Some(iso2631::DirectiveLevel::AboveAction) => "above the action value",
        Some(iso2631::DirectiveLevel::AboveLimit) => "above the limit value",
        None => "not assessed",
    }
}

/// A seat loaded on a vehicle must stand on it where the ride expects (the runtime's
/// check of the composed model), before anything is simulated.
pub fn check_on_vehicle(s: &Session) -> Result<()> {
    seatdyn::wheels::check_seat_on_vehicle(&s.desc).map_err(|e| Error::Model(e.to_string()))
}
