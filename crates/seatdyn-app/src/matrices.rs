//! `matrices`: M, C, K and f_c (SI) and the state space with the floor displacements (or
//! the model's named inputs) as its inputs — the same numbers as Python's `matrices` and
//! `state_space`.

//!
//! Up to [`DENSE_DOFS`] DOFs the matrices are the dense kernels' (`LinearSystem`), as
//! always; above it, for a model whose mass matrix is diagonal (no ideal joints), they are
//! assembled by sparse rows from the element table (`sparse`): a 2000-DOF chain's dense
//! `A` alone is 128 MB and `M⁻¹ K` two billion multiplications, where its rows hold a
//! dozen non-zeros.

mod matrix;
mod sparse;

pub use matrix::Matrix;

use crate::error::Result;
use crate::{Named, Session};
use seatdyn_core::sparse::DENSE_DOFS;
use seatdyn_core::ModelDescription;
use serde::Serialize;

/// The floor-input state space: `x = [q; v]`, `v = q̇ − G u`, outputs `q`.
#[derive(Clone, Debug, Serialize)]
pub struct StateSpace {
    #[serde(rename = "A")]
    pub a: Matrix,
    #[serde(rename = "B")]
    pub b: Matrix,
    #[serde(rename = "C")]
    pub c: Matrix,
    #[serde(rename = "D")]
    pub d: Matrix,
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
    pub m: Matrix,
    #[serde(rename = "C")]
    pub c: Matrix,
    #[serde(rename = "K")]
    pub k: Matrix,
    pub f_c: Matrix,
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
    pub t: Option<Matrix>,
    /// The model's one-line description (for the text form).
    #[serde(skip)]
    pub description: String,
}

/// Whether `desc` takes the sparse path: above [`DENSE_DOFS`] DOFs with a diagonal mass
/// matrix.
fn sparse_path(desc: &ModelDescription) -> bool {
    desc.n_dof() > DENSE_DOFS && desc.reduction.is_none()
}

/// The state space with the floor displacements (or the named inputs) as its inputs and
/// the DOFs as its outputs (`seatdyn::system::LinearSystem::floor_state_space`).
pub fn state_space(desc: &ModelDescription, p: &[f64]) -> StateSpace {
    let dofs: Vec<String> = desc.dofs.iter().map(|d| d.name.clone()).collect();
    let states = dofs
        .iter()
        .cloned()
        .chain(desc.dofs.iter().map(|d| format!("{}_v", d.name)))
        .collect();
    let [a, b, c, d] = if sparse_path(desc) {
        sparse::state_space(desc, p)
    } else {
        dense_state_space(desc, p)
    };
    StateSpace {
        a,
        b,
        c,
        d,
        inputs: desc.inputs.iter().map(|u| u.name.clone()).collect(),
        states,
        outputs: dofs,
    }
}

/// `[A, B, C, D]` from the dense kernels.
fn dense_state_space(desc: &ModelDescription, p: &[f64]) -> [Matrix; 4] {
    let sys = seatdyn::system::LinearSystem::new(desc, p);
    let ss = sys.floor_state_space();
    let n = sys.n;
    let rows_q: Vec<nalgebra::DVector<f64>> = (0..n)
        .map(|i| nalgebra::DVector::from_fn(n, |j, _| if i == j { 1.0 } else { 0.0 }))
        .collect();
    let (c, d) = ss
        .outputs(&rows_q, seatdyn::system::Quantity::Displacement)
        .expect("displacement outputs are proper");
    [ss.a, ss.b, c, d].map(Matrix::Dense)
}

/// `[M, C, K, f_c]` at `p`.
fn system_matrices(desc: &ModelDescription, p: &[f64]) -> [Matrix; 4] {
    if sparse_path(desc) {
        sparse::matrices(desc, p)
    } else {
        let m = desc.matrices(p);
        [m.m, m.c, m.k, m.f_c].map(Matrix::Dense)
    }
}

pub fn run(s: &Session) -> Result<Matrices> {
    let desc = &s.desc;
    let [m, c, k, f_c] = system_matrices(desc, &s.params);
    let dof: Vec<String> = desc.dofs.iter().map(|d| d.name.clone()).collect();
    let op = desc.operating_point.as_ref();
    let t = desc.reduction.as_ref().map(|r| Matrix::Sparse {
        ncols: dof.len(),
        rows: r.t.iter().map(|row| sparse::summed(row)).collect(),
    });
    Ok(Matrices {
        model: desc.name.clone(),
        inputs: desc.input_columns(),
        m,
        c,
        k,
        f_c,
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
