//! Householder reduction of a real square matrix to upper Hessenberg form, `A = Q H Qᵀ`,
//! for the large-model eigen path ([`super::large`]).
//!
//! Column-major storage throughout: every update is a dot product or an axpy over a
//! contiguous column segment, loops LLVM vectorises, so a 1200×1200 state matrix streams
//! through memory a few times per reflector instead of striding across rows.

/// A dense column-major square matrix: element (i, j) at `a[i + j n]`.
#[derive(Clone, Debug)]
pub(crate) struct Square {
    pub n: usize,
    pub a: Vec<f64>,
}

impl Square {
    pub fn identity(n: usize) -> Self {
        let mut a = vec![0.0; n * n];
        for i in 0..n {
            a[i + i * n] = 1.0;
        }
        Square { n, a }
    }

    #[inline]
    pub fn at(&self, i: usize, j: usize) -> f64 {
        self.a[i + j * self.n]
    }

    #[inline]
    pub fn set(&mut self, i: usize, j: usize, v: f64) {
        self.a[i + j * self.n] = v;
    }

    /// Column `j`, rows `from..to`.
    #[inline]
    pub fn col(&self, j: usize, from: usize, to: usize) -> &[f64] {
        &self.a[j * self.n + from..j * self.n + to]
    }

    #[inline]
    pub fn col_mut(&mut self, j: usize, from: usize, to: usize) -> &mut [f64] {
        let n = self.n;
        &mut self.a[j * n + from..j * n + to]
    }
}

#[inline(always)]
fn dot(x: &[f64], y: &[f64]) -> f64 {
    // Four independent partial sums so the loop vectorises (no bit-compatibility is owed
    // on this path: it serves only models from 2·COST_AWARE_DOF state dimensions).
    let mut s = [0.0; 4];
    let (xc, xr) = x.split_at(x.len() / 4 * 4);
    let (yc, yr) = y.split_at(xc.len());
    for (a, b) in xc.chunks_exact(4).zip(yc.chunks_exact(4)) {
        for l in 0..4 {
            s[l] += a[l] * b[l];
        }
    }
    let tail: f64 = xr.iter().zip(yr).map(|(a, b)| a * b).sum();
    (s[0] + s[1]) + (s[2] + s[3]) + tail
}

#[inline(always)]
fn axpy(alpha: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += alpha * xi;
    }
}

/// One Householder reflector `P = I − β v vᵀ` (v[0] = 1) that maps `x` onto a multiple of
/// e₁; `None` when `x` below its first entry is already zero.
#[inline(always)]
fn reflector(x: &[f64]) -> Option<(Vec<f64>, f64, f64)> {
    let tail = dot(&x[1..], &x[1..]);
    if tail == 0.0 {
        return None;
    }
    let alpha = x[0];
    let norm = (alpha * alpha + tail).sqrt();
    // The sign that avoids cancellation in v₀ = α − new.
    let new = if alpha <= 0.0 { norm } else { -norm };
    let v0 = alpha - new;
    let mut v = Vec::with_capacity(x.len());
    v.push(1.0);
    v.extend(x[1..].iter().map(|xi| xi / v0));
    let beta = -v0 / new;
    Some((v, beta, new))
}

/// The reflector of column `k` (rows `k+1..`), written into that column; identity
/// (β = 0) when the column is already reduced.
#[inline(always)]
fn take_reflector(h: &mut Square, k: usize) -> (Vec<f64>, f64) {
    let n = h.n;
    match reflector(h.col(k, k + 1, n)) {
        Some((v, beta, new)) => {
            h.set(k + 1, k, new);
            h.col_mut(k, k + 2, n).fill(0.0);
            (v, beta)
        }
        None => (vec![0.0; n - k - 1], 0.0),
    }
}

/// Reduces `h` (overwritten) to upper Hessenberg form and returns `Q` with `A = Q H Qᵀ`
/// (`None` unless `want_q`: eigenvalues alone need no Q); entries below the subdiagonal
/// are exactly zero.
///
/// Each reflector `P_k = I − β v vᵀ` acts on rows and columns `k+1..`. The right-hand
/// update of step k (`H −= β (H v) vᵀ`, needing all of `w = H v` first) is fused with the
/// left-hand update of step k+1 and with the accumulation of the next `w`: one read-write
/// pass over the trailing columns per step instead of three, which is what bounds this
/// memory-bound loop.
#[inline(always)]
pub(crate) fn reduce(h: &mut Square, want_q: bool) -> Option<Square> {
    let n = h.n;
    let mut reflectors: Vec<(usize, Vec<f64>, f64)> = Vec::new();
    if n < 3 {
        return want_q.then(|| Square::identity(n));
    }
    // Step 0's reflector and its left update; w = H[:, 1..] v.
    let (mut v, mut beta) = take_reflector(h, 0);
    let mut w = vec![0.0; n];
    for j in 1..n {
        let col = h.col_mut(j, 1, n);
        let s = beta * dot(&v, col);
        axpy(-s, &v, col);
        axpy(v[j - 1], h.col(j, 0, n), &mut w);
    }
    for k in 0..n - 2 {
        let lo = k + 1;
        // Right update of step k on column lo, which then yields reflector k + 1.
        axpy(-beta * v[0], &w, h.col_mut(lo, 0, n));
        let last = k + 3 > n - 1;
        let (v2, beta2) = if last {
            (Vec::new(), 0.0)
        } else {
            take_reflector(h, lo)
        };
        let mut w2 = vec![0.0; n];
        for j in lo + 1..n {
            let col = h.col_mut(j, 0, n);
            axpy(-beta * v[j - lo], &w, col);
            if !last {
                let part = &mut col[lo + 1..];
                let s = beta2 * dot(&v2, part);
                axpy(-s, &v2, part);
                axpy(v2[j - lo - 1], col, &mut w2);
            }
        }
        if want_q {
            reflectors.push((lo, std::mem::take(&mut v), beta));
        }
        v = v2;
        beta = beta2;
        w = w2;
    }
    if !want_q {
        return None;
    }
    // Q = P₀ P₁ … accumulated backwards: each P_k touches only the trailing block.
    let mut q = Square::identity(n);
    for (lo, v, beta) in reflectors.iter().rev() {
        for j in *lo..n {
            let col = q.col_mut(j, *lo, n);
            let s = beta * dot(v, col);
            if s != 0.0 {
                axpy(-s, v, col);
            }
        }
    }
    Some(q)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Q is orthogonal, H is Hessenberg and Q H Qᵀ reproduces A (a seeded random matrix).
    #[test]
    fn reduction_reproduces_the_matrix() {
        let n = 37;
        let mut seed = 12345_u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let a = Square {
            n,
            a: (0..n * n).map(|_| rnd()).collect(),
        };
        let mut h = a.clone();
        let q = reduce(&mut h, true).unwrap();
        for j in 0..n {
            for i in j + 2..n {
                assert_eq!(h.at(i, j), 0.0);
            }
        }
        for i in 0..n {
            for j in 0..n {
                let qtq: f64 = (0..n).map(|r| q.at(r, i) * q.at(r, j)).sum();
                assert!((qtq - f64::from(u8::from(i == j))).abs() < 1e-14);
                let back: f64 = (0..n)
                    .flat_map(|r| (0..n).map(move |s| (r, s)))
                    .map(|(r, s)| q.at(i, r) * h.at(r, s) * q.at(j, s))
                    .sum();
                assert!((back - a.at(i, j)).abs() < 1e-13, "{i},{j}");
            }
        }
    }
}
