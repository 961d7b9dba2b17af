//! `seatdyn matrices`: M, C, K, f_c and the state space, as JSON or aligned text.

use crate::validate;
use crate::{model, ModelArgs};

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

/// `seatdyn matrices`: M, C, K and f_c as JSON or aligned text (`seatdyn_app::matrices`).
pub fn run(model: &ModelArgs, json: bool) -> Result<(), String> {
    let l = model::load(&model.model, &model.params)?;
    let r = seatdyn_app::matrices::run(&l)?;
    if json {
        return validate::print_json(&crate::csv_out::value(&r)?, false);
    }
    println!(
        "model {} ({} DOF): {}\n",
        r.model,
        r.dof.len(),
        r.description
    );
    let m = l.desc.matrices(&l.params);
    print_matrix("M [kg, kg m^2]", &m.m, &r.dof, &r.dof);
    print_matrix("C [SI]", &m.c, &r.dof, &r.dof);
    print_matrix("K [SI]", &m.k, &r.dof, &r.dof);
    print_matrix("f_c [SI]", &m.f_c, &r.dof, &r.inputs);
    Ok(())
}
