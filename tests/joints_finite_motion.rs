//! Ideal joints at finite motion (issue 22 items 2 and 3): the static equilibrium of the scissor
//! seat `scissor-pinned.yaml` under its occupant's weight, with the joints held exactly,
//! against the scissor's minimal-coordinate closed form written here.
//!
//! On a rigid, level base (the mounts made 10¹⁰ N/m, so the base moves by 10⁻⁷ m) the
//! mechanism has one coordinate, the link angle φ: the top's height over the base pivots is
//! `H = L sin φ` (L the pivot-to-roller length of a link, √(300² + 180²) mm), the top stays
//! level and above the base's pivot, both link CGs sit at the links' common middle. The
//! suspension spring is vertical between the top and the base (both ends at x = 0, so its
//! deflection is `H₀ − H`), and the weights all act on H: the top and the occupant whole,
//! each link's CG moving by half of H. So `V(H) = ½ K_s (H₀ − H)² + g (m_top + m_link +
//! m_occ) H` and the equilibrium is `H₀ − H = g (m_top + m_link + m_occ) / K_s`, exactly,
//! whatever φ does; the links turn by `asin(H/L) − asin(H₀/L)` and their CGs move
//! fore-aft by `(L cos φ − L cos φ₀)/2` — which the linearised joints get wrong at this
//! stroke (they keep the link CGs where they were and turn the links by ΔH / 300 mm).

use seatdyn_suite::*;
use std::path::Path;

const PINNED: &str = "model-spec/examples/scissor-pinned.yaml";
const G: f64 = 9.80665;

#[test]
fn the_scissor_settles_where_its_closed_form_says_with_the_pins_held() {
    let d = derive_spec(Path::new(PINNED)).description;
    let mut p = d.defaults();
    let par = |name: &str| d.param_index(name).unwrap();
    p[par("K_mount")] = 1e10;
    let eq = seatdyn::statics::solve(&d, &p, G).expect("the scissor has an equilibrium");
    let red = d.reduction.as_ref().unwrap();
    let full = |name: &str| {
        let i = red.full_dofs.iter().position(|f| f.name == name).unwrap();
        eq.q_full[i]
    };
    // The closed form.
    let (h0, half) = (0.18, 0.15);
    let l = (0.3f64 * 0.3 + h0 * h0).sqrt();
    let weight = G * (p[par("m_top")] + p[par("m_link")] + p[par("m_occ")]);
    let h = h0 - weight / p[par("K_s")];
    let (phi0, phi) = ((h0 / l).asin(), (h / l).asin());
    let dx_link = 0.5 * l * (phi.cos() - phi0.cos());
    let sag_cushion = G * p[par("m_occ")] / (2.0 * p[par("K_cz")]);
    let base = 1e-6; // the base's own motion on 10^10 N/m mounts, with margin
    let expect = [
        ("z_top", h - h0),
        ("x_top", 0.0),
        ("th_top", 0.0),
        ("th_a", phi - phi0),
        ("th_b", phi0 - phi),
        ("x_a", dx_link),
        ("x_b", dx_link),
        ("z_a", 0.5 * (h - h0)),
        ("z_b", 0.5 * (h - h0)),
        ("z_occ", h - h0 - sag_cushion),
    ];
    for (name, want) in expect {
        let got = full(name);
        assert!(
            (got - want).abs() < base,
            "{name}: {got} from the statics, {want} from the closed form"
        );
    }
    // A stroke at which the linearised joints are visibly wrong (so this tests the exact
    // conditions, not the reduction): they would turn link a by ΔH / 300 mm.
    assert!(((h - h0) / 0.3 - (phi - phi0)).abs() > 0.01);
    assert!(
        dx_link.abs() > 0.01,
        "the link CGs move {dx_link} m fore-aft"
    );
    // Every joint holds exactly: pins coincide, rollers stay on their rails.
    let bodies = |name: &str| d.bodies.iter().find(|b| b.name == name).unwrap();
    let pos = |body: &str, pt: [f64; 2]| {
        let b = bodies(body);
        let short = &body[body.len() - 1..];
        let (name_x, name_z, name_t) = match body {
            "base" | "top" => (
                format!("x_{body}"),
                format!("z_{body}"),
                format!("th_{body}"),
            ),
            _ => (
                format!("x_{short}"),
                format!("z_{short}"),
                format!("th_{short}"),
            ),
        };
        let (x, z, t) = (full(&name_x), full(&name_z), full(&name_t));
        let (dx, dz) = (pt[0] - b.cg[0], pt[1] - b.cg[1]);
        [
            b.cg[0] + x + t.cos() * dx - t.sin() * dz,
            b.cg[1] + z + t.sin() * dx + t.cos() * dz,
        ]
    };
    let (low, high) = (0.04, 0.22);
    let pins = [
        (("link_a", [-half, low]), ("base", [-half, low])),
        (("link_b", [-half, high]), ("top", [-half, high])),
        (("link_b", [0.0, 0.13]), ("link_a", [0.0, 0.13])),
    ];
    for ((b1, p1), (b2, p2)) in pins {
        let (a, b) = (pos(b1, p1), pos(b2, p2));
        let gap = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt();
        assert!(gap < 1e-12, "pin {b1}-{b2} opens by {gap} m");
    }
    // Rollers: link a's upper end on the top's rail (its x axis), link b's lower end on
    // the base's.
    for (link, pt, rail, at) in [
        ("link_a", [half, high], "top", [half, high]),
        ("link_b", [half, low], "base", [half, low]),
    ] {
        let (a, r) = (pos(link, pt), pos(rail, at));
        let t = full(&format!("th_{rail}"));
        let across = -t.sin() * (a[0] - r[0]) + t.cos() * (a[1] - r[1]);
        assert!(
            across.abs() < 1e-12,
            "{link} leaves the {rail} rail by {across} m"
        );
    }
    // The reported DOFs are the kept coordinates.
    for (i, dof) in d.dofs.iter().enumerate() {
        assert_eq!(eq.q[i], full(&dof.name), "{}", dof.name);
    }
}

/// `--gravity` on the scissor: the linear model about the loaded mechanism. Moving the
/// top alone (base held), each link's CG rises by half of it and moves fore-aft by
/// `d(L cos φ / 2)/dH = −tan φ / 2`, and each link turns by `dφ/dH = 1/(L cos φ)`, so the
/// top's mass entry is `m_top + 2 m_link (1 + tan²φ)/4 + 2 I_link/(L cos φ)²` at the
/// loaded φ; the potential along H is exactly quadratic, so its stiffness entry is
/// `K_s` plus the two cushion contacts' `2 K_cz`.
#[test]
fn the_scissor_linearised_about_its_loaded_posture_has_the_closed_form_mass_and_stiffness() {
    let d = derive_spec(Path::new(PINNED)).description;
    let mut p = d.defaults();
    let par = |name: &str| d.param_index(name).unwrap();
    p[par("K_mount")] = 1e10;
    let (loaded, eq) = seatdyn::statics::linearise(&d, &p, G).unwrap();
    let iz = d.dof_index("z_top").unwrap();
    let (h0, l) = (0.18f64, (0.3f64 * 0.3 + 0.18 * 0.18).sqrt());
    let (m_top, m_link, i_link) = (p[par("m_top")], p[par("m_link")], p[par("I_link")]);
    let mass = |h: f64| {
        let phi = (h / l).asin();
        m_top
            + 2.0 * m_link * (1.0 + phi.tan().powi(2)) / 4.0
            + 2.0 * i_link / (l * phi.cos()).powi(2)
    };
    let h = h0 + eq.q[iz];
    let m = loaded.mass_matrix(&p)[(iz, iz)];
    assert!((m - mass(h)).abs() < 1e-6 * m, "{m} vs {}", mass(h));
    // The reference model's entry is the same formula at φ₀, visibly different.
    let m_ref = d.mass_matrix(&p)[(iz, iz)];
    assert!(
        (m_ref - mass(h0)).abs() < 1e-9 * m_ref,
        "{m_ref} vs {}",
        mass(h0)
    );
    assert!((m - m_ref).abs() > 1e-3 * m_ref);
    let k = loaded.matrices(&p).k[(iz, iz)];
    let want = p[par("K_s")] + 2.0 * p[par("K_cz")];
    assert!((k - want).abs() < 1e-6 * want, "{k} vs {want}");
}

/// Without weight the equilibrium is the drawn posture exactly, and the linear model about
/// it is the reduced model itself.
#[test]
fn without_weight_the_scissor_stays_drawn_and_linearises_to_its_reduced_model() {
    let d = derive_spec(Path::new(PINNED)).description;
    let p = d.defaults();
    let eq = seatdyn::statics::solve(&d, &p, 0.0).unwrap();
    assert!(eq.q_full.iter().all(|&x| x == 0.0), "{:?}", eq.q_full);
    let (loaded, _) = seatdyn::statics::linearise(&d, &p, 0.0).unwrap();
    let (a, b) = (d.matrices(&p), loaded.matrices(&p));
    for (x, y) in [(&a.m, &b.m), (&a.c, &b.c), (&a.k, &b.k), (&a.f_c, &b.f_c)] {
        let diff = (x - y).amax();
        assert!(diff <= 1e-9 * x.amax(), "{diff}");
    }
}

// ---- `simulate --large-motion` (issue 22 item 2) -------------------------------------

use seatdyn::simulate::{self, Outcome, Request};

/// Floor displacement of a vertical floor acceleration `a sin 2πft` over `t` at `dt`.
fn floor_sine(f: f64, a: f64, dt: f64, t: f64) -> Vec<f64> {
    let w = 2.0 * std::f64::consts::PI * f;
    (0..=(t / dt).round() as usize)
        .map(|k| -a / (w * w) * (w * k as f64 * dt).sin())
        .collect()
}

/// Both kinematics of `d` (parameters `p`) under gravity `g` and floor motion `z0`.
fn both(d: &seatdyn_core::ModelDescription, p: &[f64], g: f64, z0: Vec<f64>) -> [Outcome; 2] {
    let req = Request {
        params: p,
        gravity: g,
        inputs: vec![vec![0.0; z0.len()], z0],
        dt: 1e-3,
        substeps: 2,
    };
    [
        simulate::simulate(d, &req).unwrap(),
        simulate::simulate_large_motion(d, &req).unwrap(),
    ]
}

/// Largest |difference| of the two runs' DOF histories over the largest |response|.
fn gap(o: &[Outcome; 2]) -> (f64, f64) {
    let (mut diff, mut size) = (0.0f64, 0.0f64);
    for (a, b) in o[0].q.iter().zip(&o[1].q) {
        for (x, y) in a.iter().zip(b) {
            diff = diff.max((x - y).abs());
            size = size.max(x.abs());
        }
    }
    (diff, size)
}

/// The largest |value| of each DOF's history.
fn peak(o: &Outcome, i: usize) -> f64 {
    o.q[i].iter().fold(0.0f64, |a, x| a.max(x.abs()))
}

/// Without weight both kinematics start from the drawn reference, and the exact one
/// departs from the linear rows at second order in the motion: the difference of the DOF
/// histories is `c A²` for a floor amplitude A. Two amplitudes a decade apart therefore
/// differ by a factor of 100 (the linear rows are the exact kinematics' first derivatives,
/// so nothing of first order may remain). On a shipped seat (case 3, 20 DOF, the human
/// pitching at four joints) and on the scissor with its pins and roller held exactly.
#[test]
fn large_motion_equals_the_linear_kinematics_at_small_amplitude_to_second_order() {
    for spec in ["model-spec/models/case3-21.yaml", PINNED] {
        let d = derive_spec(Path::new(spec)).description;
        let p = d.defaults();
        let [(d1, s1), (d2, s2)] = [1e-4, 1e-3].map(|a| {
            let o = both(&d, &p, 0.0, floor_sine(2.0, a, 1e-3, 2.0));
            gap(&o)
        });
        // Agreement that scales with the amplitude: relative 1e-5 at 1e-4 m/s^2 (case 3
        // measures 3e-6, the scissor 2e-8).
        assert!(d1 / s1 < 1e-5, "{spec}: relative difference {:e}", d1 / s1);
        let ratio = d2 / d1;
        assert!(
            (90.0..110.0).contains(&ratio),
            "{spec}: the difference grows by {ratio} over a decade of amplitude, not 100 \
             (second order); {d1:e} of {s1:e}, {d2:e} of {s2:e}"
        );
    }
}

/// The flag does something: at large rotation the exact kinematics differ from the
/// linear rows by `c θ²` (the human's pitch of case 3 driven to ~0.05 and ~0.1 rad without
/// weight): doubling the amplitude quadruples the difference of the pitch histories, and
/// at 0.1 rad it is several per cent of the pitch.
#[test]
fn large_motion_differs_from_the_linear_kinematics_by_the_rotation_squared() {
    let d = derive_spec(Path::new("model-spec/models/case3-21.yaml")).description;
    let p = d.defaults();
    let theta: Vec<usize> = (0..d.n_dof())
        .filter(|&i| d.dofs[i].kind == seatdyn_core::DofKind::Theta)
        .collect();
    let run = |a: f64| {
        let o = both(&d, &p, 0.0, floor_sine(2.0, a, 1e-3, 2.0));
        let (mut diff, mut size) = (0.0f64, 0.0f64);
        for &i in &theta {
            size = size.max(peak(&o[0], i));
            for (x, y) in o[0].q[i].iter().zip(&o[1].q[i]) {
                diff = diff.max((x - y).abs());
            }
        }
        (diff, size)
    };
    let ((d1, t1), (d2, t2)) = (run(4.0), run(8.0));
    assert!(t2 > 0.05 && t2 < 0.3, "pitch {t2} rad");
    assert!(d2 / t2 > 0.02, "difference {d2} rad at {t2} rad of pitch");
    let ratio = (d2 / d1) / (t2 / t1).powi(2);
    assert!(
        (0.8..1.25).contains(&ratio),
        "difference {d1:e} at {t1:e} rad and {d2:e} at {t2:e} rad: not ~θ² (ratio {ratio})"
    );
}

/// Statics from `simulate`'s settled state equals `statics`: the scissor under its
/// occupant's weight, the pins and roller held exactly, (a) left alone from the statics'
/// equilibrium it does not move (the dynamic forces and joint reactions balance there to
/// 1e-9 m), and (b) knocked by a 5 mm floor bump it rings down to the same posture: after
/// 20 s every body coordinate within 1e-4 of the motion's peak and 1e-8 m of statics.
#[test]
fn the_settled_large_motion_run_is_the_statics_equilibrium() {
    let d = derive_spec(Path::new(PINNED)).description;
    let p = d.defaults();
    let eq = seatdyn::statics::solve(&d, &p, G).unwrap();
    let dt = 1e-3;
    let run = |z0: Vec<f64>| {
        let req = Request {
            params: &p,
            gravity: G,
            inputs: vec![vec![0.0; z0.len()], z0],
            dt,
            substeps: 2,
        };
        simulate::simulate_large_motion(&d, &req).unwrap()
    };
    let still = run(vec![0.0; 1001]);
    for (i, dof) in d.dofs.iter().enumerate() {
        assert!(
            peak(&still, i) < 1e-9,
            "{}: moves by {:e} at rest",
            dof.name,
            peak(&still, i)
        );
    }
    let bump: Vec<f64> = (0..=20_000)
        .map(|k| {
            let t = k as f64 * dt;
            let w = 2.0 * std::f64::consts::PI / 0.2;
            if t < 0.2 {
                0.0025 * (1.0 - (w * t).cos())
            } else {
                0.0
            }
        })
        .collect();
    let o = run(bump);
    for (i, dof) in d.dofs.iter().enumerate() {
        let settled = o.q_static[i] + o.q[i].last().unwrap();
        let off = (settled - eq.q[i]).abs();
        assert!(
            off < 1e-8 && off < 1e-4 * peak(&o, i).max(1e-9),
            "{}: settles at {settled:e}, statics {:e} (peak motion {:e})",
            dof.name,
            eq.q[i],
            peak(&o, i)
        );
    }
}

/// The exact dynamics about the loaded posture are the statics' linear model there: the
/// scissor under its occupant, driven by a 1e-3 m/s² floor sine at 3 Hz, settles on the
/// steady response the frequency response of `statics::linearise` (the mechanism's
/// tangent `T*`, the preloads' and the joints' reactions' geometric stiffness) predicts,
/// to 2e-4 of it (4e-5 measured: the trapezoidal phase error and what is left of the
/// start) — where the default kinematics, whose rows stay at the drawn reference, are off
/// by the sag's change of geometry (6e-3 measured; more than 1e-3 asserted).
#[test]
fn small_motion_about_the_loaded_scissor_is_its_linearised_frequency_response() {
    let d = derive_spec(Path::new(PINNED)).description;
    let p = d.defaults();
    let (lin, _) = seatdyn::statics::linearise(&d, &p, G).unwrap();
    let (f, a, dt, t) = (3.0, 1e-3, 1e-3, 16.0);
    let w = 2.0 * std::f64::consts::PI * f;
    let frf = seatdyn::frf::FrequencyResponse::compute(&lin, &p, &[f], seatdyn::frf::Input::z0());
    let o = both(&d, &p, G, floor_sine(f, a, dt, t));
    // Least squares of the last 2 s (six periods) on cos ωt, sin ωt: q = Re(c e^{iωt}).
    let window: Vec<usize> = (((t - 2.0) / dt) as usize..o[1].q[0].len()).collect();
    let fit = |h: &[f64]| -> (f64, f64) {
        let (mut cc, mut ss, mut cs, mut yc, mut ys) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for &k in &window {
            let (s, c) = (w * k as f64 * dt).sin_cos();
            (cc, ss, cs, yc, ys) = (
                cc + c * c,
                ss + s * s,
                cs + c * s,
                yc + h[k] * c,
                ys + h[k] * s,
            );
        }
        let det = cc * ss - cs * cs;
        let (al, be) = ((yc * ss - ys * cs) / det, (ys * cc - yc * cs) / det);
        // c = α − iβ; per unit floor displacement Z = i a/ω².
        let z = a / (w * w);
        (-be / z, -al / z)
    };
    for name in ["z_top", "z_occ"] {
        let i = d.dofs.iter().position(|x| x.name == name).unwrap();
        let h = frf.dof(i)[0];
        for (kin, out) in ["linear", "large"].iter().zip(&o) {
            let (re, im) = fit(&out.q[i]);
            let rel = (re - h.re).hypot(im - h.im) / h.norm();
            if *kin == "large" {
                assert!(rel < 2e-4, "{name}: {rel:e} from the linearised response");
            } else {
                assert!(
                    rel > 1e-3,
                    "{name}: the drawn reference's rows agree to {rel:e}?"
                );
            }
        }
    }
}
