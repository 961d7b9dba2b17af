//! A derived model written for other tools (pure: file contents as strings and bytes, no I/O).
//!
//! Every emitter starts from the derivation's symbolic matrices ([`seatdyn_derive::Derived`]):
//! each entry of `M, C, K, f_c` is `Σ coef · param` with the exact geometric coefficient,
//! printed shortest-round-trip, so the parameters stay inputs of the emitted code with the
//! spec's defaults (or the values the caller chose). The state space takes the floor
//! displacements as its only inputs ([`seatdyn::system::LinearSystem::floor_state_space`]),
//! the floor's velocity absorbed into the state, so a tool that drives `z0` alone gets the
//! frequency response (eq. 3.5's `[x0, z0, x0_dot, z0_dot]` inputs were silently wrong when
//! the rates were left at zero):
//!
//! ```text
//! f_c = [F_d, F_r] (columns x0, z0 | x0_dot, z0_dot)   G = M⁻¹ F_r
//! x = [q; v], v = q̇ − G u   u = [x0, z0]   A = [[0, I], [−M⁻¹K, −M⁻¹C]]
//! B = [[G], [M⁻¹ (F_d − C G)]]   y = C x: every DOF, then each tagged site's x and z   D = 0
//! ```
//!
//! The emitted code solves with M (never assumes it diagonal).
//!
//! - [`matlab`]: Octave/MATLAB function files;
//! - [`python`]: a numpy-only Python module;
//! - [`fmu`]: FMI 2.0 C source and `modelDescription.xml`, and [`zip`] to package them;
//! - [`tables`]: the numeric matrices and state space with names and units, and their CSV;
//! - [`document`]: the JSON export's content as a `Serialize` value.

pub mod document;
pub mod fmu;
pub mod matlab;
pub mod names;
pub mod python;
pub mod tables;
pub mod units;
pub mod zip;

use seatdyn_core::{DofKind, ModelDescription, Param};
use seatdyn_derive::{Derived, SymMatrix};

/// Names of the columns of `f_c` (the core's [`seatdyn_core::INPUTS`]): the floor
/// displacements and their rates.
pub const F_C_COLUMNS: [&str; 4] = seatdyn_core::INPUTS;
/// Units of [`F_C_COLUMNS`].
pub const F_C_COLUMN_UNITS: [&str; 4] = ["m", "m", "m/s", "m/s"];
/// Names of the state-space inputs: the floor displacements only.
pub const INPUT_NAMES: [&str; 2] = ["x0", "z0"];
/// Units of [`INPUT_NAMES`].
pub const INPUT_UNITS: [&str; 2] = ["m", "m"];

/// One output of the state space: a sparse row over the DOFs (`y = row · q`).
#[derive(Clone, Debug, PartialEq)]
pub struct Output {
    pub name: String,
    pub unit: &'static str,
    pub row: Vec<(usize, f64)>,
    pub description: String,
}

/// What an emitter needs: the derivation and the parameter values written as defaults.
pub struct Export<'a> {
    pub derived: &'a Derived,
    /// Parameter values (SI, in `description.params` order) written as the defaults.
    pub values: Vec<f64>,
    /// The tool that wrote the export, for the header comments (e.g. `seatdyn 0.1.0`).
    pub generator: String,
}

impl<'a> Export<'a> {
    /// An export with the spec's defaults.
    pub fn new(derived: &'a Derived, generator: &str) -> Self {
        Export {
            derived,
            values: derived.description.defaults(),
            generator: generator.to_string(),
        }
    }

    pub fn desc(&self) -> &ModelDescription {
        &self.derived.description
    }

    pub fn n(&self) -> usize {
        self.desc().n_dof()
    }

    /// The model name as an identifier in every target language (`case3-21` → `case3_21`).
    pub fn module_name(&self) -> String {
        identifier(&self.desc().name)
    }

    /// The four symbolic matrices with their names in the exports.
    pub fn symbolic(&self) -> [(&'static str, &SymMatrix); 4] {
        let d = self.derived;
        [
            ("M", &d.mass),
            ("C", &d.damping),
            ("K", &d.stiffness),
            ("f_c", &d.input),
        ]
    }

    /// DOF names, as `seatdyn matrices --json` prints them.
    pub fn dof_names(&self) -> Vec<String> {
        self.desc().dofs.iter().map(|d| d.name.clone()).collect()
    }

    /// State names: the DOFs, then their velocity states `v = q̇ − G u` (`x1`, …, `x1_v`, …):
    /// the rate of the DOF less the part the floor's velocity feeds through the dampers
    /// directly (equal to the rate whenever the floor is still).
    pub fn state_names(&self) -> Vec<String> {
        let mut s = self.dof_names();
        s.extend(self.desc().dofs.iter().map(|d| format!("{}_v", d.name)));
        s
    }

    /// State units: m or rad, then m/s or rad/s.
    pub fn state_units(&self) -> Vec<&'static str> {
        let d = &self.desc().dofs;
        let mut u: Vec<&'static str> = d.iter().map(|d| units::dof(d.kind)).collect();
        u.extend(d.iter().map(|d| units::dof_rate(d.kind)));
        u
    }

    /// The outputs: every DOF, then the x and z displacement of each tagged site that moves
    /// with the DOFs (sites on the ground are the input itself; a coordinate the site's body
    /// cannot move in is left out).
    pub fn outputs(&self) -> Vec<Output> {
        let desc = self.desc();
        let mut out: Vec<Output> = desc
            .dofs
            .iter()
            .enumerate()
            .map(|(i, d)| Output {
                name: d.name.clone(),
                unit: units::dof(d.kind),
                row: vec![(i, 1.0)],
                description: format!("DOF {} of body {}", d.name, d.body),
            })
            .collect();
        for s in desc.sites.iter().filter(|s| !s.on_ground()) {
            for (axis, row) in [("x", &s.x_row), ("z", &s.z_row)] {
                let row: Vec<(usize, f64)> = row.iter().copied().filter(|r| r.1 != 0.0).collect();
                if row.is_empty() {
                    continue;
                }
                out.push(Output {
                    name: seatdyn_core::channel_name(s.tag.name(), axis),
                    unit: units::dof(DofKind::X),
                    row,
                    description: format!(
                        "{axis} displacement of the {} site (body {} at x = {} m, z = {} m)",
                        s.tag.name(),
                        s.body,
                        num(s.position[0]),
                        num(s.position[1])
                    ),
                });
            }
        }
        out
    }

    /// `(parameter, value)` pairs in parameter order.
    pub fn params(&self) -> impl Iterator<Item = (&Param, f64)> {
        self.desc().params.iter().zip(self.values.iter().copied())
    }
}

/// A name as an identifier, for the few places a target language needs one (a module or
/// function name; the collision check of every name): the one mangling rule of the
/// exports (docs/json.md, "Names"): every character other than an ASCII letter, digit or
/// `_` becomes `_` (`seat_pan.z` → `seat_pan_z`, `case3-21` → `case3_21`), and `m_` goes
/// before a name that does not start with a letter. Strings (output names, CSV headers, FMI
/// structured names, dict keys) keep the name as it is.
pub fn identifier(name: &str) -> String {
    let mut s: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if !s.starts_with(|c: char| c.is_ascii_alphabetic()) {
        s.insert_str(0, "m_");
    }
    s
}

/// A number printed shortest-round-trip (exact: parsing it gives the same `f64`), with the
/// sign of zero dropped. Valid in C, Python, MATLAB, JSON and CSV alike.
pub fn num(x: f64) -> String {
    let x = if x == 0.0 { 0.0 } else { x };
    format!("{x:?}")
}

/// A symbolic entry `Σ coef · param` as an expression, `param(i)` spelling parameter `i`
/// (`p.K_sh1`, `p["K_sh1"]`, …). Unit coefficients are left out, as in the generated Rust.
pub fn expression(terms: &[(usize, f64)], param: &dyn Fn(usize) -> String) -> String {
    let mut s = String::new();
    for (k, &(i, c)) in terms.iter().enumerate() {
        let neg = c < 0.0;
        let mag = c.abs();
        match (k, neg) {
            (0, true) => s.push('-'),
            (0, false) => {}
            (_, true) => s.push_str(" - "),
            (_, false) => s.push_str(" + "),
        }
        if mag != 1.0 {
            s.push_str(&num(mag));
            s.push_str(" * ");
        }
        s.push_str(&param(i));
    }
    if s.is_empty() {
        s.push_str("0.0");
    }
    s
}

/// Text on one line for a comment or a string literal: newlines become spaces.
pub fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_round_trip_exactly() {
        for x in [0.1 + 0.2, 1e-5, 35776.0, -0.8715724127386971, 6.02e23, -0.0] {
            let s = num(x);
            assert_eq!(s.parse::<f64>().unwrap(), if x == 0.0 { 0.0 } else { x });
        }
        assert_eq!(num(-0.0), "0.0");
        assert_eq!(num(0.1 + 0.2), "0.30000000000000004");
    }

    #[test]
    fn expressions_leave_out_unit_coefficients() {
        let p = |i: usize| format!("p{i}");
        assert_eq!(expression(&[(0, 1.0), (2, -0.5)], &p), "p0 - 0.5 * p2");
        assert_eq!(expression(&[(1, -1.0)], &p), "-p1");
        assert_eq!(expression(&[], &p), "0.0");
    }

    #[test]
    fn identifiers() {
        assert_eq!(identifier("case3-21"), "case3_21");
        assert_eq!(identifier("3dof"), "m_3dof");
        assert_eq!(identifier("seat_pan.z"), "seat_pan_z");
    }
}
