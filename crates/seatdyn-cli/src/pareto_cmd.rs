//! `seatdyn optimize --pareto` shown as text: the front (`seatdyn_app::optimize::pareto`)
//! as a table of power against sag and travel use.

use serde_json::Value;

/// The text summary of the `--json` document.
pub fn print_text(out: &Value) {
    println!(
        "{} {}: Pareto front of weighted absorbed power against sag and travel ({} seats, {:.1} s)",
        out["model"].as_str().unwrap_or(""),
        out["input"].as_str().unwrap_or(""),
        out["front"].as_array().map_or(0, Vec::len),
        out["wall_s"].as_f64().unwrap_or(0.0)
    );
    println!("sag use, travel use: the largest deflection over its limit (1 = at the limit)\n");
    println!(
        "{:>4} {:>12} {:>9} {:>11} {:>16}",
        "#", "power [W]", "sag use", "travel use", "limits scaled"
    );
    for (i, p) in out["front"].as_array().into_iter().flatten().enumerate() {
        println!(
            "{:>4} {:>12.5} {:>9.3} {:>11.3} {:>7.2} x {:<6.2}",
            i + 1,
            p["objective_w"].as_f64().unwrap_or(f64::NAN),
            p["sag_use"].as_f64().unwrap_or(f64::NAN),
            p["travel_use"].as_f64().unwrap_or(f64::NAN),
            p["limit_scale"]["static"].as_f64().unwrap_or(f64::NAN),
            p["limit_scale"]["travel"].as_f64().unwrap_or(f64::NAN),
        );
    }
    println!("\n(--json gives each seat's parameters, sag and travel per element)");
}
