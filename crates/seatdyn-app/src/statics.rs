//! `statics`: the static equilibrium under standard gravity — displacements, each element's
//! deflection and force, the contacts that pull — about the drawn reference.

use crate::error::{Error, Result};
use crate::{Named, Session};
use seatdyn::statics::{self, Equilibrium};
use seatdyn_core::ElementKind;
use serde::Serialize;

/// One element at the equilibrium.
#[derive(Clone, Debug, Serialize)]
pub struct Element {
    pub name: String,
    pub group: String,
    /// `rotation`, or the translational line of action's name.
    pub line: &'static str,
    pub deflection: f64,
    pub deflection_unit: &'static str,
    pub force: f64,
    pub force_unit: &'static str,
    /// A contact in tension (it would lift off).
    pub pulling: bool,
}

#[derive(Clone, Debug, Serialize)]
pub struct Statics {
    pub model: String,
    pub g_m_s2: f64,
    pub iterations: usize,
    /// DOF → static displacement (m or rad).
    pub q_static: Named<f64>,
    pub elements: Vec<Element>,
    pub warnings: Vec<String>,
    /// Every body coordinate of a model with ideal joints (the links' turns, which the
    /// reduced DOFs leave out); absent without joints.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub q_full: Option<Named<f64>>,
    /// The runtime's equilibrium, for the text form.
    #[serde(skip)]
    pub equilibrium: Equilibrium,
}

/// Solve the equilibrium of a session loaded about its reference (`LoadRequest::reference`).
pub fn run(s: &Session) -> Result<Statics> {
    let desc = &s.desc;
    let eq = statics::solve(desc, &s.params, statics::STANDARD_GRAVITY)
        .map_err(|e| Error::Model(format!("model `{}` under gravity: {e}", desc.name)))?;
    let elements = desc
        .elements
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let rot = e.kind == ElementKind::Rotational;
            Element {
                name: e.name.clone(),
                group: e.group.clone(),
                line: if rot { "rotation" } else { e.line.name() },
                deflection: eq.deflection[i],
                deflection_unit: if rot { "rad" } else { "m" },
                force: eq.force[i],
                force_unit: if rot { "N m" } else { "N" },
                pulling: eq.pulling.contains(&i),
            }
        })
        .collect();
    Ok(Statics {
        model: desc.name.clone(),
        g_m_s2: eq.g,
        iterations: eq.iterations,
        q_static: desc
            .dofs
            .iter()
            .zip(&eq.q)
            .map(|(d, v)| (d.name.clone(), *v))
            .collect(),
        elements,
        warnings: eq.warnings.clone(),
        q_full: desc.reduction.as_ref().map(|red| {
            red.full_dofs
                .iter()
                .zip(&eq.q_full)
                .map(|(d, v)| (d.name.clone(), *v))
                .collect()
        }),
        equilibrium: eq,
    })
}
