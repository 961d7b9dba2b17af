//! Everything the report takes from the thesis, in one place: which models and bodies it
//! shows, the inputs of chapters 4–5, the printed values quoted beside seatdyn's, the
//! optimisation bounds and limits, and the seat channel the ride section evaluates.
//!
//! Sections ask here rather than calling `seatdyn::thesis` or `seatdyn::design` for thesis
//! bounds themselves, so replacing where the thesis data come from touches this file only.

pub use seatdyn::thesis::Bound;

use seatdyn::design::{Limit, Variable};
use seatdyn::power::Amplitude;
use seatdyn_core::ModelDescription;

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
        ("case2", "5-1", &seatdyn::thesis::TABLE_5_1[..]),
        ("case3", "5-2", &seatdyn::thesis::TABLE_5_2[..]),
    ]
}

/// The design variables (thesis bounds) of a model's optimisation problem.
pub fn design_variables(model_name: &str) -> Option<Vec<Variable>> {
    seatdyn::design::thesis_variables(model_name)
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
