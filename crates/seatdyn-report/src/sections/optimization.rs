//! Chapter 5: the seat parameters minimising weighted absorbed power, for Case 2 and
//! Case 3 and both inputs, constrained (sag and travel limits) and unconstrained (the
//! thesis's problem), beside the thesis's GA optima (Tables 5.1–5.3, Figs. 5.1–5.4), with
//! the sensitivities and deflections of every optimised design.

use super::{ids, numbered, Contents, Findings, Section};
use crate::document::{as_printed, fx, param_label, series_csv, stack_svgs, Figure, Table};
use crate::thesis_data::{
    design_variables, limits, model, optimisation_tables, printed_optimum_power, Bound, INPUTS,
};
use crate::{Inputs, ReportError};
use seatdyn::design::{SeatProblem, Variable};
use seatdyn::optimize::FEASIBLE;
use seatdyn::power::{absorbed_power, thesis_grid, AbsorbedPower, Amplitude, PowerOptions};
use seatdyn_app::optimize::{self, optimum::Optimum};
use seatdyn_chart::{BarChart, LineChart, Scale, Series};
use seatdyn_core::ModelDescription;
use std::fmt::Write as _;

pub const SECTION: Section = Section {
    anchor: "ch5",
    nav: "Chapter 5",
    heading: "Chapter 5 — Seat parameters",
    intro: "",
    figure_ids: || numbered("fig-5-", 1..=4),
    table_ids: || {
        ids(&[
            "table-5-1",
            "table-5-2",
            "table-5-3",
            "table-sensitivity",
            "table-deflections",
        ])
    },
    build,
};

/// The designs compared per problem, in table and legend order.
const DESIGNS: [&str; 4] = [
    "original",
    "optimised (constrained)",
    "optimised (unconstrained)",
    "thesis GA optimum",
];

/// One case's optimisation problem: the model at its defaults and the thesis's bounds.
struct CaseProblem {
    case: &'static str,
    d: ModelDescription,
    base: Vec<f64>,
    vars: Vec<Variable>,
    bounds: &'static [Bound],
}

impl CaseProblem {
    /// "Case 2" from "case2".
    fn label(&self) -> String {
        self.case.replace("case", "Case ")
    }

    /// The default parameters with the design variables set to `vals`.
    fn with(&self, vals: &[f64]) -> Vec<f64> {
        let mut q = self.base.clone();
        for (v, x) in self.vars.iter().zip(vals) {
            q[self.d.param_index(&v.param).unwrap()] = *x;
        }
        q
    }
}

/// One problem solved for one input: both optima and the power of every design.
struct Solved {
    printed_opt: Vec<f64>,
    constrained: SeatProblem,
    /// `seatdyn optimize` within the limits and `--unconstrained`.
    dc: Optimum,
    du: Optimum,
    /// In [`DESIGNS`] order.
    power: [AbsorbedPower; 4],
    ga_feasible: bool,
}

/// Rows of the chapter's tables, filled problem by problem.
#[derive(Default)]
struct Rows {
    table_5_3: Vec<Vec<String>>,
    sensitivity: Vec<Vec<String>>,
    deflections: Vec<Vec<String>>,
    /// Per input: (case label, total power per design).
    totals: [Vec<(String, Vec<f64>)>; 2],
}

fn build(inputs: &Inputs, findings: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)("seat optimisation, four problems, constrained and unconstrained (Tables 5.1-5.3, Fig. 5.1-5.4)");
    let fgrid = thesis_grid();
    let mut out = Contents::default();
    let mut rows = Rows::default();
    for (k, (case, tname, bounds)) in optimisation_tables().into_iter().enumerate() {
        let d = model(&format!("{case}-21"));
        let vars = design_variables(&d).ok_or(ReportError::Analysis {
            step: "chapter 5",
            message: format!("no thesis bounds for {}", d.name),
        })?;
        let p = CaseProblem {
            case,
            base: d.defaults(),
            d,
            vars,
            bounds,
        };
        let mut table = parameter_table(&p, tname);
        let mut curves: Vec<Series> = Vec::new();
        for (ii, (iname, _, _)) in INPUTS.iter().enumerate() {
            let s = solve(&p, ii, &fgrid)?;
            for (r, b) in table.rows.iter_mut().zip(p.bounds) {
                let i = p.vars.iter().position(|v| v.param == b.param).unwrap();
                r.push(as_printed(s.printed_opt[i]));
                r.push(fx(s.du.values()[i], 1));
                r.push(fx(s.dc.values()[i], 1));
            }
            table.header.push(format!("thesis GA ({iname})"));
            table
                .header
                .push(format!("seatdyn unconstrained ({iname})"));
            table.header.push(format!("seatdyn constrained ({iname})"));
            record(&p, ii, &s, &mut rows);
            if ii == 1 {
                let vals = p.vars.iter().map(|v| v.param.clone());
                let vals = vals.zip(s.dc.values()).collect();
                findings.optimized.push((case.to_string(), vals));
            }
            for (lab, ap) in DESIGNS.iter().zip(&s.power) {
                curves.push(Series {
                    name: format!("{lab}, {iname}"),
                    x: fgrid.clone(),
                    y: ap.per_freq(),
                    style: None,
                });
            }
        }
        out.tables.push(table);
        out.figures.push(power_figure(&p, k + 1, curves));
    }
    for ii in 0..INPUTS.len() {
        out.figures.push(totals_figure(ii, &rows.totals[ii]));
    }
    out.tables.extend(summary_tables(rows));
    Ok(out)
}

/// Tables 5.1/5.2 before the optima are added: the bounds as printed.
fn parameter_table(p: &CaseProblem, tname: &str) -> Table {
    Table {
        id: format!("table-{tname}"),
        caption: format!("Table {} — Seat parameters for {} (bounds as printed; N/m, N s/m)", tname.replace('-', "."), p.label()),
        header: vec!["parameter (unit)".to_string(), "lower".into(), "upper".into()],
        rows: p
            .bounds
            .iter()
            .map(|b| vec![param_label(&p.d, b.param), as_printed(b.lower), as_printed(b.upper)])
            .collect(),
        note: "constrained: default sag and travel limits (docs/optimisation.md); unconstrained: bounds only, the thesis's problem.".into(),
    }
}

/// Optimises case `p` for input `ii`, constrained and not, and evaluates every design.
fn solve(p: &CaseProblem, ii: usize, fgrid: &[f64]) -> Result<Solved, ReportError> {
    let opts = PowerOptions {
        amplitude: INPUTS[ii].1,
        weighted: true,
        ..Default::default()
    };
    let printed_opt: Vec<f64> = p
        .bounds
        .iter()
        .map(|b| {
            if ii == 0 {
                b.optimum_displacement
            } else {
                b.optimum_acceleration
            }
        })
        .collect();
    let analysis = |message: String| ReportError::Analysis {
        step: "chapter 5",
        message,
    };
    let (d, base, vars) = (&p.d, &p.base, &p.vars);
    let constrained = SeatProblem::new(d, base, vars.clone(), fgrid, &opts, limits(d, vars))
        .map_err(|e| analysis(e.to_string()))?;
    let session = seatdyn_app::Session::of(d.clone(), base.clone());
    let input = match INPUTS[ii].1 {
        Amplitude::Displacement(x) => format!("displacement:{x}"),
        Amplitude::Acceleration(a) => format!("acceleration:{a}"),
    };
    // `seatdyn optimize CASE-21 --input INPUT [--unconstrained]`.
    let run = |unconstrained: bool| {
        let req = optimize::Request {
            input: input.clone(),
            unconstrained,
            ..Default::default()
        };
        let prepared = optimize::prepare(&session, &req)?;
        optimize::optimum::run(&session, &req, &prepared, &mut |_| {})
    };
    let dc = run(false).map_err(|e| analysis(e.to_string()))?;
    let du = run(true).map_err(|e| analysis(e.to_string()))?;
    let power = [
        absorbed_power(d, base, fgrid, &opts),
        absorbed_power(d, &p.with(&dc.values()), fgrid, &opts),
        absorbed_power(d, &p.with(&du.values()), fgrid, &opts),
        absorbed_power(d, &p.with(&printed_opt), fgrid, &opts),
    ];
    let (_, ga_viol) = constrained.assess(&printed_opt);
    Ok(Solved {
        printed_opt,
        constrained,
        dc,
        du,
        power,
        ga_feasible: ga_viol <= FEASIBLE,
    })
}

/// Adds problem (`p`, input `ii`) to the sensitivity, Table 5.3, deflection and totals rows.
fn record(p: &CaseProblem, ii: usize, s: &Solved, rows: &mut Rows) {
    let problem = format!("{} {}", p.label(), INPUTS[ii].0);
    let (sb, so) = (&s.dc.sensitivity_baseline, &s.dc.sensitivity_optimum);
    for (k, (b, o)) in sb.iter().zip(so).enumerate() {
        rows.sensitivity.push(vec![
            problem.clone(),
            format!("{}", k + 1),
            b.param.clone(),
            format!("{:+.4}", b.dp_dlnx_w),
            o.param.clone(),
            format!("{:+.4}", o.dp_dlnx_w),
        ]);
    }
    let (po, pp) = printed_optimum_power(p.case, ii);
    let [ap_orig, ap_c, ap_u, ap_ga] = &s.power;
    let violates = if s.ga_feasible {
        ""
    } else {
        " (violates the limits)"
    };
    rows.table_5_3.push(vec![
        problem.clone(),
        as_printed(po),
        fx(ap_orig.total(), 2),
        as_printed(pp),
        format!("{}{violates}", fx(ap_ga.total(), 2)),
        fx(ap_u.total(), 2),
        fx(ap_c.total(), 2),
    ]);
    // Both designs are judged against the constrained problem's limits.
    for (which, design) in [("constrained", &s.dc), ("unconstrained", &s.du)] {
        let (e, viol) = s.constrained.assess(&design.values());
        for (k, n) in s
            .constrained
            .evaluator
            .varying_elements()
            .iter()
            .enumerate()
        {
            rows.deflections.push(vec![
                problem.clone(),
                which.to_string(),
                n.to_string(),
                format!("{:.1}", 1e3 * e.static_deflection[k]),
                format!("{:.1}", 1e3 * e.peak_travel[k]),
                if viol <= FEASIBLE {
                    "yes".into()
                } else {
                    "no".into()
                },
            ]);
        }
    }
    rows.totals[ii].push((p.label(), s.power.iter().map(|ap| ap.total()).collect()));
}

/// Figs. 5.1/5.2: one figure per case with both inputs, as the thesis does (two panels →
/// two charts stacked).
fn power_figure(p: &CaseProblem, fig5: usize, curves: Vec<Series>) -> Figure {
    let s_d: Vec<Series> = curves.iter().take(4).cloned().collect();
    let s_a: Vec<Series> = curves.iter().skip(4).take(4).cloned().collect();
    let panel = |input: &str, series: &[Series]| {
        LineChart {
            title: format!("{}: weighted absorbed power, {input} input", p.label()),
            x_label: "Frequency (Hz)".into(),
            y_label: "Weighted absorbed power (W)".into(),
            x_scale: Scale::Linear,
            y_scale: Scale::Log,
            x_range: Some((0.0, 20.0)),
            y_range: None,
            series: series.to_vec(),
        }
        .to_svg(760, 420)
    };
    let svg = format!(
        "{}{}",
        panel("displacement", &s_d),
        panel("acceleration", &s_a)
    );
    let mut both = s_d;
    both.extend(s_a);
    Figure {
        id: format!("fig-5-{fig5:02}"),
        caption: format!(
            "Fig. 5.{fig5} — Original and optimised weighted absorbed power for {}",
            p.label()
        ),
        csv: series_csv("f_hz", "W", &both),
        svg: stack_svgs(&svg),
    }
}

/// Figs. 5.3/5.4: total weighted power of every design, per case, for input `ii`, beside
/// the thesis's printed Table 5.3 values.
fn totals_figure(ii: usize, totals: &[(String, Vec<f64>)]) -> Figure {
    let (iname, _, ilabel) = INPUTS[ii];
    let cats: Vec<String> = totals.iter().map(|(c, _)| c.clone()).collect();
    let printed: Vec<(f64, f64)> = cats
        .iter()
        .map(|c| printed_optimum_power(&c.replace("Case ", "case"), ii))
        .collect();
    let mut series: Vec<(String, Vec<f64>)> = (0..4)
        .map(|k| {
            (
                DESIGNS[k].to_string(),
                totals.iter().map(|(_, v)| v[k]).collect(),
            )
        })
        .collect();
    series.push((
        "thesis, printed: original".into(),
        printed.iter().map(|p| p.0).collect(),
    ));
    series.push((
        "thesis, printed: optimal".into(),
        printed.iter().map(|p| p.1).collect(),
    ));
    let mut csv = String::from(
        "case,original_w,optimised_constrained_w,optimised_unconstrained_w,thesis_ga_w,printed_original_w,printed_optimal_w\n",
    );
    for ((c, v), p) in totals.iter().zip(&printed) {
        let _ = writeln!(
            csv,
            "{c},{},{},{},{},{},{}",
            v[0], v[1], v[2], v[3], p.0, p.1
        );
    }
    Figure {
        id: format!("fig-5-{:02}", 3 + ii),
        caption: format!("Fig. 5.{} — Total weighted absorbed power with original and optimal seat parameters ({ilabel} input), with the thesis's printed Table 5.3 values", 3 + ii),
        csv,
        svg: BarChart { title: format!("Total weighted absorbed power, {iname} input"), y_label: "Total weighted absorbed power (W)".into(), categories: cats, series, y_scale: Scale::Linear }.to_svg(760, 440),
    }
}

/// Table 5.3, the sensitivities and the deflections.
fn summary_tables(rows: Rows) -> [Table; 3] {
    [
        Table {
            id: "table-5-3".into(),
            caption: "Table 5.3 — Original and optimal total weighted absorbed power (W)".into(),
            header: vec!["problem".into(), "original, printed (W)".into(), "original, seatdyn (W)".into(), "optimal, printed (W)".into(), "thesis GA optimum, seatdyn (W)".into(), "seatdyn unconstrained (W)".into(), "seatdyn constrained (W)".into()],
            rows: rows.table_5_3,
            note: "“thesis GA optimum, seatdyn”: the printed optimal parameters of Tables 5.1–5.2 evaluated on the corrected model.".into(),
        },
        Table {
            id: "table-sensitivity".into(),
            caption: "Which seat parameters matter most: ∂P/∂ln x (W per unit relative change) of the total weighted absorbed power, ranked by magnitude, at the original seat and at the constrained optimum".into(),
            header: vec!["problem".into(), "rank".into(), "original: parameter".into(), "∂P/∂ln x (W)".into(), "optimum: parameter".into(), "∂P/∂ln x (W)".into()],
            rows: rows.sensitivity,
            note: "Exact adjoint gradient (checked against finite differences). At a constrained optimum the large entries belong to parameters held by an active limit; negative = increasing the parameter lowers the power.".into(),
        },
        Table {
            id: "table-deflections".into(),
            caption: "Static deflection under gravity and peak travel of the seat elements of every optimised design (mm)".into(),
            header: vec!["problem".into(), "design".into(), "element".into(), "static deflection (mm)".into(), "peak travel (mm)".into(), "the design as a whole".into()],
            rows: rows.deflections,
            note: "Static deflection Δ = n·(u_a − u_b) along the element's axis, a the supported body (cushion, seat), b its support: negative = compressed (sag). Peak travel: largest |Δ| amplitude over f = 1…20 Hz and both inputs. Default limits: cushion sag 40 mm, backrest cushion 40 mm, suspension sag 100 mm and travel 50 mm, cushion travel 40 mm; the last column says whether the whole design meets them.".into(),
        },
    ]
}
