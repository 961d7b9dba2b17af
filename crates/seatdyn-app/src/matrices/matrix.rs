//! A matrix of a result, stored dense (the models up to [`seatdyn_core::sparse::DENSE_DOFS`]
//! DOFs, exactly the numbers the dense kernels give) or by sparse rows (larger models: a
//! 2000-DOF chain's state space is 4000 × 4000, 128 MB dense, a few hundred kB sparse). It
//! serialises as rows of numbers either way, one row at a time, so a front end can stream
//! it without building a document tree.

use nalgebra::DMatrix;
use serde::ser::{Serialize, SerializeSeq, Serializer};

/// Rows of numbers: dense, or sparse rows `(column, value)` sorted by column, the absent
/// entries zero.
#[derive(Clone, Debug, PartialEq)]
pub enum Matrix {
    Dense(DMatrix<f64>),
    Sparse {
        ncols: usize,
        rows: Vec<Vec<(usize, f64)>>,
    },
}

impl Matrix {
    pub fn nrows(&self) -> usize {
        match self {
            Matrix::Dense(m) => m.nrows(),
            Matrix::Sparse { rows, .. } => rows.len(),
        }
    }

    pub fn ncols(&self) -> usize {
        match self {
            Matrix::Dense(m) => m.ncols(),
            Matrix::Sparse { ncols, .. } => *ncols,
        }
    }

    /// Row `i` written into `out` (length [`Matrix::ncols`]).
    pub fn row_into(&self, i: usize, out: &mut [f64]) {
        match self {
            Matrix::Dense(m) => {
                for (j, o) in out.iter_mut().enumerate() {
                    *o = m[(i, j)];
                }
            }
            Matrix::Sparse { rows, .. } => {
                out.fill(0.0);
                for &(j, v) in &rows[i] {
                    out[j] = v;
                }
            }
        }
    }

    /// Every row as a dense vector (what Python's numpy arrays are built from).
    pub fn to_rows(&self) -> Vec<Vec<f64>> {
        (0..self.nrows())
            .map(|i| {
                let mut r = vec![0.0; self.ncols()];
                self.row_into(i, &mut r);
                r
            })
            .collect()
    }

    /// The first entry, in row order, that is not a finite number, as `[i][j]`.
    pub fn first_non_finite(&self) -> Option<(usize, usize)> {
        match self {
            Matrix::Dense(m) => (0..m.nrows()).find_map(|i| {
                (0..m.ncols()).find_map(|j| (!m[(i, j)].is_finite()).then_some((i, j)))
            }),
            Matrix::Sparse { rows, .. } => rows.iter().enumerate().find_map(|(i, r)| {
                r.iter()
                    .find_map(|&(j, v)| (!v.is_finite()).then_some((i, j)))
            }),
        }
    }
}

impl Serialize for Matrix {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut seq = s.serialize_seq(Some(self.nrows()))?;
        let mut row = vec![0.0; self.ncols()];
        for i in 0..self.nrows() {
            self.row_into(i, &mut row);
            seq.serialize_element(&row[..])?;
        }
        seq.end()
    }
}
