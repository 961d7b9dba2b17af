//! The eigen-decomposition with vectors: own Householder Hessenberg reduction, Francis
//! double-shift QR and column-oriented eigenvectors, each pass over contiguous column
//! segments (several times faster than nalgebra's generic `Schur`, which it replaced at
//! every size in issue 21).

use super::simd;
use crate::system::C64;
use nalgebra::DMatrix;

/// Eigenvalues and unit right eigenvectors of a real square matrix (conventions of
/// [`super::schur_eigenvectors`]), or `None` if the QR iteration does not converge.
pub(crate) fn schur_eigenvectors(a: &DMatrix<f64>) -> Option<(Vec<C64>, DMatrix<C64>)> {
    simd::schur_eigenvectors(a, simd::best_isa())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn random(n: usize, seed: u64) -> DMatrix<f64> {
        let mut s = seed;
        DMatrix::from_fn(n, n, |_, _| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        })
    }

    /// Eigenvalue sets equal nalgebra's to 1e-10 relative (matched greedily) and every pair
    /// satisfies `‖A x − λ x‖ ≤ 1e-10 ‖A‖` with `‖x‖ = 1`, on random matrices of both
    /// parities of size (odd sizes force a real eigenvalue).
    #[test]
    fn random_matrices_match_nalgebra() {
        for (n, seed) in [(7, 1), (40, 2), (121, 3), (250, 4)] {
            let a = random(n, seed);
            let (values, x) = schur_eigenvectors(&a).expect("converges");
            let reference = nalgebra::linalg::Schur::new(a.clone()).complex_eigenvalues();
            let anorm = a.iter().map(|v| v * v).sum::<f64>().sqrt();
            let mut used = vec![false; n];
            for lam in &values {
                let (j, d) = reference
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| !used[*j])
                    .map(|(j, r)| (j, (r - lam).norm()))
                    .min_by(|p, q| p.1.total_cmp(&q.1))
                    .unwrap();
                used[j] = true;
                assert!(
                    d <= 1e-10 * lam.norm().max(1e-3 * anorm),
                    "n = {n}: {lam} off by {d:e}"
                );
            }
            let xc = &x;
            let ac = a.map(|v| C64::new(v, 0.0));
            let ax = &ac * xc;
            for (k, lam) in values.iter().enumerate() {
                let r = (ax.column(k) - xc.column(k) * *lam).norm();
                assert!(r <= 1e-10 * anorm, "n = {n}, λ = {lam}: residual {r:e}");
                assert!((xc.column(k).norm() - 1.0).abs() < 1e-12);
            }
            // Conjugate pairs adjacent, upper one first, vectors conjugate.
            let mut k = 0;
            while k < n {
                if values[k].im != 0.0 {
                    assert!(values[k].im > 0.0 && values[k + 1] == values[k].conj());
                    assert_eq!(xc.column(k + 1), xc.column(k).map(|z| z.conj()));
                    k += 2;
                } else {
                    k += 1;
                }
            }
        }
    }

    /// A matrix with known eigenvalues (a rotation block, a Jordan-free real spectrum and a
    /// zero): block diagonal `diag(R(θ)·2, 3, −1, 0)` hidden by an orthogonal similarity.
    #[test]
    fn known_spectrum_through_a_similarity() {
        let n = 5;
        let (c, s) = (0.6_f64, 0.8_f64);
        let mut d = DMatrix::<f64>::zeros(n, n);
        d[(0, 0)] = 2.0 * c;
        d[(0, 1)] = -2.0 * s;
        d[(1, 0)] = 2.0 * s;
        d[(1, 1)] = 2.0 * c;
        d[(2, 2)] = 3.0;
        d[(3, 3)] = -1.0;
        let q = random(n, 9).qr().q();
        let a = &q * d * q.transpose();
        let (values, _) = schur_eigenvectors(&a).unwrap();
        for want in [
            C64::new(1.2, 1.6),
            C64::new(1.2, -1.6),
            C64::new(3.0, 0.0),
            C64::new(-1.0, 0.0),
            C64::new(0.0, 0.0),
        ] {
            assert!(
                values.iter().any(|v| (v - want).norm() < 1e-13),
                "{want} not in {values:?}"
            );
        }
    }
}
