//! Everything the report takes from the thesis, in one place: which models and bodies it
//! shows, the inputs of chapters 4–5, the printed values quoted beside seatdyn's, the
//! optimisation bounds and limits, and the seat channel the ride section evaluates.
//!
//! Sections ask here rather than calling `seatdyn::thesis` or `seatdyn::design` for thesis
//! bounds themselves, so replacing where the thesis data come from touches this file only.

use seatdyn::design::{Limit, Variable};
use seatdyn::power::Amplitude;
use seatdyn_core::ModelDescription;

/// A seat parameter's search bounds and the thesis's printed GA optima (Tables 5.1, 5.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    /// Parameter name in the specs (the thesis prints stiffnesses with a lower-case k).
    pub param: &'static str,
    pub lower: f64,
    pub upper: f64,
    /// Printed optimum for displacement input 0.005 m.
    pub optimum_displacement: f64,
    /// Printed optimum for acceleration input 1 m/s².
    pub optimum_acceleration: f64,
}

const fn b(param: &'static str, lower: f64, upper: f64, od: f64, oa: f64) -> Bound {
    Bound {
        param,
        lower,
        upper,
        optimum_displacement: od,
        optimum_acceleration: oa,
    }
}

/// Table 5.1: Case 2 (8 cushion parameters).
pub const TABLE_5_1: [Bound; 8] = [
    b("K_ch1", 1000.0, 50000.0, 5867.675, 3007.537),
    b("C_ch1", 100.0, 2500.0, 2371.013, 2309.527),
    b("K_cv1", 1000.0, 30000.0, 2609.49, 1924.379),
    b("C_cv1", 100.0, 5000.0, 4931.741, 1594.685),
    b("K_ch2", 1000.0, 25000.0, 1187.633, 5847.221),
    b("C_ch2", 100.0, 3000.0, 2368.324, 2681.862),
    b("K_cv2", 1000.0, 50000.0, 1579.234, 1121.473),
    b("C_cv2", 100.0, 3000.0, 2894.247, 2744.155),
];
/// Table 5.2: Case 3 (12 suspension and cushion parameters).
pub const TABLE_5_2: [Bound; 12] = [
    b("K_sh1", 2000.0, 100000.0, 2918.76, 3304.444),
    b("C_sh1", 100.0, 10000.0, 9607.18, 9909.829),
    b("K_sv1", 100.0, 10000.0, 251.068, 8442.496),
    b("C_sv1", 100.0, 5000.0, 4884.08, 988.245),
    b("K_ch1", 1000.0, 50000.0, 3089.86, 8699.976),
    b("C_ch1", 100.0, 2500.0, 2380.12, 679.79),
    b("K_cv1", 1000.0, 30000.0, 27612.2, 5280.55),
    b("C_cv1", 100.0, 5000.0, 4875.32, 3104.676),
    b("K_ch2", 1000.0, 25000.0, 13678.8, 2029.023),
    b("C_ch2", 100.0, 3000.0, 2213.58, 296.224),
    b("K_cv2", 1000.0, 50000.0, 1286.72, 27627.197),
    b("C_cv2", 100.0, 3000.0, 857.226, 2931.248),
];

/// The thesis's six models (chapters 3–5); other built-in models have their own reports
/// (`seatdyn report --model NAME`).
pub const THESIS_MODELS: [&str; 6] = [
    "case1-0", "case1-21", "case2-0", "case2-21", "case3-0", "case3-21",
];

/// The literature occupants of thesis §1.3 (model-name prefix, legend label).
pub const LITERATURE_OCCUPANTS: [(&str, &str); 7] = [
    ("coermann1", "Coermann 1-DOF"),
    ("wei-griffin1", "Wei & Griffin 1-DOF"),
    ("wei-griffin2", "Wei & Griffin 2-DOF"),
    ("allen2", "Allen 2-DOF"),
    ("suggs3", "Suggs 3-DOF"),
    ("wan-schimmels4", "Wan & Schimmels 4-DOF"),
    ("boileau-rakheja4", "Boileau & Rakheja 4-DOF"),
];

/// The chart style (colour, dash, marker) of an occupant, so that one occupant looks the
/// same in every figure it appears in, whichever other curves share the figure: `0` is the
/// thesis's 14-DOF human, `1 + k` the `k`-th of [`LITERATURE_OCCUPANTS`]. Style 6 (black,
/// solid) is kept for reference curves ([`REFERENCE_STYLE`]), so occupants skip it.
pub fn occupant_style(occupant: usize) -> usize {
    if occupant < REFERENCE_STYLE {
        occupant
    } else {
        occupant + 1
    }
}

/// The chart style of a reference curve (a standard's target, a measurement): black, solid.
pub const REFERENCE_STYLE: usize = 6;

/// The three seats (thesis chapter 3): legend label and model-name prefix.
pub const CASES: [(&str, &str); 3] = [
    ("Case 1 (hard seat)", "case1"),
    ("Case 2 (cushions)", "case2"),
    ("Case 3 (cushions + suspension)", "case3"),
];

/// The five bodies of the seated human: DOF suffix and name.
pub const BODIES: [(&str, &str); 5] = [
    ("1", "thighs, legs, feet"),
    ("2", "pelvis"),
    ("3", "torso"),
    ("4", "head"),
    ("5", "viscera"),
];

/// DOFs whose static displacement the gravity section tabulates: (DOF, column label).
pub const GRAVITY_DOFS: [(&str, &str); 6] = [
    ("z_c", "seat cushion z_c (mm)"),
    ("z_st", "suspension z_st (mm)"),
    ("z2", "pelvis z2 (mm)"),
    ("z4", "head z4 (mm)"),
    ("th2", "pelvis θ2 (°)"),
    ("th3", "torso θ3 (°)"),
];

/// Responses whose transmissibility from z0 the gravity section compares: (DOF, label).
pub const GRAVITY_RESPONSES: [(&str, &str); 3] =
    [("z4", "head z4"), ("z2", "pelvis z2"), ("x4", "head x4")];

/// The seat cushion's vertical DOF (its static sag at the optima).
pub const CUSHION_Z: &str = "z_c";

/// The floor inputs of chapters 4–5: short name, amplitude, label.
pub const INPUTS: [(&str, Amplitude, &str); 2] = [
    (
        "displacement",
        Amplitude::Displacement(0.005),
        "0.005 m displacement",
    ),
    (
        "acceleration",
        Amplitude::Acceleration(1.0),
        "1 m/s² acceleration",
    ),
];

/// The built-in models by name.
pub fn model(name: &str) -> ModelDescription {
    seatdyn_models::by_name(name).expect("built-in model")
}

/// Printed total absorbed power (W): `(case, unweighted, weighted)`, Table 4.1
/// (displacement 0.005 m).
pub const TABLE_4_1_DISPLACEMENT: [(u8, f64, f64); 3] = [
    (1, 13604.0, 8591.4),
    (2, 706.69, 268.59),
    (3, 655.88, 234.72),
];

/// Table 4.2 (acceleration 1 m/s²), as Table 4.1.
pub const TABLE_4_2_ACCELERATION: [(u8, f64, f64); 3] =
    [(1, 235.45, 104.96), (2, 34.41, 49.51), (3, 31.58, 45.3)];

/// Table 5.3: `(case, displacement original, optimal, acceleration original, optimal)` (W).
pub const TABLE_5_3: [(u8, f64, f64, f64, f64); 2] = [
    (2, 268.59, 190.091, 49.51, 34.92),
    (3, 234.72, 84.49, 45.3, 16.12),
];

/// The printed Table 4.1 (`input = 0`, displacement) or 4.2 (acceleration).
pub fn printed_power(input: usize) -> [(u8, f64, f64); 3] {
    if input == 0 {
        TABLE_4_1_DISPLACEMENT
    } else {
        TABLE_4_2_ACCELERATION
    }
}

/// Printed Table 5.3 for `case` (`"case2"`, `"case3"`) and input: (original, optimal).
pub fn printed_optimum_power(case: &str, input: usize) -> (f64, f64) {
    let printed = TABLE_5_3
        .iter()
        .find(|r| format!("case{}", r.0) == case)
        .expect("Table 5.3 has Cases 2 and 3");
    if input == 0 {
        (printed.1, printed.2)
    } else {
        (printed.3, printed.4)
    }
}

/// The thesis's seat-optimisation problems: case, table number, printed bounds and optima.
pub fn optimisation_tables() -> [(&'static str, &'static str, &'static [Bound]); 2] {
    [
        ("case2", "5-1", &TABLE_5_1[..]),
        ("case3", "5-2", &TABLE_5_2[..]),
    ]
}

/// The design variables of a model's optimisation problem: the thesis models declare Tables
/// 5.1/5.2 in their specs (`design:`; a test checks them against the printed tables).
pub fn design_variables(desc: &ModelDescription) -> Option<Vec<Variable>> {
    let v = seatdyn::design::declared_variables(desc);
    (!v.is_empty()).then_some(v)
}

/// The default sag and travel limits of the constrained problem (docs/optimisation.md).
pub fn limits(desc: &ModelDescription, variables: &[Variable]) -> Vec<Limit> {
    seatdyn::design::default_limits(desc, variables)
}

/// The channel of the quarter-car models at which the ride section reads the seat pan.
pub const SEAT_CHANNEL: &str = "seat.z";

/// ISO 8608 road classes and vehicle speeds (km/h) of the ride section.
pub const ROAD_CLASSES: [&str; 5] = ["A", "B", "C", "D", "E"];
pub const SPEEDS_KMH: [f64; 3] = [40.0, 70.0, 100.0];
