//! What `power` is asked to drive, from the one excitation grammar: which floor axes move
//! (`--input x0|z0|x0,z0`), and how — a tone amplitude (`displacement:M`,
//! `acceleration:A`: the thesis's tone sum) or a random spectrum (`white:S`,
//! `road:CLASS:KMH`, `psd:FILE`, or one `NAME=…` per named input: the mean power). The old
//! `--input KIND:…`, `--spectrum …` and `--axis …` are read with a deprecation note each.

use crate::error::{Error, Result};
use crate::excitation::{self, deprecated, Accepts, Kind, Targeted, OPTION};
use seatdyn::power::PowerOptions;

/// The kinds `power` takes.
pub const KINDS: &[Kind] = &[
    Kind::Displacement,
    Kind::Acceleration,
    Kind::White,
    Kind::Road,
    Kind::Psd,
];

/// The default tone amplitude (the thesis's 5 mm).
pub const DEFAULT_AMPLITUDE: &str = "displacement:0.005";

/// `power`'s excitation, parsed.
#[derive(Clone, Debug, PartialEq)]
pub struct PowerDrive {
    /// The tone amplitude as the power options take it (the default when none is given).
    pub amplitude: String,
    /// The random excitations (empty: the tone sum).
    pub random: Vec<Targeted>,
    /// Which floor axes are excited, x0 and z0 (1 on, 0 off).
    pub axes: [f64; 2],
}

/// The old `--spectrum` in the new grammar: `white:S`, `road:…`, a bare CSV as `psd:FILE`,
/// `NAME=SPEC,…` as one `NAME=SPEC` each (a bare file again `psd:`).
pub fn spectrum_alias(old: &str) -> Vec<String> {
    let one = |s: &str| -> String {
        let kind = s.split_once(':').map_or(s, |(k, _)| k);
        if ["white", "road", "psd"].contains(&kind) {
            s.to_string()
        } else {
            format!("psd:{s}")
        }
    };
    if old.contains('=') {
        old.split(',')
            .map(|item| match item.split_once('=') {
                Some((n, s)) => format!("{}={}", n.trim(), one(s.trim())),
                None => item.to_string(),
            })
            .collect()
    } else {
        vec![one(old)]
    }
}

/// `--input` names to the floor axes: `x0`, `z0` or both (`power` moves the floor).
fn axes_of(names: &[String]) -> Result<[f64; 2]> {
    let mut axes = [0.0, 0.0];
    for n in names {
        match n.as_str() {
            "x0" => axes[0] = 1.0,
            "z0" => axes[1] = 1.0,
            other => {
                return Err(Error::option(
                    "--input",
                    format!(
                        "--input {other}: power excites the floor axes x0 and z0{} (give a named input its own spectrum with --excitation {other}=white:S)",
                        seatdyn_core::suggest::did_you_mean(other, ["x0", "z0"])
                    ),
                ))
            }
        }
    }
    Ok(axes)
}

/// `--input A,B` with one random excitation: `A=…`, `B=…` (independent inputs). The tone
/// sum moves x0 and z0 only, so named inputs need a random excitation.
fn per_named_input(inputs: &[String], random: Vec<Targeted>) -> Result<Vec<Targeted>> {
    let bad = |m: String| Error::option("--input", m);
    let names = inputs.join(",");
    let [t] = &random[..] else {
        let guess: String = inputs
            .iter()
            .map(|n| seatdyn_core::suggest::did_you_mean(n, ["x0", "z0"]))
            .collect();
        return Err(bad(format!(
            "--input {names}{guess}: named inputs are driven by one random excitation each (--input {names} --excitation white:S, or --excitation NAME=white:S per input); the tone sum moves x0 and z0"
        )));
    };
    if t.input.is_some() {
        return Err(bad(format!(
            "--input {names}: the excitations already name their inputs; drop --input"
        )));
    }
    Ok(inputs
        .iter()
        .map(|n| Targeted {
            input: Some(n.clone()),
            excitation: t.excitation.clone(),
        })
        .collect())
}

/// The old `--axis x|z|both`.
fn old_axis(axis: &str) -> Result<[f64; 2]> {
    match axis {
        "both" => Ok([1.0, 1.0]),
        "x" => Ok([1.0, 0.0]),
        "z" => Ok([0.0, 1.0]),
        other => Err(Error::option(
            "--axis",
            format!("--axis `{other}`: use x, z or both"),
        )),
    }
}

/// The command line's (or Python's) words for `power`: `--input`, `--excitation`, and the
/// deprecated `--spectrum` and `--axis`; a note for each old spelling is pushed onto `notes`.
pub fn parse(
    input: &[String],
    excitation: &[String],
    spectrum: Option<&str>,
    axis: Option<&str>,
    notes: &mut Vec<String>,
) -> Result<PowerDrive> {
    let mut written = excitation.to_vec();
    let mut input = input.to_vec();
    if let Some(s) = spectrum {
        let new = spectrum_alias(s);
        let spelled: Vec<String> = new.iter().map(|e| format!("{OPTION} {e}")).collect();
        notes.push(deprecated(&format!("--spectrum {s}"), &spelled.join(" ")));
        // `--input AMPLITUDE --spectrum S`: the amplitude's per-axis scale scaled the PSDs.
        if let Some(k) = input.iter().position(|i| i.contains(':')) {
            let amp = input.remove(k);
            notes.push(deprecated(
                &format!("--input {amp}"),
                &format!("{OPTION} {amp}"),
            ));
            written.push(amp);
        }
        written.extend(new);
    }
    let accepts = Accepts {
        command: "power",
        kinds: KINDS,
        per_input: true,
        default: None,
    };
    let d = excitation::from_cli(&input, &written, &accepts, notes)?;
    let (tones, random): (Vec<Targeted>, Vec<Targeted>) = d
        .excitations
        .into_iter()
        .partition(|t| t.excitation.amplitude_text().is_some());
    if tones.len() > 1 || tones.iter().any(|t| t.input.is_some()) {
        return Err(Error::option(
            OPTION,
            format!("{OPTION}: one tone amplitude drives x0 and z0 (per axis: acceleration:AX,AZ)"),
        ));
    }
    if !tones.is_empty() && !random.is_empty() && spectrum.is_none() {
        return Err(Error::option(
            OPTION,
            format!("{OPTION}: give a tone amplitude (the tone sum) or a random spectrum (the mean power), not both"),
        ));
    }
    let amplitude = tones
        .first()
        .map_or(DEFAULT_AMPLITUDE.to_string(), |t| t.excitation.text());
    // `--input A,B --excitation white:S`: each named input its own (independent) spectrum.
    let named = d.inputs.iter().any(|n| n != "x0" && n != "z0");
    let mut random = random;
    let mut inputs = d.inputs;
    if named {
        random = per_named_input(&inputs, random)?;
        inputs.clear();
    }
    let axes = match (inputs.is_empty(), axis) {
        (false, Some(_)) => {
            return Err(Error::option(
                "--axis",
                "--axis: give the axes as --input x0,z0 (not both)",
            ))
        }
        (false, None) => axes_of(&inputs)?,
        (true, Some(a)) => {
            let new = match a {
                "x" => "x0",
                "z" => "z0",
                _ => "x0,z0",
            };
            notes.push(deprecated(
                &format!("--axis {a}"),
                &format!("--input {new}"),
            ));
            old_axis(a)?
        }
        (true, None) => [1.0, 1.0],
    };
    Ok(PowerDrive {
        amplitude,
        random,
        axes,
    })
}

/// Keep only the chosen axes of the excitation (`--input x0`): refused when the amplitude
/// of every chosen axis is zero.
pub fn select_axes(opts: &mut PowerOptions, axes: [f64; 2], input: &str) -> Result<()> {
    for (s, m) in opts.axis_scale.iter_mut().zip(axes) {
        *s *= m;
    }
    if opts.axis_scale == [0.0, 0.0] {
        return Err(Error::option(
            "--input",
            format!("--input: the amplitude of the axes chosen is zero in `{input}`, so nothing is excited"),
        ));
    }
    Ok(())
}

/// The excitation as written, for a label: the random ones, or the amplitude.
pub fn label(d: &PowerDrive) -> String {
    if d.random.is_empty() {
        return d.amplitude.clone();
    }
    let t: Vec<String> = d.random.iter().map(Targeted::text).collect();
    t.join(" ")
}

/// Whether the tone sum is asked (no random excitation).
pub fn is_tone_sum(d: &PowerDrive) -> bool {
    d.random.is_empty()
}

/// Every file the random excitations name (for the front end to read).
pub fn files(d: &PowerDrive) -> Vec<String> {
    d.random
        .iter()
        .filter_map(|t| t.excitation.path().map(String::from))
        .collect()
}
