//! `seatdyn statics`: the static equilibrium under gravity.

use crate::model;
use crate::validate;
use seatdyn::statics::{self, Equilibrium};
use seatdyn_core::{DofKind, ElementKind, ModelDescription};
use serde_json::{json, Map, Value};

/// Solve and print the equilibrium of `arg` (with `--param` overrides).
pub fn run(arg: &str, overrides: &[String], json: bool) -> Result<(), String> {
    let l = model::load_reference(arg, overrides)?;
    let g = statics::STANDARD_GRAVITY;
    let eq = statics::solve(&l.desc, &l.params, g)
        .map_err(|e| format!("model `{}` under gravity: {e}", l.desc.name))?;
    if json {
        // The JSON holds the warnings too; stderr tells the person running the script.
        for w in &eq.warnings {
            eprintln!("warning: model `{}` under gravity: {w}", l.desc.name);
        }
        validate::print_json(&to_json(&l.desc, &eq), false)
    } else {
        // The text ends with the warnings, once (they were also on stderr before).
        print!("{}", text(&l.desc, &eq));
        Ok(())
    }
}

/// DOF → static displacement (m or rad).
fn q_map(desc: &ModelDescription, q: &[f64]) -> Value {
    let mut m = Map::new();
    for (d, v) in desc.dofs.iter().zip(q) {
        m.insert(d.name.clone(), json!(v));
    }
    Value::Object(m)
}

fn to_json(desc: &ModelDescription, eq: &Equilibrium) -> Value {
    let elements: Vec<Value> = desc
        .elements
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let rot = e.kind == ElementKind::Rotational;
            json!({
                "name": e.name,
                "group": e.group,
                "line": if rot { "rotation" } else { e.line.name() },
                "deflection": eq.deflection[i],
                "deflection_unit": if rot { "rad" } else { "m" },
                "force": eq.force[i],
                "force_unit": if rot { "N m" } else { "N" },
                "pulling": eq.pulling.contains(&i),
            })
        })
        .collect();
    json!({
        "model": desc.name,
        "g_m_s2": eq.g,
        "iterations": eq.iterations,
        "q_static": q_map(desc, &eq.q),
        "elements": elements,
        "warnings": eq.warnings,
    })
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
