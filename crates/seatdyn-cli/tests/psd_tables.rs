//! PSD tables are read by their header's units (hostile-input round, session 8): a table in
//! g²/Hz was read as (m/s²)²/Hz (96× too little power), any header was accepted (a road
//! profile as a floor PSD), and a table outside the band or of zeros gave 0 W.

use crate::common::{json, seatdyn};

fn table(dir: &std::path::Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

fn power(psd: &str) -> f64 {
    let exc = format!("psd:{psd}");
    let j = json(&[
        "power",
        "case3-21",
        "--excitation",
        &exc,
        "--weighted",
        "--json",
    ]);
    j["mean_power_w"].as_f64().unwrap()
}

#[test]
fn a_psd_table_is_read_in_the_units_its_header_names() {
    let dir = std::env::temp_dir().join(format!("seatdyn-psd-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let g2 = 9.80665_f64.powi(2);
    // The same spectrum in (m/s²)²/Hz, in g²/Hz, and without a header (SI assumed).
    let rows = |k: f64| format!("0.5,{}\n4,{}\n80,{}\n", 0.1 / k, 0.3 / k, 0.02 / k);
    let si = power(&table(
        &dir,
        "si.csv",
        &format!("f_hz,psd_m2_s4_per_hz\n{}", rows(1.0)),
    ));
    let g = power(&table(
        &dir,
        "g.csv",
        &format!("f_hz,psd_g2_per_hz\n{}", rows(g2)),
    ));
    let bare = power(&table(&dir, "bare.csv", &rows(1.0)));
    assert!((g / si - 1.0).abs() < 1e-12, "g²/Hz {g} vs SI {si}");
    assert_eq!(bare, si);
    let refused = |args: &[&str], want: &str| {
        let (ok, _, err) = seatdyn(args);
        assert!(!ok && err.contains(want), "{args:?}: {err}");
    };
    for (name, text, want) in [
        (
            "hdr.csv",
            format!("freq,psd\n{}", rows(1.0)),
            "header `freq,psd`: expected `f_hz,psd_m2_s4_per_hz`",
        ),
        (
            "road.csv",
            "n_cycles_per_m,G_d_m3\n0.1,1e-5\n1,1e-7\n".to_string(),
            "expected `f_hz,psd_m2_s4_per_hz`",
        ),
        (
            "high.csv",
            "f_hz,psd_m2_s4_per_hz\n100,0.1\n200,0.1\n".to_string(),
            "no content in the band",
        ),
        (
            "zero.csv",
            "f_hz,psd_m2_s4_per_hz\n1,0\n2,0\n".to_string(),
            "every PSD value is 0",
        ),
        (
            "twice.csv",
            "f_hz,psd_m2_s4_per_hz\n1,0.1\n1,0.2\n3,0.1\n".to_string(),
            "f_hz = 1 is given twice",
        ),
    ] {
        let exc = format!("psd:{}", table(&dir, name, &text));
        refused(
            &["power", "case3-21", "--excitation", &exc, "--weighted"],
            want,
        );
    }
    // A floor PSD is not a road profile, and a displacement PSD is not an acceleration one.
    let si_path = dir.join("si.csv").display().to_string();
    let road = format!("road:{si_path}:60");
    refused(
        &["power", "case3-21", "--excitation", &road],
        "expected `n_cycles_per_m,G_d_m3`",
    );
    refused(
        &[
            "ride",
            "case3-21",
            "--fore-aft-psd",
            &si_path,
            "--duration-s",
            "2",
        ],
        "expected `f_hz,psd_m2_per_hz`",
    );
    let _ = std::fs::remove_dir_all(&dir);
}
