//! `power --excitation white:S | road:CLASS:KMH | psd:FILE | NAME=KIND:ARGS…`: the
//! grid-independent mean absorbed power for a random floor motion (moved here from the
//! CLI's `power_cmd.rs`, so Python and the report compute it with the same code).

use super::PerAxis;
use crate::error::{analysis, Error, Result};
use crate::excitation::{Excitation, RoadProfile, Targeted, OPTION};
use crate::ride::PsdColumns;
use crate::ride::Text;
use crate::{Named, Session};
use seatdyn::power::PowerOptions;
use seatdyn::road::{RoadClass, RoadPsd};
use seatdyn::spectral_power::{mean_absorbed_power, Band, Psd, Spectrum};
use seatdyn_core::{InputKind, ModelDescription, ModelInput};
use serde::Serialize;
use std::f64::consts::PI;

/// Relative change below which the refined integral is taken as converged.
pub const TOLERANCE: f64 = 1e-5;

/// What the mean power is, said beside every total.
pub const DEFINITION: &str = "mean absorbed power for the spectrum (independent sources: x0 and \
z0, or one per named input, or one road coherent under every wheel), integrated until it changes \
by less than 1e-5 on refining the grid";

/// The mean power asked: the power options (`axis_scale` picks and scales the floor axes,
/// the PSDs by its square), the random excitations, the files they name (read by the front
/// end) and the band of the integral.
#[derive(Clone, Debug)]
pub struct MeanRequest {
    pub options: PowerOptions,
    pub excitations: Vec<Targeted>,
    pub files: Vec<Text>,
    pub band: Band,
}

#[derive(Clone, Debug, Serialize)]
pub struct MeanPower {
    pub model: String,
    pub weighted: bool,
    pub spectrum: String,
    pub band_hz: [f64; 2],
    pub mean_power_w: f64,
    pub total_w: f64,
    pub per_axis_w: PerAxis,
    pub per_source_w: Named<f64>,
    pub per_damper_w: Named<f64>,
    pub per_body_w: Named<f64>,
    pub definition: &'static str,
    pub grid_points: usize,
    pub relative_change: f64,
    /// Each counted damper, its body and its mean power (the CSV's rows).
    #[serde(skip)]
    pub dampers: Vec<(String, String, f64)>,
}

/// `--band LOW:HIGH` in Hz.
pub fn band(s: &str) -> Result<Band> {
    let bad = |m: String| Error::option("--band", m);
    let (a, b) = s
        .split_once(':')
        .ok_or_else(|| bad(format!("--band `{s}`: expected LOW:HIGH in Hz")))?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| bad(format!("--band: `{t}` is not a number")))
    };
    Band::new(num(a)?, num(b)?).map_err(|e| bad(format!("--band: {e}")))
}

/// The text of the file `path` names, as the front end read it.
fn file<'f>(files: &'f [Text], path: &str) -> Result<&'f Text> {
    files.iter().find(|t| t.name == path).ok_or_else(|| {
        Error::option(
            OPTION,
            format!("{OPTION}: internal error: `{path}` was not read"),
        )
    })
}

/// An input's PSD table (its header checked against `columns`), interpolated log-log.
fn psd_file(
    files: &[Text],
    path: &str,
    columns: PsdColumns,
) -> Result<impl Fn(f64) -> f64 + 'static> {
    let t = crate::ride::psd_table(file(files, path)?, columns)?;
    Ok(seatdyn::signal::log_log_table(t))
}

/// One spectrum per named input (`NAME=white:S`, `NAME=psd:FILE`): a white acceleration PSD
/// ((unit/s²)²/Hz; a force's PSD itself, N²/Hz) or the input's acceleration (force) PSD as a
/// CSV `f_hz,psd`. The inputs are independent.
fn per_input<'a>(desc: &ModelDescription, ex: &[Targeted], files: &[Text]) -> Result<Spectrum<'a>> {
    let mut psds: Vec<(usize, Psd)> = Vec::new();
    for t in ex {
        let name = t.input.as_deref().unwrap_or_default();
        let j = desc.input_index(name).ok_or_else(|| {
            let names: Vec<&str> = desc.inputs.iter().map(|u| u.name.as_str()).collect();
            Error::option(
                OPTION,
                format!(
                    "{OPTION} {}: model `{}` has no input `{name}`{} (its inputs: {})",
                    t.text(),
                    desc.name,
                    seatdyn_core::suggest::did_you_mean(name, names.iter().copied()),
                    names.join(", ")
                ),
            )
        })?;
        let force = desc.inputs[j].kind == InputKind::Force;
        // Acceleration PSD to the displacement PSD the integral takes (a force stays as it is).
        let to_disp = move |f: f64, a: f64| if force { a } else { a / (2.0 * PI * f).powi(4) };
        let psd: Psd = match &t.excitation {
            Excitation::White { psd_m2_s4_per_hz } => {
                let s_a = *psd_m2_s4_per_hz;
                Box::new(move |f| to_disp(f, s_a))
            }
            Excitation::Psd { path } => {
                let columns = match desc.inputs[j].kind {
                    InputKind::Force => PsdColumns::Force,
                    InputKind::Rotation => PsdColumns::AngularAcceleration,
                    InputKind::Displacement => PsdColumns::Acceleration,
                };
                let a = psd_file(files, path, columns)?;
                Box::new(move |f| to_disp(f, a(f)))
            }
            other => {
                return Err(Error::option(
                    OPTION,
                    format!(
                        "{OPTION} {name}={}: one input's spectrum is white:S or psd:FILE",
                        other.text()
                    ),
                ))
            }
        };
        psds.push((j, psd));
    }
    let label: Vec<String> = ex.iter().map(Targeted::text).collect();
    Ok(Spectrum::per_input(
        desc,
        psds,
        format!("independent input spectra {}", label.join(",")),
    ))
}

/// An ISO 8608 road (a class or a road-profile PSD file) at a speed: vertical on a model
/// moved by x0/z0, under every wheel with the wheelbase delay on one with named inputs.
fn road<'a>(
    desc: &ModelDescription,
    profile: &RoadProfile,
    kmh: f64,
    axes: [f64; 2],
    files: &[Text],
) -> Result<Spectrum<'a>> {
    let (psd, name) = match profile {
        RoadProfile::Class(c) => {
            let class = RoadClass::parse(&c.to_string())
                .map_err(|e| Error::option(OPTION, e.to_string()))?;
            (RoadPsd::class(class), format!("ISO 8608 class {c} road"))
        }
        RoadProfile::File(f) => {
            let t = file(files, f)?;
            let psd = RoadPsd::table(&crate::ride::psd_table(t, PsdColumns::Road)?)
                .map_err(|e| Error::Analysis(format!("{f}: {e}")))?;
            (psd, format!("road profile {f}"))
        }
    };
    if axes[1] == 0.0 {
        return Err(Error::option(
            OPTION,
            format!("{OPTION} road:…: a road excites z0 only; use --input z0 (or both)"),
        ));
    }
    let v = kmh / 3.6;
    let (lo, hi) = psd.temporal_support(v);
    if desc.inputs != ModelInput::defaults() {
        let label = format!("{name} at {kmh} km/h under every wheel (wheelbase delay)");
        return Spectrum::road(desc, move |f| psd.temporal(f, v), v, label)
            .map(|s| s.with_support(lo, hi))
            .map_err(|e| Error::option(OPTION, format!("{OPTION} road: {e}")));
    }
    let label = format!("{name} at {kmh} km/h (vertical)");
    Ok(Spectrum::displacement(|_| 0.0, move |f| psd.temporal(f, v), label).with_support(lo, hi))
}

/// The random excitation as the runtime's spectrum; `axes` scale the PSD of x0 and z0.
pub fn spectrum<'a>(
    desc: &ModelDescription,
    ex: &[Targeted],
    axes: [f64; 2],
    files: &[Text],
) -> Result<Spectrum<'a>> {
    if ex.iter().any(|t| t.input.is_some()) {
        return per_input(desc, ex, files);
    }
    let [t] = ex else {
        return Err(Error::option(
            OPTION,
            format!("{OPTION}: give one random excitation"),
        ));
    };
    match &t.excitation {
        Excitation::White { psd_m2_s4_per_hz } => {
            Ok(Spectrum::white_acceleration(*psd_m2_s4_per_hz, axes))
        }
        Excitation::Road { profile, speed_kmh } => road(desc, profile, *speed_kmh, axes, files),
        Excitation::Psd { path } => {
            let table = crate::ride::psd_table(file(files, path)?, PsdColumns::Acceleration)?;
            // Zero outside the table: a band beyond it is refused (`Spectrum::clip`), not
            // integrated to 0 W.
            let (lo, hi) = (table[0].0, table[table.len() - 1].0);
            let f = |k: f64| {
                let a = seatdyn::signal::log_log_table(table.clone());
                move |f: f64| k * a(f) / (2.0 * PI * f).powi(4)
            };
            Ok(Spectrum::displacement(
                f(axes[0]),
                f(axes[1]),
                format!("floor acceleration PSD from {path}"),
            )
            .with_support(lo, hi))
        }
        other => Err(Error::option(
            OPTION,
            format!(
                "{OPTION} {}: not a random excitation (white:S, road:CLASS:KMH, psd:FILE)",
                other.text()
            ),
        )),
    }
}

pub fn run(s: &Session, req: &MeanRequest) -> Result<MeanPower> {
    let opts = &req.options;
    // Per-axis amplitudes scale the PSDs by their square.
    let axes = opts.axis_scale.map(|k| k * k);
    let sp = spectrum(&s.desc, &req.excitations, axes, &req.files)?;
    let b = req.band;
    let r = mean_absorbed_power(&s.desc, &s.params, &sp, b, opts, TOLERANCE).map_err(analysis)?;
    Ok(MeanPower {
        model: s.desc.name.clone(),
        weighted: opts.weighted,
        spectrum: sp.label.clone(),
        band_hz: [b.lo, b.hi],
        mean_power_w: r.total_w,
        total_w: r.total_w,
        per_axis_w: PerAxis {
            x: r.per_axis_w[0],
            z: r.per_axis_w[1],
        },
        per_source_w: r.per_source_w.iter().cloned().collect(),
        per_damper_w: r
            .per_damper
            .iter()
            .map(|(n, _, v)| (n.clone(), *v))
            .collect(),
        per_body_w: r.by_body().into_iter().collect(),
        definition: DEFINITION,
        grid_points: r.points,
        relative_change: r.relative_change,
        dampers: r.per_damper.clone(),
    })
}
