//! The floor motion the occupant rides on: a measured record, a synthetic ISO 8608 road
//! (with its exact PSD) under the floor axes, or the road under each wheel input of a model
//! with named inputs (delayed by the wheelbase over the speed).

use super::{Request, Text};
use crate::error::{analysis, Error, Result};
use crate::Session;
use seatdyn::ride::{
    random_grid, road_spectrum, spectrum, wheel_delays, RandomInput, RideSpectrum,
};
use seatdyn::road::{synthesize, RoadClass, RoadPsd};

/// What a PSD table holds, as its header names it. A file without a header is read in
/// these units (docs/cli.md); a header naming anything else is refused, since a table in
/// g²/Hz read as (m/s²)²/Hz is 96× off and a road profile read as a floor PSD is nonsense.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PsdColumns {
    /// An acceleration PSD `f_hz,psd_m2_s4_per_hz` (or `psd_g2_per_hz`, in g²/Hz).
    Acceleration,
    /// A rotation input's angular-acceleration PSD `f_hz,psd_rad2_s4_per_hz`.
    AngularAcceleration,
    /// A force input's PSD `f_hz,psd_n2_per_hz`.
    Force,
    /// A displacement PSD `f_hz,psd_m2_per_hz`.
    Displacement,
    /// An ISO 8608 road profile `n_cycles_per_m,G_d_m3`.
    Road,
}

impl PsdColumns {
    /// The header's two names.
    pub fn header(self) -> (&'static str, &'static str) {
        match self {
            Self::Acceleration => ("f_hz", "psd_m2_s4_per_hz"),
            Self::AngularAcceleration => ("f_hz", "psd_rad2_s4_per_hz"),
            Self::Force => ("f_hz", "psd_n2_per_hz"),
            Self::Displacement => ("f_hz", "psd_m2_per_hz"),
            Self::Road => ("n_cycles_per_m", "G_d_m3"),
        }
    }

    /// The factor to the SI unit of the second column named `name`, if it is one this
    /// table may hold.
    fn scale(self, name: &str) -> Option<f64> {
        let g = seatdyn::STANDARD_GRAVITY;
        if name.eq_ignore_ascii_case(self.header().1) {
            Some(1.0)
        } else if self == Self::Acceleration && name.eq_ignore_ascii_case("psd_g2_per_hz") {
            Some(g * g)
        } else {
            None
        }
    }
}

/// `x,psd` rows (one-sided) from CSV text, in SI; `#` comments and a header allowed, the
/// header checked against `columns`.
pub fn psd_table(file: &Text, columns: PsdColumns) -> Result<Vec<(f64, f64)>> {
    let path = &file.name;
    let (x_name, y_name) = columns.header();
    let mut v = Vec::new();
    let mut header_seen = false;
    let mut scale = 1.0;
    for (i, line) in file.text.lines().enumerate() {
        let l = line.trim().trim_start_matches('\u{feff}');
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let first = !std::mem::replace(&mut header_seen, true);
        let cols: Vec<&str> = l.split(',').map(str::trim).collect();
        match (
            cols.first().and_then(|x| x.parse::<f64>().ok()),
            cols.get(1).and_then(|x| x.parse::<f64>().ok()),
        ) {
            (Some(f), Some(s)) if f > 0.0 && s >= 0.0 && f.is_finite() && s.is_finite() => {
                v.push((f, s * scale))
            }
            // The first line that is not a comment may be a header: it says the units.
            _ if first => {
                let unit = cols.get(1).and_then(|y| columns.scale(y));
                match (cols.first(), unit) {
                    (Some(x), Some(k)) if x.eq_ignore_ascii_case(x_name) => scale = k,
                    _ => {
                        return Err(Error::Analysis(format!(
                            "{path}:{}: header `{l}`: expected `{x_name},{y_name}`{}",
                            i + 1,
                            if columns == PsdColumns::Acceleration {
                                " (or `f_hz,psd_g2_per_hz`)"
                            } else {
                                ""
                            }
                        )))
                    }
                }
            }
            _ => {
                return Err(Error::Analysis(format!(
                    "{path}:{}: expected two numbers `{x_name},{y_name}` with {x_name} > 0 and the PSD ≥ 0",
                    i + 1
                )))
            }
        }
    }
    if v.len() < 2 {
        return Err(Error::Analysis(format!("{path}: needs at least two rows")));
    }
    if v.iter().all(|r| r.1 == 0.0) {
        return Err(Error::Analysis(format!(
            "{path}: every PSD value is 0: the table excites nothing"
        )));
    }
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    if let Some(w) = v.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(Error::Analysis(format!(
            "{path}: {x_name} = {} is given twice",
            w[0].0
        )));
    }
    Ok(v)
}

/// A floor record through the one record reader (`iso2631`'s): columns by name and unit,
/// means removed (a static offset integrated twice is a parabola, not a floor motion). The
/// x column may be absent (vertical only); a y column is refused, as the model is planar.
fn floor_record(file: &Text) -> Result<FloorRecord> {
    use seatdyn::iso2631::Axis;
    let path = &file.name;
    let mut rec = seatdyn::record_csv::parse(&file.text, path).map_err(analysis)?;
    let bad = |m: String| Error::option("--excitation", m);
    if rec.axis(Axis::Y).is_some() {
        return Err(bad(format!(
            "--excitation record:{path}: the model is planar (x, z): drop the lateral `ay_*` column"
        )));
    }
    let n = rec.axes[0].1.len();
    if n < 16 {
        return Err(bad(format!(
            "--excitation record:{path}: needs at least 16 samples"
        )));
    }
    let means = rec.remove_means();
    if rec.axes.iter().all(|(_, v)| v.iter().all(|x| *x == 0.0)) {
        return Err(bad(format!(
            "--excitation record:{path}: the floor does not move (every sample equals its axis's mean)"
        )));
    }
    let mean = |a: Axis| means.iter().find(|m| m.0 == a).map_or(0.0, |m| m.1);
    let az = rec.axis(Axis::Z).ok_or_else(|| {
        bad(format!(
            "--excitation record:{path}: no vertical column (`az_m_s2` or `az_g`)"
        ))
    })?;
    let ax = rec.axis(Axis::X).map_or(vec![0.0; n], <[f64]>::to_vec);
    Ok(FloorRecord {
        dt: 1.0 / rec.fs_hz,
        ax,
        az: az.to_vec(),
        means: [mean(Axis::X), mean(Axis::Z)],
    })
}

/// A floor record as `ride` uses it: `dt`, `ax`, `az` (means removed) and those means.
struct FloorRecord {
    dt: f64,
    ax: Vec<f64>,
    az: Vec<f64>,
    means: [f64; 2],
}

/// The floor motion the occupant rides on.
pub struct FloorInput {
    /// The exact random response to the road PSD (none for a measured record).
    pub spec: Option<RideSpectrum>,
    /// Floor displacement histories, fore-aft and vertical.
    pub x0: Vec<f64>,
    pub z0: Vec<f64>,
    /// Sample interval (s).
    pub dt: f64,
    /// The measured floor acceleration `[ax, az]`, if the ride replays one.
    pub measured_floor: Option<[Vec<f64>; 2]>,
    /// The means removed from that record, x and z (m/s²).
    pub floor_means: Option<[f64; 2]>,
    /// A model with named inputs on a road: one history per input (the wheels the road
    /// profile, delayed by the wheelbase over the speed; the other inputs at rest).
    pub wheels: Option<Vec<Vec<f64>>>,
}

/// The road's spatial PSD: the user's table, or the ISO 8608 class.
pub fn road(r: &Request) -> Result<RoadPsd> {
    match &r.road_psd {
        Some(file) => RoadPsd::table(&psd_table(file, PsdColumns::Road)?)
            .map_err(|e| Error::Analysis(format!("{}: {e}", file.name))),
        None => Ok(RoadPsd::class(
            RoadClass::parse(&r.road).map_err(|e| Error::option("--road", e.to_string()))?,
        )),
    }
}

/// Inputs: a measured floor record, or a synthetic road (with its exact PSD) at speed `v`
/// (m/s).
pub fn floor_input(s: &Session, r: &Request, v: f64) -> Result<FloorInput> {
    let grid = random_grid(400);
    let road = road(r)?;
    let fore = r
        .fore_aft_psd
        .as_ref()
        .map(|t| psd_table(t, PsdColumns::Displacement))
        .transpose()?;
    if r.floor_accel.is_none() && s.desc.inputs != seatdyn_core::ModelInput::defaults() {
        if r.fore_aft_psd.is_some() {
            return Err(Error::option(
                "--fore-aft-psd",
                format!(
                    "--fore-aft-psd: model `{}` declares its own inputs; the road drives its vertical wheel inputs only",
                    s.desc.name
                ),
            ));
        }
        return wheel_input(s, r, v, &road, &grid);
    }
    if let Some(file) = &r.floor_accel {
        let rec = floor_record(file)?;
        let (x0, z0) = (
            seatdyn::signal::displacement_from_acceleration(&rec.ax, rec.dt),
            seatdyn::signal::displacement_from_acceleration(&rec.az, rec.dt),
        );
        return Ok(FloorInput {
            spec: None,
            x0,
            z0,
            dt: rec.dt,
            measured_floor: Some([rec.ax, rec.az]),
            floor_means: Some(rec.means),
            wheels: None,
        });
    }
    let fore_fn = fore.clone().map(seatdyn::signal::log_log_table);
    let zero = |_: f64| 0.0;
    let z_fn = |f: f64| road.temporal(f, v);
    let xf: &dyn Fn(f64) -> f64 = match &fore_fn {
        Some(f) => f,
        None => &zero,
    };
    let input = RandomInput { x0: xf, z0: &z_fn };
    let spec = spectrum(&s.desc, &s.params, &input, &grid).map_err(analysis)?;
    let dt = 1.0 / r.fs_hz;
    let z0 = synthesize(&road, v, r.duration_s, dt, r.seed).map_err(analysis)?;
    let x0 = match &fore {
        Some(t) => {
            // A temporal PSD S(f) is the spatial G(n = f/v) = S v at speed v.
            let spatial: Vec<(f64, f64)> = t.iter().map(|(f, s)| (f / v, s * v)).collect();
            let psd = RoadPsd::table(&spatial).map_err(analysis)?;
            synthesize(&psd, v, r.duration_s, dt, r.seed.wrapping_add(0x5eed)).map_err(analysis)?
        }
        None => vec![0.0; z0.len()],
    };
    Ok(FloorInput {
        spec: Some(spec),
        x0,
        z0,
        dt,
        measured_floor: None,
        floor_means: None,
        wheels: None,
    })
}

/// The road under a model with named inputs: the exact coherent spectrum (cross-spectra
/// from the wheelbase delays) and one synthetic history per input, the road profile seen
/// by each wheel `τ = Δx / v` after the most forward one.
fn wheel_input(
    s: &Session,
    r: &Request,
    v: f64,
    road: &RoadPsd,
    grid: &[f64],
) -> Result<FloorInput> {
    let z_fn = |f: f64| road.temporal(f, v);
    let spec = road_spectrum(&s.desc, &s.params, &z_fn, v, grid).map_err(analysis)?;
    let delays = wheel_delays(&s.desc, v).map_err(analysis)?;
    let dt = 1.0 / r.fs_hz;
    let lag: Vec<Option<usize>> = delays
        .iter()
        .map(|d| d.map(|t| (t / dt).round() as usize))
        .collect();
    let max_lag = lag.iter().flatten().copied().max().unwrap_or(0);
    let profile =
        synthesize(road, v, r.duration_s + max_lag as f64 * dt, dt, r.seed).map_err(analysis)?;
    let n = profile.len().saturating_sub(max_lag);
    // Sample k of a wheel lagging by d samples is the lead wheel's sample k − d.
    let sign = s.desc.rigid_input(1);
    let wheels: Vec<Vec<f64>> = lag
        .iter()
        .zip(&sign)
        .map(|(d, s)| match d {
            Some(d) => profile[max_lag - d..max_lag - d + n]
                .iter()
                .map(|x| s * x)
                .collect(),
            None => vec![0.0; n],
        })
        .collect();
    let lead = lag.iter().position(|d| *d == Some(0)).unwrap_or(0);
    Ok(FloorInput {
        spec: Some(spec),
        x0: vec![0.0; n],
        z0: wheels[lead].clone(),
        dt,
        measured_floor: None,
        floor_means: None,
        wheels: Some(wheels),
    })
}
