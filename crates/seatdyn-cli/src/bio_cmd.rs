//! `seatdyn bio`: apparent mass, driving-point impedance and seat-to-head transmissibility
//! at the spec's tagged seat pan and head (thesis §1.4; ISO 5982 quantities), rendered:
//! the numbers are `seatdyn_app::bio`'s.

use crate::analysis::parse_grid;
use crate::model::Loaded;
use seatdyn::biodynamic::Biodynamics;
use seatdyn::C64;

const AXES: [&str; 2] = ["x", "z"];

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

/// `seatdyn bio` (computed by `seatdyn_app::bio`) as text, JSON or CSV.
pub fn run(l: &Loaded, freq: &str, format: Format) -> Result<String, String> {
    let bio = seatdyn_app::bio::run(l, &parse_grid(freq)?)?;
    let b = &bio.curves;
    Ok(match format {
        Format::Json => {
            let v = crate::csv_out::value(&bio)?;
            crate::validate::whole(&v)?;
            v.to_string()
        }
        Format::Csv => csv(b),
        Format::Text => text(l, b),
    })
}
