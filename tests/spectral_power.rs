//! Mean absorbed power for a spectrum, against a classical closed form: a linear system
//! excited through its base by white acceleration of one-sided PSD `S_a` ((m/s²)²/Hz)
//! absorbs, in all its dampers together, the power the base puts in, `S_a Σ m_i / 4` —
//! whatever its springs and dampers (the white-noise input power `π S_F bᵀ M⁻¹ b` with
//! `b = M 1`, converted from a two-sided per-rad/s to a one-sided per-Hz PSD). Also: the
//! result does not depend on the grid.

use seatdyn::power::{DamperSet, PowerOptions};
use seatdyn::spectral_power::{mean_absorbed_power, Band, Spectrum};

fn white_z(s_a: f64) -> Spectrum<'static> {
    Spectrum::white_acceleration(s_a, [0.0, 1.0])
}

#[test]
fn white_base_acceleration_power_is_a_quarter_of_mass_times_psd() {
    // The vertical literature occupants on the hard seat: every damper is the occupant's,
    // and the moving masses are (thesis §1.3): Coermann 56.8; Allen 51.3 + 5.5;
    // Suggs 15.3 + 36 + 5.5; Wan & Schimmels 36 + 5.5 + 15 + 4.17; Boileau & Rakheja
    // 12.78 + 8.62 + 28.49 + 5.31; Wei & Griffin 43.4 (m0 rides on the floor).
    let cases = [
        ("coermann1-hard", 56.8),
        ("allen2-hard", 51.3 + 5.5),
        ("suggs3-hard", 15.3 + 36.0 + 5.5),
        ("wan-schimmels4-hard", 36.0 + 5.5 + 15.0 + 4.17),
        ("boileau-rakheja4-hard", 12.78 + 8.62 + 28.49 + 5.31),
        ("wei-griffin1-hard", 43.4),
        ("wei-griffin2-hard", 33.4 + 10.7),
    ];
    let s_a = 0.1;
    for (name, mass) in cases {
        let d = seatdyn_models::by_name(name).unwrap();
        let opts = PowerOptions {
            dampers: DamperSet::All,
            ..Default::default()
        };
        let band = Band::new(1e-4, 1e6).unwrap();
        let p = mean_absorbed_power(&d, &d.defaults(), &white_z(s_a), band, &opts, 1e-8).unwrap();
        let want = s_a * mass / 4.0;
        assert!(
            (p.total_w / want - 1.0).abs() < 1e-4,
            "{name}: {} W vs {want} W",
            p.total_w
        );
        assert_eq!(p.per_axis_w[0], 0.0, "no fore-aft input");
    }
}

#[test]
fn refining_the_grid_changes_the_mean_power_by_less_than_a_tenth_of_a_percent() {
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let band = Band::new(0.5, 80.0).unwrap();
    let both = Spectrum::white_acceleration(0.1, [1.0, 1.0]);
    let opts = PowerOptions {
        weighted: true,
        ..Default::default()
    };
    let coarse = mean_absorbed_power(&d, &d.defaults(), &both, band, &opts, 1e-3).unwrap();
    let fine = mean_absorbed_power(&d, &d.defaults(), &both, band, &opts, 1e-9).unwrap();
    assert!(fine.points > coarse.points);
    assert!(
        (coarse.total_w / fine.total_w - 1.0).abs() < 1e-3,
        "{} vs {}",
        coarse.total_w,
        fine.total_w
    );
    // The per-axis split adds up, and both axes contribute on the planar human.
    let [x, z] = fine.per_axis_w;
    assert!(x > 0.0 && z > 0.0);
    assert!(((x + z) / fine.total_w - 1.0).abs() < 1e-12);
}

#[test]
fn the_tone_sum_grows_with_the_number_of_tones_the_mean_power_does_not() {
    // The thesis's tone sum at 1 Hz and 0.25 Hz steps differs about fourfold; the mean
    // power for the matching spectrum is one number.
    use seatdyn::power::{absorbed_power, Amplitude};
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let p = d.defaults();
    let opts = PowerOptions {
        amplitude: Amplitude::Acceleration(1.0),
        ..Default::default()
    };
    let coarse = absorbed_power(&d, &p, &seatdyn::frf::grid(1.0, 20.0, 1.0), &opts).total();
    let fine = absorbed_power(&d, &p, &seatdyn::frf::grid(1.0, 20.0, 0.25), &opts).total();
    assert!(fine / coarse > 3.5, "{fine} vs {coarse}");
}
