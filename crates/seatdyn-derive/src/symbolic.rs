//! The symbolic matrices of a derivation: sparse entries `Σ coef · param`.

use crate::CONSTANT;
use nalgebra::DMatrix;
use std::collections::BTreeMap;

/// One entry of a symbolic matrix: `Σ coef · param`.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    pub row: usize,
    pub col: usize,
    /// `(parameter index, coefficient)`, one per parameter, in parameter order.
    pub terms: Vec<(usize, f64)>,
}

/// A sparse matrix of symbolic entries, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct SymMatrix {
    pub rows: usize,
    pub cols: usize,
    pub entries: Vec<Entry>,
}

impl SymMatrix {
    pub(crate) fn from_map(
        rows: usize,
        cols: usize,
        map: BTreeMap<(usize, usize, usize), f64>,
    ) -> Self {
        let mut entries: Vec<Entry> = Vec::new();
        for ((r, c, p), v) in map {
            if v == 0.0 {
                continue;
            }
            match entries.last_mut() {
                Some(e) if e.row == r && e.col == c => e.terms.push((p, v)),
                _ => entries.push(Entry {
                    row: r,
                    col: c,
                    terms: vec![(p, v)],
                }),
            }
        }
        SymMatrix {
            rows,
            cols,
            entries,
        }
    }

    /// Numeric value for parameter vector `p`.
    pub fn eval(&self, p: &[f64]) -> DMatrix<f64> {
        let mut m = DMatrix::zeros(self.rows, self.cols);
        for e in &self.entries {
            m[(e.row, e.col)] = e
                .terms
                .iter()
                .map(|(i, c)| if *i == CONSTANT { *c } else { c * p[*i] })
                .sum();
        }
        m
    }

    pub fn get(&self, row: usize, col: usize) -> Option<&Entry> {
        self.entries.iter().find(|e| e.row == row && e.col == col)
    }
}
