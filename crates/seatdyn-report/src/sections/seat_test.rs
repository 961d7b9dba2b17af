//! Beyond the thesis: the virtual seat test (issue 23) on the shipped suspension seat, and
//! the linear seat against its nonlinear counterpart (issue 22 item 5): SEAT and VDV against
//! input magnitude 0.5-3 m/s² r.m.s., the Case 3 seat (case3-21) beside the same seat with
//! ±40 mm end-stops, 40 N friction and a progressive foam cushion
//! (`model-spec/examples/suspension-endstops.yaml`).

use super::{ids, Contents, Findings, Section};
use crate::document::{fx, significant_digits, Figure, Table};
use crate::thesis_data::model;
use crate::{Inputs, ReportError};
use seatdyn::seat_test::{classes, person, run, synthesis};
use seatdyn_chart::{LineChart, Scale, Series};
use seatdyn_core::ModelDescription;

/// The linear seat and the shipped example with its laws.
const LINEAR: &str = "case3-21";
pub const NONLINEAR_SPEC: &str = "model-spec/examples/suspension-endstops.yaml";
/// The classes of the table, the class whose shape the magnitude sweep scales, the sweep.
const CLASSES: [&str; 9] = [
    "EM1", "EM2", "EM3", "EM4", "EM5", "EM6", "EM7", "EM8", "EM9",
];
const SWEEP_CLASS: &str = "EM3";
const MAGNITUDES: [f64; 6] = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0];
/// One run each, 16 s after an 8 s lead-in, seed 1 (the report is reproducible bit for bit;
/// `seat-test` itself runs 64 s after 16 s).
const WINDOW_S: f64 = 16.0;
const LEAD_S: f64 = 8.0;
const SEED: u64 = 1;

pub const SECTION: Section = Section {
    anchor: "seat-test",
    nav: "Seat test",
    heading: "Beyond the thesis — the seat test, linear and nonlinear",
    intro: "<p>The ISO 10326-1 laboratory test in simulation (<code>seatdyn seat-test</code>): the platform drives the seat with a synthesised record of an input spectral class of EN ISO 7096 (earth-moving machinery, EM1–EM9), one run of 16 s per seat after an 8 s lead-in, the occupant of the model as the test person. SEAT is the seat-pan W_k-weighted r.m.s. over the platform's; a*_wS = SEAT · a*_wP, with a*_wP the class's intended weighted r.m.s. The linear Case 3 seat (case3-21) runs through the exact first-order hold; its nonlinear counterpart, the same seat with ±40 mm end-stops, 40 N of friction and a progressive foam cushion (<code>model-spec/examples/suspension-endstops.yaml</code>), through <code>seatdyn simulate</code>'s integrator from the static equilibrium under gravity.</p><p><b>Reading.</b> The linear seat's SEAT does not depend on the input's magnitude (its VDV is proportional to it), and classes whose spectra differ only in level (EM2, EM3, EM4) give it the same SEAT. The thesis's soft suspension (about 1.3 Hz with its occupant) amplifies the low-frequency classes EM1–EM4 (SEAT above 100 %) and isolates the higher ones (EM6: about a third). With these classes the nonlinear seat stays close to the linear one: its travel stays inside the ±40 mm free travel (no stop impact: its VDV is never above the linear seat's) and 40 N of friction is small beside the forces of an occupant shaken at 0.5–3 m/s², so the suspension slides; the friction adds a little damping (SEAT 1–2 % lower from 1 m/s²), and at 0.5 m/s² SEAT is slightly higher than the linear seat's, as friction holding the suspension at the smallest inputs would make it. The foam cushion's progressive curve, stiffer than the linear cushion under the occupant's weight, is what makes the largest difference, on the high-frequency classes (EM6 42 % against 34 %).</p>",
    figure_ids: || ids(&["fig-seat-magnitude", "fig-seat-vdv-magnitude"]),
    table_ids: || ids(&["table-seat-test-classes", "table-seat-magnitude"]),
    build,
};

fn analysis(message: impl ToString) -> ReportError {
    ReportError::Analysis {
        step: "seat test",
        message: message.to_string(),
    }
}

/// One run of `d` on a record of `class`: (SEAT, seat VDV).
fn one_run(d: &ModelDescription, class: &classes::InputClass) -> Result<(f64, f64), ReportError> {
    let s = synthesis::synthesize(class, WINDOW_S, SEED).map_err(analysis)?;
    let p = d.defaults();
    // The occupant as the model has it (scaling by its own mass leaves it unchanged).
    person::occupant_mass(d, &p).map_err(analysis)?;
    let platform = run::Platform {
        dt: s.dt,
        accel: &s.accel,
        displacement: &s.displacement,
        lead_in: (LEAD_S * synthesis::FS_HZ) as usize,
    };
    let r = run::run(d, &p, &platform).map_err(|e| analysis(format!("{}: {e}", d.name)))?;
    Ok((r.seat_value, r.vdv_seat_m_s1_75))
}

/// `class` with its PSD scaled to r.m.s. `a` over its band.
fn scaled(class: &classes::InputClass, a: f64) -> classes::InputClass {
    let k = (a / class.psd_rms()).powi(2);
    classes::InputClass {
        g0: class.g0 * k,
        rms_target: a,
        ..class.clone()
    }
}

fn build(inputs: &Inputs, _: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)(
        "seat test: EM classes and input magnitudes on the linear and the nonlinear Case 3 seat",
    );
    let linear = model(LINEAR);
    let nonlinear = (inputs.model_spec)(NONLINEAR_SPEC)
        .map_err(|e| analysis(format!("{NONLINEAR_SPEC}: {e}")))?;
    let table = classes::builtin().map_err(analysis)?;
    let class = |n: &str| classes::find(&table, n).map_err(analysis);
    let mut rows = Vec::new();
    for name in CLASSES {
        let c = class(name)?;
        let (sl, _) = one_run(&linear, c)?;
        let (sn, _) = one_run(&nonlinear, c)?;
        let a = c.weighted_rms();
        rows.push(vec![
            name.to_string(),
            fx(c.band_hz.1, 2),
            significant_digits(a, 4),
            fx(sl * 100.0, 2),
            significant_digits(sl * a, 4),
            fx(sn * 100.0, 2),
            significant_digits(sn * a, 4),
        ]);
    }
    let classes_table = Table {
        id: "table-seat-test-classes".into(),
        caption: "The seat test of EN ISO 7096's input classes on the Case 3 seat, linear (case3-21) and with end-stops, friction and a foam cushion".into(),
        header: ["class", "band top (Hz)", "a*_wP (m/s²)", "SEAT linear (%)", "a*_wS linear (m/s²)", "SEAT nonlinear (%)", "a*_wS nonlinear (m/s²)"]
            .map(String::from)
            .to_vec(),
        rows,
        note: "One run of 16 s per seat and class (seed 1), the model's own occupant; `seatdyn seat-test` runs the whole procedure (two persons, three runs each, the damping test).".into(),
    };
    let sweep = class(SWEEP_CLASS)?;
    let mut curves = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    let mut rows = Vec::new();
    for &a in &MAGNITUDES {
        let c = scaled(sweep, a);
        let (sl, vl) = one_run(&linear, &c)?;
        let (sn, vn) = one_run(&nonlinear, &c)?;
        for (v, x) in curves.iter_mut().zip([sl * 100.0, sn * 100.0, vl, vn]) {
            v.push(x);
        }
        rows.push(vec![
            fx(a, 1),
            fx(sl * 100.0, 2),
            fx(sn * 100.0, 2),
            significant_digits(vl, 4),
            significant_digits(vn, 4),
        ]);
    }
    let magnitude_table = Table {
        id: "table-seat-magnitude".into(),
        caption: format!("SEAT and seat VDV against input magnitude, class {SWEEP_CLASS}'s spectrum scaled to each r.m.s."),
        header: ["input r.m.s. (m/s²)", "SEAT linear (%)", "SEAT nonlinear (%)", "seat VDV linear (m/s^1.75)", "seat VDV nonlinear (m/s^1.75)"]
            .map(String::from)
            .to_vec(),
        rows,
        note: "VDV over one 16 s run.".into(),
    };
    let [sl, sn, vl, vn] = curves;
    let x = MAGNITUDES.to_vec();
    let figures = vec![
        figure(
            "fig-seat-magnitude",
            "SEAT against input magnitude",
            "SEAT (%)",
            &x,
            sl,
            sn,
        ),
        figure(
            "fig-seat-vdv-magnitude",
            "Seat VDV against input magnitude",
            "VDV (m/s^1.75)",
            &x,
            vl,
            vn,
        ),
    ];
    Ok(Contents {
        tables: vec![classes_table, magnitude_table],
        figures,
    })
}

fn figure(
    id: &str,
    title: &str,
    y: &str,
    x: &[f64],
    linear: Vec<f64>,
    nonlinear: Vec<f64>,
) -> Figure {
    let series = vec![
        Series::new("case3-21 (linear)", x.to_vec(), linear),
        Series::new("with end-stops, friction, foam", x.to_vec(), nonlinear),
    ];
    let unit = if id.contains("vdv") {
        "vdv_m_s1_75"
    } else {
        "seat_percent"
    };
    let mut csv = format!("input_rms_m_s2,linear_{unit},nonlinear_{unit}\n");
    for ((a, l), n) in x.iter().zip(&series[0].y).zip(&series[1].y) {
        csv.push_str(&format!("{a},{l},{n}\n"));
    }
    Figure {
        id: id.into(),
        caption: format!("{title} (beyond the thesis): class {SWEEP_CLASS}'s spectrum scaled to 0.5-3 m/s² r.m.s., the linear Case 3 seat and its nonlinear counterpart"),
        csv,
        svg: LineChart {
            title: title.into(),
            x_label: "Input r.m.s. acceleration (m/s²)".into(),
            y_label: y.into(),
            x_scale: Scale::Linear,
            y_scale: Scale::Linear,
            x_range: None,
            y_range: None,
            series,
        }
        .to_svg(760, 440),
    }
}
