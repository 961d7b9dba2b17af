//! Eigen-decomposition of the real state matrix `A` (non-symmetric, non-proportional damping),
//! and the modal expansion of the symmetric second-order system used for fast frequency
//! response ([`QuadraticModes`]).
//!
//! One implementation at every size (issue 21: the report is held to 1e-12, no longer to
//! nalgebra's bits): own Householder Hessenberg reduction ([`hessenberg`]) and Francis
//! double-shift QR ([`francis`]); with Schur vectors and back substitution on the
//! quasi-triangular factor ([`vectors`], as LAPACK's trevc) for [`schur_eigenvectors`] and
//! [`quadratic_modes`], without them (the window alone updated, about half the work) for
//! [`eigenvalues`]. (Eigenvalues alone plus each pole's shape by inverse iteration on the
//! n × n quadratic matrix, 8 poles per vector lane, measured slower on case3-21: 83 + 74 µs
//! against 137 µs for the Schur vectors.)

mod francis;
mod hessenberg;
mod large;
// The kernels compiled per instruction set, chosen at run time (the crate denies `unsafe`).
#[allow(unsafe_code)]
mod simd;
mod vectors;

use crate::system::C64;
use nalgebra::DMatrix;

/// Why a decomposition was refused (callers fall back to direct solves).
#[derive(Clone, Debug, PartialEq)]
pub enum EigenError {
    NoConvergence,
    IllConditioned(f64),
}

/// Eigenvalues of a real square matrix, conjugate pairs adjacent (positive imaginary first),
/// sorted by modulus.
pub fn eigenvalues(a: &DMatrix<f64>) -> Option<Vec<C64>> {
    let mut ev = unsorted_eigenvalues(a)?;
    // Pair conjugates exactly: keep the upper half-plane values and mirror them.
    let scale = ev.iter().map(|z| z.norm()).fold(0.0, f64::max).max(1.0);
    let mut out = Vec::with_capacity(ev.len());
    ev.sort_by(|x, y| x.norm().total_cmp(&y.norm()).then(y.im.total_cmp(&x.im)));
    let mut used = vec![false; ev.len()];
    for i in 0..ev.len() {
        if used[i] {
            continue;
        }
        used[i] = true;
        let z = ev[i];
        if z.im.abs() <= 1e-12 * scale {
            out.push(C64::new(z.re, 0.0));
            continue;
        }
        // find its conjugate partner
        let j = (0..ev.len()).filter(|&j| !used[j]).min_by(|&p, &q| {
            (ev[p] - z.conj())
                .norm()
                .total_cmp(&(ev[q] - z.conj()).norm())
        })?;
        used[j] = true;
        let up = if z.im > 0.0 { z } else { z.conj() };
        let up = C64::new(0.5 * (up.re + ev[j].re), 0.5 * (up.im + ev[j].im.abs()));
        out.push(up);
        out.push(up.conj());
    }
    Some(out)
}

/// Modes of the quadratic eigenproblem `(λ²M + λC + K) φ = 0` with symmetric M, C, K.
///
/// For symmetric matrices the left eigenvectors equal the right ones (transposed, not
/// conjugated), which gives the expansion over all 2n poles
///
/// ```text
/// (s²M + sC + K)⁻¹ = Σ_k φ_k φ_kᵀ / (a_k (s − λ_k)),   a_k = φ_kᵀ (2λ_k M + C) φ_k
/// ```
///
/// without inverting the 2n×2n eigenvector matrix. Eigenpairs come from the Schur form of
/// the state matrix (φ is the displacement half of its eigenvector), the eigenvalue then
/// sharpened by the two-sided Rayleigh quotient. The expansion is verified (`‖Q(λ_k) φ_k‖`,
/// and `a_k` away from zero) before use.
#[derive(Clone, Debug)]
pub struct QuadraticModes {
    pub values: Vec<C64>,
    /// Column k: φ_k (unit norm; conjugate pairs adjacent).
    pub vectors: DMatrix<C64>,
    /// 1 / a_k.
    pub inv_a: Vec<C64>,
}

pub fn quadratic_modes(
    m: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &DMatrix<f64>,
    a_state: &DMatrix<f64>,
) -> Result<QuadraticModes, EigenError> {
    let n = m.nrows();
    let (mut values, xs) = schur_eigenvectors(a_state).ok_or(EigenError::NoConvergence)?;
    if values.len() != 2 * n {
        return Err(EigenError::NoConvergence);
    }
    let scale = values.iter().map(|z| z.norm()).fold(1.0, f64::max);
    let knorm = k.iter().fold(0.0_f64, |a, x| a.max(x.abs())).max(1.0);
    // A conjugate pair's partner takes the conjugates of the first's value and vectors.
    let partner =
        |values: &[C64], idx: usize| values[idx].im < 0.0 && idx > 0 && values[idx - 1].im > 0.0;
    let is_partner: Vec<bool> = (0..2 * n).map(|i| partner(&values, i)).collect();
    let own: Vec<usize> = (0..2 * n).filter(|&i| !is_partner[i]).collect();
    // The displacement halves of the state eigenvectors [φ; λφ], unit norm, as the real
    // n × 2m matrix [Re φ | Im φ]: M, C and K applied to all of them in three real
    // products instead of 3m complex matrix-vector products.
    let nm = own.len();
    let vv = displacement_halves(&xs, &own, n)?;
    let (mvv, cvv, kvv) = (m * &vv, c * &vv, k * &vv);
    let cplx = |x: &DMatrix<f64>, col: usize| -> Vec<C64> {
        (0..n)
            .map(|i| C64::new(x[(i, col)], x[(i, nm + col)]))
            .collect()
    };
    let mut vectors = DMatrix::<C64>::zeros(n, 2 * n);
    let mut inv_a = vec![C64::new(0.0, 0.0); 2 * n];
    for (col, &idx) in own.iter().enumerate() {
        let mut lam = values[idx];
        let (v, mv, cv, kv) = (
            cplx(&vv, col),
            cplx(&mvv, col),
            cplx(&cvv, col),
            cplx(&kvv, col),
        );
        // Two-sided Rayleigh quotient (left = right eigenvector for symmetric M, C, K):
        // the root of φᵀQ(λ)φ = 0 nearest the Schur value sharpens λ.
        let (qa, qb, qc) = (dot(&v, &mv), dot(&v, &cv), dot(&v, &kv));
        lam = rayleigh_sharpened(lam, (qa, qb, qc));
        // Residual of the eigenpair, relative to the stiffness scale.
        let r: f64 = (0..n)
            .map(|i| (mv[i] * lam * lam + cv[i] * lam + kv[i]).norm_sqr())
            .sum::<f64>()
            .sqrt();
        if !(r <= 1e-7 * knorm * (1.0 + lam.norm_sqr() / scale)) {
            return Err(EigenError::NoConvergence);
        }
        // qa = φᵀMφ and qb = φᵀCφ from above: a = 2λ qa + qb.
        let a = qa * (lam * 2.0) + qb;
        if !(a.norm() > 1e-12 * knorm / scale) {
            return Err(EigenError::IllConditioned(f64::INFINITY));
        }
        values[idx] = lam;
        inv_a[idx] = C64::new(1.0, 0.0) / a;
        for (i, z) in v.iter().enumerate() {
            vectors[(i, idx)] = *z;
        }
        if idx + 1 < 2 * n && is_partner[idx + 1] {
            // The partner of this pair: conjugate value, shape and 1/a.
            values[idx + 1] = lam.conj();
            inv_a[idx + 1] = inv_a[idx].conj();
            for (i, z) in v.iter().enumerate() {
                vectors[(i, idx + 1)] = z.conj();
            }
        }
    }
    Ok(QuadraticModes {
        values,
        vectors,
        inv_a,
    })
}

/// The displacement halves `φ` of the state eigenvectors `xs` in columns `own`, each scaled
/// to unit norm, as the real n × 2m matrix `[Re φ | Im φ]`.
fn displacement_halves(
    xs: &DMatrix<C64>,
    own: &[usize],
    n: usize,
) -> Result<DMatrix<f64>, EigenError> {
    let nm = own.len();
    let mut vv = DMatrix::<f64>::zeros(n, 2 * nm);
    for (col, &idx) in own.iter().enumerate() {
        let v = xs.column(idx);
        let nv = v.rows(0, n).norm();
        if !(nv.is_finite() && nv > 0.0) {
            return Err(EigenError::NoConvergence);
        }
        for i in 0..n {
            vv[(i, col)] = v[i].re / nv;
            vv[(i, nm + col)] = v[i].im / nv;
        }
    }
    Ok(vv)
}

/// `lam` moved to the root of `φᵀQ(λ)φ = qa λ² + qb λ + qc = 0` nearest it, when that root
/// is within 1e-8 (relative) of it; a real `lam` stays real.
fn rayleigh_sharpened(lam: C64, (qa, qb, qc): (C64, C64, C64)) -> C64 {
    let disc = csqrt(qb * qb - qa * qc * 4.0);
    let r1 = (-qb + disc) / (qa * 2.0);
    let r2 = (-qb - disc) / (qa * 2.0);
    let best = if (r1 - lam).norm() < (r2 - lam).norm() {
        r1
    } else {
        r2
    };
    if !((best - lam).norm() <= 1e-8 * lam.norm().max(1.0)) {
        return lam;
    }
    if lam.im == 0.0 {
        C64::new(best.re, 0.0)
    } else {
        best
    }
}

/// The principal square root `√z` in Cartesian form (no trigonometry; the branch that avoids
/// cancellation in the real or imaginary part).
fn csqrt(z: C64) -> C64 {
    let r = z.norm();
    if r == 0.0 {
        return C64::new(0.0, 0.0);
    }
    if z.re >= 0.0 {
        let t = (0.5 * (r + z.re)).sqrt();
        C64::new(t, z.im / (2.0 * t))
    } else {
        let t = (0.5 * (r - z.re)).sqrt();
        C64::new(z.im.abs() / (2.0 * t), t.copysign(z.im))
    }
}

/// Eigenvalues and right eigenvectors of a real matrix from its real Schur form
/// `A = Q T Qᵀ` by back substitution on the quasi-triangular `T` (as LAPACK's trevc does),
/// then `x = Q y`. Complex pairs are adjacent, positive imaginary part first, the partner's
/// vector the exact conjugate; every vector has unit norm. `None` if the QR iteration does
/// not converge.
pub fn schur_eigenvectors(a: &DMatrix<f64>) -> Option<(Vec<C64>, DMatrix<C64>)> {
    large::schur_eigenvectors(a)
}

/// The eigenvalues of `a` in the order of its Schur form's diagonal blocks (complex pairs
/// adjacent, positive imaginary part first): Hessenberg reduction and QR without vectors.
pub(crate) fn unsorted_eigenvalues(a: &DMatrix<f64>) -> Option<Vec<C64>> {
    if !a.is_square() || a.iter().any(|x| !x.is_finite()) {
        return None;
    }
    simd::eigenvalues(a, simd::best_isa())
}

/// Unconjugated dot product `xᵀ y`, summed from zero in order.
fn dot(x: &[C64], y: &[C64]) -> C64 {
    (x.iter().zip(y)).fold(C64::new(0.0, 0.0), |acc, (a, b)| acc + a * b)
}

#[cfg(test)]
mod helper_tests {
    use super::*;

    /// The Cartesian square root squares back to its argument and agrees with num-complex's
    /// polar one (principal branch, both signs of the imaginary part, the negative real
    /// axis, tiny and huge moduli).
    #[test]
    fn cartesian_sqrt_is_the_principal_root() {
        let zs = [
            C64::new(4.0, 0.0),
            C64::new(-4.0, 0.0),
            C64::new(-4.0, -0.0),
            C64::new(3.0, 4.0),
            C64::new(3.0, -4.0),
            C64::new(-3.0, 4.0),
            C64::new(-3.0, -4.0),
            C64::new(-1e6, 1e-9),
            C64::new(1e-200, -3e-201),
            C64::new(7e150, -2e151),
            C64::new(0.0, 2.0),
        ];
        for z in zs {
            let r = csqrt(z);
            assert!(
                (r * r - z).norm() <= 4.0 * f64::EPSILON * z.norm(),
                "{z}: {r}"
            );
            assert!(r.re >= 0.0, "{z}: {r}");
            let reference = z.sqrt();
            assert!(
                (r - reference).norm() <= 4.0 * f64::EPSILON * r.norm(),
                "{z}: {r} vs {reference}"
            );
        }
        assert_eq!(csqrt(C64::new(0.0, 0.0)), C64::new(0.0, 0.0));
    }
}
