//! Right eigenvectors from a real Schur form `A = Z T Zᵀ`: back substitution on the
//! quasi-triangular `T` (the logic of [`super::schur_eigenvectors`], as LAPACK's trevc),
//! then `X = Z Y` as one real matrix product.
//!
//! The substitution is column-oriented: once a block's entries of `y` are known, their
//! columns of `T` (above the block) are subtracted from the right-hand side at once,
//! contiguous axpys instead of row sums across a column-major matrix. A complex pair is
//! solved once (the partner is the conjugate) and `Y` is stored real, `Re y` and `Im y` in
//! adjacent columns, so that `Z Y` is a real product.

use super::hessenberg::Square;
use crate::system::C64;
use nalgebra::DMatrix;

/// Diagonal blocks `(start, size)` of a quasi-triangular matrix.
#[inline(always)]
pub(super) fn blocks(t: &Square) -> Vec<(usize, usize)> {
    let n = t.n;
    let mut out = Vec::new();
    let mut i = 0;
    while i < n {
        if i + 1 < n && t.at(i + 1, i) != 0.0 {
            out.push((i, 2));
            i += 2;
        } else {
            out.push((i, 1));
            i += 1;
        }
    }
    out
}

/// Eigenvalues of a diagonal block and each one's null vector of `T_block − λ I`
/// (as [`super::schur_eigenvectors`]): positive imaginary part first for a complex pair.
#[inline(always)]
pub(super) fn block_eigen(t: &Square, k0: usize, size: usize) -> Vec<(C64, [C64; 2])> {
    let one = C64::new(1.0, 0.0);
    if size == 1 {
        return vec![(C64::new(t.at(k0, k0), 0.0), [one, C64::new(0.0, 0.0)])];
    }
    let (p, b, c, d) = (
        t.at(k0, k0),
        t.at(k0, k0 + 1),
        t.at(k0 + 1, k0),
        t.at(k0 + 1, k0 + 1),
    );
    let tr = 0.5 * (p + d);
    let disc = tr * tr - (p * d - b * c);
    let lams = if disc < 0.0 {
        let l = C64::new(tr, (-disc).sqrt());
        vec![l, l.conj()]
    } else {
        let r = disc.sqrt();
        vec![C64::new(tr + r, 0.0), C64::new(tr - r, 0.0)]
    };
    lams.into_iter()
        .map(|l| {
            let y = if b.abs() >= c.abs() {
                [C64::new(b, 0.0), l - p]
            } else {
                [l - d, C64::new(c, 0.0)]
            };
            (l, y)
        })
        .collect()
}

/// `y` of one eigenvalue `lam` of the block at `k0` (entries `0..k0 + size`, the rest zero),
/// split into real and imaginary parts.
#[inline(always)]
fn back_substitute(
    t: &Square,
    blocks: &[(usize, usize)],
    bi: usize,
    lam: C64,
    own: [C64; 2],
    small: f64,
) -> (Vec<f64>, Vec<f64>) {
    let (k0, size) = blocks[bi];
    let len = k0 + size;
    let mut yr = vec![0.0; len];
    let mut yi = vec![0.0; len];
    for r in 0..size {
        yr[k0 + r] = own[r].re;
        yi[k0 + r] = own[r].im;
    }
    // rhs[i] = −Σ_{j solved} T[i, j] y_j for the rows not yet solved.
    let mut rr = vec![0.0; k0];
    let mut ri = vec![0.0; k0];
    let subtract =
        |j: usize, upto: usize, yr: &[f64], yi: &[f64], rr: &mut [f64], ri: &mut [f64]| {
            let col = t.col(j, 0, upto);
            let (a, b) = (yr[j], yi[j]);
            for ((x, y), tij) in rr[..upto].iter_mut().zip(ri[..upto].iter_mut()).zip(col) {
                *x -= a * tij;
                *y -= b * tij;
            }
        };
    for j in k0..len {
        subtract(j, k0, &yr, &yi, &mut rr, &mut ri);
    }
    let guard = |z: C64| {
        if z.norm() < small {
            C64::new(small, 0.0)
        } else {
            z
        }
    };
    for &(i0, sz) in blocks[..bi].iter().rev() {
        let r0 = C64::new(rr[i0], ri[i0]);
        if sz == 1 {
            let y = r0 / guard(C64::new(t.at(i0, i0), 0.0) - lam);
            (yr[i0], yi[i0]) = (y.re, y.im);
        } else {
            let r1 = C64::new(rr[i0 + 1], ri[i0 + 1]);
            let a11 = C64::new(t.at(i0, i0), 0.0) - lam;
            let a12 = C64::new(t.at(i0, i0 + 1), 0.0);
            let a21 = C64::new(t.at(i0 + 1, i0), 0.0);
            let a22 = C64::new(t.at(i0 + 1, i0 + 1), 0.0) - lam;
            let det = guard(a11 * a22 - a12 * a21);
            let y0 = (r0 * a22 - a12 * r1) / det;
            let y1 = (a11 * r1 - a21 * r0) / det;
            (yr[i0], yi[i0]) = (y0.re, y0.im);
            (yr[i0 + 1], yi[i0 + 1]) = (y1.re, y1.im);
        }
        for j in i0..i0 + sz {
            subtract(j, i0, &yr, &yi, &mut rr, &mut ri);
        }
    }
    (yr, yi)
}

/// Eigenvalues and unit right eigenvectors of `A = Z T Zᵀ`, in the order of T's diagonal
/// blocks; complex pairs adjacent, positive imaginary part first, the partner's vector the
/// exact conjugate. `None` if a vector is not finite.
#[inline(always)]
pub(crate) fn eigenvectors(t: &Square, z: &Square) -> Option<(Vec<C64>, DMatrix<C64>)> {
    let n = t.n;
    let tnorm =
        t.a.iter()
            .fold(0.0_f64, |m, x| m.max(x.abs()))
            .max(f64::MIN_POSITIVE);
    let small = 1e-14 * tnorm;
    let blocks = blocks(t);
    let mut y = DMatrix::<f64>::zeros(n, n);
    let mut values = Vec::with_capacity(n);
    // Whether column c of Y is the real part of a pair whose imaginary part is column c + 1.
    let mut pair = vec![false; n];
    let mut col = 0;
    for (bi, &(k0, size)) in blocks.iter().enumerate() {
        let own = block_eigen(t, k0, size);
        let conj_pair = size == 2 && own[0].0.im != 0.0;
        for (which, (lam, yb)) in own.into_iter().enumerate() {
            values.push(lam);
            if conj_pair && which == 1 {
                col += 1;
                continue;
            }
            let (yr, yi) = back_substitute(t, &blocks, bi, lam, yb, small);
            y.column_mut(col).rows_mut(0, yr.len()).copy_from_slice(&yr);
            if conj_pair {
                pair[col] = true;
                y.column_mut(col + 1)
                    .rows_mut(0, yi.len())
                    .copy_from_slice(&yi);
            }
            col += 1;
        }
    }
    let x = DMatrix::from_column_slice(n, n, &z.a) * y;
    let mut vecs = DMatrix::<C64>::zeros(n, n);
    let mut c = 0;
    while c < n {
        let im = pair[c].then(|| x.column(c + 1));
        let v: Vec<C64> = (0..n)
            .map(|r| C64::new(x[(r, c)], im.as_ref().map_or(0.0, |m| m[r])))
            .collect();
        let nv = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        if !(nv.is_finite() && nv > 0.0) {
            return None;
        }
        for (r, z) in v.iter().enumerate() {
            vecs[(r, c)] = z / nv;
        }
        if pair[c] {
            for r in 0..n {
                vecs[(r, c + 1)] = vecs[(r, c)].conj();
            }
            c += 2;
        } else {
            c += 1;
        }
    }
    Some((values, vecs))
}
