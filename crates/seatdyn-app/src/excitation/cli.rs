//! The command line's side of the grammar: what a command accepts, `--input` and
//! `--excitation` as received (with the old `--input KIND:…` spelling), and `frf`/`tf`'s
//! one input.

use super::{deprecated, Excitation, Kind, Targeted, OPTION};
use crate::error::{Error, Result};

/// What a command accepts: its name (for the messages), the kinds it can use, whether an
/// excitation may name one input (`NAME=KIND:ARGS`) and its default.
#[derive(Clone, Copy, Debug)]
pub struct Accepts {
    pub command: &'static str,
    pub kinds: &'static [Kind],
    pub per_input: bool,
    /// Used when neither `--excitation` nor an old `--input KIND:…` is given.
    pub default: Option<&'static str>,
}

/// `frf`'s and `tf`'s `--input`: one of the model's inputs by name. An excitation or a
/// list there is refused with what the command does take (they are per unit input).
pub fn one_input(command: &str, input: &str) -> Result<()> {
    if input.contains(':') {
        return Err(Error::option(
            "--input",
            format!("--input {input}: `{command}` is the response to a unit input, so it takes no excitation; --input names the input (x0, z0 or the model's named inputs)"),
        ));
    }
    if input.contains(',') {
        return Err(Error::option(
            "--input",
            format!("--input {input}: `{command}` takes one input; run it once per input"),
        ));
    }
    Ok(())
}

/// What `simulate` takes (issue 22's `--input sine:F:A | road:CLASS:KMH | record:FILE |
/// class:NAME`, read by [`from_cli`] from `--input` as the old spelling, with its note, or
/// from `--excitation`), for the lead's wiring after simulate moves into the app layer.
pub const SIMULATE: Accepts = Accepts {
    command: "simulate",
    kinds: &[Kind::Sine, Kind::Road, Kind::Record, Kind::Class],
    per_input: false,
    default: None,
};

/// What the command line said moves, and how.
#[derive(Clone, Debug, PartialEq)]
pub struct Drive {
    /// `--input NAME[,NAME…]`, split; empty when not given (the command's default).
    pub inputs: Vec<String>,
    /// Every `--excitation` (or its default), checked against [`Accepts`].
    pub excitations: Vec<Targeted>,
}

impl Drive {
    /// The one excitation that drives every input (the commands without per-input ones).
    pub fn single(&self) -> Option<&Excitation> {
        match &self.excitations[..] {
            [t] if t.input.is_none() => Some(&t.excitation),
            _ => None,
        }
    }
}

/// `--input` and `--excitation` as the CLI (or Python) received them. An `--input` value
/// with a `:` is the old spelling of an excitation (`--input displacement:0.005`,
/// `simulate --input sine:2:1.5`): it is taken as `--excitation` and a note is pushed onto
/// `notes` for the front end to print. Give both and the old one is refused.
pub fn from_cli(
    input: &[String],
    excitation: &[String],
    accepts: &Accepts,
    notes: &mut Vec<String>,
) -> Result<Drive> {
    let mut inputs = Vec::new();
    let mut written: Vec<String> = excitation.to_vec();
    for i in input {
        if i.contains(':') {
            if !excitation.is_empty() {
                return Err(Error::option(
                    "--input",
                    format!("--input {i}: an excitation is given by --excitation now; drop the old `--input {i}`"),
                ));
            }
            notes.push(deprecated(
                &format!("--input {i}"),
                &format!("--excitation {i}"),
            ));
            written.push(i.clone());
        } else {
            inputs.extend(
                i.split(',')
                    .map(str::trim)
                    .filter(|s| !s.is_empty())
                    .map(String::from),
            );
        }
    }
    if written.is_empty() {
        written.extend(accepts.default.map(String::from));
    }
    let mut excitations = Vec::new();
    for w in &written {
        let t = Targeted::parse_as(OPTION, w)?;
        if t.input.is_some() && !accepts.per_input {
            return Err(Error::option(
                OPTION,
                format!("{OPTION} {w}: `{}` drives every input with one excitation; name the inputs with --input NAME,… instead", accepts.command),
            ));
        }
        t.excitation.accept(accepts.command, accepts.kinds)?;
        excitations.push(t);
    }
    if excitations.len() > 1 && excitations.iter().any(|t| t.input.is_none()) {
        return Err(Error::option(
            OPTION,
            format!("{OPTION}: give one excitation, or one NAME=KIND:ARGS per input"),
        ));
    }
    if let Some(dup) = excitations.iter().enumerate().find_map(|(k, t)| {
        let n = t.input.as_ref()?;
        excitations[..k]
            .iter()
            .any(|u| u.input.as_ref() == Some(n))
            .then_some(n)
    }) {
        return Err(Error::option(
            OPTION,
            format!("{OPTION}: input `{dup}` is given twice"),
        ));
    }
    Ok(Drive {
        inputs,
        excitations,
    })
}
