//! Natural frequencies and mode shapes.
//!
//! Undamped modes solve the generalised symmetric problem `K φ = ω² M φ` (via the symmetric
//! `M^{-1/2} K M^{-1/2}` when M is diagonal, `L⁻¹ K L⁻ᵀ` with the Cholesky factor of a
//! reduced model's full M); damped poles are the eigenvalues of the state
//! matrix, reported once per complex-conjugate pair with natural frequency `|λ|/2π` and
//! damping ratio `−Re λ/|λ|`; real (overdamped) poles are reported singly.
//!
//! From [`crate::frf::COST_AWARE_DOF`] DOFs on, a classically damped model (the undamped
//! modes diagonalise C, checked on the computed modes) takes its poles mode by mode
//! ([`classical`]) instead of from the dense Schur form; smaller models (every shipped one)
//! always take the Schur path.

mod banded;
mod classical;

use crate::eig::{eigenvalues, schur_eigenvectors};
use crate::system::{LinearSystem, C64};
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use seatdyn_core::ModelDescription;
use std::f64::consts::PI;

#[derive(Clone, Debug)]
pub struct UndampedMode {
    pub freq_hz: f64,
    /// Mass-normalised shape (φᵀ M φ = 1).
    pub shape: DVector<f64>,
    /// DOF holding the largest share of the mode's kinetic energy, and that share (0..1).
    pub dominant: usize,
    pub share: f64,
}

#[derive(Clone, Debug)]
pub struct DampedPole {
    pub lambda: C64,
    /// Undamped natural frequency of the pole, |λ|/2π.
    pub freq_hz: f64,
    /// Damped frequency Im λ / 2π (0 for real poles).
    pub damped_hz: f64,
    pub zeta: f64,
    /// Real (overdamped) pole.
    pub real: bool,
    /// DOF with the largest kinetic-energy share of the pole's eigenvector, if available.
    pub dominant: Option<usize>,
}

#[derive(Clone, Debug)]
pub struct Modes {
    pub undamped: Vec<UndampedMode>,
    pub damped: Vec<DampedPole>,
}

fn dominant(m: &DMatrix<f64>, shape: impl Iterator<Item = f64>) -> (usize, f64) {
    let e: Vec<f64> = shape.enumerate().map(|(i, a)| m[(i, i)] * a * a).collect();
    let total: f64 = e.iter().sum();
    let (i, v) = e
        .iter()
        .cloned()
        .enumerate()
        .fold((0, f64::MIN), |a, (i, v)| if v > a.1 { (i, v) } else { a });
    (i, if total > 0.0 { v / total } else { 0.0 })
}

fn is_diagonal(m: &DMatrix<f64>) -> bool {
    (0..m.nrows()).all(|i| (0..m.ncols()).all(|j| i == j || m[(i, j)] == 0.0))
}

/// Undamped modes for a diagonal M (DOFs at the CGs): `M^{-1/2} K M^{-1/2}`.
fn undamped_diagonal(sys: &LinearSystem) -> Vec<UndampedMode> {
    let n = sys.n;
    let s = DMatrix::from_fn(n, n, |i, j| {
        sys.k[(i, j)] / (sys.m[(i, i)] * sys.m[(j, j)]).sqrt()
    });
    let eig = SymmetricEigen::new(s);
    (0..n)
        .map(|k| {
            let w2 = eig.eigenvalues[k].max(0.0);
            let shape = DVector::from_fn(n, |i, _| eig.eigenvectors[(i, k)] / sys.m[(i, i)].sqrt());
            let (d, share) = dominant(&sys.m, shape.iter().cloned());
            UndampedMode {
                freq_hz: w2.sqrt() / (2.0 * PI),
                shape,
                dominant: d,
                share,
            }
        })
        .collect()
}

/// Undamped modes for a full M (reduced coordinates of a model with ideal joints):
/// `L⁻¹ K L⁻ᵀ` with `M = L Lᵀ` (Cholesky), shapes `L⁻ᵀ v`. The dominant DOF is judged by
/// the diagonal share `M_ii φ_i²`.
fn undamped_general(sys: &LinearSystem) -> Vec<UndampedMode> {
    let n = sys.n;
    let Some(chol) = sys.m.clone().cholesky() else {
        return Vec::new();
    };
    let l = chol.l();
    let linv = l
        .clone()
        .try_inverse()
        .unwrap_or_else(|| DMatrix::zeros(n, n));
    let s = &linv * &sys.k * linv.transpose();
    let s = (&s + s.transpose()) * 0.5;
    let eig = SymmetricEigen::new(s);
    let ltinv = linv.transpose();
    (0..n)
        .map(|k| {
            let w2 = eig.eigenvalues[k].max(0.0);
            let shape = &ltinv * eig.eigenvectors.column(k);
            let (d, share) = dominant(&sys.m, shape.iter().cloned());
            UndampedMode {
                freq_hz: w2.sqrt() / (2.0 * PI),
                shape,
                dominant: d,
                share,
            }
        })
        .collect()
}

pub fn modes(desc: &ModelDescription, p: &[f64]) -> Modes {
    let sys = LinearSystem::new(desc, p);
    let undamped = undamped_modes(&sys);
    if sys.n >= crate::frf::COST_AWARE_DOF {
        if let Some(damped) = classical_poles(&sys, &undamped) {
            return Modes { undamped, damped };
        }
    }
    let damped = general_poles(&sys);
    Modes { undamped, damped }
}

/// Undamped modes, sorted by frequency.
pub fn undamped_modes(sys: &LinearSystem) -> Vec<UndampedMode> {
    let mut undamped = if is_diagonal(&sys.m) {
        undamped_diagonal(sys)
    } else {
        undamped_general(sys)
    };
    undamped.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    undamped
}

/// Damped poles mode by mode, sorted by frequency, when `undamped` (of `sys`) diagonalise
/// its damping matrix; `None` otherwise (see [`classical`] for the test and its tolerance).
pub fn classical_poles(sys: &LinearSystem, undamped: &[UndampedMode]) -> Option<Vec<DampedPole>> {
    let mut damped = classical::classical_poles(sys, undamped)?;
    damped.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    Some(damped)
}

/// A damped pole as `modes` reports it.
fn pole(lambda: C64, dominant: Option<usize>) -> DampedPole {
    let wn = lambda.norm();
    DampedPole {
        lambda,
        freq_hz: wn / (2.0 * PI),
        damped_hz: lambda.im / (2.0 * PI),
        zeta: if wn > 0.0 { -lambda.re / wn } else { 0.0 },
        real: lambda.im == 0.0,
        dominant,
    }
}

/// Damped poles from the eigenvalues of the 2n state matrix (any damping), sorted by
/// frequency. From [`crate::frf::COST_AWARE_DOF`] DOFs on, a banded model takes each
/// pole's shape by inverse iteration on the banded quadratic pencil ([`banded`]) instead
/// of from the Schur vectors; every other model, and a banded one whose shapes miss their
/// residual check, the Schur form with vectors.
pub fn general_poles(sys: &LinearSystem) -> Vec<DampedPole> {
    let n = sys.n;
    let a = sys.state_matrix();
    if n >= crate::frf::COST_AWARE_DOF {
        if let Some(mut damped) = banded::poles(sys, &a) {
            damped.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
            return damped;
        }
    }
    let (values, vectors) = match schur_eigenvectors(&a) {
        Some((v, x)) => (v, Some(x)),
        None => (eigenvalues(&a).unwrap_or_default(), None),
    };
    let mut damped = Vec::new();
    for (k, lam) in values.iter().enumerate() {
        if lam.im < 0.0 {
            continue;
        }
        let dom = vectors
            .as_ref()
            .map(|v| dominant(&sys.m, (0..n).map(|i| v[(i, k)].norm())).0);
        damped.push(pole(*lam, dom));
    }
    damped.sort_by(|a, b| a.freq_hz.total_cmp(&b.freq_hz));
    damped
}
