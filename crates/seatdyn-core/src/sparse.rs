//! Sparse symmetric matrices assembled straight from the element table, and their extreme
//! eigenvalues (issue 27 item 20).
//!
//! A chain of a thousand bodies has a K with a dozen non-zeros per row; its dense
//! eigen-decomposition (what the well-posedness check did at every size) took 44 s at 2000
//! DOFs. The checks need only the extreme eigenvalues of the mass-scaled K and C and the
//! softest mode's shape: the largest comes from power iteration (a handful of sparse
//! products), the smallest from inverse iteration on a banded Cholesky factor after a
//! reverse Cuthill–McKee ordering, so the cost grows as `n · band²` instead of `n³`.

use crate::ModelDescription;

/// Above this many DOFs the well-posedness and stability checks use [`extremes`] instead
/// of a dense eigen-decomposition (which costs about 0.1 s at 200 DOFs, 1.2 s at 600 and
/// 44 s at 2000); below it the dense one keeps the shipped models' messages as they were.
pub const DENSE_DOFS: usize = 200;

/// A symmetric `n × n` matrix stored by rows, both triangles, each row sorted by column.
#[derive(Clone, Debug, PartialEq)]
pub struct SparseSym {
    pub n: usize,
    pub rows: Vec<Vec<(usize, f64)>>,
}

impl SparseSym {
    /// Sum `(row, col, value)` triplets given in element order. Duplicates are summed in
    /// that order (a stable sort), so `(i, j)` and `(j, i)` round alike: exactly
    /// symmetric, and equal bit for bit to a dense assembly in the same order.
    pub fn from_triplets(
        n: usize,
        triplets: impl IntoIterator<Item = (usize, usize, f64)>,
    ) -> Self {
        let mut rows: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
        for (i, j, v) in triplets {
            rows[i].push((j, v));
        }
        for r in &mut rows {
            r.sort_by_key(|e| e.0);
            let mut merged: Vec<(usize, f64)> = Vec::with_capacity(r.len());
            for &(j, v) in r.iter() {
                match merged.last_mut() {
                    Some(last) if last.0 == j => last.1 += v,
                    _ => merged.push((j, v)),
                }
            }
            *r = merged;
        }
        SparseSym { n, rows }
    }

    /// `D⁻¹ A D⁻¹` for the diagonal `d` (the mass scaling `d = √diag M`).
    pub fn scaled(&self, d: &[f64]) -> SparseSym {
        let rows = self
            .rows
            .iter()
            .enumerate()
            .map(|(i, r)| r.iter().map(|&(j, v)| (j, v / d[i] / d[j])).collect())
            .collect();
        SparseSym { n: self.n, rows }
    }

    /// `y = A x`.
    pub fn mul(&self, x: &[f64], y: &mut [f64]) {
        for (yi, r) in y.iter_mut().zip(&self.rows) {
            *yi = r.iter().map(|&(j, v)| v * x[j]).sum();
        }
    }

    /// Whether every stored value is finite.
    pub fn is_finite(&self) -> bool {
        self.rows.iter().flatten().all(|e| e.1.is_finite())
    }

    /// Gershgorin's bound: every eigenvalue lies in `[−g, g]`.
    pub fn gershgorin(&self) -> f64 {
        self.rows
            .iter()
            .map(|r| r.iter().map(|e| e.1.abs()).sum::<f64>())
            .fold(0.0, f64::max)
    }
}

impl ModelDescription {
    /// K at `p` as a sparse matrix, from the element rows (plus the geometric stiffness of
    /// a linearised operating point): the dense [`ModelDescription::matrices`]'s K without
    /// the `n²` storage.
    pub fn sparse_stiffness(&self, p: &[f64]) -> SparseSym {
        let mut a = self.sparse_from_elements(|e| e.stiffness().map_or(0.0, |i| p[i]));
        if let Some(op) = &self.operating_point {
            let extra = (0..self.n_dof()).flat_map(|i| {
                (0..self.n_dof()).filter_map(move |j| {
                    let v = op.k_geo[(i, j)];
                    (v != 0.0).then_some((i, j, v))
                })
            });
            let mut t: Vec<(usize, usize, f64)> = a
                .rows
                .iter()
                .enumerate()
                .flat_map(|(i, r)| r.iter().map(move |&(j, v)| (i, j, v)))
                .collect();
            t.extend(extra);
            a = SparseSym::from_triplets(self.n_dof(), t);
        }
        a
    }

    /// C at `p` as a sparse matrix, from the element rows.
    pub fn sparse_damping(&self, p: &[f64]) -> SparseSym {
        self.sparse_from_elements(|e| e.damping().map_or(0.0, |i| p[i]))
    }

    fn sparse_from_elements(&self, coef: impl Fn(&crate::Element) -> f64) -> SparseSym {
        let triplets = self.elements.iter().flat_map(|e| {
            let ke = coef(e);
            e.dof_row.iter().flat_map(move |&(i, ri)| {
                e.dof_row.iter().map(move |&(j, rj)| (i, j, ke * (ri * rj)))
            })
        });
        SparseSym::from_triplets(self.n_dof(), triplets)
    }

    /// The diagonal of the mass matrix at `p` (of `Tᵀ M T` for a model with ideal joints)
    /// without assembling it.
    pub fn mass_diagonal(&self, p: &[f64]) -> Vec<f64> {
        let full = self.body_masses(p);
        match &self.reduction {
            None => full,
            Some(r) => {
                let mut d = vec![0.0; self.n_dof()];
                for (i, row) in r.t.iter().enumerate() {
                    for &(a, ta) in row {
                        d[a] += full[i] * (ta * ta);
                    }
                }
                d
            }
        }
    }
}

/// The extreme eigenvalues of a symmetric matrix and the eigenvector of the smallest.
#[derive(Clone, Debug, PartialEq)]
pub struct Extremes {
    /// The smallest eigenvalue (to the iteration's tolerance; negative for an indefinite
    /// matrix).
    pub min: f64,
    /// The largest eigenvalue in magnitude, from below.
    pub max: f64,
    /// Unit eigenvector of `min`.
    pub softest: Vec<f64>,
}

/// Largest work `n · band²` of the banded factorisation before [`extremes`] gives up (the
/// caller then falls back to a dense decomposition): about a second.
const BAND_WORK: f64 = 2e9;

/// The extreme eigenvalues of `a`, or `None` when the matrix is not finite or its band
/// (after reordering) is too wide for the banded factor to beat a dense decomposition.
pub fn extremes(a: &SparseSym) -> Option<Extremes> {
    if !a.is_finite() {
        return None;
    }
    let n = a.n;
    let perm = crate::sparse_order::reverse_cuthill_mckee(a);
    let band = crate::sparse_order::bandwidth(a, &perm);
    if (n as f64) * (band as f64 + 1.0).powi(2) > BAND_WORK {
        return None;
    }
    let max = power_iteration(a);
    let g = a.gershgorin();
    // Factor A + σI, σ = 0 first; an indefinite or singular A gets the smallest shift
    // that factors, and inverse iteration still converges to the lowest eigenvalue.
    let mut sigma = 0.0;
    let factor = loop {
        if let Some(f) = crate::sparse_order::Banded::cholesky(a, &perm, band, sigma) {
            break f;
        }
        sigma = if sigma == 0.0 {
            1e-13 * g.max(f64::MIN_POSITIVE)
        } else {
            sigma * 100.0
        };
        if sigma > 4.0 * g.max(f64::MIN_POSITIVE) {
            return None;
        }
    };
    let (mu, softest) = inverse_iteration(&factor, n);
    Some(Extremes {
        min: 1.0 / mu - sigma,
        max,
        softest,
    })
}

/// A start vector no eigenvector is orthogonal to in practice: ones with a small
/// deterministic ripple.
fn start(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 1.0 + 0.1 * ((i * 7919) % 13) as f64)
        .collect()
}

fn normalise(x: &mut [f64]) -> f64 {
    let norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
    if norm > 0.0 {
        x.iter_mut().for_each(|v| *v /= norm);
    }
    norm
}

/// The Rayleigh quotient of the power iteration: the dominant eigenvalue, from below (the
/// largest of a positive semi-definite matrix).
pub fn power_iteration(a: &SparseSym) -> f64 {
    let mut x = start(a.n);
    normalise(&mut x);
    let mut y = vec![0.0; a.n];
    let mut lambda = 0.0;
    // A chain's top eigenvalues cluster, so the vector converges slowly, but any vector of
    // the cluster has a quotient near the top: after 200 products it is within about
    // 1/(2·200·e) ≈ 1e-3 of the largest, far inside the decades of margin the checks leave
    // (they print one significant digit).
    for _ in 0..200 {
        a.mul(&x, &mut y);
        let next: f64 = x.iter().zip(&y).map(|(a, b)| a * b).sum();
        x.copy_from_slice(&y);
        if normalise(&mut x) == 0.0 {
            return 0.0;
        }
        let done = (next - lambda).abs() <= 1e-9 * next.abs();
        lambda = next;
        if done {
            break;
        }
    }
    lambda
}

/// The largest eigenvalue `μ` of `(A + σI)⁻¹` (so `1/μ − σ` is A's smallest) and its unit
/// eigenvector.
fn inverse_iteration(f: &crate::sparse_order::Banded, n: usize) -> (f64, Vec<f64>) {
    let mut x = start(n);
    normalise(&mut x);
    let mut mu = 0.0;
    for _ in 0..500 {
        let y = f.solve(&x);
        let next: f64 = x.iter().zip(&y).map(|(a, b)| a * b).sum();
        x = y;
        normalise(&mut x);
        let done = (next - mu).abs() <= 1e-12 * next.abs();
        mu = next;
        if done {
            break;
        }
    }
    (mu, x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fixed–free chain's `tridiag(−1, 2, −1)` with 1 in the last diagonal entry,
    /// numbered through `perm` (so the band is wide until reordered). Its eigenvalues are
    /// `4 sin²((2j − 1)π / (2(2n + 1)))`, j = 1…n (the modes of a string fixed at one end).
    fn fixed_free(n: usize, perm: impl Fn(usize) -> usize) -> SparseSym {
        let mut t = Vec::new();
        for i in 0..n {
            t.push((perm(i), perm(i), if i + 1 == n { 1.0 } else { 2.0 }));
            if i + 1 < n {
                t.push((perm(i), perm(i + 1), -1.0));
                t.push((perm(i + 1), perm(i), -1.0));
            }
        }
        SparseSym::from_triplets(n, t)
    }

    fn lambda(n: usize, j: usize) -> f64 {
        let a = (2 * j - 1) as f64 * std::f64::consts::PI / (2.0 * (2 * n + 1) as f64);
        4.0 * a.sin().powi(2)
    }

    #[test]
    fn extremes_of_a_scrambled_chain_match_the_closed_form() {
        let n = 1500;
        // A stride coprime with n scatters neighbours across the whole matrix.
        let a = fixed_free(n, |i| (i * 613) % n);
        let x = extremes(&a).expect("a chain has a narrow band once reordered");
        let (min, max) = (lambda(n, 1), lambda(n, n));
        assert!((x.min - min).abs() < 1e-9 * min, "{} vs {min}", x.min);
        // The Rayleigh quotient from below: within 1 % after 200 products (see
        // `power_iteration`; 1.2e-3 here), never above.
        assert!(
            x.max <= max * (1.0 + 1e-12) && x.max > max * (1.0 - 1e-2),
            "{} vs {max}",
            x.max
        );
        // The softest mode of a string fixed at one end grows monotonically to the free end.
        let v: Vec<f64> = (0..n).map(|i| x.softest[(i * 613) % n].abs()).collect();
        assert!(v.windows(2).all(|w| w[1] >= w[0]), "not the first mode");
    }

    #[test]
    fn a_singular_matrix_factors_with_a_shift_and_reports_its_null_mode() {
        // Two chains, the second not tied down: K has a zero eigenvalue whose mode moves
        // the second chain rigidly.
        let n = 400;
        let mut t = Vec::new();
        for i in 0..n {
            let diag = if i == 0 || i == n / 2 - 1 || i == n / 2 || i == n - 1 {
                1.0
            } else {
                2.0
            };
            t.push((i, i, diag + if i == 0 { 1.0 } else { 0.0 }));
            if i + 1 < n && i + 1 != n / 2 {
                t.push((i, i + 1, -1.0));
                t.push((i + 1, i, -1.0));
            }
        }
        let x = extremes(&SparseSym::from_triplets(n, t)).unwrap();
        assert!(x.min.abs() < 1e-12 * x.max, "min {}", x.min);
        let half = n / 2;
        let (lo, hi): (Vec<f64>, Vec<f64>) = (
            x.softest[..half].iter().map(|v| v.abs()).collect(),
            x.softest[half..].iter().map(|v| v.abs()).collect(),
        );
        let flat = 1.0 / (half as f64).sqrt();
        assert!(lo.iter().all(|v| *v < 1e-6), "the grounded chain moves");
        assert!(
            hi.iter().all(|v| (v - flat).abs() < 1e-6),
            "not a rigid motion"
        );
    }

    #[test]
    fn sparse_assembly_equals_the_dense_one_bit_for_bit() {
        let mut t = Vec::new();
        for (i, j, v) in [
            (0, 1, 0.1),
            (1, 0, 0.1),
            (0, 1, 0.2),
            (1, 0, 0.2),
            (0, 0, 1.0),
        ] {
            t.push((i, j, v));
        }
        let a = SparseSym::from_triplets(2, t);
        assert_eq!(a.rows[0], vec![(0, 1.0), (1, 0.1 + 0.2)]);
        assert_eq!(a.rows[1], vec![(0, 0.1 + 0.2)]);
    }
}
