//! The lab test sheet of `seatdyn seat-test --report DIR` (issue 23 item 6): the input PSD
//! against its target and tolerance, the seat PSD, SEAT per person and run, the damping
//! curve, the spinal dose and the verdicts, as one page with SVG figures and CSV tables.

use crate::document::{csv_field, esc, fx, significant_digits, Figure, Table};
use crate::{Document, ReportError};
use seatdyn::seat_test::synthesis::PSD_TOLERANCE;
use seatdyn::seat_test::SeatTest;
use seatdyn_chart::{LineChart, Scale, Series};
use std::fmt::Write as _;

fn verdict(v: Option<seatdyn::seat_test::limits::Verdict>) -> (String, String) {
    match v {
        Some(v) => (
            if v.pass { "pass" } else { "FAIL" }.to_string(),
            significant_digits(v.margin, 4),
        ),
        None => ("no limit given".into(), "-".into()),
    }
}

fn input_table(t: &SeatTest) -> Table {
    let tol = PSD_TOLERANCE * t.class.peak_psd();
    let rows = t
        .input
        .bands
        .iter()
        .map(|b| {
            vec![
                fx(b.centre_hz, 2),
                significant_digits(b.target, 4),
                significant_digits(b.measured, 4),
                if b.target > tol {
                    significant_digits(b.target - tol, 4)
                } else {
                    "0".into()
                },
                significant_digits(b.target + tol, 4),
                if (b.measured - b.target).abs() <= tol {
                    "yes"
                } else {
                    "NO"
                }
                .into(),
            ]
        })
        .collect();
    Table {
        id: "sheet-input".into(),
        caption: format!(
            "Input check, class {}: one-third-octave band means of the first run's platform PSD against the target (tolerance ±{:.0} % of the peak PSD)",
            t.class.name,
            PSD_TOLERANCE * 100.0
        ),
        header: ["band centre (Hz)", "target PSD ((m/s²)²/Hz)", "measured PSD ((m/s²)²/Hz)", "lower tolerance ((m/s²)²/Hz)", "upper tolerance ((m/s²)²/Hz)", "within"]
            .map(String::from)
            .to_vec(),
        rows,
        note: format!(
            "r.m.s. {} m/s² against the printed {} m/s² (±5 %); intended W_k r.m.s. a*_wP {} m/s²; platform stroke ±{} mm; PSD within tolerance: {}.",
            fx(t.input.rms_m_s2, 3),
            fx(t.input.rms_target_m_s2, 2),
            fx(t.a_w_platform_target_m_s2, 3),
            fx(t.input.displacement_peak_m * 1e3, 1),
            t.input.psd_within_tolerance
        ),
    }
}

fn psd_figure(t: &SeatTest) -> Figure {
    let tol = PSD_TOLERANCE * t.class.peak_psd();
    let (lo, hi) = t.class.band_hz;
    let f: Vec<f64> = (0..=200)
        .map(|k| lo * (hi / lo).powf(k as f64 / 200.0))
        .collect();
    let target: Vec<f64> = f.iter().map(|x| t.class.psd(*x)).collect();
    let centres: Vec<f64> = t.input.bands.iter().map(|b| b.centre_hz).collect();
    let series = vec![
        Series::new("target PSD", f.clone(), target.clone()),
        Series::new(
            "target + tolerance",
            f.clone(),
            target.iter().map(|g| g + tol).collect(),
        ),
        Series::new(
            "target - tolerance",
            f,
            target.iter().map(|g| (g - tol).max(0.0)).collect(),
        ),
        Series::new(
            "platform, band means",
            centres,
            t.input.bands.iter().map(|b| b.measured).collect(),
        ),
    ];
    chart(
        "sheet-input-psd",
        &format!("Platform acceleration PSD, class {}", t.class.name),
        "PSD ((m/s²)²/Hz)",
        series,
        "Input PSD against the class target and its tolerance band (first run)",
    )
}

fn seat_psd_figure(t: &SeatTest) -> Figure {
    let mut series: Vec<Series> = vec![Series::new(
        "platform (first run)",
        t.input.bands.iter().map(|b| b.centre_hz).collect(),
        t.input.bands.iter().map(|b| b.measured).collect(),
    )];
    for p in &t.persons {
        series.push(Series::new(
            format!("seat, {} kg", fx(p.mass_kg, 0)),
            p.seat_psd.iter().map(|b| b.centre_hz).collect(),
            p.seat_psd.iter().map(|b| b.measured).collect(),
        ));
    }
    chart(
        "sheet-seat-psd",
        "Seat-pan acceleration PSD (one-third-octave band means)",
        "PSD ((m/s²)²/Hz)",
        series,
        "Seat PSD per test person against the platform's (first accepted run)",
    )
}

/// The data behind a figure whose series have their own abscissae: one row per point.
fn long_csv(y_name: &str, series: &[Series]) -> String {
    let mut s = format!("series,freq_hz,{y_name}\n");
    for se in series {
        for (x, y) in se.x.iter().zip(&se.y) {
            let _ = writeln!(s, "{},{x},{y}", csv_field(&se.name));
        }
    }
    s
}

fn chart(id: &str, title: &str, y: &str, series: Vec<Series>, caption: &str) -> Figure {
    Figure {
        id: id.into(),
        caption: caption.into(),
        csv: long_csv("psd_m2_s4_per_hz", &series),
        svg: LineChart {
            title: title.into(),
            x_label: "Frequency (Hz)".into(),
            y_label: y.into(),
            x_scale: Scale::Log,
            y_scale: Scale::Linear,
            x_range: None,
            y_range: None,
            series,
        }
        .to_svg(760, 440),
    }
}

fn seat_table(t: &SeatTest) -> Table {
    let mut rows = Vec::new();
    for p in &t.persons {
        let (pass, margin) = verdict(p.verdict);
        let runs: Vec<String> = p.seat_value_runs.iter().map(|v| fx(v * 100.0, 1)).collect();
        let rejected: Vec<String> = p.rejected_runs.iter().map(|v| fx(v * 100.0, 1)).collect();
        rows.push(vec![
            fx(p.mass_kg, 1),
            runs.join(" / "),
            if rejected.is_empty() {
                "none".into()
            } else {
                rejected.join(" / ")
            },
            fx(p.seat_value * 100.0, 2),
            significant_digits(p.a_w_seat_m_s2, 4),
            significant_digits(p.vdv_seat_m_s1_75, 4),
            pass,
            margin,
        ]);
    }
    Table {
        id: "sheet-seat".into(),
        caption: "SEAT per test person and run (ISO 10326-1), the corrected seat value a*_wS = SEAT · a*_wP and the verdict".into(),
        header: ["person mass (kg)", "SEAT per run (%)", "rejected runs (%)", "SEAT (%)", "a*_wS (m/s²)", "seat VDV per run (m/s^1.75)", "verdict", "margin (SEAT ratio)"]
            .map(String::from)
            .to_vec(),
        rows,
        note: "Each accepted run within ±5 % of the runs' mean; the margin is the limit minus the SEAT ratio (positive: passed by).".into(),
    }
}

fn spinal_table(t: &SeatTest) -> Table {
    let rows = t
        .persons
        .iter()
        .map(|p| {
            let s = &p.spinal;
            vec![
                fx(p.mass_kg, 1),
                significant_digits(s.d_z_m_s2, 4),
                significant_digits(s.d_zd_m_s2, 4),
                significant_digits(s.s_d_male_mpa, 4),
                significant_digits(s.r_factor, 4),
                significant_digits(s.probability_male, 3),
                significant_digits(s.r_factor_female, 4),
                significant_digits(s.probability_female, 3),
            ]
        })
        .collect();
    Table {
        id: "sheet-spinal".into(),
        caption: "ISO 2631-5:2018 spinal dose of the seat's vertical acceleration (the accepted run with the largest dose)".into(),
        header: ["person mass (kg)", "D_z per run (m/s²)", "daily D_zd, 8 h (m/s²)", "S_d male (MPa)", "R male (-)", "probability male (-)", "R female (-)", "probability female (-)"]
            .map(String::from)
            .to_vec(),
        rows,
        note: "R over 40 years from age 20, 240 days a year, 8 h a day (ISO 2631-5:2018 Annex C, Formulae C.1-C.5); the constants are checked against the standard's Annex C worked example (docs/decisions.md).".into(),
    }
}

fn damping_parts(t: &SeatTest) -> (Option<Figure>, Table) {
    let Some(d) = &t.damping else {
        return (
            None,
            Table {
                id: "sheet-damping".into(),
                caption: "Damping test (75 kg inert mass)".into(),
                header: vec!["result".into()],
                rows: vec![vec![
                    "not applicable: the seat pan does not resonate (a hard seat)".into(),
                ]],
                note: String::new(),
            },
        );
    };
    let series = vec![Series::new(
        "inert mass over platform",
        d.curve.iter().map(|c| c.0).collect(),
        d.curve.iter().map(|c| c.1).collect(),
    )];
    let fig = Figure {
        id: "sheet-damping-curve".into(),
        caption: format!("Damping test: transmissibility of the 75 kg inert mass, stepped sine of ±{} mm platform displacement", fx(d.amplitude_m * 1e3, 1)),
        csv: long_csv("transmissibility", &series),
        svg: LineChart {
            title: "Damping test (75 kg inert mass)".into(),
            x_label: "Frequency (Hz)".into(),
            y_label: "Transmissibility (-)".into(),
            x_scale: Scale::Log,
            y_scale: Scale::Linear,
            x_range: None,
            y_range: None,
            series,
        }
        .to_svg(760, 440),
    };
    let (pass, margin) = verdict(t.damping_verdict);
    let table = Table {
        id: "sheet-damping".into(),
        caption: "Damping test: the resonance and the transmissibility there".into(),
        header: [
            "resonance (Hz)",
            "transmissibility (-)",
            "amplitude (mm)",
            "verdict",
            "margin (-)",
        ]
        .map(String::from)
        .to_vec(),
        rows: vec![vec![
            fx(d.resonance_hz, 3),
            significant_digits(d.transmissibility, 4),
            fx(d.amplitude_m * 1e3, 1),
            pass,
            margin,
        ]],
        note: String::new(),
    };
    (Some(fig), table)
}

/// Every file a sheet may write (a hard seat's has no damping curve), so a folder holding a
/// previous sheet is recognised as one and replaced whole.
pub fn files() -> Vec<String> {
    let mut out = vec!["index.html".to_string()];
    for t in ["sheet-input", "sheet-seat", "sheet-damping", "sheet-spinal"] {
        out.push(format!("tables/{t}.csv"));
    }
    for f in ["sheet-input-psd", "sheet-seat-psd", "sheet-damping-curve"] {
        out.push(format!("figures/{f}.svg"));
        out.push(format!("figures/{f}.csv"));
        if crate::PNG {
            out.push(format!("figures/{f}.png"));
        }
    }
    out
}

/// The sheet's files: `index.html`, `figures/*.svg|csv`, `tables/*.csv`.
pub fn build(model: &str, t: &SeatTest) -> Result<Vec<Document>, ReportError> {
    let (damping_fig, damping_table) = damping_parts(t);
    let tables = [
        input_table(t),
        seat_table(t),
        damping_table,
        spinal_table(t),
    ];
    let mut figures = vec![psd_figure(t), seat_psd_figure(t)];
    figures.extend(damping_fig);
    let mut html = format!(
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>Seat test — {m}, class {c}</title><style>{}</style></head><body><h1>Seat test: {m}, input class {c}</h1><p>The ISO 10326-1 procedure in simulation: the platform record synthesised and checked against the class, each test person (the occupant scaled to the mass) run until three runs agree within ±5 %, SEAT and the corrected seat value, the damping test with a 75 kg inert mass, the ISO 2631-5 spinal dose. Limits are the user's (<code>--limits</code>); none ship.</p>",
        crate::html::STYLE,
        m = esc(model),
        c = esc(&t.class.name)
    );
    let mut docs = Vec::new();
    for tab in &tables {
        html.push_str(&tab.html());
        let _ = write!(
            html,
            "<p class=\"links\">[<a href=\"tables/{}.csv\">CSV</a>]</p>",
            tab.id
        );
        docs.push(Document {
            path: format!("tables/{}.csv", tab.id),
            contents: crate::document::ascii(&tab.csv()).into_bytes(),
        });
    }
    for f in &figures {
        let _ = write!(
            html,
            "<figure id=\"{id}\">{svg}<figcaption>{cap} <span class=\"links\">[<a href=\"figures/{id}.svg\">SVG</a> <a href=\"figures/{id}.csv\">CSV</a>]</span></figcaption></figure>",
            id = f.id,
            svg = f.svg,
            cap = crate::document::prose(&f.caption)
        );
        docs.extend(crate::figure_documents(f)?);
    }
    html.push_str("<footer><p>Generated by <code>seatdyn seat-test --report</code>.</p></footer></body></html>");
    docs.push(Document {
        path: "index.html".into(),
        contents: html.into_bytes(),
    });
    Ok(docs)
}
