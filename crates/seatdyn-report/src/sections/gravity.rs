//! Beyond the thesis: the thesis models linearised about their static equilibrium under
//! gravity beside the thesis's unloaded reference — static sags, natural frequencies, head
//! and pelvis transmissibility, weighted absorbed power and the optimum seat (issue 14).

use super::{ids, Contents, Findings, Section};
use crate::document::{fx, param_label, Table};
use crate::thesis_data::{
    design_variables, limits, model, CUSHION_Z, GRAVITY_DOFS, GRAVITY_RESPONSES, INPUTS,
    THESIS_MODELS,
};
use crate::{Inputs, ReportError};
use seatdyn::design::{optimize, SeatProblem};
use seatdyn::frf::{grid, FrfSolver, Input};
use seatdyn::optimize::Settings;
use seatdyn::power::{absorbed_power, thesis_grid, PowerOptions};
use seatdyn::statics::{linearise, Equilibrium, STANDARD_GRAVITY};
use seatdyn::system::LinearSystem;
use seatdyn_core::{DofKind, ElementKind, ModelDescription};

pub const SECTION: Section = Section {
    anchor: "gravity",
    nav: "Gravity",
    heading: "Beyond the thesis — the models about their loaded equilibrium",
    intro: "<p>The thesis, like every table above, linearises each model about its drawn posture with every spring at rest length and no weight. Here the occupant's and the seat's weight (g = 9.80665 m/s² on every body) is applied to the exact nonlinear kinematics (finite rotations), the static equilibrium is found by Newton's method, and the models are linearised about it, with the geometric stiffness of the preloaded elements (docs/spec.md §2.6, `seatdyn statics`, `--gravity`).</p><p><b>Reading.</b> The loaded posture is not plausible, and the tables say where. The torso falls back by 20–25° on the suspended seat (its weight over J3 is an inverted pendulum that K_r3 = 328 N m/rad barely holds), the soft J3 bushing (K_3 = 299 N/m) opens by up to 13 cm, the torso slides about 10 cm down the backrest on every seat (the along-backrest spring K_v3 carries the trunk's weight in shear), the head sinks 9–23 cm, on Case 3 the thighs are levered off the seat pan so that its normal spring pulls with about 210 N, and against the vertical (0°) backrests of Cases 1 and 2 the torso leans off the backrest, whose normal spring pulls a little (4–13 N). The thesis's parameters are those of a linear model identified about a posture a real occupant holds with muscle tone, not springs that carry the body's weight; so this comparison measures how much the linear model depends on that convention, and is not a better prediction. What changes: the geometric stiffness of the preloads lowers the torso-pitch mode by a third to a half (0.9 → 0.5–0.6 Hz; Case 3 0.89 → 0.49 Hz) while the vertical seat and contact modes move by a few per cent; vertical head and pelvis transmissibility peaks change by up to a quarter on the suspended seat (Case 3-0 head: 1.62 at 2.55 Hz → 1.25 at 0.90 Hz) and by a few per cent on the others, and the loaded posture couples vertical floor motion into fore-aft head motion (Case 1 vertical backrest: peak |x4/z0| 0.06 → 0.24); weighted absorbed power changes by under 1.5 % on the hard and cushioned seats and by up to 10 % on the suspended seat; the optimum seat is stiffer (Case 3: cushion K_cv1 about 2.0 → 7.8 kN/m, suspension K_sv1 3.2 → 6.6 kN/m); the nonlinear cushion sag at each optimum is in the table's last row (the unloaded optimum sinks 122 mm). See docs/thesis-errata.md on the J3 pair K_3/C_3.</p>",
    figure_ids: Vec::new,
    table_ids: || {
        ids(&[
            "table-gravity-statics",
            "table-gravity-modes",
            "table-gravity-transmissibility",
            "table-gravity-power",
            "table-gravity-optimum",
        ])
    },
    build,
};

/// One thesis model with and without gravity.
struct Pair {
    name: &'static str,
    unloaded: ModelDescription,
    loaded: ModelDescription,
    eq: Equilibrium,
}

fn analysis(message: String) -> ReportError {
    ReportError::Analysis {
        step: "gravity",
        message,
    }
}

fn build(inputs: &Inputs, findings: &mut Findings) -> Result<Contents, ReportError> {
    (inputs.progress)("thesis models about their loaded equilibrium (statics, modes, transmissibility, power, optimum)");
    let mut pairs = Vec::new();
    for name in THESIS_MODELS {
        let d = model(name);
        let (loaded, eq) = linearise(&d, &d.defaults(), STANDARD_GRAVITY)
            .map_err(|e| analysis(format!("{name}: {e}")))?;
        pairs.push(Pair {
            name,
            unloaded: d,
            loaded,
            eq,
        });
    }
    Ok(Contents {
        tables: vec![
            statics_table(&pairs),
            modes_table(&pairs),
            transmissibility_table(&pairs),
            power_table(&pairs),
            optimum_table(findings)?,
        ],
        figures: Vec::new(),
    })
}

/// Displacement of a named DOF in mm or degrees, `-` where the model has none.
fn dof_value(d: &ModelDescription, q: &[f64], name: &str) -> String {
    match d.dof_index(name) {
        Some(i) if d.dofs[i].kind == DofKind::Theta => fx(q[i].to_degrees(), 1),
        Some(i) => fx(q[i] * 1000.0, 1),
        None => "-".into(),
    }
}

fn statics_table(pairs: &[Pair]) -> Table {
    let rows = pairs
        .iter()
        .map(|p| {
            let (d, eq) = (&p.unloaded, &p.eq);
            let (big, defl) = d
                .elements
                .iter()
                .zip(&eq.deflection)
                .filter(|(e, _)| e.kind == ElementKind::Translational)
                .fold(("-", 0.0_f64), |a, (e, x)| {
                    if x.abs() > a.1.abs() {
                        (e.name.as_str(), *x)
                    } else {
                        a
                    }
                });
            let pulling: Vec<String> = eq
                .pulling
                .iter()
                .map(|&i| format!("{} ({:.0} N)", d.elements[i].name, eq.force[i]))
                .collect();
            let mut row = vec![p.name.to_string()];
            for (dof, _) in GRAVITY_DOFS {
                row.push(dof_value(d, &eq.q, dof));
            }
            row.push(format!("{big} {}", fx(defl * 1000.0, 1)));
            row.push(if pulling.is_empty() {
                "none".into()
            } else {
                pulling.join("; ")
            });
            row
        })
        .collect();
    Table {
        id: "table-gravity-statics".into(),
        caption: "Static equilibrium under gravity: sags (mm, negative down) and rotations (°, counter-clockwise = backwards), the largest element deflection (mm) and the contacts whose surface-normal spring ends up in tension".into(),
        header: std::iter::once("model")
            .chain(GRAVITY_DOFS.iter().map(|(_, l)| *l))
            .chain(["largest deflection (mm)", "contacts pulling"])
            .map(|s| s.to_string())
            .collect(),
        rows,
        note: "Exact finite-rotation kinematics, Newton's method with the exact tangent; `-`: the model has no such DOF. A contact in tension holds the occupant onto the seat, which a real contact cannot.".into(),
    }
}

fn modes_table(pairs: &[Pair]) -> Table {
    let mut rows = Vec::new();
    for p in pairs {
        let a = seatdyn::modes::modes(&p.unloaded, &p.unloaded.defaults());
        let b = seatdyn::modes::modes(&p.loaded, &p.loaded.defaults());
        for (k, (u, v)) in a.undamped.iter().zip(&b.undamped).take(8).enumerate() {
            rows.push(vec![
                p.name.to_string(),
                format!("{}", k + 1),
                fx(u.freq_hz, 3),
                p.unloaded.dofs[u.dominant].name.clone(),
                fx(v.freq_hz, 3),
                p.loaded.dofs[v.dominant].name.clone(),
                crate::document::signed_percent(100.0 * (v.freq_hz / u.freq_hz - 1.0), 0),
            ]);
        }
    }
    Table {
        id: "table-gravity-modes".into(),
        caption: "The eight lowest undamped natural frequencies (Hz) without and with gravity, with each mode's dominant DOF".into(),
        header: ["model", "mode", "f unloaded (Hz)", "dominant", "f loaded (Hz)", "dominant", "change"]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        rows,
        note: "Modes are paired by rank; a change of dominant DOF means the loaded model's mode of that rank is another motion.".into(),
    }
}

/// Peak of |response / z0| of DOF `dof` on 0.1–20 Hz: (peak, frequency).
fn peak(d: &ModelDescription, dof: &str, f: &[f64]) -> Option<(f64, f64)> {
    let i = d.dof_index(dof)?;
    let sys = LinearSystem::new(d, &d.defaults());
    let r = FrfSolver::new(&sys).sweep(f, &Input::z0());
    (0..f.len())
        .map(|j| (r[(i, j)].norm(), f[j]))
        .max_by(|a, b| a.0.total_cmp(&b.0))
}

fn transmissibility_table(pairs: &[Pair]) -> Table {
    let f = grid(0.1, 20.0, 0.05);
    let mut rows = Vec::new();
    for p in pairs {
        for (dof, label) in GRAVITY_RESPONSES {
            let (Some(a), Some(b)) = (peak(&p.unloaded, dof, &f), peak(&p.loaded, dof, &f)) else {
                continue;
            };
            rows.push(vec![
                p.name.to_string(),
                label.to_string(),
                fx(a.0, 3),
                fx(a.1, 2),
                fx(b.0, 3),
                fx(b.1, 2),
            ]);
        }
    }
    Table {
        id: "table-gravity-transmissibility".into(),
        caption: "Peak transmissibility from vertical floor motion z0 (|response / z0| on 0.1–20 Hz, step 0.05 Hz) of the head and the pelvis, without and with gravity".into(),
        header: ["model", "response", "peak unloaded (m/m)", "at (Hz)", "peak loaded (m/m)", "at (Hz)"]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        rows,
        note: "x4 (fore-aft head motion from vertical floor motion) shows the coupling the loaded posture adds.".into(),
    }
}

fn power_table(pairs: &[Pair]) -> Table {
    let fgrid = thesis_grid();
    let mut rows = Vec::new();
    for p in pairs {
        for (iname, amp, _) in INPUTS {
            let opts = PowerOptions {
                amplitude: amp,
                weighted: true,
                ..Default::default()
            };
            let a = absorbed_power(&p.unloaded, &p.unloaded.defaults(), &fgrid, &opts).total();
            let b = absorbed_power(&p.loaded, &p.loaded.defaults(), &fgrid, &opts).total();
            rows.push(vec![
                p.name.to_string(),
                iname.to_string(),
                fx(a, 4),
                fx(b, 4),
                crate::document::signed_percent(100.0 * (b / a - 1.0), 1),
            ]);
        }
    }
    Table {
        id: "table-gravity-power".into(),
        caption: "Total ISO-weighted absorbed power of the occupant (W, thesis tone sum f = 1…20 Hz, x0 and z0 added) without and with gravity".into(),
        header: ["model", "input", "unloaded (W)", "loaded (W)", "change"]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        rows,
        note: "Inputs as in chapter 4: 0.005 m displacement and 1 m/s² acceleration amplitudes.".into(),
    }
}

/// The constrained optimum for acceleration input without gravity (chapter 5's) beside the
/// optimum of the loaded model, and the nonlinear seat sag at each.
fn optimum_table(findings: &Findings) -> Result<Table, ReportError> {
    let fgrid = thesis_grid();
    let opts = PowerOptions {
        amplitude: INPUTS[1].1,
        weighted: true,
        ..Default::default()
    };
    let mut rows = Vec::new();
    for (case, unloaded_opt) in &findings.optimized {
        let d = model(&format!("{case}-21"));
        let base = d.defaults();
        let (loaded, _) =
            linearise(&d, &base, STANDARD_GRAVITY).map_err(|e| analysis(e.to_string()))?;
        let vars = design_variables(&d).ok_or_else(|| analysis(format!("{case}: no bounds")))?;
        let problem = SeatProblem::new(
            &loaded,
            &base,
            vars.clone(),
            &fgrid,
            &opts,
            limits(&d, &vars),
        )
        .map_err(|e| analysis(e.to_string()))?;
        let best = optimize(&problem, &Settings::default(), &mut |_, _, _| {});
        let with = |vals: &mut dyn Iterator<Item = (&String, f64)>| {
            let mut q = base.clone();
            for (n, x) in vals {
                q[d.param_index(n).unwrap()] = x;
            }
            q
        };
        let p_u = with(&mut unloaded_opt.iter().map(|(n, x)| (n, *x)));
        let p_l = with(
            &mut vars
                .iter()
                .map(|v| &v.param)
                .zip(best.values.iter().copied()),
        );
        for (v, x) in vars.iter().zip(&best.values) {
            let u = unloaded_opt
                .iter()
                .find(|(n, _)| *n == v.param)
                .map_or(f64::NAN, |(_, x)| *x);
            rows.push(vec![
                format!("{case}-21"),
                param_label(&d, &v.param),
                fx(u, 1),
                fx(*x, 1),
            ]);
        }
        let power_u = absorbed_power(&d, &p_u, &fgrid, &opts).total();
        let power_l = absorbed_power(&loaded, &p_l, &fgrid, &opts).total();
        rows.push(vec![
            format!("{case}-21"),
            "weighted power (W)".into(),
            fx(power_u, 4),
            fx(power_l, 4),
        ]);
        let sag = |pv: &[f64]| {
            seatdyn::statics::solve(&d, pv, STANDARD_GRAVITY)
                .map(|eq| dof_value(&d, &eq.q, CUSHION_Z))
                .unwrap_or_else(|e| format!("no equilibrium: {e}"))
        };
        rows.push(vec![
            format!("{case}-21"),
            "nonlinear cushion sag z_c (mm)".into(),
            sag(&p_u),
            sag(&p_l),
        ]);
    }
    Ok(Table {
        id: "table-gravity-optimum".into(),
        caption: "Constrained optimum seat for 1 m/s² acceleration input (N/m, N s/m): chapter 5's, about the unloaded reference, and the optimum of the model linearised about its loaded equilibrium".into(),
        header: ["model", "parameter (unit)", "optimum unloaded", "optimum loaded"]
            .iter()
            .map(|s| s.to_string())
            .collect(),
        rows,
        note: "The loaded model is linearised once, about the equilibrium of the default seat, and that operating point is kept while the optimiser varies the seat (docs/decisions.md); the last row solves the nonlinear statics again at each optimum. Power of each optimum on its own model.".into(),
    })
}
