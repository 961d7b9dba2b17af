//! `seatdyn bio`: apparent mass, driving-point impedance and seat-to-head transmissibility
//! at the spec's tagged seat pan and head (thesis §1.4; ISO 5982 quantities).

use crate::analysis::parse_grid;
use crate::model::Loaded;
use seatdyn::biodynamic::{biodynamics, Biodynamics};
use seatdyn::C64;
use serde_json::{json, Value};

const AXES: [&str; 2] = ["x", "z"];

fn pairs(v: &[C64]) -> Value {
    v.iter().map(|c| json!([c.re, c.im])).collect()
}

fn per_axis(v: &[Vec<C64>; 2]) -> Value {
    json!({"x": pairs(&v[0]), "z": pairs(&v[1])})
}

/// The axes along which the seat pan moves (a quantity over its motion is defined).
fn moving(v: &[Vec<C64>; 2], moves: [bool; 2]) -> Value {
    let mut m = serde_json::Map::new();
    for (a, ax) in AXES.iter().enumerate() {
        if moves[a] {
            m.insert(ax.to_string(), pairs(&v[a]));
        }
    }
    Value::Object(m)
}

fn to_json(l: &Loaded, b: &Biodynamics) -> Value {
    let mut out = json!({
        "model": l.desc.name,
        "freq_hz": b.freq_hz,
        "apparent_mass_kg": per_axis(&b.apparent_mass),
        "impedance_n_s_m": per_axis(&b.impedance),
        "driving_point": {
            "apparent_mass_kg": moving(&b.apparent_mass_seat, b.seat_moves),
            "impedance_n_s_m": moving(&b.impedance_seat, b.seat_moves),
        },
        "definitions": {
            "apparent_mass_kg": "seat-pan force on the occupant / floor acceleration, per input axis",
            "impedance_n_s_m": "seat-pan force on the occupant / floor velocity, per input axis",
            "driving_point": "the same over the seat-pan surface's motion",
            "stht": "head motion / seat-pan surface motion; first letter the head axis, second the input axis",
            "undefined": "quantities over the seat-pan surface's motion along an axis it does not move along (a cushion without x motion) are left out",
        },
    });
    if let Some(t) = &b.stht {
        let mut m = serde_json::Map::new();
        for (h, hx) in AXES.iter().enumerate() {
            for (i, ix) in AXES.iter().enumerate() {
                if b.seat_moves[i] {
                    m.insert(format!("{hx}{ix}"), pairs(&t[h][i]));
                }
            }
        }
        out["stht"] = Value::Object(m);
    }
    out
}

/// Columns of the CSV and text outputs: name, unit, values.
fn columns(b: &Biodynamics) -> Vec<(String, &'static str, &[C64])> {
    let mut c: Vec<(String, &'static str, &[C64])> = Vec::new();
    for (a, ax) in AXES.iter().enumerate() {
        c.push((format!("apms_{ax}"), "kg", &b.apparent_mass[a]));
        c.push((format!("dpmi_{ax}"), "n_s_m", &b.impedance[a]));
        if b.seat_moves[a] {
            c.push((format!("apms_seat_{ax}"), "kg", &b.apparent_mass_seat[a]));
        }
    }
    if let Some(t) = &b.stht {
        for (h, hx) in AXES.iter().enumerate() {
            for (i, ix) in AXES.iter().enumerate().filter(|(i, _)| b.seat_moves[*i]) {
                c.push((format!("stht_{hx}{ix}"), "", &t[h][i]));
            }
        }
    }
    c
}

fn csv(b: &Biodynamics) -> String {
    let cols = columns(b);
    let mut head = vec!["freq_hz".to_string()];
    for (n, u, _) in &cols {
        let unit = if u.is_empty() {
            String::new()
        } else {
            format!("_{u}")
        };
        head.push(format!("{n}_mag{unit}"));
        head.push(format!("{n}_phase_deg"));
    }
    let mut s = head.join(",") + "\n";
    for (j, f) in b.freq_hz.iter().enumerate() {
        let mut row = vec![f.to_string()];
        for (_, _, v) in &cols {
            row.push(v[j].norm().to_string());
            row.push(v[j].arg().to_degrees().to_string());
        }
        s += &(row.join(",") + "\n");
    }
    s
}

fn text(l: &Loaded, b: &Biodynamics) -> String {
    let mut s = format!(
        "{}: seat-pan apparent mass and impedance (vertical; over floor motion and at the \
         driving point) and seat-to-head transmissibility\n{:>8} {:>12} {:>8} {:>12} {:>13} \
         {:>10} {:>8}\n",
        l.desc.name,
        "f [Hz]",
        "|APMS| [kg]",
        "ph [deg]",
        "|DP APMS|",
        "|Z| [N s/m]",
        "|STHT zz|",
        "ph [deg]"
    );
    for (j, f) in b.freq_hz.iter().enumerate() {
        let (m, z) = (b.apparent_mass[1][j], b.impedance[1][j]);
        // Over the seat pan's own motion: undefined where the pan does not move vertically.
        let dp = if b.seat_moves[1] {
            format!("{:>12.3}", b.apparent_mass_seat[1][j].norm())
        } else {
            format!("{:>12}", "-")
        };
        let tcol = match (&b.stht, b.seat_moves[1]) {
            (Some(t), true) => format!(
                "{:>10.4} {:>8.1}",
                t[1][1][j].norm(),
                t[1][1][j].arg().to_degrees()
            ),
            _ => format!("{:>10} {:>8}", "-", "-"),
        };
        s += &format!(
            "{f:>8.3} {:>12.3} {:>8.1} {dp} {:>13.1} {tcol}\n",
            m.norm(),
            m.arg().to_degrees(),
            z.norm()
        );
    }
    s
}

pub enum Format {
    Text,
    Json,
    Csv,
}

pub fn run(l: &Loaded, freq: &str, format: Format) -> Result<String, String> {
    let f = parse_grid(freq)?;
    let b = biodynamics(&l.desc, &l.params, &f).map_err(|e| e.to_string())?;
    Ok(match format {
        Format::Json => {
            let v = to_json(l, &b);
            crate::validate::whole(&v)?;
            v.to_string()
        }
        Format::Csv => csv(&b),
        Format::Text => text(l, &b),
    })
}
