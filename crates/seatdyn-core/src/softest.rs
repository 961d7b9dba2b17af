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
        if desc.n_dof() > crate::sparse::DENSE_DOFS {
            if let Some(mode) = Self::sparse(desc, m, k) {
                return mode;
            }
        }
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
        let amplitude: Vec<f64> = eig
            .eigenvectors
            .column(imin)
            .iter()
            .enumerate()
            .map(|(i, x)| x.abs() / m[(i, i)].sqrt())
            .collect();
        SoftestMode {
            omega_sq: eig.eigenvalues.iter().copied().collect(),
            min,
            dofs: Self::taking_part(desc, &amplitude),
        }
    }

    /// The same from the sparse extremes (`crate::sparse::extremes`) for a large model:
    /// `omega_sq` then holds only the smallest and the largest ω². `None` where the band
    /// is too wide or a value is not finite (the dense decomposition then decides).
    fn sparse(desc: &ModelDescription, m: &DMatrix<f64>, k: &DMatrix<f64>) -> Option<Self> {
        let n = desc.n_dof();
        let d: Vec<f64> = (0..n).map(|i| m[(i, i)].sqrt()).collect();
        let triplets = (0..n).flat_map(|j| {
            k.column(j)
                .iter()
                .enumerate()
                .filter(|(_, v)| **v != 0.0)
                .map(move |(i, v)| (i, j, *v))
                .collect::<Vec<_>>()
        });
        let s = crate::sparse::SparseSym::from_triplets(n, triplets).scaled(&d);
        let x = crate::sparse::extremes(&s)?;
        let amplitude: Vec<f64> = x
            .softest
            .iter()
            .zip(&d)
            .map(|(v, di)| v.abs() / di)
            .collect();
        Some(SoftestMode {
            omega_sq: vec![x.min, x.max],
            min: x.min,
            dofs: Self::taking_part(desc, &amplitude),
        })
    }

    /// The DOFs whose mass-weighted amplitude exceeds a tenth of the largest, largest first.
    fn taking_part(desc: &ModelDescription, amplitude: &[f64]) -> Vec<String> {
        let mut parts: Vec<(f64, &str)> = amplitude
            .iter()
            .zip(&desc.dofs)
            .map(|(x, d)| (*x, d.name.as_str()))
            .collect();
        parts.sort_by(|a, b| b.0.total_cmp(&a.0));
        let top = parts.first().map_or(0.0, |p| p.0);
        parts
            .iter()
            .filter(|(x, _)| *x > 0.1 * top)
            .map(|(_, n)| n.to_string())
            .collect()
    }
}
