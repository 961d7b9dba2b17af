//! Modes, absorbed power and optimisation as Python dicts, through the same runtime calls
//! as the CLI's `modes`, `power` and `optimize` commands.

use crate::err;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use seatdyn::design::{declared_variables, default_limits, optimize as run_optimize, SeatProblem};
use seatdyn::optimize::Settings;
use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, DamperSet, PowerOptions};
use seatdyn_core::{ModelDescription, PartRole};

pub fn modes<'py>(
    py: Python<'py>,
    desc: &ModelDescription,
    p: &[f64],
) -> PyResult<Bound<'py, PyDict>> {
    let m = py.detach(|| seatdyn::modes::modes(desc, p));
    let dof = |i: usize| desc.dofs[i].name.clone();
    let d = PyDict::new(py);
    let und: Vec<f64> = m.undamped.iter().map(|x| x.freq_hz).collect();
    d.set_item("undamped_hz", und.into_pyarray(py))?;
    let dom: Vec<String> = m.undamped.iter().map(|x| dof(x.dominant)).collect();
    d.set_item("undamped_dominant_dof", dom)?;
    let share: Vec<f64> = m.undamped.iter().map(|x| x.share).collect();
    d.set_item("undamped_energy_share", share.into_pyarray(py))?;
    let damped = PyDict::new(py);
    let col = |f: &dyn Fn(&seatdyn::modes::DampedPole) -> f64| -> Vec<f64> {
        m.damped.iter().map(f).collect()
    };
    damped.set_item("freq_hz", col(&|x| x.freq_hz).into_pyarray(py))?;
    damped.set_item("zeta", col(&|x| x.zeta).into_pyarray(py))?;
    damped.set_item("damped_hz", col(&|x| x.damped_hz).into_pyarray(py))?;
    damped.set_item("re", col(&|x| x.lambda.re).into_pyarray(py))?;
    damped.set_item("im", col(&|x| x.lambda.im).into_pyarray(py))?;
    let real: Vec<bool> = m.damped.iter().map(|x| x.real).collect();
    damped.set_item("real", real)?;
    let dd: Vec<Option<String>> = m.damped.iter().map(|x| x.dominant.map(dof)).collect();
    damped.set_item("dominant_dof", dd)?;
    d.set_item("damped", damped)?;
    Ok(d)
}

/// The options of `seatdyn power` this package takes: amplitude (per axis as
/// `acceleration:AX,AZ`), weighting, damper set; independent axes, spec weightings.
pub fn power_options(
    desc: &ModelDescription,
    input: &str,
    weighted: bool,
    dampers: &str,
) -> PyResult<PowerOptions> {
    let (amplitude, axis_scale) =
        Amplitude::parse_axes(input).map_err(|e| err(format!("input: {e}")))?;
    let dampers = match dampers {
        "thesis" => DamperSet::Thesis,
        "occupant" => DamperSet::Occupant,
        "all" => DamperSet::All,
        other => {
            let names: Vec<String> = other.split(',').map(|s| s.trim().to_string()).collect();
            if let Some(n) = names.iter().find(|n| desc.element_index(n).is_none()) {
                return Err(err(format!("dampers: no element `{n}`")));
            }
            DamperSet::Named(names)
        }
    };
    if matches!(dampers, DamperSet::Thesis | DamperSet::Occupant)
        && !desc.has_role(PartRole::Occupant)
    {
        return Err(err(format!(
            "model `{}` has no part with `role: occupant`: pass dampers=\"all\"",
            desc.name
        )));
    }
    Ok(PowerOptions {
        amplitude,
        weighted,
        dampers,
        axis_scale,
        ..Default::default()
    })
}

pub fn power<'py>(
    py: Python<'py>,
    desc: &ModelDescription,
    p: &[f64],
    f: &[f64],
    opts: &PowerOptions,
) -> PyResult<Bound<'py, PyDict>> {
    let ap = py.detach(|| absorbed_power(desc, p, f, opts));
    let d = PyDict::new(py);
    d.set_item("freq_hz", f.to_vec().into_pyarray(py))?;
    d.set_item("total_w", ap.total())?;
    d.set_item("per_freq_w", ap.per_freq().into_pyarray(py))?;
    let per = PyDict::new(py);
    for (n, v) in ap.per_damper_total() {
        per.set_item(n, v)?;
    }
    d.set_item("per_damper_w", per)?;
    let body = PyDict::new(py);
    for (n, v) in ap.by_body() {
        body.set_item(n, v)?;
    }
    d.set_item("per_body_w", body)?;
    Ok(d)
}

pub struct OptimizeRequest<'a> {
    pub input: &'a str,
    pub unconstrained: bool,
    pub seed: u64,
    pub generations: usize,
    pub population: usize,
}

pub fn optimize<'py>(
    py: Python<'py>,
    desc: &ModelDescription,
    p: &[f64],
    r: &OptimizeRequest,
) -> PyResult<Bound<'py, PyDict>> {
    let opts = PowerOptions {
        amplitude: Amplitude::parse(r.input).map_err(|e| err(format!("input: {e}")))?,
        weighted: true,
        ..Default::default()
    };
    let vars = declared_variables(desc);
    if vars.is_empty() {
        return Err(err(format!(
            "model `{}` declares no design variables (`design:`)",
            desc.name
        )));
    }
    let lim = if r.unconstrained {
        Vec::new()
    } else {
        default_limits(desc, &vars)
    };
    let grid = thesis_grid();
    if r.generations == 0 {
        return Err(err("generations must be at least 1"));
    }
    let problem = py
        .detach(|| SeatProblem::new(desc, p, vars, &grid, &opts, lim))
        .map_err(err)?;
    let settings = Settings {
        seed: r.seed,
        population: r.population,
        max_generations: r.generations,
        ..Default::default()
    };
    let (design, objective, baseline) = py.detach(|| {
        let design = run_optimize(&problem, &settings, &mut |_, _, _| {});
        let mut best = p.to_vec();
        for (v, x) in problem.variables.iter().zip(&design.values) {
            best[desc.param_index(&v.param).expect("declared")] = *x;
        }
        let objective = absorbed_power(desc, &best, &grid, &opts).total();
        (
            design,
            objective,
            absorbed_power(desc, p, &grid, &opts).total(),
        )
    });
    let out = PyDict::new(py);
    let params = PyDict::new(py);
    for (v, x) in problem.variables.iter().zip(&design.values) {
        params.set_item(&v.param, *x)?;
    }
    out.set_item("params", params)?;
    out.set_item("objective_w", objective)?;
    out.set_item("baseline_w", baseline)?;
    out.set_item("optimizer_objective_w", design.evaluation.power)?;
    out.set_item("feasible", design.violation <= seatdyn::optimize::FEASIBLE)?;
    out.set_item("violation", design.violation)?;
    out.set_item("generations", design.outcome.generations)?;
    Ok(out)
}
