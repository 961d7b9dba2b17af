//! `seatdyn statics`: the static equilibrium under gravity.

use crate::model;
use crate::validate;
use seatdyn::statics::Equilibrium;
use seatdyn_core::{DofKind, ElementKind, ModelDescription};

/// Solve (`seatdyn_app::statics`) and print the equilibrium of `arg` (with `--param`
/// overrides).
pub fn run(arg: &str, overrides: &[String], json: bool) -> Result<(), String> {
    let l = model::load_reference(arg, overrides)?;
    let st = seatdyn_app::statics::run(&l)?;
    if json {
        // The JSON holds the warnings too; stderr tells the person running the script.
        for w in &st.warnings {
            eprintln!("warning: model `{}` under gravity: {w}", l.desc.name);
        }
        validate::print_json(&crate::csv_out::value(&st)?, false)
    } else {
        // The text ends with the warnings, once (they were also on stderr before).
        print!("{}", text(&l.desc, &st.equilibrium));
        Ok(())
    }
}

fn text(desc: &ModelDescription, eq: &Equilibrium) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "model {}: static equilibrium under g = {} m/s^2 ({} Newton iterations)\n",
        desc.name, eq.g, eq.iterations
    );
    let _ = writeln!(s, "{:<12} {:>14}", "DOF", "displacement");
    for (d, v) in desc.dofs.iter().zip(&eq.q) {
        let (x, unit) = match d.kind {
            DofKind::Theta => (v.to_degrees(), "deg"),
            _ => (v * 1000.0, "mm"),
        };
        let _ = writeln!(s, "{:<12} {:>10.3} {unit}", d.name, x);
    }
    if let Some(red) = &desc.reduction {
        let _ = writeln!(s, "\nevery body coordinate (the joints held exactly)");
        for (d, v) in red.full_dofs.iter().zip(&eq.q_full) {
            let (x, unit) = match d.kind {
                DofKind::Theta => (v.to_degrees(), "deg"),
                _ => (v * 1000.0, "mm"),
            };
            let _ = writeln!(s, "{:<12} {:>10.3} {unit}", d.name, x);
        }
    }
    let w = desc
        .elements
        .iter()
        .map(|e| e.name.len())
        .max()
        .unwrap_or(7)
        .max(12);
    let _ = writeln!(
        s,
        "\n{:<w$} {:>14} {:>14}",
        "element", "deflection", "force"
    );
    for (i, e) in desc.elements.iter().enumerate() {
        let (d, du, fu) = match e.kind {
            ElementKind::Rotational => (eq.deflection[i].to_degrees(), "deg", "N m"),
            ElementKind::Translational => (eq.deflection[i] * 1000.0, "mm", "N"),
        };
        let flag = if eq.pulling.contains(&i) {
            "  pulls"
        } else {
            ""
        };
        let _ = writeln!(
            s,
            "{:<w$} {:>10.3} {du:<3} {:>10.2} {fu}{flag}",
            e.name, d, eq.force[i]
        );
    }
    for w in &eq.warnings {
        let _ = writeln!(s, "\nwarning: {w}");
    }
    s
}
