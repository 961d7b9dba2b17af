//! Transfer functions of one floor input to one output: poles, transmission zeros and gain,
//! `H(s) = k ∏(s − z) / ∏(s − p)` in SI units (thesis §3.2 used MATLAB's `ss2tf`).
//!
//! The floor displacement `u` (x0 or z0) enters `M q̈ + C q̇ + K q = f_k u + f_v u̇` with its
//! rate. The single-input realization takes the state `x = [q; q̇ − M⁻¹ f_v u]`, so that
//! `B` has no derivative term:
//!
//! ```text
//! A = [[0, I], [−M⁻¹K, −M⁻¹C]],   B = [[M⁻¹ f_v], [M⁻¹ (f_k − C M⁻¹ f_v)]]
//! ```
//!
//! and the output is a displacement `y = r·q + d u` (a DOF, or a site's x or z). The poles
//! are the eigenvalues of `A`. The zeros are those of the Rosenbrock system pencil
//! `[[A − sI, B], [C, D]]`, not roots of a numerator polynomial (which are ill-conditioned at
//! 40 states): the single-input single-output case of the Emami-Naeini & Van Dooren (1982)
//! reduction. While `D = 0`, a Householder reflection turns `C` into `[0 … 0 γ]`; the last
//! state is then fixed by the output row, and deleting that row and column leaves the
//! pencil of `(A₁₁, b₁, A₂₁, b₂)` with the same zeros and one state fewer (its gain is the
//! old one over `γ`). Once `D ≠ 0`, the pencil is regular with an invertible corner and its
//! zeros are the eigenvalues of `A − B D⁻¹ C`. The gain is `γ₁ ⋯ γᵣ D`, the Markov
//! parameter of the relative degree `r`.

use crate::system::{LinearSystem, C64};
use nalgebra::{DMatrix, DVector};
use seatdyn_core::{ModelDescription, SiteTag};

/// `H(s) = gain · ∏(s − zeros) / ∏(s − poles)`.
///
/// The gain is a product of one factor per order of relative degree and can leave the
/// range of `f64` on a long chain (a 60-mass chain: about 1e360) while the poles and zeros
/// are well conditioned, so it is kept as a sign and a base-10 logarithm.
#[derive(Clone, Debug, PartialEq)]
pub struct TransferFunction {
    /// Eigenvalues of `A` (rad/s), conjugate pairs adjacent, by modulus.
    pub poles: Vec<C64>,
    /// Transmission zeros (rad/s), conjugate pairs adjacent, by modulus; empty when
    /// the gain is 0 (the response is identically zero).
    pub zeros: Vec<C64>,
    pub gain: Gain,
}

impl TransferFunction {
    /// `H(s)` from the factored form, summed in logarithms so that a gain or a product
    /// beyond double precision still gives the representable value of `H`.
    pub fn eval(&self, s: C64) -> C64 {
        let Some(log10_k) = self.gain.log10() else {
            return C64::new(0.0, 0.0);
        };
        // A zero and a pole exactly at `s` cancel (a pure feedthrough's zeros are its
        // poles, computed by the same eigen-solve: ln 0 − ln 0 would be NaN); one left over
        // makes H zero or infinite there.
        let at_s = |r: &&C64| s - **r == C64::new(0.0, 0.0);
        let (zs, ps) = (
            self.zeros.iter().filter(at_s).count(),
            self.poles.iter().filter(at_s).count(),
        );
        if zs > ps {
            return C64::new(0.0, 0.0);
        }
        if ps > zs {
            return C64::new(f64::INFINITY, 0.0);
        }
        let num: C64 = self
            .zeros
            .iter()
            .filter(|r| !at_s(r))
            .map(|z| (s - z).ln())
            .sum();
        let den: C64 = self
            .poles
            .iter()
            .filter(|r| !at_s(r))
            .map(|p| (s - p).ln())
            .sum();
        let ln_k = log10_k * std::f64::consts::LN_10;
        (num - den + ln_k).exp() * self.gain.sign()
    }

    /// Numerator coefficients, highest power first: `gain · poly(zeros)`; `None` when a
    /// coefficient is beyond double precision.
    pub fn numerator(&self) -> Option<Vec<f64>> {
        let c: Vec<f64> = poly(&self.zeros)
            .into_iter()
            .map(|c| c * self.gain.value())
            .collect();
        (self.gain.representable() && c.iter().all(|x| x.is_finite())).then_some(c)
    }

    /// Denominator coefficients, highest power first (monic): `poly(poles)`; `None` when
    /// a coefficient is beyond double precision.
    pub fn denominator(&self) -> Option<Vec<f64>> {
        let c = poly(&self.poles);
        c.iter().all(|x| x.is_finite()).then_some(c)
    }
}

/// Coefficients of `∏(s − r)`, highest power first; real when the roots come in
/// conjugate pairs (the imaginary rounding residue is dropped).
pub fn poly(roots: &[C64]) -> Vec<f64> {
    let mut c = vec![C64::new(1.0, 0.0)];
    for r in roots {
        let mut next = vec![C64::new(0.0, 0.0); c.len() + 1];
        for (i, ci) in c.iter().enumerate() {
            next[i] += ci;
            next[i + 1] -= ci * r;
        }
        c = next;
    }
    c.into_iter().map(|z| z.re).collect()
}

/// One displacement output over the DOFs: `y = row·q + feedthrough[input] · u`.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputRow {
    pub row: DVector<f64>,
    /// Direct part per input of the model (one entry per [`ModelDescription::inputs`]): a
    /// site on a ground moves with the inputs that move that ground, and with no other.
    pub feedthrough: Vec<f64>,
}

impl OutputRow {
    /// The direct part of input `j` (0 when the output does not rest on what `j` moves).
    pub fn feedthrough_of(&self, j: usize) -> f64 {
        self.feedthrough.get(j).copied().unwrap_or(0.0)
    }
}

/// How a site on a ground moves along `axis` per unit of each input: the derivation's
/// `input_x`/`input_z` for a ground named inputs move, the unit vector of `x0`/`z0` for the
/// default ground of a model that declares no inputs.
fn ground_feedthrough(desc: &ModelDescription, site: &seatdyn_core::Site, axis: usize) -> Vec<f64> {
    let r = if axis == 0 {
        &site.input_x
    } else {
        &site.input_z
    };
    if !r.is_empty() {
        return r.clone();
    }
    (0..desc.inputs.len())
        .map(|j| {
            let u = &desc.inputs[j];
            let rigid =
                u.kind == seatdyn_core::InputKind::Displacement && u.body == seatdyn_core::GROUND;
            if rigid {
                u.axis[axis]
            } else {
                0.0
            }
        })
        .collect()
}

/// The output a name means: a DOF name, or `SITE.x` / `SITE.z` for a tagged site
/// (`seat_pan.z`, `head.x`), or `POINT.x` / `POINT.z` for a named point (`head.cg.z`).
pub fn output_row(desc: &ModelDescription, name: &str) -> crate::error::Result<OutputRow> {
    let n = desc.n_dof();
    if let Some(i) = desc.dof_index(name) {
        let mut row = DVector::zeros(n);
        row[i] = 1.0;
        return Ok(OutputRow {
            row,
            feedthrough: Vec::new(),
        });
    }
    let dense = |sparse: &[(usize, f64)]| {
        let mut row = DVector::zeros(n);
        for &(i, k) in sparse {
            row[i] += k;
        }
        row
    };
    if let Some((base, axis)) = name.rsplit_once('.') {
        let axis = match axis {
            "x" => Some(0),
            "z" => Some(1),
            _ => None,
        };
        if let Some(a) = axis {
            if let Some(site) = SiteTag::from_name(base).and_then(|t| desc.site(t)) {
                let feedthrough = if site.on_ground() {
                    ground_feedthrough(desc, site, a)
                } else {
                    Vec::new()
                };
                let sparse = if a == 0 { &site.x_row } else { &site.z_row };
                return Ok(OutputRow {
                    row: dense(sparse),
                    feedthrough,
                });
            }
            if let Some(p) = desc.point(base) {
                let sparse = if a == 0 { &p.x_row } else { &p.z_row };
                return Ok(OutputRow {
                    row: dense(sparse),
                    feedthrough: Vec::new(),
                });
            }
        }
    }
    let dofs: Vec<&str> = desc.dofs.iter().map(|d| d.name.as_str()).collect();
    let sites: Vec<String> = desc
        .sites
        .iter()
        .map(|s| format!("{}.x, {}.z", s.tag.name(), s.tag.name()))
        .collect();
    Err(crate::error::Error::Invalid(format!(
        "model `{}` has no output `{name}`: use a DOF ({}){}",
        desc.name,
        dofs.join(", "),
        if sites.is_empty() {
            String::new()
        } else {
            format!(", a site ({})", sites.join(", "))
        }
    )))
}

/// The single-input realization `(A, b)` of floor input `input` (0 = x0, 1 = z0).
pub fn realization(sys: &LinearSystem, input: usize) -> Option<(DMatrix<f64>, DVector<f64>)> {
    let n = sys.n;
    let minv = sys.m.clone().try_inverse()?;
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).fill_with_identity();
    a.view_mut((n, 0), (n, n)).copy_from(&(-&minv * &sys.k));
    a.view_mut((n, n), (n, n)).copy_from(&(-&minv * &sys.c));
    let fk = sys.fk.column(input).into_owned();
    let fv = sys.fc.column(input).into_owned();
    let top = &minv * &fv;
    let bottom = &minv * (fk - &sys.c * &top);
    let mut b = DVector::zeros(2 * n);
    b.rows_mut(0, n).copy_from(&top);
    b.rows_mut(n, n).copy_from(&bottom);
    Some((a, b))
}

/// Relative size below which a computed `C B` (or a reduced output row) counts as zero:
/// well above the rounding of the orthogonal steps, well below any physical coupling.
pub const RANK_TOL: f64 = 1e-10;

/// A gain `mantissa · 2^exp2`: a product of many factors that need not fit in one `f64`
/// (a 60-mass chain's is about 1e360). Each factor is multiplied in exactly as `f64`
/// would, and the binary exponent is moved out, so a representable gain keeps its bits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gain {
    /// 0, or `1 ≤ |mantissa| < 2`.
    pub mantissa: f64,
    pub exp2: i64,
}

impl Gain {
    pub const ONE: Gain = Gain {
        mantissa: 1.0,
        exp2: 0,
    };
    pub const ZERO: Gain = Gain {
        mantissa: 0.0,
        exp2: 0,
    };

    /// `self · f`; `f` finite.
    pub fn times(self, f: f64) -> Gain {
        let m = self.mantissa * f;
        if m == 0.0 || !m.is_finite() {
            return Gain {
                mantissa: if m == 0.0 { 0.0 } else { m },
                exp2: 0,
            };
        }
        let e = m.abs().log2().floor() as i64;
        let mut g = Gain {
            mantissa: m * pow2(-e / 2) * pow2(-(e - e / 2)),
            exp2: self.exp2 + e,
        };
        // log2's rounding near a power of two: bring the mantissa into [1, 2).
        while g.mantissa.abs() >= 2.0 {
            g.mantissa /= 2.0;
            g.exp2 += 1;
        }
        while g.mantissa.abs() < 1.0 {
            g.mantissa *= 2.0;
            g.exp2 -= 1;
        }
        g
    }

    /// The gain as one `f64`: infinite or 0 when it is beyond double precision.
    pub fn value(self) -> f64 {
        let mut v = self.mantissa;
        let mut e = self.exp2;
        while e != 0 && v.is_finite() && v != 0.0 {
            let step = e.clamp(-1000, 1000);
            v *= pow2(step);
            e -= step;
        }
        v
    }

    /// Whether [`Self::value`] is the gain, not its overflow or underflow.
    pub fn representable(self) -> bool {
        let v = self.value();
        self.mantissa == 0.0 || (v.is_finite() && v.abs() >= f64::MIN_POSITIVE)
    }

    /// Sign: 1, −1, or 0 for a response that is identically zero.
    pub fn sign(self) -> f64 {
        if self.mantissa == 0.0 {
            0.0
        } else {
            self.mantissa.signum()
        }
    }

    /// `log10 |gain|`; `None` for a zero gain.
    pub fn log10(self) -> Option<f64> {
        (self.mantissa != 0.0)
            .then(|| self.mantissa.abs().log10() + self.exp2 as f64 * std::f64::consts::LOG10_2)
    }

    /// `|gain|` as `m · 10^e` with `1 ≤ m < 10`, for printing a gain beyond `f64`.
    pub fn decimal(self) -> (f64, i64) {
        match self.log10() {
            None => (0.0, 0),
            Some(l) => {
                let e = l.floor();
                (10f64.powf(l - e), e as i64)
            }
        }
    }
}

/// `2^e` exactly, for `-1022 ≤ e ≤ 1023`.
fn pow2(e: i64) -> f64 {
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// Transmission zeros and gain of the single-input single-output system `(A, b, c, d)`
/// by the orthogonal reduction of the module docs. `None` when the Schur iteration fails.
pub fn zeros_and_gain(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    c: &DVector<f64>,
    d: f64,
) -> Option<(Vec<C64>, Gain)> {
    let (mut a, mut b, mut c, mut d) = (a.clone(), b.clone(), c.clone(), d);
    let mut gain = Gain::ONE;
    let mut first = true;
    loop {
        let n = a.nrows();
        let d_zero = if first {
            d == 0.0
        } else {
            d.abs() <= RANK_TOL * (b.norm() + d.abs())
        };
        if !d_zero {
            // Regular pencil with invertible D: zeros are the eigenvalues of A − b c / d.
            let zeros = if n == 0 {
                Vec::new()
            } else {
                crate::eig::eigenvalues(&(&a - &b * c.transpose() / d))?
            };
            return Some((zeros, gain.times(d)));
        }
        let c_zero = if first {
            c.iter().all(|&x| x == 0.0)
        } else {
            c.norm() <= RANK_TOL * a.norm().max(f64::MIN_POSITIVE)
        };
        if n == 0 || c_zero {
            return Some((Vec::new(), Gain::ZERO));
        }
        // Householder reflection H (symmetric, orthogonal) with H cᵀ = γ e_n.
        let gamma = -c[n - 1].signum() * c.norm();
        let mut w = c.clone();
        w[n - 1] -= gamma;
        let h = DMatrix::identity(n, n) - &w * w.transpose() * (2.0 / w.norm_squared());
        let at = &h * &a * &h;
        let bt = &h * &b;
        gain = gain.times(gamma);
        // The last state is the output over γ: delete its row of the pencil and column.
        let m = n - 1;
        c = DVector::from_iterator(m, at.view((m, 0), (1, m)).iter().copied());
        d = bt[m];
        a = at.view((0, 0), (m, m)).into_owned();
        b = bt.rows(0, m).into_owned();
        first = false;
    }
}

/// Whether any DOF `out` reads is coupled, through the nonzero entries of `M`, `C`, `K`, to
/// a DOF the input drives. When none is (a vertical DOF of a model whose fore-aft and
/// vertical motions are uncoupled, under x0), the response is identically zero, which no
/// rounding-based rank decision can tell reliably.
pub fn structurally_coupled(sys: &LinearSystem, input: usize, out: &OutputRow) -> bool {
    let n = sys.n;
    let mut reached: Vec<bool> = (0..n)
        .map(|i| sys.fk[(i, input)] != 0.0 || sys.fc[(i, input)] != 0.0)
        .collect();
    let mut stack: Vec<usize> = (0..n).filter(|&i| reached[i]).collect();
    while let Some(i) = stack.pop() {
        for j in 0..n {
            let linked = sys.m[(i, j)] != 0.0 || sys.c[(i, j)] != 0.0 || sys.k[(i, j)] != 0.0;
            if linked && !reached[j] {
                reached[j] = true;
                stack.push(j);
            }
        }
    }
    (0..n).any(|i| reached[i] && out.row[i] != 0.0)
}

/// Poles, zeros and gain of floor input `input` (0 = x0, 1 = z0) to `out`.
pub fn transfer_function(
    sys: &LinearSystem,
    input: usize,
    out: &OutputRow,
) -> crate::error::Result<TransferFunction> {
    let fail = |what: &str| crate::Error::Numerical(format!("transfer function: {what}"));
    let (mut a, mut b) =
        realization(sys, input).ok_or_else(|| fail("the mass matrix is singular"))?;
    let n = sys.n;
    // State scaling x = diag(I, ω₀ I) x̃ with ω₀ = √‖M⁻¹K‖ (same poles and zeros): the
    // blocks of A then have like sizes, and the rounding of the reduction, which is
    // relative to ‖A‖, shrinks (by about ω₀ for these models).
    let w0 = a.view((n, 0), (n, n)).norm().sqrt();
    if w0.is_finite() && w0 > 0.0 {
        a.view_mut((0, n), (n, n)).scale_mut(w0);
        a.view_mut((n, 0), (n, n)).scale_mut(1.0 / w0);
        b.rows_mut(n, n).scale_mut(1.0 / w0);
    }
    let mut c = DVector::zeros(2 * n);
    c.rows_mut(0, n).copy_from(&out.row);
    let poles =
        crate::eig::eigenvalues(&a).ok_or_else(|| fail("the eigenvalues of A did not converge"))?;
    let d = out.feedthrough_of(input);
    let (zeros, gain) = if d == 0.0 && !structurally_coupled(sys, input, out) {
        (Vec::new(), Gain::ZERO)
    } else {
        zeros_and_gain(&a, &b, &c, d)
            .ok_or_else(|| fail("the eigenvalues of the reduced pencil did not converge"))?
    };
    if !gain.mantissa.is_finite() || poles.iter().chain(&zeros).any(|z| !z.is_finite()) {
        return Err(fail("not finite for these parameters"));
    }
    Ok(TransferFunction { poles, zeros, gain })
}

/// [`transfer_function`] of a model at parameters `p`, output named as in [`output_row`].
pub fn of_model(
    desc: &ModelDescription,
    p: &[f64],
    input: &str,
    output: &str,
) -> crate::error::Result<TransferFunction> {
    let (desc, j) = input_view(desc, input)?;
    let out = output_row(&desc, output)?;
    transfer_function(&LinearSystem::new(&desc, p), j, &out)
}

/// The model as input `name` drives it, and that input's column: one of the model's
/// inputs as declared, or `x0` / `z0` on the rigid view ([`ModelDescription::rigid_axes`]),
/// as [`crate::frf::Input::named`] reads them.
pub fn input_view(
    desc: &ModelDescription,
    name: &str,
) -> crate::error::Result<(ModelDescription, usize)> {
    match (desc.input_index(name), name) {
        (Some(j), _) => Ok((desc.clone(), j)),
        (None, "x0") => Ok((desc.rigid_axes(), 0)),
        (None, "z0") => Ok((desc.rigid_axes(), 1)),
        (None, _) => Err(crate::frf::unknown_input(desc, name)),
    }
}
