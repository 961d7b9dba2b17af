//! Banded complex LU with partial pivoting, for chains and other models whose DOF order
//! keeps every coupling near the diagonal: `O(n·kl·(kl+ku))` per frequency instead of the
//! dense `O(n³)` (the storage and the fill of LAPACK's `zgbtrf`: the pivoting widens the
//! upper band to `kl + ku`).

use crate::system::{LinearSystem, C64};

/// Half-bandwidths `(kl, ku)` of the pattern of `M`, `C` and `K`.
pub fn bandwidth(sys: &LinearSystem) -> (usize, usize) {
    let (mut kl, mut ku) = (0, 0);
    for j in 0..sys.n {
        for i in 0..sys.n {
            if sys.m[(i, j)] != 0.0 || sys.c[(i, j)] != 0.0 || sys.k[(i, j)] != 0.0 {
                if i > j {
                    kl = kl.max(i - j);
                } else {
                    ku = ku.max(j - i);
                }
            }
        }
    }
    (kl, ku)
}

/// `Z(ω) = K + iωC − ω²M` factorised in band storage: row `i` holds columns
/// `i − kl ..= i + kl + ku` (offset `j + kl − i`).
pub struct BandLu {
    n: usize,
    kl: usize,
    width: usize,
    a: Vec<C64>,
    piv: Vec<usize>,
    singular: bool,
}

impl BandLu {
    pub fn new(sys: &LinearSystem, w: f64, band: (usize, usize)) -> Self {
        Self::from_entries(sys.n, band, |i, j| {
            C64::new(sys.k[(i, j)] - w * w * sys.m[(i, j)], w * sys.c[(i, j)])
        })
    }

    /// The quadratic pencil `Q(s) = s²M + sC + K` at a complex `s` (the pole shapes of
    /// `modes` on a banded model: inverse iteration at each pole).
    pub fn quadratic(sys: &LinearSystem, s: C64, band: (usize, usize)) -> Self {
        let s2 = s * s;
        Self::from_entries(sys.n, band, |i, j| {
            s2 * sys.m[(i, j)] + s * sys.c[(i, j)] + C64::new(sys.k[(i, j)], 0.0)
        })
    }

    /// Whether a pivot was exactly zero (then [`Self::solve`] refuses).
    pub fn is_singular(&self) -> bool {
        self.singular
    }

    fn from_entries(
        n: usize,
        (kl, ku): (usize, usize),
        entry: impl Fn(usize, usize) -> C64,
    ) -> Self {
        let width = 2 * kl + ku + 1;
        let mut a = vec![C64::new(0.0, 0.0); n * width];
        for i in 0..n {
            for j in i.saturating_sub(kl)..(i + ku + 1).min(n) {
                a[i * width + j + kl - i] = entry(i, j);
            }
        }
        let mut lu = BandLu {
            n,
            kl,
            width,
            a,
            piv: vec![0; n],
            singular: false,
        };
        lu.factor(ku);
        lu
    }

    fn at(&self, i: usize, j: usize) -> usize {
        i * self.width + j + self.kl - i
    }

    fn factor(&mut self, ku: usize) {
        let (n, kl) = (self.n, self.kl);
        for k in 0..n {
            let last_row = (k + kl).min(n - 1);
            let last_col = (k + kl + ku).min(n - 1);
            let mut p = k;
            let mut best = self.a[self.at(k, k)].norm_sqr();
            for r in k + 1..=last_row {
                let v = self.a[self.at(r, k)].norm_sqr();
                if v > best {
                    best = v;
                    p = r;
                }
            }
            self.piv[k] = p;
            if !(best > 0.0) {
                self.singular = true;
                return;
            }
            if p != k {
                for j in k..=last_col {
                    let (x, y) = (self.at(k, j), self.at(p, j));
                    self.a.swap(x, y);
                }
            }
            let inv = C64::new(1.0, 0.0) / self.a[self.at(k, k)];
            for r in k + 1..=last_row {
                let ir = self.at(r, k);
                let f = self.a[ir] * inv;
                self.a[ir] = f;
                if f == C64::new(0.0, 0.0) {
                    continue;
                }
                for j in k + 1..=last_col {
                    let t = self.a[self.at(k, j)];
                    let ij = self.at(r, j);
                    self.a[ij] -= f * t;
                }
            }
        }
    }

    /// Solves `Z q = b` in place; `false` if `Z` is singular.
    pub fn solve(&self, b: &mut [C64]) -> bool {
        if self.singular {
            return false;
        }
        let (n, kl) = (self.n, self.kl);
        let ku_fill = self.width - 1 - kl;
        for k in 0..n {
            let p = self.piv[k];
            if p != k {
                b.swap(k, p);
            }
            let bk = b[k];
            for r in k + 1..=(k + kl).min(n - 1) {
                b[r] -= self.a[self.at(r, k)] * bk;
            }
        }
        for k in (0..n).rev() {
            let mut s = b[k];
            for j in k + 1..=(k + ku_fill).min(n - 1) {
                s -= self.a[self.at(k, j)] * b[j];
            }
            b[k] = s / self.a[self.at(k, k)];
        }
        true
    }
}
