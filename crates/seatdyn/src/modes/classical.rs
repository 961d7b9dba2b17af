//! Damped poles of a classically damped system from its undamped modes.
//!
//! When the mass-normalised undamped modes Φ also diagonalise C (Caughey & O'Kelly:
//! `C M⁻¹ K = K M⁻¹ C`), the quadratic eigenproblem `(λ²M + λC + K) φ = 0` separates into
//! one scalar equation per mode, `λ² + c̃_ii λ + ω_i² = 0` with `c̃ = Φᵀ C Φ`, and the mode
//! shape is the eigenvector. This costs two n×n products on top of the symmetric
//! eigen-decomposition that `modes` computes anyway, instead of the dense Schur form of the
//! 2n state matrix (≈ 25× the flops). Whether C is classical is decided from the computed
//! `c̃`, never assumed: repeated ω make Φ non-unique (any basis of the eigenspace), and a
//! basis that does not diagonalise C sends the caller to the general path.

use super::{dominant, DampedPole, UndampedMode};
use crate::system::{LinearSystem, C64};
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// Off-diagonal `c̃_ij` within this fraction of `√(c̃_ii c̃_jj)` count as zero: dropping
/// them moves a pole by second order in it (well-separated modes, far below 1e-12
/// relative) or, for nearly coincident ω, by at most about this fraction of the modal
/// damping, 1e-9 relative to `Re λ`.
const RELATIVE_COUPLING: f64 = 1e-9;

/// The damped poles (upper half-plane and real ones, as `modes` reports them) when the
/// undamped modes diagonalise C, else `None` (non-classical damping, or a basis of a
/// repeated eigenspace that does not diagonalise it).
///
/// Acceptance of `c̃_ij` (i ≠ j):
/// `|c̃_ij| ≤ RELATIVE_COUPLING·√(c̃_ii c̃_jj) + 4nε·c̃_max`, the second term the rounding of
/// the two length-n products and of Φ itself: a backward-stable symmetric eigensolver
/// gives modes that are orthonormal and diagonalise `M^{-1/2} K M^{-1/2}` to `O(nε)` of
/// its norm, so even exactly classical `C = αK` yields off-diagonals of `nε·‖C̃‖` (not of
/// `√(c̃_ii c̃_jj)`, which is far smaller for the lowest modes). A coupling of that size is
/// a perturbation of C within the backward error of the dense Schur path itself
/// (`O(nε‖A‖)`), so the poles are as accurate as the general path's.
pub(super) fn classical_poles(
    sys: &LinearSystem,
    undamped: &[UndampedMode],
) -> Option<Vec<DampedPole>> {
    let n = sys.n;
    if undamped.len() != n || n == 0 {
        return None;
    }
    let phi = DMatrix::from_fn(n, n, |i, k| undamped[k].shape[i]);
    let ct = phi.transpose() * (&sys.c * &phi);
    if !is_diagonal_within_rounding(&ct) {
        return None;
    }
    let mut poles = Vec::with_capacity(n);
    for (k, mode) in undamped.iter().enumerate() {
        let w = 2.0 * PI * mode.freq_hz;
        let dom = Some(dominant(&sys.m, mode.shape.iter().map(|x| x.abs())).0);
        for lam in modal_roots(ct[(k, k)], w * w) {
            if lam.im < 0.0 {
                continue;
            }
            let wn = lam.norm();
            poles.push(DampedPole {
                lambda: lam,
                freq_hz: wn / (2.0 * PI),
                damped_hz: lam.im / (2.0 * PI),
                zeta: if wn > 0.0 { -lam.re / wn } else { 0.0 },
                real: lam.im == 0.0,
                dominant: dom,
            });
        }
    }
    Some(poles)
}

/// The acceptance test of [`classical_poles`] on `c̃ = Φᵀ C Φ`.
fn is_diagonal_within_rounding(ct: &DMatrix<f64>) -> bool {
    let n = ct.nrows();
    let diag: Vec<f64> = (0..n).map(|i| ct[(i, i)]).collect();
    if diag.iter().any(|d| !(d.is_finite() && *d >= 0.0)) {
        // Negative modal damping: not a physical classical C; let the general path judge.
        return false;
    }
    let cmax = diag.iter().fold(0.0_f64, |a, &d| a.max(d));
    let rounding = 4.0 * n as f64 * f64::EPSILON * cmax;
    (0..n).all(|j| {
        (0..n).all(|i| {
            i == j || ct[(i, j)].abs() <= RELATIVE_COUPLING * (diag[i] * diag[j]).sqrt() + rounding
        })
    })
}

/// Both roots of `λ² + b λ + c = 0` (`b = 2ζω ≥ 0`, `c = ω² ≥ 0`): the conjugate pair when
/// underdamped, else two real roots, the one of larger modulus `q = −(b + √(b² − 4c))/2`
/// without cancellation and the other as `c / q` (Vieta), which keeps the slow root of a
/// heavily overdamped mode (`≈ −ω/(2ζ)`) to full relative precision where `(−b + √…)/2`
/// would lose it.
pub(crate) fn modal_roots(b: f64, c: f64) -> [C64; 2] {
    let disc = b * b - 4.0 * c;
    if disc < 0.0 {
        let re = -0.5 * b;
        let im = 0.5 * (-disc).sqrt();
        return [C64::new(re, im), C64::new(re, -im)];
    }
    let q = -0.5 * (b + disc.sqrt());
    let other = if q != 0.0 { c / q } else { 0.0 };
    [C64::new(q, 0.0), C64::new(other, 0.0)]
}

#[cfg(test)]
mod tests {
    use super::modal_roots;

    /// Vieta and the series of the slow root: for ζ = 10⁴ the slow root is
    /// `−ω(ζ − √(ζ² − 1)) = −ω/(2ζ)·(1 + 1/(4ζ²) + …)`.
    #[test]
    fn overdamped_roots_keep_the_slow_one() {
        let (w, zeta) = (3.0_f64, 1e4_f64);
        let [fast, slow] = modal_roots(2.0 * zeta * w, w * w);
        assert_eq!(fast.im, 0.0);
        assert_eq!(slow.im, 0.0);
        let series = -w / (2.0 * zeta) * (1.0 + 1.0 / (4.0 * zeta * zeta));
        assert!(((slow.re - series) / series).abs() < 1e-15, "{slow}");
        assert!(((fast.re * slow.re - w * w) / (w * w)).abs() < 1e-15);
        assert!(((fast.re + slow.re + 2.0 * zeta * w) / (2.0 * zeta * w)).abs() < 1e-15);
    }

    #[test]
    fn underdamped_roots_are_a_conjugate_pair() {
        let (w, zeta) = (10.0_f64, 0.05_f64);
        let [a, b] = modal_roots(2.0 * zeta * w, w * w);
        assert_eq!(a, b.conj());
        assert!((a.norm() - w).abs() < 1e-13 * w);
        assert!((-a.re / a.norm() - zeta).abs() < 1e-15);
    }
}
