//! The numeric matrices and state space at the export's parameter values, each entry named
//! by its row and column and given its unit; and their long-format CSV.

use crate::{num, units, Export, F_C_COLUMNS, INPUT_NAMES};
use nalgebra::{DMatrix, DVector};
use seatdyn::system::{LinearSystem, Quantity};
use seatdyn_core::DofKind;

/// One named matrix: `values[(i, j)]` has unit `units[i][j]`.
#[derive(Clone, Debug)]
pub struct Table {
    /// `M`, `C`, `K`, `f_c`, `state_space.A`, `state_space.B`, `state_space.C`, `state_space.D`.
    pub name: &'static str,
    pub rows: Vec<String>,
    pub cols: Vec<String>,
    pub values: DMatrix<f64>,
    pub units: Vec<Vec<String>>,
}

/// The header of the long-format CSV.
pub const CSV_HEADER: &str = "matrix,row,col,row_name,col_name,value,unit";

/// M, C, K, f_c (as `seatdyn matrices` computes them) and A, B, C, D of the state space.
pub fn tables(e: &Export) -> Vec<Table> {
    let desc = e.desc();
    let n = e.n();
    let kinds: Vec<DofKind> = desc.dofs.iter().map(|d| d.kind).collect();
    let dofs = e.dof_names();
    let columns: Vec<String> = F_C_COLUMNS.iter().map(|s| s.to_string()).collect();
    let inputs: Vec<String> = INPUT_NAMES.iter().map(|s| s.to_string()).collect();
    let ni = inputs.len();
    let states = e.state_names();
    let outputs = e.outputs();
    let out_names: Vec<String> = outputs.iter().map(|o| o.name.clone()).collect();
    let sys = LinearSystem::new(desc, &e.values);
    let ss = sys.floor_state_space();
    let rows: Vec<DVector<f64>> = outputs
        .iter()
        .map(|o| {
            let mut r = DVector::zeros(n);
            for &(i, c) in &o.row {
                r[i] += c;
            }
            r
        })
        .collect();
    let (c_out, d_out) = ss
        .outputs(&rows, Quantity::Displacement)
        .expect("displacement outputs are proper");
    let mats = desc.matrices(&e.values);
    let grid = |r: usize, c: usize, f: &dyn Fn(usize, usize) -> String| -> Vec<Vec<String>> {
        (0..r).map(|i| (0..c).map(|j| f(i, j)).collect()).collect()
    };
    let mech = |name: &'static str, values: DMatrix<f64>| Table {
        name,
        rows: dofs.clone(),
        cols: if name == "f_c" {
            columns.clone()
        } else {
            dofs.clone()
        },
        units: grid(n, values.ncols(), &|i, j| {
            if name == "f_c" {
                units::matrix_entry(name, kinds[i], None, j)
            } else {
                units::matrix_entry(name, kinds[i], Some(kinds[j]), 0)
            }
        }),
        values,
    };
    let state = |i: usize| units::state_dim(&kinds, i);
    let output_dim = |i: usize| {
        units::dof_dim(if outputs[i].unit == "rad" {
            DofKind::Theta
        } else {
            DofKind::X
        })
    };
    vec![
        mech("M", mats.m),
        mech("C", mats.c),
        mech("K", mats.k),
        mech("f_c", mats.f_c),
        Table {
            name: "state_space.A",
            rows: states.clone(),
            cols: states.clone(),
            units: grid(2 * n, 2 * n, &|i, j| {
                state(i).per_second(1).over(state(j)).render()
            }),
            values: ss.a.clone(),
        },
        Table {
            name: "state_space.B",
            rows: states.clone(),
            cols: inputs.clone(),
            units: grid(2 * n, ni, &|i, j| {
                state(i).per_second(1).over(units::input_dim(j)).render()
            }),
            values: ss.b.clone(),
        },
        Table {
            name: "state_space.C",
            rows: out_names.clone(),
            cols: states.clone(),
            units: grid(outputs.len(), 2 * n, &|i, j| {
                output_dim(i).over(state(j)).render()
            }),
            values: c_out,
        },
        Table {
            name: "state_space.D",
            rows: out_names,
            cols: inputs,
            units: grid(outputs.len(), ni, &|i, j| {
                output_dim(i).over(units::input_dim(j)).render()
            }),
            values: d_out,
        },
    ]
}

/// The tables as one long-format CSV ([`CSV_HEADER`]): one line per entry, zeros included,
/// `row` and `col` counted from 1; ASCII; numbers shortest-round-trip.
pub fn csv(tables: &[Table]) -> String {
    let mut s = String::from(CSV_HEADER);
    s.push('\n');
    for t in tables {
        for i in 0..t.values.nrows() {
            for j in 0..t.values.ncols() {
                s.push_str(&format!(
                    "{},{},{},{},{},{},{}\n",
                    t.name,
                    i + 1,
                    j + 1,
                    t.rows[i],
                    t.cols[j],
                    num(t.values[(i, j)]),
                    t.units[i][j]
                ));
            }
        }
    }
    s
}
