//! The seat engineer's quantities from the command line: `bio`, SEAT in `ride`, and
//! `iso2631` on a measured record — their documented JSON shapes (outside scripts use them),
//! CSV headers in ASCII with units, and values against independent expectations.

use serde_json::Value;
use std::path::Path;
use std::process::Command;

fn seatdyn(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_seatdyn"))
        .args(args)
        .current_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("../.."))
        .output()
        .expect("runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(args: &[&str]) -> Value {
    let (ok, out, err) = seatdyn(args);
    assert!(ok, "seatdyn {args:?} failed: {err}");
    serde_json::from_str(&out).unwrap_or_else(|e| panic!("not JSON ({e}): {out}"))
}

#[test]
fn bio_json_has_the_contract_shape() {
    let v = json(&["bio", "case2-21", "--freq", "1:10:1", "--json"]);
    let n = v["freq_hz"].as_array().unwrap().len();
    assert_eq!(n, 10);
    for key in ["apparent_mass_kg", "impedance_n_s_m"] {
        for ax in ["x", "z"] {
            let a = v[key][ax].as_array().unwrap();
            assert_eq!(a.len(), n);
            assert_eq!(a[0].as_array().unwrap().len(), 2, "[re, im]");
        }
    }
    for k in ["zz", "xx", "xz", "zx"] {
        assert_eq!(v["stht"][k].as_array().unwrap().len(), n, "{k}");
    }
    // Coermann's one mass on the hard seat (m = 56.8 kg, k = 75000 N/m, C = 3840 N s/m as
    // printed): the closed form M(ω) = m (k + iωC) / (k − mω² + iωC).
    let c = json(&["bio", "coermann1-hard", "--freq", "0.1:20:0.1", "--json"]);
    for (i, f) in c["freq_hz"].as_array().unwrap().iter().enumerate() {
        let w = 2.0 * std::f64::consts::PI * f.as_f64().unwrap();
        let (m, k, cc) = (56.8, 75000.0, 3840.0);
        let (nr, ni) = (m * k, m * w * cc);
        let (dr, di) = (k - m * w * w, w * cc);
        let d2 = dr * dr + di * di;
        let (re, im) = ((nr * dr + ni * di) / d2, (ni * dr - nr * di) / d2);
        let p = &c["apparent_mass_kg"]["z"][i];
        let (gr, gi) = (p[0].as_f64().unwrap(), p[1].as_f64().unwrap());
        assert!(((gr - re).powi(2) + (gi - im).powi(2)).sqrt() < 1e-9 * 56.8, "{f} Hz");
    }
}

#[test]
fn bio_csv_has_ascii_headers_with_units() {
    let (ok, out, err) = seatdyn(&["bio", "case1-21", "--freq", "1:3:1", "--csv"]);
    assert!(ok, "{err}");
    let head = out.lines().next().unwrap();
    assert!(head.is_ascii());
    assert!(head.starts_with("freq_hz,apms_x_mag_kg,apms_x_phase_deg"));
    assert!(head.contains("stht_zz_mag,stht_zz_phase_deg"));
    assert_eq!(out.lines().count(), 4);
    for line in out.lines().skip(1) {
        assert!(line.split(',').all(|x| x.parse::<f64>().is_ok()), "{line}");
    }
}
