//! Undamped modes and damped poles of the six thesis models (table-modes, table-poles).

use super::{ids, Contents, Findings, Section};
use crate::document::Table;
use crate::thesis_data::{model, THESIS_MODELS};
use crate::{Inputs, ReportError};

pub const SECTION: Section = Section {
    anchor: "modes",
    nav: "Modes",
    heading: "Modes",
    intro: "",
    figure_ids: Vec::new,
    table_ids: || ids(&["table-modes", "table-poles"]),
    build,
};

fn build(inputs: &Inputs, _: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)("modal tables of the thesis models");
    let mut descriptions = Vec::new();
    let mut mrows = Vec::new();
    let mut prows = Vec::new();
    // The model with the most DOFs names every DOF the tables show (the others are subsets).
    let widest = THESIS_MODELS
        .iter()
        .map(|n| model(n))
        .max_by_key(|d| d.n_dof())
        .expect("thesis models");
    let legend = crate::document::dof_legend(&widest);
    for name in THESIS_MODELS {
        let d = model(name);
        // The model's name on each row; its description once, in the note.
        let label = name.to_string();
        descriptions.push(format!("{name}: {}", d.description));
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
    let modes = Table {
        id: "table-modes".into(),
        caption: "Undamped modes of the thesis models: natural frequencies of K φ = ω² M φ and the DOF holding the largest share of each mode's kinetic energy".into(),
        header: vec!["model".into(), "mode".into(), "f (Hz)".into(), "dominant DOF".into(), "energy share".into()],
        rows: mrows,
        note: format!("Models: {}. {legend}", descriptions.join("; ")),
    };
    let poles = Table {
        id: "table-poles".into(),
        caption: "Damped poles of the thesis models (eigenvalues of the state matrix): natural frequency |λ|/2π and damping ratio −Re λ/|λ|, one line per complex pair or real pole".into(),
        header: vec!["model".into(), "pole".into(), "f_n (Hz)".into(), "ζ (-)".into(), "dominant DOF".into()],
        rows: prows,
        note: format!("Heavy human damping (C_v1 = 8010 N s/m, C_3 = 1790 N s/m) makes several poles real (overdamped); they have no resonance. Models: {}. {legend}", descriptions.join("; ")),
    };
    Ok(Contents {
        tables: vec![modes, poles],
        figures: Vec::new(),
    })
}
