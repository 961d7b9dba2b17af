//! The matrices and the floor-input state space of a model with a diagonal mass matrix,
//! by sparse rows straight from the element table: the same formulas as
//! `LinearSystem::floor_state_space` (`A = [[0, I], [−M⁻¹K, −M⁻¹C]]`, `G = M⁻¹ f_c,rate`,
//! `B = [[G], [M⁻¹ (f_c,disp − C G)]]`, outputs `q`), at `n · nnz` cost instead of `n³`.

use super::Matrix;
use nalgebra::DMatrix;
use seatdyn_core::ModelDescription;

/// `[M, C, K, f_c]` at `p` (M diagonal: the model has no ideal joints).
pub(super) fn matrices(desc: &ModelDescription, p: &[f64]) -> [Matrix; 4] {
    let n = desc.n_dof();
    let m = desc.mass_diagonal(p);
    [
        Matrix::Sparse {
            ncols: n,
            rows: m.iter().enumerate().map(|(i, &v)| vec![(i, v)]).collect(),
        },
        Matrix::Sparse {
            ncols: n,
            rows: desc.sparse_damping(p).rows,
        },
        Matrix::Sparse {
            ncols: n,
            rows: desc.sparse_stiffness(p).rows,
        },
        Matrix::Dense(desc.input_matrix(p)),
    ]
}

/// `[A, B, C, D]` of the floor-input state space (M diagonal).
pub(super) fn state_space(desc: &ModelDescription, p: &[f64]) -> [Matrix; 4] {
    let n = desc.n_dof();
    let ni = desc.n_inputs();
    // As the dense path's `M⁻¹`: the reciprocal of each diagonal entry.
    let minv: Vec<f64> = desc.mass_diagonal(p).iter().map(|m| 1.0 / m).collect();
    let (k, c) = (desc.sparse_stiffness(p), desc.sparse_damping(p));
    let f_c = desc.input_matrix(p);
    let g = DMatrix::from_fn(n, ni, |i, j| minv[i] * f_c[(i, j + ni)]);
    let mut b = DMatrix::zeros(2 * n, ni);
    for i in 0..n {
        for j in 0..ni {
            let cg: f64 = c.rows[i].iter().map(|&(l, v)| v * g[(l, j)]).sum();
            b[(i, j)] = g[(i, j)];
            b[(n + i, j)] = minv[i] * (f_c[(i, j)] - cg);
        }
    }
    let upper = (0..n).map(|i| vec![(n + i, 1.0)]);
    let lower = (0..n).map(|i| {
        let s = -minv[i];
        let kr = k.rows[i].iter().map(|&(j, v)| (j, s * v));
        kr.chain(c.rows[i].iter().map(|&(j, v)| (n + j, s * v)))
            .collect()
    });
    [
        Matrix::Sparse {
            ncols: 2 * n,
            rows: upper.chain(lower).collect(),
        },
        Matrix::Dense(b),
        Matrix::Sparse {
            ncols: 2 * n,
            rows: (0..n).map(|i| vec![(i, 1.0)]).collect(),
        },
        Matrix::Dense(DMatrix::zeros(n, ni)),
    ]
}

/// A sparse row with repeated columns summed, sorted by column (a reduction's `T` row).
pub(super) fn summed(row: &[(usize, f64)]) -> Vec<(usize, f64)> {
    let mut r = row.to_vec();
    r.sort_by_key(|e| e.0);
    let mut out: Vec<(usize, f64)> = Vec::with_capacity(r.len());
    for (j, v) in r {
        match out.last_mut() {
            Some(last) if last.0 == j => last.1 += v,
            _ => out.push((j, 0.0 + v)),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::{dense_state_space, Matrix};
    use nalgebra::DMatrix;

    fn dense(m: &Matrix) -> DMatrix<f64> {
        let r = m.to_rows();
        DMatrix::from_fn(m.nrows(), m.ncols(), |i, j| r[i][j])
    }

    /// `‖a − b‖ ≤ 1e-13 ‖b‖`, entry by entry over the whole matrix.
    fn close(a: &Matrix, b: &Matrix, what: &str) {
        let (a, b) = (dense(a), dense(b));
        assert_eq!(a.shape(), b.shape(), "{what}");
        let err = (&a - &b).amax();
        assert!(
            err <= 1e-13 * b.amax().max(1e-300),
            "{what}: {err:e} of {:e}",
            b.amax()
        );
    }

    /// The sparse rows against the dense kernels (`LinearSystem`: an LU inverse of M and
    /// dense products) on every shipped model with a diagonal M, unloaded and linearised
    /// under gravity (the geometric stiffness and input terms).
    #[test]
    fn sparse_rows_agree_with_the_dense_kernels() {
        let mut checked = 0;
        for name in seatdyn_models::names() {
            let own = seatdyn_models::by_name(name).unwrap();
            if own.reduction.is_some() {
                continue;
            }
            let p = own.defaults();
            let loaded = seatdyn::statics::linearise(&own, &p, seatdyn::statics::STANDARD_GRAVITY)
                .ok()
                .map(|(d, _)| d);
            for d in std::iter::once(own.clone()).chain(loaded) {
                let m = d.matrices(&p);
                let sparse = super::matrices(&d, &p);
                for (s, (dm, what)) in
                    sparse
                        .iter()
                        .zip([(m.m, "M"), (m.c, "C"), (m.k, "K"), (m.f_c, "f_c")])
                {
                    close(s, &Matrix::Dense(dm), &format!("{name} {what}"));
                }
                let (s, ds) = (super::state_space(&d, &p), dense_state_space(&d, &p));
                for ((a, b), what) in s.iter().zip(&ds).zip(["A", "B", "C", "D"]) {
                    close(a, b, &format!("{name} state space {what}"));
                }
                checked += 1;
            }
        }
        assert!(checked >= 20, "{checked} models checked");
    }
}
