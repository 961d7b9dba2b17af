//! `seatdyn`: vibration of a seated driver on a seat, from the command line.
// `!(x > 0.0)` is deliberate: NaN must be rejected.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

mod analysis;
mod args;
mod bio_cmd;
mod compare_cmd;
mod csv_out;
mod export_cmd;
mod files;
mod fit_cmd;
mod frf_cmd;
mod iso2631_cmd;
mod matrices_cmd;
mod model;
mod models_cmd;
mod optimize_cmd;
mod outdir;
mod pareto_cmd;
mod power_cmd;
mod progress;
mod report;
mod ride_cmd;
mod ride_text;
mod robust_cmd;
mod seat_test_cmd;
mod simulate_cmd;
mod statics_cmd;
mod stdout;
mod sweep_cmd;
mod tf_cmd;
mod validate;

pub(crate) use args::ModelArgs;
use args::{Cli, Command};
use clap::Parser;
use std::path::Path;
use std::process::ExitCode;

/// Whether the command was given `--quiet` (no progress on stderr, also while loading).
fn quiet(c: &Command) -> bool {
    match c {
        Command::Report { quiet, .. } | Command::Optimize { quiet, .. } => *quiet,
        Command::Ride(a) => a.quiet,
        Command::Sweep(a) => a.quiet,
        Command::Fit(a) => a.quiet,
        Command::Simulate(a) => a.quiet,
        _ => false,
    }
}

/// One command, dispatched to its function (or to its module, when that is all it does).
fn run(cli: Cli) -> Result<(), String> {
    model::set_gravity(cli.gravity);
    progress::set_quiet(quiet(&cli.command));
    // A record or the model list has no model to load under gravity: refused, not ignored.
    if cli.gravity
        && matches!(
            cli.command,
            Command::Iso2631 { .. } | Command::Models { .. }
        )
    {
        return Err(
            "--gravity applies to commands that load a model; iso2631 and models load none".into(),
        );
    }
    match cli.command {
        Command::Ride(a) => ride_cmd::main(&a),
        Command::Power(a) => power_cmd::main(&a),
        Command::Optimize {
            model,
            drive,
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
            &drive,
            &optimize_cmd::Request {
                input: "",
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
        other => run_simple(other),
    }
}

/// The commands whose options pass straight through (`run` takes the ones with many).
fn run_simple(command: Command) -> Result<(), String> {
    match command {
        Command::Statics { model, json } => statics_cmd::run(&model.model, &model.params, json),
        Command::Simulate(a) => {
            print!("{}", simulate_cmd::run(&a)?);
            Ok(())
        }
        Command::SeatTest(a) => {
            print!("{}", seat_test_cmd::run(&a)?);
            Ok(())
        }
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
            csv,
        } => {
            print!(
                "{}",
                iso2631_cmd::run(&iso2631_cmd::Request {
                    path: &record,
                    axis: &axis,
                    site: &site,
                    exposure_h,
                    json,
                    csv,
                })?
            );
            Ok(())
        }
        Command::Models { json, csv } => models_cmd::run(json, csv),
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
        Command::Frf(a) => frf_cmd::main(&a),
        Command::Modes {
            model,
            json,
            csv,
            damped,
        } => {
            let l = model::load(&model.model, &model.params)?;
            analysis::modes(&l, csv_out::Out::from_flags(json, csv), damped)
        }
        Command::Matrices { model, json } => matrices_cmd::run(&model, json),
        Command::Export { model, format, out } => {
            export_cmd::run(&model.model, &model.params, &format, &out)
                .map(|paths| paths.iter().for_each(|p| println!("{}", p.display())))
        }
        Command::Tf(a) => tf_cmd::main(&a),
        Command::Compare(a) => compare_cmd::main(&a),
        Command::Fit(a) => fit_cmd::main(&a),
        Command::Sweep(a) => sweep_cmd::main(&a),
        Command::Ride(_) | Command::Optimize { .. } | Command::Power(_) => {
            Err("internal error: this command is dispatched by `run`".into())
        }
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
fn optimize(
    model: &ModelArgs,
    drive: &args::ExcitationArgs,
    req: &optimize_cmd::Request,
) -> Result<(), String> {
    let mut notes = Vec::new();
    let input = seatdyn_app::options::tone_and_limits(
        "optimize",
        &drive.input,
        &drive.excitation,
        req.limits,
        &mut notes,
    );
    let e = req.extra;
    let also =
        seatdyn_app::options::also(&e.also_excitation, &e.also_input, &e.also_road, &mut notes);
    args::print_notes(&notes);
    let (input, (also_input, also_road)) = (input?, also?);
    let extra = optimize_cmd::Extra {
        also_excitation: Vec::new(),
        also_input,
        also_road,
        ..e.clone()
    };
    let req = &optimize_cmd::Request {
        input: &input,
        extra: &extra,
        ..*req
    };
    validate::optimizer(req.population, req.generations, req.restarts)?;
    let l = model::load(&model.model, &model.params)?;
    optimize_cmd::run(&l, req)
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
