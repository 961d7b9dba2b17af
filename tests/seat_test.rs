//! The virtual seat-test lab (issue 23) against independent results: the synthesised input
//! by a Welch estimate written here, SEAT of a hard seat and of a linear seat against the
//! frequency-domain integral computed here from the generated matrices, the three-run rule,
//! ISO 2631-5 on a hand-computed peak series, the damping test against the closed-form
//! transmissibility of a mass on a spring and damper, and the test persons' scaling rule.

use nalgebra::{DMatrix, DVector};
use seatdyn::seat_test::{
    self, classes, damping, limits::Limits, person, spinal, synthesis, Request,
};
use seatdyn::C64 as C;
use seatdyn_core::{ModelDescription, SiteTag};
use std::collections::HashMap;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

fn class(name: &str) -> classes::InputClass {
    let t = classes::builtin().unwrap();
    classes::find(&t, name).unwrap().clone()
}

/// The class PSD from the table's numbers (Butterworth magnitudes), written here.
fn target(hp: (i32, f64), lp: (i32, f64), g0: f64, f: f64) -> f64 {
    g0 / (1.0 + (hp.1 / f).powi(2 * hp.0)) / (1.0 + (f / lp.1).powi(2 * lp.0))
}

/// Welch: Hann segments of `seg` samples, 50 % overlap, one-sided PSD at bins `k/(seg dt)`
/// for the bins up to `f_max`, by a direct DFT of each segment.
fn welch(x: &[f64], dt: f64, seg: usize, f_max: f64) -> Vec<(f64, f64)> {
    let w: Vec<f64> = (0..seg)
        .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / seg as f64).cos())
        .collect();
    let u: f64 = w.iter().map(|v| v * v).sum();
    let df = 1.0 / (seg as f64 * dt);
    let kmax = (f_max / df) as usize + 1;
    let mut acc = vec![0.0; kmax];
    let mut count = 0;
    let mut start = 0;
    while start + seg <= x.len() {
        for (k, a) in acc.iter_mut().enumerate().skip(1) {
            let (mut re, mut im) = (0.0, 0.0);
            let step = C::from_polar(1.0, -2.0 * PI * k as f64 / seg as f64);
            let mut ph = C::new(1.0, 0.0);
            for i in 0..seg {
                let v = x[start + i] * w[i];
                re += v * ph.re;
                im += v * ph.im;
                ph *= step;
            }
            *a += 2.0 * (re * re + im * im) * dt / u;
        }
        count += 1;
        start += seg / 2;
    }
    (1..kmax)
        .map(|k| (k as f64 * df, acc[k] / count as f64))
        .collect()
}

#[test]
fn synthesised_records_meet_their_class_by_an_independent_welch_estimate() {
    // (name, HP, LP, G0, band top) from the table.
    let cases = [
        ("EM1", (4, 1.5), (4, 2.5), 2.82, 11.22),
        ("EM6", (2, 6.5), (2, 9.0), 0.79, 17.78),
        ("EM7", (8, 3.0), (8, 3.5), 9.25, 11.22),
    ];
    for (name, hp, lp, g0, top) in cases {
        let c = class(name);
        let s = synthesis::synthesize(&c, 1024.0, 7).unwrap();
        assert!(s.check.psd_within_tolerance, "{name}: {:?}", s.check);
        let dt = s.dt;
        let est = welch(&s.accel, dt, 8192, top + 1.0);
        let peak = (1..20000)
            .map(|i| target(hp, lp, g0, 0.001 * i as f64))
            .fold(0.0, f64::max);
        // One-third-octave bands (base 10) with centres in the band: mean PSD within 10 %
        // of the peak PSD of the target's mean over the same bins.
        for i in 0..=12 {
            let centre = 10f64.powf(i as f64 / 10.0);
            if centre > top {
                break;
            }
            let (lo, hi) = (centre * 10f64.powf(-0.05), centre * 10f64.powf(0.05));
            let bins: Vec<&(f64, f64)> = est.iter().filter(|(f, _)| *f >= lo && *f < hi).collect();
            let m = bins.iter().map(|b| b.1).sum::<f64>() / bins.len() as f64;
            let t = bins.iter().map(|b| target(hp, lp, g0, b.0)).sum::<f64>() / bins.len() as f64;
            assert!(
                (m - t).abs() <= 0.1 * peak,
                "{name} {centre:.2} Hz band: Welch {m:.4} against target {t:.4} (peak {peak:.3})"
            );
        }
        // The r.m.s. within 5 % of the printed target (EM7's printed 2.36 is 4.4 % above
        // what its PSD integrates to; docs/decisions.md).
        let rms = (s.accel.iter().map(|a| a * a).sum::<f64>() / s.accel.len() as f64).sqrt();
        assert!(
            (rms / c.rms_target - 1.0).abs() < 0.05,
            "{name}: r.m.s. {rms}"
        );
        // A displacement a shaker can follow: its second difference is the acceleration,
        // it has no mean, and the record joins its own start (periodic: no drift); its
        // stroke stays within a seat shaker's (EM1, the lowest band, needs ±54 mm).
        let z = &s.displacement;
        let n = z.len();
        let mut err = 0.0f64;
        for k in 1..n - 1 {
            let a = (z[k + 1] - 2.0 * z[k] + z[k - 1]) / (dt * dt);
            err = err.max((a - s.accel[k]).abs());
        }
        assert!(
            err < 0.01 * rms * 4.0,
            "{name}: second difference off by {err}"
        );
        let mean = z.iter().sum::<f64>() / n as f64;
        let zmax = z.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            mean.abs() < 1e-9 && zmax < 0.1,
            "{name}: mean {mean}, peak {zmax} m"
        );
        let wrap = (z[1] - 2.0 * z[0] + z[n - 1]) / (dt * dt);
        assert!(
            (wrap - s.accel[0]).abs() < 0.04 * rms,
            "{name}: not periodic"
        );
    }
    // Seeds change the record, the same seed repeats it bit for bit.
    let c = class("EM6");
    let (a, b) = (
        synthesis::synthesize(&c, 64.0, 1).unwrap(),
        synthesis::synthesize(&c, 64.0, 1).unwrap(),
    );
    assert_eq!(a.accel, b.accel);
    assert_ne!(a.accel, synthesis::synthesize(&c, 64.0, 2).unwrap().accel);
}

fn request<'a>(c: &'a classes::InputClass, persons: &'a [f64]) -> Request<'a> {
    Request {
        class: c,
        persons_kg: persons,
        runs: 3,
        seed: 1,
        duration_s: 64.0,
        limits: Limits::default(),
        exposure: spinal::Exposure::default(),
        damping_amplitude_m: 0.02,
    }
}

#[test]
fn a_hard_seat_transmits_the_platform_seat_equals_100_percent() {
    let d = seatdyn_models::by_name("coermann1-hard").unwrap();
    let p = d.defaults();
    let m0 = person::occupant_mass(&d, &p).unwrap();
    let c = class("EM6");
    let persons = [m0, 98.0];
    let t = seat_test::seat_test(&d, &p, None, &request(&c, &persons)).unwrap();
    for pr in &t.persons {
        // The seat pan is the platform: SEAT = 1 to the second difference of the sampled
        // displacement (1 − (ωΔt)²/12, 3e-4 at 17.8 Hz).
        assert!((pr.seat_value - 1.0).abs() < 1e-3, "{}", pr.seat_value);
        assert!((pr.a_w_seat_m_s2 / c.weighted_rms() - pr.seat_value).abs() < 1e-12);
    }
    assert!(t.input.psd_within_tolerance);
}

/// ISO 2631-1 Annex A W_k, written here from the standard's constants.
fn wk2(f: f64) -> f64 {
    let s = C::new(0.0, 2.0 * PI * f);
    let w = |x: f64| 2.0 * PI * x;
    let (f1, f2, f3, f4, q4, f5, q5, f6, q6) =
        (0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91);
    let hh = 1.0 / (1.0 + 2f64.sqrt() * w(f1) / s + (w(f1) / s).powi(2));
    let hl = 1.0 / (1.0 + 2f64.sqrt() * s / w(f2) + (s / w(f2)).powi(2));
    let ht = (1.0 + s / w(f3)) / (1.0 + s / (q4 * w(f4)) + (s / w(f4)).powi(2));
    let hs = (1.0 + s / (q5 * w(f5)) + (s / w(f5)).powi(2))
        / (1.0 + s / (q6 * w(f6)) + (s / w(f6)).powi(2))
        * (w(f5) / w(f6)).powi(2);
    (hh * hl * ht * hs).norm_sqr()
}

/// |seat-pan z / floor z| from the generated matrices: (K − ω²M + jωC) q = f_c [0, 1, 0, jω].
fn seat_transmissibility(d: &ModelDescription, p: &[f64], f: f64) -> f64 {
    let m = d.matrices(p);
    let w = 2.0 * PI * f;
    let n = d.n_dof();
    let z = DMatrix::from_fn(n, n, |i, j| {
        C::new(m.k[(i, j)] - w * w * m.m[(i, j)], w * m.c[(i, j)])
    });
    let b = DVector::from_fn(n, |i, _| C::new(m.f_c[(i, 1)], w * m.f_c[(i, 3)]));
    let q = z.lu().solve(&b).unwrap();
    let site = d.site(SiteTag::SeatPan).unwrap();
    site.z_row.iter().map(|&(i, r)| q[i] * r).sum::<C>().norm()
}

#[test]
fn a_linear_seats_time_domain_seat_equals_its_frequency_domain_integral() {
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let p = d.defaults();
    let m0 = person::occupant_mass(&d, &p).unwrap();
    let c = class("EM6");
    let (hp, lp, g0) = ((2, 6.5), (2, 9.0), 0.79);
    let (mut num, mut den) = (0.0, 0.0);
    let n = 20_000;
    let (a, b) = (0.89, 17.78);
    for k in 0..=n {
        let f = a + (b - a) * k as f64 / n as f64;
        let wt = if k == 0 || k == n { 0.5 } else { 1.0 };
        let g = wt * wk2(f) * target(hp, lp, g0, f);
        num += g * seat_transmissibility(&d, &p, f).powi(2);
        den += g;
    }
    let seat_fd = (num / den).sqrt();
    let persons = [m0];
    let t = seat_test::seat_test(&d, &p, None, &request(&c, &persons)).unwrap();
    let pr = &t.persons[0];
    // A periodic multisine measured over whole periods in steady state has no random
    // error for a linear seat: the runs agree to rounding and the SEAT is the frequency-
    // domain one to the discretisation (first-order hold and digital W_k at 1024 Hz).
    assert!(
        (pr.seat_value / seat_fd - 1.0).abs() < 5e-3,
        "time domain {} against frequency domain {seat_fd}",
        pr.seat_value
    );
    let spread = pr
        .seat_value_runs
        .iter()
        .fold(0.0f64, |m, v| m.max((v / pr.seat_value - 1.0).abs()));
    assert!(spread < 1e-6, "linear runs differ by {spread}");
}

#[test]
fn the_three_run_rule_reruns_and_then_refuses() {
    let script = [1.0, 1.3, 1.0, 1.0, 1.0, 9.0];
    let (acc, rej) = seat_test::repeat_runs(3, |v: &f64| *v, |i| Ok(script[i])).unwrap();
    // 1.0, 1.3, 1.0: 1.3 is 18 % above the mean 1.1 → rerun; 1.3, 1.0, 1.0 still off;
    // 1.0, 1.0, 1.0 accepted after two reruns.
    assert_eq!(acc, vec![1.0, 1.0, 1.0]);
    assert_eq!(rej, vec![1.0, 1.3]);
    let within = [1.0, 1.04, 0.97];
    let (acc, rej) = seat_test::repeat_runs(3, |v: &f64| *v, |i| Ok(within[i])).unwrap();
    assert_eq!((acc.len(), rej.len()), (3, 0));
    let alternating = |i: usize| Ok(if i.is_multiple_of(2) { 1.0 } else { 1.2 });
    let e = seat_test::repeat_runs(3, |v: &f64| *v, alternating)
        .unwrap_err()
        .to_string();
    assert!(e.contains("refused") && e.contains("6 runs"), "{e}");
    assert!(seat_test::repeat_runs(0, |v: &f64| *v, |_| Ok(1.0)).is_err());
}

#[test]
fn iso_2631_5_dose_of_a_hand_computed_peak_series() {
    // Positive runs peak at 1, 3 and 0.5; negative samples and zeros separate them.
    let r = [0.0, 1.0, 0.5, -1.0, 2.0, 3.0, -0.2, 0.5, 0.0];
    assert_eq!(spinal::positive_peaks(&r), vec![1.0, 3.0, 0.5]);
    let d = 1.07 * (1.0f64 + 729.0 + 0.015625).powf(1.0 / 6.0);
    assert!((spinal::dose_of_response(&r) - d).abs() < 1e-12);
    // R over one year from age 20 (ISO 2631-5:2018 C.3/C.4, male):
    // S_d N^(1/6) / (6.75 − 0.052·20 − 0.029·9.81).
    let exp = spinal::Exposure {
        years: 1,
        ..Default::default()
    };
    let want = 0.5 * 240f64.powf(1.0 / 6.0) / (6.75 - 0.052 * 20.0 - 0.029 * 9.81);
    let r = spinal::r_factor(0.5, &exp, spinal::M_Z_MALE, spinal::STRENGTH_AGE_SLOPE_MALE);
    assert!((r - want).abs() < 1e-12);
    // The spine transfer: unit gain at rest, and a 5 Hz sine comes out with the magnitude
    // of the zeros and poles evaluated here.
    let fs = 1024.0;
    let one = spinal::spine_response(&vec![1.0; 8192], fs).unwrap();
    assert!((one[8191] - 1.0).abs() < 1e-9);
    let f = 5.0;
    let w = 2.0 * PI * f;
    let pair = |wn: f64, z: f64| C::new(wn * wn - w * w, 2.0 * z * wn * w);
    let mut h = pair(34.0, 0.35) / (34.0 * 34.0);
    for (wn, z) in [
        (31.0, 0.21),
        (230.0, 0.88),
        (260.0, 0.80),
        (320.0, 0.40),
        (380.0, 0.75),
        (420.0, 0.65),
    ] {
        h *= wn * wn / pair(wn, z);
    }
    let x: Vec<f64> = (0..8192).map(|k| (w * k as f64 / fs).sin()).collect();
    let y = spinal::spine_response(&x, fs).unwrap();
    let amp = y[4096..].iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(
        (amp / h.norm() - 1.0).abs() < 0.01,
        "{amp} against {}",
        h.norm()
    );
    // Probability is a Weibull distribution function.
    assert!((spinal::probability(1.613, (1.613, 2.799)) - (1.0 - (-1.0f64).exp())).abs() < 1e-12);
}

/// A one-part model in memory.
fn model(part: &str) -> ModelDescription {
    let files: HashMap<PathBuf, String> = [
        (
            PathBuf::from("m.yaml"),
            "model: m\nparts:\n  - file: p.yaml\n".to_string(),
        ),
        (PathBuf::from("p.yaml"), part.to_string()),
    ]
    .into_iter()
    .collect();
    let read = |p: &Path| {
        files
            .get(p)
            .cloned()
            .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "no file"))
    };
    let m = seatdyn_spec::load_model_with(Path::new("m.yaml"), &read).unwrap();
    seatdyn_derive::derive(&m).unwrap().description
}

#[test]
fn damping_test_of_a_mass_on_a_spring_and_damper_matches_the_closed_form() {
    let (m, k, zeta): (f64, f64, f64) = (75.0, 6000.0, 0.2);
    let c = 2.0 * zeta * (k * m).sqrt();
    let d = model(&format!(
        "part: p\nrole: seat\nlength_unit: mm\nparameters:\n  m: {{value: {m}, unit: kg}}\n  k: {{value: {k}, unit: N/m}}\n  c: {{value: {c}, unit: N*s/m}}\n\
bodies:\n  - {{name: b, mass: m, dof_names: [z], dofs: [z], cg: [0, 100]}}\n\
elements:\n  - contact: {{name: s, point: b, to: ground, axes: [{{name: z, axis: z, k: k, c: c}}]}}\n\
sites:\n  seat_pan: {{point: b.cg}}\n"
    ));
    let t = damping::damping_test(&d, &d.defaults(), 0.01)
        .unwrap()
        .unwrap();
    // Base excitation: T(r) = √((1 + (2ζr)²) / ((1 − r²)² + (2ζr)²)), largest at
    // r² = (√(1 + 8ζ²) − 1) / (4ζ²).
    let r2 = ((1.0 + 8.0 * zeta * zeta).sqrt() - 1.0) / (4.0 * zeta * zeta);
    let x = 4.0 * zeta * zeta * r2;
    let t_peak = ((1.0 + x) / ((1.0 - r2).powi(2) + x)).sqrt();
    let f_peak = r2.sqrt() * (k / m).sqrt() / (2.0 * PI);
    assert!(
        (t.transmissibility / t_peak - 1.0).abs() < 2e-3,
        "{} against {t_peak}",
        t.transmissibility
    );
    assert!(
        (t.resonance_hz / f_peak - 1.0).abs() < 0.02,
        "{} Hz against {f_peak}",
        t.resonance_hz
    );
    // A seat pan on the floor has nothing to resonate.
    let hard = seatdyn_models::by_name("coermann1-hard").unwrap();
    assert!(damping::damping_test(&hard, &hard.defaults(), 0.01)
        .unwrap()
        .is_none());
}

/// Natural frequencies (Hz) of `M q̈ + K q = 0`, from the Cholesky-reduced symmetric problem.
fn frequencies(d: &ModelDescription, p: &[f64]) -> Vec<f64> {
    let m = d.matrices(p);
    let l = m.m.clone().cholesky().unwrap().l();
    let li = l.clone().try_inverse().unwrap();
    let a = &li * &m.k * li.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let mut f: Vec<f64> = a
        .symmetric_eigenvalues()
        .iter()
        .map(|v| v.max(0.0).sqrt() / (2.0 * PI))
        .collect();
    f.sort_by(|a, b| a.total_cmp(b));
    f
}

#[test]
fn test_persons_keep_the_occupants_frequencies_and_take_their_mass() {
    let d = seatdyn_models::by_name("case1-21").unwrap();
    let p = d.defaults();
    let m0 = person::occupant_mass(&d, &p).unwrap();
    assert_eq!(
        person::scaled_to(&d, &p, m0).unwrap(),
        p,
        "own mass: unchanged"
    );
    let heavy = person::scaled_to(&d, &p, 98.0).unwrap();
    assert!((person::occupant_mass(&d, &heavy).unwrap() - 98.0).abs() < 1e-9);
    // On the hard seat every mass and stiffness is the occupant's: ω² = k/m is unchanged.
    for (a, b) in frequencies(&d, &p).iter().zip(frequencies(&d, &heavy)) {
        assert!((a / b - 1.0).abs() < 1e-9, "{a} Hz became {b} Hz");
    }
    assert!(person::scaled_to(&d, &p, 20.0).is_err());
    assert!(person::scaled_to(&d, &p, f64::NAN).is_err());
}
