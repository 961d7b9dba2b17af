//! `seatdyn report`: every table and figure of thesis chapters 3–5 for the corrected models,
//! as a self-contained HTML page plus each figure as SVG, PNG and CSV.

mod chart;
mod png;

use chart::{BarChart, LineChart, Scale, Series};
use seatdyn::design::{default_limits, optimise, SeatProblem};
use seatdyn::frf::{grid, FrfSolver, Input};
use seatdyn::optimize::{Settings, FEASIBLE};
use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, PowerOptions};
use seatdyn::system::LinearSystem;
use seatdyn::weighting::Weighting;
use seatdyn_core::ModelDescription;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Parameter values by name that differ from a model's defaults.
type Overrides = Vec<(String, f64)>;

/// One figure: its chart, the CSV behind it and where it sits in the thesis.
struct Figure {
    id: String,
    caption: String,
    svg: String,
    csv: String,
}

/// One table: HTML and CSV.
struct Table {
    id: String,
    caption: String,
    header: Vec<String>,
    rows: Vec<Vec<String>>,
    note: String,
}

impl Table {
    fn html(&self) -> String {
        let mut s = format!(
            "<div class=\"scroll\"><table id=\"{}\"><caption>{}</caption><thead><tr>",
            self.id,
            esc(&self.caption)
        );
        for h in &self.header {
            let _ = write!(s, "<th>{}</th>", esc(h));
        }
        s.push_str("</tr></thead><tbody>");
        for r in &self.rows {
            s.push_str("<tr>");
            for c in r {
                let _ = write!(s, "<td>{}</td>", esc(c));
            }
            s.push_str("</tr>");
        }
        s.push_str("</tbody></table></div>");
        if !self.note.is_empty() {
            let _ = write!(s, "<p class=\"note\">{}</p>", esc(&self.note));
        }
        s
    }
    fn csv(&self) -> String {
        let mut s = self
            .header
            .iter()
            .map(|h| csv_field(h))
            .collect::<Vec<_>>()
            .join(",");
        s.push('\n');
        for r in &self.rows {
            s.push_str(&r.iter().map(|c| csv_field(c)).collect::<Vec<_>>().join(","));
            s.push('\n');
        }
        s
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// CSV of series sharing one x column.
fn series_csv(x_name: &str, series: &[Series]) -> String {
    let mut s = String::from(x_name);
    for se in series {
        s.push(',');
        s.push_str(&csv_field(&se.name));
    }
    s.push('\n');
    let n = series.first().map_or(0, |x| x.x.len());
    for i in 0..n {
        let _ = write!(s, "{}", series[0].x[i]);
        for se in series {
            let _ = write!(s, ",{}", se.y.get(i).copied().unwrap_or(f64::NAN));
        }
        s.push('\n');
    }
    s
}

struct Progress {
    quiet: bool,
    start: Instant,
}

impl Progress {
    fn step(&self, what: &str) {
        if !self.quiet {
            eprintln!("[{:6.2} s] {what}", self.start.elapsed().as_secs_f64());
        }
    }
}

fn model(name: &str) -> ModelDescription {
    seatdyn_models::by_name(name).expect("built-in model")
}

const CASES: [(&str, &str); 3] = [
    ("Case 1 (hard seat)", "case1"),
    ("Case 2 (cushions)", "case2"),
    ("Case 3 (cushions + suspension)", "case3"),
];
const BODIES: [(&str, &str); 5] = [
    ("1", "thighs, legs, feet"),
    ("2", "pelvis"),
    ("3", "torso"),
    ("4", "head"),
    ("5", "viscera"),
];

/// Files the report writes, relative to the output folder (`seatdyn report --list-files`;
/// CI's `.ci/check-report` keeps its own, independent list).
pub fn expected_files() -> Vec<String> {
    let mut v = vec!["index.html".to_string()];
    for f in figure_ids() {
        for ext in ["svg", "png", "csv"] {
            v.push(format!("figures/{f}.{ext}"));
        }
    }
    for t in table_ids() {
        v.push(format!("tables/{t}.csv"));
    }
    v
}

fn figure_ids() -> Vec<String> {
    let mut v = vec!["fig-3-01".to_string(), "fig-6-01".to_string()];
    for n in 3..=22 {
        v.push(format!("fig-3-{n:02}"));
    }
    for n in 2..=9 {
        v.push(format!("fig-4-{n:02}"));
    }
    for n in 1..=4 {
        v.push(format!("fig-5-{n:02}"));
    }
    v
}

fn table_ids() -> Vec<String> {
    [
        "table-4-1",
        "table-4-2",
        "table-5-1",
        "table-5-2",
        "table-5-3",
        "table-modes",
        "table-poles",
        "table-sensitivity",
        "table-deflections",
        "table-ride",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

/// A thesis value with exactly the digits the thesis prints (shortest round-trip form of
/// the transcribed number), so rounding never alters a quoted value.
fn as_printed(x: f64) -> String {
    format!("{x}")
}

/// Fixed decimals, so a column lines up.
fn fx(x: f64, decimals: usize) -> String {
    format!("{x:.decimals$}")
}

/// Run every analysis and write the report into `out`.
pub fn run(out: &Path, quiet: bool) -> Result<Vec<PathBuf>, String> {
    let p = Progress {
        quiet,
        start: Instant::now(),
    };
    let mut figures: Vec<Figure> = Vec::new();
    let mut tables: Vec<Table> = Vec::new();

    // Fig. 3.1: ISO weightings.
    p.step("ISO 2631-1 weighting curves (Fig. 3.1)");
    let f_w: Vec<f64> = (0..=300)
        .map(|i| 10f64.powf(-1.0 + 3.0 * i as f64 / 300.0))
        .collect();
    let wseries: Vec<Series> = [
        (Weighting::Wk, "W_k (vertical, z)"),
        (Weighting::Wd, "W_d (horizontal, x, y)"),
        (Weighting::Wc, "W_c (seat back, x)"),
    ]
    .iter()
    .map(|(w, n)| Series {
        name: n.to_string(),
        x: f_w.clone(),
        y: f_w.iter().map(|f| w.magnitude(*f)).collect(),
    })
    .collect();
    figures.push(Figure {
        id: "fig-3-01".into(),
        caption: "Fig. 3.1 — ISO 2631-1 frequency weightings (Annex A filters)".into(),
        csv: series_csv("f_hz", &wseries),
        svg: LineChart {
            title: "ISO 2631-1 frequency weightings".into(),
            x_label: "Frequency (Hz)".into(),
            y_label: "Weighting factor |W(f)|".into(),
            x_scale: Scale::Log,
            y_scale: Scale::Log,
            x_range: Some((0.1, 100.0)),
            y_range: Some((0.01, 2.0)),
            series: wseries,
        }
        .to_svg(760, 460),
    });

    // Figs. 3.3–3.22: transmissibility.
    p.step("transmissibility of bodies 1-5, three seats, 21 and 0 degrees (Fig. 3.3-3.22)");
    let f_t = grid(0.1, 20.0, 0.05);
    let mut fig_no = 3;
    for angle in ["21", "0"] {
        // responses for each case: (x-input, z-input)
        let resp: Vec<(
            ModelDescription,
            nalgebra::DMatrix<seatdyn::C64>,
            nalgebra::DMatrix<seatdyn::C64>,
        )> = CASES
            .iter()
            .map(|(_, c)| {
                let d = model(&format!("{c}-{angle}"));
                let sys = LinearSystem::new(&d, &d.defaults());
                let s = FrfSolver::new(&sys);
                let mut r = s.sweep_many(&f_t, &[Input::x0(), Input::z0()]);
                let z = r.pop().unwrap();
                let x = r.pop().unwrap();
                (d, x, z)
            })
            .collect();
        for (dir, dir_name, dof_prefix) in [(0usize, "horizontal", "x"), (1, "vertical", "z")] {
            for (b, bname) in BODIES {
                let series: Vec<Series> = CASES
                    .iter()
                    .zip(&resp)
                    .map(|((label, _), (d, x, z))| {
                        let i = d.dof_index(&format!("{dof_prefix}{b}")).expect("body DOF");
                        let m = if dir == 0 { x } else { z };
                        Series {
                            name: label.to_string(),
                            x: f_t.clone(),
                            y: (0..f_t.len()).map(|j| m[(i, j)].norm()).collect(),
                        }
                    })
                    .collect();
                let sym = if dir == 0 {
                    format!("|H(f)| = |x{b}/x0|")
                } else {
                    format!("|V(f)| = |z{b}/z0|")
                };
                let id = format!("fig-3-{fig_no:02}");
                figures.push(Figure {
                    id: id.clone(),
                    caption: format!("Fig. 3.{fig_no} — Transmissibility of body {b} ({bname}) in the {dir_name} direction (α = {angle}°)"),
                    csv: series_csv("f_hz", &series),
                    svg: LineChart {
                        title: format!("Body {b} ({bname}), {dir_name}, backrest {angle}°"),
                        x_label: "Frequency (Hz)".into(),
                        y_label: format!("Transmissibility {sym}"),
                        x_scale: Scale::Linear,
                        y_scale: Scale::Linear,
                        x_range: Some((0.0, 20.0)),
                        y_range: None,
                        series,
                    }
                    .to_svg(760, 460),
                });
                fig_no += 1;
            }
        }
    }

    // Chapter 4: absorbed power.
    p.step("absorbed power (Fig. 4.2-4.9, Tables 4.1-4.2)");
    let fgrid = thesis_grid();
    let inputs = [
        (
            "displacement",
            Amplitude::Displacement(0.005),
            "0.005 m displacement",
        ),
        (
            "acceleration",
            Amplitude::Acceleration(1.0),
            "1 m/s² acceleration",
        ),
    ];
    let mut totals = [[[0.0f64; 2]; 3]; 2]; // [input][case][unweighted, weighted]
    let fig_ids = [["fig-4-02", "fig-4-03"], ["fig-4-06", "fig-4-07"]];
    let bar_ids = [["fig-4-04", "fig-4-05"], ["fig-4-08", "fig-4-09"]];
    for (ii, (iname, amp, ilabel)) in inputs.iter().enumerate() {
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
                totals[ii][ci][wi] = ap.total();
                series.push(Series {
                    name: label.to_string(),
                    x: fgrid.clone(),
                    y: ap.per_freq(),
                });
            }
            let wname = if weighted { "weighted" } else { "unweighted" };
            let fid = fig_ids[ii][wi];
            let fnum = fid.trim_start_matches("fig-4-").trim_start_matches('0');
            figures.push(Figure {
                id: fid.into(),
                caption: format!(
                    "Fig. 4.{fnum} — {} absorbed power vs frequency ({ilabel} input, α = 21°)",
                    cap(wname)
                ),
                csv: series_csv("f_hz", &series),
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
            let bid = bar_ids[ii][wi];
            let bnum = bid.trim_start_matches("fig-4-").trim_start_matches('0');
            let vals: Vec<f64> = (0..3).map(|c| totals[ii][c][wi]).collect();
            let bars = BarChart {
                title: format!("Total {wname} absorbed power, {iname} input (f = 1…20 Hz)"),
                y_label: "Total absorbed power (W)".into(),
                categories: CASES.iter().map(|c| c.0.to_string()).collect(),
                series: vec![
                    ("seatdyn (corrected models)".into(), vals.clone()),
                    (
                        "thesis (printed)".into(),
                        (0..3)
                            .map(|c| {
                                let t = printed_4(ii);
                                if wi == 0 {
                                    t[c].1
                                } else {
                                    t[c].2
                                }
                            })
                            .collect(),
                    ),
                ],
                y_scale: Scale::Linear,
            };
            let printed_t = printed_4(ii);
            let mut csv = String::from("case,seatdyn_total_w,thesis_printed_w\n");
            for (k, (c, v)) in CASES.iter().zip(&vals).enumerate() {
                let pv = if wi == 0 {
                    printed_t[k].1
                } else {
                    printed_t[k].2
                };
                let _ = writeln!(csv, "{},{v},{pv}", csv_field(c.0));
            }
            figures.push(Figure {
                id: bid.into(),
                caption: format!(
                    "Fig. 4.{bnum} — Total {wname} absorbed power for 3 cases ({ilabel} input)"
                ),
                csv,
                svg: bars.to_svg(640, 420),
            });
        }
        let printed = printed_4(ii);
        tables.push(Table {
            id: format!("table-4-{}", ii + 1),
            caption: format!("Table 4.{} — Total unweighted and weighted absorbed power (W), {ilabel} input, f = 1…20 Hz", ii + 1),
            header: vec!["case".into(), "unweighted, printed".into(), "unweighted, seatdyn".into(), "weighted, printed".into(), "weighted, seatdyn".into()],
            rows: (0..3)
                .map(|c| {
                    let d = if ii == 0 { 1 } else { 2 };
                    vec![CASES[c].0.into(), as_printed(printed[c].1), fx(totals[ii][c][0], d), as_printed(printed[c].2), fx(totals[ii][c][1], d)]
                })
                .collect(),
            note: "seatdyn: exact damper power ½cω²|Δ|² on the corrected models; the printed values come from eq. 4.14–4.29 on the printed matrices (docs/thesis-errata.md §4).".into(),
        });
    }

    // Chapter 5: optimisation.
    p.step("seat optimisation, four problems, constrained and unconstrained (Tables 5.1-5.3, Fig. 5.1-5.4)");
    let mut t53 = Vec::new();
    let mut sens_rows = Vec::new();
    // Constrained optima for acceleration input, reused by the ride section.
    let mut optimised: Vec<(String, Overrides)> = Vec::new();
    let mut deflections = Vec::new();
    let mut bars5: Vec<Vec<(String, Vec<f64>)>> = vec![Vec::new(), Vec::new()];
    for (fig5, (case, tname, bounds)) in [
        ("case2", "5-1", &crate::thesis::TABLE_5_1[..]),
        ("case3", "5-2", &crate::thesis::TABLE_5_2[..]),
    ]
    .into_iter()
    .enumerate()
    .map(|(k, x)| (k + 1, x))
    {
        let d = model(&format!("{case}-21"));
        let base = d.defaults();
        let vars = seatdyn::design::declared_variables(&d);
        let mut rows: Vec<Vec<String>> = bounds
            .iter()
            .map(|b| {
                vec![
                    b.param.to_string(),
                    as_printed(b.lower),
                    as_printed(b.upper),
                ]
            })
            .collect();
        let mut header = vec!["parameter".to_string(), "lower".into(), "upper".into()];
        let mut ga_feasible = Vec::new();
        let mut curves: Vec<Series> = Vec::new();
        for (ii, (iname, amp, _)) in inputs.iter().enumerate() {
            let opts = PowerOptions {
                amplitude: *amp,
                weighted: true,
                ..Default::default()
            };
            let printed_opt: Vec<f64> = bounds
                .iter()
                .map(|b| {
                    if ii == 0 {
                        b.optimum_displacement
                    } else {
                        b.optimum_acceleration
                    }
                })
                .collect();
            let constrained = SeatProblem::new(
                &d,
                &base,
                vars.clone(),
                &fgrid,
                &opts,
                default_limits(&d, &vars),
            )?;
            let free = SeatProblem::new(&d, &base, vars.clone(), &fgrid, &opts, Vec::new())?;
            let dc = optimise(&constrained, &Settings::default(), &mut |_, _, _| {});
            let base_vals: Vec<f64> = vars
                .iter()
                .map(|v| base[d.param_index(&v.param).unwrap()])
                .collect();
            let sb = seatdyn::design::sensitivity(&constrained, &base_vals);
            let so = seatdyn::design::sensitivity(&constrained, &dc.values);
            for (k, (b, o)) in sb.iter().zip(&so).enumerate() {
                sens_rows.push(vec![
                    format!("{} {iname}", case.replace("case", "Case ")),
                    format!("{}", k + 1),
                    b.0.clone(),
                    format!("{:+.4}", b.1),
                    o.0.clone(),
                    format!("{:+.4}", o.1),
                ]);
            }
            if ii == 1 {
                optimised.push((
                    case.to_string(),
                    vars.iter()
                        .map(|v| v.param.clone())
                        .zip(dc.values.iter().copied())
                        .collect::<Vec<_>>(),
                ));
            }
            let du = optimise(&free, &Settings::default(), &mut |_, _, _| {});
            let with = |vals: &[f64]| {
                let mut q = base.clone();
                for (v, x) in vars.iter().zip(vals) {
                    q[d.param_index(&v.param).unwrap()] = *x;
                }
                q
            };
            let ap_orig = absorbed_power(&d, &base, &fgrid, &opts);
            let ap_c = absorbed_power(&d, &with(&dc.values), &fgrid, &opts);
            let ap_u = absorbed_power(&d, &with(&du.values), &fgrid, &opts);
            let ap_ga = absorbed_power(&d, &with(&printed_opt), &fgrid, &opts);
            for (r, b) in rows.iter_mut().zip(bounds) {
                let i = vars.iter().position(|v| v.param == b.param).unwrap();
                r.push(as_printed(printed_opt[i]));
                r.push(fx(du.values[i], 1));
                r.push(fx(dc.values[i], 1));
            }
            header.push(format!("thesis GA ({iname})"));
            header.push(format!("seatdyn unconstrained ({iname})"));
            header.push(format!("seatdyn constrained ({iname})"));
            let (_, ga_viol) = constrained.assess(&printed_opt);
            ga_feasible.push(ga_viol <= FEASIBLE);
            let printed = crate::thesis::TABLE_5_3
                .iter()
                .find(|r| format!("case{}", r.0) == case)
                .unwrap();
            let (po, pp) = if ii == 0 {
                (printed.1, printed.2)
            } else {
                (printed.3, printed.4)
            };
            t53.push(vec![
                format!("{} {iname}", case.replace("case", "Case ")),
                as_printed(po),
                fx(ap_orig.total(), 2),
                as_printed(pp),
                format!(
                    "{}{}",
                    fx(ap_ga.total(), 2),
                    if ga_feasible[ii] {
                        ""
                    } else {
                        " (violates the limits)"
                    }
                ),
                fx(ap_u.total(), 2),
                fx(ap_c.total(), 2),
            ]);
            for (which, design, problem) in [
                ("constrained", &dc, &constrained),
                ("unconstrained", &du, &constrained),
            ] {
                let (e, viol) = problem.assess(&design.values);
                for (k, n) in problem.evaluator.varying_elements().iter().enumerate() {
                    deflections.push(vec![
                        format!("{} {iname}", case.replace("case", "Case ")),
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
            for (lab, ap) in [
                ("original", &ap_orig),
                ("optimised (constrained)", &ap_c),
                ("optimised (unconstrained)", &ap_u),
                ("thesis GA optimum", &ap_ga),
            ] {
                curves.push(Series {
                    name: format!("{lab}, {iname}"),
                    x: fgrid.clone(),
                    y: ap.per_freq(),
                });
            }
            bars5[ii].push((
                case.replace("case", "Case "),
                vec![ap_orig.total(), ap_c.total(), ap_u.total(), ap_ga.total()],
            ));
        }
        tables.push(Table {
            id: format!("table-{tname}"),
            caption: format!("Table {} — Seat parameters for {} (bounds as printed; N/m, N s/m)", tname.replace('-', "."), case.replace("case", "Case ")),
            header,
            rows,
            note: "constrained: default sag and travel limits (docs/optimisation.md); unconstrained: bounds only, the thesis's problem.".into(),
        });
        // One figure per case with both inputs, as the thesis does (two panels → two charts).
        let s_d: Vec<Series> = curves.iter().take(4).cloned().collect();
        let s_a: Vec<Series> = curves.iter().skip(4).take(4).cloned().collect();
        let panel = |input: &str, series: &[Series]| {
            LineChart {
                title: format!(
                    "{}: weighted absorbed power, {input} input",
                    case.replace("case", "Case ")
                ),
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
        figures.push(Figure {
            id: format!("fig-5-{fig5:02}"),
            caption: format!(
                "Fig. 5.{fig5} — Original and optimised weighted absorbed power for {}",
                case.replace("case", "Case ")
            ),
            csv: series_csv("f_hz", &both),
            svg: stack_svgs(&svg),
        });
    }
    for (ii, (iname, _, ilabel)) in inputs.iter().enumerate() {
        let cats: Vec<String> = bars5[ii].iter().map(|(c, _)| c.clone()).collect();
        let names = [
            "original",
            "optimised (constrained)",
            "optimised (unconstrained)",
            "thesis GA optimum",
        ];
        let series: Vec<(String, Vec<f64>)> = (0..4)
            .map(|k| {
                (
                    names[k].to_string(),
                    bars5[ii].iter().map(|(_, v)| v[k]).collect(),
                )
            })
            .collect();
        let mut csv = String::from(
            "case,original_w,optimised_constrained_w,optimised_unconstrained_w,thesis_ga_w\n",
        );
        for (c, v) in &bars5[ii] {
            let _ = writeln!(csv, "{c},{},{},{},{}", v[0], v[1], v[2], v[3]);
        }
        figures.push(Figure {
            id: format!("fig-5-{:02}", 3 + ii),
            caption: format!("Fig. 5.{} — Total weighted absorbed power with original and optimal seat parameters ({ilabel} input)", 3 + ii),
            csv,
            svg: BarChart { title: format!("Total weighted absorbed power, {iname} input"), y_label: "Total weighted absorbed power (W)".into(), categories: cats, series, y_scale: Scale::Linear }.to_svg(760, 440),
        });
    }
    tables.push(Table {
        id: "table-5-3".into(),
        caption: "Table 5.3 — Original and optimal total weighted absorbed power (W)".into(),
        header: vec!["problem".into(), "original, printed".into(), "original, seatdyn".into(), "optimal, printed".into(), "thesis GA optimum, seatdyn".into(), "seatdyn unconstrained".into(), "seatdyn constrained".into()],
        rows: t53,
        note: "“thesis GA optimum, seatdyn”: the printed optimal parameters of Tables 5.1–5.2 evaluated on the corrected model.".into(),
    });
    tables.push(Table {
        id: "table-sensitivity".into(),
        caption: "Which seat parameters matter most: ∂P/∂ln x (W per unit relative change) of the total weighted absorbed power, ranked by magnitude, at the original seat and at the constrained optimum".into(),
        header: vec!["problem".into(), "rank".into(), "original: parameter".into(), "∂P/∂ln x (W)".into(), "optimum: parameter".into(), "∂P/∂ln x (W)".into()],
        rows: sens_rows,
        note: "Exact adjoint gradient (checked against finite differences). At a constrained optimum the large entries belong to parameters held by an active limit; negative = increasing the parameter lowers the power.".into(),
    });
    tables.push(Table {
        id: "table-deflections".into(),
        caption: "Static deflection under gravity and peak travel of the seat elements of every optimised design (mm)".into(),
        header: vec!["problem".into(), "design".into(), "element".into(), "static deflection (mm)".into(), "peak travel (mm)".into(), "the design as a whole".into()],
        rows: deflections,
        note: "Static deflection Δ = n·(u_a − u_b) along the element's axis, a the supported body (cushion, seat), b its support: negative = compressed (sag). Peak travel: largest |Δ| amplitude over f = 1…20 Hz and both inputs. Default limits: cushion sag 40 mm, backrest cushion 40 mm, suspension sag 100 mm and travel 50 mm, cushion travel 40 mm; the last column says whether the whole design meets them.".into(),
    });

    // Beyond the thesis: the seats on real roads.
    p.step("ride on ISO 8608 roads A-E at 40, 70, 100 km/h on the quarter car (five seats)");
    let mut designs: Vec<(String, String, Overrides)> = vec![
        ("Case 1, original".into(), "case1-21".into(), Vec::new()),
        ("Case 2, original".into(), "case2-21".into(), Vec::new()),
    ];
    for (case, vals) in &optimised {
        if case == "case2" {
            designs.push(("Case 2, optimised".into(), "case2-21".into(), vals.clone()));
        }
    }
    designs.push(("Case 3, original".into(), "case3-21".into(), Vec::new()));
    for (case, vals) in &optimised {
        if case == "case3" {
            designs.push(("Case 3, optimised".into(), "case3-21".into(), vals.clone()));
        }
    }
    let grid = seatdyn::ride::random_grid(400);
    let mut ride_rows = Vec::new();
    let mut ride_series = Vec::new();
    let speeds = [40.0, 70.0, 100.0];
    for (label, name, vals) in &designs {
        let m = seatdyn_spec::load_model_composed(
            Path::new(&crate::specs::model_path(name).expect("built-in")),
            &[PathBuf::from(crate::specs::QUARTER_CAR)],
            &crate::specs::read,
        )
        .map_err(|e| e.to_string())?;
        let d = seatdyn_derive::derive(&m)
            .map_err(|e| e.to_string())?
            .description;
        let mut q = d.defaults();
        for (n, v) in vals {
            q[d.param_index(n).ok_or("parameter")?] = *v;
        }
        let mut curve = Vec::new();
        for class in ["A", "B", "C", "D", "E"] {
            let road = seatdyn::road::RoadPsd::class(seatdyn::road::RoadClass::parse(class)?);
            for kmh in speeds {
                let v = kmh / 3.6;
                let z = |f: f64| road.temporal(f, v);
                let zero = |_: f64| 0.0;
                let r = seatdyn::ride::spectrum(
                    &d,
                    &q,
                    &seatdyn::ride::RandomInput { x0: &zero, z0: &z },
                    &grid,
                )?;
                let seat_z = r
                    .channels
                    .iter()
                    .position(|c| c.name == "seat.z")
                    .ok_or("seat.z")?;
                let comfort = seatdyn::iso2631::comfort_reaction(r.vtv)?;
                let hours = seatdyn::iso2631::hours_to_caution_zone(
                    r.health_a_w,
                    seatdyn::iso2631::Rule::B1,
                )?
                .0;
                // Estimated VDV over an 8 h day from the r.m.s. (BS 6841 / ISO 2631-1 6.3.3 note):
                // eVDV = 1.4 a_w T^¼.
                let evdv = 1.4 * r.a_w[seat_z] * (8.0f64 * 3600.0).powf(0.25);
                if class == "C" {
                    curve.push(r.health_a_w);
                }
                ride_rows.push(vec![
                    label.clone(),
                    class.to_string(),
                    format!("{kmh:.0}"),
                    fx(r.a_w[seat_z], 3),
                    fx(r.vtv, 3),
                    comfort.primary.label().to_string(),
                    fx(evdv, 2),
                    hours
                        .hours()
                        .map_or_else(|| hours.reason().unwrap_or("").to_string(), |h| fx(h, 2)),
                    fx(r.absorbed_power_w, 3),
                ]);
            }
        }
        ride_series.push(Series {
            name: label.clone(),
            x: speeds.to_vec(),
            y: curve,
        });
    }
    tables.push(Table {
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
            "hours to the caution zone (B.1, lower)".into(),
            "absorbed power (W)".into(),
        ],
        rows: ride_rows,
        note: "Frequency-domain evaluation (exact for the linear model): vertical road input, no fore-aft input. Optimised = the constrained optimum for acceleration input (Chapter 5). eVDV is the estimate 1.4·a_w·T^¼; `seatdyn ride` simulates the time domain for VDV, MTVV and crest factor. Hours to the caution zone use the health value max(1.4 a_wx, a_wz) at the seat pan.".into(),
    });
    figures.push(Figure {
        id: "fig-6-01".into(),
        caption: "Fig. 6.1 (beyond the thesis) — Health-weighted seat acceleration on an ISO 8608 class C road vs vehicle speed, on the quarter car".into(),
        csv: series_csv("speed_kmh", &ride_series),
        svg: LineChart {
            title: "Seat-pan health value on a class C road".into(),
            x_label: "Vehicle speed (km/h)".into(),
            y_label: "max(1.4 a_wx, a_wz) (m/s²)".into(),
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            x_range: Some((30.0, 110.0)),
            y_range: None,
            series: ride_series.clone(),
        }
        .to_svg(760, 460),
    });

    // Modal tables.
    p.step("modal tables of every model");
    let mut mrows = Vec::new();
    let mut prows = Vec::new();
    for name in seatdyn_models::names() {
        let d = model(name);
        let label = format!("{name}: {}", d.description);
        let m = seatdyn::modes::modes(&d, &d.defaults());
        for (k, u) in m.undamped.iter().enumerate() {
            mrows.push(vec![
                label.clone(),
                format!("{}", k + 1),
                format!("{:.3}", u.freq_hz),
                d.dofs[u.dominant].name.clone(),
                format!("{:.0} %", 100.0 * u.share),
            ]);
        }
        for (k, pole) in m.damped.iter().enumerate() {
            prows.push(vec![
                label.clone(),
                format!("{}", k + 1),
                format!("{:.3}", pole.freq_hz),
                if pole.real {
                    "overdamped (real pole)".into()
                } else {
                    format!("{:.3}", pole.zeta)
                },
                pole.dominant.map_or("-".into(), |i| d.dofs[i].name.clone()),
            ]);
        }
    }
    tables.push(Table {
        id: "table-modes".into(),
        caption: "Undamped modes of every model: natural frequencies of K φ = ω² M φ and the DOF holding the largest share of each mode's kinetic energy".into(),
        header: vec!["model".into(), "mode".into(), "f (Hz)".into(), "dominant DOF".into(), "energy share".into()],
        rows: mrows,
        note: "Each model is named with its spec's description.".into(),
    });
    tables.push(Table {
        id: "table-poles".into(),
        caption: "Damped poles of every model (eigenvalues of the state matrix): natural frequency |λ|/2π and damping ratio −Re λ/|λ|, one line per complex pair or real pole".into(),
        header: vec!["model".into(), "pole".into(), "f_n (Hz)".into(), "ζ".into(), "dominant DOF".into()],
        rows: prows,
        note: "Heavy human damping (C_v1 = 8010 N s/m, C_3 = 1790 N s/m) makes several poles real (overdamped); they have no resonance.".into(),
    });

    // Write everything.
    p.step("writing SVG, PNG, CSV and HTML");
    std::fs::create_dir_all(out.join("figures")).map_err(|e| format!("{}: {e}", out.display()))?;
    std::fs::create_dir_all(out.join("tables")).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut written = Vec::new();
    let write = |rel: String, bytes: &[u8], written: &mut Vec<PathBuf>| -> Result<(), String> {
        let path = out.join(&rel);
        std::fs::write(&path, bytes).map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
        Ok(())
    };
    for f in &figures {
        write(
            format!("figures/{}.svg", f.id),
            f.svg.as_bytes(),
            &mut written,
        )?;
        write(
            format!("figures/{}.csv", f.id),
            f.csv.as_bytes(),
            &mut written,
        )?;
        let png = png::svg_to_png(&f.svg, 1.5).map_err(|e| format!("{}: {e}", f.id))?;
        write(format!("figures/{}.png", f.id), &png, &mut written)?;
    }
    for t in &tables {
        write(
            format!("tables/{}.csv", t.id),
            t.csv().as_bytes(),
            &mut written,
        )?;
    }
    let html = page(&figures, &tables);
    write("index.html".into(), html.as_bytes(), &mut written)?;
    p.step(&format!(
        "done: {} files in {}",
        written.len(),
        out.display()
    ));
    Ok(written)
}

/// The printed Table 4.1 (displacement, `ii = 0`) or 4.2 (acceleration).
fn printed_4(ii: usize) -> [(u8, f64, f64); 3] {
    if ii == 0 {
        crate::thesis::TABLE_4_1_DISPLACEMENT
    } else {
        crate::thesis::TABLE_4_2_ACCELERATION
    }
}

fn cap(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// Two standalone SVGs one above the other, as one standalone SVG.
fn stack_svgs(two: &str) -> String {
    let parts: Vec<&str> = two.split("<svg").filter(|s| !s.trim().is_empty()).collect();
    let mut body = String::new();
    let mut y = 0;
    let mut width = 0;
    for p in &parts {
        let full = format!("<svg{p}");
        let h = attr(&full, "height").unwrap_or(420);
        width = width.max(attr(&full, "width").unwrap_or(760));
        let inner = full.replacen("<svg", &format!("<svg y=\"{y}\""), 1);
        body.push_str(&inner);
        y += h;
    }
    format!("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{y}\" viewBox=\"0 0 {width} {y}\">{body}</svg>")
}

fn attr(svg: &str, name: &str) -> Option<u32> {
    let head = &svg[..svg.find('>')?];
    let key = format!(" {name}=\"");
    let i = head.find(&key)? + key.len();
    let rest = &head[i..];
    rest[..rest.find('"')?].trim_end_matches("px").parse().ok()
}

fn page(figures: &[Figure], tables: &[Table]) -> String {
    let mut s = String::new();
    s.push_str("<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>seatdyn report — Kumbhar (2013) chapters 3–5, corrected</title><style>");
    s.push_str("body{font-family:'DejaVu Sans',Arial,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}h1{font-size:1.7em}h2{margin-top:2em;border-bottom:1px solid #ccc}figure{margin:1.5em 0}figcaption{font-size:.95em;color:#333;margin-top:.3em}table{border-collapse:collapse;margin:1em 0;font-size:.9em}caption{text-align:left;font-weight:bold;padding:.4em 0}td,th{border:1px solid #bbb;padding:.25em .6em;text-align:right}th{background:#f0f0f0}td:first-child,th:first-child{text-align:left}.note{font-size:.85em;color:#555}nav a{margin-right:1em}.links{font-size:.85em}.scroll{overflow-x:auto}");
    s.push_str("</style></head><body>");
    s.push_str("<h1>seatdyn report: seated-occupant vibration, Kumbhar (2013) chapters 3–5, corrected</h1>");
    s.push_str("<p>Every table and figure of chapters 3–5 recomputed on the exactly derived models (<code>model-spec/</code>). The thesis's printed values stand beside seatdyn's; where they differ, <code>docs/thesis-errata.md</code> says why. Transmissibility: complex response of each body's CG per unit floor displacement; absorbed power: ½cω²|Δ|² summed over the human's translational dampers, x0 and z0 applied independently, f = 1…20 Hz.</p>");
    s.push_str("<nav><a href=\"#ch3\">Chapter 3</a><a href=\"#ch4\">Chapter 4</a><a href=\"#ch5\">Chapter 5</a><a href=\"#ride\">Real roads</a><a href=\"#modes\">Modes</a></nav>");
    let fig = |s: &mut String, f: &Figure| {
        let _ = write!(
            s,
            "<figure id=\"{id}\">{svg}<figcaption>{cap} <span class=\"links\">[<a href=\"figures/{id}.svg\">SVG</a> <a href=\"figures/{id}.png\">PNG</a> <a href=\"figures/{id}.csv\">CSV</a>]</span></figcaption></figure>",
            id = f.id,
            svg = f.svg,
            cap = esc(&f.caption)
        );
    };
    let tab = |s: &mut String, t: &Table| {
        s.push_str(&t.html());
        let _ = write!(
            s,
            "<p class=\"links\">[<a href=\"tables/{}.csv\">CSV</a>]</p>",
            t.id
        );
    };
    s.push_str("<h2 id=\"ch3\">Chapter 3 — Transmissibility</h2>");
    s.push_str("<p>The cushions and the suspension lower the body's vertical resonances out of the 4–10 Hz band where ISO 2631-1 weights vertical vibration most (pelvis, torso and viscera: from about 5.5 Hz on the hard seat to 2.5–2.9 Hz), and above those resonances they cut the transmissibility of the pelvis, torso and viscera well below the hard seat's. Their peaks are not always lower: for the thighs and the head, and in several horizontal responses, Case 3's peak is at or above Case 1's (e.g. Fig. 3.7, 3.8, 3.10, 3.11). Horizontally the resonance shift is small (about 3.6 to 3.2 Hz for the pelvis, Fig. 3.4). Fig. 3.2 (a schematic of a transfer function) has no data and is not reproduced.</p>");
    for f in figures.iter().filter(|f| f.id.starts_with("fig-3-")) {
        fig(&mut s, f);
    }
    s.push_str("<h2 id=\"ch4\">Chapter 4 — Absorbed power</h2><p>Fig. 4.1 (a two-mass schematic) has no data and is not reproduced. Case 3 absorbs the least power in every column, as the thesis concludes; the magnitudes differ from the printed ones for the reasons in docs/thesis-errata.md §4.</p>");
    for t in tables.iter().filter(|t| t.id.starts_with("table-4")) {
        tab(&mut s, t);
    }
    let mut ch4: Vec<&Figure> = figures
        .iter()
        .filter(|f| f.id.starts_with("fig-4-"))
        .collect();
    ch4.sort_by(|a, b| a.id.cmp(&b.id));
    for f in ch4 {
        fig(&mut s, f);
    }
    s.push_str("<h2 id=\"ch5\">Chapter 5 — Seat parameters</h2>");
    for t in tables.iter().filter(|t| {
        t.id.starts_with("table-5") || t.id == "table-deflections" || t.id == "table-sensitivity"
    }) {
        tab(&mut s, t);
    }
    let mut ch5: Vec<&Figure> = figures
        .iter()
        .filter(|f| f.id.starts_with("fig-5-"))
        .collect();
    ch5.sort_by(|a, b| a.id.cmp(&b.id));
    for f in ch5 {
        fig(&mut s, f);
    }
    s.push_str("<h2 id=\"ride\">Beyond the thesis — the seats on real roads</h2><p>The thesis stops at sinusoids and names random road excitation as its first future work. Here a quarter car (model-spec/vehicles/quarter-car.yaml) carries each seat over ISO 8608 roads; the evaluation follows ISO 2631-1 (comfort, Annex C; health guidance caution zone, Annex B).</p>");
    for t in tables.iter().filter(|t| t.id == "table-ride") {
        tab(&mut s, t);
    }
    for f in figures.iter().filter(|f| f.id.starts_with("fig-6-")) {
        fig(&mut s, f);
    }
    s.push_str("<h2 id=\"modes\">Modes</h2>");
    for t in tables
        .iter()
        .filter(|t| t.id == "table-modes" || t.id == "table-poles")
    {
        tab(&mut s, t);
    }
    s.push_str("<p class=\"note\">Generated by <code>seatdyn report</code>.</p></body></html>");
    s
}
