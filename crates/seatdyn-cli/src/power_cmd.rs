//! `seatdyn power`: its options, the files its excitation names read here, the tone sum or
//! the mean power computed by `seatdyn_app::power`, and their rendering.

use crate::args::{ExcitationArgs, GRAMMAR};
use crate::csv_out::Out;
use crate::ModelArgs;
use seatdyn_app::power::{drive, mean};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: ModelArgs,
    #[command(flatten)]
    drive: ExcitationArgs,
    /// Weight each damper's power with |W(f)|^2 of its ISO 2631-1 class.
    #[arg(long)]
    weighted: bool,
    /// Tone grid in Hz within [0.01, 10000], at most 100000 points: START:STOP:STEP,
    /// log:START:STOP:N or F1,F2,... (the thesis sums f = 1..20 Hz). The tone sum grows with
    /// the number of tones; a random --excitation gives a grid-independent mean power.
    #[arg(long, default_value = "1:20:1")]
    freq: String,
    /// Deprecated: --input x0, z0 or x0,z0.
    #[arg(long, hide = true)]
    axis: Option<String>,
    /// Deprecated: --excitation white:S | road:CLASS:KMH | psd:FILE | NAME=SPEC (repeated).
    #[arg(long, hide = true)]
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
    /// The absorbed power as JSON (docs/json.md, `power`): total, per damper, body and tone.
    #[arg(long, conflicts_with = "csv")]
    json: bool,
    /// CSV: per tone freq_hz, total_w and each damper's <damper>_w; with a random
    /// excitation, damper, body, mean_power_w.
    #[arg(long)]
    csv: bool,
}

/// The help after the options: examples, then the excitation grammar.
pub fn after_help() -> String {
    format!(
        "Examples:
  seatdyn power case3-21 --excitation displacement:0.005 --json
  seatdyn power case3-21 --excitation acceleration:1 --weighted --freq log:0.5:80:100 --csv
  seatdyn power case3-21 --excitation acceleration:1 --weighted --dampers all
  seatdyn power case3-21 --excitation white:0.1 --weighted --input z0
  seatdyn power case3-21 --excitation road:C:60 --weighted
  seatdyn power case3-21 --excitation psd:floor-psd.csv
  seatdyn power model-spec/examples/half-car-seat.yaml --excitation z_front=white:0.1 --excitation z_rear=white:0.1
  seatdyn power model-spec/examples/half-car-seat.yaml --input z_front,z_rear --excitation white:0.1

power takes displacement, acceleration (the tone sum: peak amplitude per tone), white,
road and psd (the mean power); --input picks the floor axes (x0, z0 or x0,z0; default both),
or named inputs that each get their own independent copy of one random excitation.

{GRAMMAR}"
    )
}

pub fn main(a: &Args) -> Result<(), String> {
    let mut notes = Vec::new();
    let d = drive::parse(
        &a.drive.input,
        &a.drive.excitation,
        a.spectrum.as_deref(),
        a.axis.as_deref(),
        &mut notes,
    );
    crate::args::print_notes(&notes);
    let d = d?;
    let l = crate::model::load(&a.model.model, &a.model.params)?;
    let mut opts = crate::analysis::power_options(
        &l,
        &d.amplitude,
        a.weighted,
        &a.dampers,
        &a.combine,
        &a.weightings,
    )?;
    drive::select_axes(&mut opts, d.axes, &d.amplitude)?;
    let out = Out::from_flags(a.json, a.csv);
    if drive::is_tone_sum(&d) {
        return crate::analysis::power(&l, &opts, &d.amplitude, &a.freq, out);
    }
    let files = drive::files(&d)
        .iter()
        .map(|p| crate::ride_cmd::read_text(p).map_err(|m| format!("--excitation: {m}")))
        .collect::<Result<Vec<_>, _>>()?;
    let req = mean::MeanRequest {
        options: opts,
        excitations: d.random,
        files,
        band: mean::band(&a.band)?,
    };
    render(&mean::run(&l, &req)?, out)
}

fn render(r: &mean::MeanPower, out: Out) -> Result<(), String> {
    match out {
        Out::Csv => {
            // One row per counted damper: its mean power for the spectrum.
            let mut s = String::from("damper,body,mean_power_w\n");
            for (n, b, v) in &r.dampers {
                let cell = |t: &str| crate::csv_out::name(t);
                s += &format!("{},{},{}\n", cell(n), cell(b), crate::csv_out::num(*v)?);
            }
            print!("{s}");
        }
        Out::Json => {
            let v = crate::csv_out::value(r)?;
            crate::validate::whole(&v)?;
            println!("{v}");
        }
        Out::Text => text(r),
    }
    Ok(())
}

fn text(r: &mean::MeanPower) {
    println!(
        "{}: mean {} absorbed power for {} over {}-{} Hz",
        r.model,
        if r.weighted { "weighted" } else { "unweighted" },
        r.spectrum,
        r.band_hz[0],
        r.band_hz[1]
    );
    let parts: Vec<String> = r
        .per_source_w
        .iter()
        .map(|(n, v)| format!("{n} {v:.6} W"))
        .collect();
    println!(
        "total {:.6} W ({}); converged on {} points (last change {:.1e})",
        r.total_w,
        parts.join(", "),
        r.grid_points,
        r.relative_change
    );
    println!("by body:");
    for (n, v) in r.per_body_w.iter() {
        println!("  {n:<22} {v:>12.6} W");
    }
}
