//! `seatdyn ride`: the driver on a real road — ISO 8608 road, vehicle speed, a vehicle under
//! the seat — evaluated per ISO 2631-1 (comfort, health guidance caution zone) and the EU
//! whole-body vibration directive, with the absorbed power as fatigue indicator.

use crate::model::Loaded;
use seatdyn::iso2631::Location;
use seatdyn::iso2631::{self, Rule};
use seatdyn::metrics;
use seatdyn::ride::{
    random_grid, road_spectrum, seat_values, spectrum, weight_history, wheel_delays, Channel,
    History, RandomInput, RideSpectrum, Simulator,
};
use seatdyn::road::{synthesize, RoadClass, RoadPsd};
use serde_json::{json, Map, Value};

pub struct Request<'a> {
    pub road: &'a str,
    /// User road PSD, CSV `n_cycles_per_m,G_d_m3` (replaces the class).
    pub road_psd: Option<&'a str>,
    pub speed_kmh: f64,
    pub duration_s: f64,
    pub seed: u64,
    pub fs_hz: f64,
    pub fore_aft_psd: Option<&'a str>,
    pub floor_accel: Option<&'a str>,
    pub exposure_h: f64,
    /// `--history FILE`: write the simulated time histories there as CSV.
    pub history: Option<&'a str>,
}

/// `f_hz,psd` rows (one-sided m²/Hz) from a CSV file; `#` comments and a header allowed.
pub(crate) fn read_psd(path: &str) -> Result<Vec<(f64, f64)>, String> {
    let text = crate::files::read_bounded(path.as_ref(), crate::files::MAX_CSV_BYTES)
        .map_err(|e| format!("{path}: {e}"))?;
    let mut v = Vec::new();
    let mut header_seen = false;
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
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
                v.push((f, s))
            }
            // The first line that is not a comment may be a header.
            _ if first => {}
            _ => {
                return Err(format!(
                    "{path}:{}: expected two numbers `x,psd` with x > 0 and psd > 0 (log-log interpolation)",
                    i + 1
                ))
            }
        }
    }
    if v.len() < 2 {
        return Err(format!("{path}: needs at least two rows"));
    }
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(v)
}

/// A floor record for `--floor-accel` through the one record reader (`iso2631`'s): columns
/// by name and unit, means removed (a static offset integrated twice is a parabola, not a
/// floor motion). The x column may be absent (vertical only); a y column is refused, as
/// the model is planar. Returns `dt`, `ax`, `az` and the means removed (x, z).
fn read_accel(path: &str) -> Result<FloorRecord, String> {
    use seatdyn::iso2631::Axis;
    let text = crate::files::read_bounded(path.as_ref(), crate::files::MAX_CSV_BYTES)
        .map_err(|e| format!("{path}: {e}"))?;
    let mut rec = seatdyn::record_csv::parse(&text, path)?;
    if rec.axis(Axis::Y).is_some() {
        return Err(format!(
            "--floor-accel {path}: the model is planar (x, z): drop the lateral `ay_*` column"
        ));
    }
    let n = rec.axes[0].1.len();
    if n < 16 {
        return Err(format!("{path}: needs at least 16 samples"));
    }
    let means = rec.remove_means();
    let mean = |a: Axis| means.iter().find(|m| m.0 == a).map_or(0.0, |m| m.1);
    let az = rec.axis(Axis::Z).ok_or(format!(
        "--floor-accel {path}: no vertical column (`az_m_s2` or `az_g`)"
    ))?;
    let ax = rec.axis(Axis::X).map_or(vec![0.0; n], <[f64]>::to_vec);
    Ok((
        1.0 / rec.fs_hz,
        ax,
        az.to_vec(),
        [mean(Axis::X), mean(Axis::Z)],
    ))
}

/// A floor record as `ride` uses it: `dt`, `ax`, `az` (means removed) and those means.
type FloorRecord = (f64, Vec<f64>, Vec<f64>, [f64; 2]);

/// Evaluate the ride: the floor motion (measured, or a synthetic road with its exact PSD),
/// a time-domain simulation, per-channel metrics and the ISO 2631-1 / EU 2002/44/EC
/// assessment, as one JSON document.
pub fn run(l: &Loaded, r: &Request) -> Result<Value, String> {
    let v = r.speed_kmh / 3.6;
    if !(v > 0.0 && v.is_finite()) {
        return Err(format!("--speed-kmh must be positive, got {}", r.speed_kmh));
    }
    if !(r.exposure_h > 0.0 && r.exposure_h <= 24.0) {
        return Err("--exposure-h must be in (0, 24]".into());
    }
    if !(r.duration_s > 0.0 && r.duration_s <= 24.0 * 3600.0) {
        return Err("--duration-s must be in (0, 86400]".into());
    }
    if !(r.fs_hz >= 100.0 && r.fs_hz <= 20_000.0) {
        return Err("--fs must be between 100 and 20000 Hz".into());
    }
    let FloorInput {
        spec,
        x0,
        z0,
        dt,
        measured_floor,
        floor_means,
        wheels,
    } = floor_input(l, r, v)?;
    let (sim, hist) = simulate(l, dt, &x0, &z0, wheels.as_deref())?;
    let fs = 1.0 / dt;
    if let Some(path) = r.history {
        write_history(path, &sim, &hist, &x0, &z0, dt)?;
    }
    let ChannelMetrics {
        a_w,
        a_w_time,
        vdv,
        mtvv,
        crest,
        seat_z,
        aw_vals,
        vdv_vals,
        still,
    } = channel_metrics(&sim, &hist, spec.as_ref(), fs)?;
    let vtv = aw_vals
        .iter()
        .map(|(c, a)| (c.k_comfort * a).powi(2))
        .sum::<f64>()
        .sqrt();
    let health_a_w = aw_vals
        .iter()
        .filter_map(|(c, a)| c.k_health.map(|k| k * a))
        .fold(0.0, f64::max);
    let power = spec
        .as_ref()
        .map_or(hist.absorbed_power_w, |s| s.absorbed_power_w);
    let mut dof_rms = Map::new();
    if let Some(sp) = &spec {
        for (d, (x, a)) in l.desc.dofs.iter().zip(&sp.dof_rms) {
            dof_rms.insert(
                d.name.clone(),
                json!({"displacement": x, "acceleration": a}),
            );
        }
    }
    let (sz, sz_aw) = seat_z.ok_or("no seat.z channel")?;
    let seat_value =
        seat_values_percent(&sim, spec.as_ref(), measured_floor.as_ref(), &aw_vals, fs)?;
    let seat_value_json = |v: Option<f64>| v.map_or(json!("floor does not move"), |x| json!(x));
    let comfort = iso2631::comfort_reaction(vtv)?;
    let reach = |rule| -> Result<Value, String> {
        if health_a_w <= 0.0 {
            let none = "no health-relevant vibration";
            return Ok(json!({"lower": none, "upper": none}));
        }
        let (lo, hi) = iso2631::hours_to_caution_zone(health_a_w, rule)?;
        let one = |x: iso2631::Reach| match x.hours() {
            Some(h) => json!(h),
            None => json!(x.reason()),
        };
        Ok(json!({"lower": one(lo), "upper": one(hi)}))
    };
    let extra =
        iso2631::additional_methods(sz.crest_factor, sz_aw, sz.mtvv, sz.vdv, sz.duration_s)?;
    let exposure_s = r.exposure_h * 3600.0;
    // Directive 2002/44/EC: the highest of 1.4 VDV_x, 1.4 VDV_y, VDV_z at the seat pan.
    let vdv_health = vdv_vals
        .iter()
        .filter_map(|(c, v)| c.k_health.map(|k| k * v))
        .fold(0.0, f64::max);
    let vdv_day = iso2631::daily_vdv(vdv_health, sz.duration_s, exposure_s);
    let a8 = iso2631::daily_exposure_a8(health_a_w, r.exposure_h);
    let mut out = json!({
        "model": l.desc.name,
        "input": input_record(r, x0.len(), fs),
        "duration_s": sz.duration_s,
        "a_w_m_s2": a_w,
        "a_w_time_domain_m_s2": a_w_time,
        "vtv_m_s2": vtv,
        "health_a_w_m_s2": health_a_w,
        "vdv_m_s1_75": vdv,
        "mtvv_m_s2": sz.mtvv,
        "mtvv_per_channel_m_s2": mtvv,
        "crest_factor": sz.crest_factor,
        "crest_factor_per_channel": crest,
        "channels_without_motion": still,
        "additional_methods_needed": extra.any(),
        "comfort": comfort.primary.label(),
        "comfort_matching": comfort.matching.iter().map(|c| c.label()).collect::<Vec<_>>(),
        "hgcz_hours": reach(Rule::B1)?,
        "hgcz_hours_eq_b2": reach(Rule::B2)?,
        "exposure_h": r.exposure_h,
        "eu_2002_44": {
            "a8_m_s2": a8,
            "a8_level": level(iso2631::assess_a8(a8)),
            "hours_to_action": iso2631::hours_to_a8(health_a_w, iso2631::EU_A8_ACTION),
            "hours_to_limit": iso2631::hours_to_a8(health_a_w, iso2631::EU_A8_LIMIT),
            "vdv_day_m_s1_75": vdv_day,
            "vdv_level": level(iso2631::assess_vdv(vdv_day)),
        },
        "dof_rms": dof_rms,
        "absorbed_power_w": power,
        "absorbed_power_time_domain_w": hist.absorbed_power_w,
        "absorbed_energy_over_exposure_j": power * exposure_s,
        "seat_value_percent": {"x": seat_value_json(seat_value[0]), "z": seat_value_json(seat_value[1])},
        "absorbed_power_definition": if spec.is_some() {
            "mean power of the occupant's translational dampers (W, unweighted), from the road PSD"
        } else {
            "mean power of the occupant's translational dampers (W, unweighted), over the simulated record"
        },
    });
    if r.floor_accel.is_none() {
        out["road"] = json!(r.road_psd.unwrap_or(r.road));
        out["speed_kmh"] = json!(r.speed_kmh);
    }
    if wheels.is_some() {
        out["wheel_delays_s"] = delays_json(l, v)?;
    }
    if let Some([x, z]) = floor_means {
        out["floor_mean_removed_m_s2"] = json!({"x": x, "z": z});
    }
    Ok(out)
}

/// The time-domain simulation: of the floor axes, or of every named input (each wheel on
/// the road, the later ones delayed by the wheelbase).
fn simulate(
    l: &Loaded,
    dt: f64,
    x0: &[f64],
    z0: &[f64],
    wheels: Option<&[Vec<f64>]>,
) -> Result<(Simulator, History), String> {
    Ok(match wheels {
        Some(u) => {
            let sim = Simulator::with_inputs(&l.desc, &l.params, dt)?;
            let refs: Vec<&[f64]> = u.iter().map(|h| h.as_slice()).collect();
            let hist = sim.run_inputs(&refs)?;
            (sim, hist)
        }
        None => {
            let sim = Simulator::new(&l.desc, &l.params, dt)?;
            let hist = sim.run(x0, z0)?;
            (sim, hist)
        }
    })
}

/// Each wheel input's road delay behind the most forward wheel (s), by input name.
fn delays_json(l: &Loaded, v: f64) -> Result<Value, String> {
    let mut d = Map::new();
    for (u, t) in l.desc.inputs.iter().zip(wheel_delays(&l.desc, v)?) {
        if let Some(t) = t {
            d.insert(u.name.clone(), json!(t));
        }
    }
    Ok(Value::Object(d))
}

/// The floor motion the occupant rides on.
struct FloorInput {
    /// The exact random response to the road PSD (none for a measured record).
    spec: Option<RideSpectrum>,
    /// Floor displacement histories, fore-aft and vertical.
    x0: Vec<f64>,
    z0: Vec<f64>,
    /// Sample interval (s).
    dt: f64,
    /// The measured floor acceleration `[ax, az]`, if the ride replays one.
    measured_floor: Option<[Vec<f64>; 2]>,
    /// The means removed from that record, x and z (m/s²).
    floor_means: Option<[f64; 2]>,
    /// A model with named inputs on a road: one history per input (the wheels the road
    /// profile, delayed by the wheelbase over the speed; the other inputs at rest).
    wheels: Option<Vec<Vec<f64>>>,
}

/// Inputs: a measured floor record, or a synthetic road (with its exact PSD) at speed `v`
/// (m/s).
fn floor_input(l: &Loaded, r: &Request, v: f64) -> Result<FloorInput, String> {
    let grid = random_grid(400);
    let road = match r.road_psd {
        Some(path) => RoadPsd::table(&read_psd(path)?).map_err(|e| format!("{path}: {e}"))?,
        None => RoadPsd::class(RoadClass::parse(r.road)?),
    };
    let fore = match r.fore_aft_psd {
        Some(p) => Some(read_psd(p)?),
        None => None,
    };
    let fore_fn = fore.clone().map(seatdyn::signal::log_log_table);
    let zero = |_: f64| 0.0;
    let z_fn = |f: f64| road.temporal(f, v);
    if r.floor_accel.is_none() && l.desc.inputs != seatdyn_core::ModelInput::defaults() {
        if r.fore_aft_psd.is_some() {
            return Err(format!(
                "--fore-aft-psd: model `{}` declares its own inputs; the road drives its vertical wheel inputs only",
                l.desc.name
            ));
        }
        return wheel_input(l, r, v, &road, &grid);
    }
    // Inputs: a measured floor record, or a synthetic road (with its exact PSD).
    let mut measured_floor = None;
    let mut floor_means = None;
    let (spec, x0, z0, dt) = match r.floor_accel {
        Some(path) => {
            let (dt, ax, az, means) = read_accel(path)?;
            floor_means = Some(means);
            let (x0, z0) = (
                seatdyn::signal::displacement_from_acceleration(&ax, dt),
                seatdyn::signal::displacement_from_acceleration(&az, dt),
            );
            measured_floor = Some([ax, az]);
            (None, x0, z0, dt)
        }
        None => {
            let xf: &dyn Fn(f64) -> f64 = match &fore_fn {
                Some(f) => f,
                None => &zero,
            };
            let s = spectrum(
                &l.desc,
                &l.params,
                &RandomInput { x0: xf, z0: &z_fn },
                &grid,
            )?;
            let dt = 1.0 / r.fs_hz;
            let z0 = synthesize(&road, v, r.duration_s, dt, r.seed)?;
            let x0 = match &fore {
                Some(t) => {
                    // A temporal PSD S(f) is the spatial G(n = f/v) = S v at speed v.
                    let spatial: Vec<(f64, f64)> = t.iter().map(|(f, s)| (f / v, s * v)).collect();
                    synthesize(
                        &RoadPsd::table(&spatial)?,
                        v,
                        r.duration_s,
                        dt,
                        r.seed.wrapping_add(0x5eed),
                    )?
                }
                None => vec![0.0; z0.len()],
            };
            (Some(s), x0, z0, dt)
        }
    };
    Ok(FloorInput {
        spec,
        x0,
        z0,
        dt,
        measured_floor,
        floor_means,
        wheels: None,
    })
}

/// The road under a model with named inputs: the exact coherent spectrum (cross-spectra
/// from the wheelbase delays) and one synthetic history per input, the road profile seen
/// by each wheel `τ = Δx / v` after the most forward one.
fn wheel_input(
    l: &Loaded,
    r: &Request,
    v: f64,
    road: &RoadPsd,
    grid: &[f64],
) -> Result<FloorInput, String> {
    let z_fn = |f: f64| road.temporal(f, v);
    let spec = road_spectrum(&l.desc, &l.params, &z_fn, v, grid)?;
    let delays = wheel_delays(&l.desc, v)?;
    let dt = 1.0 / r.fs_hz;
    let lag: Vec<Option<usize>> = delays
        .iter()
        .map(|d| d.map(|t| (t / dt).round() as usize))
        .collect();
    let max_lag = lag.iter().flatten().copied().max().unwrap_or(0);
    let profile = synthesize(road, v, r.duration_s + max_lag as f64 * dt, dt, r.seed)?;
    let n = profile.len().saturating_sub(max_lag);
    // Sample k of a wheel lagging by d samples is the lead wheel's sample k − d.
    let sign = l.desc.rigid_input(1);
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

/// The weighted metrics of every channel of the simulation, as JSON maps by channel and
/// as values for the combined ones (vector sum, health, seat pan).
struct ChannelMetrics {
    a_w: Map<String, Value>,
    a_w_time: Map<String, Value>,
    vdv: Map<String, Value>,
    mtvv: Map<String, Value>,
    crest: Map<String, Value>,
    /// The seat pan's vertical summary and its a_w.
    seat_z: Option<(metrics::Summary, f64)>,
    aw_vals: Vec<(Channel, f64)>,
    vdv_vals: Vec<(Channel, f64)>,
    /// Channels that do not move, so have no crest factor.
    still: Vec<String>,
}

/// `--history FILE`: the simulated time histories as CSV, `time_s`, the floor
/// displacements `x0_m`, `z0_m`, then each ISO 2631-1 channel's unweighted acceleration
/// (`seat_z_m_s2`, …).
fn write_history(
    path: &str,
    sim: &Simulator,
    hist: &History,
    x0: &[f64],
    z0: &[f64],
    dt: f64,
) -> Result<(), String> {
    use crate::csv_out::{name, num};
    let mut head = vec!["time_s".to_string(), "x0_m".into(), "z0_m".into()];
    head.extend(
        sim.channels()
            .iter()
            .map(|c| format!("{}_m_s2", name(&c.name))),
    );
    let mut s = head.join(",") + "\n";
    let len = hist
        .accel
        .iter()
        .map(Vec::len)
        .fold(x0.len().min(z0.len()), usize::min);
    // t_k = k / fs (correctly rounded: 0.007, not 7 × 0.001 = 0.007000000000000001).
    let fs = 1.0 / dt;
    let fs = if (fs.round() - fs).abs() <= 1e-9 * fs {
        fs.round()
    } else {
        fs
    };
    for k in 0..len {
        let mut row = vec![num(k as f64 / fs)?, num(x0[k])?, num(z0[k])?];
        for a in &hist.accel {
            row.push(num(a[k])?);
        }
        s += &(row.join(",") + "\n");
    }
    crate::outdir::write_file(path.as_ref(), "--history", s.as_bytes())
}

fn channel_metrics(
    sim: &Simulator,
    hist: &History,
    spec: Option<&RideSpectrum>,
    fs: f64,
) -> Result<ChannelMetrics, String> {
    let mut a_w = Map::new();
    let mut a_w_time = Map::new();
    let mut vdv = Map::new();
    let mut mtvv = Map::new();
    let mut crest = Map::new();
    let mut seat_z = None;
    let mut aw_vals = Vec::new();
    let mut vdv_vals = Vec::new();
    let mut still: Vec<String> = Vec::new();
    for (i, c) in sim.channels().iter().enumerate() {
        let w = weight_history(c, &hist.accel[i], fs)?;
        let s = metrics::summarize(&w, fs)?;
        // Frequency-domain a_w is exact for a road PSD; a measured record has only its own.
        let aw = spec.map_or(s.a_w, |sp| sp.a_w[i]);
        aw_vals.push((c.clone(), aw));
        a_w.insert(c.name.clone(), json!(aw));
        a_w_time.insert(c.name.clone(), json!(s.a_w));
        vdv.insert(c.name.clone(), json!(s.vdv));
        vdv_vals.push((c.clone(), s.vdv));
        mtvv.insert(c.name.clone(), json!(s.mtvv));
        // A channel that does not move (no fore-aft input, say) has no crest factor.
        if s.crest_factor.is_finite() {
            crest.insert(c.name.clone(), json!(s.crest_factor));
        } else {
            still.push(c.name.clone());
        }
        if c.name == "seat.z" {
            seat_z = Some((s, aw));
        }
    }
    Ok(ChannelMetrics {
        a_w,
        a_w_time,
        vdv,
        mtvv,
        crest,
        seat_z,
        aw_vals,
        vdv_vals,
        still,
    })
}

/// SEAT (ISO 10326-1): seat-surface over floor weighted r.m.s., per axis.
fn seat_values_percent(
    sim: &Simulator,
    spec: Option<&RideSpectrum>,
    measured_floor: Option<&[Vec<f64>; 2]>,
    aw_vals: &[(Channel, f64)],
    fs: f64,
) -> Result<[Option<f64>; 2], String> {
    Ok(match (spec, measured_floor) {
        (Some(sp), _) => sp.seat_value_percent(),
        (None, Some(floor)) => {
            let mut floor_aw = [0.0; 2];
            for c in sim
                .channels()
                .iter()
                .filter(|c| c.location == Location::SeatSurface)
            {
                floor_aw[c.axis] = metrics::rms(&weight_history(c, &floor[c.axis], fs)?);
            }
            let aws: Vec<f64> = aw_vals.iter().map(|(_, a)| *a).collect();
            seat_values(sim.channels(), &aws, floor_aw)
        }
        (None, None) => [None, None],
    })
}

/// What the ride was given: a road at a speed, or a measured floor record and its sampling.
fn input_record(r: &Request, samples: usize, fs_hz: f64) -> Value {
    match r.floor_accel {
        Some(path) => json!({
            "kind": "measured floor acceleration",
            "file": path,
            "samples": samples,
            "fs_hz": fs_hz,
        }),
        None => json!({
            "kind": "road",
            "road": r.road_psd.unwrap_or(r.road),
            "speed_kmh": r.speed_kmh,
            "simulated_s": r.duration_s,
            "fs_hz": fs_hz,
            "seed": r.seed,
        }),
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
