//! Can the runtime resolve this model at these parameters in double precision?
//!
//! The frequency response solves `(K − ω²M + iωC) q = f`. Three things make that solve
//! meaningless while every number is still finite, and each gets its own diagnosis so the
//! user is told what to change:
//!
//! - a *free mode*: K is singular whatever the values (a body or a group of bodies that
//!   nothing ties to the floor, or a stiffness set to zero) — a topology problem;
//! - *ill-conditioned stiffness or mass*: K is regular for values of ordinary spread but
//!   the given values are so far apart (`K = 1e16` next to `1e4`, a mass of `1e-300`) that
//!   the softest mode is lost in rounding — a value problem, named by the parameters;
//! - *damping beyond resolution*: a damper so strong that the bodies it joins move as one;
//!   the solve then subtracts nearly equal numbers and the power it dissipates (`c ω² |Δ|²`
//!   with `Δ → 0`) is rounding noise amplified by `c`.
//!
//! All tests work on the mass-scaled matrices `D^{-1/2} K D^{-1/2}` and
//! `D^{-1/2} C D^{-1/2}` (`D = diag M`), so they do not depend on units.

use nalgebra::{DMatrix, SymmetricEigen};
use seatdyn_core::sparse::{self, DENSE_DOFS};
use seatdyn_core::{ModelDescription, ParamRole, SoftestMode};

/// A mode whose ω² is below this fraction of the stiffest one is not resolved (rounding
/// leaves a true free mode near 1e-16, a stiff joint next to soft ones stays far above).
pub const STIFFNESS_SPREAD: f64 = 1e-13;

/// Largest accepted `λ_max(C̃) / √λ_max(K̃)`: the strongest damper's rate against the
/// highest natural frequency (about 2ζ of the most damped direction). The thesis models sit
/// at 11–13. Raising one damper of case3-21 towards rigid, the weighted power converges to
/// its rigid-damper limit with rounding error near 1e-9 at a rate of 1.5e9, 1e-4 at 1.5e13
/// and garbage (90 W for 4.8 W) at 1.5e17 (docs/reliability.md); 1e8 keeps a decade of
/// margin below the point where rounding becomes visible.
pub const MAX_DAMPING_RATE: f64 = 1e8;

/// Highest accepted natural frequency (Hz). A seat model's stiffest joint rings at a few
/// hundred hertz; beyond a megahertz the numbers describe something else, and the solvers,
/// which work with ω² and its products, head for overflow (a 1 kg body on 1e210 N/m gave
/// an infinite response).
pub const MAX_NATURAL_HZ: f64 = 1e6;

/// Accepted magnitudes of a non-zero parameter (SI). Wider than any seat, vehicle or body
/// needs by dozens of decades, and narrow enough that the solver's products of two matrix
/// entries (M·K, ω²·M) can neither overflow nor underflow.
pub const PARAM_RANGE: (f64, f64) = (1e-100, 1e100);

/// Why the model at `p` cannot be solved, in the user's words, or `None` if it can.
pub fn ill_posed(desc: &ModelDescription, p: &[f64]) -> Option<String> {
    if desc.is_nonlinear() {
        // Nonlinear laws are judged by their tangent at the reference (a curve's slope).
        let (t, tp, _) = desc.tangent(p, None);
        return ill_posed(&t, &tp);
    }
    if let Some(i) = p
        .iter()
        .position(|v| !(v.is_finite() && (*v == 0.0 || v.is_normal())))
    {
        return Some(format!(
            "parameter `{}` = {:e} is not a representable physical value (it must be finite \
             and either 0 or above 2.2e-308)",
            desc.params[i].name, p[i]
        ));
    }
    let (lo, hi) = PARAM_RANGE;
    if let Some(i) = p
        .iter()
        .position(|v| *v != 0.0 && !(v.abs() >= lo && v.abs() <= hi))
    {
        let q = &desc.params[i];
        return Some(format!(
            "{} `{}` = {:e} {} is outside [{lo:e}, {hi:e}] (or 0), the range the solver \
             resolves without overflow",
            q.role.describe(),
            q.name,
            p[i],
            q.role.si_unit()
        ));
    }
    let Some(Spectrum {
        k_min,
        k_max,
        c_max,
    }) = spectrum(desc, p)
    else {
        return Some(spread_message(desc, p, "the mass-scaled matrices overflow"));
    };
    if !(k_max > 0.0 && k_min > STIFFNESS_SPREAD * k_max) {
        // A free mode stays when every value is replaced by the typical one of its kind;
        // an ill-conditioned one goes away.
        let nominal = nominal(desc, p);
        return match free_mode(desc, &nominal) {
            Some(free) => Some(free),
            None => Some(spread_message(
                desc,
                p,
                &format!(
                    "ill-conditioned: the softest mode's ω² is {:.1e} of the stiffest, below \
                     the {STIFFNESS_SPREAD:e} that double precision resolves",
                    (k_min / k_max).max(0.0)
                ),
            )),
        };
    }
    let f_max = k_max.sqrt() / (2.0 * std::f64::consts::PI);
    if f_max > MAX_NATURAL_HZ {
        let worst = extreme(desc, p, |r| !r.is_damping());
        return Some(format!(
            "the stiffest mode's natural frequency is {f_max:.1e} Hz, above the \
             {MAX_NATURAL_HZ:e} Hz a seat model can mean and the solver can resolve{} — use \
             smaller stiffnesses or larger masses",
            worst
                .map(|w| format!(" (most extreme value: {w})"))
                .unwrap_or_default()
        ));
    }
    let rate = c_max / k_max.sqrt();
    if rate > MAX_DAMPING_RATE {
        let worst = extreme(desc, p, |r| r.is_damping());
        return Some(format!(
            "damping beyond resolution: the strongest damper's rate is {rate:.1e} times the \
             highest natural frequency (at most {MAX_DAMPING_RATE:e}); the bodies it joins \
             move as one and the power it absorbs would be rounding noise{} — model the \
             joint as rigid (merge the bodies) or use a smaller damping",
            worst
                .map(|w| format!(" (largest: {w})"))
                .unwrap_or_default()
        ));
    }
    None
}

/// The extreme eigenvalues the checks compare, of the mass-scaled `K̃` and `C̃`.
struct Spectrum {
    k_min: f64,
    k_max: f64,
    c_max: f64,
}

/// The extremes of `K̃` and `C̃` at `p`, `None` when they are not finite. Up to
/// [`DENSE_DOFS`] DOFs from dense eigen-decompositions; above, from the sparse element rows
/// (power and inverse iteration on a banded factor, `seatdyn_core::sparse`), so a
/// 2000-DOF chain is checked in milliseconds rather than 44 s — unless its band is too wide,
/// when the dense decompositions decide after all.
fn spectrum(desc: &ModelDescription, p: &[f64]) -> Option<Spectrum> {
    let n = desc.n_dof();
    if n > DENSE_DOFS {
        let d: Vec<f64> = desc.mass_diagonal(p).iter().map(|m| m.sqrt()).collect();
        let ks = desc.sparse_stiffness(p).scaled(&d);
        let cs = desc.sparse_damping(p).scaled(&d);
        if !(ks.is_finite() && cs.is_finite()) {
            return None;
        }
        if let Some(k) = sparse::extremes(&ks) {
            return Some(Spectrum {
                k_min: k.min,
                k_max: k.max,
                c_max: sparse::power_iteration(&cs),
            });
        }
    }
    let mats = desc.matrices(p);
    let m = &mats.m;
    let d: Vec<f64> = (0..n).map(|i| m[(i, i)].sqrt()).collect();
    let scale = |a: &DMatrix<f64>| DMatrix::from_fn(n, n, |i, j| a[(i, j)] / d[i] / d[j]);
    let (ks, cs) = (scale(&mats.k), scale(&mats.c));
    if ks.iter().chain(cs.iter()).any(|x| !x.is_finite()) {
        return None;
    }
    let k_eig = SymmetricEigen::new(ks).eigenvalues;
    let c_eig = SymmetricEigen::new(cs).eigenvalues;
    Some(Spectrum {
        k_min: k_eig.iter().cloned().fold(f64::INFINITY, f64::min),
        k_max: k_eig.iter().cloned().fold(0.0_f64, f64::max),
        c_max: c_eig.iter().cloned().fold(0.0_f64, f64::max),
    })
}

/// `p` with every non-zero mass, inertia, stiffness and damping replaced by the median of
/// the non-zero values of its role: the same topology with an ordinary spread (the median,
/// unlike a mean, is not dragged along by the one outlier being diagnosed).
fn nominal(desc: &ModelDescription, p: &[f64]) -> Vec<f64> {
    let mut out = p.to_vec();
    for role in ROLES {
        let idx: Vec<usize> = (0..p.len())
            .filter(|&i| desc.params[i].role == role && p[i] > 0.0)
            .collect();
        if idx.is_empty() {
            continue;
        }
        let mut v: Vec<f64> = idx.iter().map(|&i| p[i]).collect();
        v.sort_by(f64::total_cmp);
        let median = v[(v.len() - 1) / 2];
        for i in idx {
            out[i] = median;
        }
    }
    out
}

const ROLES: [ParamRole; 6] = [
    ParamRole::Mass,
    ParamRole::Inertia,
    ParamRole::TranslationalStiffness,
    ParamRole::TranslationalDamping,
    ParamRole::RotationalStiffness,
    ParamRole::RotationalDamping,
];

/// The parameter (among roles `keep`) furthest, in decades, from the others of its role.
fn extreme(desc: &ModelDescription, p: &[f64], keep: impl Fn(ParamRole) -> bool) -> Option<String> {
    let nominal = nominal(desc, p);
    (0..p.len())
        .filter(|&i| keep(desc.params[i].role) && p[i] > 0.0)
        .map(|i| (i, (p[i] / nominal[i]).log10().abs()))
        .filter(|(_, dec)| dec.is_finite())
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| {
            let q = &desc.params[i];
            format!("{} = {:e} {}", q.name, p[i], q.role.si_unit())
        })
}

fn spread_message(desc: &ModelDescription, p: &[f64], what: &str) -> String {
    let worst = extreme(desc, p, |r| r.is_stiffness() || !r.is_damping());
    format!(
        "singular system: {what}; the value furthest from the others of its kind is {} — \
         bring it within a few decades of the rest",
        worst.unwrap_or_else(|| "none".into())
    )
}

/// Describe a free mode of `K φ = ω² M φ` at parameters `p`, if there is one.
///
/// Works on `M^{-1/2} K M^{-1/2}` so the test is independent of units: a mode whose ω² is
/// below 1e-13 of the stiffest one is free (rounding leaves a true free mode near 1e-16,
/// while a stiff joint next to soft ones stays far above).
pub fn free_mode(desc: &ModelDescription, p: &[f64]) -> Option<String> {
    let mats = desc.matrices(p);
    let mode = SoftestMode::of(desc, &mats.m, &mats.k);
    if mode.omega_sq.iter().any(|x| !x.is_finite()) {
        return Some("singular system: the mass-scaled stiffness matrix is not finite".into());
    }
    let max = mode.omega_sq.iter().cloned().fold(0.0_f64, f64::max);
    if max > 0.0 && mode.min > 1e-13 * max {
        return None;
    }
    Some(format!(
        "singular system: the model has a free (zero-stiffness) mode moving {}; \
         connect those bodies to the rest of the model or to the floor",
        dof_list(&mode.dofs)
    ))
}

/// At most [`LISTED_DOFS`] names, then how many more: a chain of a thousand bodies cut
/// loose near the floor moves every one of them, and a message listing them all would
/// run to pages.
fn dof_list(dofs: &[String]) -> String {
    match dofs.len() {
        n if n <= LISTED_DOFS => dofs.join(", "),
        n => format!(
            "{} and {} more",
            dofs[..LISTED_DOFS].join(", "),
            n - LISTED_DOFS
        ),
    }
}

/// How many DOFs a free-mode message names.
const LISTED_DOFS: usize = 12;
#[cfg(test)]
mod tests {
    #[test]
    fn a_long_dof_list_is_cut_with_the_count() {
        let names: Vec<String> = (0..20).map(|i| format!("z{i}")).collect();
        let s = super::dof_list(&names);
        assert!(
            s.starts_with("z0, z1,") && s.ends_with("z11 and 8 more"),
            "{s}"
        );
        assert_eq!(super::dof_list(&names[..3]), "z0, z1, z2");
    }
}
