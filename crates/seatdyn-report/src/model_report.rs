//! The report of one model (`seatdyn report --model NAME|SPEC`): what the thesis report shows
//! for its six models, for any model the spec language can state — transmissibility of every
//! body, seat-pan biodynamics, absorbed power by body, modes, the ride on ISO 8608 roads
//! (where the model has a seat-pan site and can stand on the quarter car) and the optimum
//! seat (where the spec declares design variables). Everything is driven by the spec's roles
//! and sites; which parts of the page exist follows from what the model declares.

use crate::document::{fx, series_csv, Figure, Table};
use crate::html;
use crate::{Document, ReportError};
use seatdyn::biodynamic::biodynamics;
use seatdyn::design::declared_variables;
use seatdyn::frf::{grid, FrfSolver, Input};
use seatdyn::power::{absorbed_power, Amplitude, PowerOptions};
use seatdyn::ride::{random_grid, spectrum, RandomInput};
use seatdyn::road::{RoadClass, RoadPsd};
use seatdyn::spectral_power::{mean_absorbed_power, Band, Spectrum};
use seatdyn::system::LinearSystem;
use seatdyn_chart::{LineChart, Scale, Series};
use seatdyn_core::{DofKind, ModelDescription, SiteTag};

/// What the caller supplies for a model report.
pub struct ModelInputs<'a> {
    pub desc: &'a ModelDescription,
    /// The model composed on the quarter car, for the ride section (`None`: no ride).
    pub on_vehicle: Option<&'a ModelDescription>,
    pub progress: &'a dyn Fn(&str),
    /// What wrote the report, for the page's footer (version, commit, date).
    pub provenance: &'a str,
}

/// One part of the page.
pub struct Part {
    pub anchor: &'static str,
    pub heading: String,
    pub intro: String,
    pub tables: Vec<Table>,
    pub figures: Vec<Figure>,
}

fn analysis<E: ToString>(step: &'static str) -> impl Fn(E) -> ReportError {
    move |e| ReportError::Analysis {
        step,
        message: e.to_string(),
    }
}

/// |response| of each body's translational DOF along the input axis, 0.1–20 Hz.
fn transmissibility(d: &ModelDescription) -> Vec<Figure> {
    let f = grid(0.1, 20.0, 0.05);
    let sys = LinearSystem::new(d, &d.defaults());
    let solver = FrfSolver::new(&sys);
    let r = solver.sweep_many(&f, &[Input::rigid(d, 0), Input::rigid(d, 1)]);
    let mut figures = Vec::new();
    for (axis, (kind, input)) in [(DofKind::X, "x0"), (DofKind::Z, "z0")].iter().enumerate() {
        let series: Vec<Series> = d
            .dofs
            .iter()
            .enumerate()
            .filter(|(_, x)| x.kind == *kind)
            .map(|(i, x)| Series {
                name: format!("{} ({})", x.name, x.body),
                x: f.clone(),
                y: (0..f.len()).map(|j| r[axis][(i, j)].norm()).collect(),
                style: None,
            })
            .collect();
        if series.is_empty() {
            continue;
        }
        let id = format!("model-frf-{input}");
        figures.push(Figure {
            caption: format!(
                "Transmissibility of every body's CG to {input} (m/m), {}",
                d.name
            ),
            csv: series_csv("f_hz", "m/m", &series),
            svg: LineChart {
                title: format!("{}: response to {input}", d.name),
                x_label: "Frequency (Hz)".into(),
                y_label: format!("|q / {input}|"),
                x_scale: Scale::Log,
                y_scale: Scale::Linear,
                x_range: Some((0.1, 20.0)),
                y_range: None,
                series,
            }
            .to_svg(760, 460),
            id,
        });
    }
    figures
}

/// Vertical apparent mass at the seat pan and seat-to-head transmissibility.
fn biodynamic_figures(d: &ModelDescription) -> Result<Vec<Figure>, ReportError> {
    let f = grid(0.5, 20.0, 0.1);
    let b = biodynamics(d, &d.defaults(), &f).map_err(analysis("biodynamics"))?;
    let mag = |v: &[seatdyn::C64]| v.iter().map(|c| c.norm()).collect::<Vec<_>>();
    let mut figs = vec![line_figure(
        "model-apms",
        format!("Vertical apparent mass at the seat pan (kg), {}", d.name),
        ("Apparent mass |F/a| (kg)", "kg"),
        vec![
            Series::new("over the floor", f.clone(), mag(&b.apparent_mass[1])),
            Series::new(
                "driving point (seat surface)",
                f.clone(),
                mag(&b.apparent_mass_seat[1]),
            ),
        ],
    )];
    if let Some(t) = &b.stht {
        figs.push(line_figure(
            "model-stht",
            format!("Seat-to-head transmissibility, vertical, {}", d.name),
            ("|head z / seat-pan z|", "-"),
            vec![Series::new("STHT zz", f.clone(), mag(&t[1][1]))],
        ));
    }
    Ok(figs)
}

fn line_figure(
    id: &str,
    caption: String,
    (y_label, y_unit): (&str, &str),
    series: Vec<Series>,
) -> Figure {
    Figure {
        id: id.into(),
        csv: series_csv("f_hz", y_unit, &series),
        svg: LineChart {
            title: caption.clone(),
            x_label: "Frequency (Hz)".into(),
            y_label: y_label.into(),
            x_scale: Scale::Log,
            y_scale: Scale::Linear,
            x_range: None,
            y_range: None,
            series,
        }
        .to_svg(760, 420),
        caption,
    }
}

/// Weighted power by body: the thesis's tone sum (1 m/s², 1–20 Hz) and the mean power for
/// white floor acceleration.
fn power_table(d: &ModelDescription) -> Result<Table, ReportError> {
    let p = d.defaults();
    let opts = PowerOptions {
        amplitude: Amplitude::Acceleration(1.0),
        weighted: true,
        ..Default::default()
    };
    let tones = absorbed_power(d, &p, &grid(1.0, 20.0, 1.0), &opts);
    let white = Spectrum::white_acceleration(0.1, [1.0, 1.0]);
    let band = Band::new(0.5, 80.0).map_err(analysis("power"))?;
    let mean = mean_absorbed_power(d, &p, &white, band, &opts, 1e-5).map_err(analysis("power"))?;
    let mean_by_body = mean.by_body();
    let mut rows: Vec<Vec<String>> = tones
        .by_body()
        .into_iter()
        .map(|(b, w)| {
            let m = mean_by_body.iter().find(|x| x.0 == b).map_or(0.0, |x| x.1);
            vec![b, fx(w, 4), fx(m, 5)]
        })
        .collect();
    rows.push(vec![
        "total".into(),
        fx(tones.total(), 4),
        fx(mean.total_w, 5),
    ]);
    Ok(Table {
        id: "model-power".into(),
        caption: format!("Weighted absorbed power of the occupant by body, {}", d.name),
        header: vec![
            "body".into(),
            "tone sum, 1 m/s² at 1–20 Hz (W)".into(),
            "mean, white 0.1 (m/s²)²/Hz, 0.5–80 Hz (W)".into(),
        ],
        rows,
        note: "Occupant translational dampers, x0 and z0 independent. The tone sum is the thesis's convention and grows with the number of tones; the mean power is grid-independent.".into(),
    })
}

fn modes_table(d: &ModelDescription) -> Table {
    let m = seatdyn::modes::modes(d, &d.defaults());
    let rows = m
        .undamped
        .iter()
        .enumerate()
        .map(|(k, u)| {
            vec![
                format!("{}", k + 1),
                fx(u.freq_hz, 3),
                d.dofs[u.dominant].name.clone(),
                format!("{:.0} %", 100.0 * u.share),
            ]
        })
        .collect();
    Table {
        id: "model-modes".into(),
        caption: format!("Undamped natural frequencies, {}", d.name),
        header: vec![
            "mode".into(),
            "f (Hz)".into(),
            "dominant DOF".into(),
            "energy share".into(),
        ],
        rows,
        note: crate::document::dof_legend(d),
    }
}

/// Seat-pan a_w, vibration total value and SEAT on ISO 8608 roads at three speeds.
fn ride_table(v: &ModelDescription) -> Result<Table, ReportError> {
    let grid_f = random_grid(400);
    let zero = |_: f64| 0.0;
    let mut rows = Vec::new();
    for class in ["A", "B", "C", "D", "E"] {
        let road = RoadPsd::class(RoadClass::parse(class).map_err(analysis("ride"))?);
        for kmh in [40.0, 70.0, 100.0] {
            let speed = kmh / 3.6;
            let z = |f: f64| road.temporal(f, speed);
            // A vehicle with its own wheel inputs gets the road under each, delayed.
            let s = if v.inputs == seatdyn_core::ModelInput::defaults() {
                spectrum(
                    v,
                    &v.defaults(),
                    &RandomInput { x0: &zero, z0: &z },
                    &grid_f,
                )
            } else {
                seatdyn::ride::road_spectrum(v, &v.defaults(), &z, speed, &grid_f)
            }
            .map_err(analysis("ride"))?;
            let seat_z = s
                .channels
                .iter()
                .position(|c| c.name == "seat.z")
                .map_or(f64::NAN, |i| s.a_w[i]);
            let seat = s.seat_value_percent()[1];
            rows.push(vec![
                class.to_string(),
                format!("{kmh}"),
                fx(seat_z, 4),
                fx(s.vtv, 4),
                seat.map_or("-".into(), |x| fx(x, 1)),
                fx(s.absorbed_power_w, 4),
            ]);
        }
    }
    Ok(Table {
        id: "model-ride".into(),
        caption: format!("On the quarter car over ISO 8608 roads, {}", v.name),
        header: vec![
            "road".into(),
            "km/h".into(),
            "seat z a_w (m/s²)".into(),
            "vibration total value (m/s²)".into(),
            "SEAT z (%)".into(),
            "absorbed power (W)".into(),
        ],
        rows,
        note: "Frequency domain, vertical road input; SEAT = seat-surface over floor weighted r.m.s. (ISO 10326-1).".into(),
    })
}

/// The constrained optimum for 1 m/s² acceleration tones, where the spec declares variables:
/// `seatdyn optimize MODEL --excitation acceleration:1` (`seatdyn_app::optimize`).
fn optimum_table(d: &ModelDescription) -> Result<Option<Table>, ReportError> {
    if declared_variables(d).is_empty() {
        return Ok(None);
    }
    let s = seatdyn_app::Session::of(d.clone(), d.defaults());
    let req = seatdyn_app::optimize::Request {
        input: "acceleration:1".into(),
        ..Default::default()
    };
    let prepared = seatdyn_app::optimize::prepare(&s, &req).map_err(analysis("optimisation"))?;
    let o = seatdyn_app::optimize::optimum::run(&s, &req, &prepared, &mut |_| {})
        .map_err(analysis("optimisation"))?;
    let mut rows: Vec<Vec<String>> = o
        .variables
        .iter()
        .zip(o.params.iter())
        .zip(&o.baseline_values)
        .map(|((v, (_, x)), b)| {
            vec![
                v.param.clone(),
                o.units.get(&v.param).copied().unwrap_or("").to_string(),
                fx(*b, 1),
                fx(*x, 1),
                fx(v.lower, 1),
                fx(v.upper, 1),
            ]
        })
        .collect();
    rows.push(vec![
        "weighted power (W)".into(),
        "W".into(),
        fx(o.baseline_w, 4),
        fx(o.optimizer_objective_w, 4),
        String::new(),
        String::new(),
    ]);
    Ok(Some(Table {
        id: "model-optimum".into(),
        caption: format!(
            "Optimum seat within the declared bounds and limits, {}",
            d.name
        ),
        header: vec![
            "parameter".into(),
            "unit".into(),
            "baseline".into(),
            "optimum".into(),
            "lower".into(),
            "upper".into(),
        ],
        rows,
        note: if o.feasible {
            "Every declared limit is met.".into()
        } else {
            "The limits could not all be met within the bounds.".into()
        },
    }))
}

/// Every part of the page the model supports.
pub fn parts(inputs: &ModelInputs) -> Result<Vec<Part>, ReportError> {
    let d = inputs.desc;
    let part = |anchor, heading: &str, tables, figures| Part {
        anchor,
        heading: heading.into(),
        intro: String::new(),
        tables,
        figures,
    };
    (inputs.progress)("transmissibility");
    let mut out = vec![part("frf", "Transmissibility", vec![], transmissibility(d))];
    if d.site(SiteTag::SeatPan)
        .is_some_and(|s| !s.groups.is_empty())
    {
        (inputs.progress)("biodynamics at the seat pan");
        out.push(part("bio", "Biodynamics", vec![], biodynamic_figures(d)?));
    }
    (inputs.progress)("absorbed power");
    out.push(part(
        "power",
        "Absorbed power",
        vec![power_table(d)?],
        vec![],
    ));
    out.push(part("modes", "Modes", vec![modes_table(d)], vec![]));
    if let Some(v) = inputs
        .on_vehicle
        .filter(|v| v.site(SiteTag::SeatPan).is_some())
    {
        (inputs.progress)("ride on ISO 8608 roads");
        out.push(part(
            "ride",
            "Ride on ISO 8608 roads",
            vec![ride_table(v)?],
            vec![],
        ));
    }
    if let Some(t) = {
        (inputs.progress)("optimisation");
        optimum_table(d)?
    } {
        out.push(part("optimum", "Optimum seat", vec![t], vec![]));
    }
    Ok(out)
}

/// The documents of a model report: figures (SVG, PNG with the feature, CSV), tables (CSV)
/// and `index.html`.
pub fn build_model(inputs: &ModelInputs) -> Result<Vec<Document>, ReportError> {
    let parts = parts(inputs)?;
    let mut docs = Vec::new();
    for p in &parts {
        for f in &p.figures {
            docs.extend(crate::figure_documents(f)?);
        }
        for t in &p.tables {
            docs.push(Document {
                path: format!("tables/{}.csv", t.id),
                contents: crate::document::ascii(&t.csv()).into_bytes(),
            });
        }
    }
    docs.push(Document {
        path: "index.html".into(),
        contents: html::model_page(inputs.desc, &parts, crate::PNG, inputs.provenance).into_bytes(),
    });
    Ok(docs)
}

/// The files a model report writes, known without computing it (the same decisions as
/// [`parts`]).
pub fn files(d: &ModelDescription, has_vehicle: bool) -> Vec<String> {
    let mut figs = Vec::new();
    for (kind, input) in [(DofKind::X, "x0"), (DofKind::Z, "z0")] {
        if d.dofs.iter().any(|x| x.kind == kind) {
            figs.push(format!("model-frf-{input}"));
        }
    }
    if d.site(SiteTag::SeatPan)
        .is_some_and(|s| !s.groups.is_empty())
    {
        figs.push("model-apms".into());
        if d.site(SiteTag::Head).is_some() {
            figs.push("model-stht".into());
        }
    }
    let mut tables = vec!["model-power".to_string(), "model-modes".into()];
    if has_vehicle {
        tables.push("model-ride".into());
    }
    if !d.design.is_empty() {
        tables.push("model-optimum".into());
    }
    let mut v = Vec::new();
    for f in figs {
        v.extend(crate::figure_files(&f));
    }
    v.extend(tables.iter().map(|t| format!("tables/{t}.csv")));
    v.push("index.html".into());
    v
}
