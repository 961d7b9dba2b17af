//! End-to-end ISO 2631-1 evaluation through the public APIs: ISO 8608 road input, digital
//! weighting, clause 6 metrics, and the clause 7/8, Annex B/C and Directive 2002/44/EC
//! rules. Every expected number is derived here from the standards' formulas or from
//! physics (stated beside it), never pasted from a run.

use seatdyn_signal::digital::DigitalWeighting;
use seatdyn_signal::iso2631::{
    self, additional_methods_for, assess_a8, assess_vdv, comfort_reaction, daily_exposure_a8,
    daily_vdv, health_axis_value, hours_to_a8, hours_to_caution_zone, multiplying_factor,
    vibration_total_value, Axis, Comfort, DirectiveLevel, Location, Purpose, Reach, Rule,
};
use seatdyn_signal::metrics::{self, summarize};
use seatdyn_signal::road::{synthesize, RoadClass, RoadPsd, N0, N_MAX, N_MIN};
use seatdyn_signal::weighting::Weighting;
use std::f64::consts::{PI, SQRT_2};

#[test]
fn iso8608_class_variance_in_both_domains() {
    // σ² = ∫ G_d dn = G_d(n0) n0² (1/n_min − 1/n_max) for w = 2 (ISO 8608 fit), and the
    // temporal PSD G(f) = G_d(f/v)/v carries the same variance at any speed.
    for c in RoadClass::ALL {
        let psd = RoadPsd::class(c);
        let closed = 16e-6 * 4f64.powi(c.index() as i32) * N0 * N0 * (1.0 / N_MIN - 1.0 / N_MAX);
        assert!(
            (psd.variance() / closed - 1.0).abs() < 1e-12,
            "{}",
            c.name()
        );
        for v in [5.0, 30.0] {
            let t = psd.temporal_integral(0.0, 1e4, v);
            assert!((t / closed - 1.0).abs() < 1e-12);
        }
    }
}

#[test]
fn synthetic_road_is_reproducible_and_has_its_variance() {
    let psd = RoadPsd::class(RoadClass::C);
    let (v, dt) = (20.0, 0.005);
    let n = 1usize << 16;
    let a = synthesize(&psd, v, n as f64 * dt, dt, 2013).unwrap();
    let b = synthesize(&psd, v, n as f64 * dt, dt, 2013).unwrap();
    let c = synthesize(&psd, v, n as f64 * dt, dt, 2014).unwrap();
    assert_eq!(a, b);
    assert_ne!(a, c);
    // The band 0.22–56.6 Hz lies inside the record's harmonics (Nyquist 100 Hz), and a
    // whole-period record has exactly the components' variance: ∫ G df to rounding.
    let var = a.iter().map(|x| x * x).sum::<f64>() / n as f64;
    assert!((var / psd.variance() - 1.0).abs() < 1e-9, "{var}");
}

#[test]
fn weighted_road_acceleration_obeys_parseval() {
    // Road elevation at 20 m/s, differentiated twice, then W_k-weighted in the time domain.
    // Its mean square must equal ∫ |W_k(f)|² (2πf)⁴ G(f) df (Parseval). Tolerance 5 %:
    // statistical scatter of a record cut from its full period (settling time dropped),
    // the second difference's (sin x / x)⁴ loss (< 5 % only at the 56.6 Hz band top) and
    // the digital-vs-analytic weighting (< 1.4 % below 80 Hz at 1 kHz).
    let psd = RoadPsd::class(RoadClass::C);
    let (v, fs) = (20.0, 1000.0);
    let dt = 1.0 / fs;
    let n = 1usize << 17;
    let z = synthesize(&psd, v, n as f64 * dt, dt, 11).unwrap();
    let acc: Vec<f64> = z
        .windows(3)
        .map(|w| (w[0] - 2.0 * w[1] + w[2]) / (dt * dt))
        .collect();
    let mut wk = DigitalWeighting::new(Weighting::Wk, fs).unwrap();
    let weighted = wk.filter_slice(&acc);
    let settled = &weighted[(20.0 * fs) as usize..];
    let ms = settled.iter().map(|x| x * x).sum::<f64>() / settled.len() as f64;

    let (f_lo, f_hi) = (N_MIN * v, N_MAX * v);
    let m = 20_000;
    let (la, lb) = (f_lo.ln(), f_hi.ln());
    let mut integral = 0.0;
    let integrand =
        |f: f64| Weighting::Wk.magnitude_squared(f) * (2.0 * PI * f).powi(4) * psd.temporal(f, v);
    for i in 0..m {
        let (f0, f1) = (
            (la + (lb - la) * i as f64 / m as f64).exp(),
            (la + (lb - la) * (i + 1) as f64 / m as f64).exp(),
        );
        integral += 0.5 * (integrand(f0) + integrand(f1)) * (f1 - f0);
    }
    assert!((ms / integral - 1.0).abs() < 0.05, "{ms} vs {integral}");
}

#[test]
fn weighted_sinusoid_metrics_and_basic_method() {
    // A 4 Hz, 1.2 m/s² vertical sine through the digital W_k: a_w = A|W_k(4)|/√2
    // (clause 6.1), crest factor √2 (6.2.1), VDV = A|W_k|(3T/8)^¼ (eq. 5), and
    // VDV/(a_w T^¼) = (3/2)^¼ ≈ 1.107: no criterion of 6.2.2/6.3.3 trips.
    let (amp, f, fs) = (1.2, 4.0, 1000.0);
    let mut wk = DigitalWeighting::new(Weighting::Wk, fs).unwrap();
    let n_settle = (30.0 * fs) as usize;
    let n = n_settle + (120.0 * fs) as usize;
    let y: Vec<f64> = (0..n)
        .map(|i| wk.filter(amp * (2.0 * PI * f * i as f64 / fs).sin()))
        .collect();
    let rec = &y[n_settle..];
    let s = summarize(rec, fs).unwrap();
    let peak = amp * Weighting::Wk.magnitude(f);
    assert!((s.a_w / (peak / SQRT_2) - 1.0).abs() < 5e-3, "{}", s.a_w);
    assert!(
        (s.crest_factor / SQRT_2 - 1.0).abs() < 5e-3,
        "{}",
        s.crest_factor
    );
    let vdv = peak * (3.0 * s.duration_s / 8.0).powf(0.25);
    assert!((s.vdv / vdv - 1.0).abs() < 5e-3);
    let flags = additional_methods_for(&s).unwrap();
    assert!(!flags.any(), "{flags:?}");
    let ratio = s.vdv / (s.a_w * s.duration_s.powf(0.25));
    assert!((ratio - 1.5f64.powf(0.25)).abs() < 5e-3, "{ratio}");
}

#[test]
fn isolated_shock_trips_every_criterion() {
    // One spike of height h in N samples over T = N/f_s: a_w = h/√N, crest factor √N;
    // exponential MTVV = h√(1 − e^{−1/(f_s τ)}) so MTVV/a_w ≈ √(T/τ); and
    // VDV/(a_w T^¼) = N^¼. With T = 100 s at 100 Hz: √10⁴ = 100 > 9, ≈10 > 1.5,
    // 10 > 1.75.
    let (fs, n) = (100.0, 10_000usize);
    let mut a = vec![0.0; n];
    a[5000] = 3.0;
    let s = summarize(&a, fs).unwrap();
    assert!((s.crest_factor - (n as f64).sqrt()).abs() < 1e-9);
    let alpha = (-1.0 / (fs * metrics::MTVV_TAU_S)).exp();
    assert!((s.mtvv - 3.0 * (1.0 - alpha).sqrt()).abs() < 1e-12);
    assert!((s.vdv / (s.a_w * s.duration_s.powf(0.25)) - (n as f64).powf(0.25)).abs() < 1e-9);
    let flags = additional_methods_for(&s).unwrap();
    assert!(flags.crest_factor && flags.mtvv_ratio && flags.vdv_ratio);
}

#[test]
fn comfort_total_value_with_the_clause_8_factors() {
    // a_v = [Σ (k a_w)²]^½ (eq. 10) with seat x/y/z k = 1 and backrest x k = 0.8
    // (8.2.2): 0.2, 0.1, 0.4 m/s² on the seat and 0.3 on the backrest give
    // √(0.04 + 0.01 + 0.16 + 0.0576) = 0.5173, inside both "a little" (0.315–0.63) and
    // "fairly" (0.5–1) of Annex C.2.3, nearer (in ratio) the first.
    let parts = [
        (0.2, Location::SeatSurface, Axis::X),
        (0.1, Location::SeatSurface, Axis::Y),
        (0.4, Location::SeatSurface, Axis::Z),
        (0.3, Location::Backrest, Axis::X),
    ];
    let comps: Vec<(f64, f64)> = parts
        .iter()
        .map(|&(a, l, ax)| (a, multiplying_factor(Purpose::Comfort, l, ax).unwrap().k))
        .collect();
    let a_v = vibration_total_value(&comps);
    assert!((a_v - 0.2676f64.sqrt()).abs() < 1e-12);
    let r = comfort_reaction(a_v).unwrap();
    assert_eq!(
        r.matching,
        vec![Comfort::ALittleUncomfortable, Comfort::FairlyUncomfortable]
    );
    assert_eq!(r.primary, Comfort::ALittleUncomfortable);
    // The weightings that go with the factors (8.2.2).
    let wz = multiplying_factor(Purpose::Comfort, Location::SeatSurface, Axis::Z).unwrap();
    assert_eq!(wz.weighting, Weighting::Wk);
    let rot = multiplying_factor(Purpose::Comfort, Location::SeatSurface, Axis::Roll).unwrap();
    assert_eq!((rot.k, rot.weighting), (0.63, Weighting::We));
}

#[test]
fn health_and_directive_daily_exposure() {
    // 7.2.3: the highest of 1.4 a_wx, 1.4 a_wy, a_wz governs: 1.4·0.5 = 0.7 beats 0.6.
    let a = health_axis_value(0.5, 0.3, 0.6);
    assert!((a - 0.7).abs() < 1e-12);
    // Directive 2002/44/EC: A(8) = a √(T/8 h). 8 h at 0.7 exceeds the 0.5 action value;
    // the action value is reached after 8 (0.5/0.7)² h and the limit after 8 (1.15/0.7)² h.
    let a8 = daily_exposure_a8(a, 8.0);
    assert_eq!(assess_a8(a8), Some(DirectiveLevel::AboveAction));
    assert!((hours_to_a8(a, iso2631::EU_A8_ACTION) - 8.0 * (0.5f64 / 0.7).powi(2)).abs() < 1e-12);
    assert!((hours_to_a8(a, iso2631::EU_A8_LIMIT) - 8.0 * (1.15f64 / 0.7).powi(2)).abs() < 1e-12);
    assert_eq!(
        assess_a8(daily_exposure_a8(a, 2.0)),
        Some(DirectiveLevel::BelowAction)
    );
    // VDV over the day: fourth-power dose is additive in time, so a 10 min measurement of
    // 6 m/s^1.75 repeated for 8 h gives 6·48^¼ = 15.8, between 9.1 and 21.
    let day = daily_vdv(6.0, 600.0, 8.0 * 3600.0);
    assert!((day - 6.0 * 48f64.powf(0.25)).abs() < 1e-12);
    assert_eq!(assess_vdv(day), Some(DirectiveLevel::AboveAction));
}

#[test]
fn caution_zone_round_trip() {
    // The duration returned for a boundary puts a_w exactly on that boundary (eq. B.1/B.2
    // scaling), inside 10 min – 24 h; and a_w far above the zone is flagged as before the
    // figure's range rather than given a duration.
    for rule in [Rule::B1, Rule::B2] {
        for a_w in [0.3, 0.5, 0.8, 1.5] {
            let (lo, hi) = hours_to_caution_zone(a_w, rule).unwrap();
            if let Some(t) = lo.hours() {
                let (b, _) = rule.boundaries_at(t).unwrap();
                assert!((b / a_w - 1.0).abs() < 1e-12);
            }
            if let Some(t) = hi.hours() {
                let (_, b) = rule.boundaries_at(t).unwrap();
                assert!((b / a_w - 1.0).abs() < 1e-12);
                // The upper boundary is reached no later than the lower one.
                assert!(lo.hours().is_none_or(|tl| tl <= t));
            }
        }
        let (lo, hi) = hours_to_caution_zone(50.0, rule).unwrap();
        assert_eq!((lo, hi), (Reach::Before10Min, Reach::Before10Min));
        let (lo, _) = hours_to_caution_zone(0.01, rule).unwrap();
        assert_eq!(lo, Reach::After24H);
    }
}
