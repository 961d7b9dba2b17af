//! An element's force law: the linear `F = k Δ + c Δ̇` and the nonlinear terms beside it.
//!
//! An element is a line of action (its row `Δ = r·q + s·u` and geometry) plus a [`Law`]:
//! its stiffness and damping parameters (either may be absent) and a list of [`Term`]s, each
//! adding to (or, for a curve, replacing) that force. Every term is stated in the element's
//! own coordinates (its deflection `Δ` and force `F`, positive where a linear spring's `k Δ`
//! is), so the runtime never needs to know which way an element closes: the spec loader
//! turns "compression" and "rebound" into signs. Parameters are indices into the model's
//! parameter vector.

use crate::{Element, ElementKind, ModelDescription, Param, ParamRole};

/// An element's force: `F = k Δ + c Δ̇` plus its nonlinear [`Term`]s.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Law {
    /// Parameter index of the stiffness `k`, if the element has a spring.
    pub k: Option<usize>,
    /// Parameter index of the damping `c`, if the element has a damper.
    pub c: Option<usize>,
    /// Nonlinear terms besides `k Δ + c Δ̇`; empty for a linear element.
    pub terms: Vec<Term>,
}

impl Law {
    /// `F = k Δ + c Δ̇` alone.
    pub fn linear(k: Option<usize>, c: Option<usize>) -> Law {
        Law {
            k,
            c,
            terms: Vec::new(),
        }
    }

    /// Parameter index of the stiffness, if the element has a spring.
    pub fn stiffness(&self) -> Option<usize> {
        self.k
    }

    /// Parameter index of the damping, if the element has a damper.
    pub fn damping(&self) -> Option<usize> {
        self.c
    }

    /// Whether the force is `k Δ + c Δ̇` alone.
    pub fn is_linear(&self) -> bool {
        self.terms.is_empty()
    }

    /// Every parameter the law reads, by index: `k`, `c`, then the terms'.
    pub fn params(&self) -> Vec<usize> {
        let terms = self.terms.iter().flat_map(Term::params);
        self.k.into_iter().chain(self.c).chain(terms).collect()
    }
}

/// A nonlinear term of an element's force.
#[derive(Clone, Debug, PartialEq)]
pub enum Term {
    /// An end-stop (bump or rebound buffer): free travel between `lower` and `upper` (m or
    /// rad of deflection measured from the static equilibrium under gravity, `lower < 0 <
    /// upper`; infinite for a side without a stop), and beyond it, penetration `p`,
    /// `F = (p/p₀)ⁿ (k p₀ + c ṗ)` (Hunt–Crossley: the damping vanishes with the
    /// penetration, so the force is continuous at contact), never pulling, `p₀` =
    /// [`STOP_REFERENCE`]. `k` is the stop's secant stiffness at `p₀` (N/m or N m/rad).
    Stop {
        lower: f64,
        upper: f64,
        /// Parameter index of the stop stiffness.
        k: usize,
        exponent: f64,
        /// Parameter index of the contact damping, if any.
        c: Option<usize>,
    },
    /// Dry friction opposing the deflection rate: `|F| = force` while sliding (with a
    /// Stribeck fall from `static_force` at rest to `force`, `F_k + (F_s − F_k)
    /// exp(−(v/v_s)²)`), any `|F| ≤ static_force` (or `force`) while stuck.
    Friction {
        /// Parameter index of the kinetic (Coulomb) force (N or N m).
        force: usize,
        /// Parameter index of the breakaway force, if it differs from `force`.
        static_force: Option<usize>,
        /// Stribeck velocity (m/s or rad/s); used only with `static_force`.
        stribeck_velocity: f64,
    },
    /// A measured force–deflection curve (replaces `k`): monotone cubic (Fritsch–Carlson)
    /// through the points, linear beyond them with the end slopes. `deflection` strictly
    /// increasing (m or rad from the drawn reference), `force` non-decreasing (N or N m).
    Curve {
        deflection: Vec<f64>,
        force: Vec<f64>,
    },
    /// A measured force–velocity curve (replaces `c`), interpolated as [`Term::Curve`];
    /// no force at rest.
    DamperCurve { velocity: Vec<f64>, force: Vec<f64> },
}

/// The reference penetration `p₀` of a stop's law (1 mm, or 1 mrad): `k` is the stop's
/// secant stiffness there, whatever its exponent.
pub const STOP_REFERENCE: f64 = 1e-3;

impl Term {
    /// The spelling of the term in specs (`stop`, `friction`, `curve`, `damper_curve`).
    pub fn name(&self) -> &'static str {
        match self {
            Term::Stop { .. } => "stop",
            Term::Friction { .. } => "friction",
            Term::Curve { .. } => "curve",
            Term::DamperCurve { .. } => "damper_curve",
        }
    }

    /// The parameters the term reads, by index.
    pub fn params(&self) -> Vec<usize> {
        match self {
            Term::Stop { k, c, .. } => std::iter::once(*k).chain(*c).collect(),
            Term::Friction {
                force,
                static_force,
                ..
            } => std::iter::once(*force).chain(*static_force).collect(),
            Term::Curve { .. } | Term::DamperCurve { .. } => Vec::new(),
        }
    }
}

/// A monotone piecewise-cubic table `y(x)` (Fritsch–Carlson slopes, so it never overshoots
/// the data), linear beyond its ends with the end slopes, with its exact integral.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    x: Vec<f64>,
    y: Vec<f64>,
    /// Slope at each point.
    m: Vec<f64>,
    /// `∫ y` from `x[0]` to each point.
    area: Vec<f64>,
}

impl Table {
    /// The table through `(x, y)`: `x` strictly increasing, `y` non-decreasing, at least two
    /// finite points (the spec loader checks this with the file's location; here a bad table
    /// gives `None`).
    pub fn new(x: &[f64], y: &[f64]) -> Option<Table> {
        let n = x.len();
        let finite = x.iter().chain(y).all(|v| v.is_finite());
        if n < 2 || y.len() != n || !finite {
            return None;
        }
        if x.windows(2).any(|w| w[1] <= w[0]) || y.windows(2).any(|w| w[1] < w[0]) {
            return None;
        }
        let d: Vec<f64> = (0..n - 1)
            .map(|i| (y[i + 1] - y[i]) / (x[i + 1] - x[i]))
            .collect();
        let mut m = vec![0.0; n];
        m[0] = d[0];
        m[n - 1] = d[n - 2];
        for i in 1..n - 1 {
            // Fritsch–Carlson: the weighted harmonic mean of the neighbouring secants (zero
            // where either is flat), which keeps every cubic monotone.
            if d[i - 1] > 0.0 && d[i] > 0.0 {
                let (h0, h1) = (x[i] - x[i - 1], x[i + 1] - x[i]);
                let (w1, w2) = (2.0 * h1 + h0, h1 + 2.0 * h0);
                m[i] = (w1 + w2) / (w1 / d[i - 1] + w2 / d[i]);
            }
        }
        let mut area = vec![0.0; n];
        for i in 0..n - 1 {
            let h = x[i + 1] - x[i];
            area[i + 1] = area[i] + h * (y[i] + y[i + 1]) / 2.0 + h * h * (m[i] - m[i + 1]) / 12.0;
        }
        Some(Table {
            x: x.to_vec(),
            y: y.to_vec(),
            m,
            area,
        })
    }

    /// The segment holding `t` (`None` below the first point, `Some(n − 1)` above the last).
    fn segment(&self, t: f64) -> Option<usize> {
        if t < self.x[0] {
            return None;
        }
        let n = self.x.len();
        Some(self.x.partition_point(|&xi| xi <= t).min(n) - 1)
    }

    /// Value, slope and integral from `x[0]` at `t`.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let n = self.x.len();
        match self.segment(t) {
            None => {
                let dt = t - self.x[0];
                (
                    self.y[0] + self.m[0] * dt,
                    self.m[0],
                    self.y[0] * dt + 0.5 * self.m[0] * dt * dt,
                )
            }
            Some(i) if i == n - 1 => {
                let dt = t - self.x[i];
                (
                    self.y[i] + self.m[i] * dt,
                    self.m[i],
                    self.area[i] + self.y[i] * dt + 0.5 * self.m[i] * dt * dt,
                )
            }
            Some(i) => {
                let h = self.x[i + 1] - self.x[i];
                let s = (t - self.x[i]) / h;
                let (y0, y1, m0, m1) = (self.y[i], self.y[i + 1], self.m[i] * h, self.m[i + 1] * h);
                // Cubic Hermite basis and its integral over [0, s].
                let (s2, s3) = (s * s, s * s * s);
                let v = (2.0 * s3 - 3.0 * s2 + 1.0) * y0
                    + (s3 - 2.0 * s2 + s) * m0
                    + (-2.0 * s3 + 3.0 * s2) * y1
                    + (s3 - s2) * m1;
                let dv = ((6.0 * s2 - 6.0 * s) * y0
                    + (3.0 * s2 - 4.0 * s + 1.0) * m0
                    + (-6.0 * s2 + 6.0 * s) * y1
                    + (3.0 * s2 - 2.0 * s) * m1)
                    / h;
                let s4 = s2 * s2;
                let iv = h
                    * ((s4 / 2.0 - s3 + s) * y0
                        + (s4 / 4.0 - 2.0 * s3 / 3.0 + s2 / 2.0) * m0
                        + (-s4 / 2.0 + s3) * y1
                        + (s4 / 4.0 - s3 / 3.0) * m1);
                (v, dv, self.area[i] + iv)
            }
        }
    }

    /// Value at `t`.
    pub fn value(&self, t: f64) -> f64 {
        self.eval(t).0
    }

    /// The mean value over `[a, b]` (the value at `a` when they coincide): 2-point Gauss on
    /// each piece between the points, exact for the cubics and the linear ends, and free of
    /// the cancellation a difference of integrals from `x[0]` would suffer.
    pub fn mean(&self, a: f64, b: f64) -> f64 {
        if a == b {
            return self.value(a);
        }
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        let g = 0.5 / 3f64.sqrt();
        let mut cuts = vec![lo];
        cuts.extend(self.x.iter().copied().filter(|&x| x > lo && x < hi));
        cuts.push(hi);
        let mut sum = 0.0;
        for w in cuts.windows(2) {
            let (m, h) = (0.5 * (w[0] + w[1]), w[1] - w[0]);
            sum += 0.5 * h * (self.value(m - g * h) + self.value(m + g * h));
        }
        sum / (hi - lo)
    }
}

/// How one nonlinear element enters a linear analysis ([`ModelDescription::tangent`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Linearised {
    pub element: String,
    /// What the linear model keeps of the law, in words.
    pub how: String,
}

impl ModelDescription {
    /// The linear model tangent to the nonlinear laws at element deflections `deflection`
    /// (m, rad; the drawn reference, zero, when `None`), for the frequency-domain analyses:
    /// a curve becomes its slope there (a new stiffness parameter), a damper curve its
    /// slope at rest (a new damping parameter); a stop, which is out of contact at the
    /// static equilibrium its gaps are measured from, adds nothing; friction, which has no
    /// tangent, adds nothing (the element is taken as sliding freely). Returns the linear
    /// description (no laws), its parameter vector (`p` then the tangents) and what was
    /// done to each nonlinear element. A linear model is returned unchanged.
    pub fn tangent(
        &self,
        p: &[f64],
        deflection: Option<&[f64]>,
    ) -> (ModelDescription, Vec<f64>, Vec<Linearised>) {
        let mut d = self.clone();
        let mut params = p.to_vec();
        let mut notes = Vec::new();
        for (ei, e) in d.elements.iter_mut().enumerate() {
            let at = deflection.map_or(0.0, |x| x[ei]);
            let rotational = e.kind == ElementKind::Rotational;
            for law in std::mem::take(&mut e.law.terms) {
                let how = match &law {
                    Term::Curve { deflection, force } => {
                        let slope = Table::new(deflection, force).map_or(0.0, |t| t.eval(at).1);
                        let role = if rotational {
                            ParamRole::RotationalStiffness
                        } else {
                            ParamRole::TranslationalStiffness
                        };
                        e.law.k = Some(push_tangent(&mut d.params, &mut params, e, role, slope));
                        format!("curve: its slope {slope:.6e} {} at {at:e}", role.si_unit())
                    }
                    Term::DamperCurve { velocity, force } => {
                        let slope = Table::new(velocity, force).map_or(0.0, |t| t.eval(0.0).1);
                        let role = if rotational {
                            ParamRole::RotationalDamping
                        } else {
                            ParamRole::TranslationalDamping
                        };
                        e.law.c = Some(push_tangent(&mut d.params, &mut params, e, role, slope));
                        format!(
                            "damper_curve: its slope at rest {slope:.6e} {}",
                            role.si_unit()
                        )
                    }
                    Term::Stop { .. } => {
                        "stop: out of contact at the equilibrium (zero tangent), left out".into()
                    }
                    Term::Friction { .. } => {
                        "friction: no tangent (sliding freely), left out".into()
                    }
                };
                notes.push(Linearised {
                    element: e.name.clone(),
                    how,
                });
            }
        }
        (d, params, notes)
    }
}

/// Append the tangent parameter of element `e` (named after it) and return its index.
fn push_tangent(
    list: &mut Vec<Param>,
    values: &mut Vec<f64>,
    e: &Element,
    role: ParamRole,
    value: f64,
) -> usize {
    let tag = if role.is_stiffness() { "k" } else { "c" };
    let name = format!("{}_tangent_{tag}", e.name);
    list.push(Param {
        field: name
            .to_ascii_lowercase()
            .replace(|c: char| !c.is_ascii_alphanumeric(), "_"),
        name,
        role,
        default: value,
        part: e.part.clone(),
        part_role: e.part_role,
        description: format!("tangent of {}'s law", e.name),
    });
    values.push(value);
    list.len() - 1
}

#[cfg(test)]
mod tests {
    use super::Table;

    /// Simpson's rule on a fine grid: an integral that does not use the table's own.
    fn simpson(t: &Table, a: f64, b: f64) -> f64 {
        let n = 20_000;
        let h = (b - a) / n as f64;
        let mut s = t.value(a) + t.value(b);
        for i in 1..n {
            s += t.value(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    }

    #[test]
    fn the_table_is_monotone_exact_at_its_points_and_integrates_exactly() {
        let x = [-0.02, 0.0, 0.01, 0.02, 0.03, 0.05];
        let y = [-300.0, 0.0, 180.0, 400.0, 400.0, 1900.0];
        let t = Table::new(&x, &y).unwrap();
        for (xi, yi) in x.iter().zip(&y) {
            assert!((t.value(*xi) - yi).abs() < 1e-9);
        }
        // Monotone between the points, flat where the data are (no overshoot at 20-30 mm).
        let mut last = f64::NEG_INFINITY;
        for k in 0..=7000 {
            let v = t.value(-0.02 + k as f64 * 1e-5);
            assert!(v >= last - 1e-12, "monotone at {k}");
            last = v;
        }
        assert!(
            (t.value(0.025) - 400.0).abs() < 1e-9,
            "flat piece stays flat"
        );
        // Linear beyond the ends with the end slopes.
        let s_hi = (1900.0 - 400.0) / 0.02;
        assert!((t.value(0.06) - (1900.0 + s_hi * 0.01)).abs() < 1e-6);
        // The integral and the mean against Simpson's rule.
        for (a, b) in [(-0.03, 0.06), (0.004, 0.017), (0.011, 0.0111)] {
            let want = simpson(&t, a, b);
            let got = t.eval(b).2 - t.eval(a).2;
            assert!(
                (got - want).abs() < 1e-9 * want.abs().max(1e-3),
                "∫ on [{a}, {b}]"
            );
            assert!((t.mean(a, b) * (b - a) - want).abs() < 1e-9 * want.abs().max(1e-3));
        }
    }

    #[test]
    fn bad_tables_are_none() {
        assert!(Table::new(&[0.0], &[0.0]).is_none());
        assert!(Table::new(&[0.0, 0.0], &[0.0, 1.0]).is_none());
        assert!(Table::new(&[0.0, 1.0], &[1.0, 0.0]).is_none());
        assert!(Table::new(&[0.0, f64::NAN], &[0.0, 1.0]).is_none());
        assert!(Table::new(&[0.0, 1.0], &[0.0]).is_none());
    }
}
