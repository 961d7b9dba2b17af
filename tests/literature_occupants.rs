//! The literature occupants of thesis section 1.3, checked against hand-built matrices.
//!
//! Every number below is typed from the thesis's text and Tables 1.4/1.5 (masses in kg,
//! stiffnesses in N/m, damping in N s/m), not from the specs: each model's M, K and C on the
//! hard seat are assembled here from the printed topology as a plain chain of springs, and
//! its natural frequencies come from that hand-built `K φ = ω² M φ`. The seat-borne masses
//! the text puts in rigid contact with the seat are checked on the cushion, where they add
//! to the cushion's mass.

use nalgebra::{DMatrix, SymmetricEigen};
use std::f64::consts::PI;

/// A spring-damper set `(a, b, k, c)`.
type Set = (usize, Option<usize>, f64, f64);

/// A hand model: moving masses and spring-damper sets `(a, b, k, c)` between mass `a` and
/// mass `b` (`None` = the seat pan, which on the hard seat is the floor).
struct Hand {
    name: &'static str,
    masses: Vec<f64>,
    sets: Vec<Set>,
    /// Mass in rigid contact with the seat (moves with the seat pan).
    seat_borne: f64,
}

fn hand_models() -> Vec<Hand> {
    vec![
        // Coermann (1962): m = 56.8, k = 75000, C = 3840.
        Hand {
            name: "coermann1",
            masses: vec![56.8],
            sets: vec![(0, None, 75000.0, 3840.0)],
            seat_borne: 0.0,
        },
        // Wei & Griffin (1998) one-DOF: m0 = 7.8 on the seat, m1 = 43.4, k = 44130, C = 1485.
        Hand {
            name: "wei-griffin1",
            masses: vec![43.4],
            sets: vec![(0, None, 44130.0, 1485.0)],
            seat_borne: 7.8,
        },
        // Wei & Griffin (1998) two-DOF: m0 = 6.7 on the seat; m1 = 33.4 and m2 = 10.7, each on
        // its own set from the seat-borne mass (seatdyn's reading, docs/decisions.md).
        Hand {
            name: "wei-griffin2",
            masses: vec![33.4, 10.7],
            sets: vec![(0, None, 35776.0, 761.0), (1, None, 38374.0, 458.0)],
            seat_borne: 6.7,
        },
        // Allen (1978): body m1 = 51.3 on the seat (k1 = 74300, C1 = 2807), head m2 = 5.5 on
        // the body (k2 = 41000, C2 = 318).
        Hand {
            name: "allen2",
            masses: vec![51.3, 5.5],
            sets: vec![(0, None, 74300.0, 2807.0), (1, Some(0), 41000.0, 318.0)],
            seat_borne: 0.0,
        },
        // Suggs et al. (1969): lower torso 15.3 and upper torso 36 joined rigidly (k2, C2
        // infinite) on the seat (k1 = 40900, C1 = 2806); head 5.5 on the torso (k3 = 74300,
        // C3 = 318).
        Hand {
            name: "suggs3",
            masses: vec![15.3 + 36.0, 5.5],
            sets: vec![(0, None, 40900.0, 2806.0), (1, Some(0), 74300.0, 318.0)],
            seat_borne: 0.0,
        },
        // Wan & Schimmels (1995), Table 1.4: m1..m4 = 36, 5.5, 15, 4.17; sets k1 seat-m1,
        // k2 m1-m2, k3 m2-m3, k4 m1-m3, k5 m3-m4 (seatdyn's reading, docs/decisions.md).
        Hand {
            name: "wan-schimmels4",
            masses: vec![36.0, 5.5, 15.0, 4.17],
            sets: vec![
                (0, None, 49340.0, 2475.0),
                (1, Some(0), 20000.0, 330.0),
                (2, Some(1), 10000.0, 200.0),
                (2, Some(0), 134400.0, 250.0),
                (3, Some(2), 192000.0, 909.1),
            ],
            seat_borne: 0.0,
        },
        // Boileau & Rakheja (1998), Table 1.5: seat-m1-m2-m3-m4 in series.
        Hand {
            name: "boileau-rakheja4",
            masses: vec![12.78, 8.62, 28.49, 5.31],
            sets: vec![
                (0, None, 90000.0, 2064.0),
                (1, Some(0), 162800.0, 4585.0),
                (2, Some(1), 183000.0, 4750.0),
                (3, Some(2), 310000.0, 400.0),
            ],
            seat_borne: 0.0,
        },
    ]
}

/// Assemble `Σ k (e_a − e_b)(e_a − e_b)ᵀ` from the sets (`which` picks k or c).
fn assemble(h: &Hand, which: fn(&Set) -> f64) -> DMatrix<f64> {
    let n = h.masses.len();
    let mut m = DMatrix::zeros(n, n);
    for s in &h.sets {
        let v = which(s);
        m[(s.0, s.0)] += v;
        if let Some(b) = s.1 {
            m[(b, b)] += v;
            m[(s.0, b)] -= v;
            m[(b, s.0)] -= v;
        }
    }
    m
}

/// Natural frequencies (Hz, ascending) of `K φ = ω² M φ` with diagonal `M`.
fn frequencies(m: &[f64], k: &DMatrix<f64>) -> Vec<f64> {
    let n = m.len();
    let s = DMatrix::from_fn(n, n, |i, j| k[(i, j)] / (m[i] * m[j]).sqrt());
    let mut f: Vec<f64> = SymmetricEigen::new(s)
        .eigenvalues
        .iter()
        .map(|w2| w2.max(0.0).sqrt() / (2.0 * PI))
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn hard_seat_matrices_equal_the_printed_models() {
    for h in hand_models() {
        let name = format!("{}-hard", h.name);
        let d = seatdyn_models::by_name(&name).unwrap_or_else(|| panic!("{name} is built in"));
        assert_eq!(
            d.n_dof(),
            h.masses.len(),
            "{name}: one vertical DOF per mass"
        );
        let mats = d.matrices(&d.defaults());
        let k = assemble(&h, |s| s.2);
        let c = assemble(&h, |s| s.3);
        for i in 0..h.masses.len() {
            assert!(close(mats.m[(i, i)], h.masses[i], 1e-14), "{name} M[{i}]");
            for j in 0..h.masses.len() {
                let tol = 1e-12 * k[(i, i)];
                assert!(
                    (mats.k[(i, j)] - k[(i, j)]).abs() <= tol,
                    "{name} K[{i},{j}]"
                );
                assert!(
                    (mats.c[(i, j)] - c[(i, j)]).abs() <= 1e-12 * c[(i, i)],
                    "{name} C[{i},{j}]"
                );
            }
        }
        // No invented fore-aft or rotational freedom.
        assert!(d.dofs.iter().all(|x| x.kind == seatdyn_core::DofKind::Z));
    }
}

#[test]
fn hard_seat_natural_frequencies_match_a_hand_calculation() {
    for h in hand_models() {
        let name = format!("{}-hard", h.name);
        let d = seatdyn_models::by_name(&name).unwrap();
        let want = frequencies(&h.masses, &assemble(&h, |s| s.2));
        let mut got: Vec<f64> = seatdyn::modes::modes(&d, &d.defaults())
            .undamped
            .iter()
            .map(|m| m.freq_hz)
            .collect();
        got.sort_by(f64::total_cmp);
        assert_eq!(got.len(), want.len(), "{name}");
        for (g, w) in got.iter().zip(&want) {
            assert!(close(*g, *w, 1e-9), "{name}: {g} Hz vs hand {w} Hz");
        }
    }
    // The one-DOF closed form, as a check on the check: f = √(k/m)/2π.
    let f = (75000.0f64 / 56.8).sqrt() / (2.0 * PI);
    let d = seatdyn_models::by_name("coermann1-hard").unwrap();
    let got = seatdyn::modes::modes(&d, &d.defaults()).undamped[0].freq_hz;
    assert!(close(got, f, 1e-12), "{got} vs {f}");
}

#[test]
fn seat_borne_masses_move_with_the_cushion() {
    // The cushion seat (Table 2.3): seat cushion 3 kg on K_cv1 = 20000 N/m to the rigid
    // frame. The vertical chain is the cushion (3 kg plus the seat-borne mass) below the
    // occupant; the fore-aft and backrest-cushion modes are separate.
    let (m_c, k_cv1) = (3.0, 20000.0);
    for h in hand_models() {
        let name = format!("{}-cushions", h.name);
        let d = seatdyn_models::by_name(&name).unwrap();
        let n = h.masses.len() + 1;
        let mut masses = vec![m_c + h.seat_borne];
        masses.extend(&h.masses);
        let mut k = DMatrix::zeros(n, n);
        k[(0, 0)] = k_cv1;
        let occ = assemble(&h, |s| s.2);
        for i in 0..h.masses.len() {
            for j in 0..h.masses.len() {
                k[(i + 1, j + 1)] += occ[(i, j)];
            }
        }
        // Sets to the seat pan now pull on the cushion.
        for s in h.sets.iter().filter(|s| s.1.is_none()) {
            k[(0, 0)] += s.2;
            k[(0, s.0 + 1)] -= s.2;
            k[(s.0 + 1, 0)] -= s.2;
        }
        let want = frequencies(&masses, &k);
        let got: Vec<f64> = seatdyn::modes::modes(&d, &d.defaults())
            .undamped
            .iter()
            .map(|m| m.freq_hz)
            .collect();
        for w in &want {
            assert!(
                got.iter().any(|g| close(*g, *w, 1e-9)),
                "{name}: hand frequency {w} Hz not among {got:?}"
            );
        }
        let zc = d.dof_index("z_c").unwrap();
        let mats = d.matrices(&d.defaults());
        assert!(close(mats.m[(zc, zc)], m_c + h.seat_borne, 1e-14), "{name}");
    }
}

#[test]
fn on_the_hard_seat_a_seat_borne_mass_moves_with_the_floor() {
    let d = seatdyn_models::by_name("wei-griffin1-hard").unwrap();
    assert_eq!(d.carried.len(), 1);
    assert_eq!(d.carried[0].carrier, None, "the hard seat pan is the floor");
    assert!(close(d.defaults()[d.carried[0].mass], 7.8, 0.0));
    // The dynamics are the upper body's alone.
    assert_eq!(d.n_dof(), 1);
}
