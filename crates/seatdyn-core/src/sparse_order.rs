//! The banded Cholesky factor behind [`crate::sparse::extremes`]: a reverse Cuthill–McKee
//! ordering narrows the band of any model whose bodies form chains or trees (a bushing
//! couples only neighbours), and the factor of a band `b` costs `n b²`.

use crate::sparse::SparseSym;
use std::collections::VecDeque;

/// The reverse Cuthill–McKee permutation: `perm[new] = old`. Each connected component is
/// numbered breadth first from a lowest-degree vertex, neighbours by increasing degree.
pub fn reverse_cuthill_mckee(a: &SparseSym) -> Vec<usize> {
    let n = a.n;
    let degree: Vec<usize> = a.rows.iter().map(|r| r.len()).collect();
    let mut seen = vec![false; n];
    let mut order = Vec::with_capacity(n);
    let mut by_degree: Vec<usize> = (0..n).collect();
    by_degree.sort_by_key(|&i| (degree[i], i));
    for &root in &by_degree {
        if seen[root] {
            continue;
        }
        seen[root] = true;
        let mut queue = VecDeque::from([root]);
        while let Some(v) = queue.pop_front() {
            order.push(v);
            let mut next: Vec<usize> = a.rows[v]
                .iter()
                .map(|e| e.0)
                .filter(|&j| !seen[j])
                .collect();
            next.sort_by_key(|&j| (degree[j], j));
            next.dedup();
            for j in next {
                seen[j] = true;
                queue.push_back(j);
            }
        }
    }
    order.reverse();
    order
}

/// The half-bandwidth of `a` in the ordering `perm`.
pub fn bandwidth(a: &SparseSym, perm: &[usize]) -> usize {
    let mut pos = vec![0; a.n];
    for (new, &old) in perm.iter().enumerate() {
        pos[old] = new;
    }
    a.rows
        .iter()
        .enumerate()
        .flat_map(|(i, r)| r.iter().map(move |e| (i, e.0)))
        .map(|(i, j)| pos[i].abs_diff(pos[j]))
        .max()
        .unwrap_or(0)
}

/// The lower Cholesky factor `L Lᵀ = P (A + σI) Pᵀ` stored by band: `l[i][k]` is
/// `L[i, i − band + k]`.
pub struct Banded {
    band: usize,
    perm: Vec<usize>,
    l: Vec<Vec<f64>>,
}

impl Banded {
    /// The factor, or `None` when `A + σI` is not positive definite (a pivot not above
    /// zero).
    pub fn cholesky(a: &SparseSym, perm: &[usize], band: usize, sigma: f64) -> Option<Banded> {
        let n = a.n;
        let mut pos = vec![0; n];
        for (new, &old) in perm.iter().enumerate() {
            pos[old] = new;
        }
        let mut l = vec![vec![0.0; band + 1]; n];
        for (new, &old) in perm.iter().enumerate() {
            for &(j, v) in &a.rows[old] {
                let pj = pos[j];
                if pj <= new {
                    l[new][band + pj - new] = v;
                }
            }
            l[new][band] += sigma;
        }
        for i in 0..n {
            let lo = i.saturating_sub(band);
            for j in lo..=i {
                let from = lo.max(j.saturating_sub(band));
                let mut s = l[i][band + j - i];
                for k in from..j {
                    s -= l[i][band + k - i] * l[j][band + k - j];
                }
                if j == i {
                    if !(s > 0.0 && s.is_finite()) {
                        return None;
                    }
                    l[i][band] = s.sqrt();
                } else {
                    l[i][band + j - i] = s / l[j][band];
                }
            }
        }
        Some(Banded {
            band,
            perm: perm.to_vec(),
            l,
        })
    }

    /// `(A + σI)⁻¹ x`.
    pub fn solve(&self, x: &[f64]) -> Vec<f64> {
        let (n, b) = (self.perm.len(), self.band);
        let mut y: Vec<f64> = self.perm.iter().map(|&old| x[old]).collect();
        for i in 0..n {
            let lo = i.saturating_sub(b);
            let row = &self.l[i][b - (i - lo)..b];
            let s: f64 = row.iter().zip(&y[lo..i]).map(|(l, v)| l * v).sum();
            y[i] = (y[i] - s) / self.l[i][b];
        }
        for i in (0..n).rev() {
            let hi = n.min(i + b + 1);
            let s: f64 = (i + 1..hi)
                .zip(&y[i + 1..hi])
                .map(|(k, v)| self.l[k][b + i - k] * v)
                .sum();
            y[i] = (y[i] - s) / self.l[i][b];
        }
        let mut out = vec![0.0; n];
        for (new, &old) in self.perm.iter().enumerate() {
            out[old] = y[new];
        }
        out
    }
}
