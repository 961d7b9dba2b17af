//! Beyond the thesis: the design space of the Case 3 seat under 1 m/s² — a Sobol sweep, the
//! Pareto front of weighted power against sag and travel, and one seat for light and heavy
//! occupants (robust, worst case). Every power in these tables is the tone sum of
//! `seatdyn power` at the printed parameters (tests/report_design_space.rs re-evaluates
//! them).

use super::{ids, Contents, Findings, Section};
use crate::document::{fx, param_label, series_csv, Figure, Table};
use crate::thesis_data::{design_variables, limits, model};
use crate::{Inputs, ReportError};
use seatdyn::design::{SeatProblem, Variable};
use seatdyn::optimize::{minimize, Settings, FEASIBLE};
use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, PowerOptions};
use seatdyn::robust::{occupant_mass, scaled_occupant, Combine, RobustProblem};
use seatdyn::sweep::pareto::{front, FrontProblem};
use seatdyn::sweep::sampling::{Design, Plan};
use seatdyn::sweep::{sweep, Mode};
use seatdyn_chart::{LineChart, Scale, Series};
use seatdyn_core::ModelDescription;

pub const SECTION: Section = Section {
    anchor: "design-space",
    nav: "Design space",
    heading: "Design space — sweeps, Pareto front, occupants",
    intro: "<p>The Case 3 seat (backrest at 21°) under 1 m/s² tones at 1–20 Hz, weighted \
absorbed power, within the seat parts' sag and travel limits (docs/optimisation.md). The \
parameters are rounded here for reading; each table's CSV holds them in full, so that <code>seatdyn power case3-21 --input acceleration:1 \
--weighted --param …</code> with its values reproduces every power.</p>",
    figure_ids: || ids(&["fig-pareto"]),
    table_ids: || ids(&["table-sweep", "table-pareto", "table-robust", "table-robust-seat"]),
    build,
};

/// Sobol designs in the sweep table.
const SWEEP: usize = 4096;
/// ε-constraint levels per limit kind of the front.
const LEVELS: usize = 2;
/// The population of the robust table: ISO 7096's light and heavy test persons (body mass,
/// kg) beside the model's own occupant.
const OCCUPANTS: [(&str, Option<f64>); 3] =
    [("p5", Some(53.5)), ("p50", None), ("p95", Some(100.5))];

struct Setup {
    d: ModelDescription,
    base: Vec<f64>,
    vars: Vec<Variable>,
    opts: PowerOptions,
    grid: Vec<f64>,
}

impl Setup {
    fn with(&self, base: &[f64], vals: &[f64]) -> Vec<f64> {
        let mut p = base.to_vec();
        for (v, x) in self.vars.iter().zip(vals) {
            p[self.d.param_index(&v.param).expect("declared")] = *x;
        }
        p
    }
    /// The tone sum of `seatdyn power` at `base` with the design `vals`.
    fn power(&self, base: &[f64], vals: &[f64]) -> f64 {
        absorbed_power(&self.d, &self.with(base, vals), &self.grid, &self.opts).total()
    }
    fn problem(&self, base: &[f64]) -> Result<SeatProblem, ReportError> {
        let mut p = SeatProblem::new(
            &self.d,
            base,
            self.vars.clone(),
            &self.grid,
            &self.opts,
            limits(&self.d, &self.vars),
        )
        .map_err(|e| ReportError::Analysis {
            step: "design space",
            message: e.to_string(),
        })?;
        p.fast = true;
        Ok(p)
    }
}

fn full(x: f64) -> String {
    format!("{x}")
}

fn build(inputs: &Inputs, findings: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)(
        "design space: Sobol sweep, Pareto front, robust seat for p5/p50/p95 occupants",
    );
    let d = model("case3-21");
    let vars = design_variables(&d).ok_or(ReportError::Analysis {
        step: "design space",
        message: "no design variables".into(),
    })?;
    let s = Setup {
        base: d.defaults(),
        d,
        vars,
        opts: PowerOptions {
            amplitude: Amplitude::Acceleration(1.0),
            weighted: true,
            ..Default::default()
        },
        grid: thesis_grid(),
    };
    let names: Vec<String> = s.vars.iter().map(|v| v.param.clone()).collect();
    let sweep = sweep_table(&s, &names)?;
    let (pareto, figure) = pareto_table(&s, &names)?;
    Ok(Contents {
        tables: [vec![sweep, pareto], robust_tables(&s, findings)?]
            .into_iter()
            .flatten()
            .collect(),
        figures: vec![figure],
    })
}

fn sweep_table(s: &Setup, names: &[String]) -> Result<Table, ReportError> {
    let problem = s.problem(&s.base)?;
    let plan = Design::new(&Plan::Sobol { n: SWEEP }, s.vars.len()).map_err(|e| {
        ReportError::Analysis {
            step: "design space",
            message: e.to_string(),
        }
    })?;
    let sum = sweep(&problem, &plan, Mode::Constrained, 0, &|_| (), &mut |_| {});
    let best = sum.best.ok_or(ReportError::Analysis {
        step: "design space",
        message: "no finite design".into(),
    })?;
    let mut header = vec![
        "designs".into(),
        "within the limits".into(),
        "best power (W)".into(),
    ];
    header.extend(names.iter().map(|n| param_label(&s.d, n)));
    let mut row = vec![
        SWEEP.to_string(),
        sum.feasible.to_string(),
        full(s.power(&s.base, &best.values)),
    ];
    row.extend(best.values.iter().map(|x| full(*x)));
    Ok(Table {
        id: "table-sweep".into(),
        caption: format!("Sobol sweep of the 12 seat parameters (first {SWEEP} points, log-uniform within Table 5.2's bounds): how many designs meet the sag and travel limits, and the best of them"),
        header,
        rows: vec![row],
        note: "seatdyn sweep case3-21 --design sobol --samples 4096 --input acceleration:1 --weighted gives the same design. A sample this size lands a few per cent above the optimiser's seat (Table 5.2): the search is what the optimiser is for; the sweep maps the space.".into(),
    })
}

fn pareto_table(s: &Setup, names: &[String]) -> Result<(Table, Figure), ReportError> {
    let lim = limits(&s.d, &s.vars);
    let pts = front(
        &FrontProblem {
            desc: &s.d,
            base: &s.base,
            variables: &s.vars,
            freq_hz: &s.grid,
            opts: &s.opts,
            limits: &lim,
        },
        LEVELS,
        &Settings::default(),
        &mut |_, _| {},
    )
    .map_err(|e| ReportError::Analysis {
        step: "design space",
        message: e.to_string(),
    })?;
    let mut header = vec![
        "seat".into(),
        "power (W)".into(),
        "sag use (-)".into(),
        "travel use (-)".into(),
    ];
    header.extend(names.iter().map(|n| param_label(&s.d, n)));
    let mut rows = Vec::new();
    for (i, p) in pts.iter().enumerate() {
        let mut r = vec![
            (i + 1).to_string(),
            full(s.power(&s.base, &p.values)),
            fx(p.sag_use, 3),
            fx(p.travel_use, 3),
        ];
        r.extend(p.values.iter().map(|x| full(*x)));
        rows.push(r);
    }
    let by = |f: fn(&seatdyn::sweep::pareto::FrontPoint) -> f64, name: &str| {
        let mut v: Vec<(f64, f64)> = pts.iter().map(|p| (f(p), p.evaluation.power)).collect();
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
        note: "seatdyn optimize case3-21 --input acceleration:1 --pareto --pareto-levels 2 gives these seats; sag use and travel use are the largest static deflection and peak travel over their limits among the elements with such a limit.".into(),
    };
    Ok((table, fig))
}

/// The robust seat: power per occupant (table-robust) and its parameters beside the thesis
/// occupant's optimum (table-robust-seat, one row per design variable, so the page fits).
fn robust_tables(s: &Setup, findings: &Findings) -> Result<Vec<Table>, ReportError> {
    let own = occupant_mass(&s.d, &s.base);
    let bases: Vec<(String, f64, Vec<f64>)> = OCCUPANTS
        .iter()
        .map(|(label, kg)| {
            let f = kg.map_or(1.0, |m| m / own);
            let mut p = s.base.clone();
            for (i, v) in scaled_occupant(&s.d, &s.base, f) {
                p[i] = v;
            }
            (label.to_string(), f, p)
        })
        .collect();
    let cases = bases
        .iter()
        .map(|b| s.problem(&b.2))
        .collect::<Result<Vec<_>, _>>()?;
    let robust = RobustProblem {
        cases,
        combine: Combine::Worst,
    };
    let out = minimize(&robust, &Settings::default(), &mut |_, _, _| {});
    let x = robust.cases[0].values(&out.y);
    let nominal: Vec<f64> = findings
        .optimized
        .iter()
        .find(|(c, _)| c == "case3")
        .map(|(_, o)| {
            s.vars
                .iter()
                .map(|v| {
                    o.iter()
                        .find(|(n, _)| *n == v.param)
                        .map_or(f64::NAN, |x| x.1)
                })
                .collect()
        })
        .unwrap_or_default();
    let mut rows = Vec::new();
    for ((label, f, base), case) in bases.iter().zip(&robust.cases) {
        let ok = |vals: &[f64]| {
            if case.assess(vals).1 <= FEASIBLE {
                "yes"
            } else {
                "no"
            }
        };
        let mut r = vec![label.clone(), fx(occupant_mass(&s.d, base), 2), fx(*f, 4)];
        if nominal.len() == x.len() {
            r.push(full(s.power(base, &nominal)));
            r.push(ok(&nominal).into());
        } else {
            r.extend(["-".to_string(), "-".to_string()]);
        }
        r.push(full(s.power(base, &x)));
        r.push(ok(&x).into());
        rows.push(r);
    }
    let seat_rows = s
        .vars
        .iter()
        .enumerate()
        .map(|(i, v)| {
            vec![
                param_label(&s.d, &v.param),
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
        note: "seatdyn optimize case3-21 --input acceleration:1 --occupants p5,p50,p95 gives the robust seat; the optimum for p50 is Table 5.2's constrained seatdyn column.".into(),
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
