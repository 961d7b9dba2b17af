//! `seatdyn`: vibration of a seated driver on a seat, from the command line.
// `!(x > 0.0)` is deliberate: NaN must be rejected.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod analysis;
mod bio_cmd;
mod iso2631_cmd;
mod model;
mod models_cmd;
mod optimize_cmd;
mod outdir;
mod pareto_cmd;
mod power_cmd;
mod report;
mod ride_cmd;
mod ride_text;
mod robust_cmd;
mod specs;
mod sweep_cmd;
mod validate;

use clap::{Parser, Subcommand};
use serde_json::{json, Value};
use std::path::Path;
use std::process::ExitCode;

const ABOUT: &str =
    "How much vibration reaches each part of a seated driver, how much power the body absorbs, \
and which seat stiffness and damping minimise it (Kumbhar 2013, corrected).";

const EXAMPLES: &str = "Examples:
  seatdyn report --out report            # every table and figure of thesis chapters 3-5
  seatdyn models                         # the built-in models (thesis cases, literature occupants)
  seatdyn matrices case3-21 --json
  seatdyn frf case3-21 --input z0 --freq 0.5:20:0.5 --json
  seatdyn modes case2-0
  seatdyn power case3-21 --input acceleration:1 --weighted
  seatdyn sweep case3-21 --samples 100000 --input acceleration:1 --weighted
  seatdyn matrices model-spec/models/case2-0.yaml --param K_cv1=15000 --json";

#[derive(Parser)]
#[command(name = "seatdyn", version, about = ABOUT, after_help = EXAMPLES)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Arguments naming a model and its parameter overrides.
#[derive(clap::Args)]
struct ModelArgs {
    /// Built-in model name (`seatdyn models` lists them) or a model spec file.
    model: String,
    /// Override a parameter, SI units (repeatable), e.g. --param K_cv1=15000.
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
}

#[derive(Subcommand)]
enum Command {
    /// List the built-in models: DOFs, part roles, measurement sites, design variables.
    Models {
        #[arg(long)]
        json: bool,
    },
    /// The driver on a real road: ISO 8608 road class at a speed, a vehicle under the seat,
    /// ISO 2631-1 comfort and health evaluation, EU 2002/44/EC values, absorbed power.
    #[command(
        after_help = "Examples:\n  seatdyn ride case3-21 --road C --speed-kmh 60 --json\n  seatdyn ride case2-21 --road D --speed-kmh 40 --duration-s 300 --vehicle my-truck.yaml\n  seatdyn ride case3-21 --floor-accel measured.csv --json"
    )]
    Ride {
        #[command(flatten)]
        model: ModelArgs,
        /// ISO 8608 road class A (smoothest) to H.
        #[arg(long, default_value = "C")]
        road: String,
        /// User road PSD instead of a class: CSV `n_cycles_per_m,G_d_m3` (one-sided).
        #[arg(long)]
        road_psd: Option<String>,
        /// Vehicle speed (km/h), 1 to 500.
        #[arg(long, default_value_t = 60.0)]
        speed_kmh: f64,
        /// Simulated duration (s) for the time-domain metrics (VDV, MTVV, crest factor);
        /// at most 16777216 samples, i.e. duration × fs <= 16777216 (16777 s at 1000 Hz).
        #[arg(long, default_value_t = 600.0)]
        duration_s: f64,
        /// Vehicle part file composed below the seat (default: the built-in quarter car).
        #[arg(long)]
        vehicle: Option<String>,
        /// No vehicle: the road moves the floor directly.
        #[arg(long)]
        no_vehicle: bool,
        /// Fore-aft input PSD as CSV `f_hz,psd_m2_per_hz` (default: none).
        #[arg(long)]
        fore_aft_psd: Option<String>,
        /// Measured floor acceleration as CSV `t_s,ax_m_s2,az_m_s2` (replaces road and vehicle).
        #[arg(long)]
        floor_accel: Option<String>,
        /// Daily exposure (h) for A(8), daily VDV and absorbed energy, in (0, 24].
        #[arg(long, default_value_t = 8.0)]
        exposure_h: f64,
        /// Time-domain sample rate (Hz), above 200 (the weightings' 100 Hz corner) and at most 20000.
        #[arg(long, default_value_t = 1000.0)]
        fs: f64,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        #[arg(long)]
        json: bool,
    },
    /// Every table and figure of thesis chapters 3-5 (or, with --model, the report of any
    /// one model): HTML, figures as SVG, PNG and CSV (PNG only with the `png`
    /// feature), tables as CSV.
    #[command(
        after_help = "Examples:\n  seatdyn report --out report && xdg-open report/index.html\n  seatdyn report --list-files    # every file the report writes, one path per line\n  seatdyn report --model boileau-rakheja4-suspension --out br4\n\nPNG copies of the figures need the `png` cargo feature (off by default: build with --features png); without it the report writes SVG, CSV and HTML only."
    )]
    Report {
        /// Output folder: new, empty or a previous report (replaced whole when the run
        /// completes; an interrupted run leaves `.DIR.partial-PID` beside it).
        #[arg(long, default_value = "report")]
        out: std::path::PathBuf,
        /// No progress on stderr.
        #[arg(long)]
        quiet: bool,
        /// Print every file the report writes (relative to --out, one per line) and exit.
        #[arg(long)]
        list_files: bool,
        /// The report of one model (built-in name or spec file) instead of the thesis
        /// report: transmissibility, biodynamics, power, modes, ride and, where the spec
        /// declares design variables, the optimum seat.
        #[arg(long)]
        model: Option<String>,
    },
    /// Seat stiffness and damping minimising the weighted absorbed power (thesis ch. 5),
    /// within sag and travel limits unless --unconstrained.
    #[command(
        after_help = "Examples:\n  seatdyn optimize case3-21 --input acceleration:1 --json\n  seatdyn optimize case2-21 --input displacement:0.005 --unconstrained --seed 7\n  seatdyn optimize case3-21 --limit suspension.sv1:static=60 --vary K_sv1=2000:20000\n  seatdyn optimize case3-21 --input acceleration:1 --pareto --json\n  seatdyn optimize case3-21 --input acceleration:1 --occupants p5,p50,p95 --robust worst\n  seatdyn optimize case2-21 --input acceleration:1 --also-input displacement:0.005 --robust mean"
    )]
    Optimize {
        #[command(flatten)]
        model: ModelArgs,
        /// displacement:METRES (at most 1) or acceleration:M_PER_S2 (at most 1000).
        #[arg(long, default_value = "displacement:0.005")]
        input: String,
        /// Bounds only (the thesis's problem): no sag or travel limits.
        #[arg(long)]
        unconstrained: bool,
        /// Random seed (same seed, same result, bit for bit).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Independent runs (1 to 1000) with seeds SEED, SEED+1, …; the best feasible one is reported.
        #[arg(long, default_value_t = 1)]
        restarts: u64,
        /// DE population: 0 (8 × the number of variables, at least 24) or 4 to 10000.
        #[arg(long, default_value_t = 0)]
        population: usize,
        /// Maximum DE generations, 1 to 100000.
        #[arg(long, default_value_t = 300)]
        generations: usize,
        /// Change a limit: ELEMENT:static=MM or ELEMENT:travel=MM, MM in (0, 10000] (0 removes it; repeatable).
        #[arg(long = "limit", value_name = "ELEMENT:KIND=MM")]
        limits: Vec<String>,
        /// Design variable and bounds NAME=LOWER:UPPER in SI (repeatable; default: thesis Tables 5.1/5.2).
        #[arg(long = "vary", value_name = "NAME=LO:HI")]
        vary: Vec<String>,
        /// No progress on stderr.
        #[arg(long)]
        quiet: bool,
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        extra: optimize_cmd::Extra,
    },
    /// Evaluate many seat designs (Latin hypercube, Sobol or grid over the design
    /// variables) on every core: the best one, and every design as CSV.
    #[command(
        after_help = "Examples:\n  seatdyn sweep case3-21 --samples 1000000 --input acceleration:1 --weighted --json --quiet\n  seatdyn sweep case3-21 --design sobol --samples 4096 --constrained --csv designs.csv\n  seatdyn sweep case2-21 --vary K_cv1=5000:50000:20 --vary C_cv1=100:2000:20 --weighted"
    )]
    Sweep(sweep_cmd::Args),
    /// Frequency response of every DOF to unit floor displacement (complex, m/m).
    #[command(after_help = "Example:\n  seatdyn frf case3-21 --input z0 --freq 0.5:20:0.5 --json")]
    Frf {
        #[command(flatten)]
        model: ModelArgs,
        /// Input: x0 (fore-aft floor motion) or z0 (vertical).
        #[arg(long, default_value = "z0")]
        input: String,
        /// Frequency grid START:STOP:STEP in Hz, within [0.01, 10000], at most 100000 points.
        #[arg(long, default_value = "0.5:20:0.5")]
        freq: String,
        #[arg(long)]
        json: bool,
    },
    /// Apparent mass, driving-point impedance and seat-to-head transmissibility at the
    /// spec's seat pan and head (per axis, magnitude and phase).
    #[command(after_help = "Examples:
  seatdyn bio case1-21 --freq 0.5:20:0.5
  seatdyn bio boileau-rakheja4-hard --json
  seatdyn bio case3-21 --csv > bio.csv")]
    Bio {
        #[command(flatten)]
        model: ModelArgs,
        /// Frequency grid START:STOP:STEP in Hz.
        #[arg(long, default_value = "0.5:20:0.5")]
        freq: String,
        #[arg(long, conflicts_with = "csv")]
        json: bool,
        /// CSV with ASCII headers and units (magnitude and phase per quantity).
        #[arg(long)]
        csv: bool,
    },
    /// A measured acceleration record (CSV: time_s, ax_m_s2, ay_m_s2, az_m_s2) evaluated per
    /// ISO 2631-1: weighted r.m.s., MTVV, VDV, crest factor, vector sum, A(8), health
    /// caution zone, comfort, MSDV.
    #[command(after_help = "Examples:
  seatdyn iso2631 drive.csv --axis z --json
  seatdyn iso2631 backrest.csv --site backrest")]
    Iso2631 {
        /// CSV with a header naming its columns and units: time_s, then any of ax_m_s2,
        /// ay_m_s2, az_m_s2 (or ax_g, ay_g, az_g).
        record: String,
        /// Axis whose metrics head the output: x, y or z.
        #[arg(long, default_value = "z")]
        axis: String,
        /// Where the record was measured: seat, backrest or feet (sets weightings and factors).
        #[arg(long, default_value = "seat")]
        site: String,
        /// Daily exposure (h) for A(8) and the health guidance caution zone.
        #[arg(long, default_value_t = 8.0)]
        exposure_h: f64,
        #[arg(long)]
        json: bool,
    },
    /// Undamped natural frequencies and damped poles (frequency, damping ratio).
    #[command(after_help = "Example:\n  seatdyn modes case2-0 --json")]
    Modes {
        #[command(flatten)]
        model: ModelArgs,
        #[arg(long)]
        json: bool,
    },
    /// Absorbed power of the occupant: the thesis's tone sum (chapter 4; x0 and z0 applied
    /// independently) or, with --spectrum, the mean power for a random floor motion.
    #[command(
        after_help = "Examples:\n  seatdyn power case3-21 --input displacement:0.005 --json\n  seatdyn power case3-21 --input acceleration:1 --weighted --dampers all\n  seatdyn power case3-21 --spectrum white:0.1 --weighted --axis z"
    )]
    Power {
        #[command(flatten)]
        model: ModelArgs,
        /// Tone amplitude (peak): displacement:METRES (at most 1) or acceleration:M_PER_S2
        /// (at most 1000), the same in x and z, or per axis as acceleration:AX,AZ (e.g.
        /// acceleration:0,1 for vertical only).
        #[arg(long, default_value = "displacement:0.005")]
        input: String,
        /// Weight each damper's power with |W(f)|^2 of its ISO 2631-1 class.
        #[arg(long)]
        weighted: bool,
        /// Tone grid START:STOP:STEP in Hz within [0.01, 10000], at most 100000 points (the
        /// thesis sums f = 1..20 Hz). The tone sum grows with the number of tones; --spectrum
        /// gives a grid-independent mean power.
        #[arg(long, default_value = "1:20:1")]
        freq: String,
        /// Floor axes excited: x, z or both.
        #[arg(long, default_value = "both")]
        axis: String,
        /// Mean absorbed power for a random floor motion instead of the tone sum:
        /// white:S_A (floor acceleration PSD, (m/s2)^2/Hz, on each excited axis),
        /// road:CLASS:KMH (ISO 8608 road, vertical), or a CSV `f_hz,psd_m2_s4_per_hz` of
        /// floor acceleration.
        #[arg(long)]
        spectrum: Option<String>,
        /// Band of the mean-power integral, LOW:HIGH in Hz.
        #[arg(long, default_value = "0.5:80")]
        band: String,
        /// Which dampers count: thesis (the occupant's translational dampers), occupant (all of the occupant's), all, or a comma list of element names.
        #[arg(long, default_value = "thesis")]
        dampers: String,
        /// independent (powers of x0 and z0 add) or coherent:PHASE_DEG (applied together,
        /// phase in [-360, 360]).
        #[arg(long, default_value = "independent")]
        combine: String,
        /// Override an element's weighting class, e.g. --weighting c1.h1=Wd (repeatable).
        #[arg(long = "weighting", value_name = "ELEMENT=CLASS")]
        weightings: Vec<String>,
        #[arg(long)]
        json: bool,
    },
    /// Print M, C, K and f_c (SI units; rows follow the DOFs, f_c columns x0, z0, xd0, zd0).
    #[command(after_help = "Example:\n  seatdyn matrices case3-21 --param K_sv1=4000 --json")]
    Matrices {
        #[command(flatten)]
        model: ModelArgs,
        /// JSON on stdout.
        #[arg(long)]
        json: bool,
    },
}

fn rows(m: &nalgebra::DMatrix<f64>) -> Value {
    Value::Array(
        (0..m.nrows())
            .map(|i| Value::Array((0..m.ncols()).map(|j| json!(m[(i, j)])).collect()))
            .collect(),
    )
}

fn print_matrix(name: &str, m: &nalgebra::DMatrix<f64>, rows_names: &[String], cols: &[String]) {
    println!("{name}:");
    print!("{:>8}", "");
    for c in cols {
        print!("{c:>12}");
    }
    println!();
    for (i, r) in rows_names.iter().enumerate() {
        print!("{r:>8}");
        for j in 0..m.ncols() {
            let v = m[(i, j)];
            if v == 0.0 {
                print!("{:>12}", "0");
            } else {
                print!("{v:>12.5e}");
            }
        }
        println!();
    }
    println!();
}

/// One command, dispatched to its function (or to its module, when that is all it does).
fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Command::Bio {
            model,
            freq,
            json,
            csv,
        } => bio(&model, &freq, json, csv),
        Command::Iso2631 {
            record,
            axis,
            site,
            exposure_h,
            json,
        } => {
            print!(
                "{}",
                iso2631_cmd::run(&iso2631_cmd::Request {
                    path: &record,
                    axis: &axis,
                    site: &site,
                    exposure_h,
                    json,
                })?
            );
            Ok(())
        }
        Command::Models { json } => {
            models_cmd::run(json);
            Ok(())
        }
        Command::Ride {
            model,
            road,
            road_psd,
            speed_kmh,
            duration_s,
            vehicle,
            no_vehicle,
            fore_aft_psd,
            floor_accel,
            exposure_h,
            fs,
            seed,
            json,
        } => ride(
            &model,
            vehicle.as_deref(),
            no_vehicle,
            json,
            &ride_cmd::Request {
                road: &road,
                road_psd: road_psd.as_deref(),
                speed_kmh,
                duration_s,
                seed,
                fs_hz: fs,
                fore_aft_psd: fore_aft_psd.as_deref(),
                floor_accel: floor_accel.as_deref(),
                exposure_h,
            },
        ),
        Command::Report {
            out,
            quiet,
            list_files,
            model: Some(model),
        } => model_report(&out, quiet, list_files, &model),
        Command::Report {
            out,
            quiet,
            list_files,
            model: None,
        } => thesis_report(&out, quiet, list_files),
        Command::Optimize {
            model,
            input,
            unconstrained,
            seed,
            restarts,
            population,
            generations,
            limits,
            vary,
            quiet,
            json,
            extra,
        } => optimize(
            &model,
            &optimize_cmd::Request {
                input: &input,
                unconstrained,
                seed,
                restarts,
                population,
                generations,
                limits: &limits,
                vary: &vary,
                quiet,
                json,
                extra: &extra,
            },
        ),
        Command::Frf {
            model,
            input,
            freq,
            json,
        } => {
            let l = model::load(&model.model, &model.params)?;
            analysis::frf(&l, &input, &freq, json)
        }
        Command::Modes { model, json } => {
            let l = model::load(&model.model, &model.params)?;
            analysis::modes(&l, json)
        }
        Command::Power {
            model,
            input,
            weighted,
            freq,
            axis,
            spectrum,
            band,
            dampers,
            combine,
            weightings,
            json,
        } => power(
            &model,
            &PowerArgs {
                input: &input,
                weighted,
                freq: &freq,
                axis: &axis,
                spectrum: spectrum.as_deref(),
                band: &band,
                dampers: &dampers,
                combine: &combine,
                weightings: &weightings,
                json,
            },
        ),
        Command::Matrices { model, json } => matrices(&model, json),
        Command::Sweep(a) => sweep_cmd::main(&a),
    }
}

/// `seatdyn bio`: text, JSON or CSV.
fn bio(model: &ModelArgs, freq: &str, json: bool, csv: bool) -> Result<(), String> {
    let l = model::load(&model.model, &model.params)?;
    let format = match (json, csv) {
        (true, _) => bio_cmd::Format::Json,
        (_, true) => bio_cmd::Format::Csv,
        _ => bio_cmd::Format::Text,
    };
    print!("{}", bio_cmd::run(&l, freq, format)?);
    if json {
        println!();
    }
    Ok(())
}

/// `seatdyn ride`: the numbers are checked before the model is loaded on its vehicle
/// (none with `--no-vehicle` or a measured floor acceleration).
fn ride(
    model: &ModelArgs,
    vehicle: Option<&str>,
    no_vehicle: bool,
    json: bool,
    req: &ride_cmd::Request,
) -> Result<(), String> {
    validate::ride(req.speed_kmh, req.duration_s, req.fs_hz, req.exposure_h)?;
    let veh = if no_vehicle || req.floor_accel.is_some() {
        None
    } else {
        Some(vehicle.unwrap_or(""))
    };
    let l = model::load_on_vehicle(&model.model, veh, &model.params)?;
    let out = ride_cmd::run(&l, req)?;
    validate::whole(&out)?;
    if json {
        println!("{out}");
    } else {
        print!("{}", ride_text::render(&out));
    }
    Ok(())
}

/// `seatdyn report --model`: one model's report, or its file list.
fn model_report(out: &Path, quiet: bool, list_files: bool, model: &str) -> Result<(), String> {
    let m = report::ModelReport::load(model)?;
    if list_files {
        for f in m.files() {
            println!("{f}");
        }
        return Ok(());
    }
    let target = outdir::prepare(out, &m.files())?;
    match report::run_model(&m, target.dir(), quiet) {
        Ok(_) => target.commit(),
        Err(e) => {
            target.abandon();
            Err(e)
        }
    }
}

/// `seatdyn report`: the thesis report, or its file list.
fn thesis_report(out: &Path, quiet: bool, list_files: bool) -> Result<(), String> {
    if list_files {
        for f in report::expected_files() {
            println!("{f}");
        }
        return Ok(());
    }
    // Checked before the computation; written into a sibling and renamed when whole.
    let target = outdir::prepare(out, &report::expected_files())?;
    match report::run(target.dir(), quiet) {
        Ok(_) => {
            target.commit()?;
            if !quiet {
                eprintln!("report complete, moved into place: {}", out.display());
            }
            Ok(())
        }
        Err(e) => {
            target.abandon();
            Err(e)
        }
    }
}

/// `seatdyn optimize`: the numbers are checked before the model is loaded.
fn optimize(model: &ModelArgs, req: &optimize_cmd::Request) -> Result<(), String> {
    validate::amplitude("--input", req.input)?;
    validate::optimizer(req.population, req.generations, req.restarts)?;
    let l = model::load(&model.model, &model.params)?;
    optimize_cmd::run(&l, req)
}

/// The options of `seatdyn power`, borrowed from the command line.
struct PowerArgs<'a> {
    input: &'a str,
    weighted: bool,
    freq: &'a str,
    axis: &'a str,
    spectrum: Option<&'a str>,
    band: &'a str,
    dampers: &'a str,
    combine: &'a str,
    weightings: &'a [String],
    json: bool,
}

/// `seatdyn power`: the tone sum, or the mean power for a `--spectrum`.
fn power(model: &ModelArgs, a: &PowerArgs) -> Result<(), String> {
    let l = model::load(&model.model, &model.params)?;
    let mut opts =
        analysis::power_options(&l, a.input, a.weighted, a.dampers, a.combine, a.weightings)?;
    power_cmd::select_axis(&mut opts, a.axis)?;
    match a.spectrum {
        Some(s) => power_cmd::mean_power(&l, &opts, s, a.band, a.json),
        None => analysis::power(&l, &opts, a.input, a.freq, a.json),
    }
}

/// `seatdyn matrices`: M, C, K and f_c as JSON or aligned text.
fn matrices(model: &ModelArgs, json: bool) -> Result<(), String> {
    let l = model::load(&model.model, &model.params)?;
    let m = l.desc.matrices(&l.params);
    let dof: Vec<String> = l.desc.dofs.iter().map(|d| d.name.clone()).collect();
    if json {
        let out = json!({
            "model": l.desc.name,
            "dof": dof,
            "inputs": seatdyn_core::INPUTS,
            "M": rows(&m.m),
            "C": rows(&m.c),
            "K": rows(&m.k),
            "f_c": rows(&m.f_c),
        });
        validate::print_json(&out, false)?;
    } else {
        println!(
            "model {} ({} DOF): {}\n",
            l.desc.name,
            dof.len(),
            l.desc.description
        );
        let inputs: Vec<String> = seatdyn_core::INPUTS.iter().map(|s| s.to_string()).collect();
        print_matrix("M [kg, kg m^2]", &m.m, &dof, &dof);
        print_matrix("C [SI]", &m.c, &dof, &dof);
        print_matrix("K [SI]", &m.k, &dof, &dof);
        print_matrix("f_c [SI]", &m.f_c, &dof, &inputs);
    }
    Ok(())
}

fn main() -> ExitCode {
    // A reader that closes the pipe early (`seatdyn … | head`) is not an error.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let p = info.payload();
        let msg = p
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| p.downcast_ref::<&str>().copied())
            .unwrap_or("");
        if msg.contains("Broken pipe") {
            std::process::exit(0);
        }
        default_hook(info);
    }));
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
