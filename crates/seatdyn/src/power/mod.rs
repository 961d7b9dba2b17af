//! Absorbed power (thesis chapter 4), exact for the linear model.
//!
//! For every damper the time-averaged dissipated power under harmonic motion is
//! `P = ½ c ω² |Δ|²`, with `Δ` the complex relative displacement along the damper's own
//! axis (or the relative rotation). This replaces the thesis's eq. 4.14–4.29, which use CG
//! transmissibilities instead of the attachment points and drop cross-axis terms
//! (docs/thesis-errata.md). Weighted power multiplies each damper's power by |W(f)|² of its
//! ISO 2631-1 weighting class (from the spec; eq. 4.31–4.46 by default).
//!
//! [`PowerEvaluator`] is the optimiser's inner loop: it condenses the parameters that do not
//! change onto the DOFs that the changing ones touch, once, so an evaluation solves only a
//! small system per frequency.
//!
//! # Example
//!
//! The thesis's weighted absorbed power of Case 3 under 1 m/s² tones at 1..20 Hz, and the
//! same by floor axis:
//!
//! ```
//! use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, PowerOptions};
//!
//! let d = seatdyn_models::case3_21::description();
//! let both = PowerOptions { amplitude: Amplitude::Acceleration(1.0), weighted: true,
//!                           ..Default::default() };
//! let z_only = PowerOptions { axis_scale: [0.0, 1.0], ..both.clone() };
//! let x_only = PowerOptions { axis_scale: [1.0, 0.0], ..both.clone() };
//! let p = |o: &PowerOptions| absorbed_power(&d, &d.defaults(), &thesis_grid(), o).total();
//! // Independent axes: their powers add.
//! assert!((p(&both) - p(&z_only) - p(&x_only)).abs() < 1e-9 * p(&both));
//! ```

pub mod biodynamic;
pub mod spectral_power;

use crate::error::Error;
mod evaluator;
pub(crate) mod small_lu;

pub use evaluator::{Evaluation, PowerEvaluator, TravelStatistic, G};

use crate::frf::{FrfSolver, Input};
use crate::system::{LinearSystem, C64};
use nalgebra::DMatrix;
use seatdyn_core::{Element, ElementKind, ModelDescription, PartRole, WeightingClass};
use seatdyn_signal::weighting::Weighting;
use std::f64::consts::PI;

/// Amplitude of the floor excitation, the same in x and z (thesis §4.6, §4.7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Amplitude {
    /// Constant displacement amplitude (m); thesis: 0.005.
    Displacement(f64),
    /// Constant acceleration amplitude (m/s²); thesis: 1. Displacement = A/ω².
    Acceleration(f64),
}

impl Amplitude {
    /// Displacement amplitude (m) at angular frequency `w`.
    pub fn displacement(&self, w: f64) -> f64 {
        match *self {
            Amplitude::Displacement(x) => x,
            Amplitude::Acceleration(a) => a / (w * w),
        }
    }

    /// Parse `kind:V` (the same amplitude on x0 and z0) or `kind:AX,AZ` (per axis, e.g.
    /// `acceleration:0,1` for vertical alone): the amplitude and the axis factors.
    pub fn parse_axes(s: &str) -> Result<(Self, [f64; 2]), Error> {
        let Some((kind, v)) = s.split_once(':') else {
            return Self::parse(s).map(|a| (a, [1.0, 1.0]));
        };
        let Some((ax, az)) = v.split_once(',') else {
            return Self::parse(s).map(|a| (a, [1.0, 1.0]));
        };
        let num = |t: &str| -> Result<f64, Error> {
            let x: f64 = t
                .trim()
                .parse()
                .map_err(|_| format!("`{t}` is not a number"))?;
            if !(x.is_finite() && x >= 0.0) {
                return Err(Error::from(format!(
                    "per-axis amplitude must be finite and ≥ 0, got {t}"
                )));
            }
            Ok(x)
        };
        let scale = [num(ax)?, num(az)?];
        if scale == [0.0, 0.0] {
            return Err(Error::from(format!(
                "`{s}`: at least one axis needs a positive amplitude"
            )));
        }
        Self::parse(&format!("{kind}:1")).map(|a| (a, scale))
    }

    /// Parse `displacement:0.005` or `acceleration:1`.
    pub fn parse(s: &str) -> Result<Self, Error> {
        let (kind, v) = s.split_once(':').ok_or_else(|| {
            format!("`{s}`: expected displacement:METRES or acceleration:M_PER_S2")
        })?;
        let v: f64 = v.parse().map_err(|_| format!("`{v}` is not a number"))?;
        if !(v.is_finite() && v > 0.0) {
            return Err(Error::from(format!("amplitude must be positive, got {v}")));
        }
        match kind {
            "displacement" | "d" => Ok(Amplitude::Displacement(v)),
            "acceleration" | "a" => Ok(Amplitude::Acceleration(v)),
            _ => Err(Error::from(format!(
                "`{kind}`: use displacement or acceleration"
            ))),
        }
    }
}

/// How the x0 and z0 excitations combine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Combination {
    /// Applied one at a time; the powers add (the thesis's choice).
    Independent,
    /// Applied together with equal amplitude, z0 leading x0 by this phase (rad).
    Coherent { phase_rad: f64 },
}

/// Which dampers' power counts. Sets are chosen by the role the spec gives each part,
/// never by part names.
#[derive(Clone, Debug, PartialEq)]
pub enum DamperSet {
    /// The thesis's: translational dampers of the occupant.
    Thesis,
    /// Every damper of the occupant, rotational ones included.
    Occupant,
    /// Every damper of the model (seat too): equals the power delivered by the floor.
    All,
    /// Elements by name.
    Named(Vec<String>),
}

impl DamperSet {
    pub fn selects(&self, e: &Element) -> bool {
        if e.damping().is_none() {
            return false;
        }
        match self {
            DamperSet::Thesis => {
                e.part_role == PartRole::Occupant && e.kind == ElementKind::Translational
            }
            DamperSet::Occupant => e.part_role == PartRole::Occupant,
            DamperSet::All => true,
            DamperSet::Named(v) => v.contains(&e.name),
        }
    }
}

/// Options of an absorbed-power computation; `Default` is the thesis's unweighted setup.
#[derive(Clone, Debug, PartialEq)]
pub struct PowerOptions {
    pub amplitude: Amplitude,
    pub combination: Combination,
    pub weighted: bool,
    pub dampers: DamperSet,
    /// Per-element weighting class overrides (element name, class).
    pub weighting: Vec<(String, WeightingClass)>,
    /// Amplitude factor of the x0 and z0 excitations (`[1, 1]`: the thesis's equal
    /// amplitudes; `[0, 1]`: vertical only).
    pub axis_scale: [f64; 2],
}

impl Default for PowerOptions {
    fn default() -> Self {
        PowerOptions {
            amplitude: Amplitude::Displacement(0.005),
            combination: Combination::Independent,
            weighted: false,
            dampers: DamperSet::Thesis,
            weighting: Vec::new(),
            axis_scale: [1.0, 1.0],
        }
    }
}

/// The thesis's grid of eq. 4.60: f = 1, 2, …, 20 Hz.
pub fn thesis_grid() -> Vec<f64> {
    (1..=20).map(f64::from).collect()
}

/// |W(f)|² of a weighting class (1 for unweighted).
pub fn weight_squared(class: WeightingClass, f_hz: f64) -> f64 {
    let w = match class {
        WeightingClass::Wk => Weighting::Wk,
        WeightingClass::Wd => Weighting::Wd,
        WeightingClass::Wc => Weighting::Wc,
        WeightingClass::We => Weighting::We,
        WeightingClass::Wj => Weighting::Wj,
        WeightingClass::Wf => Weighting::Wf,
        WeightingClass::None => return 1.0,
    };
    w.magnitude_squared(f_hz)
}

pub(crate) fn class_of(opts: &PowerOptions, e: &Element) -> WeightingClass {
    if !opts.weighted {
        return WeightingClass::None;
    }
    opts.weighting
        .iter()
        .find(|(n, _)| *n == e.name)
        .map(|(_, c)| *c)
        .unwrap_or(e.weighting)
}

/// Unit input vectors whose responses are combined (powers add across them), over the
/// default inputs `x0, z0` (of [`ModelDescription::rigid_axes`]).
pub(crate) fn unit_inputs(opts: &PowerOptions) -> Vec<[C64; 2]> {
    let [sx, sz] = opts.axis_scale;
    let zero = C64::new(0.0, 0.0);
    match opts.combination {
        Combination::Independent => [[C64::new(sx, 0.0), zero], [zero, C64::new(sz, 0.0)]]
            .into_iter()
            .enumerate()
            .filter(|(i, _)| opts.axis_scale[*i] != 0.0)
            .map(|(_, u)| u)
            .collect(),
        Combination::Coherent { phase_rad } => {
            vec![[C64::new(sx, 0.0), C64::from_polar(sz, phase_rad)]]
        }
    }
}

/// Relative displacement `Δ = r·q + s·u` of an element (inputs beyond `u` are zero).
pub fn element_delta(e: &Element, q: &[C64], u: &[C64]) -> C64 {
    let mut d: C64 = e.dof_row.iter().map(|(i, c)| q[*i] * *c).sum();
    d += u.iter().zip(&e.input_row).map(|(u, s)| u * *s).sum::<C64>();
    d
}

/// Absorbed power per damper and frequency.
#[derive(Clone, Debug)]
pub struct AbsorbedPower {
    pub freq_hz: Vec<f64>,
    /// Names of the counted dampers (rows of `per_damper`).
    pub dampers: Vec<String>,
    /// Body each damper's power is attributed to (the body it is declared on).
    pub bodies: Vec<String>,
    /// `dampers × freqs`, W.
    pub per_damper: DMatrix<f64>,
}

impl AbsorbedPower {
    /// Sum over dampers at each frequency (the curves of Fig. 4.2–4.7).
    pub fn per_freq(&self) -> Vec<f64> {
        self.per_damper.row_sum().iter().copied().collect()
    }
    /// Sum over dampers and frequencies (eq. 4.60–4.61, Tables 4.1–4.2).
    pub fn total(&self) -> f64 {
        self.per_damper.sum()
    }
    /// Sum over frequencies for each damper.
    pub fn per_damper_total(&self) -> Vec<(String, f64)> {
        self.dampers
            .iter()
            .enumerate()
            .map(|(i, n)| (n.clone(), self.per_damper.row(i).sum()))
            .collect()
    }
    /// Totals by body part, in first-appearance order.
    pub fn by_body(&self) -> Vec<(String, f64)> {
        sum_by_body(
            self.bodies
                .iter()
                .enumerate()
                .map(|(i, b)| (b.as_str(), self.per_damper.row(i).sum())),
        )
    }
}

/// Sums `(body, watts)` pairs per body, in first-appearance order (the "by body" tables).
pub fn sum_by_body<'a>(items: impl Iterator<Item = (&'a str, f64)>) -> Vec<(String, f64)> {
    let mut out: Vec<(String, f64)> = Vec::new();
    for (b, v) in items {
        match out.iter_mut().find(|(n, _)| n == b) {
            Some(slot) => slot.1 += v,
            None => out.push((b.to_string(), v)),
        }
    }
    out
}

/// Absorbed power of the selected dampers on a frequency grid (exact, any topology).
pub fn absorbed_power(
    desc: &ModelDescription,
    p: &[f64],
    freq_hz: &[f64],
    opts: &PowerOptions,
) -> AbsorbedPower {
    // The excitations are the floor axes: named inputs move together.
    let rigid = desc.rigid_axes();
    let desc = &rigid;
    let sys = LinearSystem::new(desc, p);
    let solver = FrfSolver::for_grid(&sys, freq_hz.len());
    let chosen: Vec<&Element> = desc
        .elements
        .iter()
        .filter(|e| opts.dampers.selects(e))
        .collect();
    let mut per = DMatrix::zeros(chosen.len(), freq_hz.len());
    let inputs = unit_inputs(opts);
    let mut q = vec![C64::new(0.0, 0.0); sys.n];
    for (j, &f) in freq_hz.iter().enumerate() {
        let w = 2.0 * PI * f;
        let a = opts.amplitude.displacement(w);
        for u in &inputs {
            let inp = Input {
                u: vec![u[0] * a, u[1] * a],
            };
            solver.response_into(w, &inp, &mut q);
            for (i, e) in chosen.iter().enumerate() {
                let c = p[e.damping().expect("selected dampers have damping")];
                let d = element_delta(e, &q, inp.as_array());
                per[(i, j)] +=
                    0.5 * c * w * w * d.norm_sqr() * weight_squared(class_of(opts, e), f);
            }
        }
    }
    AbsorbedPower {
        freq_hz: freq_hz.to_vec(),
        dampers: chosen.iter().map(|e| e.name.clone()).collect(),
        bodies: chosen.iter().map(|e| e.bodies[0].clone()).collect(),
        per_damper: per,
    }
}

/// Time-averaged power the floor delivers to the model under floor motion `u` at `f_hz`:
/// `½ Re Σ_j F_j conj(iω u_j)`, `F_j = Σ_e s_ej (k_e + iω c_e) Δ_e` (every element).
pub fn floor_power(desc: &ModelDescription, p: &[f64], f_hz: f64, u: Input) -> f64 {
    let sys = LinearSystem::new(desc, p);
    let w = 2.0 * PI * f_hz;
    let q = FrfSolver::direct(&sys).response(f_hz, &u);
    let ua = u.as_array();
    let m = ua.len().min(desc.n_inputs());
    let mut force = vec![C64::new(0.0, 0.0); m];
    for e in &desc.elements {
        let z = C64::new(
            e.stiffness().map_or(0.0, |i| p[i]),
            w * e.damping().map_or(0.0, |i| p[i]),
        );
        let t = z * element_delta(e, q.as_slice(), ua);
        for (f, s) in force.iter_mut().zip(&e.input_row) {
            *f += t * *s;
        }
    }
    let iw = C64::new(0.0, w);
    0.5 * (0..m)
        .map(|j| (force[j] * (iw * ua[j]).conj()).re)
        .sum::<f64>()
}
