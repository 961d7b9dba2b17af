//! `fit`: identify a model's parameters from target curves (`seatdyn::fit::solve::fit`:
//! a seeded DE start, then Levenberg–Marquardt with an active set; intervals, correlations,
//! what the data leave free), and the fitted model as a model file that `edit:`s the
//! original's parameters (`seatdyn_spec::write_edit`).

use crate::compare::Comparison;
use crate::error::{analysis, Error, Result};
use crate::specs::{self, Read};
use crate::{Named, Session};
use seatdyn::design::Variable;
use seatdyn::fit::solve::{default_variables, fit, Fit as Solved, Settings, Weighted};
use seatdyn::fit::Target;
use seatdyn_core::ModelDescription;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// A validated fit request.
#[derive(Clone, Debug)]
pub struct Request {
    /// The curves, each with its weight (every curve of a `--target` file gets its weight).
    pub targets: Vec<Weighted>,
    /// The parameters to identify with their SI bounds.
    pub vars: Vec<Variable>,
    pub settings: Settings,
}

/// `--weight` per `--target` (none: 1 each), checked.
pub fn weights(weights: &[f64], n_targets: usize) -> Result<Vec<f64>> {
    if weights.is_empty() {
        return Ok(vec![1.0; n_targets]);
    }
    if weights.len() != n_targets {
        return Err(Error::option(
            "--weight",
            format!(
                "--weight: {} weights for {n_targets} targets; give one per --target, or none",
                weights.len()
            ),
        ));
    }
    if let Some(w) = weights.iter().find(|w| !(**w > 0.0 && w.is_finite())) {
        return Err(Error::option(
            "--weight",
            format!("--weight {w}: a weight must be positive and finite"),
        ));
    }
    Ok(weights.to_vec())
}

/// `--vary NAME[=LO:HI]`: bounds in SI, or a decade either side of the current value;
/// none: every stiffness and damping of the occupant.
pub fn variables(desc: &ModelDescription, p: &[f64], vary: &[String]) -> Result<Vec<Variable>> {
    if vary.is_empty() {
        return Ok(default_variables(desc, p));
    }
    let bad = |m: String| Error::option("--vary", m);
    vary.iter()
        .map(|s| {
            let (name, range) = match s.split_once('=') {
                Some((n, r)) => (n.trim(), Some(r)),
                None => (s.trim(), None),
            };
            let i = desc.param_index(name).ok_or_else(|| {
                bad(format!(
                    "--vary: model `{}` has no parameter `{name}`",
                    desc.name
                ))
            })?;
            let (lower, upper) = match range {
                Some(r) => {
                    let (lo, hi) = r
                        .split_once(':')
                        .ok_or_else(|| bad(format!("--vary {s}: expected NAME=LO:HI")))?;
                    let num = |t: &str| {
                        t.trim()
                            .parse::<f64>()
                            .map_err(|_| bad(format!("--vary {s}: `{t}` is not a number")))
                    };
                    (num(lo)?, num(hi)?)
                }
                None if p[i] > 0.0 => (p[i] / 10.0, p[i] * 10.0),
                None => {
                    return Err(bad(format!(
                        "--vary {name}: its value is {}; give bounds as {name}=LO:HI",
                        p[i]
                    )))
                }
            };
            Ok(Variable {
                param: name.to_string(),
                lower,
                upper,
            })
        })
        .collect()
}

impl Request {
    /// The request for `s`: `targets` per `--target` in order (each its curves), their
    /// `--weight`s, `--vary`, the seed and the DE settings (checked).
    pub fn new(
        s: &Session,
        targets: Vec<Vec<Target>>,
        weights: &[f64],
        vary: &[String],
        settings: Settings,
    ) -> Result<Request> {
        let w = self::weights(weights, targets.len())?;
        crate::bounds::optimizer(settings.population, settings.generations.max(1), 1)?;
        let targets = targets
            .into_iter()
            .zip(w)
            .flat_map(|(ts, weight)| {
                ts.into_iter()
                    .map(move |target| Weighted { target, weight })
            })
            .collect();
        Ok(Request {
            targets,
            vars: variables(&s.desc, &s.params, vary)?,
            settings,
        })
    }
}

/// `seatdyn fit --json` (docs/json.md).
#[derive(Clone, Debug, Serialize)]
pub struct Fit {
    pub model: String,
    /// The fitted parameters, in the order of `correlation`'s rows.
    pub names: Vec<String>,
    pub params: Named<f64>,
    pub ci95: Named<[f64; 2]>,
    pub correlation: Vec<Vec<f64>>,
    pub undetermined: Vec<String>,
    pub residual: f64,
    pub residual_before: f64,
    pub dof: usize,
    pub targets: Vec<Comparison>,
    pub warnings: Vec<String>,
    pub evaluations: usize,
    pub jacobians: usize,
    pub wall_s: f64,
    /// The start values of the fitted parameters (for the text table).
    #[serde(skip)]
    pub start: Vec<f64>,
    /// The runtime's result.
    #[serde(skip)]
    pub solved: Solved,
}

/// Fit `s`'s parameters as `req` says.
pub fn run(s: &Session, req: &Request) -> Result<Fit> {
    let start: Vec<f64> = req
        .vars
        .iter()
        .map(|v| s.params[s.desc.param_index(&v.param).expect("checked")])
        .collect();
    let t0 = std::time::Instant::now();
    let f = fit(&s.desc, &s.params, &req.targets, &req.vars, &req.settings).map_err(analysis)?;
    let wall_s = t0.elapsed().as_secs_f64();
    let est = &f.estimates;
    Ok(Fit {
        model: s.desc.name.clone(),
        names: est.iter().map(|e| e.name.clone()).collect(),
        params: est.iter().map(|e| (e.name.clone(), e.value)).collect(),
        ci95: est.iter().map(|e| (e.name.clone(), e.ci95)).collect(),
        correlation: f.correlation.clone(),
        undetermined: est
            .iter()
            .filter(|e| !e.determined)
            .map(|e| e.name.clone())
            .collect(),
        residual: f.residual,
        residual_before: f.residual_before,
        dof: f.dof,
        targets: f.targets.iter().map(Comparison::from).collect(),
        warnings: f.warnings.clone(),
        evaluations: f.evaluations,
        jacobians: f.jacobians,
        wall_s,
        start,
        solved: f,
    })
}

/// The fitted model as the text of a model file that `edit:`s `model`'s parameters: the
/// fitted values and the `--param` overrides the fit ran with. `read` is the front end's
/// reader; `relocate` says where the written file finds a part (the front end knows the
/// disk); `targets` are the `--target` names, for the header.
pub fn edit_text(
    model: &str,
    s: &Session,
    f: &Fit,
    targets: &[String],
    read: &Read,
    relocate: &dyn Fn(&Path) -> String,
) -> Result<String> {
    let desc = &s.desc;
    let path = PathBuf::from(specs::path_of(model));
    let read = specs::for_model(model, read);
    let values: Vec<_> = desc
        .params
        .iter()
        .zip(&s.params)
        .filter_map(|(p, &v0)| {
            let fitted = f.params.get(&p.name).copied();
            let value = fitted.or((v0 != p.default).then_some(v0))?;
            Some(seatdyn_spec::write_edit::NewValue {
                name: p.name.clone(),
                part: p.part.clone(),
                value,
                unit: p.role.si_unit().to_string(),
            })
        })
        .collect();
    let name = format!("{}-fit", desc.name);
    let header = format!(
        "{} with {} fitted to {} by `seatdyn fit` (residual {:e}).\nPart files of a built-in model are named by their repository path: seatdyn reads its\nembedded copy when no such file is on disk.",
        desc.name,
        values.iter().map(|v| v.name.as_str()).collect::<Vec<_>>().join(", "),
        targets.join(", "),
        f.residual
    );
    seatdyn_spec::write_edit::parameter_edit(&path, &*read, relocate, &name, &header, &values)
        .map_err(|e| Error::Spec(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_default_to_one_and_are_checked_against_the_targets() {
        assert_eq!(weights(&[], 3).unwrap(), [1.0, 1.0, 1.0]);
        assert_eq!(weights(&[2.0, 0.5], 2).unwrap(), [2.0, 0.5]);
        let e = weights(&[1.0], 2).unwrap_err();
        assert_eq!(e.option_name(), Some("--weight"));
        assert!(e.to_string().contains("1 weights for 2 targets"), "{e}");
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(weights(&[bad], 1).is_err(), "{bad}");
        }
    }
}
