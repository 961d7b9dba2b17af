//! `seatdyn ride`: its options, the files the request names read here (bounded), the ride
//! computed by `seatdyn_app::ride`, its histories written here (`--history`).

use crate::args::GRAMMAR;
use crate::model::Loaded;
use crate::ModelArgs;
use seatdyn_app::ride::{drive, Histories, Request as AppRequest, Text};
use serde_json::Value;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// How the floor moves, in SI: road:CLASS:KMH (ISO 8608 class A-H at a speed, 1 to
    /// 500 km/h; default road:C:60), road:FILE.csv:KMH (a road-profile PSD
    /// `n_cycles_per_m,G_d_m3`, one-sided) or record:FILE.csv (a measured floor
    /// acceleration with a header naming each column and unit, as `iso2631` reads it:
    /// `time_s`, `az_m_s2` (or `az_g`) and optionally `ax_m_s2` (`ax_g`); each axis's mean
    /// is removed; replaces road and vehicle).
    #[arg(long, value_name = "KIND:ARGS")]
    excitation: Vec<String>,
    /// Deprecated: --excitation road:CLASS:KMH.
    #[arg(long, hide = true)]
    road: Option<String>,
    /// Deprecated: --excitation road:FILE.csv:KMH.
    #[arg(long, hide = true)]
    road_psd: Option<String>,
    /// Deprecated: --excitation road:CLASS:KMH.
    #[arg(long, hide = true)]
    speed_kmh: Option<f64>,
    /// Simulated duration (s) for the time-domain metrics (VDV, MTVV, crest factor);
    /// at most 16777216 samples, i.e. duration × fs <= 16777216 (16777 s at 1000 Hz).
    #[arg(long, default_value_t = 600.0)]
    duration_s: f64,
    /// Vehicle part file composed below the seat (default: the built-in quarter car, unless
    /// the model has its own vehicle); its wheel inputs see the road a wheelbase apart.
    #[arg(long)]
    vehicle: Option<String>,
    /// No vehicle: the road moves the floor directly.
    #[arg(long, conflicts_with = "vehicle")]
    no_vehicle: bool,
    /// Fore-aft input PSD as CSV `f_hz,psd_m2_per_hz` (default: none).
    #[arg(long)]
    fore_aft_psd: Option<String>,
    /// Deprecated: --excitation record:FILE.csv.
    #[arg(long, hide = true)]
    floor_accel: Option<String>,
    /// Daily exposure (h) for A(8), daily VDV and absorbed energy, in (0, 24].
    #[arg(long, default_value_t = 8.0)]
    exposure_h: f64,
    /// Time-domain sample rate (Hz), above 200 (the weightings' 100 Hz corner) and at most 20000.
    #[arg(long, default_value_t = 1000.0)]
    fs: f64,
    /// Seed of the road's random phases in the time-domain run (same seed, same history).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The ride as JSON (docs/json.md, `ride`): a_w per channel, VTV, VDV, MTVV, absorbed power.
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// CSV `quantity,value`: every number of the JSON, named by its path (units in the names).
    #[arg(long)]
    csv: bool,
    /// Write the simulated time histories to FILE as CSV (time_s, x0_m, z0_m, then each
    /// channel's unweighted acceleration, e.g. seat.z_m_s2).
    #[arg(long, value_name = "FILE")]
    history: Option<String>,
    /// No progress on stderr (it is shown only when stderr is a terminal).
    #[arg(long)]
    pub(crate) quiet: bool,
}

/// The help after the options: examples, then the excitation grammar.
pub fn after_help() -> String {
    format!(
        "Examples:
  seatdyn ride case3-21 --excitation road:C:60 --json
  seatdyn ride case3-21 --duration-s 60 --csv --history ride-history.csv
  seatdyn ride case2-21 --excitation road:D:40 --duration-s 300 --vehicle my-truck.yaml
  seatdyn ride case3-21 --excitation road:my-road-psd.csv:50 --json
  seatdyn ride case3-21 --excitation record:measured.csv --json

ride takes road and record.

{GRAMMAR}"
    )
}

pub struct Request<'a> {
    pub history: Option<&'a str>,
}

/// `seatdyn ride`: the numbers are checked before the model is loaded on its vehicle
/// (none with `--no-vehicle` or a measured floor acceleration).
pub fn main(a: &Args) -> Result<(), String> {
    let mut notes = Vec::new();
    let old = drive::Old {
        road: a.road.as_deref(),
        speed_kmh: a.speed_kmh,
        road_psd: a.road_psd.as_deref(),
        floor_accel: a.floor_accel.as_deref(),
    };
    let e = drive::parse(&a.excitation, &old, &mut notes);
    crate::args::print_notes(&notes);
    let e = e?;
    let mut app = AppRequest {
        duration_s: a.duration_s,
        seed: a.seed,
        fs_hz: a.fs,
        fore_aft_psd: a.fore_aft_psd.as_deref().map(read_text).transpose()?,
        exposure_h: a.exposure_h,
        history: a.history.is_some(),
        ..AppRequest::default()
    };
    drive::apply(&mut app, &e, &|p| {
        read_text(p)
            .map_err(|m| seatdyn_app::Error::option("--excitation", format!("--excitation: {m}")))
    })?;
    // The app's bounds and option checks, before the model is loaded.
    app.check()?;
    if let Some(rec) = &app.floor_accel {
        if a.vehicle.is_some() {
            return Err(
                "--vehicle: the excitation is a record, the floor's own motion: there \
                        is no road for a vehicle to ride on (drop --vehicle)"
                    .into(),
            );
        }
        if let Some(h) = &a.history {
            let reads = [("the record", rec.name.as_str())];
            crate::outdir::refuse_overwrite(h.as_ref(), "--history", &reads, &[])?;
        }
    }
    let veh = if a.no_vehicle || app.floor_accel.is_some() {
        None
    } else {
        Some(a.vehicle.as_deref().unwrap_or(""))
    };
    let l = crate::model::load_on_vehicle(&a.model.model, veh, &a.model.params)?;
    if veh.is_some() {
        seatdyn_app::ride::check_on_vehicle(&l)?;
    }
    crate::progress::phase(
        a.quiet,
        &format!(
            "ride: simulating {} s at {} Hz and weighting every ISO 2631-1 channel...",
            if app.floor_accel.is_some() {
                "the record".to_string()
            } else {
                app.duration_s.to_string()
            },
            app.fs_hz
        ),
    );
    let r = Request {
        history: a.history.as_deref(),
    };
    let out = run(&l, &r, &app)?;
    crate::validate::whole(&out)?;
    match crate::csv_out::Out::from_flags(a.json, a.csv) {
        crate::csv_out::Out::Json => println!("{out}"),
        crate::csv_out::Out::Csv => print!("{}", crate::csv_out::leaves(&out)?),
        crate::csv_out::Out::Text => print!("{}", crate::ride_text::render(&out)),
    }
    Ok(())
}

/// A CSV the user named, read whole (bounded).
pub(crate) fn read_text(path: &str) -> Result<Text, String> {
    let text = crate::files::read_bounded(path.as_ref(), crate::files::MAX_CSV_BYTES)
        .map_err(|e| format!("{path}: {e}"))?;
    Ok(Text {
        name: path.to_string(),
        text,
    })
}

/// Evaluate the ride, write `--history`, and give the JSON document.
pub fn run(l: &Loaded, r: &Request, app: &AppRequest) -> Result<Value, String> {
    let ride = seatdyn_app::ride::run(l, app)?;
    if let (Some(path), Some(h)) = (r.history, &ride.history) {
        write_history(path, h)?;
    }
    crate::csv_out::value(&ride)
}

/// `--history FILE`: the simulated time histories as CSV, `time_s`, the floor
/// displacements `x0_m`, `z0_m`, then each ISO 2631-1 channel's unweighted acceleration
/// (`seat.z_m_s2`, …).
fn write_history(path: &str, h: &Histories) -> Result<(), String> {
    use crate::csv_out::{name, num};
    let mut head = vec!["time_s".to_string(), "x0_m".into(), "z0_m".into()];
    head.extend(h.channels.iter().map(|(c, _)| format!("{}_m_s2", name(c))));
    let mut s = head.join(",") + "\n";
    let len = h
        .channels
        .iter()
        .map(|(_, a)| a.len())
        .fold(h.x0.len().min(h.z0.len()), usize::min);
    // t_k = k / fs (correctly rounded: 0.007, not 7 × 0.001 = 0.007000000000000001).
    let fs = 1.0 / h.dt;
    let fs = if (fs.round() - fs).abs() <= 1e-9 * fs {
        fs.round()
    } else {
        fs
    };
    for k in 0..len {
        let mut row = vec![num(k as f64 / fs)?, num(h.x0[k])?, num(h.z0[k])?];
        for (_, a) in &h.channels {
            row.push(num(a[k])?);
        }
        s += &(row.join(",") + "\n");
    }
    crate::outdir::write_file(path.as_ref(), "--history", s.as_bytes())
}
