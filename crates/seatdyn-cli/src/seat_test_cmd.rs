//! `seatdyn seat-test`: the virtual seat-test lab (issue 23). A renderer: the arguments and
//! the files they name become a `seatdyn_app::seat_test::Request`, the app runs the test,
//! and this renders text or JSON and writes the record and the test sheet.

use crate::model;
use seatdyn::seat_test::{self, SeatTest};
use seatdyn_app::seat_test::Source;

/// The command's arguments.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: crate::ModelArgs,
    /// Input spectral class: EM1-EM9 (EN ISO 7096), IT1-IT4 (EN 13490), AG1-AG3 (ISO 5007),
    /// or one of --classes; the same as --excitation class:NAME.
    #[arg(
        long,
        required_unless_present = "excitation",
        conflicts_with = "excitation"
    )]
    class: Option<String>,
    /// The input class in the excitation grammar: class:NAME (the only kind seat-test takes).
    #[arg(long, value_name = "class:NAME")]
    excitation: Option<String>,
    /// A class table of your own (YAML, the format of model-spec/seat-test/input-classes.yaml).
    #[arg(long, value_name = "FILE.yaml")]
    classes: Option<String>,
    /// Test persons' masses (kg), each 40-150: the occupant scaled to each (docs/decisions.md).
    #[arg(long, default_value = "55,98", value_name = "KG,KG")]
    persons: String,
    /// Another occupant in the model's seat: a shipped occupant (human, coermann1, …) or a
    /// part file.
    #[arg(long, value_name = "NAME|SPEC")]
    occupant: Option<String>,
    /// Runs per person that must agree within ±5 % of their mean (1-10).
    #[arg(long, default_value_t = 3)]
    runs: usize,
    /// Seed of the first run's record (run i uses seed + i).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Measured window per run (s), 8-2048, rounded up to 2^k samples at 1024 Hz.
    #[arg(long, default_value_t = seat_test::DEFAULT_DURATION_S)]
    duration_s: f64,
    /// Acceptance limits per class (YAML: `EM6: {seat_value: 0.9, damping_transmissibility:
    /// 1.5}`); none ship. Without it `pass` is null.
    #[arg(long, value_name = "FILE.yaml")]
    limits: Option<String>,
    /// Write the first run's synthesised platform acceleration (time_s,az_m_s2).
    #[arg(long, value_name = "FILE.csv")]
    write_input: Option<String>,
    /// Deprecated: --write-input FILE.csv (it writes the record; `record:FILE` reads one).
    #[arg(
        long,
        value_name = "FILE.csv",
        hide = true,
        conflicts_with = "write_input"
    )]
    input_record: Option<String>,
    /// Write the lab test sheet (index.html, figures as SVG, tables as CSV) to DIR.
    #[arg(long, value_name = "DIR")]
    report: Option<std::path::PathBuf>,
    /// JSON (docs/json.md).
    #[arg(long)]
    json: bool,
}

fn read(option: &str, path: &str) -> Result<Source, String> {
    let text = crate::files::read_bounded(std::path::Path::new(path), crate::files::MAX_SPEC_BYTES)
        .map_err(|e| format!("{option} {path}: {e}"))?;
    Ok(Source {
        name: path.to_string(),
        text,
    })
}

/// `--class NAME` or `--excitation class:NAME`.
fn class(a: &Args) -> Result<String, String> {
    match (&a.class, &a.excitation) {
        (Some(c), _) => Ok(c.clone()),
        (None, Some(e)) => {
            use seatdyn_app::excitation::{Excitation, Kind};
            let x = Excitation::parse(e)?;
            x.accept("seat-test", &[Kind::Class])?;
            match x {
                Excitation::Class { name } => Ok(name),
                _ => Err(format!("--excitation {e}: expected class:NAME")),
            }
        }
        (None, None) => {
            Err("give the input class: --excitation class:NAME (e.g. class:EM6)".into())
        }
    }
}

/// `--write-input FILE` (or its deprecated name `--input-record`, with a note).
fn write_input(a: &Args) -> Option<(&str, &'static str)> {
    if let Some(p) = &a.input_record {
        crate::args::print_notes(&[seatdyn_app::excitation::deprecated(
            &format!("--input-record {p}"),
            &format!("--write-input {p}"),
        )]);
        return Some((p, "--input-record"));
    }
    a.write_input.as_deref().map(|p| (p, "--write-input"))
}

/// Run the command (`seatdyn_app::seat_test`); the text or JSON to print.
pub fn run(a: &Args) -> Result<String, String> {
    let class = class(a)?;
    let write = write_input(a);
    let classes = a
        .classes
        .as_deref()
        .map(|f| read("--classes", f))
        .transpose()?;
    let limits = a
        .limits
        .as_deref()
        .map(|f| read("--limits", f))
        .transpose()?;
    // A part file the user named, made absolute so it resolves from the model's folder.
    let occupant = a.occupant.as_deref().map(|o| {
        let p = std::path::Path::new(o);
        let canonical = p
            .is_file()
            .then(|| std::fs::canonicalize(p).ok())
            .flatten()
            .map(|c| c.to_string_lossy().into_owned());
        (o, canonical)
    });
    let req = seatdyn_app::seat_test::Request {
        model: &a.model.model,
        params: &a.model.params,
        class: &class,
        classes,
        limits,
        persons: &a.persons,
        occupant,
        runs: a.runs,
        seed: a.seed,
        duration_s: a.duration_s,
        gravity: model::gravity_requested(),
    };
    let out =
        seatdyn_app::seat_test::run(&req, &crate::files::read_spec).map_err(|e| e.to_string())?;
    let t = &out.test;
    if let Some((path, option)) = write {
        let rec = &t.first_record;
        let mut s = String::from("time_s,az_m_s2\n");
        for (k, v) in rec.accel.iter().enumerate() {
            s += &format!(
                "{},{}\n",
                crate::csv_out::num(k as f64 * rec.dt)?,
                crate::csv_out::num(*v)?
            );
        }
        crate::outdir::write_file(std::path::Path::new(path), option, s.as_bytes())?;
    }
    let doc = seatdyn_app::seat_test::document(t, out.hard)?;
    if let Some(dir) = &a.report {
        write_sheet(dir, &out.model, t)?;
    }
    if a.json {
        return Ok(serde_json::to_string(&doc).map_err(|e| e.to_string())? + "\n");
    }
    Ok(text(&out.model, t))
}

fn text(name: &str, t: &SeatTest) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let i = &t.input;
    let _ = writeln!(
        s,
        "model {name}: seat test, class {} ({:.2}-{:.2} Hz)\ninput: r.m.s. {:.3} m/s2 (target {:.2}), PSD within tolerance: {}, a*_wP {:.3} m/s2, shaker stroke +-{:.1} mm\n",
        t.class.name, t.class.band_hz.0, t.class.band_hz.1, i.rms_m_s2, i.rms_target_m_s2,
        i.psd_within_tolerance, t.a_w_platform_target_m_s2, i.displacement_peak_m * 1e3
    );
    let _ = writeln!(
        s,
        "{:>8} {:>8} {:>22} {:>10} {:>12} {:>9} {:>7} {:>6}",
        "mass kg", "SEAT %", "runs %", "a*_wS m/s2", "VDV m/s1.75", "D_z m/s2", "R", "pass"
    );
    for p in &t.persons {
        let runs: Vec<String> = p
            .seat_value_runs
            .iter()
            .map(|v| format!("{:.1}", v * 100.0))
            .collect();
        let pass = p.verdict.map_or("-".to_string(), |v| {
            format!("{} ({:+.3})", if v.pass { "yes" } else { "NO" }, v.margin)
        });
        let _ = writeln!(
            s,
            "{:>8.1} {:>8.1} {:>22} {:>10.3} {:>12.3} {:>9.3} {:>7.3} {:>6}",
            p.mass_kg,
            p.seat_value * 100.0,
            runs.join(" "),
            p.a_w_seat_m_s2,
            p.vdv_seat_m_s1_75,
            p.spinal.d_z_m_s2,
            p.spinal.r_factor,
            pass
        );
    }
    match &t.damping {
        Some(d) => {
            let pass = t.damping_verdict.map_or("-".to_string(), |v| {
                if v.pass {
                    "yes".into()
                } else {
                    "NO".into()
                }
            });
            let _ = writeln!(s, "\ndamping test (75 kg inert mass, +-{:.1} mm sine): resonance {:.2} Hz, transmissibility {:.3}, pass {pass}", d.amplitude_m * 1e3, d.resonance_hz, d.transmissibility);
        }
        None => {
            let _ = writeln!(
                s,
                "\ndamping test: not applicable (no suspension resonance)"
            );
        }
    }
    s
}

fn write_sheet(dir: &std::path::Path, name: &str, t: &SeatTest) -> Result<(), String> {
    let docs =
        seatdyn_report::seat_test_sheet::build(name, t).map_err(|e| format!("--report: {e:?}"))?;
    let target = crate::outdir::prepare(dir, &seatdyn_report::seat_test_sheet::files())
        .map_err(|e| e.replace("--out", "--report"))?;
    for d in &docs {
        let path = target.dir().join(&d.path);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .map_err(|e| format!("--report {}: {e}", parent.display()))?;
        }
        std::fs::write(&path, &d.contents)
            .map_err(|e| format!("--report {}: {e}", path.display()))?;
    }
    target.commit()
}
