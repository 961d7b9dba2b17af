//! The report's design-space section is honest: every power it prints is the tone sum of
//! `seatdyn power` (`absorbed_power`) at the parameters it prints, bit for bit; the front
//! is non-dominated; the robust seat meets the limits for every occupant.

use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, PowerOptions};
use seatdyn::robust::{occupant_mass, scaled_occupant};
use seatdyn_suite::default_report;

fn report_csv() -> Vec<(String, String)> {
    default_report()
        .into_iter()
        .filter(|d| d.path.ends_with(".csv"))
        .map(|d| (d.path, String::from_utf8(d.contents).unwrap()))
        .collect()
}

fn table(docs: &[(String, String)], id: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let text = &docs
        .iter()
        .find(|d| d.0 == format!("tables/{id}.csv"))
        .unwrap()
        .1;
    let mut lines = text
        .lines()
        .map(|l| l.split(',').map(String::from).collect::<Vec<_>>());
    (lines.next().unwrap(), lines.collect())
}

fn power(params: &[(String, f64)], occupant_factor: f64) -> f64 {
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let mut p = d.defaults();
    for (i, v) in scaled_occupant(&d, &d.defaults(), occupant_factor) {
        p[i] = v;
    }
    for (n, v) in params {
        p[d.param_index(n).unwrap()] = *v;
    }
    let opts = PowerOptions {
        amplitude: Amplitude::Acceleration(1.0),
        weighted: true,
        ..Default::default()
    };
    absorbed_power(&d, &p, &thesis_grid(), &opts).total()
}

#[test]
fn every_design_space_power_reevaluates() {
    let docs = report_csv();
    // Design-variable columns are headed `NAME (unit)`.
    let params = |h: &[String], r: &[String], from: usize| -> Vec<(String, f64)> {
        h[from..]
            .iter()
            .zip(&r[from..])
            .map(|(n, v)| {
                (
                    n.split(" (").next().unwrap().to_string(),
                    v.parse().unwrap(),
                )
            })
            .collect()
    };
    let (h, rows) = table(&docs, "table-sweep");
    assert_eq!(h.len(), 3 + 12);
    let best: f64 = rows[0][2].parse().unwrap();
    assert_eq!(power(&params(&h, &rows[0], 3), 1.0), best);

    let (h, rows) = table(&docs, "table-pareto");
    assert!(rows.len() >= 2);
    let mut objs = Vec::new();
    for r in &rows {
        let w: f64 = r[1].parse().unwrap();
        assert_eq!(power(&params(&h, r, 4), 1.0), w);
        objs.push([
            w,
            r[2].parse::<f64>().unwrap(),
            r[3].parse::<f64>().unwrap(),
        ]);
        assert!(objs.last().unwrap()[1] <= 1.0005 && objs.last().unwrap()[2] <= 1.0005);
    }
    for a in &objs {
        for b in &objs {
            let dom = b.iter().zip(a).all(|(x, y)| x <= y) && b.iter().zip(a).any(|(x, y)| x < y);
            assert!(!dom, "{b:?} dominates {a:?}");
        }
    }
    // The front's cheapest seat is no worse than the best sampled feasible design.
    assert!(objs.iter().map(|o| o[0]).fold(f64::INFINITY, f64::min) <= best);

    // The robust seat's parameters: one row per design variable, `NAME (unit)`, robust last.
    let (_, seat) = table(&docs, "table-robust-seat");
    let robust: Vec<(String, f64)> = seat
        .iter()
        .map(|r| {
            let name = r[0].split(" (").next().unwrap().to_string();
            (name, r[2].parse().unwrap())
        })
        .collect();
    assert_eq!(robust.len(), 12);
    let (_, rows) = table(&docs, "table-robust");
    let d = seatdyn_models::by_name("case3-21").unwrap();
    let own = occupant_mass(&d, &d.defaults());
    let mut worst = 0.0f64;
    for (r, kg) in rows.iter().zip([53.5, own, 100.5]) {
        let f: f64 = r[2].parse().unwrap();
        assert!((f - kg / own).abs() < 5e-5, "{r:?}");
        let w: f64 = r[5].parse().unwrap();
        let exact_f = kg / own;
        assert_eq!(power(&robust, exact_f), w);
        assert_eq!(r[6], "yes", "the robust seat meets the limits for {}", r[0]);
        worst = worst.max(w);
    }
    // Heavier occupants absorb more power on the same seat (more mass moving).
    let ws: Vec<f64> = rows.iter().map(|r| r[5].parse().unwrap()).collect();
    assert!(ws[0] < ws[1] && ws[1] < ws[2], "{ws:?}");
    assert!(worst > 0.0);
}
