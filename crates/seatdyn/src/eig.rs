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
mod vectors;

use crate::system::C64;
use nalgebra::{DMatrix, DVector};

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
    let mut vectors = DMatrix::<C64>::zeros(n, 2 * n);
    let mut inv_a = vec![C64::new(0.0, 0.0); 2 * n];
    // A conjugate pair's partner takes the conjugates of the first's value and vectors.
    let partner =
        |values: &[C64], idx: usize| values[idx].im < 0.0 && idx > 0 && values[idx - 1].im > 0.0;
    for idx in 0..2 * n {
        let mut lam = values[idx];
        if partner(&values, idx) {
            // The partner of the pair before: conjugate value, shape and 1/a.
            values[idx] = values[idx - 1].conj();
            let partner = vectors.column(idx - 1).map(|z| z.conj());
            vectors.set_column(idx, &partner);
            inv_a[idx] = inv_a[idx - 1].conj();
            continue;
        }
        // The displacement half of the state eigenvector [φ; λφ].
        let mut v: DVector<C64> = xs.column(idx).rows(0, n).into_owned();
        let nv = v.norm();
        if !(nv.is_finite() && nv > 0.0) {
            return Err(EigenError::NoConvergence);
        }
        v /= C64::new(nv, 0.0);
        let mv = matvec(m, &v);
        let cv = matvec(c, &v);
        let kv = matvec(k, &v);
        // Two-sided Rayleigh quotient (left = right eigenvector for symmetric M, C, K):
        // the root of φᵀQ(λ)φ = 0 nearest the Schur value sharpens λ.
        let (qa, qb, qc) = (dot(&v, &mv), dot(&v, &cv), dot(&v, &kv));
        let disc = (qb * qb - qa * qc * 4.0).sqrt();
        let r1 = (-qb + disc) / (qa * 2.0);
        let r2 = (-qb - disc) / (qa * 2.0);
        let best = if (r1 - lam).norm() < (r2 - lam).norm() {
            r1
        } else {
            r2
        };
        if (best - lam).norm() <= 1e-8 * lam.norm().max(1.0) {
            lam = if lam.im == 0.0 {
                C64::new(best.re, 0.0)
            } else {
                best
            };
        }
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
        vectors.set_column(idx, &v);
        inv_a[idx] = C64::new(1.0, 0.0) / a;
    }
    Ok(QuadraticModes {
        values,
        vectors,
        inv_a,
    })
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
    let mut h = hessenberg::Square {
        n: a.nrows(),
        a: a.as_slice().to_vec(),
    };
    hessenberg::reduce(&mut h, false);
    francis::eigenvalues(h)
}

/// `A v` for real `A`, column by column: `out += v_j · A[:, j]`, real and imaginary parts
/// in separate arrays over the column-major slice so that the loop vectorises; each part
/// gets the same products and additions in the same order as the complex loop, so the
/// eigenpairs keep their bits.
fn matvec(a: &DMatrix<f64>, v: &DVector<C64>) -> DVector<C64> {
    let n = a.nrows();
    let (mut re, mut im) = (vec![0.0; n], vec![0.0; n]);
    if n > 0 {
        for (col, vj) in a.as_slice().chunks_exact(n).zip(v.as_slice()) {
            for ((r, i), aij) in re.iter_mut().zip(im.iter_mut()).zip(col) {
                *r += vj.re * aij;
                *i += vj.im * aij;
            }
        }
    }
    DVector::from_fn(n, |i, _| C64::new(re[i], im[i]))
}

/// Unconjugated dot product `xᵀ y`, summed from zero in order (as `Sum` does).
fn dot(x: &DVector<C64>, y: &DVector<C64>) -> C64 {
    (x.as_slice().iter().zip(y.as_slice())).fold(C64::new(0.0, 0.0), |acc, (a, b)| acc + a * b)
}

#[cfg(test)]
mod helper_tests {
    use super::*;

    /// The slice helpers give the bits of the nalgebra-iterator formulation they replaced.
    #[test]
    fn matvec_and_dot_keep_their_bits() {
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            s = s
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for n in [1, 3, 20, 33] {
            let a = DMatrix::from_fn(n, n, |_, _| next() * 1e3);
            let v = DVector::from_fn(n, |_, _| C64::new(next(), next() * 1e-3));
            let mut reference = DVector::<C64>::zeros(n);
            for j in 0..n {
                for i in 0..n {
                    reference[i] += v[j] * a[(i, j)];
                }
            }
            let got = matvec(&a, &v);
            let bits = |z: &C64| (z.re.to_bits(), z.im.to_bits());
            assert!(got
                .iter()
                .zip(reference.iter())
                .all(|(p, q)| bits(p) == bits(q)));
            let d: C64 = v.iter().zip(got.iter()).map(|(p, q)| p * q).sum();
            assert_eq!(bits(&dot(&v, &got)), bits(&d));
        }
    }
}
