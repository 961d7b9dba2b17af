//! `optimize --pareto`: the non-dominated seats of weighted absorbed power against static
//! sag and dynamic travel (ε-constraint runs of the constrained optimiser).

use super::{by_element, by_variable, limits_out, LimitOut, Prepared, Progress, Request};
use crate::error::{analysis, Error, Result};
use crate::{Named, Session};
use seatdyn::design::{Limit, SeatProblem, Variable};
use seatdyn::optimize::Settings;
use seatdyn::power::{absorbed_power, thesis_grid, PowerOptions};
use seatdyn::sweep::pareto::{front as runtime_front, FrontPoint, FrontProblem};
use serde::Serialize;
use std::time::Instant;

/// Levels per limit kind when `--pareto-levels` is not given.
pub const DEFAULT_LEVELS: usize = 3;

/// What the front's power is.
pub const OBJECTIVE: &str = "weighted absorbed power (W), tone sum 1..20 Hz";

/// The factors on the static and travel limits of the run that found a seat.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LimitScale {
    #[serde(rename = "static")]
    pub sag: f64,
    pub travel: f64,
}

/// One seat of the front.
#[derive(Clone, Debug, Serialize)]
pub struct Seat {
    pub params: Named<f64>,
    /// Through the same computation as `seatdyn power --param … --weighted`.
    pub objective_w: f64,
    pub static_deflection_m: Named<f64>,
    pub travel_m: Named<f64>,
    pub sag_use: f64,
    pub travel_use: f64,
    pub limit_scale: LimitScale,
    /// The power the optimiser saw (its fast path), for the front's figure.
    #[serde(skip)]
    pub optimizer_objective_w: f64,
    /// The design values, in the order of the variables.
    #[serde(skip)]
    pub values: Vec<f64>,
}

/// `seatdyn optimize --pareto --json`.
#[derive(Clone, Debug, Serialize)]
pub struct Front {
    pub model: String,
    pub input: String,
    pub objective: &'static str,
    pub levels: usize,
    pub wall_s: f64,
    pub limits: Vec<LimitOut>,
    pub front: Vec<Seat>,
}

/// The front's problem, apart from the model.
pub struct Problem<'a> {
    pub variables: &'a [Variable],
    pub limits: &'a [Limit],
    pub opts: &'a PowerOptions,
    pub levels: usize,
    pub settings: Settings,
}

/// The front of `prep` at the request's levels and first seed.
pub fn run(
    s: &Session,
    req: &Request,
    prep: &Prepared,
    progress: &mut dyn FnMut(Progress),
) -> Result<Front> {
    let p = Problem {
        variables: &prep.variables,
        limits: &prep.limits,
        opts: &prep.opts,
        levels: req.extra.pareto_levels.unwrap_or(DEFAULT_LEVELS),
        settings: req.search.settings(),
    };
    let t = Instant::now();
    let seats = front(s, &p, &mut |done, of| {
        progress(Progress::ParetoRun { done, of })
    })?;
    Ok(Front {
        model: s.desc.name.clone(),
        input: req.input.clone(),
        objective: OBJECTIVE,
        levels: p.levels,
        wall_s: t.elapsed().as_secs_f64(),
        limits: limits_out(p.limits),
        front: seats,
    })
}

/// The non-dominated seats, by increasing power; `progress(run, runs)`.
pub fn front(
    s: &Session,
    p: &Problem,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<Seat>> {
    if !(1..=10).contains(&p.levels) {
        return Err(Error::option(
            "--pareto-levels",
            format!("--pareto-levels must be from 1 to 10, got {}", p.levels),
        ));
    }
    if p.limits.is_empty() {
        return Err(Error::Model(format!(
            "--pareto trades power against the sag and travel limits, and no limit applies to \
             the design variables of `{}`: give limits with --limit ELEMENT:static=MM",
            s.desc.name
        )));
    }
    let grid = thesis_grid();
    let fp = FrontProblem {
        desc: &s.desc,
        base: &s.params,
        variables: p.variables,
        freq_hz: &grid,
        opts: p.opts,
        limits: p.limits,
    };
    let pts =
        runtime_front(&fp, p.levels, &p.settings, progress).map_err(crate::error::analysis)?;
    if pts.is_empty() {
        return Err(Error::Analysis(
            "no run of the front met its limits; loosen --limit or widen --vary".into(),
        ));
    }
    let probe = SeatProblem::new(
        &s.desc,
        &s.params,
        p.variables.to_vec(),
        &grid,
        p.opts,
        vec![],
    )
    .map_err(analysis)?;
    let names = probe.evaluator.varying_elements();
    pts.iter().map(|pt| seat(s, p, &names, &grid, pt)).collect()
}

fn seat(s: &Session, p: &Problem, names: &[&str], grid: &[f64], pt: &FrontPoint) -> Result<Seat> {
    let full = seatdyn::design::with_design(&s.desc, &s.params, p.variables, &pt.values);
    if let Some(msg) = seatdyn_derive::ill_posed(&s.desc, &full) {
        return Err(Error::Analysis(format!(
            "a front design is not a solvable model ({msg}); narrow --vary"
        )));
    }
    Ok(Seat {
        params: by_variable(p.variables, &pt.values),
        objective_w: absorbed_power(&s.desc, &full, grid, p.opts).total(),
        static_deflection_m: by_element(names, &pt.evaluation.static_deflection),
        travel_m: by_element(names, &pt.evaluation.peak_travel),
        sag_use: pt.sag_use,
        travel_use: pt.travel_use,
        limit_scale: LimitScale {
            sag: pt.limit_scale[0],
            travel: pt.limit_scale[1],
        },
        optimizer_objective_w: pt.evaluation.power,
        values: pt.values.clone(),
    })
}
