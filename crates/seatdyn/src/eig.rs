//! Eigen-decomposition of the real state matrix `A` (non-symmetric, non-proportional damping),
//! and the modal expansion of the symmetric second-order system used for fast frequency
//! response ([`QuadraticModes`]).
//!
//! nalgebra gives the real Schur form and the complex eigenvalues of a general matrix but no
//! eigenvectors. [`schur_eigenvectors`] back-substitutes on the quasi-triangular factor (as
//! LAPACK's trevc does) and takes exact conjugates for the partner of each complex pair, so
//! real inputs give real outputs; [`quadratic_modes`] checks every eigenpair before use.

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
    let schur = nalgebra::linalg::Schur::try_new(a.clone(), 1e-14, 10_000)?;
    let mut ev: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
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
    for idx in 0..2 * n {
        let mut lam = values[idx];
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
/// vector the exact conjugate.
///
/// From [`large::LARGE_STATE`] rows on (state matrices of models with `COST_AWARE_DOF`
/// DOFs or more) the decomposition is this crate's own ([`large`]), several times faster
/// than nalgebra's generic `Schur` there; below, nalgebra's, so shipped models keep their
/// bits.
pub fn schur_eigenvectors(a: &DMatrix<f64>) -> Option<(Vec<C64>, DMatrix<C64>)> {
    let n = a.nrows();
    if n >= large::LARGE_STATE {
        return large::schur_eigenvectors(a);
    }
    let (q, t) = nalgebra::linalg::Schur::try_new(a.clone(), 1e-14, 10_000)?.unpack();
    let tnorm = t
        .iter()
        .fold(0.0_f64, |m, x| m.max(x.abs()))
        .max(f64::MIN_POSITIVE);
    let small = 1e-14 * tnorm;
    // Diagonal blocks.
    let mut blocks = Vec::new();
    let mut i = 0;
    while i < n {
        if i + 1 < n && t[(i + 1, i)].abs() > 0.0 {
            blocks.push((i, 2));
            i += 2;
        } else {
            blocks.push((i, 1));
            i += 1;
        }
    }
    let guard = |z: C64| {
        if z.norm() < small {
            C64::new(small, 0.0)
        } else {
            z
        }
    };
    let mut values = Vec::with_capacity(n);
    let mut vecs = DMatrix::<C64>::zeros(n, n);
    let mut col = 0;
    for (bi, &(k0, size)) in blocks.iter().enumerate() {
        // Eigenvalues of this block and the block part of y.
        let mut own: Vec<(C64, Vec<C64>)> = Vec::new();
        if size == 1 {
            own.push((C64::new(t[(k0, k0)], 0.0), vec![C64::new(1.0, 0.0)]));
        } else {
            let (p, b, c, d) = (
                t[(k0, k0)],
                t[(k0, k0 + 1)],
                t[(k0 + 1, k0)],
                t[(k0 + 1, k0 + 1)],
            );
            let tr = 0.5 * (p + d);
            let det = p * d - b * c;
            let disc = tr * tr - det;
            let lams: Vec<C64> = if disc < 0.0 {
                let l = C64::new(tr, (-disc).sqrt());
                vec![l, l.conj()]
            } else {
                let r = disc.sqrt();
                vec![C64::new(tr + r, 0.0), C64::new(tr - r, 0.0)]
            };
            for l in lams {
                // Null vector of [[p − λ, b], [c, d − λ]].
                let y = if b.abs() >= c.abs() {
                    vec![C64::new(b, 0.0), l - p]
                } else {
                    vec![l - d, C64::new(c, 0.0)]
                };
                own.push((l, y));
            }
        }
        let conj_pair = size == 2 && own[0].0.im != 0.0;
        for (which, (lam, yb)) in own.into_iter().enumerate() {
            if conj_pair && which == 1 {
                // exact conjugate of the previous column
                let prev = vecs.column(col - 1).map(|z| z.conj());
                vecs.set_column(col, &prev);
                values.push(lam);
                col += 1;
                continue;
            }
            let mut y = vec![C64::new(0.0, 0.0); n];
            for (r, v) in yb.iter().enumerate() {
                y[k0 + r] = *v;
            }
            // Back substitution over the blocks above.
            for &(i0, sz) in blocks[..bi].iter().rev() {
                let rhs = |row: usize, y: &[C64]| -> C64 {
                    -(i0 + sz..n).map(|j| y[j] * t[(row, j)]).sum::<C64>()
                };
                if sz == 1 {
                    let r0 = rhs(i0, &y);
                    y[i0] = r0 / guard(C64::new(t[(i0, i0)], 0.0) - lam);
                } else {
                    let (r0, r1) = (rhs(i0, &y), rhs(i0 + 1, &y));
                    let a11 = C64::new(t[(i0, i0)], 0.0) - lam;
                    let a12 = C64::new(t[(i0, i0 + 1)], 0.0);
                    let a21 = C64::new(t[(i0 + 1, i0)], 0.0);
                    let a22 = C64::new(t[(i0 + 1, i0 + 1)], 0.0) - lam;
                    let det = guard(a11 * a22 - a12 * a21);
                    y[i0] = (r0 * a22 - a12 * r1) / det;
                    y[i0 + 1] = (a11 * r1 - a21 * r0) / det;
                }
            }
            let yv = DVector::from_vec(y);
            let mut x = DVector::<C64>::zeros(n);
            for j in 0..n {
                if yv[j] != C64::new(0.0, 0.0) {
                    for r in 0..n {
                        x[r] += yv[j] * q[(r, j)];
                    }
                }
            }
            let nx = x.norm();
            if !(nx.is_finite() && nx > 0.0) {
                return None;
            }
            x /= C64::new(nx, 0.0);
            vecs.set_column(col, &x);
            values.push(lam);
            col += 1;
        }
    }
    Some((values, vecs))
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
