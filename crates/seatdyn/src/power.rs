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

use crate::frf::{FrfSolver, Input};
use crate::system::{LinearSystem, C64};
use crate::weighting::Weighting;
use nalgebra::DMatrix;
use seatdyn_core::{Element, ElementKind, ModelDescription, PartRole, WeightingClass};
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
    pub fn parse_axes(s: &str) -> Result<(Self, [f64; 2]), String> {
        let Some((kind, v)) = s.split_once(':') else {
            return Self::parse(s).map(|a| (a, [1.0, 1.0]));
        };
        let Some((ax, az)) = v.split_once(',') else {
            return Self::parse(s).map(|a| (a, [1.0, 1.0]));
        };
        let num = |t: &str| -> Result<f64, String> {
            let x: f64 = t
                .trim()
                .parse()
                .map_err(|_| format!("`{t}` is not a number"))?;
            if !(x.is_finite() && x >= 0.0) {
                return Err(format!(
                    "per-axis amplitude must be finite and ≥ 0, got {t}"
                ));
            }
            Ok(x)
        };
        let scale = [num(ax)?, num(az)?];
        if scale == [0.0, 0.0] {
            return Err(format!(
                "`{s}`: at least one axis needs a positive amplitude"
            ));
        }
        Self::parse(&format!("{kind}:1")).map(|a| (a, scale))
    }

    /// Parse `displacement:0.005` or `acceleration:1`.
    pub fn parse(s: &str) -> Result<Self, String> {
        let (kind, v) = s.split_once(':').ok_or_else(|| {
            format!("`{s}`: expected displacement:METRES or acceleration:M_PER_S2")
        })?;
        let v: f64 = v.parse().map_err(|_| format!("`{v}` is not a number"))?;
        if !(v.is_finite() && v > 0.0) {
            return Err(format!("amplitude must be positive, got {v}"));
        }
        match kind {
            "displacement" | "d" => Ok(Amplitude::Displacement(v)),
            "acceleration" | "a" => Ok(Amplitude::Acceleration(v)),
            _ => Err(format!("`{kind}`: use displacement or acceleration")),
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
        if e.damping.is_none() {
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

/// Unit input vectors whose responses are combined (powers add across them).
fn unit_inputs(opts: &PowerOptions) -> Vec<[C64; 2]> {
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

/// Relative displacement `Δ = r·q + s·u` of an element.
pub fn element_delta(e: &Element, q: &[C64], u: [C64; 2]) -> C64 {
    let mut d: C64 = e.dof_row.iter().map(|(i, c)| q[*i] * *c).sum();
    d += u[0] * e.input_row[0] + u[1] * e.input_row[1];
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
        let mut out: Vec<(String, f64)> = Vec::new();
        for (i, b) in self.bodies.iter().enumerate() {
            let v = self.per_damper.row(i).sum();
            match out.iter_mut().find(|(n, _)| n == b) {
                Some(slot) => slot.1 += v,
                None => out.push((b.clone(), v)),
            }
        }
        out
    }
}

/// Absorbed power of the selected dampers on a frequency grid (exact, any topology).
pub fn absorbed_power(
    desc: &ModelDescription,
    p: &[f64],
    freq_hz: &[f64],
    opts: &PowerOptions,
) -> AbsorbedPower {
    let sys = LinearSystem::new(desc, p);
    let solver = FrfSolver::new(&sys);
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
                x0: u[0] * a,
                z0: u[1] * a,
            };
            solver.response_into(w, &inp, &mut q);
            for (i, e) in chosen.iter().enumerate() {
                let c = p[e.damping.expect("selected dampers have damping")];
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
    let mut force = [C64::new(0.0, 0.0); 2];
    for e in &desc.elements {
        let z = C64::new(
            e.stiffness.map_or(0.0, |i| p[i]),
            w * e.damping.map_or(0.0, |i| p[i]),
        );
        let t = z * element_delta(e, q.as_slice(), ua);
        force[0] += t * e.input_row[0];
        force[1] += t * e.input_row[1];
    }
    let iw = C64::new(0.0, w);
    0.5 * (0..2)
        .map(|j| (force[j] * (iw * ua[j]).conj()).re)
        .sum::<f64>()
}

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
    statics: Statics,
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

/// Standard gravity (m/s²) for static sag.
pub const G: f64 = 9.80665;

/// What one design evaluation yields beyond the objective.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// Total absorbed power (W) of the counted dampers.
    pub power: f64,
    /// Per varying element: largest displacement amplitude `|Δ|` (m) over the grid and
    /// the inputs, at the excitation amplitude.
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

impl PowerEvaluator {
    /// Precompute for `varying` parameters (indices) around `base`, on grid `freq_hz`.
    pub fn new(
        desc: &ModelDescription,
        base: &[f64],
        varying: &[usize],
        freq_hz: &[f64],
        opts: &PowerOptions,
    ) -> Self {
        let n = desc.n_dof();
        let is_var = |i: Option<usize>| i.is_some_and(|i| varying.contains(&i));
        // DOFs touched by what changes.
        let mut in_s = vec![false; n];
        for e in &desc.elements {
            if is_var(e.stiffness) || is_var(e.damping) {
                for (i, _) in &e.dof_row {
                    in_s[*i] = true;
                }
            }
        }
        let mut var_masses = Vec::new();
        for b in &desc.bodies {
            for (slot, d) in b.dofs.iter().enumerate() {
                let param = if slot < 2 { Some(b.mass) } else { b.inertia };
                if let (Some(d), true) = (d, is_var(param)) {
                    in_s[*d] = true;
                    var_masses.push((*d, param.unwrap()));
                }
            }
        }
        let s_dofs: Vec<usize> = (0..n).filter(|i| in_s[*i]).collect();
        let h_dofs: Vec<usize> = (0..n).filter(|i| !in_s[*i]).collect();
        let ns = s_dofs.len();
        let nh = h_dofs.len();
        let local = |i: usize| s_dofs.iter().position(|x| *x == i);
        var_masses = var_masses
            .into_iter()
            .map(|(d, p)| (local(d).unwrap(), p))
            .collect();

        // Fixed part of the system: every element whose parameters do not change.
        let mut fixed = desc.clone();
        fixed
            .elements
            .retain(|e| !(is_var(e.stiffness) || is_var(e.damping)));
        let mut pfix = base.to_vec();
        for &(_, p) in &var_masses {
            pfix[p] = 0.0;
        }
        let sys = LinearSystem::new(&fixed, &pfix);

        let var_elems: Vec<VarElement> = desc
            .elements
            .iter()
            .filter(|e| is_var(e.stiffness) || is_var(e.damping))
            .map(|e| VarElement {
                name: e.name.clone(),
                k: e.stiffness,
                c: e.damping,
                rs: e
                    .dof_row
                    .iter()
                    .map(|(i, c)| (local(*i).unwrap(), *c))
                    .collect(),
                s: e.input_row,
            })
            .collect();
        let chosen: Vec<&Element> = desc
            .elements
            .iter()
            .filter(|e| opts.dampers.selects(e))
            .collect();
        let counted: Vec<Counted> = chosen
            .iter()
            .map(|e| Counted {
                c: e.damping.unwrap(),
                class: class_of(opts, e),
                varying: is_var(e.damping),
            })
            .collect();

        let statics = {
            let kf = &sys.k;
            // Varying masses were zeroed in `pfix`; their weight is added per evaluation.
            let grav = fixed.gravity_load(&pfix, G);
            let pick = |rows: &[usize], cols: &[usize]| {
                DMatrix::from_fn(rows.len(), cols.len(), |i, j| kf[(rows[i], cols[j])])
            };
            let (kss, ksh, khs, khh) = (
                pick(&s_dofs, &s_dofs),
                pick(&s_dofs, &h_dofs),
                pick(&h_dofs, &s_dofs),
                pick(&h_dofs, &h_dofs),
            );
            let fs = nalgebra::DVector::from_fn(ns, |i, _| grav[s_dofs[i]]);
            let fh = nalgebra::DVector::from_fn(nh, |i, _| grav[h_dofs[i]]);
            let (t, g) = if nh > 0 {
                let lu = khh.lu();
                (
                    lu.solve(&khs)
                        .unwrap_or_else(|| DMatrix::from_element(nh, ns, f64::NAN)),
                    lu.solve(&fh)
                        .unwrap_or_else(|| nalgebra::DVector::from_element(nh, f64::NAN)),
                )
            } else {
                (DMatrix::zeros(0, ns), nalgebra::DVector::zeros(0))
            };
            let kred = &kss - &ksh * &t;
            let fred = &fs - &ksh * &g;
            let mass_z = var_masses
                .iter()
                .map(|&(d, _)| (desc.dofs[s_dofs[d]].kind == seatdyn_core::DofKind::Z).then_some(d))
                .collect();
            Statics {
                kred: kred.transpose().iter().copied().collect(),
                fred: fred.iter().copied().collect(),
                mass_z,
            }
        };

        let mut freqs = Vec::with_capacity(freq_hz.len());
        for &f in freq_hz {
            let w = 2.0 * PI * f;
            let z = sys.dynamic_stiffness(w);
            let fl = DMatrix::from_fn(n, 2, |i, j| C64::new(sys.fk[(i, j)], w * sys.fc[(i, j)]));
            let pick = |rows: &[usize], cols: &[usize], m: &DMatrix<C64>| {
                DMatrix::from_fn(rows.len(), cols.len(), |i, j| m[(rows[i], cols[j])])
            };
            let zss = pick(&s_dofs, &s_dofs, &z);
            let zsh = pick(&s_dofs, &h_dofs, &z);
            let zhs = pick(&h_dofs, &s_dofs, &z);
            let zhh = pick(&h_dofs, &h_dofs, &z);
            let fs = pick(&s_dofs, &[0, 1], &fl);
            let fh = pick(&h_dofs, &[0, 1], &fl);
            let (t, g) = if nh > 0 {
                let lu = zhh.lu();
                (
                    lu.solve(&zhs).unwrap_or_else(|| {
                        DMatrix::from_element(nh, ns, C64::new(f64::NAN, f64::NAN))
                    }),
                    lu.solve(&fh).unwrap_or_else(|| {
                        DMatrix::from_element(nh, 2, C64::new(f64::NAN, f64::NAN))
                    }),
                )
            } else {
                (DMatrix::zeros(0, ns), DMatrix::zeros(0, 2))
            };
            let zred = &zss - &zsh * &t;
            let fred = &fs - &zsh * &g;
            let mut d0 = Vec::new();
            let mut d1 = Vec::new();
            let mut wsq = Vec::new();
            for (e, cnt) in chosen.iter().zip(&counted) {
                let mut rh = vec![0.0; nh];
                let mut rsv = vec![C64::new(0.0, 0.0); ns];
                for (i, c) in &e.dof_row {
                    match local(*i) {
                        Some(l) => rsv[l] += C64::new(*c, 0.0),
                        None => rh[h_dofs.iter().position(|x| x == i).unwrap()] += *c,
                    }
                }
                let mut a0 = [C64::new(e.input_row[0], 0.0), C64::new(e.input_row[1], 0.0)];
                for (hi, r) in rh.iter().enumerate() {
                    if *r != 0.0 {
                        a0[0] += g[(hi, 0)] * *r;
                        a0[1] += g[(hi, 1)] * *r;
                        for l in 0..ns {
                            rsv[l] -= t[(hi, l)] * *r;
                        }
                    }
                }
                d0.push(a0);
                d1.extend(rsv);
                wsq.push(weight_squared(cnt.class, f));
            }
            let nv = ns + 2;
            let mut quad = vec![C64::new(0.0, 0.0); nv * nv];
            for (k, cnt) in counted.iter().enumerate() {
                if cnt.varying {
                    continue;
                }
                let weight = base[cnt.c] * wsq[k];
                let dt: Vec<C64> = d1[k * ns..(k + 1) * ns]
                    .iter()
                    .copied()
                    .chain(d0[k])
                    .collect();
                for i in 0..nv {
                    let ci = dt[i].conj() * weight;
                    for j in 0..nv {
                        quad[i * nv + j] += ci * dt[j];
                    }
                }
            }
            freqs.push(FreqData {
                w,
                amp: opts.amplitude.displacement(w),
                zred: zred.transpose().iter().copied().collect(), // row-major
                fred: fred.transpose().iter().copied().collect(),
                d0,
                d1,
                wsq,
                quad,
            });
        }
        PowerEvaluator {
            varying: varying.to_vec(),
            base: base.to_vec(),
            ns,
            inputs: unit_inputs(opts),
            var_elems,
            var_masses,
            counted,
            freqs,
            statics,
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

    /// Objective and its exact gradient with respect to the varying parameters (adjoint
    /// method: one extra solve with `Zᴴ` per frequency and input).
    pub fn gradient(&self, values: &[f64]) -> (f64, Vec<f64>) {
        let p = self.full(values);
        let mut g = vec![0.0; p.len()];
        let f = self.solve_dynamic(&p, None, Some(&mut g));
        (f, self.varying.iter().map(|i| g[*i]).collect())
    }

    /// General path: objective, optionally peak travel per varying element and the gradient
    /// with respect to every parameter (accumulated into `grad`).
    fn solve_dynamic(
        &self,
        p: &[f64],
        mut travel: Option<&mut [f64]>,
        mut grad: Option<&mut [f64]>,
    ) -> f64 {
        let ns = self.ns;
        let nv = ns + 2;
        let mut total = 0.0;
        for fd in &self.freqs {
            let w = fd.w;
            let mut a = fd.zred.clone();
            for ve in &self.var_elems {
                let z = C64::new(ve.k.map_or(0.0, |i| p[i]), w * ve.c.map_or(0.0, |i| p[i]));
                for &(i, ri) in &ve.rs {
                    for &(j, rj) in &ve.rs {
                        a[i * ns + j] += z * (ri * rj);
                    }
                }
            }
            for &(d, pm) in &self.var_masses {
                a[d * ns + d] -= C64::new(w * w * p[pm], 0.0);
            }
            let scale = 0.5 * w * w * fd.amp * fd.amp;
            // One factorisation per frequency: every input and the adjoint reuse it.
            let lu = SmallLu::new(a, ns);
            for u in &self.inputs {
                let mut b: Vec<C64> = (0..ns)
                    .map(|i| fd.fred[2 * i] * u[0] + fd.fred[2 * i + 1] * u[1])
                    .collect();
                for ve in &self.var_elems {
                    let z = C64::new(ve.k.map_or(0.0, |i| p[i]), w * ve.c.map_or(0.0, |i| p[i]));
                    let su = u[0] * ve.s[0] + u[1] * ve.s[1];
                    for &(i, ri) in &ve.rs {
                        b[i] -= z * su * ri;
                    }
                }
                let q = lu.solve(&b);
                let mut v = q.clone();
                v.push(u[0]);
                v.push(u[1]);
                // Power and its conjugate gradient g = ∂P/∂q̄ (P = s vᴴQv + explicit terms).
                let mut gq = vec![C64::new(0.0, 0.0); ns];
                let mut acc = 0.0;
                for i in 0..nv {
                    let mut sum = C64::new(0.0, 0.0);
                    for j in 0..nv {
                        sum += fd.quad[i * nv + j] * v[j];
                    }
                    acc += (v[i].conj() * sum).re;
                    if i < ns {
                        gq[i] += sum * scale;
                    }
                }
                total += scale * acc;
                for (k, cnt) in self.counted.iter().enumerate() {
                    if !cnt.varying {
                        continue;
                    }
                    let row = &fd.d1[k * ns..(k + 1) * ns];
                    let mut d = fd.d0[k][0] * u[0] + fd.d0[k][1] * u[1];
                    for l in 0..ns {
                        d += row[l] * q[l];
                    }
                    let wgt = scale * fd.wsq[k];
                    total += wgt * p[cnt.c] * d.norm_sqr();
                    if let Some(g) = grad.as_deref_mut() {
                        g[cnt.c] += wgt * d.norm_sqr();
                        for l in 0..ns {
                            gq[l] += row[l].conj() * d * (wgt * p[cnt.c]);
                        }
                    }
                }
                let deltas: Vec<C64> = self
                    .var_elems
                    .iter()
                    .map(|ve| {
                        let mut d = u[0] * ve.s[0] + u[1] * ve.s[1];
                        for &(i, r) in &ve.rs {
                            d += q[i] * r;
                        }
                        d
                    })
                    .collect();
                if let Some(t) = travel.as_deref_mut() {
                    for (slot, d) in t.iter_mut().zip(&deltas) {
                        *slot = slot.max(d.norm() * fd.amp);
                    }
                }
                if let Some(g) = grad.as_deref_mut() {
                    // Adjoint: Zᴴ μ = g; dP/dθ = 2 Re μᴴ (∂b/∂θ − ∂Z/∂θ q).
                    let mu = lu.solve_adjoint(&gq);
                    for (ve, d) in self.var_elems.iter().zip(&deltas) {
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
            }
        }
        total
    }

    /// Number of condensed DOFs solved per frequency.
    pub fn condensed_dofs(&self) -> usize {
        self.ns
    }

    /// Total absorbed power with the varying parameters set to `values` (in `varying` order).
    pub fn total(&self, values: &[f64]) -> f64 {
        let mut p = self.base.clone();
        for (i, v) in self.varying.iter().zip(values) {
            p[*i] = *v;
        }
        self.total_full(&p)
    }

    /// Total absorbed power for a full parameter vector (only `varying` entries may differ
    /// from the base the evaluator was built at).
    pub fn total_full(&self, p: &[f64]) -> f64 {
        // Fixed sizes let the compiler keep the small system in registers.
        match self.ns {
            1 => self.total_fixed::<1>(p),
            2 => self.total_fixed::<2>(p),
            3 => self.total_fixed::<3>(p),
            4 => self.total_fixed::<4>(p),
            5 => self.total_fixed::<5>(p),
            6 => self.total_fixed::<6>(p),
            7 => self.total_fixed::<7>(p),
            8 => self.total_fixed::<8>(p),
            _ => self.solve_dynamic(p, None, None),
        }
    }

    fn total_fixed<const N: usize>(&self, p: &[f64]) -> f64 {
        let ni = self.inputs.len();
        let zero = C64::new(0.0, 0.0);
        let mut total = 0.0;
        for fd in &self.freqs {
            let w = fd.w;
            let mut a = [[zero; N]; N];
            for i in 0..N {
                a[i].copy_from_slice(&fd.zred[i * N..(i + 1) * N]);
            }
            // Right-hand sides, one column per input (at most 2).
            let mut b = [[zero; 2]; N];
            for (r, u) in self.inputs.iter().enumerate() {
                for i in 0..N {
                    b[i][r] = fd.fred[2 * i] * u[0] + fd.fred[2 * i + 1] * u[1];
                }
            }
            for ve in &self.var_elems {
                let z = C64::new(ve.k.map_or(0.0, |i| p[i]), w * ve.c.map_or(0.0, |i| p[i]));
                let grounded = ve.s[0] != 0.0 || ve.s[1] != 0.0;
                for &(i, ri) in &ve.rs {
                    let zi = z * ri;
                    for &(j, rj) in &ve.rs {
                        a[i][j] += zi * rj;
                    }
                    if grounded {
                        for (r, u) in self.inputs.iter().enumerate() {
                            b[i][r] -= zi * (u[0] * ve.s[0] + u[1] * ve.s[1]);
                        }
                    }
                }
            }
            for &(d, pm) in &self.var_masses {
                a[d][d] -= C64::new(w * w * p[pm], 0.0);
            }
            // LU with partial pivoting, both right-hand sides at once.
            let mut inv = [zero; N];
            for col in 0..N {
                let mut piv = col;
                let mut best = a[col][col].norm_sqr();
                for r in col + 1..N {
                    let v = a[r][col].norm_sqr();
                    if v > best {
                        best = v;
                        piv = r;
                    }
                }
                if piv != col {
                    a.swap(col, piv);
                    b.swap(col, piv);
                }
                let iv = C64::new(1.0, 0.0) / a[col][col];
                inv[col] = iv;
                for r in col + 1..N {
                    let f = a[r][col] * iv;
                    for j in col + 1..N {
                        let t = a[col][j];
                        a[r][j] -= f * t;
                    }
                    let (b0, b1) = (b[col][0], b[col][1]);
                    b[r][0] -= f * b0;
                    b[r][1] -= f * b1;
                }
            }
            for col in (0..N).rev() {
                let (mut s0, mut s1) = (b[col][0], b[col][1]);
                for j in col + 1..N {
                    s0 -= a[col][j] * b[j][0];
                    s1 -= a[col][j] * b[j][1];
                }
                b[col][0] = s0 * inv[col];
                b[col][1] = s1 * inv[col];
            }
            let scale = 0.5 * w * w * fd.amp * fd.amp;
            let nv = N + 2;
            for (r, u) in self.inputs.iter().enumerate().take(ni) {
                let mut v = [zero; 10];
                for i in 0..N {
                    v[i] = b[i][r];
                }
                v[N] = u[0];
                v[N + 1] = u[1];
                let mut acc = 0.0;
                for i in 0..nv {
                    let row = &fd.quad[i * nv..(i + 1) * nv];
                    let vi = v[i];
                    let mut s = zero;
                    for j in i + 1..nv {
                        s += row[j] * v[j];
                    }
                    acc += row[i].re * vi.norm_sqr() + 2.0 * (vi.conj() * s).re;
                }
                total += scale * acc;
                for (k, cnt) in self.counted.iter().enumerate() {
                    if !cnt.varying {
                        continue;
                    }
                    let mut d = fd.d0[k][0] * u[0] + fd.d0[k][1] * u[1];
                    let row = &fd.d1[k * N..(k + 1) * N];
                    for l in 0..N {
                        d += row[l] * v[l];
                    }
                    total += scale * p[cnt.c] * fd.wsq[k] * d.norm_sqr();
                }
            }
        }
        total
    }
}

/// LU factorisation with partial pivoting of a small row-major complex matrix, kept so one
/// factorisation serves several right-hand sides and the adjoint (`Zᴴ μ = g`) solve. A zero
/// pivot yields NaN solutions (the caller's objective becomes NaN, which the optimiser ranks
/// last), never a panic.
struct SmallLu {
    n: usize,
    /// L (unit, below the diagonal) and U (on and above it), row-major, rows permuted.
    lu: Vec<C64>,
    /// Row `i` of the factors is row `perm[i]` of the original matrix.
    perm: Vec<usize>,
}

impl SmallLu {
    fn new(mut a: Vec<C64>, n: usize) -> Self {
        let mut perm: Vec<usize> = (0..n).collect();
        for col in 0..n {
            let mut piv = col;
            let mut best = a[col * n + col].norm_sqr();
            for r in col + 1..n {
                let v = a[r * n + col].norm_sqr();
                if v > best {
                    best = v;
                    piv = r;
                }
            }
            if piv != col {
                for j in 0..n {
                    a.swap(col * n + j, piv * n + j);
                }
                perm.swap(col, piv);
            }
            let inv = C64::new(1.0, 0.0) / a[col * n + col];
            for r in col + 1..n {
                let f = a[r * n + col] * inv;
                a[r * n + col] = f;
                if f.re == 0.0 && f.im == 0.0 {
                    continue;
                }
                for j in col + 1..n {
                    let t = a[col * n + j];
                    a[r * n + j] -= f * t;
                }
            }
        }
        SmallLu { n, lu: a, perm }
    }

    /// `x` with `A x = b`.
    fn solve(&self, b: &[C64]) -> Vec<C64> {
        let n = self.n;
        let mut x: Vec<C64> = self.perm.iter().map(|&i| b[i]).collect();
        for i in 0..n {
            for j in 0..i {
                let t = self.lu[i * n + j] * x[j];
                x[i] -= t;
            }
        }
        for i in (0..n).rev() {
            for j in i + 1..n {
                let t = self.lu[i * n + j] * x[j];
                x[i] -= t;
            }
            x[i] /= self.lu[i * n + i];
        }
        x
    }

    /// `x` with `Aᴴ x = b`: from `P A = L U`, `Aᴴ = Uᴴ Lᴴ P`.
    fn solve_adjoint(&self, b: &[C64]) -> Vec<C64> {
        let n = self.n;
        let mut w = b.to_vec();
        // Uᴴ w = b (lower triangular)
        for i in 0..n {
            for j in 0..i {
                let t = self.lu[j * n + i].conj() * w[j];
                w[i] -= t;
            }
            w[i] /= self.lu[i * n + i].conj();
        }
        // Lᴴ v = w (upper triangular, unit diagonal)
        for i in (0..n).rev() {
            for j in i + 1..n {
                let t = self.lu[j * n + i].conj() * w[j];
                w[i] -= t;
            }
        }
        // x = Pᵀ v
        let mut x = vec![C64::new(0.0, 0.0); n];
        for (i, &pi) in self.perm.iter().enumerate() {
            x[pi] = w[i];
        }
        x
    }
}
