//! `matrices`: M, C, K and f_c (SI) and the state space with the floor displacements (or
//! the model's named inputs) as its inputs — the same numbers as Python's `matrices` and
//! `state_space`.

use crate::error::Result;
use crate::{Named, Session};
use nalgebra::DMatrix;
use seatdyn_core::ModelDescription;
use serde::Serialize;

/// A matrix as rows of numbers.
pub fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect()
}

/// The floor-input state space: `x = [q; v]`, `v = q̇ − G u`, outputs `q`.
#[derive(Clone, Debug, Serialize)]
pub struct StateSpace {
    #[serde(rename = "A")]
    pub a: Vec<Vec<f64>>,
    #[serde(rename = "B")]
    pub b: Vec<Vec<f64>>,
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    #[serde(rename = "D")]
    pub d: Vec<Vec<f64>>,
    pub inputs: Vec<String>,
    pub states: Vec<String>,
    pub outputs: Vec<String>,
}

/// The model's matrices at the session's parameters.
#[derive(Clone, Debug, Serialize)]
pub struct Matrices {
    pub model: String,
    pub dof: Vec<String>,
    /// The columns of `f_c`.
    pub inputs: Vec<String>,
    #[serde(rename = "M")]
    pub m: Vec<Vec<f64>>,
    #[serde(rename = "C")]
    pub c: Vec<Vec<f64>>,
    #[serde(rename = "K")]
    pub k: Vec<Vec<f64>>,
    pub f_c: Vec<Vec<f64>>,
    pub state_space: StateSpace,
    /// Under gravity: the gravity the model was linearised at and its static displacement.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub g_m_s2: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub q_static: Option<Named<f64>>,
    /// With ideal joints: every body coordinate from the DOFs, `q_full = T q`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub coordinates: Option<Vec<String>>,
    #[serde(rename = "T", skip_serializing_if = "Option::is_none")]
    pub t: Option<Vec<Vec<f64>>>,
    /// The model's one-line description (for the text form).
    #[serde(skip)]
    pub description: String,
}

/// The state space with the floor displacements (or the named inputs) as its inputs and
/// the DOFs as its outputs (`seatdyn::system::LinearSystem::floor_state_space`).
pub fn state_space(desc: &ModelDescription, p: &[f64]) -> StateSpace {
    let sys = seatdyn::system::LinearSystem::new(desc, p);
    let ss = sys.floor_state_space();
    let n = sys.n;
    let rows_q: Vec<nalgebra::DVector<f64>> = (0..n)
        .map(|i| nalgebra::DVector::from_fn(n, |j, _| if i == j { 1.0 } else { 0.0 }))
        .collect();
    let (c, d) = ss
        .outputs(&rows_q, seatdyn::system::Quantity::Displacement)
        .expect("displacement outputs are proper");
    let dofs: Vec<String> = desc.dofs.iter().map(|d| d.name.clone()).collect();
    let states = dofs
        .iter()
        .cloned()
        .chain(desc.dofs.iter().map(|d| format!("{}_v", d.name)))
        .collect();
    StateSpace {
        a: rows(&ss.a),
        b: rows(&ss.b),
        c: rows(&c),
        d: rows(&d),
        inputs: desc.inputs.iter().map(|u| u.name.clone()).collect(),
        states,
        outputs: dofs,
    }
}

pub fn run(s: &Session) -> Result<Matrices> {
    let desc = &s.desc;
    let m = desc.matrices(&s.params);
    let dof: Vec<String> = desc.dofs.iter().map(|d| d.name.clone()).collect();
    let op = desc.operating_point.as_ref();
    let t = desc.reduction.as_ref().map(|r| {
        r.t.iter()
            .map(|row| {
                let mut v = vec![0.0; dof.len()];
                for &(j, c) in row {
                    v[j] += c;
                }
                v
            })
            .collect()
    });
    Ok(Matrices {
        model: desc.name.clone(),
        inputs: desc.input_columns(),
        m: rows(&m.m),
        c: rows(&m.c),
        k: rows(&m.k),
        f_c: rows(&m.f_c),
        state_space: state_space(desc, &s.params),
        g_m_s2: op.map(|o| o.g),
        q_static: op.map(|o| {
            dof.iter()
                .cloned()
                .zip(o.q_static.iter().copied())
                .collect()
        }),
        coordinates: desc
            .reduction
            .as_ref()
            .map(|r| r.full_dofs.iter().map(|d| d.name.clone()).collect()),
        t,
        dof,
        description: desc.description.clone(),
    })
}
