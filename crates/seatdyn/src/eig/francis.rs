//! Francis double-shift QR iteration on an upper Hessenberg matrix, with deflation and the
//! orthogonal transformations accumulated: `H = Z T Zᵀ` with `T` quasi-triangular (the
//! real Schur form: 1×1 blocks for real eigenvalues, 2×2 blocks for complex pairs).
//!
//! This is the classic EISPACK `hqr2` iteration (as in JAMA), stopped before its
//! eigenvector stage (that is [`super::vectors`]): Wilkinson's exceptional shifts after 10
//! and 30 iterations without deflation, the search for two consecutive small subdiagonal
//! entries to start the bulge lower, 3×3 reflectors chased down the window. In column-major
//! storage the right-hand updates (columns k..k+2 of H and of Z) are contiguous streams and
//! the left-hand update reads three adjacent entries per column.

use super::hessenberg::Square;

/// The Schur form of a Hessenberg matrix.
pub(crate) struct Schur {
    pub t: Square,
    pub z: Square,
}

/// State of the iteration over the active window `l..=hi`.
struct Iteration {
    h: Square,
    /// The Schur vectors, or `None` for eigenvalues alone: then every transformation is
    /// applied to the active window only (LAPACK's `wantt = wantz = false`), about a third
    /// of the work, and only T's diagonal blocks are meaningful.
    z: Option<Square>,
    exshift: f64,
    norm: f64,
}

const EPS: f64 = f64::EPSILON;

/// Iterations without deflation after which the iteration gives up (LAPACK allows 30 per
/// eigenvalue); exceptional shifts come every 10.
const MAX_STALL: usize = 100;

/// `h` Hessenberg, `z` the transformation that produced it (`A = z h zᵀ`): the real Schur
/// form of A with its Schur vectors, or `None` if an eigenvalue does not converge.
#[inline(always)]
pub(crate) fn schur(h: Square, z: Square) -> Option<Schur> {
    let (t, z) = iterate(h, Some(z))?;
    Some(Schur { t, z: z? })
}

/// The eigenvalues of a Hessenberg matrix (conventions of [`super::vectors::block_eigen`]:
/// diagonal block by diagonal block, a complex pair's positive imaginary part first).
#[inline(always)]
pub(crate) fn eigenvalues(h: Square) -> Option<Vec<crate::system::C64>> {
    let (t, _) = iterate(h, None)?;
    let blocks = super::vectors::blocks(&t);
    Some(
        blocks
            .iter()
            .flat_map(|&(k0, size)| super::vectors::block_eigen(&t, k0, size))
            .map(|(lam, _)| lam)
            .collect(),
    )
}

/// The QR iteration to convergence: the quasi-triangular T (only its diagonal blocks
/// without `z`) and the accumulated `z`.
#[inline(always)]
fn iterate(h: Square, z: Option<Square>) -> Option<(Square, Option<Square>)> {
    let n = h.n;
    let norm = (0..n)
        .map(|j| {
            h.col(j, 0, (j + 2).min(n))
                .iter()
                .map(|x| x.abs())
                .sum::<f64>()
        })
        .sum::<f64>();
    let mut it = Iteration {
        h,
        z,
        exshift: 0.0,
        norm,
    };
    let mut hi = n as isize - 1;
    let mut stall = 0;
    while hi >= 0 {
        let hu = hi as usize;
        let l = it.small_subdiagonal(hu);
        if l == hu {
            let v = it.h.at(hu, hu) + it.exshift;
            it.h.set(hu, hu, v);
            hi -= 1;
            stall = 0;
        } else if l + 1 == hu {
            it.two_roots(hu);
            hi -= 2;
            stall = 0;
        } else {
            stall += 1;
            if stall > MAX_STALL {
                return None;
            }
            it.double_step(l, hu, stall);
        }
    }
    let mut t = it.h;
    // Entries below the subdiagonal are zero in exact arithmetic; bulge remnants are not.
    for j in 0..n {
        for i in j + 2..n {
            t.set(i, j, 0.0);
        }
    }
    Some((t, it.z))
}

impl Iteration {
    /// The lowest `l` with a negligible `H[l, l−1]` above `hi` (set to zero), or 0.
    #[inline(always)]
    fn small_subdiagonal(&mut self, hi: usize) -> usize {
        let h = &mut self.h;
        let mut l = hi;
        while l > 0 {
            let mut s = h.at(l - 1, l - 1).abs() + h.at(l, l).abs();
            if s == 0.0 {
                s = self.norm;
            }
            if h.at(l, l - 1).abs() < EPS * s {
                h.set(l, l - 1, 0.0);
                break;
            }
            l -= 1;
        }
        l
    }

    /// A 2×2 block at `hi−1..=hi` has split off: a complex pair stays as the block, a real
    /// pair is rotated to upper triangular.
    #[inline(always)]
    fn two_roots(&mut self, n: usize) {
        let h = &mut self.h;
        let w = h.at(n, n - 1) * h.at(n - 1, n);
        let p = (h.at(n - 1, n - 1) - h.at(n, n)) / 2.0;
        let q = p * p + w;
        let zr = q.abs().sqrt();
        h.set(n, n, h.at(n, n) + self.exshift);
        h.set(n - 1, n - 1, h.at(n - 1, n - 1) + self.exshift);
        if q < 0.0 || self.z.is_none() {
            return;
        }
        let zz = if p >= 0.0 { p + zr } else { p - zr };
        let x = h.at(n, n - 1);
        let s = x.abs() + zz.abs();
        let (mut p, mut q) = (x / s, zz / s);
        let r = (p * p + q * q).sqrt();
        p /= r;
        q /= r;
        let nn = h.n;
        // Row modification.
        for j in n - 1..nn {
            let a = h.at(n - 1, j);
            let b = h.at(n, j);
            h.set(n - 1, j, q * a + p * b);
            h.set(n, j, q * b - p * a);
        }
        // Column modification of H and of Z.
        rotate_columns(h, n - 1, 0, n + 1, p, q);
        if let Some(z) = self.z.as_mut() {
            let zn = z.n;
            rotate_columns(z, n - 1, 0, zn, p, q);
        }
        self.h.set(n, n - 1, 0.0);
    }

    /// The shifts of this iteration (Wilkinson's and MATLAB's exceptional ones, alternating
    /// every 10 stalled iterations): `(x, y, w)` as in hqr2, the trailing 2×2 block's diagonal and the product
    /// of its off-diagonals.
    #[inline(always)]
    fn shifts(&mut self, l: usize, n: usize, stall: usize) -> (f64, f64, f64) {
        let h = &mut self.h;
        let mut x = h.at(n, n);
        let (mut y, mut w) = (0.0, 0.0);
        if l < n {
            y = h.at(n - 1, n - 1);
            w = h.at(n, n - 1) * h.at(n - 1, n);
        }
        if stall % 20 == 10 {
            self.exshift += x;
            for i in 0..=n {
                h.set(i, i, h.at(i, i) - x);
            }
            let s = h.at(n, n - 1).abs() + h.at(n - 1, n - 2).abs();
            x = 0.75 * s;
            y = x;
            w = -0.4375 * s * s;
        }
        if stall.is_multiple_of(20) {
            let mut s = (y - x) / 2.0;
            s = s * s + w;
            if s > 0.0 {
                s = s.sqrt();
                if y < x {
                    s = -s;
                }
                s = x - w / ((y - x) / 2.0 + s);
                for i in 0..=n {
                    h.set(i, i, h.at(i, i) - s);
                }
                self.exshift += s;
                x = 0.964;
                y = x;
                w = x;
            }
        }
        (x, y, w)
    }

    /// One double-shift QR step on the window `l..=n`.
    #[inline(always)]
    fn double_step(&mut self, l: usize, n: usize, stall: usize) {
        let (x, y, w) = self.shifts(l, n, stall);
        let h = &mut self.h;
        // Two consecutive small subdiagonal entries: start the bulge at m.
        let mut m = n - 2;
        let (mut p, mut q, mut r);
        loop {
            let zz = h.at(m, m);
            let rr = x - zz;
            let ss = y - zz;
            p = (rr * ss - w) / h.at(m + 1, m) + h.at(m, m + 1);
            q = h.at(m + 1, m + 1) - zz - rr - ss;
            r = h.at(m + 2, m + 1);
            let s = p.abs() + q.abs() + r.abs();
            p /= s;
            q /= s;
            r /= s;
            if m == l {
                break;
            }
            let lhs = h.at(m, m - 1).abs() * (q.abs() + r.abs());
            let rhs =
                EPS * (p.abs() * (h.at(m - 1, m - 1).abs() + zz.abs() + h.at(m + 1, m + 1).abs()));
            if lhs < rhs {
                break;
            }
            m -= 1;
        }
        for i in m + 2..=n {
            h.set(i, i - 2, 0.0);
            if i > m + 2 {
                h.set(i, i - 3, 0.0);
            }
        }
        for k in m..n {
            let notlast = k != n - 1;
            let mut xs = 1.0;
            if k != m {
                p = h.at(k, k - 1);
                q = h.at(k + 1, k - 1);
                r = if notlast { h.at(k + 2, k - 1) } else { 0.0 };
                xs = p.abs() + q.abs() + r.abs();
                if xs == 0.0 {
                    break;
                }
                p /= xs;
                q /= xs;
                r /= xs;
            }
            let mut s = (p * p + q * q + r * r).sqrt();
            if p < 0.0 {
                s = -s;
            }
            if s == 0.0 {
                continue;
            }
            if k != m {
                h.set(k, k - 1, -s * xs);
            } else if l != m {
                h.set(k, k - 1, -h.at(k, k - 1));
            }
            let pp = p + s;
            let refl = Reflector3 {
                x: pp / s,
                y: q / s,
                z: r / s,
                q: q / pp,
                r: r / pp,
                three: notlast,
            };
            // The whole of H and Z for the Schur form; the window alone for eigenvalues.
            let (row_end, col_start) = if self.z.is_some() {
                (h.n, 0)
            } else {
                (n + 1, l)
            };
            refl.rows(h, k, k, row_end);
            refl.columns(h, k, col_start, (k + 4).min(n + 1));
            if let Some(z) = self.z.as_mut() {
                let zn = z.n;
                refl.columns(z, k, 0, zn);
            }
        }
    }
}

/// A 3×3 (or, at the window's end, 2×2) reflector of the bulge chase, in hqr2's scaled
/// form.
struct Reflector3 {
    x: f64,
    y: f64,
    z: f64,
    q: f64,
    r: f64,
    three: bool,
}

impl Reflector3 {
    /// Rows k..k+2 of columns `from..to` (left application): three adjacent entries per
    /// column, one column after the other.
    #[inline(always)]
    fn rows(&self, h: &mut Square, k: usize, from: usize, to: usize) {
        let n = h.n;
        if from >= to {
            return;
        }
        let span = &mut h.a[from * n + k..(to - 1) * n + k + 3.min(n - k)];
        let (x, y, z, q, r) = (self.x, self.y, self.z, self.q, self.r);
        if self.three {
            for c in span.chunks_mut(n) {
                let p = c[0] + q * c[1] + r * c[2];
                c[0] -= p * x;
                c[1] -= p * y;
                c[2] -= p * z;
            }
        } else {
            for c in span.chunks_mut(n) {
                let p = c[0] + q * c[1];
                c[0] -= p * x;
                c[1] -= p * y;
            }
        }
    }

    /// Columns k..k+2 of rows `from..to` (right application): three contiguous streams.
    #[inline(always)]
    fn columns(&self, h: &mut Square, k: usize, from: usize, to: usize) {
        let n = h.n;
        let (before, rest) = h.a.split_at_mut((k + 1) * n);
        let c0 = &mut before[k * n + from..k * n + to];
        let (c1, rest) = rest.split_at_mut(n);
        let c1 = &mut c1[from..to];
        let (x, y, z, q, r) = (self.x, self.y, self.z, self.q, self.r);
        // Eight rows at a time as fixed-size arrays (one vector register under AVX-512),
        // then the rest one by one: the short streams of H (k + 4 rows) would otherwise
        // run in the scalar remainder of LLVM's unrolled vector loop.
        let len = c0.len();
        if self.three {
            let c2 = &mut rest[from..to];
            let (c1, c2) = (&mut c1[..len], &mut c2[..len]);
            let step = |a: &mut f64, b: &mut f64, c: &mut f64| {
                let p = x * *a + y * *b + z * *c;
                *c -= p * r;
                *a -= p;
                *b -= p * q;
            };
            let mut a8 = c0.chunks_exact_mut(8);
            let mut b8 = c1.chunks_exact_mut(8);
            let mut c8 = c2.chunks_exact_mut(8);
            for ((a, b), c) in (&mut a8).zip(&mut b8).zip(&mut c8) {
                // Through local arrays: with no aliasing left to prove, LLVM vectorises.
                let (mut av, mut bv, mut cv) = ([0.0; 8], [0.0; 8], [0.0; 8]);
                av.copy_from_slice(a);
                bv.copy_from_slice(b);
                cv.copy_from_slice(c);
                for l in 0..8 {
                    step(&mut av[l], &mut bv[l], &mut cv[l]);
                }
                a.copy_from_slice(&av);
                b.copy_from_slice(&bv);
                c.copy_from_slice(&cv);
            }
            let (a, b, c) = (
                a8.into_remainder(),
                b8.into_remainder(),
                c8.into_remainder(),
            );
            for i in 0..a.len().min(b.len()).min(c.len()) {
                step(&mut a[i], &mut b[i], &mut c[i]);
            }
        } else {
            let c1 = &mut c1[..len];
            for i in 0..len {
                let p = x * c0[i] + y * c1[i];
                c0[i] -= p;
                c1[i] -= p * q;
            }
        }
    }
}

/// Columns `c, c+1` of rows `from..to` rotated by `(q, p)`: the real-pair deflation.
#[inline(always)]
fn rotate_columns(h: &mut Square, c: usize, from: usize, to: usize, p: f64, q: f64) {
    let n = h.n;
    let (a, b) = h.a.split_at_mut((c + 1) * n);
    let a = &mut a[c * n + from..c * n + to];
    let b = &mut b[from..to];
    for (u, v) in a.iter_mut().zip(b.iter_mut()) {
        let zu = *u;
        *u = q * zu + p * *v;
        *v = q * *v - p * zu;
    }
}
