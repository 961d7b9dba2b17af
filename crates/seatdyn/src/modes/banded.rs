//! The damped poles of a large banded model without the Schur vectors: the eigenvalues of
//! the state matrix from the QR iteration alone, each pole's shape by inverse iteration on
//! the banded quadratic pencil `Q(λ) = λ²M + λC + K`.
//!
//! On the 600-DOF chain the Schur form with vectors (every QR sweep applied to all of H
//! and to the 1200 × 1200 Z, a memory-bound stream) took 3/4 of `modes`; the eigenvalues
//! alone update only the active window, and a shape then costs one banded LU,
//! `O(n·kl·(kl + ku))`, instead of `O(n²)` per pole for the back substitution and `O(n³)`
//! in all for `Z·Y`. `modes` needs of each shape only its dominant DOF. Every shape is
//! checked by its residual; one failure sends the caller to the dense path.

use super::{dominant, pole, DampedPole};
use crate::frf::banded::{bandwidth, BandLu};
use crate::frf::dot_conj as dot;
use crate::system::{LinearSystem, C64};

/// Relative residual `‖Q(λ)φ‖ / (‖Q(λ)‖ ‖φ‖)` (∞-norms) a shape must reach: a
/// backward-stable eigenvalue is exact for a matrix within `O(Nε‖A‖)`, which moves
/// `Q(λ)φ` by that much relative to `‖Q(λ)‖`; 1e-10 leaves two orders of magnitude above
/// the `2n·ε` the 600-DOF chain reaches (tests).
const RESIDUAL: f64 = 1e-10;

/// The half-bandwidths when the banded route pays: a shape's LU and two solves
/// (`≈ 8 n·kl·(kl + ku + 1)` real flops) at least 12× under the dense route's share per
/// pole (Schur vectors and back-transformation, `≈ 100 n²`), i.e. `kl (kl + ku + 1) ≤ n`.
fn band_if_it_pays(sys: &LinearSystem) -> Option<(usize, usize)> {
    let (kl, ku) = bandwidth(sys);
    (kl * (kl + ku + 1) <= sys.n).then_some((kl, ku))
}

/// ∞-norm (largest row sum of magnitudes) of a square matrix.
fn norm_inf(a: &nalgebra::DMatrix<f64>) -> f64 {
    a.row_iter()
        .map(|r| r.iter().map(|x| x.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// Poles closer than this (relative) are one repeated pole to the shapes: two identical
/// uncoupled subsystems (a left and a right half) give every pole twice, to rounding.
const REPEATED: f64 = 1e-6;

/// `|φᴴx|` of two unit shapes above which `x` is `φ` again (the same start, the same
/// vector: 1 − 1e-15 on twin chains). Two distinct close poles can have shapes that overlap
/// by much more than a half, and each is then its own answer.
const SAME: f64 = 1.0 - 1e-6;

/// The poles as [`super::general_poles`] reports them, or `None` when the model is not
/// banded enough, the QR iteration does not converge or a shape misses [`RESIDUAL`].
pub(super) fn poles(sys: &LinearSystem, a: &nalgebra::DMatrix<f64>) -> Option<Vec<DampedPole>> {
    let band = band_if_it_pays(sys)?;
    let values: Vec<C64> = crate::eig::eigenvalues(a)?
        .into_iter()
        .filter(|l| l.im >= 0.0)
        .collect();
    let norms = (norm_inf(&sys.m), norm_inf(&sys.c), norm_inf(&sys.k));
    let near = |a: C64, b: C64| (a - b).norm() <= REPEATED * a.norm().max(b.norm());
    // The shapes already found of poles that have a twin, which the twin's must differ from.
    let mut twins: Vec<(C64, Vec<C64>)> = Vec::new();
    let mut out = Vec::with_capacity(sys.n);
    for (k, &lam) in values.iter().enumerate() {
        let found: Vec<&[C64]> = twins
            .iter()
            .filter(|(l, _)| near(*l, lam))
            .map(|(_, phi)| phi.as_slice())
            .collect();
        let (phi, _) = shape(sys, band, lam, norms, &found)?;
        let dom = dominant(&sys.m, phi.iter().map(|z| z.norm())).0;
        out.push(pole(lam, Some(dom)));
        if values
            .iter()
            .enumerate()
            .any(|(j, &l)| j != k && near(l, lam))
        {
            twins.push((lam, phi));
        }
    }
    Some(out)
}

/// The shape of pole `lam` (unit 2-norm) and its relative residual, by two steps of
/// inverse iteration from a fixed start with every entry nonzero; `None` if the residual
/// misses [`RESIDUAL`]. `norms` = ∞-norms of M, C, K.
///
/// `found`: unit shapes already given to poles equal to `lam` (a repeated pole). The same
/// start would give the same vector again — the residual cannot see it, any vector of the
/// eigenspace passes — and `modes` would name one body's DOF for both poles of a symmetric
/// seat. So when the result is a found shape again ([`SAME`]), the iteration is run again
/// with the found shapes projected out of the start and of every iterate: in a repeated
/// eigenspace that converges to another eigenvector, which the residual confirms. Where
/// there is none — a defective pole (critical damping; a free mode's double pole at 0) has
/// fewer eigenvectors than its multiplicity — the residual fails and `modes` takes the dense route: slower,
/// never one shape given twice.
pub(super) fn shape(
    sys: &LinearSystem,
    band: (usize, usize),
    lam: C64,
    (nm, nc, nk): (f64, f64, f64),
    found: &[&[C64]],
) -> Option<(Vec<C64>, f64)> {
    let n = sys.n;
    let mut lu = BandLu::quadratic(sys, lam, band);
    if lu.is_singular() {
        // An exactly zero pivot at the computed pole: step off it by a few ulps.
        let nudge = lam + C64::new(1.0, 1.0) * (8.0 * f64::EPSILON * lam.norm().max(1.0));
        lu = BandLu::quadratic(sys, nudge, band);
    }
    // Start: a fixed sequence of magnitude ~1 and varying sign, so that no shape is
    // orthogonal to it by symmetry.
    let start: Vec<C64> = (0..n)
        .map(|i| {
            C64::new(1.0 + ((i * 7919) % 13) as f64 / 13.0, 0.0)
                * if i % 3 == 1 { -1.0 } else { 1.0 }
        })
        .collect();
    let mut x = iterate(&lu, start.clone(), &[], 2)?;
    if found.iter().any(|phi| dot(phi, &x).norm() > SAME) {
        // The start's part in the eigenspace came back as a found shape: start again from
        // the rest of it, and keep the iterates clear of the found shapes. That part starts
        // small, so it takes more steps (2 left a residual of 2e-9 on twin chains).
        x = iterate(&lu, start, found, 4)?;
    }
    let (kl, ku) = band;
    let l2 = lam * lam;
    let mut r_max = 0.0_f64;
    for i in 0..n {
        let mut r = C64::new(0.0, 0.0);
        for j in i.saturating_sub(kl)..(i + ku + 1).min(n) {
            r += (l2 * sys.m[(i, j)] + lam * sys.c[(i, j)] + sys.k[(i, j)]) * x[j];
        }
        r_max = r_max.max(r.norm());
    }
    let x_max = x.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let q_norm = nk + lam.norm() * nc + lam.norm_sqr() * nm;
    let rel = r_max / (q_norm * x_max);
    (rel <= RESIDUAL).then_some((x, rel))
}

/// `steps` steps of inverse iteration from `x` with `lu`, normalised to unit 2-norm, the
/// `found` shapes projected out before and after each step; `None` if a solve fails or
/// nothing is left.
fn iterate(lu: &BandLu, mut x: Vec<C64>, found: &[&[C64]], steps: usize) -> Option<Vec<C64>> {
    // The found shapes of distinct close poles need not be orthogonal: project on an
    // orthonormal basis of their span.
    let basis = orthonormal(found);
    let clear = |x: &mut Vec<C64>| (clear_of(x, &basis) > 0.0).then_some(());
    clear(&mut x)?;
    for _ in 0..steps {
        if !lu.solve(&mut x) {
            return None;
        }
        clear(&mut x)?;
    }
    Some(x)
}

/// An orthonormal basis of the span of `vs` (a vector already in the span of the others,
/// to 1e-8, is left out).
fn orthonormal(vs: &[&[C64]]) -> Vec<Vec<C64>> {
    let mut basis: Vec<Vec<C64>> = Vec::with_capacity(vs.len());
    for v in vs {
        let mut x = v.to_vec();
        if clear_of(&mut x, &basis) > 1e-8 {
            basis.push(x);
        }
    }
    basis
}

/// Project the orthonormal `basis` out of `x` (Gram–Schmidt, twice against rounding) and
/// scale it to unit 2-norm; the norm before scaling (0 when nothing finite is left, `x`
/// then unscaled).
fn clear_of(x: &mut [C64], basis: &[Vec<C64>]) -> f64 {
    for _ in 0..2 {
        for q in basis {
            let c = dot(q, x);
            x.iter_mut().zip(q).for_each(|(z, p)| *z -= c * p);
        }
    }
    let nx = x.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
    if !(nx.is_finite() && nx > 0.0) {
        return 0.0;
    }
    x.iter_mut().for_each(|z| *z /= nx);
    nx
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::LinearSystem;

    /// A chain of `bodies` rigid bodies on bushings (3 DOFs each, half-bandwidth 5), the
    /// translational damping of bushing `odd` doubled: C is not classical.
    fn chain(bodies: usize, odd: usize) -> LinearSystem {
        chains(bodies, odd, 1)
    }

    /// `copies` identical [`chain`]s side by side, each on the ground and not joined to
    /// the others: every pole `copies` times.
    fn chains(bodies: usize, odd: usize, copies: usize) -> LinearSystem {
        let mut part = String::from(
            "part: chain\nrole: occupant\nlength_unit: mm\nparameters:\n  m: {value: 2, unit: kg}\n  I: {value: 0.01, unit: kg*m^2}\n  k: {value: 50000, unit: N/m}\n  c: {value: 100, unit: N*s/m}\n  c_odd: {value: 200, unit: N*s/m}\n  kr: {value: 500, unit: N*m/rad}\n  cr: {value: 1, unit: N*m*s/rad}\nbodies:\n",
        );
        let mut elements = String::from("elements:\n");
        for copy in 0..copies {
            let y = 1000 * copy as i64;
            for i in 0..bodies as i64 {
                part += &format!(
                    "  - {{name: b{copy}_{i}, mass: m, inertia: I, cg: [{}, {y}], points: {{j: [{}, {y}]}}}}\n",
                    100 * i,
                    100 * i - 50
                );
            }
            elements += &format!(
                "  - bushing: {{name: e{copy}_0, at: b{copy}_0.j, to: ground, k: k, c: c, kr: kr, cr: cr}}\n"
            );
            for i in 1..bodies {
                let c = if i == odd { "c_odd" } else { "c" };
                elements += &format!(
                    "  - bushing: {{name: e{copy}_{i}, at: b{copy}_{i}.j, to: b{copy}_{}, k: k, c: {c}, kr: kr, cr: cr}}\n",
                    i - 1
                );
            }
        }
        part += &elements;
        let model = "model: chain\ndescription: chain\nparts:\n  - file: chain-part.yaml\n";
        let read = |p: &std::path::Path| -> std::io::Result<String> {
            Ok(if p.ends_with("chain-part.yaml") {
                part.clone()
            } else {
                model.to_string()
            })
        };
        let m = seatdyn_spec::load_model_with(std::path::Path::new("chain.yaml"), &read).unwrap();
        let d = seatdyn_derive::derive(&m).unwrap().description;
        LinearSystem::new(&d, &d.defaults())
    }

    /// Two identical chains, not joined: every pole twice. Each pair's two shapes are two
    /// eigenvectors (residual), not one twice: one lies mostly in one chain, the other in
    /// the other, so their dominant DOFs are mirror images (the same DOF of the other
    /// chain). From one start, both got the first chain's DOF.
    #[test]
    fn a_repeated_pole_gets_two_shapes_not_one_twice() {
        let sys = chains(30, 11, 2);
        let n = sys.n;
        let half = n / 2;
        let band = band_if_it_pays(&sys).expect("banded");
        let fast = poles(&sys, &sys.state_space().a).expect("the banded route");
        assert_eq!(fast.len(), n);
        let norms = (norm_inf(&sys.m), norm_inf(&sys.c), norm_inf(&sys.k));
        let mut pairs = 0;
        for (i, p) in fast.iter().enumerate() {
            let Some(q) = fast[i + 1..]
                .iter()
                .find(|q| (q.lambda - p.lambda).norm() <= REPEATED * p.lambda.norm())
            else {
                continue;
            };
            pairs += 1;
            let (a, b) = (p.dominant.unwrap(), q.dominant.unwrap());
            assert_ne!(a, b, "{}: one DOF for both poles", p.lambda);
            assert_eq!(a % half, b % half, "{}: DOFs {a} and {b}", p.lambda);
            // Both are eigenvectors of the one pole.
            let (phi, _) = shape(&sys, band, p.lambda, norms, &[]).unwrap();
            assert!(shape(&sys, band, q.lambda, norms, &[&phi]).is_some());
        }
        assert_eq!(pairs, half, "every pole twice");
    }

    /// On a 150-DOF non-classical chain the banded route is taken; every shape, as the
    /// state eigenvector `v = [φ; λφ]`, has the relative residual
    /// `‖A v − λ v‖∞ / (‖A‖∞ ‖v‖∞) ≤ N·ε·16` with N = 2n the state dimension (backward
    /// stable; `A v − λ v = [0; −M⁻¹Q(λ)φ]`; 8·N·ε measured);
    /// and the poles and dominant DOFs agree with the dense path (Schur form with vectors
    /// of the 300 × 300 state matrix, an independent computation of the shapes): poles to
    /// 1e-9 relative plus the shared rounding `10ε s²/|λ|`, and the banded route's dominant
    /// DOF holds, in the dense shape, the largest kinetic-energy share to 1e-6.
    #[test]
    fn banded_shapes_agree_with_the_schur_vectors() {
        let sys = chain(50, 17);
        let n = sys.n;
        assert_eq!(n, 150);
        let band = band_if_it_pays(&sys).expect("a chain is banded");
        let a = sys.state_space().a;
        let norms = (norm_inf(&sys.m), norm_inf(&sys.c), norm_inf(&sys.k));
        let fast = poles(&sys, &a).expect("the banded route");
        assert_eq!(fast.len(), n);
        let (values, x) = crate::eig::schur_eigenvectors(&a).unwrap();
        let s = values.iter().map(|z| z.norm()).fold(0.0, f64::max);
        let minv = sys.m.clone().try_inverse().unwrap();
        let a_norm = a
            .row_iter()
            .map(|r| r.iter().map(|x| x.abs()).sum::<f64>())
            .fold(0.0, f64::max);
        let mut worst_res = 0.0_f64;
        for p in &fast {
            let (phi, _) = shape(&sys, band, p.lambda, norms, &[]).unwrap();
            let l = p.lambda;
            let q: Vec<C64> = (0..n)
                .map(|i| {
                    (0..n)
                        .map(|j| {
                            (l * l * sys.m[(i, j)] + l * sys.c[(i, j)] + sys.k[(i, j)]) * phi[j]
                        })
                        .sum()
                })
                .collect();
            let r = (0..n)
                .map(|i| (0..n).map(|j| q[j] * minv[(i, j)]).sum::<C64>().norm())
                .fold(0.0, f64::max);
            let v_norm = phi.iter().map(|z| z.norm()).fold(0.0, f64::max) * l.norm().max(1.0);
            worst_res = worst_res.max(r / (a_norm * v_norm));
            let (k, d) = values
                .iter()
                .enumerate()
                .map(|(k, v)| (k, (v - p.lambda).norm()))
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .unwrap();
            let bound = 1e-9 * p.lambda.norm() + 10.0 * f64::EPSILON * s * s / p.lambda.norm();
            assert!(d <= bound, "{}: off the dense pole by {d:e}", p.lambda);
            let energy: Vec<f64> = (0..n)
                .map(|i| sys.m[(i, i)] * x[(i, k)].norm_sqr())
                .collect();
            let best = energy.iter().cloned().fold(0.0, f64::max);
            let ours = energy[p.dominant.unwrap()];
            assert!(
                ours >= best * (1.0 - 1e-6),
                "{}: dominant share {ours:e} < {best:e}",
                p.lambda
            );
        }
        assert!(
            worst_res <= 16.0 * (2 * n) as f64 * f64::EPSILON,
            "residual {worst_res:e}"
        );
        assert!(worst_res > 0.0);
    }

    /// A dense coupling (every DOF to every other) is not banded: the route declines.
    #[test]
    fn a_dense_model_declines_the_banded_route() {
        let d = seatdyn_models::case3_21::description();
        let sys = LinearSystem::new(&d, &d.defaults());
        let (kl, ku) = bandwidth(&sys);
        assert!(
            kl * (kl + ku + 1) > sys.n,
            "{}: kl = {kl}, ku = {ku}",
            d.name
        );
        assert!(band_if_it_pays(&sys).is_none());
    }
}
