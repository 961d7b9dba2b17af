//! `seatdyn optimize --occupants … --also-input …` shown as text: the robust seat
//! (`seatdyn_app::optimize::robust`) and each case's power and limits.

use serde_json::{json, Value};

/// The text summary of the `--json` document.
pub fn print_text(doc: &Value) {
    println!(
        "{}: robust seat ({} over {} cases): {:.5} W, {}",
        doc["model"].as_str().unwrap_or(""),
        doc["robust"].as_str().unwrap_or(""),
        doc["cases"].as_array().map_or(0, Vec::len),
        doc["objective_w"].as_f64().unwrap_or(f64::NAN),
        if doc["feasible"] == json!(true) {
            "every case within the limits"
        } else {
            "LIMITS NOT MET"
        }
    );
    println!(
        "\n{:<10} {:>8} {:>10} {:<22} {:>12} {:>9}",
        "occupant", "factor", "mass [kg]", "input", "power [W]", "limits"
    );
    for c in doc["cases"].as_array().into_iter().flatten() {
        println!(
            "{:<10} {:>8.3} {:>10.2} {:<22} {:>12.5} {:>9}",
            c["occupant"].as_str().unwrap_or(""),
            c["mass_factor"].as_f64().unwrap_or(f64::NAN),
            c["occupant_mass_kg"].as_f64().unwrap_or(f64::NAN),
            c["input"].as_str().unwrap_or(""),
            c["objective_w"].as_f64().unwrap_or(f64::NAN),
            if c["feasible"] == json!(true) {
                "met"
            } else {
                "NOT MET"
            }
        );
    }
    println!("\nseat:");
    if let Some(m) = doc["params"].as_object() {
        for (k, v) in m {
            println!("  {k:<10} {:>14.6}", v.as_f64().unwrap_or(f64::NAN));
        }
    }
}
