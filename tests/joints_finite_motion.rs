//! Ideal joints at finite motion (issue 22 item 3): the static equilibrium of the scissor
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
