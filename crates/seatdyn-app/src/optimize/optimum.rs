//! `optimize` without `--pareto` or robust cases: the seat minimising the weighted absorbed
//! power for the model's occupant under `--input`, against the model's own seat.

use super::{by_element, by_variable, limits_out, on_bound, LimitOut, Prepared, Progress, Request};
use crate::error::Result;
use crate::{Named, Session};
use seatdyn::design::{sensitivity, SeatProblem, Variable};
use seatdyn::optimize::FEASIBLE;
use seatdyn::power::{absorbed_power, thesis_grid};
use serde::Serialize;
use std::time::Instant;

/// One parameter's sensitivity dP/dln(x).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sensitivity {
    pub param: String,
    #[serde(rename = "dP_dlnx_w")]
    pub dp_dlnx_w: f64,
}

/// `seatdyn optimize --json`: the optimum and the model's own seat (the baseline).
#[derive(Clone, Debug, Serialize)]
pub struct Optimum {
    pub model: String,
    pub input: String,
    pub constrained: bool,
    pub params: Named<f64>,
    /// The optimum's power through the same computation as `seatdyn power`.
    pub objective_w: f64,
    pub baseline_w: f64,
    /// The power the optimiser saw (its fast path).
    pub optimizer_objective_w: f64,
    pub feasible: bool,
    pub violation: f64,
    pub evaluations: usize,
    pub restarts: u64,
    pub generations: usize,
    pub wall_s: f64,
    pub seed: u64,
    pub limits: Vec<LimitOut>,
    pub static_deflection_m: Named<f64>,
    pub peak_travel_m: Named<f64>,
    pub baseline_static_deflection_m: Named<f64>,
    pub baseline_peak_travel_m: Named<f64>,
    pub baseline_feasible: bool,
    pub sensitivity_baseline: Vec<Sensitivity>,
    pub sensitivity_optimum: Vec<Sensitivity>,
    pub units: Named<&'static str>,
    pub at_bound: Named<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub linearised_about: Option<&'static str>,
    /// The design variables with their bounds (for the text table).
    #[serde(skip)]
    pub variables: Vec<Variable>,
    /// The model's own value of each variable.
    #[serde(skip)]
    pub baseline_values: Vec<f64>,
}

fn sensitivities(problem: &SeatProblem, x: &[f64]) -> Vec<Sensitivity> {
    sensitivity(problem, x)
        .into_iter()
        .map(|(param, dp_dlnx_w)| Sensitivity { param, dp_dlnx_w })
        .collect()
}

/// Search (the request's restarts), then evaluate the optimum and the baseline.
pub fn run(
    s: &Session,
    req: &Request,
    prep: &Prepared,
    progress: &mut dyn FnMut(Progress),
) -> Result<Optimum> {
    let grid = thesis_grid();
    let (opts, vars) = (&prep.opts, prep.variables.clone());
    let problem = SeatProblem::new(&s.desc, &s.params, vars, &grid, opts, prep.limits.clone())
        .map_err(crate::error::analysis)?;
    let t = Instant::now();
    let found = super::search(&problem, &req.search, &mut |done, of, best| {
        progress(Progress::Generation { done, of, best })
    })?;
    let wall_s = t.elapsed().as_secs_f64();
    let design = &found.design;
    let p = super::optimum_params(s, &problem, design)?;
    let objective_w = absorbed_power(&s.desc, &p, &grid, opts).total();
    let baseline_w = absorbed_power(&s.desc, &s.params, &grid, opts).total();
    let vars = &problem.variables;
    let index = |v: &Variable| s.desc.param_index(&v.param).expect("validated variable");
    let baseline_values: Vec<f64> = vars.iter().map(|v| s.params[index(v)]).collect();
    let (base_eval, base_viol) = problem.assess(&baseline_values);
    let names = problem.evaluator.varying_elements();
    let e = &design.evaluation;
    Ok(Optimum {
        model: s.desc.name.clone(),
        input: req.input.clone(),
        constrained: !req.unconstrained,
        params: by_variable(vars, &design.values),
        objective_w,
        baseline_w,
        optimizer_objective_w: e.power,
        feasible: design.violation <= FEASIBLE,
        violation: design.violation,
        evaluations: found.evaluations,
        restarts: req.search.restarts,
        generations: design.outcome.generations,
        wall_s,
        seed: req.search.seed,
        limits: limits_out(&problem.limit_list),
        static_deflection_m: by_element(&names, &e.static_deflection),
        peak_travel_m: by_element(&names, &e.peak_travel),
        baseline_static_deflection_m: by_element(&names, &base_eval.static_deflection),
        baseline_peak_travel_m: by_element(&names, &base_eval.peak_travel),
        baseline_feasible: base_viol <= FEASIBLE,
        sensitivity_baseline: sensitivities(&problem, &baseline_values),
        sensitivity_optimum: sensitivities(&problem, &design.values),
        units: vars
            .iter()
            .map(|v| (v.param.clone(), s.desc.params[index(v)].role.si_unit()))
            .collect(),
        at_bound: vars
            .iter()
            .zip(&design.values)
            .filter_map(|(v, x)| on_bound(v, *x).map(|b| (v.param.clone(), b)))
            .collect(),
        linearised_about: s
            .desc
            .operating_point
            .is_some()
            .then_some(crate::session::ONE_OPERATING_POINT),
        variables: vars.clone(),
        baseline_values,
    })
}

impl Optimum {
    /// The optimum's values, in the order of the design variables.
    pub fn values(&self) -> Vec<f64> {
        self.params.iter().map(|(_, x)| *x).collect()
    }
}
