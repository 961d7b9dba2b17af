//! Chapter 3: the ISO 2631-1 weightings (Fig. 3.1) and the transmissibility of the five
//! bodies on the three seats, horizontal and vertical, at backrest angles 21° and 0°
//! (Figs. 3.3–3.22).

use super::{numbered, Contents, Findings, Section};
use crate::document::{series_csv, Figure};
use crate::thesis_data::{model, BODIES, CASES};
use crate::{Inputs, ReportError};
use nalgebra::DMatrix;
use seatdyn::frf::{grid, FrfSolver, Input};
use seatdyn::system::LinearSystem;
use seatdyn::weighting::Weighting;
use seatdyn::C64;
use seatdyn_chart::{LineChart, Scale, Series};
use seatdyn_core::ModelDescription;

pub const SECTION: Section = Section {
    anchor: "ch3",
    nav: "Chapter 3",
    heading: "Chapter 3 — Transmissibility",
    intro: "<p>The cushions and the suspension lower the body's vertical resonances out of the 4–10 Hz band where ISO 2631-1 weights vertical vibration most (pelvis, torso and viscera: from about 5.5 Hz on the hard seat to 2.5–2.9 Hz), and above those resonances they cut the transmissibility of the pelvis, torso and viscera well below the hard seat's. Their peaks are not always lower: for the thighs and the head, and in several horizontal responses, Case 3's peak is at or above Case 1's (e.g. Fig. 3.7, 3.8, 3.10, 3.11). Horizontally the resonance shift is small (about 3.6 to 3.2 Hz for the pelvis, Fig. 3.4). Fig. 3.2 (a schematic of a transfer function) has no data and is not reproduced.</p>",
    figure_ids: || {
        let mut v = vec!["fig-3-01".to_string()];
        v.extend(numbered("fig-3-", 3..=22));
        v
    },
    table_ids: Vec::new,
    build,
};

fn build(inputs: &Inputs, _: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)("ISO 2631-1 weighting curves (Fig. 3.1)");
    let mut figures = vec![weightings()];
    (inputs.progress)(
        "transmissibility of bodies 1-5, three seats, 21 and 0 degrees (Fig. 3.3-3.22)",
    );
    figures.extend(transmissibility());
    Ok(Contents {
        tables: Vec::new(),
        figures,
    })
}

/// Fig. 3.1: |W(f)| of W_k, W_d and W_c on log-log axes.
fn weightings() -> Figure {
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
        style: None,
    })
    .collect();
    Figure {
        id: "fig-3-01".into(),
        caption: "Fig. 3.1 — ISO 2631-1 frequency weightings (Annex A filters)".into(),
        csv: series_csv("f_hz", "-", &wseries),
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
    }
}

/// A seat's model with its responses to x0 and to z0 (DOF × frequency).
type Responses = (ModelDescription, DMatrix<C64>, DMatrix<C64>);

/// Figs. 3.3–3.22: per angle, per direction, per body, the three seats overlaid.
fn transmissibility() -> Vec<Figure> {
    let f_t = grid(0.1, 20.0, 0.05);
    let mut figures = Vec::new();
    let mut fig_no = 3;
    for angle in ["21", "0"] {
        let resp: Vec<Responses> = CASES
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
                            style: None,
                        }
                    })
                    .collect();
                let sym = if dir == 0 {
                    format!("|H(f)| = |x{b}/x0|")
                } else {
                    format!("|V(f)| = |z{b}/z0|")
                };
                figures.push(Figure {
                    id: format!("fig-3-{fig_no:02}"),
                    caption: format!("Fig. 3.{fig_no} — Transmissibility of body {b} ({bname}) in the {dir_name} direction (α = {angle}°)"),
                    csv: series_csv("f_hz", "m/m", &series),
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
    figures
}
