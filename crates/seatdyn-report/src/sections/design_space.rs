//! Beyond the thesis: the design space of the Case 3 seat under 1 m/s² — a Sobol sweep, the
//! Pareto front of weighted power against sag and travel, and one seat for light and heavy
//! occupants (robust, worst case). Every power in these tables is the tone sum of
//! `seatdyn power` at the printed parameters (tests/report_design_space.rs re-evaluates
//! them).

use super::{ids, Contents, Findings, Section};
use crate::document::{fx, param_label, series_csv, Figure, Table};
use crate::thesis_data::model;
use crate::{Inputs, ReportError};
use seatdyn_app::optimize::{self, pareto, robust, Extra, Prepared, Request};
use seatdyn_app::{sweep, Session};
use seatdyn_chart::{LineChart, Scale, Series};

pub const SECTION: Section = Section {
    anchor: "design-space",
    nav: "Design space",
    heading: "Design space — sweeps, Pareto front, occupants",
    intro: "<p>The Case 3 seat (backrest at 21°) under 1 m/s² tones at 1–20 Hz, weighted \
absorbed power, within the seat parts' sag and travel limits (docs/optimisation.md). The \
parameters are rounded here for reading; each table's CSV holds them in full, so that <code>seatdyn power case3-21 --excitation acceleration:1 \
--weighted --param …</code> with its values reproduces every power.</p>",
    figure_ids: || ids(&["fig-pareto"]),
    table_ids: || ids(&["table-sweep", "table-pareto", "table-robust", "table-robust-seat"]),
    build,
};

/// Sobol designs in the sweep table.
const SWEEP: usize = 4096;
/// ε-constraint levels per limit kind of the front.
const LEVELS: usize = 2;
/// The population of the robust table: ISO 7096's light and heavy test persons beside the
/// model's own occupant (`seatdyn optimize --occupants p5,p50,p95`).
const OCCUPANTS: &str = "p5,p50,p95";
/// The excitation of every table: 1 m/s² tones, weighted power.
const INPUT: &str = "acceleration:1";

/// An application-layer error as the report's.
fn app(e: seatdyn_app::Error) -> ReportError {
    ReportError::Analysis {
        step: "design space",
        message: e.to_string(),
    }
}

fn full(x: f64) -> String {
    format!("{x}")
}

/// `seatdyn optimize case3-21 --excitation acceleration:1` with `extra`, checked.
fn request(s: &Session, extra: Extra) -> Result<(Request, Prepared), ReportError> {
    let req = Request {
        input: INPUT.into(),
        extra,
        ..Default::default()
    };
    let prepared = optimize::prepare(s, &req).map_err(app)?;
    Ok((req, prepared))
}

fn build(inputs: &Inputs, findings: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)(
        "design space: Sobol sweep, Pareto front, robust seat for p5/p50/p95 occupants",
    );
    let d = model("case3-21");
    let s = Session::of(d.clone(), d.defaults());
    let names: Vec<String> = optimize::variables(&s, &[])
        .map_err(app)?
        .into_iter()
        .map(|v| v.param)
        .collect();
    let sweep = sweep_table(&s, &names)?;
    let (pareto, figure) = pareto_table(&s, &names)?;
    Ok(Contents {
        tables: [vec![sweep, pareto], robust_tables(&s, &names, findings)?]
            .into_iter()
            .flatten()
            .collect(),
        figures: vec![figure],
    })
}

/// `seatdyn sweep case3-21 --design sobol --samples 4096 --excitation acceleration:1 --weighted`.
fn sweep_table(s: &Session, names: &[String]) -> Result<Table, ReportError> {
    let req = sweep::Request {
        input: INPUT.into(),
        weighted: true,
        design: Some("sobol".into()),
        samples: SWEEP as u64,
        ..Default::default()
    };
    let prepared = sweep::prepare(s, &req).map_err(app)?;
    let out = sweep::run(s, &req, &prepared, false, &mut |_, _, _| {}).map_err(app)?;
    let mut header = vec![
        "designs".into(),
        "within the limits".into(),
        "best power (W)".into(),
    ];
    header.extend(names.iter().map(|n| param_label(&s.desc, n)));
    let mut row = vec![
        SWEEP.to_string(),
        out.feasible.unwrap_or(0).to_string(),
        full(out.best.objective_w),
    ];
    row.extend(out.best.values.iter().map(|x| full(*x)));
    Ok(Table {
        id: "table-sweep".into(),
        caption: format!("Sobol sweep of the 12 seat parameters (first {SWEEP} points, log-uniform within Table 5.2's bounds): how many designs meet the sag and travel limits, and the best of them"),
        header,
        rows: vec![row],
        note: "seatdyn sweep case3-21 --design sobol --samples 4096 --excitation acceleration:1 --weighted gives the same design. A sample this size lands a few per cent above the optimiser's seat (Table 5.2): the search is what the optimiser is for; the sweep maps the space.".into(),
    })
}

/// `seatdyn optimize case3-21 --excitation acceleration:1 --pareto --pareto-levels 2`.
fn pareto_table(s: &Session, names: &[String]) -> Result<(Table, Figure), ReportError> {
    let extra = Extra {
        pareto: true,
        pareto_levels: Some(LEVELS),
        ..Default::default()
    };
    let (req, prepared) = request(s, extra)?;
    let pts = pareto::run(s, &req, &prepared, &mut |_| {})
        .map_err(app)?
        .front;
    let mut header = vec![
        "seat".into(),
        "power (W)".into(),
        "sag use (-)".into(),
        "travel use (-)".into(),
    ];
    header.extend(names.iter().map(|n| param_label(&s.desc, n)));
    let mut rows = Vec::new();
    for (i, p) in pts.iter().enumerate() {
        let mut r = vec![
            (i + 1).to_string(),
            full(p.objective_w),
            fx(p.sag_use, 3),
            fx(p.travel_use, 3),
        ];
        r.extend(p.values.iter().map(|x| full(*x)));
        rows.push(r);
    }
    let by = |f: fn(&pareto::Seat) -> f64, name: &str| {
        let mut v: Vec<(f64, f64)> = pts
            .iter()
            .map(|p| (f(p), p.optimizer_objective_w))
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        Series::new(
            name,
            v.iter().map(|x| x.0).collect(),
            v.iter().map(|x| x.1).collect(),
        )
    };
    let series = vec![
        by(|p| p.sag_use, "against sag use"),
        by(|p| p.travel_use, "against travel use"),
    ];
    let svg = LineChart {
        title: "Case 3, 1 m/s²: the non-dominated seats".into(),
        x_label: "Largest deflection over its limit (1 = at the limit)".into(),
        y_label: "Weighted absorbed power (W)".into(),
        x_scale: Scale::Linear,
        y_scale: Scale::Linear,
        x_range: Some((0.0, 1.05)),
        y_range: None,
        series: series.clone(),
    }
    .to_svg(760, 420);
    let fig = Figure {
        id: "fig-pareto".into(),
        caption: "Pareto front of the Case 3 seat under 1 m/s²: weighted absorbed power against the largest static sag and peak travel over their limits (each seat of the Pareto table below is one point on each curve)".into(),
        svg,
        csv: series_csv("limit use (-)", "W", &series),
    };
    let table = Table {
        id: "table-pareto".into(),
        caption: "The non-dominated seats (ε-constraint runs of the constrained optimiser, the limits of each kind tightened to 1/2 and 2/2 of what the optimum within the full limits uses)".into(),
        header,
        rows,
        note: "seatdyn optimize case3-21 --excitation acceleration:1 --pareto --pareto-levels 2 gives these seats; sag use and travel use are the largest static deflection and peak travel over their limits among the elements with such a limit.".into(),
    };
    Ok((table, fig))
}

/// The robust seat: power per occupant (table-robust) and its parameters beside the thesis
/// occupant's optimum (table-robust-seat, one row per design variable, so the page fits).
/// `seatdyn optimize case3-21 --excitation acceleration:1 --occupants p5,p50,p95`.
fn robust_tables(
    s: &Session,
    names: &[String],
    findings: &Findings,
) -> Result<Vec<Table>, ReportError> {
    let extra = Extra {
        occupants: Some(OCCUPANTS.into()),
        ..Default::default()
    };
    let (req, prepared) = request(s, extra)?;
    let cases = robust::build(s, &req, &prepared).map_err(app)?;
    let out = cases.search(&req.search.settings(), &mut |_, _, _| {});
    let x = cases.values(&out.y);
    let at_robust = cases.at(s, &x).map_err(app)?;
    let nominal: Vec<f64> = findings
        .optimized
        .iter()
        .find(|(c, _)| c == "case3")
        .map(|(_, o)| {
            names
                .iter()
                .map(|v| o.iter().find(|(n, _)| n == v).map_or(f64::NAN, |x| x.1))
                .collect()
        })
        .unwrap_or_default();
    let at_nominal = if nominal.len() == x.len() {
        Some(cases.at(s, &nominal).map_err(app)?)
    } else {
        None
    };
    let yes = |ok: bool| if ok { "yes" } else { "no" }.to_string();
    let mut rows = Vec::new();
    for (k, c) in at_robust.iter().enumerate() {
        let mut r = vec![
            c.occupant.clone(),
            fx(c.occupant_mass_kg, 2),
            fx(c.mass_factor, 4),
        ];
        match &at_nominal {
            Some(n) => r.extend([full(n[k].objective_w), yes(n[k].feasible)]),
            None => r.extend(["-".to_string(), "-".to_string()]),
        }
        r.push(full(c.objective_w));
        r.push(yes(c.feasible));
        rows.push(r);
    }
    let seat_rows = names
        .iter()
        .enumerate()
        .map(|(i, v)| {
            vec![
                param_label(&s.desc, v),
                nominal.get(i).map_or("-".into(), |y| full(*y)),
                full(x[i]),
            ]
        })
        .collect();
    let seat = Table {
        id: "table-robust-seat".into(),
        caption: "The robust seat's parameters beside the optimum for the thesis occupant alone".into(),
        header: vec!["parameter (unit)".into(), "optimum for p50".into(), "robust seat".into()],
        rows: seat_rows,
        note: "seatdyn optimize case3-21 --excitation acceleration:1 --occupants p5,p50,p95 gives the robust seat; the optimum for p50 is Table 5.2's constrained seatdyn column.".into(),
    };
    let power = Table {
        id: "table-robust".into(),
        caption: "One seat for light and heavy drivers: the optimum for the thesis occupant (Table 5.2, constrained) and the robust seat (worst case over the three occupants, every one within the limits), weighted absorbed power per occupant".into(),
        header: ["occupant", "mass (kg)", "mass factor (-)", "optimum for p50 (W)", "within limits", "robust seat (W)", "within limits"]
            .iter()
            .map(|h| h.to_string())
            .collect(),
        rows,
        note: "Occupant masses × factor, inertias × factor^(5/3); p5 and p95 are ISO 7096's light (52-55 kg) and heavy (98-103 kg) test persons. The robust seat's parameters are in the next table.".into(),
    };
    Ok(vec![power, seat])
}
