//! `seatdyn matrices`: M, C, K, f_c and the state space, as JSON or aligned text.

use crate::{model, ModelArgs};
use crate::{stdout, validate};
use seatdyn_app::matrices::{Matrices, Matrix};
use std::io::Write;

/// One matrix as aligned text, a row at a time.
fn print_matrix(
    out: &mut impl Write,
    name: &str,
    m: &Matrix,
    rows_names: &[String],
    cols: &[String],
) -> std::io::Result<()> {
    writeln!(out, "{name}:")?;
    write!(out, "{:>8}", "")?;
    for c in cols {
        write!(out, "{c:>12}")?;
    }
    writeln!(out)?;
    let mut row = vec![0.0; m.ncols()];
    for (i, r) in rows_names.iter().enumerate() {
        write!(out, "{r:>8}")?;
        m.row_into(i, &mut row);
        for &v in &row {
            if v == 0.0 {
                // Most of a large model's entries: the bytes of `{:>12}` of "0" directly.
                out.write_all(b"           0")?;
            } else {
                write!(out, "{v:>12.5e}")?;
            }
        }
        writeln!(out)?;
    }
    writeln!(out)
}

/// The first number of the result that is not finite, as a JSON path (`validate::whole`'s
/// order: the fields in print order, then row, then column).
fn first_non_finite(r: &Matrices) -> Option<String> {
    let ss = &r.state_space;
    let named = [
        ("M", &r.m),
        ("C", &r.c),
        ("K", &r.k),
        ("f_c", &r.f_c),
        ("state_space.A", &ss.a),
        ("state_space.B", &ss.b),
        ("state_space.C", &ss.c),
        ("state_space.D", &ss.d),
    ];
    let matrix = |(name, m): (&str, &Matrix)| {
        m.first_non_finite()
            .map(|(i, j)| format!("{name}[{i}][{j}]"))
    };
    let scalars = || {
        let g = r
            .g_m_s2
            .filter(|g| !g.is_finite())
            .map(|_| "g_m_s2".to_string());
        g.or_else(|| {
            r.q_static.as_ref().and_then(|q| {
                q.0.iter()
                    .find(|(_, v)| !v.is_finite())
                    .map(|(k, _)| format!("q_static.{k}"))
            })
        })
    };
    named
        .into_iter()
        .find_map(matrix)
        .or_else(scalars)
        .or_else(|| r.t.as_ref().and_then(|t| matrix(("T", t))))
}

/// `seatdyn matrices`: M, C, K and f_c as JSON or aligned text (`seatdyn_app::matrices`).
/// Both are written as they are produced, through one buffer on the locked stdout: the
/// 2000-DOF chain's JSON is 150 MB, which a document tree held 4.3 GB of (issue 27).
pub fn run(model: &ModelArgs, json: bool) -> Result<(), String> {
    let l = model::load(&model.model, &model.params)?;
    let r = seatdyn_app::matrices::run(&l)?;
    if json {
        if let Some(path) = first_non_finite(&r) {
            return Err(validate::not_finite(&path));
        }
        return stdout::json(&r, false);
    }
    let mut out = stdout::buffered();
    text(&mut out, &r).map_err(stdout::write_error)?;
    stdout::done(out)
}

fn text(out: &mut impl Write, r: &Matrices) -> std::io::Result<()> {
    writeln!(
        out,
        "model {} ({} DOF): {}\n",
        r.model,
        r.dof.len(),
        r.description
    )?;
    print_matrix(out, "M [kg, kg m^2]", &r.m, &r.dof, &r.dof)?;
    print_matrix(out, "C [SI]", &r.c, &r.dof, &r.dof)?;
    print_matrix(out, "K [SI]", &r.k, &r.dof, &r.dof)?;
    print_matrix(out, "f_c [SI]", &r.f_c, &r.dof, &r.inputs)
}
