//! A small dense complex LU with partial pivoting for the evaluator's condensed systems.

use crate::system::C64;

/// LU factorisation with partial pivoting of a small row-major complex matrix, kept so one
/// factorisation serves several right-hand sides and the adjoint (`Zᴴ μ = g`) solve. A zero
/// pivot yields NaN solutions (the caller's objective becomes NaN, which the optimiser ranks
/// last), never a panic.
pub(crate) struct SmallLu {
    n: usize,
    /// L (unit, below the diagonal) and U (on and above it), row-major, rows permuted.
    lu: Vec<C64>,
    /// Row `i` of the factors is row `perm[i]` of the original matrix.
    perm: Vec<usize>,
}

impl SmallLu {
    pub(crate) fn new(mut a: Vec<C64>, n: usize) -> Self {
        let mut perm: Vec<usize> = (0..n).collect();
        for col in 0..n {
            let mut piv = col;
            let mut best = a[col * n + col].norm_sqr();
            for r in col + 1..n {
                let v = a[r * n + col].norm_sqr();
                if v > best {
                    best = v;
                    piv = r;
                }
            }
            if piv != col {
                for j in 0..n {
                    a.swap(col * n + j, piv * n + j);
                }
                perm.swap(col, piv);
            }
            let inv = C64::new(1.0, 0.0) / a[col * n + col];
            for r in col + 1..n {
                let f = a[r * n + col] * inv;
                a[r * n + col] = f;
                if f.re == 0.0 && f.im == 0.0 {
                    continue;
                }
                for j in col + 1..n {
                    let t = a[col * n + j];
                    a[r * n + j] -= f * t;
                }
            }
        }
        SmallLu { n, lu: a, perm }
    }

    /// `x` with `A x = b`.
    pub(crate) fn solve(&self, b: &[C64]) -> Vec<C64> {
        let n = self.n;
        let mut x: Vec<C64> = self.perm.iter().map(|&i| b[i]).collect();
        for i in 0..n {
            for j in 0..i {
                let t = self.lu[i * n + j] * x[j];
                x[i] -= t;
            }
        }
        for i in (0..n).rev() {
            for j in i + 1..n {
                let t = self.lu[i * n + j] * x[j];
                x[i] -= t;
            }
            x[i] /= self.lu[i * n + i];
        }
        x
    }

    /// `x` with `Aᴴ x = b`: from `P A = L U`, `Aᴴ = Uᴴ Lᴴ P`.
    pub(crate) fn solve_adjoint(&self, b: &[C64]) -> Vec<C64> {
        let n = self.n;
        let mut w = b.to_vec();
        // Uᴴ w = b (lower triangular)
        for i in 0..n {
            for j in 0..i {
                let t = self.lu[j * n + i].conj() * w[j];
                w[i] -= t;
            }
            w[i] /= self.lu[i * n + i].conj();
        }
        // Lᴴ v = w (upper triangular, unit diagonal)
        for i in (0..n).rev() {
            for j in i + 1..n {
                let t = self.lu[j * n + i].conj() * w[j];
                w[i] -= t;
            }
        }
        // x = Pᵀ v
        let mut x = vec![C64::new(0.0, 0.0); n];
        for (i, &pi) in self.perm.iter().enumerate() {
            x[pi] = w[i];
        }
        x
    }
}
