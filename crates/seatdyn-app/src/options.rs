//! The option grammars the analyses share: the amplitude (`--input displacement:M`,
//! `acceleration:A` or per axis `acceleration:AX,AZ`), the damper set, how the two floor
//! axes combine and the per-element weightings. One parser for every front end (Python's
//! damper sets accepted less than the CLI's before this lived here).

use crate::error::{Error, Result};
use seatdyn::power::{Amplitude, Combination, DamperSet, PowerOptions};
use seatdyn_core::{ModelDescription, PartRole, WeightingClass};

/// How the absorbed power is counted, as written on the command line.
#[derive(Clone, Debug)]
pub struct PowerSpec<'a> {
    /// The amplitude of each tone.
    pub input: &'a str,
    pub weighted: bool,
    /// `thesis`, `occupant` (or its old name `human`), `all` or a comma list of elements.
    pub dampers: &'a str,
    /// `independent` or `coherent:PHASE_DEG`.
    pub combine: &'a str,
    /// `ELEMENT=CLASS` weightings.
    pub weightings: &'a [String],
}

impl Default for PowerSpec<'_> {
    fn default() -> Self {
        PowerSpec {
            input: "displacement:0.005",
            weighted: false,
            dampers: "thesis",
            combine: "independent",
            weightings: &[],
        }
    }
}

/// `--dampers`: which dampers' power is counted.
pub fn dampers(desc: &ModelDescription, s: &str) -> Result<DamperSet> {
    let set = match s {
        "thesis" => DamperSet::Thesis,
        // `human` was this set's name when the occupant was always the thesis's human.
        "occupant" | "human" => DamperSet::Occupant,
        "all" => DamperSet::All,
        other => {
            let names: Vec<String> = other.split(',').map(|s| s.trim().to_string()).collect();
            if let Some(n) = names.iter().find(|n| desc.element_index(n).is_none()) {
                return Err(Error::option(
                    "--dampers",
                    format!("--dampers: no element `{n}` (use thesis, occupant, all or a comma list of element names)"),
                ));
            }
            DamperSet::Named(names)
        }
    };
    if matches!(set, DamperSet::Thesis | DamperSet::Occupant) && !desc.has_role(PartRole::Occupant)
    {
        return Err(Error::Model(format!(
            "model `{}` has no part with `role: occupant`, so no occupant damper absorbs \
             power: add `role: occupant` to the occupant's part file, or pass --dampers all",
            desc.name
        )));
    }
    Ok(set)
}

/// `--combine independent|coherent:PHASE_DEG`.
pub fn combination(s: &str) -> Result<Combination> {
    match s.split_once(':') {
        None if s == "independent" => Ok(Combination::Independent),
        Some(("coherent", ph)) => Ok(Combination::Coherent {
            phase_rad: crate::bounds::phase_deg("--combine", ph)?.to_radians(),
        }),
        _ => Err(Error::option(
            "--combine",
            format!("--combine `{s}`: use independent or coherent:PHASE_DEG"),
        )),
    }
}

/// `--weighting ELEMENT=CLASS`, each.
pub fn weightings(desc: &ModelDescription, ws: &[String]) -> Result<Vec<(String, WeightingClass)>> {
    let bad = |m: String| Error::option("--weighting", m);
    ws.iter()
        .map(|w| {
            let (e, c) = w
                .split_once('=')
                .ok_or_else(|| bad(format!("--weighting `{w}`: expected ELEMENT=CLASS")))?;
            if desc.element_index(e).is_none() {
                return Err(bad(format!("--weighting: no element `{e}`")));
            }
            let class = WeightingClass::from_name(c).ok_or_else(|| {
                bad(format!(
                    "--weighting: unknown class `{c}` (Wk, Wd, Wc, We, Wj, Wf, none)"
                ))
            })?;
            Ok((e.to_string(), class))
        })
        .collect()
}

/// The runtime's power options from their written form, every part checked.
pub fn power(desc: &ModelDescription, p: &PowerSpec) -> Result<PowerOptions> {
    crate::bounds::amplitude("--input", p.input)?;
    let (amplitude, axis_scale) = Amplitude::parse_axes(p.input)
        .map_err(|e| Error::option("--input", format!("--input: {e}")))?;
    Ok(PowerOptions {
        axis_scale,
        amplitude,
        combination: combination(p.combine)?,
        weighted: p.weighted,
        dampers: dampers(desc, p.dampers)?,
        weighting: weightings(desc, p.weightings)?,
    })
}

/// `--limit ELEMENT:static_m=M` / `ELEMENT:travel_m=M` (metres; 0 removes the limit), or
/// the deprecated `ELEMENT:static=MM` / `travel=MM` (millimetres, with a note). The element,
/// whether the limit is the static sag (`true`) or the travel, and the limit in metres.
pub fn limit(text: &str, notes: &mut Vec<String>) -> Result<(String, bool, f64)> {
    let bad = |m: String| Error::option("--limit", m);
    let expected = || {
        bad(format!("--limit `{text}`: expected ELEMENT:static_m=M or ELEMENT:travel_m=M (metres), e.g. suspension.sv1:static_m=0.06"))
    };
    let (el, rest) = text.rsplit_once(':').ok_or_else(expected)?;
    let (kind, v) = rest.split_once('=').ok_or_else(expected)?;
    let (is_static, metres) = match kind.trim() {
        "static_m" => (true, true),
        "travel_m" => (false, true),
        "static" => (true, false),
        "travel" => (false, false),
        other => {
            let kinds = ["static_m", "travel_m"];
            return Err(bad(format!(
                "--limit `{text}`: kind `{other}`{} must be static_m or travel_m (metres)",
                seatdyn_core::suggest::did_you_mean(other, kinds)
            )));
        }
    };
    if metres {
        let x: f64 = v
            .trim()
            .parse()
            .map_err(|_| bad(format!("--limit `{text}`: `{v}` is not a number of metres")))?;
        // A seat's sag and travel are centimetres: a limit of a metre or more is a number
        // written in the wrong unit (`static_m=60` meaning mm), refused rather than a limit
        // that never binds.
        let max = crate::bounds::MAX_DISPLACEMENT_M;
        if !(x >= 0.0 && x < max) {
            // The millimetre hint only where the number could be millimetres.
            let hint = if x >= max && x.is_finite() {
                format!(
                    "; a seat's sag and travel are centimetres — is `{v}` in mm? write {} m",
                    x / 1000.0
                )
            } else {
                String::new()
            };
            return Err(bad(format!(
                "--limit `{text}`: the limit must be in [0, {max}) m (0 removes it{hint})"
            )));
        }
        return Ok((el.to_string(), is_static, x));
    }
    let mm = crate::bounds::limit_mm("--limit", text, v)?;
    let new_kind = if is_static { "static_m" } else { "travel_m" };
    notes.push(crate::excitation::deprecated(
        &format!("--limit {text}"),
        &format!("--limit {el}:{new_kind}={}", mm / 1000.0),
    ));
    Ok((el.to_string(), is_static, mm / 1000.0))
}

/// The kinds `optimize` (and `sweep`'s tone objective) take: a tone amplitude.
pub const TONE_KINDS: &[crate::excitation::Kind] = &[
    crate::excitation::Kind::Displacement,
    crate::excitation::Kind::Acceleration,
];

/// `optimize`'s excitation and limits in the one grammar: the tone amplitude as the power
/// options take it (default `displacement:0.005`) and the limits as written, each checked
/// (the deprecated `--input KIND:…` and `--limit …:static=MM` with a note each).
pub fn tone_and_limits(
    command: &'static str,
    input: &[String],
    excitation: &[String],
    limits: &[String],
    notes: &mut Vec<String>,
) -> Result<String> {
    let accepts = crate::excitation::Accepts {
        command,
        kinds: TONE_KINDS,
        per_input: false,
        default: Some("displacement:0.005"),
    };
    let d = crate::excitation::from_cli(input, excitation, &accepts, notes)?;
    if let Some(n) = d.inputs.first() {
        return Err(Error::option(
            "--input",
            format!("--input {n}: {command}'s tone amplitude drives x0 and z0 (one axis: --excitation acceleration:0,1)"),
        ));
    }
    for l in limits {
        limit(l, notes)?;
    }
    let amplitude = d.single().and_then(|e| e.amplitude_text());
    amplitude.ok_or_else(|| Error::option("--excitation", "--excitation: give one tone amplitude"))
}

/// `optimize --also-excitation` (tone amplitudes and `road:CLASS:KMH`) with the deprecated
/// `--also-input AMPLITUDE` and `--also-road CLASS:KMH` (a note each): the robust cases'
/// tones and roads (`CLASS:KMH`), in the order given.
pub fn also(
    also_excitation: &[String],
    also_input: &[String],
    also_road: &[String],
    notes: &mut Vec<String>,
) -> Result<(Vec<String>, Vec<String>)> {
    use crate::excitation::{deprecated, Excitation, Kind, RoadProfile};
    let option = "--also-excitation";
    let mut tones = Vec::new();
    let mut roads = Vec::new();
    for a in also_input {
        notes.push(deprecated(
            &format!("--also-input {a}"),
            &format!("{option} {a}"),
        ));
        tones.push(a.clone());
    }
    for r in also_road {
        notes.push(deprecated(
            &format!("--also-road {r}"),
            &format!("{option} road:{r}"),
        ));
        roads.push(r.clone());
    }
    for e in also_excitation {
        let x = Excitation::parse_as(option, e)?;
        let kinds = [Kind::Displacement, Kind::Acceleration, Kind::Road];
        x.accept("optimize --also-excitation", &kinds)?;
        match x {
            Excitation::Road {
                profile: RoadProfile::Class(c),
                speed_kmh,
            } => roads.push(format!("{c}:{speed_kmh}")),
            Excitation::Road { .. } => {
                return Err(Error::option(
                    option,
                    format!(
                        "{option} {e}: a robust road case is an ISO 8608 class, road:CLASS:KMH"
                    ),
                ))
            }
            other => tones.push(other.text()),
        }
    }
    Ok((tones, roads))
}

/// The first item of `items` that an earlier one equals: a list option that names one thing
/// twice (`--dofs z4,z4`, `--persons 55,55`, `--vary K=…` twice) is refused by it, since a
/// repeat is two columns under one header, one test run twice or one case weighted double.
pub fn first_repeat<T: PartialEq>(items: &[T]) -> Option<&T> {
    items
        .iter()
        .enumerate()
        .find(|(i, x)| items[..*i].contains(x))
        .map(|(_, x)| x)
}
