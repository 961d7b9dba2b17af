//! Biodynamics (thesis §1.4) and the comparison of the two backrest angles (§3.3.3):
//! apparent mass, driving-point impedance and seat-to-head transmissibility of the thesis
//! human on the three seats at 21° and 0°, the literature occupants of §1.3 on the hard
//! seat, and a table that compares 21° with 0° and states seatdyn's verdict beside the
//! thesis's.

use super::{ids, Contents, Findings, Section};
use crate::document::{fx, series_csv, Figure, Table};
use crate::thesis_data::{model, occupant_style, BODIES, CASES, LITERATURE_OCCUPANTS};
use crate::{Inputs, ReportError};
use seatdyn::biodynamic::{biodynamics, Biodynamics};
use seatdyn::frf::{grid, FrfSolver, Input};
use seatdyn::power::{absorbed_power, thesis_grid, Amplitude, PowerOptions};
use seatdyn::system::LinearSystem;
use seatdyn::C64;
use seatdyn_chart::{LineChart, Scale, Series};

pub const SECTION: Section = Section {
    anchor: "bio",
    nav: "Biodynamics",
    heading: "Biodynamics and the two backrest angles",
    intro: "<p>Apparent mass (seat-pan force over floor acceleration), driving-point impedance and seat-to-head transmissibility (head over seat-pan surface, vertical) at the seat pan the specs tag (the pelvis and thigh contacts); the literature occupants of thesis §1.3 on the hard seat (Figs. 1.1–1.8 are missing from the text; docs/decisions.md gives the readings). At low frequency the apparent mass tends to the static mass the seat pan carries: the 14-DOF human's feet are joined to the floor (J1), so the softer the seat, the more of the body the feet carry (about 38 kg of 71 kg on the hard seat, 32 kg on the cushions, 11 kg on the suspended seat at 0.01 Hz), while each literature occupant rests wholly on the seat and tends to its printed total mass. The table compares the 21° and 0° backrests of §3.3.3.</p>",
    figure_ids: || ids(&["fig-bio-01", "fig-bio-02", "fig-bio-03", "fig-bio-04", "fig-bio-05"]),
    table_ids: || ids(&["table-3-3-3"]),
    build,
};

fn freq() -> Vec<f64> {
    grid(0.5, 20.0, 0.1)
}

fn mag(v: &[C64]) -> Vec<f64> {
    v.iter().map(|c| c.norm()).collect()
}

fn chart(id: &str, caption: &str, (y_label, y_unit): (&str, &str), series: Vec<Series>) -> Figure {
    Figure {
        id: id.into(),
        caption: caption.into(),
        csv: series_csv("f_hz", y_unit, &series),
        svg: LineChart {
            title: caption.split(" — ").last().unwrap_or(caption).into(),
            x_label: "Frequency (Hz)".into(),
            y_label: y_label.into(),
            x_scale: Scale::Log,
            y_scale: Scale::Linear,
            x_range: Some((0.5, 20.0)),
            y_range: None,
            series,
        }
        .to_svg(760, 460),
    }
}

fn build(inputs: &Inputs, _: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)("apparent mass, impedance and seat-to-head transmissibility (thesis 1.4)");
    let f = freq();
    let err = |e: seatdyn::biodynamic::BioError| ReportError::Analysis {
        step: "biodynamics",
        message: e.to_string(),
    };
    let mut seats: Vec<(String, Biodynamics)> = Vec::new();
    for angle in ["21", "0"] {
        for (label, c) in CASES {
            let d = model(&format!("{c}-{angle}"));
            seats.push((
                format!("{label}, {angle}°"),
                biodynamics(&d, &d.defaults(), &f).map_err(err)?,
            ));
        }
    }
    let per = |pick: &dyn Fn(&Biodynamics) -> Vec<f64>| -> Vec<Series> {
        seats
            .iter()
            .map(|(n, b)| Series::new(n.clone(), f.clone(), pick(b)))
            .collect()
    };
    let mut figures = vec![
        chart(
            "fig-bio-01",
            "Vertical apparent mass at the seat pan, three seats at 21° and 0°",
            ("|M(f)| (kg)", "kg"),
            per(&|b| mag(&b.apparent_mass[1])),
        ),
        chart(
            "fig-bio-02",
            "Vertical driving-point impedance at the seat pan, three seats at 21° and 0°",
            ("|Z(f)| (N s/m)", "N s/m"),
            per(&|b| mag(&b.impedance[1])),
        ),
        chart(
            "fig-bio-03",
            "Vertical seat-to-head transmissibility, three seats at 21° and 0°",
            ("|head z / seat-pan z|", "-"),
            per(&|b| b.stht.as_ref().map_or(vec![], |t| mag(&t[1][1]))),
        ),
    ];
    let mut apms = Vec::new();
    let mut stht = Vec::new();
    for (k, (name, label)) in LITERATURE_OCCUPANTS.into_iter().enumerate() {
        let d = model(&format!("{name}-hard"));
        let b = biodynamics(&d, &d.defaults(), &f).map_err(err)?;
        let style = occupant_style(1 + k);
        apms.push(Series::new(label, f.clone(), mag(&b.apparent_mass[1])).with_style(style));
        if let Some(t) = &b.stht {
            stht.push(Series::new(label, f.clone(), mag(&t[1][1])).with_style(style));
        }
    }
    figures.push(chart(
        "fig-bio-04",
        "Vertical apparent mass of the literature occupants (thesis 1.3) on the hard seat",
        ("|M(f)| (kg)", "kg"),
        apms,
    ));
    figures.push(chart(
        "fig-bio-05",
        "Vertical seat-to-head transmissibility of the literature occupants on the hard seat",
        ("|head z / floor z|", "-"),
        stht,
    ));
    (inputs.progress)("comparison of the 21 and 0 degree backrests (thesis 3.3.3)");
    Ok(Contents {
        tables: vec![backrest_comparison()],
        figures,
    })
}

/// Peak |transmissibility| and its frequency of one body DOF for an input.
fn peak(solver: &FrfSolver, f: &[f64], dof: usize, input: &Input) -> (f64, f64) {
    let r = solver.sweep(f, input);
    (0..f.len())
        .map(|j| (r[(dof, j)].norm(), f[j]))
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a })
}

/// §3.3.3: per seat, body and direction, peak transmissibility at 21° and 0°; weighted
/// absorbed power at both angles; and a verdict counted from those numbers.
fn backrest_comparison() -> Table {
    let f = grid(0.1, 20.0, 0.05);
    let mut rows = Vec::new();
    let (mut lower21, mut total, mut power21) = (0, 0, 0);
    for (label, c) in CASES {
        let solvers: Vec<_> = ["21", "0"]
            .iter()
            .map(|a| {
                let d = model(&format!("{c}-{a}"));
                let s = FrfSolver::new(&LinearSystem::new(&d, &d.defaults()));
                (d, s)
            })
            .collect();
        for (dir, input, prefix) in [
            ("horizontal", Input::x0(), "x"),
            ("vertical", Input::z0(), "z"),
        ] {
            for (b, bname) in BODIES {
                let pk: Vec<(f64, f64)> = solvers
                    .iter()
                    .map(|(d, s)| {
                        peak(
                            s,
                            &f,
                            d.dof_index(&format!("{prefix}{b}")).expect("body DOF"),
                            &input,
                        )
                    })
                    .collect();
                total += 1;
                lower21 += usize::from(pk[0].0 < pk[1].0);
                rows.push(vec![
                    label.to_string(),
                    format!("body {b} ({bname}), {dir}"),
                    fx(pk[0].0, 3),
                    fx(pk[0].1, 2),
                    fx(pk[1].0, 3),
                    fx(pk[1].1, 2),
                ]);
            }
        }
        let opts = PowerOptions {
            amplitude: Amplitude::Acceleration(1.0),
            weighted: true,
            ..Default::default()
        };
        let p: Vec<f64> = solvers
            .iter()
            .map(|(d, _)| absorbed_power(d, &d.defaults(), &thesis_grid(), &opts).total())
            .collect();
        power21 += usize::from(p[0] < p[1]);
        rows.push(vec![
            label.to_string(),
            "weighted absorbed power, 1 m/s² (W)".into(),
            fx(p[0], 3),
            String::new(),
            fx(p[1], 3),
            String::new(),
        ]);
    }
    Table {
        id: "table-3-3-3".into(),
        caption: "Thesis §3.3.3 — backrest at 21° against 0°: peak transmissibility (and its frequency) of each body, and the weighted absorbed power".into(),
        header: vec!["seat".into(), "response".into(), "peak at 21° (m/m)".into(), "f (Hz) at 21°".into(), "peak at 0° (m/m)".into(), "f (Hz) at 0°".into()],
        rows,
        note: format!("Thesis: the 21° backrest \"has minimum magnitude of transmissibility and resonance frequency in both horizontal and vertical direction\" and isolates better. seatdyn, on the corrected models: the 21° peak is lower in {lower21} of {total} body responses, and the weighted absorbed power is lower at 21° on {power21} of 3 seats. Verdict: {}", if lower21 == total && power21 == 3 { "the thesis's conclusion holds." } else { "the thesis's \"21° is better in both directions\" does not hold without qualification; 21° lowers most vertical peaks, but not every peak, and not the fatigue measure on every seat." }),
    }
}
