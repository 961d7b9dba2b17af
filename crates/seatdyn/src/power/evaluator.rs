//! The optimiser's inner loop: total absorbed power, its adjoint gradient, peak travel and
//! static sag when only some parameters change. The parameters that stay fixed are
//! condensed, once per frequency, onto the DOFs that the changing ones touch, so an
//! evaluation solves only a small system per frequency.

use super::small_lu::SmallLu;
use super::{class_of, unit_inputs, weight_squared, PowerOptions};
use crate::system::{LinearSystem, C64};
use lanes::LaneBlock;
use nalgebra::DMatrix;
use seatdyn_core::{Element, ModelDescription, WeightingClass};
use std::f64::consts::PI;

/// Fast total absorbed power when only some parameters change (the optimiser's loop).
pub struct PowerEvaluator {
    /// Indices (into the model's parameter vector) of the parameters that change.
    pub varying: Vec<usize>,
    base: Vec<f64>,
    ns: usize,
    inputs: Vec<[C64; 2]>,
    var_elems: Vec<VarElement>,
    var_masses: Vec<(usize, usize)>,
    counted: Vec<Counted>,
    freqs: Vec<FreqData>,
    /// `freqs` side by side for the lane kernel.
    blocks: Vec<LaneBlock>,
    statics: Statics,
    /// How travel over the grid is summarised: the largest tone, or 3σ of a random input.
    travel_stat: TravelStatistic,
}

/// The static problem `K q = F_gravity` condensed on the same DOFs (gravity on every mass).
struct Statics {
    /// Condensed fixed stiffness, row-major ns × ns.
    kred: Vec<f64>,
    /// Condensed gravity load (N) with the varying masses' own weight excluded.
    fred: Vec<f64>,
    /// Local DOF of each varying mass that is a vertical DOF (its weight acts there).
    mass_z: Vec<Option<usize>>,
}

/// Standard gravity (m/s²) for static sag: the one constant of the signal crate.
pub use seatdyn_signal::STANDARD_GRAVITY as G;

/// What one design evaluation yields beyond the objective.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// Total absorbed power (W) of the counted dampers.
    pub power: f64,
    /// Per varying element: largest displacement amplitude `|Δ|` (m) over the grid and
    /// the inputs, at the excitation amplitude; 3σ of Δ for a random excitation
    /// ([`PowerEvaluator::set_random_excitation`]).
    pub peak_travel: Vec<f64>,
    /// Per varying element: static deflection `Δ` (m) under gravity.
    pub static_deflection: Vec<f64>,
}

struct VarElement {
    name: String,
    k: Option<usize>,
    c: Option<usize>,
    /// `(local S index, coefficient)`.
    rs: Vec<(usize, f64)>,
    s: [f64; 2],
}

impl VarElement {
    /// The element's `k + iωc` at `p` (a missing law term is zero).
    fn impedance(&self, p: &[f64], w: f64) -> C64 {
        C64::new(
            self.k.map_or(0.0, |i| p[i]),
            w * self.c.map_or(0.0, |i| p[i]),
        )
    }
}

/// One frequency and input of the general path: the condensed state `q` it solves to and
/// the power's scale `ω² a² / 2`.
struct Tone<'a> {
    fd: &'a FreqData,
    u: &'a [C64; 2],
    q: Vec<C64>,
    scale: f64,
}

impl Tone<'_> {
    /// The power of the counted dampers with fixed `c`, the Hermitian form `s vᴴ Q v` of
    /// `v = [q; u]`; adds its part `s Q v` of the conjugate gradient to `gq`.
    fn fixed_dampers(&self, ns: usize, gq: &mut [C64]) -> f64 {
        let nv = ns + 2;
        let mut v = self.q.clone();
        v.push(self.u[0]);
        v.push(self.u[1]);
        let mut acc = 0.0;
        for i in 0..nv {
            let mut sum = C64::new(0.0, 0.0);
            for j in 0..nv {
                sum += self.fd.quad[i * nv + j] * v[j];
            }
            acc += (v[i].conj() * sum).re;
            if i < ns {
                gq[i] += sum * self.scale;
            }
        }
        self.scale * acc
    }
}

struct Counted {
    c: usize,
    class: WeightingClass,
    /// Its damping coefficient is one of the varying parameters.
    varying: bool,
}

struct FreqData {
    w: f64,
    /// Displacement amplitude of the excitation at this frequency.
    amp: f64,
    zred: Vec<C64>,
    fred: Vec<C64>,
    /// Per counted damper: D0 (2), D1 (ns) and |W|², kept for dampers whose c varies.
    d0: Vec<[C64; 2]>,
    d1: Vec<C64>,
    wsq: Vec<f64>,
    /// `Σ c_e |W_e|² d̃_eᴴ d̃_e` over the counted dampers with fixed c, `d̃ = [D1, D0]`:
    /// their power is the Hermitian form `vᴴ Q v` of `v = [q_s; u]`, (ns+2)² row-major.
    quad: Vec<C64>,
}

#[path = "evaluator_setup.rs"]
mod setup;
use setup::{condensed_statics, freq_data, touched_dofs, var_elements, Partition};

impl PowerEvaluator {
    /// Precompute for `varying` parameters (indices) around `base`, on grid `freq_hz`.
    pub fn new(
        desc: &ModelDescription,
        base: &[f64],
        varying: &[usize],
        freq_hz: &[f64],
        opts: &PowerOptions,
    ) -> Self {
        // The optimiser's excitations are the floor axes: named inputs move together.
        let rigid = desc.rigid_axes();
        let desc = &rigid;
        let is_var = |i: Option<usize>| i.is_some_and(|i| varying.contains(&i));
        let (s_dofs, h_dofs, var_masses) = touched_dofs(desc, varying);
        let ns = s_dofs.len();

        // Fixed part of the system: every element whose parameters do not change.
        let mut fixed = desc.clone();
        fixed
            .elements
            .retain(|e| !(is_var(e.stiffness()) || is_var(e.damping())));
        let mut pfix = base.to_vec();
        for &(_, p) in &var_masses {
            pfix[p] = 0.0;
        }
        let sys = LinearSystem::new(&fixed, &pfix);

        let var_elems = var_elements(desc, varying, &s_dofs);
        let chosen: Vec<&Element> = desc
            .elements
            .iter()
            .filter(|e| opts.dampers.selects(e))
            .collect();
        let counted: Vec<Counted> = chosen
            .iter()
            .map(|e| Counted {
                c: e.damping().unwrap(),
                class: class_of(opts, e),
                varying: is_var(e.damping()),
            })
            .collect();

        let part = Partition {
            s_dofs: &s_dofs,
            h_dofs: &h_dofs,
        };
        let statics = condensed_statics(desc, &fixed, &sys, &pfix, &part, &var_masses);
        let freqs = freq_hz
            .iter()
            .map(|&f| freq_data(&sys, f, &part, &chosen, &counted, base, opts))
            .collect::<Vec<_>>();
        PowerEvaluator {
            blocks: lanes::blocks(&freqs),
            varying: varying.to_vec(),
            base: base.to_vec(),
            ns,
            inputs: unit_inputs(opts),
            var_elems,
            var_masses,
            counted,
            freqs,
            statics,
            travel_stat: TravelStatistic::Peak,
        }
    }

    /// Names of the elements whose parameters vary (the rows of travel and deflection).
    pub fn varying_elements(&self) -> Vec<&str> {
        self.var_elems.iter().map(|e| e.name.as_str()).collect()
    }

    fn full(&self, values: &[f64]) -> Vec<f64> {
        let mut p = self.base.clone();
        for (i, v) in self.varying.iter().zip(values) {
            p[*i] = *v;
        }
        p
    }

    /// Static deflection (m) of every varying element under gravity on every mass.
    pub fn static_deflection(&self, values: &[f64]) -> Vec<f64> {
        let p = self.full(values);
        let ns = self.ns;
        let mut a: Vec<C64> = self
            .statics
            .kred
            .iter()
            .map(|x| C64::new(*x, 0.0))
            .collect();
        let mut b: Vec<C64> = self
            .statics
            .fred
            .iter()
            .map(|x| C64::new(*x, 0.0))
            .collect();
        for ve in &self.var_elems {
            let k = ve.k.map_or(0.0, |i| p[i]);
            for &(i, ri) in &ve.rs {
                for &(j, rj) in &ve.rs {
                    a[i * ns + j] += C64::new(k * ri * rj, 0.0);
                }
            }
        }
        for (&(_, pm), dz) in self.var_masses.iter().zip(&self.statics.mass_z) {
            if let Some(d) = dz {
                b[*d] -= C64::new(p[pm] * G, 0.0);
            }
        }
        let b = SmallLu::new(a, ns).solve(&b);
        self.var_elems
            .iter()
            .map(|ve| ve.rs.iter().map(|&(i, r)| b[i].re * r).sum())
            .collect()
    }

    /// Objective, peak travel and static deflection of one design.
    pub fn evaluate(&self, values: &[f64]) -> Evaluation {
        let p = self.full(values);
        let mut travel = vec![0.0; self.var_elems.len()];
        let power = self.solve_dynamic(&p, Some(&mut travel), None);
        Evaluation {
            power,
            peak_travel: travel,
            static_deflection: self.static_deflection(values),
        }
    }

    /// [`evaluate`](Self::evaluate) through the fixed-size kernel of [`total`](Self::total)
    /// where the condensed system is small (the sweeps' and the Pareto front's path): the
    /// same quantities, equal to rounding, at little more than the cost of the power alone.
    /// The thesis optimiser takes the general path by `design`'s choice (from the days of
    /// the bit-for-bit report; the two agree to 1e-12, tested).
    pub fn evaluate_fast(&self, values: &[f64]) -> Evaluation {
        if self.travel_stat != TravelStatistic::Peak {
            return self.evaluate(values);
        }
        let p = self.full(values);
        let mut travel = vec![0.0; self.var_elems.len()];
        let power = self.dispatch(&p, Some(&mut travel));
        let static_deflection = match self.ns {
            1 => self.static_fixed::<1>(&p),
            2 => self.static_fixed::<2>(&p),
            3 => self.static_fixed::<3>(&p),
            4 => self.static_fixed::<4>(&p),
            5 => self.static_fixed::<5>(&p),
            6 => self.static_fixed::<6>(&p),
            7 => self.static_fixed::<7>(&p),
            8 => self.static_fixed::<8>(&p),
            _ => self.static_deflection(values),
        };
        Evaluation {
            power,
            peak_travel: travel,
            static_deflection,
        }
    }

    /// [`static_deflection`](Self::static_deflection) by a real fixed-size LU with partial
    /// pivoting, on the stack, for a full parameter vector `p`.
    fn static_fixed<const N: usize>(&self, p: &[f64]) -> Vec<f64> {
        let mut a = [[0.0f64; N]; N];
        let mut b = [0.0f64; N];
        for i in 0..N {
            a[i].copy_from_slice(&self.statics.kred[i * N..(i + 1) * N]);
            b[i] = self.statics.fred[i];
        }
        for ve in &self.var_elems {
            let k = ve.k.map_or(0.0, |i| p[i]);
            for &(i, ri) in &ve.rs {
                for &(j, rj) in &ve.rs {
                    a[i][j] += k * ri * rj;
                }
            }
        }
        for (&(_, pm), dz) in self.var_masses.iter().zip(&self.statics.mass_z) {
            if let Some(d) = dz {
                b[*d] -= p[pm] * G;
            }
        }
        for col in 0..N {
            let piv = (col..N)
                .max_by(|&x, &y| a[x][col].abs().total_cmp(&a[y][col].abs()))
                .unwrap_or(col);
            a.swap(col, piv);
            b.swap(col, piv);
            for r in col + 1..N {
                let f = a[r][col] / a[col][col];
                for j in col + 1..N {
                    a[r][j] -= f * a[col][j];
                }
                b[r] -= f * b[col];
            }
        }
        for col in (0..N).rev() {
            let mut s = b[col];
            for j in col + 1..N {
                s -= a[col][j] * b[j];
            }
            b[col] = s / a[col][col];
        }
        self.var_elems
            .iter()
            .map(|ve| ve.rs.iter().map(|&(i, r)| b[i] * r).sum())
            .collect()
    }

    /// Objective and its exact gradient with respect to the varying parameters (adjoint
    /// method: one extra solve with `Zᴴ` per frequency and input).
    pub fn gradient(&self, values: &[f64]) -> (f64, Vec<f64>) {
        let p = self.full(values);
        let mut g = vec![0.0; p.len()];
        let f = self.solve_dynamic(&p, None, Some(&mut g));
        (f, self.varying.iter().map(|i| g[*i]).collect())
    }

    /// General path: objective, optionally peak travel per varying element and the gradient
    /// with respect to every parameter (accumulated into `grad`). Per frequency: assemble
    /// and factorise the condensed dynamic stiffness once; per input, solve for the state,
    /// add the fixed and the varying dampers' power, record travel, and (if asked) solve
    /// the adjoint for the gradient.
    fn solve_dynamic(
        &self,
        p: &[f64],
        mut travel: Option<&mut [f64]>,
        mut grad: Option<&mut [f64]>,
    ) -> f64 {
        let mut total = 0.0;
        for fd in &self.freqs {
            let scale = 0.5 * fd.w * fd.w * fd.amp * fd.amp;
            // One factorisation per frequency: every input and the adjoint reuse it.
            let lu = SmallLu::new(self.dynamic_matrix(fd, p), self.ns);
            for u in &self.inputs {
                let tone = Tone {
                    fd,
                    u,
                    q: lu.solve(&self.load(fd, p, u)),
                    scale,
                };
                // The conjugate gradient g = ∂P/∂q̄ (P = s vᴴQv + explicit terms).
                let mut gq = vec![C64::new(0.0, 0.0); self.ns];
                total += tone.fixed_dampers(self.ns, &mut gq);
                self.varying_dampers(&tone, p, &mut total, &mut gq, grad.as_deref_mut());
                let deltas = self.deltas(&tone.q, u);
                if let Some(t) = travel.as_deref_mut() {
                    for (slot, d) in t.iter_mut().zip(&deltas) {
                        self.travel_stat.add(slot, d.norm() * fd.amp);
                    }
                }
                if let Some(g) = grad.as_deref_mut() {
                    // Adjoint: Zᴴ μ = g; dP/dθ = 2 Re μᴴ (∂b/∂θ − ∂Z/∂θ q).
                    let mu = lu.solve_adjoint(&gq);
                    self.add_adjoint_gradient(&mu, &tone.q, &deltas, fd.w, g);
                }
            }
        }
        if let Some(t) = travel {
            self.travel_stat.finish(t);
        }
        total
    }

    /// The condensed dynamic stiffness `Z(ω)` at `p`: the fixed part with the varying
    /// elements' `k + iωc` and the varying masses' `−ω² m` added, ns × ns row-major.
    fn dynamic_matrix(&self, fd: &FreqData, p: &[f64]) -> Vec<C64> {
        let ns = self.ns;
        let w = fd.w;
        let mut a = fd.zred.clone();
        for ve in &self.var_elems {
            let z = ve.impedance(p, w);
            for &(i, ri) in &ve.rs {
                for &(j, rj) in &ve.rs {
                    a[i * ns + j] += z * (ri * rj);
                }
            }
        }
        for &(d, pm) in &self.var_masses {
            a[d * ns + d] -= C64::new(w * w * p[pm], 0.0);
        }
        a
    }

    /// The condensed load of input `u`: the fixed part's and each varying element's pull
    /// of the moving floor, `−z · (s·u) · r`.
    fn load(&self, fd: &FreqData, p: &[f64], u: &[C64; 2]) -> Vec<C64> {
        let mut b: Vec<C64> = (0..self.ns)
            .map(|i| fd.fred[2 * i] * u[0] + fd.fred[2 * i + 1] * u[1])
            .collect();
        for ve in &self.var_elems {
            let z = ve.impedance(p, fd.w);
            let su = u[0] * ve.s[0] + u[1] * ve.s[1];
            for &(i, ri) in &ve.rs {
                b[i] -= z * su * ri;
            }
        }
        b
    }

    /// Add the power of the counted dampers whose `c` varies to `total`, their part of the
    /// conjugate gradient to `gq`, and (if asked) `∂P/∂c` to `grad`.
    fn varying_dampers(
        &self,
        tone: &Tone,
        p: &[f64],
        total: &mut f64,
        gq: &mut [C64],
        mut grad: Option<&mut [f64]>,
    ) {
        let (fd, u, q, ns) = (tone.fd, tone.u, &tone.q, self.ns);
        for (k, cnt) in self.counted.iter().enumerate() {
            if !cnt.varying {
                continue;
            }
            let row = &fd.d1[k * ns..(k + 1) * ns];
            let mut d = fd.d0[k][0] * u[0] + fd.d0[k][1] * u[1];
            for l in 0..ns {
                d += row[l] * q[l];
            }
            let wgt = tone.scale * fd.wsq[k];
            *total += wgt * p[cnt.c] * d.norm_sqr();
            if let Some(g) = grad.as_deref_mut() {
                g[cnt.c] += wgt * d.norm_sqr();
                for l in 0..ns {
                    gq[l] += row[l].conj() * d * (wgt * p[cnt.c]);
                }
            }
        }
    }

    /// Each varying element's displacement `Δ = s·u + r·q` (complex amplitude).
    fn deltas(&self, q: &[C64], u: &[C64; 2]) -> Vec<C64> {
        self.var_elems
            .iter()
            .map(|ve| {
                let mut d = u[0] * ve.s[0] + u[1] * ve.s[1];
                for &(i, r) in &ve.rs {
                    d += q[i] * r;
                }
                d
            })
            .collect()
    }

    /// Add `dP/dθ = 2 Re μᴴ (∂b/∂θ − ∂Z/∂θ q)` of every varying parameter to `g`, from the
    /// adjoint solution `mu`.
    fn add_adjoint_gradient(&self, mu: &[C64], q: &[C64], deltas: &[C64], w: f64, g: &mut [f64]) {
        for (ve, d) in self.var_elems.iter().zip(deltas) {
            // ∂b − ∂Z q = −∂z · r · Δ for this element.
            let mr: C64 = ve.rs.iter().map(|&(i, r)| mu[i].conj() * r).sum();
            let base = -(mr * d) * 2.0;
            if let Some(k) = ve.k {
                g[k] += base.re;
            }
            if let Some(c) = ve.c {
                g[c] += (base * C64::new(0.0, w)).re;
            }
        }
        for &(dd, pm) in &self.var_masses {
            g[pm] += (mu[dd].conj() * q[dd] * (2.0 * w * w)).re;
        }
    }

    /// Number of condensed DOFs solved per frequency.
    pub fn condensed_dofs(&self) -> usize {
        self.ns
    }

    /// Total absorbed power with the varying parameters set to `values` (in `varying` order).
    pub fn total(&self, values: &[f64]) -> f64 {
        self.total_full(&self.full(values))
    }

    /// Total absorbed power for a full parameter vector (only `varying` entries may differ
    /// from the base the evaluator was built at).
    pub fn total_full(&self, p: &[f64]) -> f64 {
        self.dispatch(p, None)
    }

    /// Power (and, if asked, peak travel per varying element) by the lane kernel
    /// where the condensed system is small, else by the general path.
    fn dispatch(&self, p: &[f64], travel: Option<&mut [f64]>) -> f64 {
        // Up to MAX_DOFS, lanes of frequencies keep the small systems in vector registers.
        match self.ns {
            1..=lanes::MAX_DOFS => self.total_lanes(p, travel),
            _ => self.solve_dynamic(p, travel, None),
        }
    }
}

#[path = "evaluator_random.rs"]
mod random;
pub use random::TravelStatistic;

// Vector kernels behind run-time CPU feature detection (the crate denies `unsafe`).
#[allow(unsafe_code)]
#[path = "lanes.rs"]
mod lanes;

#[cfg(test)]
#[allow(unsafe_code)] // calls the vector kernels directly to compare them
#[path = "evaluator_tests.rs"]
mod tests;
