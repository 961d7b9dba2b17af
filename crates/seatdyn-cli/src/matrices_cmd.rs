//! `seatdyn matrices`: M, C, K, f_c and the state space, as JSON or aligned text; and the
//! JSON form of a matrix, shared with the JSON export.

use crate::{model, ModelArgs};
use crate::{statics_cmd, validate};
use serde_json::{json, Value};

pub fn rows(m: &nalgebra::DMatrix<f64>) -> Value {
    Value::Array(
        (0..m.nrows())
            .map(|i| Value::Array((0..m.ncols()).map(|j| json!(m[(i, j)])).collect()))
            .collect(),
    )
}

fn print_matrix(name: &str, m: &nalgebra::DMatrix<f64>, rows_names: &[String], cols: &[String]) {
    println!("{name}:");
    print!("{:>8}", "");
    for c in cols {
        print!("{c:>12}");
    }
    println!();
    for (i, r) in rows_names.iter().enumerate() {
        print!("{r:>8}");
        for j in 0..m.ncols() {
            let v = m[(i, j)];
            if v == 0.0 {
                print!("{:>12}", "0");
            } else {
                print!("{v:>12.5e}");
            }
        }
        println!();
    }
    println!();
}

/// The state space with the floor displacements (or the named inputs) as its inputs and the
/// DOFs as its outputs (`seatdyn::system::LinearSystem::floor_state_space`).
fn floor_state_space_json(desc: &seatdyn_core::ModelDescription, p: &[f64]) -> serde_json::Value {
    let sys = seatdyn::system::LinearSystem::new(desc, p);
    let ss = sys.floor_state_space();
    let n = sys.n;
    let rows_q: Vec<nalgebra::DVector<f64>> = (0..n)
        .map(|i| nalgebra::DVector::from_fn(n, |j, _| if i == j { 1.0 } else { 0.0 }))
        .collect();
    let (c, d) = ss
        .outputs(&rows_q, seatdyn::system::Quantity::Displacement)
        .expect("displacement outputs are proper");
    let dofs = desc.dofs.iter().map(|d| d.name.clone());
    let states: Vec<String> = dofs
        .clone()
        .chain(desc.dofs.iter().map(|d| format!("{}_v", d.name)))
        .collect();
    json!({
        "A": rows(&ss.a),
        "B": rows(&ss.b),
        "C": rows(&c),
        "D": rows(&d),
        "inputs": desc.inputs.iter().map(|u| u.name.as_str()).collect::<Vec<_>>(),
        "states": states,
        "outputs": dofs.collect::<Vec<_>>(),
    })
}

/// `seatdyn matrices`: M, C, K and f_c as JSON or aligned text.
pub fn run(model: &ModelArgs, json: bool) -> Result<(), String> {
    let l = model::load(&model.model, &model.params)?;
    let m = l.desc.matrices(&l.params);
    let dof: Vec<String> = l.desc.dofs.iter().map(|d| d.name.clone()).collect();
    if json {
        let out = json!({
            "model": l.desc.name,
            "dof": dof,
            "inputs": l.desc.input_columns(),
            "M": rows(&m.m),
            "C": rows(&m.c),
            "K": rows(&m.k),
            "f_c": rows(&m.f_c),
            "state_space": floor_state_space_json(&l.desc, &l.params),
        });
        let mut out = statics_cmd::with_q_static(out, &l.desc);
        if let Some(r) = &l.desc.reduction {
            // q_full = T q: every body coordinate from the DOFs the joints leave.
            let t: Vec<Vec<f64>> =
                r.t.iter()
                    .map(|row| {
                        let mut v = vec![0.0; dof.len()];
                        for &(j, c) in row {
                            v[j] += c;
                        }
                        v
                    })
                    .collect();
            out["coordinates"] = json!(r.full_dofs.iter().map(|d| &d.name).collect::<Vec<_>>());
            out["T"] = json!(t);
        }
        validate::print_json(&out, false)?;
    } else {
        println!(
            "model {} ({} DOF): {}\n",
            l.desc.name,
            dof.len(),
            l.desc.description
        );
        let inputs = l.desc.input_columns();
        print_matrix("M [kg, kg m^2]", &m.m, &dof, &dof);
        print_matrix("C [SI]", &m.c, &dof, &dof);
        print_matrix("K [SI]", &m.k, &dof, &dof);
        print_matrix("f_c [SI]", &m.f_c, &dof, &inputs);
    }
    Ok(())
}
