//! Frequency response and transmissibility (thesis eq. 3.11–3.15).
//!
//! The response to the prescribed inputs `u` (floor motion `[x0, z0]` for a model that
//! declares no inputs) at `ω` solves `Z(ω) q = (f_k + iω f_c) u`.
//! [`FrfSolver`] computes the 2n complex modes once so that each frequency costs one modal
//! sum, `q(ω) = Σ_k φ_k (g_k + iω h_k) / (iω − λ_k)`, with `g, h` the modal images of the
//! two input matrices (see [`crate::eig::QuadraticModes`]). If the modes are not
//! trustworthy it falls back to a direct complex solve per frequency; both paths agree to
//! 1e-9 (tests).
//!
//! # Example
//!
//! The response of the suspended seat with the thesis human at 2 Hz:
//!
//! ```
//! use seatdyn::frf::{FrfSolver, Input};
//! use seatdyn::system::LinearSystem;
//!
//! let d = seatdyn_models::case3_21::description();
//! let solver = FrfSolver::new(&LinearSystem::new(&d, &d.defaults()));
//! let q = solver.response(2.0, &Input::z0());
//! // Near the seat's and the body's resonances some DOF moves more than the floor.
//! assert!(q.iter().any(|x| x.norm() > 1.0));
//! ```

pub(crate) mod banded;
// Vector kernels behind run-time CPU feature detection (the crate denies `unsafe`).
#[allow(unsafe_code)]
mod sweep;

use crate::eig::quadratic_modes;
use crate::system::{LinearSystem, C64};
use nalgebra::{DMatrix, DVector};
use seatdyn_core::ModelDescription;
use std::f64::consts::PI;

/// Prescribed motion: the complex amplitude of each of the model's inputs, in
/// [`ModelDescription::inputs`] order (x0 and z0, m, for a model that declares none).
/// Inputs beyond the given amplitudes are zero.
#[derive(Clone, Debug, PartialEq)]
pub struct Input {
    pub u: Vec<C64>,
}

impl Input {
    /// Unit fore-aft floor displacement of a model with the default inputs: the thesis's
    /// H(f) = x/x0.
    pub fn x0() -> Self {
        Input::unit(0)
    }
    /// Unit vertical floor displacement of a model with the default inputs: the thesis's
    /// V(f) = z/z0.
    pub fn z0() -> Self {
        Input::unit(1)
    }
    /// Both default inputs at once: amplitudes (m) and the phase of z0 relative to x0 (rad).
    pub fn both(ax: f64, az: f64, phase_rad: f64) -> Self {
        Input {
            u: vec![C64::new(ax, 0.0), C64::from_polar(az, phase_rad)],
        }
    }
    /// A unit amplitude of input `j` alone.
    pub fn unit(j: usize) -> Self {
        let mut u = vec![C64::new(0.0, 0.0); j + 1];
        u[j] = C64::new(1.0, 0.0);
        Input { u }
    }
    /// Real amplitudes of the inputs, e.g. [`ModelDescription::rigid_input`].
    pub fn real(v: &[f64]) -> Self {
        Input {
            u: v.iter().map(|x| C64::new(*x, 0.0)).collect(),
        }
    }
    /// Every ground moving rigidly by a unit along world x (`axis = 0`) or z (`axis = 1`):
    /// [`Input::x0`] or [`Input::z0`] for a model that declares no inputs.
    pub fn rigid(desc: &ModelDescription, axis: usize) -> Self {
        Input::real(&desc.rigid_input(axis))
    }
    /// The unit input called `name`: one of the model's inputs, or `x0` / `z0`, every
    /// ground moving rigidly fore-aft / vertically (the default inputs themselves on a
    /// model that declares none).
    pub fn named(desc: &ModelDescription, name: &str) -> crate::error::Result<Self> {
        match (desc.input_index(name), name) {
            (Some(j), _) => Ok(Input::unit(j)),
            (None, "x0") => Ok(Input::rigid(desc, 0)),
            (None, "z0") => Ok(Input::rigid(desc, 1)),
            (None, _) => Err(unknown_input(desc, name)),
        }
    }
    pub fn as_array(&self) -> &[C64] {
        &self.u
    }
}

/// The refusal of an input name the model does not have, listing the ones it has.
pub(crate) fn unknown_input(desc: &ModelDescription, name: &str) -> crate::Error {
    let names: Vec<&str> = desc.inputs.iter().map(|u| u.name.as_str()).collect();
    let hint = seatdyn_core::suggest::did_you_mean(name, names.iter().copied().chain(["x0", "z0"]));
    if desc.inputs == seatdyn_core::ModelInput::defaults() {
        return crate::Error::Invalid(format!("`{name}`: use x0 or z0{hint}"));
    }
    crate::Error::Invalid(format!(
        "`{name}`: use one of the model's inputs ({}), or x0 / z0 for the floor moving rigidly{hint}",
        names.join(", ")
    ))
}

/// `Σ_j a_j u_j` over the inputs both have.
#[inline]
pub(crate) fn dot(a: &[C64], u: &[C64]) -> C64 {
    a.iter().zip(u).map(|(a, u)| a * u).sum()
}

/// `Σ_j conj(a_j) u_j`.
#[inline]
pub(crate) fn dot_conj(a: &[C64], u: &[C64]) -> C64 {
    a.iter().zip(u).map(|(a, u)| a.conj() * u).sum()
}

/// Precomputed solver for many frequencies and inputs of one system.
pub struct FrfSolver {
    n: usize,
    modal: Option<Modal>,
    /// Without modes: half-bandwidths `(kl, ku)` when a banded factorisation is cheaper
    /// than a dense one.
    band: Option<(usize, usize)>,
    sys: LinearSystem,
}

/// From this many DOFs on, [`FrfSolver::for_grid`] chooses its path by predicted cost;
/// below, the modal path always (its set-up is well under a millisecond there).
pub const COST_AWARE_DOF: usize = 100;

/// Which path a solver takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Path {
    Modal,
    Dense,
    Banded { kl: usize, ku: usize },
}

/// One conjugate pair (λ, λ̄) or one real pole of the modal expansion.
struct Term {
    lam: C64,
    real: bool,
    /// Re and Im of φ (Im is zero for real poles).
    vr: Vec<f64>,
    vi: Vec<f64>,
    /// φᵀ f_k[:, j] / a and φᵀ f_c[:, j] / a for each input column `j`.
    g: Vec<C64>,
    h: Vec<C64>,
}

struct Modal {
    terms: Vec<Term>,
}

impl FrfSolver {
    pub fn new(sys: &LinearSystem) -> Self {
        let n = sys.n;
        let a = sys.state_matrix();
        let modal = quadratic_modes(&sys.m, &sys.c, &sys.k, &a).ok().map(|qm| {
            let mut terms = Vec::new();
            let mut k = 0;
            while k < 2 * n {
                let lam = qm.values[k];
                let v = &qm.vectors.as_slice()[k * n..(k + 1) * n];
                // φᵀ f[:, j] / a, summed from zero in order (as `Sum` does), over the
                // column-major slices.
                let proj = |f: &DMatrix<f64>, j: usize| -> C64 {
                    let col = &f.as_slice()[j * n..(j + 1) * n];
                    let s = (v.iter().zip(col)).fold(C64::new(0.0, 0.0), |s, (x, y)| s + x * y);
                    s * qm.inv_a[k]
                };
                terms.push(Term {
                    lam,
                    real: lam.im == 0.0,
                    vr: v.iter().map(|z| z.re).collect(),
                    vi: v.iter().map(|z| z.im).collect(),
                    g: (0..sys.fk.ncols()).map(|j| proj(&sys.fk, j)).collect(),
                    h: (0..sys.fc.ncols()).map(|j| proj(&sys.fc, j)).collect(),
                });
                k += if lam.im == 0.0 { 1 } else { 2 };
            }
            Modal { terms }
        });
        let mut solver = FrfSolver {
            n,
            modal,
            band: None,
            sys: sys.clone(),
        };
        if !solver.modal_agrees_with_direct() {
            solver.modal = None;
        }
        solver
    }

    /// The modal expansion assumes modes that are orthogonal in the symmetric sense; with
    /// repeated or nearly repeated poles the computed eigenvectors need not be, and the
    /// expansion is then wrong although every eigenpair passes its own residual check.
    /// Compare with direct solves at three frequencies spread over the poles, for both
    /// inputs, and keep the modal path only if it agrees to 1e-6. A broken expansion is off
    /// by order one (two identical masses: 200 %); rounding in the modal sum far above the
    /// last pole, where the response is tiny, stays near 1e-9.
    fn modal_agrees_with_direct(&self) -> bool {
        let Some(m) = &self.modal else { return false };
        let mut w: Vec<f64> = m
            .terms
            .iter()
            .map(|t| t.lam.norm())
            .filter(|x| *x > 0.0)
            .collect();
        w.sort_by(f64::total_cmp);
        if w.is_empty() {
            return false;
        }
        let picks = [w[0] * 0.9, w[w.len() / 2] * 1.07, w[w.len() - 1] * 1.3];
        // The modal responses at the three frequencies through the sweep kernel (one
        // block for every input), the direct ones by one factorisation per frequency.
        let inputs: Vec<Input> = (0..self.sys.fk.ncols()).map(Input::unit).collect();
        let hz = picks.map(|wk| wk / (2.0 * PI));
        let mut modal: Vec<Vec<C64>> =
            vec![vec![C64::new(0.0, 0.0); self.n * hz.len()]; inputs.len()];
        let mut slices: Vec<&mut [C64]> = modal.iter_mut().map(|o| o.as_mut_slice()).collect();
        sweep::ModalSweep::new(m, self.n, &inputs).run_into(&hz, &mut slices);
        for (j, wk) in picks.into_iter().enumerate() {
            let lu = self.sys.dynamic_stiffness(wk).lu();
            for (u, got) in inputs.iter().zip(&modal) {
                let Some(d) = lu.solve(&self.sys.load(wk, u.as_array())) else {
                    return false;
                };
                let q = &got[j * self.n..(j + 1) * self.n];
                let err: f64 = q
                    .iter()
                    .zip(d.iter())
                    .map(|(a, b)| (a - b).norm_sqr())
                    .sum::<f64>()
                    .sqrt();
                if !(err <= 1e-6 * d.norm().max(f64::MIN_POSITIVE)) {
                    return false;
                }
            }
        }
        true
    }

    /// Whether the fast modal path is in use (else direct solves).
    pub fn is_modal(&self) -> bool {
        self.modal.is_some()
    }

    /// The path in use.
    pub fn path(&self) -> Path {
        match (&self.modal, self.band) {
            (Some(_), _) => Path::Modal,
            (None, Some((kl, ku))) => Path::Banded { kl, ku },
            (None, None) => Path::Dense,
        }
    }

    /// A solver for `n_freqs` frequencies, taking the path of least predicted cost (real
    /// flops): modal, `≈ 200 n³` once (Schur form and eigenvectors of the 2n state matrix)
    /// plus `8 n²` per frequency; dense, `≈ 8/3 n³` per frequency (complex LU); banded,
    /// `≈ 8 n·kl·(kl + ku + 1)` per frequency. Below [`COST_AWARE_DOF`] DOFs: [`Self::new`].
    pub fn for_grid(sys: &LinearSystem, n_freqs: usize) -> Self {
        let n = sys.n;
        if n < COST_AWARE_DOF {
            return Self::new(sys);
        }
        let (nf, nn) = (n_freqs.max(1) as f64, n as f64);
        let (kl, ku) = banded::bandwidth(sys);
        let modal = 200.0 * nn.powi(3) + nf * 8.0 * nn * nn;
        let dense = nf * (8.0 / 3.0) * nn.powi(3);
        let band =
            nf * 8.0 * nn * kl as f64 * (kl + ku + 1) as f64 + nf * 8.0 * nn * (kl + ku) as f64;
        if modal < dense.min(band) {
            return Self::new(sys);
        }
        FrfSolver {
            n,
            modal: None,
            band: (band < dense).then_some((kl, ku)),
            sys: sys.clone(),
        }
    }

    /// Complex DOF amplitudes for input `u` at `f_hz`.
    pub fn response(&self, f_hz: f64, u: &Input) -> DVector<C64> {
        let mut out = DVector::zeros(self.n);
        self.response_into(2.0 * PI * f_hz, u, out.as_mut_slice());
        out
    }

    /// Writes `q(ω)` for input `u` into `out` (length n).
    pub fn response_into(&self, w: f64, u: &Input, out: &mut [C64]) {
        self.responses_into(w, std::slice::from_ref(u), out);
    }

    /// Writes `q(ω)` for each of `inputs` into consecutive length-n blocks of `out`.
    ///
    /// Modal kernel: a conjugate pair contributes `φ c1 + φ̄ c2 = Re φ (c1 + c2) +
    /// Im φ · i(c1 − c2)`, real vectors times complex scalars, half the work of two
    /// complex terms; all inputs share one pass over the mode shapes.
    pub fn responses_into(&self, w: f64, inputs: &[Input], out: &mut [C64]) {
        let n = self.n;
        let Some(m) = &self.modal else {
            self.direct_into(w, inputs, out);
            return;
        };
        let iw = C64::new(0.0, w);
        let ni = inputs.len();
        // Accumulators on the stack for the usual sizes (no allocation per frequency).
        let mut re_buf = [0.0f64; 256];
        let mut im_buf = [0.0f64; 256];
        let mut re_heap = Vec::new();
        let mut im_heap = Vec::new();
        let (re, im): (&mut [f64], &mut [f64]) = if n * ni <= 256 {
            (&mut re_buf[..n * ni], &mut im_buf[..n * ni])
        } else {
            re_heap.resize(n * ni, 0.0);
            im_heap.resize(n * ni, 0.0);
            (&mut re_heap[..], &mut im_heap[..])
        };
        for t in &m.terms {
            let d1 = C64::new(1.0, 0.0) / (iw - t.lam);
            if t.real {
                for (b, u) in inputs.iter().enumerate() {
                    let gu = dot(&t.g, &u.u);
                    let hu = dot(&t.h, &u.u);
                    let a = (gu + iw * hu) * d1;
                    let (r, i2) = (&mut re[b * n..(b + 1) * n], &mut im[b * n..(b + 1) * n]);
                    for i in 0..n {
                        r[i] += t.vr[i] * a.re;
                        i2[i] += t.vr[i] * a.im;
                    }
                }
            } else {
                let d2 = C64::new(1.0, 0.0) / (iw - t.lam.conj());
                for (b, u) in inputs.iter().enumerate() {
                    let gu = dot(&t.g, &u.u);
                    let hu = dot(&t.h, &u.u);
                    let gc = dot_conj(&t.g, &u.u);
                    let hc = dot_conj(&t.h, &u.u);
                    let c1 = (gu + iw * hu) * d1;
                    let c2 = (gc + iw * hc) * d2;
                    let a = c1 + c2;
                    let bb = (c1 - c2) * C64::new(0.0, 1.0);
                    let (r, i2) = (&mut re[b * n..(b + 1) * n], &mut im[b * n..(b + 1) * n]);
                    for i in 0..n {
                        r[i] += t.vr[i] * a.re + t.vi[i] * bb.re;
                        i2[i] += t.vr[i] * a.im + t.vi[i] * bb.im;
                    }
                }
            }
        }
        for j in 0..n * ni {
            out[j] = C64::new(re[j], im[j]);
        }
    }

    /// Direct solves at `ω`: one factorisation (banded or dense) shared by every input.
    fn direct_into(&self, w: f64, inputs: &[Input], out: &mut [C64]) {
        let n = self.n;
        let nan = C64::new(f64::NAN, f64::NAN);
        if let Some(band) = self.band {
            let lu = banded::BandLu::new(&self.sys, w, band);
            for (b, u) in inputs.iter().enumerate() {
                let q = &mut out[b * n..(b + 1) * n];
                q.copy_from_slice(self.sys.load(w, u.as_array()).as_slice());
                if !lu.solve(q) {
                    q.fill(nan);
                }
            }
            return;
        }
        let lu = self.sys.dynamic_stiffness(w).lu();
        for (b, u) in inputs.iter().enumerate() {
            let q = lu
                .solve(&self.sys.load(w, u.as_array()))
                .unwrap_or_else(|| DVector::from_element(n, nan));
            out[b * n..(b + 1) * n].copy_from_slice(q.as_slice());
        }
    }

    /// Responses on a grid: `n × freqs` complex matrix (column per frequency).
    pub fn sweep(&self, freqs_hz: &[f64], u: &Input) -> DMatrix<C64> {
        self.sweep_many(freqs_hz, std::slice::from_ref(u))
            .pop()
            .unwrap()
    }

    /// Responses to several inputs on one grid.
    ///
    /// The modal path evaluates the modal coefficients of a block of frequencies and forms
    /// the responses as the real product `[Re φ | Im φ] × coef` in one vector kernel
    /// (`frf/sweep.rs`). One thread: splitting the grid over the two cores measured
    /// 877 µs against 375 µs on one thread beside another job (issue 15), and the report's
    /// optimiser and sweeps already use every core.
    pub fn sweep_many(&self, freqs_hz: &[f64], inputs: &[Input]) -> Vec<DMatrix<C64>> {
        let mut outs = Vec::new();
        self.sweep_many_into(freqs_hz, inputs, &mut outs);
        outs
    }

    /// [`Self::sweep_many`] into `outs`, reusing its matrices when they already have the
    /// shape `n × freqs` (else they are replaced; `outs` ends with one per input). A caller
    /// sweeping repeatedly saves the allocation of the outputs, which for the benchmark's
    /// 1000 × 2 × 20 responses (640 kB) is a fresh mapping from the OS on every call
    /// (glibc trims the heap on free) and costs about as much as the sweep itself
    /// (docs/performance.md).
    pub fn sweep_many_into(
        &self,
        freqs_hz: &[f64],
        inputs: &[Input],
        outs: &mut Vec<DMatrix<C64>>,
    ) {
        let (n, ni, nf) = (self.n, inputs.len(), freqs_hz.len());
        outs.truncate(ni);
        for o in outs.iter_mut() {
            if o.shape() != (n, nf) {
                *o = DMatrix::zeros(n, nf);
            }
        }
        while outs.len() < ni {
            outs.push(DMatrix::zeros(n, nf));
        }
        let Some(m) = &self.modal else {
            let mut buf = vec![C64::new(0.0, 0.0); n * ni];
            for (j, f) in freqs_hz.iter().enumerate() {
                self.responses_into(2.0 * PI * f, inputs, &mut buf);
                for (b, o) in outs.iter_mut().enumerate() {
                    o.column_mut(j).copy_from_slice(&buf[b * n..(b + 1) * n]);
                }
            }
            return;
        };
        let mut slices: Vec<&mut [C64]> = outs.iter_mut().map(|o| o.as_mut_slice()).collect();
        sweep::ModalSweep::new(m, n, inputs).run_into(freqs_hz, &mut slices);
    }
}

impl FrfSolver {
    /// Construct with a forced direct path (reference for tests and ill-posed cases).
    pub fn direct(sys: &LinearSystem) -> Self {
        FrfSolver {
            n: sys.n,
            modal: None,
            band: None,
            sys: sys.clone(),
        }
    }
}

/// Complex response of every DOF to one input on a frequency grid.
#[derive(Clone, Debug)]
pub struct FrequencyResponse {
    pub freq_hz: Vec<f64>,
    pub input: Input,
    /// `n × freqs`: displacement amplitude per unit of `input`.
    pub q: DMatrix<C64>,
}

impl FrequencyResponse {
    pub fn compute(desc: &ModelDescription, p: &[f64], freq_hz: &[f64], input: Input) -> Self {
        let sys = LinearSystem::new(desc, p);
        let solver = FrfSolver::for_grid(&sys, freq_hz.len());
        FrequencyResponse {
            freq_hz: freq_hz.to_vec(),
            q: solver.sweep(freq_hz, &input),
            input,
        }
    }

    /// Displacement response of DOF `i` across the grid.
    pub fn dof(&self, i: usize) -> Vec<C64> {
        self.q.row(i).iter().copied().collect()
    }

    /// Displacement of a named point along x (`axis = 0`) or z (`axis = 1`).
    pub fn point(&self, desc: &ModelDescription, name: &str, axis: usize) -> Option<Vec<C64>> {
        let p = desc.point(name)?;
        let row = if axis == 0 { &p.x_row } else { &p.z_row };
        Some(
            (0..self.freq_hz.len())
                .map(|j| row.iter().map(|(i, c)| self.q[(*i, j)] * *c).sum())
                .collect(),
        )
    }
}

/// Multiply a displacement response by (iω)^order: 1 = velocity, 2 = acceleration.
pub fn differentiate(freq_hz: &[f64], x: &[C64], order: u32) -> Vec<C64> {
    freq_hz
        .iter()
        .zip(x)
        .map(|(f, z)| z * C64::new(0.0, 2.0 * PI * f).powu(order))
        .collect()
}

/// Transmissibility magnitude |H(f)| (eq. 3.12) and phase (eq. 3.13, four-quadrant, rad).
pub fn magnitude_phase(h: &[C64]) -> (Vec<f64>, Vec<f64>) {
    (
        h.iter().map(|z| z.norm()).collect(),
        h.iter().map(|z| z.arg()).collect(),
    )
}

/// `start:stop:step` grid, inclusive of `stop` within rounding.
pub fn grid(start: f64, stop: f64, step: f64) -> Vec<f64> {
    if !(step > 0.0) || !(stop >= start) {
        return Vec::new();
    }
    // Count first: a silly grid must not allocate the machine away.
    let count = ((stop - start) / step + 1e-9).floor();
    if !(count < 1e7) {
        return Vec::new();
    }
    let n = count as usize;
    (0..=n).map(|i| start + i as f64 * step).collect()
}
