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

/// Input PSDs (one-sided): independent sources, each driving one or several inputs
/// coherently — the floor axes x0 and z0 ([`Spectrum::displacement`]), one spectrum per
/// named input ([`Spectrum::per_input`]) or one road under every wheel with the wheelbase
/// delay ([`Spectrum::road`]).
pub struct Spectrum<'a> {
    sources: Vec<Source<'a>>,
    /// The sources drive the floor axes x0, z0 ([`ModelDescription::rigid_axes`]).
    rigid: bool,
    /// Frequencies (Hz) outside which every PSD is zero, if known (a road's band).
    support: Option<(f64, f64)>,
    /// What the spectrum is, for reports.
    pub label: String,
}

/// A one-sided PSD as a function of frequency (Hz).
pub type Psd<'a> = Box<dyn Fn(f64) -> f64 + 'a>;

/// One independent source: its PSD (input unit² / Hz) and the inputs it drives, input `j`
/// with amplitude `amp_j e^{−iω delay_j}`.
struct Source<'a> {
    name: String,
    psd: Psd<'a>,
    amp: Vec<f64>,
    delay: Vec<f64>,
    /// The world axis (0 = x, 1 = z) the source moves grounds along, when it is one: its
    /// power is booked there in [`SpectralPower::per_axis_w`]. `None` for a rotation, a
    /// force or an inclined displacement.
    axis: Option<usize>,
}

impl Source<'_> {
    fn input(&self, w: f64) -> Input {
        Input {
            u: self
                .amp
                .iter()
                .zip(&self.delay)
                .map(|(a, d)| {
                    if *d == 0.0 {
                        C64::new(*a, 0.0)
                    } else {
                        C64::from_polar(*a, -w * d)
                    }
                })
                .collect(),
        }
    }
}

impl<'a> Spectrum<'a> {
    /// From displacement PSD functions of x0 and z0 (the floor axes; a model with named
    /// inputs moves its grounds together).
    pub fn displacement(
        x0: impl Fn(f64) -> f64 + 'a,
        z0: impl Fn(f64) -> f64 + 'a,
        label: impl Into<String>,
    ) -> Self {
        let axis = |name: &str, psd: Psd<'a>, j: usize| Source {
            name: name.into(),
            psd,
            amp: if j == 0 {
                vec![1.0, 0.0]
            } else {
                vec![0.0, 1.0]
            },
            delay: vec![0.0, 0.0],
            axis: Some(j),
        };
        Spectrum {
            sources: vec![axis("x0", Box::new(x0), 0), axis("z0", Box::new(z0), 1)],
            rigid: true,
            support: None,
            label: label.into(),
        }
    }

    /// White floor acceleration of `s_a` ((m/s²)²/Hz) on each axis times `axes` (e.g.
    /// `[0, 1]` for vertical alone).
    pub fn white_acceleration(s_a: f64, axes: [f64; 2]) -> Self {
        let f = move |k: f64| move |f: f64| k * s_a / (2.0 * PI * f).powi(4);
        let mut s = Spectrum::displacement(f(axes[0]), f(axes[1]), "");
        s.label = format!("white floor acceleration {s_a} (m/s2)^2/Hz");
        s
    }

    /// Independent spectra of named inputs: `(input index, PSD in the input's unit²/Hz)`.
    pub fn per_input(
        desc: &ModelDescription,
        psds: Vec<(usize, Psd<'a>)>,
        label: impl Into<String>,
    ) -> Self {
        let m = desc.n_inputs();
        let sources = psds
            .into_iter()
            .map(|(j, psd)| {
                let mut amp = vec![0.0; m];
                amp[j] = 1.0;
                let u = &desc.inputs[j];
                let axis = match u.kind {
                    seatdyn_core::InputKind::Displacement => (0..2).find(|&a| u.axis[1 - a] == 0.0),
                    _ => None,
                };
                Source {
                    name: u.name.clone(),
                    psd,
                    amp,
                    delay: vec![0.0; m],
                    axis,
                }
            })
            .collect();
        Spectrum {
            sources,
            rigid: false,
            support: None,
            label: label.into(),
        }
    }

    /// One road (temporal displacement PSD at `speed_m_s`) under every vertical wheel input,
    /// each delayed by its distance behind the most forward one over the speed: coherent
    /// inputs, `S_ij = S_road e^{−iω(τ_i − τ_j)}` ([`wheel_delays`]).
    pub fn road(
        desc: &ModelDescription,
        road: impl Fn(f64) -> f64 + 'a,
        speed_m_s: f64,
        label: impl Into<String>,
    ) -> Result<Self, Error> {
        let d = wheel_delays(desc, speed_m_s)?;
        // The road height is world +z: a wheel input declared along −z moves by −1 per
        // unit of road, as in `ride` ([`ModelDescription::rigid_input`]).
        let sign = desc.rigid_input(1);
        Ok(Spectrum {
            sources: vec![Source {
                name: "road".into(),
                psd: Box::new(road),
                amp: d
                    .iter()
                    .zip(&sign)
                    .map(|(t, s)| if t.is_some() { *s } else { 0.0 })
                    .collect(),
                delay: d.iter().map(|t| t.unwrap_or(0.0)).collect(),
                axis: Some(1),
            }],
            rigid: false,
            support: None,
            label: label.into(),
        })
    }

    /// Declare that every PSD is zero outside `lo..=hi` Hz (a road's spatial band times the
    /// speed, [`seatdyn_signal::road::RoadPsd::temporal_support`]). The integral then runs over the
    /// overlap with its band: the ends of the support are jumps, which the trapezoid rule
    /// resolves only to first order, so a 1e-5 tolerance could otherwise not be reached.
    pub fn with_support(mut self, lo: f64, hi: f64) -> Self {
        self.support = Some((lo, hi));
        self
    }

    /// The part of `band` where the spectrum can be non-zero.
    pub fn clip(&self, band: Band) -> Result<Band, Error> {
        let Some((lo, hi)) = self.support else {
            return Ok(band);
        };
        Band::new(band.lo.max(lo), band.hi.min(hi)).map_err(|_| {
            Error::from(format!(
                "{}: no content in the band {} to {} Hz (it is zero outside {lo:.3} to {hi:.3} Hz)",
                self.label, band.lo, band.hi
            ))
        })
    }

    fn at(&self, k: usize, f: f64) -> f64 {
        (self.sources[k].psd)(f).max(0.0)
    }

    /// One-sided PSD of source `k` at `f_hz` (for [`Spectrum::displacement`], source 0 is
    /// x0 and 1 is z0, in m²/Hz); 0 for a source that does not exist.
    pub fn psd(&self, k: usize, f_hz: f64) -> f64 {
        if k < self.sources.len() {
            self.at(k, f_hz)
        } else {
            0.0
        }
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
    /// Contribution of the sources moving the grounds along world x and along world z
    /// (x0 and z0; a named displacement input along ±x or ±z; the road, vertical). A
    /// rotation, a force or an inclined input counts in neither.
    pub per_axis_w: [f64; 2],
    /// Contribution of each independent source, by name (`x0`, `z0`; an input's name; `road`).
    pub per_source_w: Vec<(String, f64)>,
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

/// The tones that stand for a displacement PSD `S` (m²/Hz, one-sided) on `band`: `n`
/// log-spaced frequencies `f_k` and amplitudes `A_k = √(2 S(f_k) w_k)`, `w_k` the weights
/// of the trapezoid rule in `ln f` that [`mean_absorbed_power`] uses (`w_k = h f_k`, half
/// at the ends). A tone absorbs `½ c ω² |Δ|² A²`, so the tone sum over them is that rule
/// applied to the mean-power integral: with `n = 100 · decades + 1` it is the integral's
/// first, unrefined level. The optimiser's road cases use them
/// ([`crate::power::PowerEvaluator::set_random_excitation`]).
pub fn equivalent_tones(psd: impl Fn(f64) -> f64, band: Band, n: usize) -> Vec<(f64, f64)> {
    let n = n.max(2);
    let (a, b) = (band.lo.ln(), band.hi.ln());
    let h = (b - a) / (n - 1) as f64;
    (0..n)
        .map(|i| {
            let f = (a + h * i as f64).exp();
            let end = if i == 0 || i == n - 1 { 0.5 } else { 1.0 };
            (f, (2.0 * psd(f) * end * h * f).max(0.0).sqrt())
        })
        .collect()
}

/// Points of the first level of [`mean_absorbed_power`]'s integral on `band`.
pub fn first_level_points(band: Band) -> usize {
    let decades = (band.hi / band.lo).log10().max(1.0);
    (100.0 * decades) as usize + 1
}

/// Per damper and source: `∫ c ω² |Δ|² S |W|² df` by the trapezoid rule in `ln f` on `n`
/// log-spaced points.
fn integrate(
    solver: &FrfSolver,
    n_dof: usize,
    chosen: &[(&Element, f64)],
    spectrum: &Spectrum,
    band: Band,
    opts: &PowerOptions,
    n: usize,
) -> Vec<Vec<f64>> {
    let (a, b) = (band.lo.ln(), band.hi.ln());
    let h = (b - a) / (n - 1) as f64;
    let ns = spectrum.sources.len();
    let mut acc = vec![vec![0.0; ns]; chosen.len()];
    let mut q = vec![C64::new(0.0, 0.0); ns * n_dof];
    let fixed = spectrum
        .sources
        .iter()
        .all(|s| s.delay.iter().all(|d| *d == 0.0));
    let mut inputs: Vec<Input> = spectrum.sources.iter().map(|s| s.input(0.0)).collect();
    for i in 0..n {
        let f = (a + h * i as f64).exp();
        let w = 2.0 * PI * f;
        let end = if i == 0 || i == n - 1 { 0.5 } else { 1.0 };
        let nq = n_dof;
        if !fixed {
            inputs = spectrum.sources.iter().map(|s| s.input(w)).collect();
        }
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
    let band = spectrum.clip(band)?;
    // The spectra drive the floor axes: named inputs move together.
    let rigid = desc.rigid_axes();
    let desc = if spectrum.rigid { &rigid } else { desc };
    let sys = LinearSystem::new(desc, p);
    let n_dof = sys.n;
    let solver = FrfSolver::new(&sys);
    let chosen: Vec<(&Element, f64)> = desc
        .elements
        .iter()
        .filter(|e| opts.dampers.selects(e))
        .map(|e| (e, p[e.damping().expect("selected dampers have damping")]))
        .collect();
    let sum = |v: &[Vec<f64>]| v.iter().map(|x| x.iter().sum::<f64>()).sum::<f64>();
    // Points per decade start at 100 and double until the total settles.
    let mut n = first_level_points(band);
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
    let per_source: Vec<f64> = (0..spectrum.sources.len())
        .map(|k| prev.iter().map(|x| x[k]).sum())
        .collect();
    // Each source under the world axis it moves the grounds along (none for a rotation,
    // a force or an inclined input: those are in `per_source_w` alone).
    let mut per_axis_w = [0.0; 2];
    for (src, w) in spectrum.sources.iter().zip(&per_source) {
        if let Some(a) = src.axis {
            per_axis_w[a] += w;
        }
    }
    Ok(SpectralPower {
        total_w: per_source.iter().sum(),
        per_axis_w,
        per_source_w: spectrum
            .sources
            .iter()
            .map(|s| s.name.clone())
            .zip(per_source)
            .collect(),
        per_damper: chosen
            .iter()
            .zip(&prev)
            .map(|((e, _), v)| (e.name.clone(), e.bodies[0].clone(), v.iter().sum()))
            .collect(),
        points: n,
        relative_change: change,
    })
}

/// Per input: the road delay (s) of a vertical displacement input (a wheel) behind the most
/// forward one, `None` for the others. A model that declares no inputs has one wheel, `z0`.
pub fn wheel_delays(desc: &ModelDescription, speed_m_s: f64) -> Result<Vec<Option<f64>>, Error> {
    if !(speed_m_s > 0.0 && speed_m_s.is_finite()) {
        return Err(Error::from(format!(
            "speed must be positive, got {speed_m_s}"
        )));
    }
    let z = desc.rigid_input(1);
    let lead = desc
        .inputs
        .iter()
        .zip(&z)
        .filter(|(_, k)| **k != 0.0)
        .map(|(u, _)| u.position[0])
        .fold(f64::NEG_INFINITY, f64::max);
    if lead == f64::NEG_INFINITY {
        return Err(Error::from(format!(
            "model `{}` has no vertical displacement input for the road",
            desc.name
        )));
    }
    Ok(desc
        .inputs
        .iter()
        .zip(&z)
        .map(|(u, k)| (*k != 0.0).then(|| (lead - u.position[0]) / speed_m_s))
        .collect())
}
