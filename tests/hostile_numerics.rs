//! The numerics at the edges (issue #16): where the runtime's answer stops being resolvable,
//! the well-posedness check must refuse; inside, the answer must be right.

use seatdyn::optimize::{minimize, Problem, Settings};
use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, PowerOptions};
use seatdyn_derive::ill_posed;

fn weighted_power(name: &str, param: &str, value: f64) -> f64 {
    let d = seatdyn_models::by_name(name).unwrap();
    let mut p = d.defaults();
    p[d.param_index(param).unwrap()] = value;
    let opts = PowerOptions {
        amplitude: Amplitude::Acceleration(1.0),
        weighted: true,
        ..Default::default()
    };
    absorbed_power(&d, &p, &thesis_grid(), &opts).total()
}

/// A damper made ever stiffer: its power converges to the rigid-damper limit as 1/c. The
/// limit is extrapolated (Richardson, 1/c) from two well-conditioned values; every value
/// the check accepts must agree with it, and the first ones it refuses are those where
/// rounding starts to show.
#[test]
fn rigid_damper_limit() {
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let i = d.param_index("C_v3").unwrap();
    let (p6, p7) = (
        weighted_power("case3-21", "C_v3", 1e6),
        weighted_power("case3-21", "C_v3", 1e7),
    );
    let limit = p7 - (p6 - p7) / 9.0;
    let mut largest_accepted = 0.0;
    for k in 8..=30 {
        let c = 10f64.powi(k);
        let mut p = d.defaults();
        p[i] = c;
        if ill_posed(&d, &p).is_some() {
            break;
        }
        largest_accepted = c;
        let pw = weighted_power("case3-21", "C_v3", c);
        // The 1/c term, scaled from c = 1e7, plus 1e-6 W for the 1/c² terms the
        // extrapolation leaves; rounding must not add more.
        let expected = limit + (p7 - limit) * 1e7 / c;
        assert!(
            (pw - expected).abs() < 1e-6,
            "C_v3 = {c:e}: {pw} W, expected {expected} W"
        );
    }
    assert!(largest_accepted >= 1e9, "{largest_accepted:e}");
    // The values of the issue are refused.
    for c in [1e20, 1e50, 1e308] {
        let mut p = d.defaults();
        p[i] = c;
        let msg = ill_posed(&d, &p).expect("refused");
        let why = if c < 1e100 {
            "damping beyond resolution"
        } else {
            "outside"
        };
        assert!(msg.contains(why) && msg.contains("C_v3"), "{msg}");
    }
}

#[test]
fn shipped_models_are_well_posed_at_their_defaults() {
    for name in seatdyn_models::names() {
        let d = seatdyn_models::by_name(name).unwrap();
        assert_eq!(ill_posed(&d, &d.defaults()), None, "{name}");
    }
}

#[test]
fn free_modes_and_ill_conditioning_are_told_apart() {
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let with = |pairs: &[(&str, f64)]| {
        let mut p = d.defaults();
        for (n, v) in pairs {
            p[d.param_index(n).unwrap()] = *v;
        }
        ill_posed(&d, &p).unwrap_or_default()
    };
    let m = with(&[("K_sv1", 1e16)]);
    assert!(m.contains("ill-conditioned") && m.contains("K_sv1"), "{m}");
    let m = with(&[("m_st", 1e-30)]);
    assert!(m.contains("ill-conditioned") && m.contains("m_st"), "{m}");
    let m = with(&[("m_st", 1e-300)]);
    assert!(
        m.contains("outside") && m.contains("m_st") && !m.contains("free"),
        "{m}"
    );
    let m = with(&[("m_bc", 4.9e-324)]);
    assert!(m.contains("m_bc") && m.contains("representable"), "{m}");
    // Zero stiffness is topology: the seat's fore-aft motion is then free.
    let m = with(&[
        ("K_sh1", 0.0),
        ("K_ch1", 0.0),
        ("K_ch2", 0.0),
        ("K_cv2", 0.0),
    ]);
    assert!(m.contains("free (zero-stiffness) mode moving x_st"), "{m}");
}

/// A bowl with its minimum at 0.3 in every coordinate.
struct Bowl;
impl Problem for Bowl {
    fn dim(&self) -> usize {
        2
    }
    fn bounds(&self) -> (Vec<f64>, Vec<f64>) {
        (vec![0.0; 2], vec![1.0; 2])
    }
    fn eval(&self, y: &[f64]) -> (f64, f64) {
        (y.iter().map(|v| (v - 0.3).powi(2)).sum(), 0.0)
    }
    fn gradient(&self, y: &[f64]) -> Option<Vec<f64>> {
        Some(y.iter().map(|v| 2.0 * (v - 0.3)).collect())
    }
}

/// Populations of 1 and 2 once hung (the mutation cannot draw distinct partners); they
/// are raised to 4 and the run ends.
#[test]
fn tiny_populations_terminate() {
    for population in [1, 2, 3] {
        let s = Settings {
            population,
            max_generations: 20,
            threads: 1,
            ..Default::default()
        };
        let out = minimize(&Bowl, &s, &mut |_, _, _| {});
        assert!(out.evaluations >= 4, "population {population}");
        assert!(
            out.objective < 1e-6,
            "population {population}: {}",
            out.objective
        );
    }
}
