//! The text summary of `seatdyn ride` (without `--json`): what was driven, then the ISO
//! 2631-1 figures a seat engineer reads first. It renders the JSON result, so both outputs
//! always carry the same numbers.

use serde_json::Value;

/// A number as people write it: whole numbers without decimals, others to 4 places.
fn num(v: &Value) -> String {
    match v.as_f64() {
        Some(x) if x.fract() == 0.0 && x.abs() < 1e9 => format!("{x}"),
        Some(x) => format!("{x:.4}"),
        None => v.as_str().unwrap_or("-").to_string(),
    }
}

fn channels(out: &mut String, title: &str, v: &Value, unit: &str) {
    if let Some(m) = v.as_object() {
        let cells: Vec<String> = m.iter().map(|(k, x)| format!("{k} {}", num(x))).collect();
        out.push_str(&format!("  {title:<26} {} {unit}\n", cells.join(", ")));
    }
}

pub fn render(v: &Value) -> String {
    let input = &v["input"];
    let given = if input["kind"] == "road" {
        format!(
            "road {} at {} km/h, {} s simulated at {} Hz",
            input["road"].as_str().unwrap_or("?"),
            num(&input["speed_kmh"]),
            num(&input["simulated_s"]),
            num(&input["fs_hz"])
        )
    } else {
        format!(
            "measured floor record {} ({} samples at {} Hz)",
            input["file"].as_str().unwrap_or("?"),
            input["samples"],
            num(&input["fs_hz"])
        )
    };
    let mut s = format!(
        "{}: {given}\n\nISO 2631-1\n",
        v["model"].as_str().unwrap_or("?")
    );
    channels(&mut s, "weighted r.m.s. a_w", &v["a_w_m_s2"], "m/s2");
    channels(&mut s, "VDV", &v["vdv_m_s1_75"], "m/s1.75");
    s.push_str(&format!(
        "  {:<26} {} m/s2: {}\n",
        "vibration total value",
        num(&v["vtv_m_s2"]),
        v["comfort"].as_str().unwrap_or("-")
    ));
    s.push_str(&format!(
        "  {:<26} {} m/s2 (seat, governing axis); caution zone from {} h\n",
        "health value",
        num(&v["health_a_w_m_s2"]),
        num(&v["hgcz_hours"]["lower"])
    ));
    s.push_str(&format!(
        "  {:<26} MTVV {} m/s2, crest factor {}{}\n",
        "seat z peaks",
        num(&v["mtvv_m_s2"]),
        num(&v["crest_factor"]),
        if v["additional_methods_needed"] == true {
            " (additional methods advised, 6.3.3)"
        } else {
            ""
        }
    ));
    channels(&mut s, "SEAT (ISO 10326-1)", &v["seat_value_percent"], "%");
    let eu = &v["eu_2002_44"];
    s.push_str(&format!(
        "\nEU 2002/44/EC over {} h: A(8) {} m/s2 ({}), daily VDV {} m/s1.75 ({})\n",
        num(&v["exposure_h"]),
        num(&eu["a8_m_s2"]),
        eu["a8_level"].as_str().unwrap_or("-"),
        num(&eu["vdv_day_m_s1_75"]),
        eu["vdv_level"].as_str().unwrap_or("-")
    ));
    s.push_str(&format!(
        "\nabsorbed power {} W: {}\n",
        num(&v["absorbed_power_w"]),
        v["absorbed_power_definition"].as_str().unwrap_or("")
    ));
    s
}
