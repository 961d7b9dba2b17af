//! `seatdyn fit`: identify a model's parameters from target curves. Options, file I/O and
//! rendering only; the fit is `seatdyn::fit::solve::fit`, the written edit
//! `seatdyn_spec::write_edit`.

use crate::compare_cmd::{comparison_json, load_targets};
use crate::ModelArgs;
use seatdyn::design::Variable;
use seatdyn::fit::solve::{default_variables, fit, Fit, Settings, Weighted};
use seatdyn_core::ModelDescription;
use serde_json::{json, Value};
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
    #[arg(long)]
    json: bool,
    /// No progress on stderr (it is shown only when stderr is a terminal).
    #[arg(long)]
    pub(crate) quiet: bool,
    /// Write the fitted model as a model file that `edit:`s the parameters of this one.
    #[arg(long, value_name = "FILE.yaml")]
    write_edit: Option<PathBuf>,
}

/// `--vary NAME[=LO:HI]`: bounds in SI, or a decade either side of the current value.
fn variables(desc: &ModelDescription, p: &[f64], vary: &[String]) -> Result<Vec<Variable>, String> {
    if vary.is_empty() {
        return Ok(default_variables(desc, p));
    }
    vary.iter()
        .map(|s| {
            let (name, range) = match s.split_once('=') {
                Some((n, r)) => (n.trim(), Some(r)),
                None => (s.trim(), None),
            };
            let i = desc.param_index(name).ok_or_else(|| {
                format!("--vary: model `{}` has no parameter `{name}`", desc.name)
            })?;
            let (lower, upper) = match range {
                Some(r) => {
                    let (lo, hi) = r
                        .split_once(':')
                        .ok_or_else(|| format!("--vary {s}: expected NAME=LO:HI"))?;
                    let num = |t: &str| {
                        t.trim()
                            .parse::<f64>()
                            .map_err(|_| format!("--vary {s}: `{t}` is not a number"))
                    };
                    (num(lo)?, num(hi)?)
                }
                None if p[i] > 0.0 => (p[i] / 10.0, p[i] * 10.0),
                None => {
                    return Err(format!(
                        "--vary {name}: its value is {}; give bounds as {name}=LO:HI",
                        p[i]
                    ))
                }
            };
            Ok(Variable {
                param: name.to_string(),
                lower,
                upper,
            })
        })
        .collect()
}

fn check(a: &Args) -> Result<(), String> {
    if !a.weights.is_empty() && a.weights.len() != a.targets.len() {
        return Err(format!(
            "--weight: {} weights for {} targets; give one per --target, or none",
            a.weights.len(),
            a.targets.len()
        ));
    }
    if let Some(w) = a.weights.iter().find(|w| !(**w > 0.0 && w.is_finite())) {
        return Err(format!(
            "--weight {w}: a weight must be positive and finite"
        ));
    }
    crate::validate::optimizer(a.population, a.generations.max(1), 1)?;
    Ok(())
}

fn to_json(name: &str, f: &Fit, wall_s: f64) -> Value {
    let params: serde_json::Map<String, Value> = f
        .estimates
        .iter()
        .map(|e| (e.name.clone(), json!(e.value)))
        .collect();
    let ci: serde_json::Map<String, Value> = f
        .estimates
        .iter()
        .map(|e| (e.name.clone(), json!(e.ci95)))
        .collect();
    json!({
        "model": name,
        "names": f.estimates.iter().map(|e| &e.name).collect::<Vec<_>>(),
        "params": params,
        "ci95": ci,
        "correlation": f.correlation,
        "undetermined": f.estimates.iter().filter(|e| !e.determined).map(|e| &e.name).collect::<Vec<_>>(),
        "residual": f.residual,
        "residual_before": f.residual_before,
        "dof": f.dof,
        "targets": f.targets.iter().map(comparison_json).collect::<Vec<_>>(),
        "warnings": f.warnings,
        "evaluations": f.evaluations,
        "jacobians": f.jacobians,
        "wall_s": wall_s,
    })
}

fn text(name: &str, start: &[f64], f: &Fit, wall_s: f64) -> String {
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

fn write_edit(
    out: &Path,
    model: &str,
    l: &crate::model::Loaded,
    f: &Fit,
    targets: &[String],
) -> Result<(), String> {
    let desc = &l.desc;
    let path = PathBuf::from(seatdyn_app::specs::path_of(model));
    let read = seatdyn_app::specs::for_model(model, &crate::files::read_spec);
    // The fitted values, and the --param overrides the fit ran with.
    let values: Vec<_> = desc
        .params
        .iter()
        .zip(&l.params)
        .filter_map(|(p, &v0)| {
            let fitted = f
                .estimates
                .iter()
                .find(|e| e.name == p.name)
                .map(|e| e.value);
            let value = fitted.or((v0 != p.default).then_some(v0))?;
            Some(seatdyn_spec::write_edit::NewValue {
                name: p.name.clone(),
                part: p.part.clone(),
                value,
                unit: p.role.si_unit().to_string(),
            })
        })
        .collect();
    let name = format!("{}-fit", desc.name);
    let header = format!(
        "{} with {} fitted to {} by `seatdyn fit` (residual {:e}).\nPart files of a built-in model are named by their repository path: seatdyn reads its\nembedded copy when no such file is on disk.",
        desc.name,
        values.iter().map(|v| v.name.as_str()).collect::<Vec<_>>().join(", "),
        targets.join(", "),
        f.residual
    );
    let text =
        seatdyn_spec::write_edit::parameter_edit(&path, &*read, &relocate, &name, &header, &values)
            .map_err(|e| e.to_string())?;
    std::fs::write(out, text).map_err(|e| format!("--write-edit {}: {e}", out.display()))
}

pub fn main(a: &Args) -> Result<(), String> {
    check(a)?;
    let l = crate::model::load(&a.model.model, &a.model.params)?;
    let mut targets = Vec::new();
    for (k, t) in a.targets.iter().enumerate() {
        let weight = a.weights.get(k).copied().unwrap_or(1.0);
        for target in load_targets(std::slice::from_ref(t), &a.freq)? {
            targets.push(Weighted { target, weight });
        }
    }
    let vars = variables(&l.desc, &l.params, &a.vary)?;
    let start: Vec<f64> = vars
        .iter()
        .map(|v| l.params[l.desc.param_index(&v.param).expect("checked")])
        .collect();
    let settings = Settings {
        seed: a.seed,
        population: a.population,
        generations: a.generations,
        ..Settings::default()
    };
    crate::progress::phase(
        a.quiet,
        &format!(
            "fit: differential evolution ({} generations) then Levenberg-Marquardt over {} parameters...",
            a.generations,
            vars.len()
        ),
    );
    let t0 = std::time::Instant::now();
    let f = fit(&l.desc, &l.params, &targets, &vars, &settings).map_err(String::from)?;
    let wall_s = t0.elapsed().as_secs_f64();
    if let Some(out) = &a.write_edit {
        write_edit(out, &a.model.model, &l, &f, &a.targets)?;
    }
    if a.json {
        for w in &f.warnings {
            eprintln!("warning: {w}");
        }
        return crate::validate::print_json(&to_json(&l.desc.name, &f, wall_s), false);
    }
    print!("{}", text(&l.desc.name, &start, &f, wall_s));
    Ok(())
}
