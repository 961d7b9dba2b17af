//! Chapter 4: absorbed power of the three seats at 21°, unweighted and ISO-weighted, for
//! displacement and acceleration input (Tables 4.1–4.2, Figs. 4.2–4.9).

use super::{ids, Contents, Findings, Section};
use crate::document::{as_printed, cap, csv_field, fx, series_csv, Figure, Table};
use crate::thesis_data::{model, printed_power, CASES, INPUTS};
use crate::{Inputs, ReportError};
use seatdyn::power::{absorbed_power, thesis_grid, PowerOptions};
use seatdyn_chart::{BarChart, LineChart, Scale, Series};
use std::fmt::Write as _;

pub const SECTION: Section = Section {
    anchor: "ch4",
    nav: "Chapter 4",
    heading: "Chapter 4 — Absorbed power",
    intro: "<p>Fig. 4.1 (a two-mass schematic) has no data and is not reproduced. Case 3 absorbs the least power in every column, as the thesis concludes; the magnitudes differ from the printed ones for the reasons in docs/thesis-errata.md §4.</p>",
    figure_ids: || {
        let mut v = Vec::new();
        for (ii, line) in LINE_IDS.iter().enumerate() {
            for wi in 0..2 {
                v.push(line[wi].to_string());
                v.push(BAR_IDS[ii][wi].to_string());
            }
        }
        v
    },
    table_ids: || ids(&["table-4-1", "table-4-2"]),
    build,
};

/// Figure ids by `[input][unweighted, weighted]`: power vs frequency, and totals.
const LINE_IDS: [[&str; 2]; 2] = [["fig-4-02", "fig-4-03"], ["fig-4-06", "fig-4-07"]];
const BAR_IDS: [[&str; 2]; 2] = [["fig-4-04", "fig-4-05"], ["fig-4-08", "fig-4-09"]];

fn build(inputs: &Inputs, _: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)("absorbed power (Fig. 4.2-4.9, Tables 4.1-4.2)");
    let fgrid = thesis_grid();
    let mut out = Contents::default();
    for (ii, (iname, amp, ilabel)) in INPUTS.iter().enumerate() {
        // [case][unweighted, weighted]
        let mut totals = [[0.0f64; 2]; 3];
        for (wi, weighted) in [false, true].into_iter().enumerate() {
            let opts = PowerOptions {
                amplitude: *amp,
                weighted,
                ..Default::default()
            };
            let mut series = Vec::new();
            for (ci, (label, c)) in CASES.iter().enumerate() {
                let d = model(&format!("{c}-21"));
                let ap = absorbed_power(&d, &d.defaults(), &fgrid, &opts);
                totals[ci][wi] = ap.total();
                series.push(Series {
                    name: label.to_string(),
                    x: fgrid.clone(),
                    y: ap.per_freq(),
                    style: None,
                });
            }
            let wname = if weighted { "weighted" } else { "unweighted" };
            let fid = LINE_IDS[ii][wi];
            let fnum = fid.trim_start_matches("fig-4-").trim_start_matches('0');
            out.figures.push(Figure {
                id: fid.into(),
                caption: format!(
                    "Fig. 4.{fnum} — {} absorbed power vs frequency ({ilabel} input, α = 21°)",
                    cap(wname)
                ),
                csv: series_csv("f_hz", "W", &series),
                svg: LineChart {
                    title: format!("{} absorbed power, {iname} input", cap(wname)),
                    x_label: "Frequency (Hz)".into(),
                    y_label: "Absorbed power (W)".into(),
                    x_scale: Scale::Linear,
                    y_scale: Scale::Log,
                    x_range: Some((0.0, 20.0)),
                    y_range: None,
                    series,
                }
                .to_svg(760, 460),
            });
            let vals: Vec<f64> = (0..3).map(|c| totals[c][wi]).collect();
            out.figures.push(totals_figure(ii, wi, &vals));
        }
        out.tables.push(totals_table(ii, &totals));
    }
    Ok(out)
}

/// Figs. 4.4, 4.5, 4.8, 4.9: total power per seat, seatdyn beside the printed value.
fn totals_figure(ii: usize, wi: usize, vals: &[f64]) -> Figure {
    let (iname, _, ilabel) = INPUTS[ii];
    let wname = if wi == 1 { "weighted" } else { "unweighted" };
    let printed_t = printed_power(ii);
    let printed = |c: usize| {
        if wi == 0 {
            printed_t[c].1
        } else {
            printed_t[c].2
        }
    };
    let bars = BarChart {
        title: format!("Total {wname} absorbed power, {iname} input (f = 1…20 Hz)"),
        y_label: "Total absorbed power (W)".into(),
        categories: CASES.iter().map(|c| c.0.to_string()).collect(),
        series: vec![
            ("seatdyn (corrected models)".into(), vals.to_vec()),
            ("thesis (printed)".into(), (0..3).map(printed).collect()),
        ],
        y_scale: Scale::Linear,
    };
    let mut csv = String::from("case,seatdyn_total_w,thesis_printed_w\n");
    for (k, (c, v)) in CASES.iter().zip(vals).enumerate() {
        let _ = writeln!(csv, "{},{v},{}", csv_field(c.0), printed(k));
    }
    let bid = BAR_IDS[ii][wi];
    let bnum = bid.trim_start_matches("fig-4-").trim_start_matches('0');
    Figure {
        id: bid.into(),
        caption: format!(
            "Fig. 4.{bnum} — Total {wname} absorbed power for 3 cases ({ilabel} input)"
        ),
        csv,
        svg: bars.to_svg(640, 420),
    }
}

/// Tables 4.1, 4.2: printed and seatdyn totals, unweighted and weighted.
fn totals_table(ii: usize, totals: &[[f64; 2]; 3]) -> Table {
    let (_, _, ilabel) = INPUTS[ii];
    let printed = printed_power(ii);
    let d = if ii == 0 { 1 } else { 2 };
    Table {
        id: format!("table-4-{}", ii + 1),
        caption: format!("Table 4.{} — Total unweighted and weighted absorbed power (W), {ilabel} input, f = 1…20 Hz", ii + 1),
        header: vec!["case".into(), "unweighted, printed (W)".into(), "unweighted, seatdyn (W)".into(), "weighted, printed (W)".into(), "weighted, seatdyn (W)".into()],
        rows: (0..3)
            .map(|c| {
                vec![CASES[c].0.into(), as_printed(printed[c].1), fx(totals[c][0], d), as_printed(printed[c].2), fx(totals[c][1], d)]
            })
            .collect(),
        note: "seatdyn: exact damper power ½cω²|Δ|² on the corrected models; the printed values come from eq. 4.14–4.29 on the printed matrices (docs/thesis-errata.md §4).".into(),
    }
}
