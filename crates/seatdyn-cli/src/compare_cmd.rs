//! `seatdyn compare`: a model's biodynamic curve against measured or published targets —
//! the error measures of `seatdyn::fit::measures` and an overlay figure. Reading the
//! target files is here; parsing and every computation are in `seatdyn::fit`.

use crate::ModelArgs;
use seatdyn::fit::measures::{compare, Compared, Comparison};
use seatdyn::fit::{reference, target_csv, Target};
use seatdyn::C64;
use seatdyn_report::sections::validation;
use serde_json::{json, Value};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    /// Target curve (repeatable): iso5982-stht (ISO 5982:2001 Annex C seat-to-head
    /// transmissibility) or a CSV `freq_hz,<stem>_re,<stem>_im` (or `<stem>_mag`
    /// [+ `<stem>_phase_deg`], optional `<stem>_sd`), stem one of apparent_mass_kg,
    /// impedance_n_s_m, stht_zz, stht_xz, transmissibility.
    #[arg(long = "target", value_name = "iso5982-stht|FILE.csv", required = true)]
    pub targets: Vec<String>,
    /// Frequency grid of the built-in curves (a CSV target keeps its own frequencies).
    #[arg(long, default_value = "log:0.5:20:200")]
    pub freq: String,
    #[arg(long)]
    json: bool,
    /// Write the overlay of model and target magnitudes (one panel per target) as SVG.
    #[arg(long, value_name = "FILE.svg")]
    figure: Option<PathBuf>,
}

/// The targets named on the command line: built-in curves on `freq`, files read and parsed.
pub fn load_targets(names: &[String], freq: &str) -> Result<Vec<Target>, String> {
    let grid = seatdyn_app::grid::parse("--freq", freq)?;
    let mut out = Vec::new();
    for n in names {
        if let Some(t) = reference::builtin(n, &grid).map_err(String::from)? {
            out.push(t);
            continue;
        }
        let path = std::path::Path::new(n);
        if !path.exists() {
            return Err(format!(
                "--target `{n}`: neither a built-in curve ({}) nor a file",
                reference::BUILTIN.join(", ")
            ));
        }
        let text = crate::files::read_bounded(path, crate::files::MAX_CSV_BYTES)
            .map_err(|e| format!("--target {n}: {e}"))?;
        out.extend(target_csv::parse(n, &text)?);
    }
    Ok(out)
}

/// One comparison as JSON (the contract's keys, then the other measures).
pub fn comparison_json(c: &Comparison) -> Value {
    let mut v = json!({
        "name": c.name,
        "nrmse": c.nrmse,
        "nrmse_magnitude": c.nrmse_magnitude,
        "peak_hz_model": c.peak_hz_model,
        "peak_hz_target": c.peak_hz_target,
        "peak_model": c.peak_model,
        "peak_target": c.peak_target,
    });
    if let Some(x) = c.nrmse_complex {
        v["nrmse_complex"] = json!(x);
    }
    v
}

/// The comparison table as text.
pub fn comparison_text(rows: &[(&Target, &Comparison)]) -> String {
    let mut s = format!(
        "{:<28} {:>9} {:>9} {:>9} {:>11} {:>11} {:>10} {:>10}\n",
        "target",
        "NRMSE",
        "|.| NRMSE",
        "cplx",
        "peak model",
        "peak target",
        "|H| model",
        "|H| target"
    );
    for (t, c) in rows {
        let unit = match t.quantity.unit() {
            "" => String::new(),
            u => format!(" {u}"),
        };
        s += &format!(
            "{:<28} {:>9.4} {:>9.4} {:>9} {:>8.3} Hz {:>8.3} Hz {:>10.4} {:>10.4}{unit}\n",
            c.name,
            c.nrmse,
            c.nrmse_magnitude,
            c.nrmse_complex
                .map_or("-".to_string(), |x| format!("{x:.4}")),
            c.peak_hz_model,
            c.peak_hz_target,
            c.peak_model,
            c.peak_target,
        );
    }
    s
}

/// One overlay panel per target: the target's magnitude and the model's.
pub fn overlay(model: &str, curves: &[(&Target, &[C64])]) -> String {
    let panels: Vec<String> = curves
        .iter()
        .map(|(t, m)| {
            validation::overlay_svg(
                &format!("{model} against {}", t.name),
                t,
                &[(model.to_string(), m.to_vec())],
            )
        })
        .collect();
    validation::stacked(&panels)
}

pub fn main(a: &Args) -> Result<(), String> {
    let targets = load_targets(&a.targets, &a.freq)?;
    let l = crate::model::load(&a.model.model, &a.model.params)?;
    let out: Vec<Compared> = compare(&l.desc, &l.params, &targets).map_err(String::from)?;
    if let Some(path) = &a.figure {
        let curves: Vec<_> = targets
            .iter()
            .zip(&out)
            .map(|(t, c)| (t, c.model.as_slice()))
            .collect();
        std::fs::write(path, overlay(&l.desc.name, &curves))
            .map_err(|e| format!("--figure {}: {e}", path.display()))?;
    }
    if a.json {
        let v = json!({
            "model": l.desc.name,
            "targets": out.iter().map(|c| comparison_json(&c.comparison)).collect::<Vec<_>>(),
        });
        return crate::validate::print_json(&v, false);
    }
    let rows: Vec<_> = targets
        .iter()
        .zip(out.iter().map(|c| &c.comparison))
        .collect();
    print!(
        "{}: against the targets\n{}",
        l.desc.name,
        comparison_text(&rows)
    );
    Ok(())
}
