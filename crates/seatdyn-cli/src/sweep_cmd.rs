//! `seatdyn sweep`: its clap options, where every design's CSV row goes (stdout with
//! `--csv`, a file written whole with `--out FILE`) and the summary; the plan, the
//! evaluations and every number are `seatdyn_app::sweep`'s.

use seatdyn_app::sweep;
use std::io::Write as _;

/// `seatdyn sweep`'s options.
#[derive(clap::Args)]
pub struct Args {
    /// Built-in model name (`seatdyn models` lists them) or a model spec file.
    model: String,
    /// Override a parameter, SI units (repeatable), e.g. --param K_cv1=15000.
    #[arg(long = "param", value_name = "NAME=VALUE")]
    params: Vec<String>,
    /// The tone amplitude, as for `seatdyn power`: --excitation displacement:M (default
    /// displacement:0.005), acceleration:M_S2 or acceleration:AX,AZ.
    #[command(flatten)]
    drive: crate::args::ExcitationArgs,
    /// Weight each damper's power with |W(f)|^2 of its ISO 2631-1 class.
    #[arg(long)]
    weighted: bool,
    /// Tone grid START:STOP:STEP in Hz (the thesis sums f = 1..20 Hz).
    #[arg(long, default_value = "1:20:1")]
    freq: String,
    /// Design variable NAME=LOWER:UPPER (SI, sampled log-uniformly) or, for a grid,
    /// NAME=LOWER:UPPER:LEVELS (repeatable; default: the spec's `design:` variables).
    #[arg(long = "vary", value_name = "NAME=LO:HI[:N]")]
    vary: Vec<String>,
    /// Number of designs (lhs, sobol; for a grid without LEVELS, the levels per variable
    /// are floor(N^(1/d)), at least 2), 1 to 2^32.
    #[arg(long, default_value_t = 10000)]
    samples: u64,
    /// lhs (seeded Latin hypercube), sobol (unscrambled, Joe & Kuo) or grid (default: lhs,
    /// or grid when a --vary gives LEVELS).
    #[arg(long)]
    design: Option<String>,
    /// Seed of the Latin hypercube (same seed, same designs).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Skip the sag and travel limits: only the power is computed (about twice as fast), and
    /// the best design is the lowest power whether or not the seat could be built. By
    /// default each design's static sag and peak travel are checked against the spec's
    /// limits and the best design is the best one meeting them.
    #[arg(long)]
    unconstrained: bool,
    /// Deprecated: the sweep is constrained by default (accepted, no effect).
    #[arg(long, hide = true, conflicts_with = "unconstrained")]
    constrained: bool,
    /// Change a limit, in metres: ELEMENT:static_m=M (the sag under gravity) or
    /// ELEMENT:travel_m=M (0 removes it; repeatable; the old ELEMENT:static=MM is deprecated).
    #[arg(long = "limit", value_name = "ELEMENT:KIND_M=M")]
    limits: Vec<String>,
    /// What is evaluated: power (the tone-sum absorbed power of `seatdyn power`).
    #[arg(long, default_value = "power")]
    objective: String,
    /// Worker threads (0: every core).
    #[arg(long, default_value_t = 0)]
    threads: usize,
    /// Print every design and its figures as CSV on stdout, in design order (the summary
    /// goes to stderr). `--csv FILE` is the old spelling of `--out FILE` (deprecated).
    #[arg(long, value_name = "FILE", num_args = 0..=1)]
    csv: Option<Option<String>>,
    /// Write every design and its figures to this CSV file, in design order (written whole
    /// or not at all: an interrupted sweep leaves an old FILE as it was).
    #[arg(long, value_name = "FILE")]
    out: Option<String>,
    /// No progress on stderr.
    #[arg(long)]
    pub(crate) quiet: bool,
    /// The summary as JSON (docs/json.md, `sweep`): designs, constrained, feasible, best design.
    #[arg(long)]
    json: bool,
}

/// Where every design goes.
enum Rows<'a> {
    None,
    Stdout,
    /// A file, and the option that named it (for its errors).
    File(&'a str, &'static str),
}

/// `--csv`, `--csv FILE` (deprecated) and `--out FILE`.
fn rows(a: &Args) -> Result<Rows<'_>, String> {
    match (&a.csv, &a.out) {
        (Some(_), Some(_)) => Err(
            "--csv prints every design on stdout and --out FILE writes them to FILE: give one"
                .into(),
        ),
        (Some(Some(path)), None) => {
            eprintln!("note: `--csv FILE` is deprecated; write `--out {path}`");
            Ok(Rows::File(path, "--csv"))
        }
        (Some(None), None) if a.json => {
            Err("--csv prints every design as CSV on stdout, --json prints the summary: give one (or --out FILE --json)".into())
        }
        (Some(None), None) => Ok(Rows::Stdout),
        (None, Some(path)) => Ok(Rows::File(path, "--out")),
        (None, None) => Ok(Rows::None),
    }
}

/// Loads the model, runs the sweep (`seatdyn_app::sweep`) and shows it.
pub fn main(a: &Args) -> Result<(), String> {
    let rows = rows(a)?;
    let mut notes = Vec::new();
    let input = seatdyn_app::options::tone_and_limits(
        "sweep",
        &a.drive.input,
        &a.drive.excitation,
        &a.limits,
        &mut notes,
    );
    crate::args::print_notes(&notes);
    let input = input?;
    let l = crate::model::load(&a.model, &a.params)?;
    let req = sweep::Request {
        input,
        weighted: a.weighted,
        freq: a.freq.clone(),
        vary: a.vary.clone(),
        samples: a.samples,
        design: a.design.clone(),
        seed: a.seed,
        unconstrained: a.unconstrained,
        limits: a.limits.clone(),
        objective: a.objective.clone(),
        threads: a.threads,
        csv: match rows {
            Rows::File(path, _) => Some(path.to_string()),
            _ => None,
        },
    };
    let p = sweep::prepare(&l, &req)?;
    let header = format!("{}\n", p.csv_header());
    let mut file = match rows {
        // Streamed into a partial file renamed over FILE only when the sweep is complete:
        // an interrupt leaves the old CSV whole.
        Rows::File(path, option) => {
            let mut w = crate::outdir::AtomicFile::create(path.as_ref(), option)?;
            w.write(header.as_bytes())?;
            Some(w)
        }
        Rows::Stdout => {
            print!("{header}");
            None
        }
        Rows::None => None,
    };
    let to_stdout = matches!(rows, Rows::Stdout);
    let mut write_err = None;
    let mut stdout = std::io::stdout().lock();
    let out = sweep::run(
        &l,
        &req,
        &p,
        !matches!(rows, Rows::None),
        &mut |text, done, total| {
            if write_err.is_none() {
                let r = match file.as_mut() {
                    Some(w) => w.write(text.as_bytes()),
                    None if to_stdout => stdout
                        .write_all(text.as_bytes())
                        .map_err(|e| format!("stdout: {e}")),
                    None => Ok(()),
                };
                write_err = r.err();
            }
            if !a.quiet && (done * 10 / total) > ((done - 1) * 10 / total) {
                eprintln!("{} %", done * 100 / total);
            }
        },
    )?;
    if let Some(e) = write_err {
        return Err(e);
    }
    drop(stdout);
    if let Some(w) = file {
        w.commit()?;
    }
    let v = serde_json::to_value(&out).map_err(|e| e.to_string())?;
    crate::validate::whole(&v)?;
    if a.json {
        println!("{v}");
    } else if to_stdout {
        // stdout holds the CSV: the summary goes beside the progress.
        if !a.quiet {
            eprint!("{}", text(&out));
        }
    } else {
        print!("{}", text(&out));
    }
    Ok(())
}

/// The text summary.
fn text(out: &sweep::Sweep) -> String {
    use std::fmt::Write as _;
    let mut s = String::new();
    if let Some(note) = out.linearised_about {
        let _ = writeln!(s, "note: {note}");
    }
    let limits = match out.feasible {
        Some(n) => format!("{n} within the sag and travel limits"),
        None => "unconstrained: sag and travel not checked".into(),
    };
    let _ = writeln!(
        s,
        "{}: {} designs ({}, {}) in {:.3} s, {:.0} designs/s; {limits}",
        out.model,
        out.evaluations,
        out.design,
        if out.weighted {
            "weighted power"
        } else {
            "unweighted power"
        },
        out.wall_s,
        out.designs_per_s,
    );
    let best = &out.best;
    let _ = writeln!(
        s,
        "best design #{}: {:.6} W{}",
        best.index,
        best.objective_w,
        match best.feasible {
            Some(false) => " (NO design meets the limits: least violating shown)",
            _ => "",
        }
    );
    for (k, v) in best.params.iter() {
        let _ = writeln!(s, "  {k:<10} {v:>14.6}");
    }
    if let Some(p) = &out.csv {
        let _ = writeln!(s, "every design: {p}");
    }
    s
}
