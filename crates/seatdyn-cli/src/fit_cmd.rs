//! `seatdyn fit`: identify a model's parameters from target curves. Options, file I/O and
//! rendering only; the fit and the written edit are `seatdyn_app::fit`'s.

use crate::compare_cmd::load_targets;
use crate::ModelArgs;
use seatdyn::fit::solve::Settings;
use seatdyn_app::fit::{Fit, Request};
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// Target curve (repeatable; the residuals of all are summed): iso5982-stht or a CSV
    /// file (as for `seatdyn compare`).
    #[arg(long = "target", value_name = "iso5982-stht|FILE.csv", required = true)]
    targets: Vec<String>,
    /// Weight of each --target, in order (default 1 each).
    #[arg(long = "weight", value_name = "W")]
    weights: Vec<f64>,
    /// Parameter to identify (repeatable), SI bounds LO:HI (default: a decade either side
    /// of its value). Default: every stiffness and damping of the occupant.
    #[arg(long = "vary", value_name = "NAME[=LO:HI]")]
    vary: Vec<String>,
    /// Frequency grid of the built-in curves (a CSV target keeps its own frequencies).
    #[arg(long, default_value = "log:0.5:20:200")]
    freq: String,
    /// Random seed of the global start (same seed, same fit).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Generations of the global start (differential evolution), 0 to 100000; 0 polishes
    /// from the model's values alone.
    #[arg(long, default_value_t = 40)]
    generations: usize,
    /// DE population: 0 (5 × the number of parameters, at least 20) or 4 to 10000.
    #[arg(long, default_value_t = 0)]
    population: usize,
    /// The fit as JSON (docs/json.md, `fit`): parameters with 95 % intervals, correlation, residuals.
    #[arg(long)]
    json: bool,
    /// No progress on stderr (it is shown only when stderr is a terminal).
    #[arg(long)]
    pub(crate) quiet: bool,
    /// Write the fitted model as a model file that `edit:`s the parameters of this one.
    #[arg(long, value_name = "FILE.yaml")]
    write_edit: Option<PathBuf>,
}

fn text(fit: &Fit) -> String {
    let (name, start, f, wall_s) = (&fit.model, &fit.start, &fit.solved, fit.wall_s);
    let mut s = format!(
        "{name}: {} parameters fitted to {} residuals (residual {:.6e}, before {:.6e})\n\
         {:<12} {:>13} {:>13} {:>13} {:>13}  determined\n",
        f.estimates.len(),
        f.residuals,
        f.residual,
        f.residual_before,
        "parameter",
        "start",
        "fitted",
        "95% low",
        "95% high"
    );
    for (e, s0) in f.estimates.iter().zip(start) {
        s += &format!(
            "{:<12} {s0:>13.6e} {:>13.6e} {:>13.6e} {:>13.6e}  {}\n",
            e.name,
            e.value,
            e.ci95[0],
            e.ci95[1],
            if e.determined { "yes" } else { "no" }
        );
    }
    for t in &f.targets {
        s += &format!(
            "target {}: NRMSE {:.4}, peak {:.3} Hz ({:.4}) against {:.3} Hz ({:.4})\n",
            t.name, t.nrmse, t.peak_hz_model, t.peak_model, t.peak_hz_target, t.peak_target
        );
    }
    for w in &f.warnings {
        s += &format!("warning: {w}\n");
    }
    s + &format!(
        "{} curve evaluations ({} Jacobians), {wall_s:.2} s\n",
        f.evaluations, f.jacobians
    )
}

/// Where the written file finds a part: the file on disk by its absolute path, else (a
/// built-in model's embedded part) its repository path, which the loader resolves to the
/// embedded copy when no such file is on disk.
fn relocate(p: &Path) -> String {
    match std::fs::canonicalize(p) {
        Ok(abs) => abs.display().to_string(),
        Err(_) => seatdyn_app::specs::shipped_path(p).unwrap_or_else(|| p.display().to_string()),
    }
}

pub fn main(a: &Args) -> Result<(), String> {
    let l = crate::model::load(&a.model.model, &a.model.params)?;
    let mut targets = Vec::new();
    for t in &a.targets {
        targets.push(load_targets(std::slice::from_ref(t), &a.freq)?);
    }
    let settings = Settings {
        seed: a.seed,
        population: a.population,
        generations: a.generations,
        ..Settings::default()
    };
    let req = Request::new(&l, targets, &a.weights, &a.vary, settings)?;
    crate::progress::phase(
        a.quiet,
        &format!(
            "fit: differential evolution ({} generations) then Levenberg-Marquardt over {} parameters...",
            a.generations,
            req.vars.len()
        ),
    );
    let f = seatdyn_app::fit::run(&l, &req)?;
    if let Some(out) = &a.write_edit {
        let text = seatdyn_app::fit::edit_text(
            &a.model.model,
            &l,
            &f,
            &a.targets,
            &crate::files::read_spec,
            &relocate,
        )?;
        let sources = seatdyn_app::export::sources(&a.model.model, &crate::files::read_spec)?;
        crate::outdir::refuse_sources(out, "--write-edit", &sources)?;
        crate::outdir::write_file(out, "--write-edit", text.as_bytes())?;
    }
    if a.json {
        for w in &f.warnings {
            eprintln!("warning: {w}");
        }
        return crate::validate::print_json(&crate::csv_out::value(&f)?, false);
    }
    print!("{}", text(&f));
    Ok(())
}
