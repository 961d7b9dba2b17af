//! `seatdyn seat-test`: the virtual seat-test lab (issue 23). Thin: the arguments become a
//! [`seatdyn::seat_test::Request`], the models are loaded and composed
//! (`seat_test_models`), the runtime runs the procedure, and this renders text or JSON and
//! writes the record and the test sheet.

use crate::model;
use crate::seat_test_models as models;
use seatdyn::seat_test::{self, classes, limits, spinal::Exposure, Request, SeatTest};
use serde_json::{json, Value};

/// The command's arguments.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    model: crate::ModelArgs,
    /// Input spectral class: EM1-EM9 (EN ISO 7096), IT1-IT4 (EN 13490), AG1-AG3 (ISO 5007),
    /// or one of --classes.
    #[arg(long)]
    class: String,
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
    input_record: Option<String>,
    /// Write the lab test sheet (index.html, figures as SVG, tables as CSV) to DIR.
    #[arg(long, value_name = "DIR")]
    report: Option<std::path::PathBuf>,
    /// JSON (docs/json.md).
    #[arg(long)]
    json: bool,
}

fn persons(s: &str) -> Result<Vec<f64>, String> {
    s.split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or(format!("--persons {s}: `{x}` is not a mass in kg"))
        })
        .collect()
}

fn read(option: &str, path: &str) -> Result<String, String> {
    crate::files::read_bounded(std::path::Path::new(path), crate::files::MAX_SPEC_BYTES)
        .map_err(|e| format!("{option} {path}: {e}"))
}

/// Run the command; the text or JSON to print.
pub fn run(a: &Args) -> Result<String, String> {
    if model::gravity_requested() {
        return Err("--gravity: seat-test runs a linear seat about its drawn reference (the thesis's convention) and a nonlinear one from its static equilibrium under gravity, which it solves itself; run it without --gravity".into());
    }
    let table = match &a.classes {
        Some(f) => classes::parse(&read("--classes", f)?, f),
        None => classes::builtin(),
    }
    .map_err(|e| e.to_string())?;
    let class = classes::find(&table, &a.class).map_err(|e| e.to_string())?;
    let limits = match &a.limits {
        Some(f) => {
            limits::parse(&read("--limits", f)?, f, &class.name).map_err(|e| e.to_string())?
        }
        None => limits::Limits::default(),
    };
    let persons = persons(&a.persons)?;
    let main = model::load_reference(&a.model.model, &a.model.params)?;
    let on_floor = main
        .desc
        .site(seatdyn_core::SiteTag::SeatPan)
        .is_some_and(|s| s.on_ground());
    // A hard seat's part has no bodies of its own (the seat pan is the floor), so the model
    // shows no seat role; any other seat must have one.
    if !models::has_seat(&main.desc) && !on_floor {
        return Err(format!(
            "model `{}` has no part with `role: seat`: the seat test tests a seat (its \
             suspension and cushions), and the damping test loads that seat with an inert mass",
            main.desc.name
        ));
    }
    let desc = match &a.occupant {
        Some(o) => models::with_part(&a.model.model, &models::occupant_part(o)?, "occupant")
            .map_err(|e| format!("--occupant {o}: {e}"))?,
        None => main.desc.clone(),
    };
    let params = if a.occupant.is_some() {
        overrides(&desc, &a.model.params)?
    } else {
        main.params.clone()
    };
    let hard = desc
        .site(seatdyn_core::SiteTag::SeatPan)
        .is_some_and(|s| s.on_ground());
    let inert = if hard {
        None
    } else {
        let d = models::with_part(
            &a.model.model,
            &format!("/{}", models::INERT_MASS),
            "damping-test",
        )
        .map_err(|e| format!("damping test: {e}"))?;
        let p = overrides(&d, &a.model.params)?;
        Some((d, p))
    };
    let req = Request {
        class,
        persons_kg: &persons,
        runs: a.runs,
        seed: a.seed,
        duration_s: a.duration_s,
        limits,
        exposure: Exposure::default(),
        damping_amplitude_m: damping_amplitude(&main.desc),
    };
    let t = seat_test::seat_test(
        &desc,
        &params,
        inert.as_ref().map(|(d, p)| (d, p.as_slice())),
        &req,
    )
    .map_err(|e| format!("model `{}`: {e}", desc.name))?;
    if let Some(path) = &a.input_record {
        let rec = &t.first_record;
        let mut s = String::from("time_s,az_m_s2\n");
        for (k, v) in rec.accel.iter().enumerate() {
            s += &format!(
                "{},{}\n",
                crate::csv_out::num(k as f64 * rec.dt)?,
                crate::csv_out::num(*v)?
            );
        }
        std::fs::write(path, s).map_err(|e| format!("--input-record {path}: {e}"))?;
    }
    let doc = to_json(&t, hard)?;
    if let Some(dir) = &a.report {
        write_sheet(dir, &desc.name, &t)?;
    }
    if a.json {
        return Ok(serde_json::to_string(&doc).map_err(|e| e.to_string())? + "\n");
    }
    Ok(text(&desc.name, &t))
}

/// `--param` overrides on a composed model: those it has (the occupant's may be gone).
fn overrides(desc: &seatdyn_core::ModelDescription, given: &[String]) -> Result<Vec<f64>, String> {
    let mut p = desc.defaults();
    for o in given {
        if let Some((n, v)) = o.split_once('=') {
            if let Some(i) = desc.param_index(n.trim()) {
                p[i] = v
                    .trim()
                    .parse()
                    .map_err(|_| format!("--param {o}: not a number"))?;
            }
        }
    }
    Ok(p)
}

/// The damping test's platform amplitude: 40 % of the seat's stroke peak to peak (the
/// stroke twice the largest `travel_mm` limit the seat declares), else ±15 mm.
fn damping_amplitude(desc: &seatdyn_core::ModelDescription) -> f64 {
    let travel = desc
        .limits
        .iter()
        .filter(|l| {
            desc.element_index(&l.element)
                .is_some_and(|i| desc.elements[i].part_role == seatdyn_core::PartRole::Seat)
        })
        .filter_map(|l| l.travel_m)
        .fold(0.0f64, f64::max);
    if travel > 0.0 {
        0.4 * travel
    } else {
        0.015
    }
}

fn num(x: f64, what: &str) -> Result<Value, String> {
    if x.is_finite() {
        Ok(json!(x))
    } else {
        Err(format!(
            "the result `{what}` is not a finite number; nothing was printed"
        ))
    }
}

fn to_json(t: &SeatTest, hard: bool) -> Result<Value, String> {
    let mut persons = Vec::new();
    for p in &t.persons {
        let runs: Result<Vec<Value>, String> = p
            .seat_value_runs
            .iter()
            .map(|v| num(*v, "seat_value_runs"))
            .collect();
        persons.push(json!({
            "mass_kg": num(p.mass_kg, "mass_kg")?,
            "seat_value": num(p.seat_value, "seat_value")?,
            "seat_value_runs": runs?,
            "rejected_runs": p.rejected_runs,
            "a_w_seat_m_s2": num(p.a_w_seat_m_s2, "a_w_seat_m_s2")?,
            "a_w_seat_measured_m_s2": num(p.a_w_seat_measured_m_s2, "a_w_seat_measured_m_s2")?,
            "vdv_seat_m_s1_75": num(p.vdv_seat_m_s1_75, "vdv_seat_m_s1_75")?,
            "spinal_dose": {
                "d_z_m_s2": num(p.spinal.d_z_m_s2, "d_z_m_s2")?,
                "r_factor": num(p.spinal.r_factor, "r_factor")?,
                "d_zd_m_s2": num(p.spinal.d_zd_m_s2, "d_zd_m_s2")?,
                "r_factor_female": num(p.spinal.r_factor_female, "r_factor_female")?,
                "probability_male": num(p.spinal.probability_male, "probability_male")?,
                "probability_female": num(p.spinal.probability_female, "probability_female")?,
            },
            "pass": p.verdict.map(|v| v.pass),
            "margin": p.verdict.map(|v| v.margin),
        }));
    }
    let damping = match &t.damping {
        Some(d) => json!({
            "resonance_hz": num(d.resonance_hz, "resonance_hz")?,
            "transmissibility": num(d.transmissibility, "transmissibility")?,
            "amplitude_m": d.amplitude_m,
            "pass": t.damping_verdict.map(|v| v.pass),
            "margin": t.damping_verdict.map(|v| v.margin),
        }),
        None => json!({
            "resonance_hz": null, "transmissibility": null, "pass": null,
            "reason": if hard { "a hard seat: the inert mass rests on the floor, there is no suspension to test" }
                      else { "the loaded seat shows no resonance between 0.3 and 30 Hz" },
        }),
    };
    let i = &t.input;
    Ok(json!({
        "class": t.class.name,
        "input": {
            "rms_m_s2": num(i.rms_m_s2, "rms_m_s2")?,
            "psd_within_tolerance": i.psd_within_tolerance,
            "rms_target_m_s2": i.rms_target_m_s2,
            "a_w_target_m_s2": num(t.a_w_platform_target_m_s2, "a_w_target_m_s2")?,
            "worst_band_deviation": i.worst_band_deviation,
            "displacement_peak_m": i.displacement_peak_m,
            "duration_s": t.first_record.accel.len() as f64 * t.first_record.dt,
        },
        "persons": persons,
        "damping_test": damping,
    }))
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
