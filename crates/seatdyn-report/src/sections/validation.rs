//! Validation against the ISO 5982:2001 idealised seat-to-head transmissibility: every
//! built-in occupant on the hard seat against the standard's mean curve (error measures
//! and an overlay), and the thesis's 14-DOF occupant fitted to it (before and after).

use super::{ids, Contents, Findings, Section};
use crate::document::{fx, series_csv, stack_svgs, Figure, Table};
use crate::thesis_data::{model, occupant_style, LITERATURE_OCCUPANTS, REFERENCE_STYLE};
use crate::{Inputs, ReportError};
use seatdyn::design::Variable;
use seatdyn::fit::measures::{compare, Comparison};
use seatdyn::fit::reference::iso5982_target;
use seatdyn::fit::solve::{fit, Settings, Weighted};
use seatdyn::fit::Target;
use seatdyn::C64;
use seatdyn_chart::{LineChart, Scale, Series};

pub const SECTION: Section = Section {
    anchor: "validation",
    nav: "Validation",
    heading: "Validation against ISO 5982 and a fitted occupant",
    intro: "<p>ISO 5982:2001 (Annex C) gives the idealised vertical seat-to-head transmissibility (STHT) of people sitting erect on a rigid seat without backrest (49–93 kg, 0.5–20 Hz) as a rational function of frequency. Each built-in occupant on the hard seat is compared with it — the normalised r.m.s. error of the complex difference and of the magnitude, and the primary resonance — and the thesis's 14-DOF occupant (Case 1, 21° backrest) is fitted to it: twelve stiffnesses and dampings on the vertical path (seat contacts, the joints above the thighs, the viscera), differential evolution then Levenberg–Marquardt on exact gradients, with 95 % intervals (<code>seatdyn fit</code>). Models without a head site have no STHT. The thesis model carries a backrest the standard's subjects lacked; the fit shows how far its structure can follow the curve, not a better human.</p>",
    figure_ids: || ids(&["fig-val-01", "fig-val-02"]),
    table_ids: || ids(&["table-val-1", "table-val-2"]),
    build,
};

/// The thesis occupant's parameters fitted to the ISO 5982 STHT.
pub const FITTED: [&str; 12] = [
    "K_v1", "K_v2", "K_2", "K_3", "K_4", "K_v5", "C_v1", "C_v2", "C_2", "C_3", "C_4", "C_v5",
];

/// The thesis human on the hard seat: the model the fit starts from.
pub const FIT_MODEL: &str = "case1-21";

fn grid() -> Vec<f64> {
    (0..200)
        .map(|i| 0.5 * 40f64.powf(f64::from(i) / 199.0))
        .collect()
}

fn mag(v: &[C64]) -> Vec<f64> {
    v.iter().map(|z| z.norm()).collect()
}

/// One overlay panel: the target's magnitude (black, the reference style) and each model's
/// (in the order given), against frequency.
pub fn overlay_svg(title: &str, target: &Target, models: &[(String, Vec<C64>)]) -> String {
    let styled: Vec<_> = models
        .iter()
        .enumerate()
        .map(|(i, (n, h))| (n.clone(), h.clone(), i))
        .collect();
    overlay_chart(title, target, &overlay_series(target, &styled))
}

/// The overlay's series: the target, then each model `(name, response, chart style)`.
fn overlay_series(target: &Target, models: &[(String, Vec<C64>, usize)]) -> Vec<Series> {
    let reference = Series::new(
        target.name.clone(),
        target.freq_hz.clone(),
        mag(&target.value),
    )
    .with_style(REFERENCE_STYLE);
    std::iter::once(reference)
        .chain(
            models.iter().map(|(n, h, k)| {
                Series::new(n.clone(), target.freq_hz.clone(), mag(h)).with_style(*k)
            }),
        )
        .collect()
}

/// The target quantity's unit for a CSV header (`-` for a ratio).
fn target_unit(target: &Target) -> &'static str {
    match target.quantity.unit() {
        "" => "-",
        u => u,
    }
}

fn overlay_chart(title: &str, target: &Target, series: &[Series]) -> String {
    let unit = match target.quantity.unit() {
        "" => String::new(),
        u => format!(" ({u})"),
    };
    LineChart {
        title: title.into(),
        x_label: "Frequency (Hz)".into(),
        y_label: format!("|{}|{unit}", target.quantity.stem()),
        x_scale: Scale::Log,
        y_scale: Scale::Linear,
        x_range: None,
        y_range: None,
        series: series.to_vec(),
    }
    .to_svg(760, 460)
}

/// Several standalone SVGs one above the other.
pub fn stacked(svgs: &[String]) -> String {
    stack_svgs(&svgs.concat())
}

fn row(label: &str, c: &Comparison) -> Vec<String> {
    vec![
        label.to_string(),
        fx(c.nrmse, 4),
        fx(c.nrmse_magnitude, 4),
        fx(c.peak_hz_model, 3),
        fx(c.peak_hz_target, 3),
        fx(c.peak_model, 4),
        fx(c.peak_target, 4),
    ]
}

fn analysis(e: seatdyn::Error) -> ReportError {
    ReportError::Analysis {
        step: "validation",
        message: e.to_string(),
    }
}

fn build(inputs: &Inputs, _: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)("occupants against the ISO 5982 seat-to-head transmissibility");
    let target = iso5982_target(&grid());
    let mut rows = Vec::new();
    let mut curves = Vec::new();
    let occupants = std::iter::once((FIT_MODEL.to_string(), "Thesis 14-DOF (Case 1, 21°)")).chain(
        LITERATURE_OCCUPANTS
            .iter()
            .map(|(n, l)| (format!("{n}-hard"), *l)),
    );
    for (k, (name, label)) in occupants.enumerate() {
        let d = model(&name);
        if d.site(seatdyn_core::SiteTag::Head).is_none() {
            rows.push(vec![
                label.to_string(),
                "no head site".into(),
                "".into(),
                "".into(),
                "".into(),
                "".into(),
                "".into(),
            ]);
            continue;
        }
        let c = compare(&d, &d.defaults(), std::slice::from_ref(&target)).map_err(analysis)?;
        rows.push(row(label, &c[0].comparison));
        curves.push((label.to_string(), c[0].model.clone(), occupant_style(k)));
    }
    let table1 = Table {
        id: "table-val-1".into(),
        caption: "Built-in occupants on the hard seat against the ISO 5982:2001 STHT (0.5–20 Hz, 200 log-spaced frequencies)".into(),
        header: ["occupant", "NRMSE complex (-)", "NRMSE magnitude (-)", "peak model (Hz)", "peak ISO (Hz)", "peak |STHT| model (-)", "peak |STHT| ISO (-)"]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        rows,
        note: "NRMSE: √(Σ|H_model − H_ISO|² / Σ|H_ISO|²) (complex) and the same of the magnitudes; peaks refined by a parabola through the largest grid value.".into(),
    };
    let target = Target {
        name: "ISO 5982".into(),
        ..target
    };
    let series = overlay_series(&target, &curves);
    let fig1 = Figure {
        id: "fig-val-01".into(),
        caption: "Vertical seat-to-head transmissibility of the built-in occupants on the hard seat against ISO 5982:2001".into(),
        csv: series_csv("f_hz", target_unit(&target), &series),
        svg: overlay_chart("Occupants against the ISO 5982 STHT", &target, &series),
    };
    let (table2, fig2) = fitted(inputs, &target)?;
    Ok(Contents {
        tables: vec![table1, table2],
        figures: vec![fig1, fig2],
    })
}

/// The thesis occupant fitted to the ISO curve: parameters with intervals, errors before
/// and after, and the overlay.
fn fitted(inputs: &Inputs, target: &Target) -> Result<(Table, Figure), ReportError> {
    (inputs.progress)("the 14-DOF occupant fitted to ISO 5982 (12 parameters)");
    let d = model(FIT_MODEL);
    let p0 = d.defaults();
    let vars: Vec<Variable> = FITTED
        .iter()
        .map(|n| {
            let v = p0[d.param_index(n).expect("a parameter of the thesis human")];
            Variable {
                param: n.to_string(),
                lower: v / 10.0,
                upper: v * 10.0,
            }
        })
        .collect();
    let targets = [Weighted {
        target: target.clone(),
        weight: 1.0,
    }];
    let f = fit(&d, &p0, &targets, &vars, &Settings::default()).map_err(analysis)?;
    let before = compare(&d, &p0, std::slice::from_ref(target)).map_err(analysis)?;
    let after = compare(&d, &f.params, std::slice::from_ref(target)).map_err(analysis)?;
    let mut rows = parameter_rows(&d, &p0, &f);
    let (b, a) = (&before[0].comparison, &after[0].comparison);
    for (what, x, y, dec) in [
        ("NRMSE complex", b.nrmse, a.nrmse, 4),
        ("NRMSE magnitude", b.nrmse_magnitude, a.nrmse_magnitude, 4),
        (
            "peak frequency (Hz), ISO 5982 at 4.481",
            b.peak_hz_model,
            a.peak_hz_model,
            3,
        ),
        (
            "peak |STHT|, ISO 5982 at 1.502",
            b.peak_model,
            a.peak_model,
            4,
        ),
    ] {
        rows.push(vec![
            what.into(),
            "".into(),
            fx(x, dec),
            fx(y, dec),
            "".into(),
            "".into(),
            "".into(),
        ]);
    }
    let table = Table {
        id: "table-val-2".into(),
        caption: "The thesis's 14-DOF occupant (Case 1, 21°) fitted to the ISO 5982 STHT: parameters, 95 % intervals and errors before and after".into(),
        header: ["parameter", "unit", "thesis", "fitted", "95 % low", "95 % high", "determined"]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        rows,
        note: format!(
            "Bounds: a decade either side of the thesis value; {} curve evaluations. \
             Not determined: the data leave the parameter free or its interval spans more than a factor e.",
            f.evaluations
        ),
    };
    // The thesis values keep the 14-DOF human's style of fig-val-01; the fit takes the first
    // style no occupant uses.
    let models = vec![
        (
            "thesis values".to_string(),
            before[0].model.clone(),
            occupant_style(0),
        ),
        (
            "fitted".to_string(),
            after[0].model.clone(),
            occupant_style(1 + LITERATURE_OCCUPANTS.len()),
        ),
    ];
    let target = Target {
        name: "ISO 5982".into(),
        ..target.clone()
    };
    let series = overlay_series(&target, &models);
    let figure = Figure {
        id: "fig-val-02".into(),
        caption: "The 14-DOF occupant fitted to the ISO 5982 STHT: before and after".into(),
        csv: series_csv("f_hz", target_unit(&target), &series),
        svg: overlay_chart("14-DOF occupant fitted to ISO 5982", &target, &series),
    };
    Ok((table, figure))
}

/// One row per fitted parameter: name, unit, thesis value, fitted, interval, determined.
fn parameter_rows(
    d: &seatdyn_core::ModelDescription,
    p0: &[f64],
    f: &seatdyn::fit::solve::Fit,
) -> Vec<Vec<String>> {
    f.estimates
        .iter()
        .map(|e| {
            let i = d.param_index(&e.name).expect("a fitted parameter");
            vec![
                e.name.clone(),
                d.params[i].role.si_unit().to_string(),
                fx(p0[i], 1),
                fx(e.value, 1),
                fx(e.ci95[0], 1),
                fx(e.ci95[1], 1),
                (if e.determined { "yes" } else { "no" }).to_string(),
            ]
        })
        .collect()
}
