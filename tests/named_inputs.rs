//! Named inputs (docs/spec.md §2.12): the derivation of displacement, rotation and force
//! inputs against closed forms, inputs tied together against the same model on one ground,
//! and the wheelbase delay (coherent road inputs) against the closed form of a symmetric
//! rigid bar and a direct time-domain simulation of the delayed road.

use seatdyn::frf::{FrfSolver, Input};
use seatdyn::ride::{random_grid, road_spectrum, spectrum, wheel_delays, RandomInput, Simulator};
use seatdyn::road::{synthesize, RoadClass, RoadPsd};
use seatdyn::system::{LinearSystem, C64};
use seatdyn_core::ModelDescription;
use seatdyn_suite::root;
use std::collections::HashMap;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

/// Derive a model from in-memory files (`model.yaml` and `part.yaml` in a virtual folder).
fn derive(model: &str, part: &str) -> ModelDescription {
    let dir = PathBuf::from("/virtual");
    let files: HashMap<PathBuf, String> = [
        (dir.join("model.yaml"), model.to_string()),
        (dir.join("part.yaml"), part.to_string()),
    ]
    .into_iter()
    .collect();
    let read = |p: &Path| {
        files
            .get(p)
            .cloned()
            .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"))
    };
    let m = seatdyn_spec::load_model_with(&dir.join("model.yaml"), &read)
        .unwrap_or_else(|e| panic!("{e}"));
    seatdyn_derive::derive(&m)
        .unwrap_or_else(|e| panic!("{e}"))
        .description
}

const MODEL: &str = "model: t\nparts:\n  - file: part.yaml\n";

// Symmetric rigid bar on two equal spring-dampers at ±L (m = 500 kg, I = 600 kg m², L = 1.2 m).
const M: f64 = 500.0;
const I: f64 = 600.0;
const L: f64 = 1.2;
const K: f64 = 30000.0;
const C: f64 = 1500.0;

/// The bar with its front and rear supports on two named grounds at `xf` and `xr` (mm).
fn bar(xf: f64, xr: f64) -> String {
    format!(
        "part: bar
length_unit: mm
parameters:
  m: {{value: {M}, unit: kg}}
  i: {{value: {I}, unit: kg*m^2}}
  k: {{value: {K}, unit: N/m}}
  c: {{value: {C}, unit: N*s/m}}
  kx: {{value: 50000, unit: N/m}}
bodies:
  - name: bar
    mass: m
    inertia: i
    dof_names: [x, z, th]
    cg: [0, 0]
    points: {{front: [1200, 0], rear: [-1200, 0]}}
inputs:
  z_f: {{kind: displacement, ground: road_f, axis: z, at: [{xf}, 0]}}
  z_r: {{kind: displacement, ground: road_r, axis: z, at: [{xr}, 0]}}
elements:
  - contact: {{name: f, point: bar.front, to: road_f, axes: [{{name: z, axis: z, k: k, c: c}}]}}
  - contact: {{name: r, point: bar.rear, to: road_r, axes: [{{name: z, axis: z, k: k, c: c}}]}}
  - contact: {{name: g, point: bar, to: road_r, axes: [{{name: x, axis: x, k: kx}}]}}
sites:
  seat_pan: {{point: bar}}
"
    )
}

/// The same bar with both supports on the one default ground (inputs x0, z0).
fn bar_on_ground() -> String {
    bar(1200.0, -1200.0)
        .replace("to: road_f", "to: ground")
        .replace("to: road_r", "to: ground")
        .split("inputs:")
        .next()
        .unwrap()
        .to_string()
        + "elements:
  - contact: {name: f, point: bar.front, to: ground, axes: [{name: z, axis: z, k: k, c: c}]}
  - contact: {name: r, point: bar.rear, to: ground, axes: [{name: z, axis: z, k: k, c: c}]}
  - contact: {name: g, point: bar, to: ground, axes: [{name: x, axis: x, k: kx}]}
sites:
  seat_pan: {point: bar}
"
}

fn road(f: f64) -> f64 {
    RoadPsd::class(RoadClass::C).temporal(f, 15.0)
}

fn trapz(x: &[f64], y: &[f64]) -> f64 {
    x.windows(2)
        .zip(y.windows(2))
        .map(|(a, b)| 0.5 * (b[0] + b[1]) * (a[1] - a[0]))
        .sum()
}

#[test]
fn wheelbase_delay_matches_the_closed_form_of_a_symmetric_bar() {
    let d = derive(MODEL, &bar(1200.0, -1200.0));
    let v = 15.0;
    let tau = 2.0 * L / v;
    let delays = wheel_delays(&d, v).unwrap();
    assert_eq!(delays[0], Some(0.0));
    assert!((delays[1].unwrap() - tau).abs() < 1e-15);
    let grid = random_grid(2000);
    let r = road_spectrum(&d, &d.defaults(), &road, v, &grid).unwrap();
    // Bounce and pitch decouple: with Z = k + iωc,
    //   z = Z (u_f + u_r) / (2Z − ω² m),   θ = L Z (u_f − u_r) / (2 L² Z − ω² I),
    // and u_r = u_f e^{−iωτ}: one source, coherent inputs.
    let (mut sz, mut sth, mut sz_sum_of_powers) = (vec![], vec![], vec![]);
    for &f in &grid {
        let w = 2.0 * PI * f;
        let zk = C64::new(K, w * C);
        let lag = C64::from_polar(1.0, -w * tau);
        let hz = zk / (2.0 * zk - w * w * M);
        let hth = L * zk / (2.0 * L * L * zk - w * w * I);
        sz.push((hz * (1.0 + lag)).norm_sqr() * road(f));
        sth.push((hth * (1.0 - lag)).norm_sqr() * road(f));
        sz_sum_of_powers.push(2.0 * hz.norm_sqr() * road(f));
    }
    let (z_rms, th_rms) = (trapz(&grid, &sz).sqrt(), trapz(&grid, &sth).sqrt());
    let iz = d.dof_index("z").unwrap();
    let ith = d.dof_index("th").unwrap();
    let rel = |a: f64, b: f64| (a - b).abs() / b;
    assert!(
        rel(r.dof_rms[iz].0, z_rms) < 1e-9,
        "{} vs {z_rms}",
        r.dof_rms[iz].0
    );
    assert!(
        rel(r.dof_rms[ith].0, th_rms) < 1e-9,
        "{} vs {th_rms}",
        r.dof_rms[ith].0
    );
    // The delay matters: a sum of the two inputs' powers is far off.
    let incoherent = trapz(&grid, &sz_sum_of_powers).sqrt();
    assert!(rel(incoherent, z_rms) > 0.1, "{incoherent} vs {z_rms}");
}

#[test]
fn zero_wheelbase_equals_both_inputs_tied_on_one_ground() {
    // Both road points at the same x: no delay, the road lifts both supports together,
    // as the default ground's z0 does in the same bar written with `to: ground`.
    let named = derive(MODEL, &bar(0.0, 0.0));
    let single = derive(MODEL, &bar_on_ground());
    assert_eq!(single.inputs, seatdyn_core::ModelInput::defaults());
    let grid = random_grid(400);
    let a = road_spectrum(&named, &named.defaults(), &road, 20.0, &grid).unwrap();
    let zero = |_: f64| 0.0;
    let b = spectrum(
        &single,
        &single.defaults(),
        &RandomInput {
            x0: &zero,
            z0: &road,
        },
        &grid,
    )
    .unwrap();
    let close = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-9 * scale;
    for (x, y) in a.a_w.iter().zip(&b.a_w) {
        assert!(close(*x, *y, y.abs()), "a_w {x} vs {y}");
    }
    // Pitch and fore-aft stay at rounding level (1e-17 m against 1e-2 m of bounce).
    let (sd, sa) = b
        .dof_rms
        .iter()
        .fold((0.0f64, 0.0f64), |m, r| (m.0.max(r.0), m.1.max(r.1)));
    for (x, y) in a.dof_rms.iter().zip(&b.dof_rms) {
        assert!(close(x.0, y.0, sd) && close(x.1, y.1, sa), "{x:?} vs {y:?}");
    }
    assert!(close(
        a.absorbed_power_w,
        b.absorbed_power_w,
        b.absorbed_power_w
    ));
}

#[test]
fn tied_axle_inputs_of_the_half_car_equal_one_moving_ground() {
    // The shipped example with both axles on `ground` (x0, z0) instead of named inputs:
    // f_c · [1, 1] and the frequency response to both axles together equal its z0's.
    let rel = Path::new("model-spec/examples/half-car-seat.yaml");
    let named = seatdyn_suite::derive_spec(rel).description;
    let src =
        std::fs::read_to_string(root().join("model-spec/examples/parts/half-car.yaml")).unwrap();
    let start = src.find("inputs:").unwrap();
    let end = src.find("interfaces:").unwrap();
    let grounded = format!("{}{}", &src[..start], &src[end..])
        .replace("to: road_front", "to: ground")
        .replace("to: road_rear", "to: ground");
    let dir = root().join("model-spec/examples");
    let read = |p: &Path| {
        if p.ends_with("half-car.yaml") {
            Ok(grounded.clone())
        } else {
            std::fs::read_to_string(p)
        }
    };
    let m = seatdyn_spec::load_model_with(&dir.join("half-car-seat.yaml"), &read).unwrap();
    let single = seatdyn_derive::derive(&m).unwrap().description;
    let (fa, fb) = (
        named.matrices(&named.defaults()).f_c,
        single.matrices(&single.defaults()).f_c,
    );
    assert_eq!((fa.ncols(), fb.ncols()), (4, 4));
    for i in 0..named.n_dof() {
        // Displacement columns (0, 1) and rate columns (2, 3); z0 is column 1, ż0 column 3.
        assert!((fa[(i, 0)] + fa[(i, 1)] - fb[(i, 1)]).abs() < 1e-9);
        assert!((fa[(i, 2)] + fa[(i, 3)] - fb[(i, 3)]).abs() < 1e-9);
    }
    let sa = FrfSolver::new(&LinearSystem::new(&named, &named.defaults()));
    let sb = FrfSolver::new(&LinearSystem::new(&single, &single.defaults()));
    for f in [0.7, 1.5, 4.0, 11.0] {
        let qa = sa.response(f, &Input::real(&[1.0, 1.0]));
        let qb = sb.response(f, &Input::z0());
        assert!((qa - &qb).norm() < 1e-9 * qb.norm(), "at {f} Hz");
        // `Input::rigid` is that tie.
        let qr = sa.response(f, &Input::rigid(&named, 1));
        assert!((qr - &qb).norm() < 1e-9 * qb.norm());
    }
}

#[test]
fn a_force_input_is_the_receptance_and_its_moment() {
    let part = "part: box
length_unit: mm
parameters:
  m: {value: 10, unit: kg}
  i: {value: 0.5, unit: kg*m^2}
  k: {value: 40000, unit: N/m}
  c: {value: 100, unit: N*s/m}
  kr: {value: 800, unit: N*m/rad}
bodies:
  - {name: box, mass: m, inertia: i, dof_names: [x, z, th], cg: [0, 0], points: {tip: [300, 100]}}
inputs:
  push: {kind: force, point: box.tip, axis: z}
elements:
  - bushing: {name: mount, at: box, to: ground, k: k, c: c, kr: kr}
";
    let d = derive(MODEL, part);
    assert_eq!(d.inputs[0].unit(), "N");
    let f_c = d.matrices(&d.defaults()).f_c;
    // A unit vertical force at (0.3, 0.1) m from the CG: F_z = 1 and the moment x F_z = 0.3.
    assert_eq!(f_c.ncols(), 2);
    let col: Vec<f64> = (0..3).map(|i| f_c[(i, 0)]).collect();
    assert_eq!(col, vec![0.0, 1.0, 0.3]);
    assert!(
        (0..3).all(|i| f_c[(i, 1)] == 0.0),
        "a force has no rate column"
    );
    // The bushing acts at the CG, so z and θ decouple: receptances 1/(k − ω²m + iωc) and
    // 0.3/(k_r − ω² I).
    let s = FrfSolver::new(&LinearSystem::new(&d, &d.defaults()));
    for f in [2.0, 9.0, 30.0] {
        let w = 2.0 * PI * f;
        let q = s.response(f, &Input::unit(0));
        let hz = 1.0 / C64::new(40000.0 - w * w * 10.0, w * 100.0);
        let hth = 0.3 / C64::new(800.0 - w * w * 0.5, 0.0);
        assert!((q[1] - hz).norm() < 1e-9 * hz.norm());
        assert!((q[2] - hth).norm() < 1e-9 * hth.norm());
        assert!(q[0].norm() < 1e-15);
    }
}

#[test]
fn a_ground_rotation_moves_each_point_by_its_arm() {
    // A point mass on a vertical spring-damper to a deck that pitches about (−0.2, 0) m;
    // the spring stands at x = 0.5 m, so the deck under it rises 0.7 θ.
    let part = "part: box
length_unit: m
parameters:
  m: {value: 10, unit: kg}
  k: {value: 40000, unit: N/m}
  c: {value: 100, unit: N*s/m}
bodies:
  - {name: box, mass: m, dof_names: [x, z], cg: [0.5, 0.3]}
inputs:
  pitch: {kind: rotation, ground: deck, at: [-0.2, 0]}
elements:
  - contact: {name: s, point: box, to: deck, axes: [{name: z, axis: z, k: k, c: c}, {name: x, axis: x, k: k}]}
";
    let d = derive(MODEL, part);
    assert_eq!(d.inputs[0].unit(), "rad");
    let s = FrfSolver::new(&LinearSystem::new(&d, &d.defaults()));
    for f in [1.0, 10.0, 25.0] {
        let w = 2.0 * PI * f;
        let q = s.response(f, &Input::unit(0));
        // z: 0.7 (k + iωc)/(k − ω²m + iωc); x: the deck point 0.3 m above the pivot moves
        // −0.3 θ, so x = −0.3 k/(k − ω²m).
        let zk = C64::new(40000.0, w * 100.0);
        let hz = 0.7 * zk / (zk - w * w * 10.0);
        let hx = -0.3 * 40000.0 / (40000.0 - w * w * 10.0);
        assert!((q[1] - hz).norm() < 1e-9 * hz.norm());
        assert!((q[0] - hx).norm() < 1e-9 * hx.abs());
    }
}

#[test]
fn delayed_road_simulation_agrees_with_the_coherent_spectrum() {
    // The bar on a class C road at 15 m/s, simulated with the rear support seeing the
    // profile 2L/v later: the r.m.s. seat acceleration of the record agrees with the
    // cross-spectral result, and not with a sum of the two inputs' powers.
    let d = derive(MODEL, &bar(1200.0, -1200.0));
    let p = d.defaults();
    let v = 15.0;
    let fs = 400.0;
    let dt = 1.0 / fs;
    let lag = (2.0 * L / v / dt).round() as usize;
    assert_eq!(lag, 64);
    let psd = RoadPsd::class(RoadClass::C);
    let profile = synthesize(&psd, v, 600.0 + lag as f64 * dt, dt, 11).unwrap();
    let n = profile.len() - lag;
    let front = &profile[lag..lag + n];
    let rear = &profile[..n];
    let sim = Simulator::with_inputs(&d, &p, dt).unwrap();
    let hist = sim.run_inputs(&[front, rear]).unwrap();
    let iz = sim
        .channels()
        .iter()
        .position(|c| c.name == "seat.z")
        .unwrap();
    let a = &hist.accel[iz][n / 10..];
    let rms_time = (a.iter().map(|x| x * x).sum::<f64>() / a.len() as f64).sqrt();
    let grid = random_grid(2000);
    let road_v = |f: f64| psd.temporal(f, v);
    let coherent = road_spectrum(&d, &p, &road_v, v, &grid).unwrap();
    let rms_freq = coherent.a_rms[iz];
    assert!(
        (rms_time - rms_freq).abs() < 0.05 * rms_freq,
        "time {rms_time} vs spectrum {rms_freq}"
    );
    // The delay matters: at the centre (bounce only) |1 + e^{−iωτ}|² averages 2 over the
    // band against 4 for both supports lifted together (no wheelbase).
    let zero = |_: f64| 0.0;
    let tied = spectrum(
        &d,
        &p,
        &RandomInput {
            x0: &zero,
            z0: &road_v,
        },
        &grid,
    )
    .unwrap()
    .a_rms[iz];
    assert!(
        (tied - rms_freq).abs() > 0.2 * rms_freq,
        "{tied} vs {rms_freq}"
    );
}

#[test]
fn mean_power_of_the_delayed_road_matches_the_bar_closed_form() {
    use seatdyn::power::{DamperSet, PowerOptions};
    use seatdyn::spectral_power::{mean_absorbed_power, Band, Spectrum};
    let d = derive(MODEL, &bar(1200.0, -1200.0));
    let v = 15.0;
    let tau = 2.0 * L / v;
    let opts = PowerOptions {
        dampers: DamperSet::All,
        ..PowerOptions::default()
    };
    // Inside the ISO 8608 PSD's spatial band at 15 m/s (no kink of the PSD in the integral).
    let band = Band::new(0.2, 40.0).unwrap();
    let sp = Spectrum::road(&d, road, v, "road").unwrap();
    let r = mean_absorbed_power(&d, &d.defaults(), &sp, band, &opts, 1e-6).unwrap();
    // Closed form: Δ_f = z + Lθ − u_f, Δ_r = z − Lθ − u_r with the bounce and pitch
    // responses of the first test; P = c ∫ ω² (|Δ_f|² + |Δ_r|²) S df (trapezoid in ln f).
    let n = 200_001;
    let (a, b) = (0.2f64.ln(), 40f64.ln());
    let h = (b - a) / (n - 1) as f64;
    let mut p = 0.0;
    for i in 0..n {
        let f = (a + h * i as f64).exp();
        let w = 2.0 * PI * f;
        let zk = C64::new(K, w * C);
        let (uf, ur) = (C64::new(1.0, 0.0), C64::from_polar(1.0, -w * tau));
        let z = zk * (uf + ur) / (2.0 * zk - w * w * M);
        let th = L * zk * (uf - ur) / (2.0 * L * L * zk - w * w * I);
        let df = z + L * th - uf;
        let dr = z - L * th - ur;
        let end = if i == 0 || i == n - 1 { 0.5 } else { 1.0 };
        p += end * h * f * C * w * w * (df.norm_sqr() + dr.norm_sqr()) * road(f);
    }
    assert!((r.total_w - p).abs() < 2e-5 * p, "{} vs {p}", r.total_w);
    assert_eq!(r.per_source_w.len(), 1);
    // Independent equal spectra on the two supports of the symmetric bar: equal shares.
    let psds: Vec<(usize, seatdyn::spectral_power::Psd)> =
        vec![(0, Box::new(road)), (1, Box::new(road))];
    let ind = Spectrum::per_input(&d, psds, "independent");
    let r2 = mean_absorbed_power(&d, &d.defaults(), &ind, band, &opts, 1e-7).unwrap();
    let (f, b) = (r2.per_source_w[0].1, r2.per_source_w[1].1);
    assert!((f - b).abs() < 1e-9 * f, "{f} vs {b}");
    assert_eq!(r2.per_source_w[0].0, "z_f");
}

#[test]
fn mangled_input_declarations_never_panic() {
    // Random edits to the half car's part file (its inputs, grounds and the elements on
    // them): every result is a model or an error, never a panic.
    let dir = root().join("model-spec/examples");
    let part = std::fs::read_to_string(dir.join("parts/half-car.yaml")).unwrap();
    let start = part.find("inputs:").unwrap();
    let end = part.find("sites:").unwrap();
    let alphabet: &[u8] = b" :-[]{},.#\n0123456789xzkindgroundatpoint_";
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut below = |n: usize| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state % n as u64) as usize
    };
    let mut rejected = 0;
    for _ in 0..300 {
        let mut bytes = part.clone().into_bytes();
        for _ in 0..1 + below(3) {
            let i = start + below(end - start);
            match below(3) {
                0 => {
                    bytes.remove(i);
                }
                1 => bytes.insert(i, alphabet[below(alphabet.len())]),
                _ => bytes[i] = alphabet[below(alphabet.len())],
            }
        }
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let read = |p: &Path| -> std::io::Result<String> {
            if p.ends_with("half-car.yaml") {
                Ok(text.clone())
            } else {
                std::fs::read_to_string(p)
            }
        };
        let ok = std::panic::catch_unwind(|| {
            seatdyn_spec::load_model_with(&dir.join("half-car-seat.yaml"), &read)
                .ok()
                .map(|m| seatdyn_derive::derive(&m).is_ok())
                .unwrap_or(false)
        })
        .unwrap_or_else(|_| panic!("panicked on:\n{text}"));
        if !ok {
            rejected += 1;
        }
    }
    assert!(rejected > 100, "most edits break the spec ({rejected})");
}

/// Issue 27 items 4 and 9: the road height is world +z, so a wheel input declared along
/// −z is driven by minus the road in `power --spectrum road:…` as in `ride` (it was driven
/// against the road: another power); and power from a vertical input is booked under z.
#[test]
fn a_wheel_declared_along_minus_z_follows_the_road_and_books_under_z() {
    use seatdyn::power::{DamperSet, PowerOptions};
    use seatdyn::spectral_power::{mean_absorbed_power, Band, Spectrum};
    let up = derive(MODEL, &bar(1200.0, -1200.0));
    let flipped_text = bar(1200.0, -1200.0).replace(
        "z_r: {kind: displacement, ground: road_r, axis: z,",
        "z_r: {kind: displacement, ground: road_r, angle_deg: -90,",
    );
    assert_ne!(flipped_text, bar(1200.0, -1200.0));
    let down = derive(MODEL, &flipped_text);
    assert_eq!(down.inputs[1].axis, [0.0, -1.0]);
    let opts = PowerOptions {
        dampers: DamperSet::All,
        ..PowerOptions::default()
    };
    let band = Band::new(0.2, 40.0).unwrap();
    let v = 15.0;
    let power = |d: &ModelDescription| {
        let sp = Spectrum::road(d, road, v, "road").unwrap();
        mean_absorbed_power(d, &d.defaults(), &sp, band, &opts, 1e-6).unwrap()
    };
    let (a, b) = (power(&up), power(&down));
    // The same physical motion of the rear ground either way: the same power.
    assert!(
        (a.total_w - b.total_w).abs() < 1e-12 * a.total_w,
        "{} vs {}",
        a.total_w,
        b.total_w
    );
    // The road is vertical: all of it under z.
    assert_eq!(a.per_axis_w, [0.0, a.total_w]);
    // `ride`'s coherent spectrum agrees on the sign.
    let grid = random_grid(400);
    let ra = road_spectrum(&up, &up.defaults(), &road, v, &grid).unwrap();
    let rb = road_spectrum(&down, &down.defaults(), &road, v, &grid).unwrap();
    // (ride counts the occupant's dampers, which this bar has none of: compare the motion.)
    for (x, y) in ra.dof_rms.iter().zip(&rb.dof_rms) {
        assert!(
            (x.0 - y.0).abs() <= 1e-12 * x.0 && (x.1 - y.1).abs() <= 1e-12 * x.1,
            "{x:?} vs {y:?}"
        );
    }
    // One spectrum per named input: vertical inputs (either sign) under z.
    let psds: Vec<(usize, seatdyn::spectral_power::Psd)> =
        vec![(0, Box::new(road)), (1, Box::new(road))];
    let ind = Spectrum::per_input(&down, psds, "independent");
    let r = mean_absorbed_power(&down, &down.defaults(), &ind, band, &opts, 1e-7).unwrap();
    assert_eq!(
        r.per_axis_w[0], 0.0,
        "a vertical input booked under x: {:?}",
        r.per_axis_w
    );
    assert!((r.per_axis_w[1] - r.total_w).abs() < 1e-12 * r.total_w);
}
