//! `seatdyn`: vibration of a seated driver on a seat, from the command line.
// `!(x > 0.0)` is deliberate: NaN must be rejected.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod analysis;
mod model;
mod optimize_cmd;
mod report;
mod ride_cmd;
mod specs;

use clap::{Parser, Subcommand};
use serde_json::{json, Value};
use std::process::ExitCode;

const ABOUT: &str =
    "How much vibration reaches each part of a seated driver, how much power the body absorbs, \
and which seat stiffness and damping minimise it (Kumbhar 2013, corrected).";

const EXAMPLES: &str = "Examples:
  seatdyn report --out report            # every table and figure of thesis chapters 3-5
  seatdyn matrices case3-21 --json
  seatdyn frf case3-21 --input z0 --freq 0.5:20:0.5 --json
  seatdyn modes case2-0
  seatdyn power case3-21 --input acceleration:1 --weighted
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
    /// Built-in model (case1-21, case2-21, case3-21, case1-0, case2-0, case3-0) or a model spec file.
    model: String,
    /// Override a parameter, SI units (repeatable), e.g. --param K_cv1=15000.
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
}

#[derive(Subcommand)]
enum Command {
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
        /// Vehicle speed (km/h).
        #[arg(long, default_value_t = 60.0)]
        speed_kmh: f64,
        /// Simulated duration (s) for the time-domain metrics (VDV, MTVV, crest factor).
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
        /// Daily exposure (h) for A(8), daily VDV and absorbed energy.
        #[arg(long, default_value_t = 8.0)]
        exposure_h: f64,
        /// Time-domain sample rate (Hz).
        #[arg(long, default_value_t = 1000.0)]
        fs: f64,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        #[arg(long)]
        json: bool,
    },
    /// Every table and figure of thesis chapters 3-5 on the built-in models: HTML report,
    /// figures as SVG, PNG and CSV (PNG only in builds with the default `png` feature).
    #[command(
        after_help = "Examples:\n  seatdyn report --out report && xdg-open report/index.html\n  seatdyn report --list-files    # every file the report writes, one path per line\n\nBuilt with --no-default-features (no `png` feature), the report writes SVG, CSV and HTML only."
    )]
    Report {
        /// Output folder (created if missing).
        #[arg(long, default_value = "report")]
        out: std::path::PathBuf,
        /// No progress on stderr.
        #[arg(long)]
        quiet: bool,
        /// Print every file the report writes (relative to --out, one per line) and exit.
        #[arg(long)]
        list_files: bool,
    },
    /// Seat stiffness and damping minimising the weighted absorbed power (thesis ch. 5),
    /// within sag and travel limits unless --unconstrained.
    #[command(
        after_help = "Examples:\n  seatdyn optimize case3-21 --input acceleration:1 --json\n  seatdyn optimize case2-21 --input displacement:0.005 --unconstrained --seed 7\n  seatdyn optimize case3-21 --limit suspension.sv1:static=60 --vary K_sv1=2000:20000"
    )]
    Optimize {
        #[command(flatten)]
        model: ModelArgs,
        /// displacement:METRES or acceleration:M_PER_S2.
        #[arg(long, default_value = "displacement:0.005")]
        input: String,
        /// Bounds only (the thesis's problem): no sag or travel limits.
        #[arg(long)]
        unconstrained: bool,
        /// Random seed (same seed, same result, bit for bit).
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Independent runs with seeds SEED, SEED+1, …; the best feasible one is reported.
        #[arg(long, default_value_t = 1)]
        restarts: u64,
        /// DE population (0: 8 × the number of variables, at least 24).
        #[arg(long, default_value_t = 0)]
        population: usize,
        /// Maximum DE generations.
        #[arg(long, default_value_t = 300)]
        generations: usize,
        /// Change a limit: ELEMENT:static=MM or ELEMENT:travel=MM (0 removes it; repeatable).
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
    },
    /// Frequency response of every DOF to unit floor displacement (complex, m/m).
    #[command(after_help = "Example:\n  seatdyn frf case3-21 --input z0 --freq 0.5:20:0.5 --json")]
    Frf {
        #[command(flatten)]
        model: ModelArgs,
        /// Input: x0 (fore-aft floor motion) or z0 (vertical).
        #[arg(long, default_value = "z0")]
        input: String,
        /// Frequency grid START:STOP:STEP in Hz.
        #[arg(long, default_value = "0.5:20:0.5")]
        freq: String,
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
    /// Absorbed power of the body (thesis chapter 4), x0 and z0 applied independently.
    #[command(
        after_help = "Examples:\n  seatdyn power case3-21 --input displacement:0.005 --json\n  seatdyn power case3-21 --input acceleration:1 --weighted --dampers all"
    )]
    Power {
        #[command(flatten)]
        model: ModelArgs,
        /// displacement:METRES or acceleration:M_PER_S2 (same amplitude in x and z).
        #[arg(long, default_value = "displacement:0.005")]
        input: String,
        /// Weight each damper's power with |W(f)|^2 of its ISO 2631-1 class.
        #[arg(long)]
        weighted: bool,
        /// Frequency grid START:STOP:STEP in Hz (the thesis sums f = 1..20 Hz).
        #[arg(long, default_value = "1:20:1")]
        freq: String,
        /// Which dampers count: thesis (human translational), human, all.
        #[arg(long, default_value = "thesis")]
        dampers: String,
        /// independent (powers of x0 and z0 add) or coherent:PHASE_DEG (applied together).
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

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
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
        } => {
            let veh = if no_vehicle || floor_accel.is_some() {
                None
            } else {
                Some(vehicle.as_deref().unwrap_or(""))
            };
            let l = model::load_on_vehicle(&model.model, veh, &model.params)?;
            let out = ride_cmd::run(
                &l,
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
            )?;
            if json {
                println!("{out}");
            } else {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&out).map_err(|e| e.to_string())?
                );
            }
            Ok(())
        }
        Command::Report {
            out,
            quiet,
            list_files,
        } => {
            if list_files {
                for f in report::expected_files() {
                    println!("{f}");
                }
                return Ok(());
            }
            report::run(&out, quiet).map(|_| ())
        }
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
        } => {
            let l = model::load(&model.model, &model.params)?;
            optimize_cmd::run(
                &l,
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
                },
            )
        }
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
            dampers,
            combine,
            weightings,
            json,
        } => {
            let l = model::load(&model.model, &model.params)?;
            let opts =
                analysis::power_options(&l, &input, weighted, &dampers, &combine, &weightings)?;
            analysis::power(&l, &opts, &freq, json)
        }
        Command::Matrices { model, json } => {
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
                println!("{out}");
            } else {
                println!(
                    "model {} ({} DOF): {}\n",
                    l.desc.name,
                    dof.len(),
                    l.desc.description
                );
                let inputs: Vec<String> =
                    seatdyn_core::INPUTS.iter().map(|s| s.to_string()).collect();
                print_matrix("M [kg, kg m^2]", &m.m, &dof, &dof);
                print_matrix("C [SI]", &m.c, &dof, &dof);
                print_matrix("K [SI]", &m.k, &dof, &dof);
                print_matrix("f_c [SI]", &m.f_c, &dof, &inputs);
            }
            Ok(())
        }
    }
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
