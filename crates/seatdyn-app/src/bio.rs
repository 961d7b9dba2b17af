//! `bio`: apparent mass, driving-point impedance and seat-to-head transmissibility at the
//! spec's tagged seat pan and head (thesis §1.4; ISO 5982 quantities).

use crate::error::{analysis, Result};
use crate::{Named, Session};
use seatdyn::biodynamic::{biodynamics, Biodynamics};
use seatdyn::C64;
use serde::Serialize;

const AXES: [&str; 2] = ["x", "z"];

/// Complex values as `[re, im]` pairs.
pub type Curve = Vec<(f64, f64)>;

#[derive(Clone, Debug, Serialize)]
pub struct PerAxis {
    pub x: Curve,
    pub z: Curve,
}

/// Over the seat pan's own motion: the axes along which it moves only.
#[derive(Clone, Debug, Serialize)]
pub struct DrivingPoint {
    pub apparent_mass_kg: Named<Curve>,
    pub impedance_n_s_m: Named<Curve>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Definitions {
    pub apparent_mass_kg: &'static str,
    pub impedance_n_s_m: &'static str,
    pub driving_point: &'static str,
    pub stht: &'static str,
    pub undefined: &'static str,
}

const DEFINITIONS: Definitions = Definitions {
    apparent_mass_kg: "seat-pan force on the occupant / floor acceleration, per input axis",
    impedance_n_s_m: "seat-pan force on the occupant / floor velocity, per input axis",
    driving_point: "the same over the seat-pan surface's motion",
    stht: "head motion / seat-pan surface motion; first letter the head axis, second the input axis",
    undefined: "quantities over the seat-pan surface's motion along an axis it does not move along (a cushion without x motion) are left out",
};

#[derive(Clone, Debug, Serialize)]
pub struct Bio {
    pub model: String,
    pub freq_hz: Vec<f64>,
    pub apparent_mass_kg: PerAxis,
    pub impedance_n_s_m: PerAxis,
    pub driving_point: DrivingPoint,
    pub definitions: Definitions,
    /// With a tagged head: `zz`, `zx`, … (head axis, input axis), input axes the pan moves along.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stht: Option<Named<Curve>>,
    /// The runtime's result, for the CSV and text forms.
    #[serde(skip)]
    pub curves: Biodynamics,
}

fn pairs(v: &[C64]) -> Curve {
    v.iter().map(|c| (c.re, c.im)).collect()
}

fn per_axis(v: &[Vec<C64>; 2]) -> PerAxis {
    PerAxis {
        x: pairs(&v[0]),
        z: pairs(&v[1]),
    }
}

fn moving(v: &[Vec<C64>; 2], moves: [bool; 2]) -> Named<Curve> {
    AXES.iter()
        .enumerate()
        .filter(|(a, _)| moves[*a])
        .map(|(a, ax)| (ax.to_string(), pairs(&v[a])))
        .collect()
}

/// The curves on `freq_hz` (from [`crate::grid`]).
pub fn run(s: &Session, freq_hz: &[f64]) -> Result<Bio> {
    let b = biodynamics(&s.desc, &s.params, freq_hz).map_err(analysis)?;
    let stht = b.stht.as_ref().map(|t| {
        let mut m = Named::default();
        for (h, hx) in AXES.iter().enumerate() {
            for (i, ix) in AXES.iter().enumerate() {
                if b.seat_moves[i] {
                    m.0.push((format!("{hx}{ix}"), pairs(&t[h][i])));
                }
            }
        }
        m
    });
    Ok(Bio {
        model: s.desc.name.clone(),
        freq_hz: b.freq_hz.clone(),
        apparent_mass_kg: per_axis(&b.apparent_mass),
        impedance_n_s_m: per_axis(&b.impedance),
        driving_point: DrivingPoint {
            apparent_mass_kg: moving(&b.apparent_mass_seat, b.seat_moves),
            impedance_n_s_m: moving(&b.impedance_seat, b.seat_moves),
        },
        definitions: DEFINITIONS,
        stht,
        curves: b,
    })
}
