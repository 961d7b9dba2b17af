//! `seatdyn optimize --occupants … --also-input …`: one seat for several occupants and
//! excitations, minimising the worst case or a weighted mean, every case within the limits.

use crate::model::Loaded;
use crate::optimize_cmd::Request;
use seatdyn::design::{Limit, SeatProblem, Variable};
use seatdyn::optimize::{minimize, Settings};
use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, PowerOptions, TravelStatistic};
use seatdyn::robust::{all_feasible, occupant_mass, scaled_occupant, Combine, RobustProblem};
use seatdyn::spectral_power::{
    equivalent_tones, first_level_points, mean_absorbed_power, Band, Spectrum,
};
use serde_json::{json, Map, Value};
use std::time::Instant;

/// Body mass (kg) of the light and heavy test persons of ISO 7096:2020 §7.3 (52–55 kg and
/// 98–103 kg, the midpoints), the usual stand-ins for the 5th-percentile female and the
/// 95th-percentile male seat occupant; the model's own occupant is the 50th percentile.
const P5_KG: f64 = 53.5;
const P95_KG: f64 = 100.5;

/// One occupant of the population: its label and mass factor on the model's occupant.
struct Occupant {
    label: String,
    factor: f64,
}

fn occupants(l: &Loaded, list: Option<&str>) -> Result<Vec<Occupant>, String> {
    let own = occupant_mass(&l.desc, &l.params);
    let Some(list) = list else {
        return Ok(vec![Occupant {
            label: "model".into(),
            factor: 1.0,
        }]);
    };
    list.split(',')
        .map(|t| {
            let t = t.trim();
            let by_mass = |kg: f64| {
                if own > 0.0 {
                    Ok(kg / own)
                } else {
                    Err(format!(
                        "--occupants {t}: model `{}` has no occupant mass (no part with `role: occupant`)",
                        l.desc.name
                    ))
                }
            };
            let factor = match t {
                "p5" => by_mass(P5_KG)?,
                "p50" => 1.0,
                "p95" => by_mass(P95_KG)?,
                _ => t
                    .parse::<f64>()
                    .ok()
                    .filter(|f| f.is_finite() && (0.2..=5.0).contains(f))
                    .ok_or_else(|| {
                        format!("--occupants `{t}`: use p5, p50, p95 or a mass factor from 0.2 to 5")
                    })?,
            };
            Ok(Occupant { label: t.to_string(), factor })
        })
        .collect()
}

/// One case: occupant × excitation, with its parameter overrides and problem.
struct Case {
    occupant: String,
    factor: f64,
    input: String,
    overrides: Vec<(usize, f64)>,
    params: Vec<f64>,
    opts: PowerOptions,
    /// Its excitation: an index into [`excitations`]' list.
    excitation: usize,
}

/// One excitation of the robust objective: tones (`--input`, `--also-input`) or a road.
struct Excitation<'a> {
    label: String,
    road: Option<RoadCase<'a>>,
}

/// A road (`road:CLASS:KMH`, the floor moving vertically): its spectrum, the band of its
/// mean power and the tones that stand for it in the optimiser — the trapezoid rule in ln f
/// at `power --spectrum`'s first-level density (100 points per decade), on the part of the
/// band where the road's PSD is not zero (its ends are jumps that the rule would smear).
struct RoadCase<'a> {
    spectrum: Spectrum<'a>,
    band: Band,
    tones: Vec<(f64, f64)>,
}

/// The excitations: `--input`, every `--also-input` (tones) and every `--also-road`.
fn excitations<'a>(l: &'a Loaded, r: &Request) -> Result<Vec<Excitation<'a>>, String> {
    let mut out = vec![Excitation {
        label: r.input.to_string(),
        road: None,
    }];
    for a in &r.extra.also_input {
        crate::validate::amplitude("--also-input", a)?;
        out.push(Excitation {
            label: a.clone(),
            road: None,
        });
    }
    if !r.extra.also_road.is_empty() && l.desc.inputs != seatdyn_core::ModelInput::defaults() {
        return Err(format!(
            "--also-road: model `{}` declares its own inputs; a robust road case moves the floor \
             axes together, so it would drop the wheelbase delay (use `power --spectrum road:…` \
             for that model)",
            l.desc.name
        ));
    }
    let band = crate::power_cmd::band(ROAD_BAND)?;
    for road in &r.extra.also_road {
        let label = format!("road:{road}");
        // Read as `power --spectrum` reads it (class, speed).
        let spectrum = crate::power_cmd::spectrum(&l.desc, &label, [0.0, 1.0]).map_err(|e| {
            format!(
                "--also-road {road}: {}",
                e.trim_start_matches("--spectrum ")
            )
        })?;
        let band = spectrum
            .clip(band)
            .map_err(|e| format!("--also-road {road}: {e}"))?;
        let tones = equivalent_tones(|f| spectrum.psd(1, f), band, first_level_points(band));
        out.push(Excitation {
            label,
            road: Some(RoadCase {
                spectrum,
                band,
                tones,
            }),
        });
    }
    Ok(out)
}

/// The cases: every occupant of `--occupants` × every excitation.
fn cases(l: &Loaded, r: &Request, inputs: &[Excitation]) -> Result<Vec<Case>, String> {
    let occ = occupants(l, r.extra.occupants.as_deref())?;
    let mut cases = Vec::new();
    for o in &occ {
        for (excitation, ex) in inputs.iter().enumerate() {
            let (amplitude, axis_scale) = match ex.road {
                // A road drives z0 alone; its amplitudes come per frequency.
                Some(_) => (Amplitude::Displacement(1.0), [0.0, 1.0]),
                None => (
                    Amplitude::parse(&ex.label).map_err(|e| format!("--also-input: {e}"))?,
                    [1.0, 1.0],
                ),
            };
            let overrides = scaled_occupant(&l.desc, &l.params, o.factor);
            let mut params = l.params.clone();
            for &(i, v) in &overrides {
                params[i] = v;
            }
            cases.push(Case {
                occupant: o.label.clone(),
                factor: o.factor,
                input: ex.label.clone(),
                overrides,
                params,
                opts: PowerOptions {
                    amplitude,
                    weighted: true,
                    axis_scale,
                    ..Default::default()
                },
                excitation,
            });
        }
    }
    Ok(cases)
}

pub fn run(
    l: &Loaded,
    r: &Request,
    vars: &[Variable],
    lim: &[Limit],
    settings: Settings,
) -> Result<(), String> {
    let combine = match r.extra.robust.as_str() {
        "worst" => None,
        "mean" => Some(()),
        o => return Err(format!("--robust `{o}`: use worst or mean")),
    };
    let inputs = excitations(l, r)?;
    let cases = cases(l, r, &inputs)?;
    let combine = match combine {
        None => Combine::Worst,
        Some(()) => Combine::Mean(weights(r.extra.weights.as_deref(), cases.len())?),
    };
    let grid = thesis_grid();
    let mut problems = Vec::new();
    for c in &cases {
        if let Some(msg) = seatdyn_derive::ill_posed(&l.desc, &c.params) {
            return Err(format!(
                "occupant {}: not a solvable model ({msg})",
                c.occupant
            ));
        }
        let road = inputs[c.excitation].road.as_ref();
        let freqs: Vec<f64> = match road {
            Some(rc) => rc.tones.iter().map(|t| t.0).collect(),
            None => grid.clone(),
        };
        let mut sp = SeatProblem::new(
            &l.desc,
            &c.params,
            vars.to_vec(),
            &freqs,
            &c.opts,
            lim.to_vec(),
        )?;
        if let Some(rc) = road {
            let amps: Vec<f64> = rc.tones.iter().map(|t| t.1).collect();
            sp.evaluator.set_random_excitation(&amps);
        }
        sp.fast = true;
        problems.push(sp);
    }
    let robust = RobustProblem {
        cases: problems,
        combine,
    };
    let t = Instant::now();
    let quiet = r.quiet;
    let out = minimize(&robust, &settings, &mut |g, max, best| {
        if !quiet && g % 50 == 0 {
            eprintln!("generation {g}/{max}: robust objective {best:.6} W");
        }
    });
    let wall = t.elapsed().as_secs_f64();
    let x = robust.cases[0].values(&out.y);
    let names: Vec<String> = robust.cases[0]
        .evaluator
        .varying_elements()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let mut design = Map::new();
    for (v, xv) in vars.iter().zip(&x) {
        design.insert(v.param.clone(), json!(xv));
    }
    let per = robust.per_case(&x);
    let mut powers = Vec::new();
    let mut rows = Vec::new();
    for ((c, p), (_, viol)) in cases.iter().zip(&robust.cases).zip(&per) {
        let full = seatdyn::design::with_design(&l.desc, &c.params, vars, &x);
        // The same computation as `seatdyn power --param … --weighted` (with `--spectrum
        // road:… --axis z --band 0.5:80` for a road case).
        let w = match &inputs[c.excitation].road {
            Some(rc) => {
                mean_absorbed_power(
                    &l.desc,
                    &full,
                    &rc.spectrum,
                    rc.band,
                    &c.opts,
                    crate::power_cmd::TOLERANCE,
                )
                .map_err(|e| format!("{}: {e}", c.input))?
                .total_w
            }
            None => absorbed_power(&l.desc, &full, &grid, &c.opts).total(),
        };
        powers.push(w);
        let e = p.evaluator.evaluate(&x);
        let map = |v: &[f64]| -> Value {
            names
                .iter()
                .zip(v)
                .map(|(n, x)| (n.clone(), json!(x)))
                .collect::<Map<_, _>>()
                .into()
        };
        let overrides: Map<String, Value> = c
            .overrides
            .iter()
            .map(|&(i, v)| (l.desc.params[i].name.clone(), json!(v)))
            .collect();
        rows.push(json!({
            "occupant": c.occupant,
            "mass_factor": c.factor,
            "occupant_mass_kg": occupant_mass(&l.desc, &c.params),
            "input": c.input,
            "param_overrides": overrides,
            "objective_w": w,
            "feasible": *viol <= seatdyn::optimize::FEASIBLE,
            "static_deflection_m": map(&e.static_deflection),
            "travel_m": map(&e.peak_travel),
            "travel_statistic": match p.evaluator.travel_statistic() {
                TravelStatistic::Peak => "peak",
                TravelStatistic::ThreeSigma => "3 sigma",
            },
        }));
    }
    let objective = robust.combine.of(&powers);
    let doc = json!({
        "model": l.desc.name,
        "robust": r.extra.robust,
        "weights": match &robust.combine { Combine::Mean(w) => json!(w), Combine::Worst => Value::Null },
        "params": design,
        "objective_w": objective,
        "feasible": all_feasible(&per),
        "evaluations": out.evaluations,
        "generations": out.generations,
        "wall_s": wall,
        "seed": r.seed,
        "limits": crate::optimize_cmd::limits_json(lim),
        "cases": rows,
    });
    let mut doc = doc;
    if doc["weights"].is_null() {
        doc.as_object_mut().expect("object").remove("weights");
    }
    crate::validate::whole(&doc)?;
    if r.json {
        println!("{doc}");
    } else {
        print_text(&doc);
    }
    Ok(())
}

/// The band of a road case's mean power: `power --spectrum`'s default.
const ROAD_BAND: &str = "0.5:80";

fn weights(list: Option<&str>, n: usize) -> Result<Vec<f64>, String> {
    let Some(list) = list else {
        return Ok(vec![1.0; n]);
    };
    let w: Vec<f64> = list
        .split(',')
        .map(|t| {
            t.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite() && *x >= 0.0)
                .ok_or_else(|| format!("--weights `{t}`: not a number ≥ 0"))
        })
        .collect::<Result<_, _>>()?;
    if w.len() != n {
        return Err(format!(
            "--weights has {} values for {n} cases (occupants × inputs and roads)",
            w.len()
        ));
    }
    if !(w.iter().sum::<f64>() > 0.0) {
        return Err("--weights: at least one weight must be positive".into());
    }
    Ok(w)
}

fn print_text(doc: &Value) {
    println!(
        "{}: robust seat ({} over {} cases): {:.5} W, {}",
        doc["model"].as_str().unwrap_or(""),
        doc["robust"].as_str().unwrap_or(""),
        doc["cases"].as_array().map_or(0, Vec::len),
        doc["objective_w"].as_f64().unwrap_or(f64::NAN),
        if doc["feasible"] == json!(true) {
            "every case within the limits"
        } else {
            "LIMITS NOT MET"
        }
    );
    println!(
        "\n{:<10} {:>8} {:>10} {:<22} {:>12} {:>9}",
        "occupant", "factor", "mass [kg]", "input", "power [W]", "limits"
    );
    for c in doc["cases"].as_array().into_iter().flatten() {
        println!(
            "{:<10} {:>8.3} {:>10.2} {:<22} {:>12.5} {:>9}",
            c["occupant"].as_str().unwrap_or(""),
            c["mass_factor"].as_f64().unwrap_or(f64::NAN),
            c["occupant_mass_kg"].as_f64().unwrap_or(f64::NAN),
            c["input"].as_str().unwrap_or(""),
            c["objective_w"].as_f64().unwrap_or(f64::NAN),
            if c["feasible"] == json!(true) {
                "met"
            } else {
                "NOT MET"
            }
        );
    }
    println!("\nseat:");
    if let Some(m) = doc["params"].as_object() {
        for (k, v) in m {
            println!("  {k:<10} {:>14.6}", v.as_f64().unwrap_or(f64::NAN));
        }
    }
}
