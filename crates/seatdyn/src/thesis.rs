//! The thesis's optimisation bounds (Kumbhar 2013, Tables 5.1–5.2, transcribed from
//! `tables.yaml`), with its printed GA optima. The printed powers (Tables 4.1, 4.2, 5.3)
//! are report data and live in `seatdyn-report`'s `thesis_data`.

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

/// The bounds table of the thesis's optimisation problem for a model (`case2-*`, `case3-*`).
pub fn bounds_for(model: &str) -> Option<&'static [Bound]> {
    if model.starts_with("case2") {
        Some(&TABLE_5_1)
    } else if model.starts_with("case3") {
        Some(&TABLE_5_2)
    } else {
        None
    }
}
