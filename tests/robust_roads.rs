//! Road cases of the robust optimisation: the optimiser's loop excited by the tones that
//! stand for a road spectrum ([`equivalent_tones`], [`PowerEvaluator::set_random_excitation`]),
//! checked against the closed form of a base-excited single mass (Coermann's occupant:
//! m, k, c from model-spec) integrated independently on a fine grid:
//!
//! ```text
//! Δ/z0 = m ω² / (k − m ω² + i c ω),   P = ∫ c ω² |Δ|² S df,   σ_Δ² = ∫ |Δ|² S df
//! ```

use seatdyn::power::{DamperSet, PowerEvaluator, PowerOptions, TravelStatistic};
use seatdyn::road::{RoadClass, RoadPsd};
use seatdyn::spectral_power::{
    equivalent_tones, first_level_points, mean_absorbed_power, Band, Spectrum,
};
use std::f64::consts::PI;

const SPEED: f64 = 60.0 / 3.6;

struct OneMass {
    m: f64,
    k: f64,
    c: f64,
}

impl OneMass {
    /// |Δ|² per unit floor displacement at `f` Hz.
    fn delta_sq(&self, f: f64) -> f64 {
        let w = 2.0 * PI * f;
        let (re, im) = (self.k - self.m * w * w, self.c * w);
        (self.m * w * w).powi(2) / (re * re + im * im)
    }

    /// `∫ g(f) S(f) df` over `band` by Simpson's rule in ln f on `n` (even) intervals.
    fn integral(&self, g: impl Fn(f64) -> f64, s: impl Fn(f64) -> f64, band: Band) -> f64 {
        let n = 200_000;
        let (a, b) = (band.lo.ln(), band.hi.ln());
        let h = (b - a) / n as f64;
        (0..=n)
            .map(|i| {
                let f = (a + h * i as f64).exp();
                let wt = if i == 0 || i == n {
                    1.0
                } else if i % 2 == 1 {
                    4.0
                } else {
                    2.0
                };
                wt * g(f) * s(f) * f
            })
            .sum::<f64>()
            * h
            / 3.0
    }
}

fn coermann() -> (
    seatdyn_core::ModelDescription,
    Vec<f64>,
    Vec<usize>,
    OneMass,
) {
    let d = seatdyn_models::by_name("coermann1-hard").unwrap();
    let p = d.defaults();
    assert_eq!(d.n_dof(), 1);
    let e = &d.elements[0];
    let (ki, ci) = (e.stiffness().unwrap(), e.damping().unwrap());
    let m = d.params[d.bodies[0].mass].default;
    let one = OneMass {
        m,
        k: p[ki],
        c: p[ci],
    };
    (d, p, vec![ki, ci], one)
}

fn opts() -> PowerOptions {
    PowerOptions {
        weighted: false,
        dampers: DamperSet::All,
        axis_scale: [0.0, 1.0],
        ..Default::default()
    }
}

#[test]
fn road_tones_give_the_mean_power_and_three_sigma_travel_of_the_closed_form() {
    let (d, p, varying, one) = coermann();
    let road = RoadPsd::class(RoadClass::C);
    let s = |f: f64| road.temporal(f, SPEED);
    // The PSD is zero outside its support: the band stops there (as the CLI's road cases
    // do), so the rule meets no jump.
    let (lo, hi) = road.temporal_support(SPEED);
    assert!((hi - 2.83 * SPEED).abs() < 1e-9 && lo < 0.5);
    let band = Band::new(0.5, hi.min(80.0)).unwrap();
    let tones = equivalent_tones(s, band, first_level_points(band));
    let freqs: Vec<f64> = tones.iter().map(|t| t.0).collect();
    let amps: Vec<f64> = tones.iter().map(|t| t.1).collect();
    let mut ev = PowerEvaluator::new(&d, &p, &varying, &freqs, &opts());
    assert_eq!(ev.travel_statistic(), TravelStatistic::Peak);
    ev.set_random_excitation(&amps);
    assert_eq!(ev.travel_statistic(), TravelStatistic::ThreeSigma);

    // Several seats, not only the defaults.
    for (fk, fc) in [(1.0, 1.0), (0.4, 2.5), (3.0, 0.3)] {
        let sys = OneMass {
            k: one.k * fk,
            c: one.c * fc,
            ..one
        };
        let vals = [sys.k, sys.c];
        // The tone sum: ½ c ω² |Δ|² A² with A² = 2 S Δf is the trapezoid rule itself.
        let tone_sum: f64 = tones
            .iter()
            .map(|&(f, a)| 0.5 * sys.c * (2.0 * PI * f).powi(2) * sys.delta_sq(f) * a * a)
            .sum();
        let e = ev.evaluate(&vals);
        assert!(
            (e.power - tone_sum).abs() <= 1e-12 * tone_sum,
            "{} vs {tone_sum}",
            e.power
        );
        assert_eq!(ev.total(&vals).to_bits(), e.power.to_bits());
        assert_eq!(
            ev.evaluate_fast(&vals),
            e,
            "the fast path falls back exactly"
        );

        // Against the integral on a fine independent grid: the first-level rule is within
        // 0.2 % of it, and the converged mean power (asked over 0.5–80 Hz, integrated over
        // the support's overlap) within 1e-5.
        let exact_p = sys.integral(
            |f| sys.c * (2.0 * PI * f).powi(2) * sys.delta_sq(f),
            s,
            band,
        );
        assert!(
            (e.power / exact_p - 1.0).abs() < 2e-3,
            "{} vs {exact_p}",
            e.power
        );
        let mut q = p.clone();
        q[varying[0]] = sys.k;
        q[varying[1]] = sys.c;
        let sp = Spectrum::displacement(|_| 0.0, s, "road C").with_support(lo, hi);
        let wide = Band::new(0.5, 80.0).unwrap();
        assert_eq!(sp.clip(wide).unwrap(), band);
        let converged = mean_absorbed_power(&d, &q, &sp, wide, &opts(), 1e-6).unwrap();
        assert!((converged.total_w / exact_p - 1.0).abs() < 1e-5);

        // Travel: 3σ of Δ, not the largest tone.
        let sigma = sys.integral(|f| sys.delta_sq(f), s, band).sqrt();
        let t = e.peak_travel[0];
        assert!(
            (t / (3.0 * sigma) - 1.0).abs() < 2e-3,
            "{t} vs 3σ = {}",
            3.0 * sigma
        );
    }
}

#[test]
fn tones_carry_the_spectrum_variance() {
    // Σ A²/2 is the trapezoid rule of ∫ S df; RoadPsd integrates its power laws exactly.
    let road = RoadPsd::class(RoadClass::D);
    let band = Band::new(0.5, 80.0).unwrap();
    let tones = equivalent_tones(|f| road.temporal(f, SPEED), band, 4001);
    let var: f64 = tones.iter().map(|t| 0.5 * t.1 * t.1).sum();
    let exact = road.temporal_integral(band.lo, band.hi, SPEED);
    assert!((var / exact - 1.0).abs() < 1e-5, "{var} vs {exact}");
    assert!(tones.iter().all(|t| t.1.is_finite() && t.1 >= 0.0));
    assert_eq!(tones.len(), 4001);
    assert!((tones[0].0 - 0.5).abs() < 1e-12 && (tones[4000].0 - 80.0).abs() < 1e-9);
}
