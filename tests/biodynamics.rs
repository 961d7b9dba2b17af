//! Apparent mass and seat-to-head transmissibility from the tagged sites, checked against
//! independent computations: a direct complex solve of `(K − ω²M + iωC) q = (f_k + iω f_c) u`
//! assembled here from `M, C, K, f_c`, Newton's second law on the occupant (the seat-pan force
//! is the sum of the occupant's mass × acceleration when nothing else touches it), and the
//! static seat reaction under gravity for the low-frequency limit.

use nalgebra::{DMatrix, DVector};
use seatdyn::biodynamic::biodynamics;
use seatdyn::C64;
use seatdyn_core::ModelDescription;
use std::f64::consts::PI;

/// Response to unit floor displacement along `axis` by a dense complex LU of our own.
fn direct(d: &ModelDescription, p: &[f64], f: f64, axis: usize) -> DVector<C64> {
    let m = d.matrices(p);
    let w = 2.0 * PI * f;
    let n = d.n_dof();
    let z = DMatrix::from_fn(n, n, |i, j| {
        C64::new(m.k[(i, j)] - w * w * m.m[(i, j)], w * m.c[(i, j)])
    });
    let rhs = DVector::from_fn(n, |i, _| {
        C64::new(m.f_c[(i, axis)], w * m.f_c[(i, axis + 2)])
    });
    z.lu().solve(&rhs).expect("regular")
}

fn close(a: C64, b: C64, rel: f64) -> bool {
    (a - b).norm() <= rel * b.norm().max(1e-12)
}

#[test]
fn apparent_mass_is_the_occupants_inertia_on_the_hard_seat() {
    // A vertical occupant on the hard seat touches nothing but the seat pan, so the seat
    // force is Σ m_i ü_i and the apparent mass Σ m_i q_i (per unit floor displacement).
    for name in [
        "coermann1-hard",
        "allen2-hard",
        "suggs3-hard",
        "wan-schimmels4-hard",
        "boileau-rakheja4-hard",
    ] {
        let d = seatdyn_models::by_name(name).unwrap();
        let p = d.defaults();
        let freq = [0.5, 2.0, 4.5, 7.0, 13.0];
        let b = biodynamics(&d, &p, &freq).unwrap();
        let mm = d.mass_matrix(&p);
        for (j, &f) in freq.iter().enumerate() {
            let q = direct(&d, &p, f, 1);
            let want: C64 = (0..d.n_dof()).map(|i| q[i] * mm[(i, i)]).sum();
            assert!(
                close(b.apparent_mass[1][j], want, 1e-9),
                "{name} {f} Hz: {} vs {want}",
                b.apparent_mass[1][j]
            );
            // The hard seat pan is the floor: driving point and floor ratios coincide.
            assert!(close(b.apparent_mass_seat[1][j], want, 1e-9));
            let w = 2.0 * PI * f;
            let z = want * C64::new(0.0, w);
            assert!(close(b.impedance[1][j], z, 1e-9), "{name}: F/v = iω F/a");
            // Seat-to-head: the head's vertical response over the floor's.
            if let Some(head) = d.site(seatdyn_core::SiteTag::Head) {
                let hz: C64 = head.z_row.iter().map(|&(i, k)| q[i] * k).sum();
                let t = b.stht.as_ref().unwrap();
                assert!(close(t[1][1][j], hz, 1e-9), "{name} STHT zz");
            } else {
                assert!(b.stht.is_none());
            }
        }
    }
}

#[test]
fn a_seat_borne_mass_counts_in_the_apparent_mass() {
    // Wei & Griffin: m0 = 7.8 kg moves with the seat pan. Low-frequency limit: the printed
    // total 51.2 kg; on the cushion, the seat force is m1 ü1 + m0 ü_cushion.
    let d = seatdyn_models::by_name("wei-griffin1-hard").unwrap();
    let b = biodynamics(&d, &d.defaults(), &[1e-4]).unwrap();
    assert!((b.apparent_mass[1][0].norm() - 51.2).abs() < 1e-6);
    let d = seatdyn_models::by_name("wei-griffin1-cushions").unwrap();
    let p = d.defaults();
    let (z1, zc) = (d.dof_index("z1").unwrap(), d.dof_index("z_c").unwrap());
    for f in [0.7, 3.0, 6.0, 11.0] {
        let q = direct(&d, &p, f, 1);
        let want = q[z1] * 43.4 + q[zc] * 7.8;
        let b = biodynamics(&d, &p, &[f]).unwrap();
        assert!(close(b.apparent_mass[1][0], want, 1e-9), "{f} Hz");
        // Driving point: over the cushion's own motion.
        assert!(close(b.apparent_mass_seat[1][0], want / q[zc], 1e-9));
    }
}

#[test]
fn the_low_frequency_apparent_mass_is_the_seat_supported_static_mass() {
    // The 14-DOF human on the hard seat: the feet (J1) carry part of the weight, so the
    // apparent mass tends to the static reaction of the seat contacts c1, c2 under gravity,
    // computed here from K q = −M g and the element table.
    let d = seatdyn_models::by_name("case1-21").unwrap();
    let p = d.defaults();
    let m = d.matrices(&p);
    let g = DVector::from_vec(d.gravity_load(&p, 1.0));
    let qs = m.k.clone().lu().solve(&g).unwrap();
    let seat = d.site(seatdyn_core::SiteTag::SeatPan).unwrap();
    let supported: f64 = d
        .elements
        .iter()
        .filter(|e| seat.groups.contains(&e.group))
        .map(|e| {
            let delta: f64 = e.dof_row.iter().map(|&(i, r)| r * qs[i]).sum();
            -p[e.stiffness().unwrap()] * delta * e.axis[1]
        })
        .sum();
    let total: f64 = d.bodies.iter().map(|b| p[b.mass]).sum();
    assert!(
        supported > 0.3 * total && supported < total,
        "{supported} of {total} kg"
    );
    let b = biodynamics(&d, &p, &[1e-5]).unwrap();
    let am = b.apparent_mass[1][0];
    assert!(
        (am.re - supported).abs() < 1e-3 * supported,
        "{am} kg vs static {supported} kg"
    );
}

#[test]
fn fore_aft_apparent_mass_of_the_planar_human() {
    // Fore-aft input: the seat-pan force along x, checked element by element against the
    // direct solve (the contacts c1, c2 on the floor).
    let d = seatdyn_models::by_name("case1-21").unwrap();
    let p = d.defaults();
    for f in [1.0, 4.0] {
        let q = direct(&d, &p, f, 0);
        let w = 2.0 * PI * f;
        let force: C64 = d
            .elements
            .iter()
            .filter(|e| e.group == "c1" || e.group == "c2")
            .map(|e| {
                let delta: C64 = e.dof_row.iter().map(|&(i, r)| q[i] * r).sum::<C64>()
                    + C64::new(e.input_row[0], 0.0);
                let z = C64::new(
                    e.stiffness().map_or(0.0, |i| p[i]),
                    w * e.damping().map_or(0.0, |i| p[i]),
                );
                -z * delta * e.axis[0]
            })
            .sum();
        let b = biodynamics(&d, &p, &[f]).unwrap();
        assert!(
            close(b.apparent_mass[0][0], force / (-w * w), 1e-9),
            "{f} Hz"
        );
    }
}

#[test]
fn models_without_a_seat_pan_are_refused_with_the_key_to_add() {
    let mut d = seatdyn_models::by_name("case1-21").unwrap();
    d.sites.clear();
    let e = biodynamics(&d, &d.defaults(), &[1.0]).unwrap_err();
    assert!(e.to_string().contains("seat_pan"), "{e}");
}

#[test]
fn literature_occupants_weigh_their_printed_total_mass_on_the_hard_seat() {
    // Thesis §1.3 prints each model's total mass; at low frequency the seat carries all of
    // it (nothing else supports these occupants), seat-borne masses included.
    for (name, total) in [
        ("coermann1-hard", 56.8),
        ("wei-griffin1-hard", 51.2),
        ("wei-griffin2-hard", 50.8),
        ("allen2-hard", 56.8),
        ("suggs3-hard", 56.8),
        ("wan-schimmels4-hard", 60.67),
        ("boileau-rakheja4-hard", 55.2),
    ] {
        let d = seatdyn_models::by_name(name).unwrap();
        let b = biodynamics(&d, &d.defaults(), &[1e-4]).unwrap();
        let m = b.apparent_mass[1][0];
        // The printed totals are rounded to the printed digits.
        assert!(
            (m.re - total).abs() < 0.02,
            "{name}: {m} kg vs printed {total} kg"
        );
        assert!(m.im.abs() < 1e-3, "{name}: {m}");
    }
}
