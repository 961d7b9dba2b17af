//! Beyond the thesis: the original and optimised seats on a quarter car over ISO 8608
//! roads, evaluated to ISO 2631-1 (table-ride, Fig. 6.1).

use super::{ids, Contents, Findings, Overrides, Section};
use crate::document::{fx, series_csv, Figure, Table};
use crate::thesis_data::{ROAD_CLASSES, SEAT_CHANNEL, SPEEDS_KMH};
use crate::{Inputs, ReportError};
use seatdyn::iso2631::{comfort_reaction, hours_to_caution_zone, Rule};
use seatdyn::ride::{random_grid, spectrum, RandomInput};
use seatdyn::road::{RoadClass, RoadPsd};
use seatdyn_chart::{BarChart, LineChart, Scale, Series};
use seatdyn_core::ModelDescription;

pub const SECTION: Section = Section {
    anchor: "ride",
    nav: "Real roads",
    heading: "Beyond the thesis — the seats on real roads",
    intro: "<p>The thesis stops at sinusoids and names random road excitation as its first future work. Here a quarter car (model-spec/vehicles/quarter-car.yaml) carries each seat over ISO 8608 roads; the evaluation follows ISO 2631-1 (comfort, Annex C; health guidance caution zone, Annex B).</p>",
    figure_ids: || ids(&["fig-6-01", "fig-6-02", "fig-6-03", "fig-6-04"]),
    table_ids: || ids(&["table-ride"]),
    build,
};

fn analysis(message: impl ToString) -> ReportError {
    ReportError::Analysis {
        step: "ride",
        message: message.to_string(),
    }
}

/// The seats compared: label, built-in model, parameter values differing from its defaults.
fn designs(findings: &Findings) -> Vec<(String, String, Overrides)> {
    let mut designs: Vec<(String, String, Overrides)> = vec![
        ("Case 1, original".into(), "case1-21".into(), Vec::new()),
        ("Case 2, original".into(), "case2-21".into(), Vec::new()),
    ];
    for (case, vals) in &findings.optimized {
        if case == "case2" {
            designs.push(("Case 2, optimised".into(), "case2-21".into(), vals.clone()));
        }
    }
    designs.push(("Case 3, original".into(), "case3-21".into(), Vec::new()));
    for (case, vals) in &findings.optimized {
        if case == "case3" {
            designs.push(("Case 3, optimised".into(), "case3-21".into(), vals.clone()));
        }
    }
    designs
}

fn build(inputs: &Inputs, findings: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)(
        "ride on ISO 8608 roads A-E at 40, 70, 100 km/h on the quarter car (five seats)",
    );
    let grid = random_grid(400);
    let mut ride_rows = Vec::new();
    let mut ride_series = Vec::new();
    // Seat a_w z per seat, per speed, per road class: the bar figures.
    let mut by_speed: Vec<Vec<(String, Vec<f64>)>> = vec![Vec::new(); SPEEDS_KMH.len()];
    for (label, name, vals) in &designs(findings) {
        let d = (inputs.on_quarter_car)(name).map_err(|e| ReportError::Vehicle {
            model: name.clone(),
            message: e.to_string(),
        })?;
        let mut q = d.defaults();
        for (n, v) in vals {
            let i = d
                .param_index(n)
                .ok_or_else(|| analysis(format!("{name} on the quarter car has no {n}")))?;
            q[i] = *v;
        }
        let mut curve = Vec::new();
        for bars in by_speed.iter_mut() {
            bars.push((label.clone(), Vec::new()));
        }
        for class in ROAD_CLASSES {
            for (k, kmh) in SPEEDS_KMH.into_iter().enumerate() {
                let (row, health, seat_aw) = evaluate(&d, &q, &grid, class, kmh)?;
                by_speed[k]
                    .last_mut()
                    .expect("pushed above")
                    .1
                    .push(seat_aw);
                let mut cells = vec![label.clone(), class.to_string(), format!("{kmh:.0}")];
                cells.extend(row);
                ride_rows.push(cells);
                if class == "C" {
                    curve.push(health);
                }
            }
        }
        ride_series.push(Series {
            name: label.clone(),
            x: SPEEDS_KMH.to_vec(),
            y: curve,
            style: None,
        });
    }
    let mut figures = vec![health_figure(ride_series)];
    for (k, bars) in by_speed.into_iter().enumerate() {
        figures.push(class_figure(k, bars));
    }
    Ok(Contents {
        tables: vec![ride_table(ride_rows)],
        figures,
    })
}

/// One seat on one road at one speed: the table cells after (seat, class, speed), and the
/// health value max(1.4 a_wx, a_wz).
fn evaluate(
    d: &ModelDescription,
    q: &[f64],
    grid: &[f64],
    class: &str,
    kmh: f64,
) -> Result<(Vec<String>, f64, f64), ReportError> {
    let road = RoadPsd::class(RoadClass::parse(class).map_err(analysis)?);
    let v = kmh / 3.6;
    let z = |f: f64| road.temporal(f, v);
    let zero = |_: f64| 0.0;
    let r = spectrum(d, q, &RandomInput { x0: &zero, z0: &z }, grid).map_err(analysis)?;
    let seat_z = r
        .channels
        .iter()
        .position(|c| c.name == SEAT_CHANNEL)
        .ok_or_else(|| analysis(format!("no channel {SEAT_CHANNEL}")))?;
    let comfort = comfort_reaction(r.vtv).map_err(analysis)?;
    let hours = hours_to_caution_zone(r.health_a_w, Rule::B1)
        .map_err(analysis)?
        .0;
    // Estimated VDV over an 8 h day from the r.m.s. (BS 6841 / ISO 2631-1 6.3.3 note):
    // eVDV = 1.4 a_w T^¼.
    let evdv = 1.4 * r.a_w[seat_z] * (8.0f64 * 3600.0).powf(0.25);
    let cells = vec![
        fx(r.a_w[seat_z], 3),
        fx(r.vtv, 3),
        comfort.primary.label().to_string(),
        fx(evdv, 2),
        hours
            .hours()
            .map_or_else(|| hours.reason().unwrap_or("").to_string(), |h| fx(h, 2)),
        fx(r.absorbed_power_w, 3),
    ];
    Ok((cells, r.health_a_w, r.a_w[seat_z]))
}

fn ride_table(rows: Vec<Vec<String>>) -> Table {
    Table {
        id: "table-ride".into(),
        caption: "The seats on ISO 8608 roads (classes A–E) at 40, 70 and 100 km/h, on the quarter car: ISO 2631-1 evaluation".into(),
        header: vec![
            "seat".into(),
            "road class".into(),
            "speed (km/h)".into(),
            "seat a_w z (m/s²)".into(),
            "vibration total value (m/s²)".into(),
            "comfort (Annex C)".into(),
            "eVDV over 8 h (m/s^1.75)".into(),
            "time to the caution zone (h, B.1 lower bound)".into(),
            "absorbed power (W)".into(),
        ],
        rows,
        note: "Frequency-domain evaluation (exact for the linear model): vertical road input, no fore-aft input. Optimised = the constrained optimum for acceleration input (Chapter 5). eVDV is the estimate 1.4·a_w·T^¼; `seatdyn ride` simulates the time domain for VDV, MTVV and crest factor. Hours to the caution zone use the health value max(1.4 a_wx, a_wz) at the seat pan.".into(),
    }
}

fn health_figure(series: Vec<Series>) -> Figure {
    Figure {
        id: "fig-6-01".into(),
        caption: "Fig. 6.1 (beyond the thesis) — Health-weighted seat acceleration on an ISO 8608 class C road vs vehicle speed, on the quarter car".into(),
        csv: series_csv("speed_kmh", "m/s²", &series),
        svg: LineChart {
            title: "Seat-pan health value on a class C road".into(),
            x_label: "Vehicle speed (km/h)".into(),
            y_label: "max(1.4 a_wx, a_wz) (m/s²)".into(),
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            x_range: Some((30.0, 110.0)),
            y_range: None,
            series,
        }
        .to_svg(760, 460),
    }
}

/// Figs. 6.2–6.4: seat-pan a_w z of every seat by road class, one figure per speed.
fn class_figure(k: usize, bars: Vec<(String, Vec<f64>)>) -> Figure {
    let kmh = SPEEDS_KMH[k];
    let mut csv = String::from("seat");
    for c in ROAD_CLASSES {
        csv.push_str(&format!(",class_{c}_a_w_z_m_s2"));
    }
    csv.push('\n');
    for (seat, v) in &bars {
        csv.push_str(&crate::document::csv_field(seat));
        for x in v {
            csv.push_str(&format!(",{x}"));
        }
        csv.push('\n');
    }
    Figure {
        id: format!("fig-6-{:02}", 2 + k),
        caption: format!("Fig. 6.{} (beyond the thesis) — Seat-pan weighted acceleration a_w z by ISO 8608 road class at {kmh:.0} km/h, on the quarter car", 2 + k),
        csv,
        svg: BarChart {
            title: format!("Seat a_w z by road class, {kmh:.0} km/h"),
            y_label: "a_w z (m/s²)".into(),
            categories: ROAD_CLASSES.iter().map(|c| format!("class {c}")).collect(),
            series: bars,
            y_scale: Scale::Log,
        }
        .to_svg(760, 440),
    }
}
