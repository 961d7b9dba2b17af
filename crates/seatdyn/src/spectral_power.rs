//! Mean absorbed power for a floor excitation spectrum: the physical quantity behind the
//! thesis's tone sum.
//!
//! The thesis (eq. 4.60) adds the power of one tone per grid frequency, so its total grows
//! with the number of tones (6.09 W at 1 Hz steps, 24.27 W at 0.25 Hz for the same seat).
//! For a random floor motion with one-sided displacement PSDs `S_x0(f)`, `S_z0(f)` (m²/Hz,
//! uncorrelated axes) the mean power a damper absorbs is
//!
//! ```text
//! P = Σ_e c_e ∫ ω² (|Δ_e,x(f)|² S_x0(f) + |Δ_e,z(f)|² S_z0(f)) |W_e(f)|² df
//! ```
//!
//! with `Δ_e,·` the element's relative displacement per unit floor displacement. It is
//! integrated on a logarithmic grid refined until the total changes by less than the
//! requested tolerance, so it does not depend on a grid the user chose.
//!
//! # Example
//!
//! ```
//! use seatdyn::power::PowerOptions;
//! use seatdyn::spectral_power::{mean_absorbed_power, Band, Spectrum};
//!
//! let d = seatdyn_models::coermann1_hard::description();
//! // White floor acceleration, 0.1 (m/s²)²/Hz, vertical only, over a wide band.
//! let s = Spectrum::white_acceleration(0.1, [0.0, 1.0]);
//! let p = mean_absorbed_power(&d, &d.defaults(), &s, Band::new(1e-3, 1e6).unwrap(),
//!                             &PowerOptions::default(), 1e-6).unwrap();
//! // A base-excited single mass absorbs m S_a / 4 of a white acceleration spectrum.
//! assert!((p.total_w / (56.8 * 0.1 / 4.0) - 1.0).abs() < 1e-3);
//! ```

use crate::error::Error;
use crate::frf::{FrfSolver, Input};
use crate::power::{class_of, element_delta, weight_squared, PowerOptions};
use crate::system::{LinearSystem, C64};
use seatdyn_core::{Element, ModelDescription};
use std::f64::consts::PI;

/// Floor displacement PSDs (m²/Hz, one-sided) of x0 and z0.
pub struct Spectrum<'a> {
    psd: [Box<dyn Fn(f64) -> f64 + 'a>; 2],
    /// What the spectrum is, for reports.
    pub label: String,
}

impl<'a> Spectrum<'a> {
    /// From displacement PSD functions of x0 and z0.
    pub fn displacement(
        x0: impl Fn(f64) -> f64 + 'a,
        z0: impl Fn(f64) -> f64 + 'a,
        label: impl Into<String>,
    ) -> Self {
        Spectrum {
            psd: [Box::new(x0), Box::new(z0)],
            label: label.into(),
        }
    }

    /// White floor acceleration of `s_a` ((m/s²)²/Hz) on each axis times `axes` (e.g.
    /// `[0, 1]` for vertical alone).
    pub fn white_acceleration(s_a: f64, axes: [f64; 2]) -> Self {
        let f = move |k: f64| move |f: f64| k * s_a / (2.0 * PI * f).powi(4);
        Spectrum {
            psd: [Box::new(f(axes[0])), Box::new(f(axes[1]))],
            label: format!("white floor acceleration {s_a} (m/s2)^2/Hz"),
        }
    }

    fn at(&self, axis: usize, f: f64) -> f64 {
        (self.psd[axis])(f).max(0.0)
    }
}

/// The frequency band of the integral (Hz).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band {
    pub lo: f64,
    pub hi: f64,
}

impl Band {
    /// `1e-6 Hz ≤ lo < hi ≤ 1e7 Hz`: beyond those, ω⁴ and the responses leave the range
    /// where the integral means anything (and a grid over hundreds of decades would not end).
    pub fn new(lo: f64, hi: f64) -> Result<Self, Error> {
        if !(lo >= 1e-6 && hi > lo && hi <= 1e7) {
            return Err(Error::from(format!(
                "band must satisfy 1e-6 <= low < high <= 1e7 (Hz), got {lo:e} to {hi:e}"
            )));
        }
        Ok(Band { lo, hi })
    }
}

/// The converged mean absorbed power and its breakdown.
#[derive(Clone, Debug)]
pub struct SpectralPower {
    pub total_w: f64,
    /// Contribution of the x0 and z0 spectra.
    pub per_axis_w: [f64; 2],
    /// Per counted damper: name, body it is declared on, W.
    pub per_damper: Vec<(String, String, f64)>,
    /// Grid points of the last refinement and the relative change from the one before.
    pub points: usize,
    pub relative_change: f64,
}

impl SpectralPower {
    /// Totals by body, in first-appearance order.
    pub fn by_body(&self) -> Vec<(String, f64)> {
        crate::power::sum_by_body(self.per_damper.iter().map(|(_, b, v)| (b.as_str(), *v)))
    }
}

/// Per damper and axis: `∫ c ω² |Δ|² S |W|² df` by the trapezoid rule in `ln f` on `n`
/// log-spaced points.
fn integrate(
    solver: &FrfSolver,
    n_dof: usize,
    chosen: &[(&Element, f64)],
    spectrum: &Spectrum,
    band: Band,
    opts: &PowerOptions,
    n: usize,
) -> Vec<[f64; 2]> {
    let (a, b) = (band.lo.ln(), band.hi.ln());
    let h = (b - a) / (n - 1) as f64;
    let mut acc = vec![[0.0; 2]; chosen.len()];
    let mut q = vec![C64::new(0.0, 0.0); 2 * n_dof];
    let inputs = [Input::x0(), Input::z0()];
    for i in 0..n {
        let f = (a + h * i as f64).exp();
        let w = 2.0 * PI * f;
        let end = if i == 0 || i == n - 1 { 0.5 } else { 1.0 };
        let nq = n_dof;
        solver.responses_into(w, &inputs, &mut q);
        for (k, (e, c)) in chosen.iter().enumerate() {
            let wt = weight_squared(class_of(opts, e), f);
            for (ax, u) in inputs.iter().enumerate() {
                let s = spectrum.at(ax, f);
                if s == 0.0 {
                    continue;
                }
                let d = element_delta(e, &q[ax * nq..(ax + 1) * nq], u.as_array());
                // d f = f d(ln f).
                acc[k][ax] += end * h * f * c * w * w * d.norm_sqr() * s * wt;
            }
        }
    }
    acc
}

/// Mean absorbed power of the dampers `opts` selects (weighted if `opts.weighted`) under
/// `spectrum` over `band`, refined until the relative change is below `tol`.
pub fn mean_absorbed_power(
    desc: &ModelDescription,
    p: &[f64],
    spectrum: &Spectrum,
    band: Band,
    opts: &PowerOptions,
    tol: f64,
) -> Result<SpectralPower, Error> {
    // The spectra drive the floor axes: named inputs move together.
    let rigid = desc.rigid_axes();
    let desc = &rigid;
    let sys = LinearSystem::new(desc, p);
    let n_dof = sys.n;
    let solver = FrfSolver::new(&sys);
    let chosen: Vec<(&Element, f64)> = desc
        .elements
        .iter()
        .filter(|e| opts.dampers.selects(e))
        .map(|e| (e, p[e.damping.expect("selected dampers have damping")]))
        .collect();
    let sum = |v: &[[f64; 2]]| v.iter().map(|x| x[0] + x[1]).sum::<f64>();
    // Points per decade start at 100 and double until the total settles.
    let decades = (band.hi / band.lo).log10().max(1.0);
    let mut n = (100.0 * decades) as usize + 1;
    let mut prev = integrate(&solver, n_dof, &chosen, spectrum, band, opts, n);
    let mut change = f64::INFINITY;
    while n < 200_000 {
        let m = 2 * n - 1;
        let next = integrate(&solver, n_dof, &chosen, spectrum, band, opts, m);
        let (a, b) = (sum(&prev), sum(&next));
        change = if b == 0.0 { 0.0 } else { ((b - a) / b).abs() };
        prev = next;
        n = m;
        if change < tol {
            break;
        }
    }
    if !(change < tol) {
        return Err(Error::Numerical(format!(
            "the absorbed-power integral did not settle to {tol} within {n} points \
             (last change {change:e}); narrow the band"
        )));
    }
    let per_axis_w = [
        prev.iter().map(|x| x[0]).sum(),
        prev.iter().map(|x| x[1]).sum(),
    ];
    Ok(SpectralPower {
        total_w: per_axis_w[0] + per_axis_w[1],
        per_axis_w,
        per_damper: chosen
            .iter()
            .zip(&prev)
            .map(|((e, _), v)| (e.name.clone(), e.bodies[0].clone(), v[0] + v[1]))
            .collect(),
        points: n,
        relative_change: change,
    })
}
