//! The softest mode of `K φ = ω² M φ`: what the derivation's well-posedness check (a free
//! mode) and the statics' stability check (a buckling mode) both report to the user.

use crate::ModelDescription;
use nalgebra::{DMatrix, SymmetricEigen};

/// The eigenvalues of `M^{-1/2} K M^{-1/2}` (with M's diagonal, so the test is independent
/// of units) and the DOFs of the softest mode.
#[derive(Clone, Debug, PartialEq)]
pub struct SoftestMode {
    /// Every ω² (s⁻²), in the solver's order.
    pub omega_sq: Vec<f64>,
    /// The smallest ω².
    pub min: f64,
    /// The DOFs taking part in that mode (mass-weighted amplitude above a tenth of the
    /// largest), largest first: the bodies a user has to connect or stiffen.
    pub dofs: Vec<String>,
}

impl SoftestMode {
    /// `K φ = ω² M φ` of `desc`'s DOFs.
    pub fn of(desc: &ModelDescription, m: &DMatrix<f64>, k: &DMatrix<f64>) -> Self {
        let n = desc.n_dof();
        let s = DMatrix::from_fn(n, n, |i, j| k[(i, j)] / (m[(i, i)] * m[(j, j)]).sqrt());
        let eig = SymmetricEigen::new(s);
        let (imin, min) =
            eig.eigenvalues
                .iter()
                .copied()
                .enumerate()
                .fold(
                    (0, f64::INFINITY),
                    |a, (i, v)| if v < a.1 { (i, v) } else { a },
                );
        let mut parts: Vec<(f64, &str)> = eig
            .eigenvectors
            .column(imin)
            .iter()
            .enumerate()
            .map(|(i, x)| (x.abs() / m[(i, i)].sqrt(), desc.dofs[i].name.as_str()))
            .collect();
        parts.sort_by(|a, b| b.0.total_cmp(&a.0));
        let top = parts.first().map_or(0.0, |p| p.0);
        SoftestMode {
            omega_sq: eig.eigenvalues.iter().copied().collect(),
            min,
            dofs: parts
                .iter()
                .filter(|(x, _)| *x > 0.1 * top)
                .map(|(_, n)| n.to_string())
                .collect(),
        }
    }
}
