//! `seatdyn compare`: a model's biodynamic curve against measured or published targets,
//! computed by `seatdyn_app::compare`; reading the target files, the text table and the
//! overlay figure are here.

use crate::ModelArgs;
use seatdyn::fit::Target;
use seatdyn::C64;
use seatdyn_app::compare::Comparison;
use seatdyn_report::sections::validation;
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
    /// The comparison as JSON (docs/json.md, `compare`): per target the NRMSE and the peaks.
    #[arg(long)]
    json: bool,
    /// Write the overlay of model and target magnitudes (one panel per target) as SVG.
    #[arg(long, value_name = "FILE.svg")]
    figure: Option<PathBuf>,
}

/// The targets named on the command line: built-in curves on `freq`, files read here and
/// parsed by the app.
pub fn load_targets(names: &[String], freq: &str) -> Result<Vec<Target>, String> {
    Ok(seatdyn_app::compare::targets(names, freq, &read_target)?)
}

/// A `--target` file's text (`None`: no such file), bounded in size.
fn read_target(n: &str) -> std::io::Result<Option<String>> {
    let path = std::path::Path::new(n);
    if !path.exists() {
        return Ok(None);
    }
    crate::files::read_bounded(path, crate::files::MAX_CSV_BYTES).map(Some)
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
    let out = seatdyn_app::compare::run(&l, targets)?;
    if let Some(path) = &a.figure {
        let curves: Vec<_> = out
            .against
            .iter()
            .zip(&out.compared)
            .map(|(t, c)| (t, c.model.as_slice()))
            .collect();
        crate::outdir::write_file(path, "--figure", overlay(&out.model, &curves).as_bytes())?;
    }
    if a.json {
        return crate::validate::print_json(&crate::csv_out::value(&out)?, false);
    }
    let rows: Vec<_> = out.against.iter().zip(&out.targets).collect();
    print!(
        "{}: against the targets\n{}",
        out.model,
        comparison_text(&rows)
    );
    Ok(())
}
