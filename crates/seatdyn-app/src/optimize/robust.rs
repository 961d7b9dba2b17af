//! `optimize --occupants … --also-excitation …`: one seat for several occupants
//! and excitations, minimising the worst case or a weighted mean, every case within the
//! limits.

use super::{by_element, by_variable, limits_out, LimitOut, Prepared, Progress, Request};
use crate::error::{analysis, Error, Result};
use crate::{Named, Session};
use seatdyn::design::{SeatProblem, Variable};
use seatdyn::optimize::{minimize, Outcome, Settings, FEASIBLE};
use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, PowerOptions, TravelStatistic};
use seatdyn::robust::{all_feasible, occupant_mass, scaled_occupant, Combine, RobustProblem};
use seatdyn::spectral_power::{
    equivalent_tones, first_level_points, mean_absorbed_power, Band, Spectrum,
};
use serde::Serialize;
use std::time::Instant;

/// Body mass (kg) of the light and heavy test persons of ISO 7096:2020 §7.3 (52–55 kg and
/// 98–103 kg, the midpoints), the usual stand-ins for the 5th-percentile female and the
/// 95th-percentile male seat occupant; the model's own occupant is the 50th percentile.
pub const P5_KG: f64 = 53.5;
pub const P95_KG: f64 = 100.5;

/// The band of a road case's mean power: `power --excitation road:…`'s default.
const ROAD_BAND_HZ: (f64, f64) = (0.5, 80.0);
/// Relative change at which a road case's mean power is converged (`power --excitation road:…`'s).
const TOLERANCE: f64 = 1e-5;

/// One occupant of the population: its label and mass factor on the model's occupant.
#[derive(Clone, Debug, PartialEq)]
pub struct Occupant {
    pub label: String,
    pub factor: f64,
}

/// `--occupants p5,p50,p95,0.8,…` (none: the model's own occupant).
pub fn occupants(s: &Session, list: Option<&str>) -> Result<Vec<Occupant>> {
    let own = occupant_mass(&s.desc, &s.params);
    let Some(list) = list else {
        return Ok(vec![Occupant {
            label: "model".into(),
            factor: 1.0,
        }]);
    };
    let bad = |m: String| Error::option("--occupants", m);
    list.split(',')
        .map(|t| {
            let t = t.trim();
            let by_mass = |kg: f64| {
                if own > 0.0 {
                    Ok(kg / own)
                } else {
                    Err(bad(format!(
                        "--occupants {t}: model `{}` has no occupant mass (no part with `role: occupant`)",
                        s.desc.name
                    )))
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
                        bad(format!(
                            "--occupants `{t}`: use p5, p50, p95 or a mass factor from 0.2 to 5"
                        ))
                    })?,
            };
            Ok(Occupant {
                label: t.to_string(),
                factor,
            })
        })
        .collect::<Result<Vec<_>>>()
        .and_then(|v| {
            // The same occupant twice weighs it double in the mean without a word.
            let labels: Vec<&str> = v.iter().map(|o| o.label.as_str()).collect();
            match crate::options::first_repeat(&labels) {
                Some(l) => Err(bad(format!("--occupants {list}: `{l}` is listed twice"))),
                None => Ok(v),
            }
        })
}

/// A road (`CLASS:KMH`, the floor moving vertically): its spectrum, the band of its mean
/// power and the tones that stand for it in the optimiser — the trapezoid rule in ln f at
/// `power --excitation road:…`'s first-level density (100 points per decade), on the part of the
/// band where the road's PSD is not zero (its ends are jumps that the rule would smear).
struct RoadCase {
    spectrum: Spectrum<'static>,
    band: Band,
    tones: Vec<(f64, f64)>,
}

/// One excitation of the robust objective: tones (`--excitation`, `--also-excitation`) or a road.
struct Excitation {
    label: String,
    road: Option<RoadCase>,
}

/// `--also-excitation road:CLASS:KMH` (given here as `CLASS:KMH`), read by the one
/// excitation grammar and turned into its spectrum as `power --excitation road:…` does.
fn road_case(desc: &seatdyn_core::ModelDescription, road: &str) -> Result<RoadCase> {
    const OPTION: &str = "--also-excitation";
    let bad = |m: String| Error::option(OPTION, format!("{OPTION} road:{road}: {m}"));
    // `road:` parses as a road or not at all.
    let ex = crate::excitation::Targeted::parse_as(OPTION, &format!("road:{road}"))?;
    let spectrum = crate::power::mean::spectrum(desc, &[ex], [0.0, 1.0], &[])?;
    let band = Band::new(ROAD_BAND_HZ.0, ROAD_BAND_HZ.1).map_err(analysis)?;
    let band = spectrum.clip(band).map_err(|e| bad(e.to_string()))?;
    let tones = equivalent_tones(|f| spectrum.psd(1, f), band, first_level_points(band));
    Ok(RoadCase {
        spectrum,
        band,
        tones,
    })
}

/// The excitations: `--input`, every `--also-input` (tones) and every `--also-road`.
fn excitations(s: &Session, req: &Request) -> Result<Vec<Excitation>> {
    let mut out = vec![Excitation {
        label: req.input.clone(),
        road: None,
    }];
    for a in &req.extra.also_input {
        crate::bounds::amplitude("--also-excitation", a)?;
        out.push(Excitation {
            label: a.clone(),
            road: None,
        });
    }
    if !req.extra.also_road.is_empty() && s.desc.inputs != seatdyn_core::ModelInput::defaults() {
        return Err(Error::Model(format!(
            "--also-excitation road:…: model `{}` declares its own inputs; a robust road case \
             moves the floor axes together, so it would drop the wheelbase delay (use `power \
             --excitation road:…` for that model)",
            s.desc.name
        )));
    }
    for road in &req.extra.also_road {
        out.push(Excitation {
            label: format!("road:{road}"),
            road: Some(road_case(&s.desc, road)?),
        });
    }
    Ok(out)
}

/// One case: occupant × excitation, with its parameters and power options.
struct Case {
    occupant: Occupant,
    overrides: Vec<(usize, f64)>,
    params: Vec<f64>,
    opts: PowerOptions,
    /// Its excitation: an index into the excitations.
    excitation: usize,
}

fn cases(s: &Session, req: &Request, inputs: &[Excitation]) -> Result<Vec<Case>> {
    let mut cases = Vec::new();
    for o in occupants(s, req.extra.occupants.as_deref())? {
        for (excitation, ex) in inputs.iter().enumerate() {
            let (amplitude, axis_scale) = match ex.road {
                // A road drives z0 alone; its amplitudes come per frequency.
                Some(_) => (Amplitude::Displacement(1.0), [0.0, 1.0]),
                None => (
                    Amplitude::parse(&ex.label)
                        .map_err(|e| Error::option("--also-input", format!("--also-input: {e}")))?,
                    [1.0, 1.0],
                ),
            };
            let overrides = scaled_occupant(&s.desc, &s.params, o.factor);
            let mut params = s.params.clone();
            for &(i, v) in &overrides {
                params[i] = v;
            }
            cases.push(Case {
                occupant: o.clone(),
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

/// `--weights W1,W2,…` (default: equal), one per case.
fn weights(list: Option<&str>, n: usize) -> Result<Vec<f64>> {
    let bad = |m: String| Error::option("--weights", m);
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
                .ok_or_else(|| bad(format!("--weights `{t}`: not a number ≥ 0")))
        })
        .collect::<Result<_>>()?;
    if w.len() != n {
        return Err(bad(format!(
            "--weights has {} values for {n} cases (occupants × inputs and roads)",
            w.len()
        )));
    }
    if !(w.iter().sum::<f64>() > 0.0) {
        return Err(bad("--weights: at least one weight must be positive".into()));
    }
    Ok(w)
}

/// The robust problem of a request: its cases and their combined objective.
pub struct Cases {
    variables: Vec<Variable>,
    inputs: Vec<Excitation>,
    cases: Vec<Case>,
    problem: RobustProblem,
}

/// Build the cases of `req` (occupants × excitations), each checked solvable.
pub fn build(s: &Session, req: &Request, prep: &Prepared) -> Result<Cases> {
    let inputs = excitations(s, req)?;
    let cases = cases(s, req, &inputs)?;
    let combine = match req.extra.robust.as_str() {
        "mean" => Combine::Mean(weights(req.extra.weights.as_deref(), cases.len())?),
        _ => Combine::Worst,
    };
    let grid = thesis_grid();
    let mut problems = Vec::new();
    for c in &cases {
        if let Some(msg) = seatdyn_derive::ill_posed(&s.desc, &c.params) {
            return Err(Error::Model(format!(
                "occupant {}: not a solvable model ({msg})",
                c.occupant.label
            )));
        }
        let road = inputs[c.excitation].road.as_ref();
        let freqs: Vec<f64> = match road {
            Some(rc) => rc.tones.iter().map(|t| t.0).collect(),
            None => grid.clone(),
        };
        let vars = prep.variables.clone();
        let mut sp = SeatProblem::new(
            &s.desc,
            &c.params,
            vars,
            &freqs,
            &c.opts,
            prep.limits.clone(),
        )
        .map_err(analysis)?;
        if let Some(rc) = road {
            let amps: Vec<f64> = rc.tones.iter().map(|t| t.1).collect();
            sp.evaluator.set_random_excitation(&amps);
        }
        sp.fast = true;
        problems.push(sp);
    }
    Ok(Cases {
        variables: prep.variables.clone(),
        inputs,
        cases,
        problem: RobustProblem {
            cases: problems,
            combine,
        },
    })
}

/// One case at a seat.
#[derive(Clone, Debug, Serialize)]
pub struct CaseOut {
    pub occupant: String,
    pub mass_factor: f64,
    pub occupant_mass_kg: f64,
    pub input: String,
    pub param_overrides: Named<f64>,
    /// As `seatdyn power --param … --weighted` (with `--spectrum road:… --axis z --band
    /// 0.5:80` for a road case).
    pub objective_w: f64,
    pub feasible: bool,
    pub static_deflection_m: Named<f64>,
    pub travel_m: Named<f64>,
    /// `peak` (tones) or `3 sigma` (a road).
    pub travel_statistic: &'static str,
}

impl Cases {
    /// The DE search over the combined objective; `progress(generation, max, best)`.
    pub fn search(
        &self,
        settings: &Settings,
        progress: &mut dyn FnMut(usize, usize, f64),
    ) -> Outcome {
        minimize(&self.problem, settings, progress)
    }

    /// The physical values of a search point.
    pub fn values(&self, y: &[f64]) -> Vec<f64> {
        self.problem.cases[0].values(y)
    }

    /// Every case at the seat `x` (physical values of the design variables).
    pub fn at(&self, s: &Session, x: &[f64]) -> Result<Vec<CaseOut>> {
        let names = self.problem.cases[0].evaluator.varying_elements();
        let per = self.problem.per_case(x);
        let mut rows = Vec::new();
        for ((c, p), (_, viol)) in self.cases.iter().zip(&self.problem.cases).zip(&per) {
            let full = seatdyn::design::with_design(&s.desc, &c.params, &self.variables, x);
            let input = &self.inputs[c.excitation];
            let objective_w = match &input.road {
                Some(rc) => {
                    mean_absorbed_power(&s.desc, &full, &rc.spectrum, rc.band, &c.opts, TOLERANCE)
                        .map_err(|e| Error::Analysis(format!("{}: {e}", input.label)))?
                        .total_w
                }
                None => absorbed_power(&s.desc, &full, &thesis_grid(), &c.opts).total(),
            };
            let e = p.evaluator.evaluate(x);
            rows.push(CaseOut {
                occupant: c.occupant.label.clone(),
                mass_factor: c.occupant.factor,
                occupant_mass_kg: occupant_mass(&s.desc, &c.params),
                input: input.label.clone(),
                param_overrides: c
                    .overrides
                    .iter()
                    .map(|&(i, v)| (s.desc.params[i].name.clone(), v))
                    .collect(),
                objective_w,
                feasible: *viol <= FEASIBLE,
                static_deflection_m: by_element(&names, &e.static_deflection),
                travel_m: by_element(&names, &e.peak_travel),
                travel_statistic: match p.evaluator.travel_statistic() {
                    TravelStatistic::Peak => "peak",
                    TravelStatistic::ThreeSigma => "3 sigma",
                },
            });
        }
        Ok(rows)
    }

    /// The combined objective of the cases' powers.
    pub fn combined(&self, rows: &[CaseOut]) -> f64 {
        let powers: Vec<f64> = rows.iter().map(|r| r.objective_w).collect();
        self.problem.combine.of(&powers)
    }

    /// Whether every case meets its limits at `x`.
    pub fn all_feasible(&self, x: &[f64]) -> bool {
        all_feasible(&self.problem.per_case(x))
    }

    fn weights(&self) -> Option<Vec<f64>> {
        match &self.problem.combine {
            Combine::Mean(w) => Some(w.clone()),
            Combine::Worst => None,
        }
    }
}

/// `seatdyn optimize --occupants … --json`.
#[derive(Clone, Debug, Serialize)]
pub struct Robust {
    pub model: String,
    /// `worst` or `mean`.
    pub robust: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub weights: Option<Vec<f64>>,
    /// Each case at the robust seat (in docs/json.md's order: before the seat).
    pub cases: Vec<CaseOut>,
    pub params: Named<f64>,
    pub objective_w: f64,
    pub feasible: bool,
    pub evaluations: usize,
    pub generations: usize,
    pub wall_s: f64,
    pub seed: u64,
    pub limits: Vec<LimitOut>,
    /// The seat, in the order of the design variables.
    #[serde(skip)]
    pub values: Vec<f64>,
}

/// Build the cases, search, and evaluate every case at the robust seat.
pub fn run(
    s: &Session,
    req: &Request,
    prep: &Prepared,
    progress: &mut dyn FnMut(Progress),
) -> Result<Robust> {
    let cases = build(s, req, prep)?;
    let t = Instant::now();
    let out = cases.search(&req.search.settings(), &mut |done, of, best| {
        progress(Progress::Robust { done, of, best })
    });
    let wall_s = t.elapsed().as_secs_f64();
    let x = cases.values(&out.y);
    let rows = cases.at(s, &x)?;
    let objective_w = cases.combined(&rows);
    Ok(Robust {
        model: s.desc.name.clone(),
        robust: req.extra.robust.clone(),
        weights: cases.weights(),
        cases: rows,
        params: by_variable(&cases.variables, &x),
        objective_w,
        feasible: cases.all_feasible(&x),
        evaluations: out.evaluations,
        generations: out.generations,
        wall_s,
        seed: req.search.seed,
        limits: limits_out(&prep.limits),
        values: x,
    })
}
