//! One excitation grammar for every command that drives a model (issue 26 item 1).
//!
//! *What moves* is `--input NAME[,NAME…]`: the model's inputs (`x0`, `z0`, or its named
//! inputs). *How it moves* is `--excitation KIND:ARGS`, in SI, parsed here once for the
//! CLI, the Python package and the report:
//!
//! | kind | meaning |
//! |---|---|
//! | `displacement:M` (`displacement:MX,MZ`) | tone amplitude (peak), m, per tone; per axis x0,z0 |
//! | `acceleration:A` (`acceleration:AX,AZ`) | tone amplitude (peak), m/s², per tone |
//! | `sine:F:A` | one sine of floor acceleration, A m/s² at F Hz |
//! | `white:S` | white floor-acceleration PSD, (m/s²)²/Hz |
//! | `road:CLASS:KMH` | ISO 8608 class A–H road at KMH km/h (`road:FILE.csv:KMH`: a road-profile PSD `n_cycles_per_m,G_d_m3`) |
//! | `record:FILE` | a measured floor acceleration record (the `iso2631` CSV format) |
//! | `psd:FILE` | a floor-acceleration PSD, CSV `f_hz,psd_m2_s4_per_hz` |
//! | `class:NAME` | a seat-test input class (EM1–EM9, IT1–IT4, AG1–AG3 or your table's) |
//!
//! `NAME=KIND:ARGS` gives one input its own excitation (repeat `--excitation`). Each command
//! [`accept`](Excitation::accept)s the kinds it can use and refuses the others by name. The old
//! spellings (`--input displacement:…`, `--spectrum`, `ride --road …`) are translated by
//! [`from_cli`] and the front ends' aliases with one deprecation note each ([`deprecated`]).

use crate::bounds::{MAX_ACCELERATION_M_S2, MAX_DISPLACEMENT_M, MAX_SPEED_KMH, MIN_SPEED_KMH};
use crate::error::{Error, Result};

/// The option every excitation is written in.
pub const OPTION: &str = "--excitation";

/// The fastest `sine:` tone (Hz): the top of ISO 2631-1's band (80 Hz); `simulate` samples
/// its input history at 1 kHz and holds it linearly, which a faster tone would alias.
pub const MAX_SINE_HZ: f64 = 80.0;

/// The slowest `sine:` tone (Hz): the bottom of ISO 2631-1's band (0.1 Hz, motion
/// sickness). Slower, the floor's displacement `A/ω²` grows without bound (`sine:1e-300:1`
/// overflowed the input history).
pub const MIN_SINE_HZ: f64 = 0.1;

/// The kinds of excitation, as written before the first `:`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Displacement,
    Acceleration,
    Sine,
    White,
    Road,
    Record,
    Psd,
    Class,
}

impl Kind {
    pub const ALL: [Kind; 8] = [
        Kind::Displacement,
        Kind::Acceleration,
        Kind::Sine,
        Kind::White,
        Kind::Road,
        Kind::Record,
        Kind::Psd,
        Kind::Class,
    ];

    /// The kind as written.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Displacement => "displacement",
            Kind::Acceleration => "acceleration",
            Kind::Sine => "sine",
            Kind::White => "white",
            Kind::Road => "road",
            Kind::Record => "record",
            Kind::Psd => "psd",
            Kind::Class => "class",
        }
    }

    /// Its grammar, units in the placeholders.
    pub fn grammar(self) -> &'static str {
        match self {
            Kind::Displacement => "displacement:M",
            Kind::Acceleration => "acceleration:M_S2",
            Kind::Sine => "sine:F_HZ:A_M_S2",
            Kind::White => "white:S_M2_S4_PER_HZ",
            Kind::Road => "road:CLASS:KMH",
            Kind::Record => "record:FILE.csv",
            Kind::Psd => "psd:FILE.csv",
            Kind::Class => "class:NAME",
        }
    }

    fn from_name(s: &str) -> Option<Kind> {
        match s {
            // `d` and `a` were the amplitude's short forms.
            "d" => Some(Kind::Displacement),
            "a" => Some(Kind::Acceleration),
            _ => Kind::ALL.into_iter().find(|k| k.name() == s),
        }
    }
}

/// A tone amplitude: the same on both floor axes, or one per axis (x0, z0), zero switching
/// an axis off.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Amplitude {
    Both(f64),
    PerAxis([f64; 2]),
}

impl Amplitude {
    fn text(self) -> String {
        match self {
            Amplitude::Both(v) => format!("{v}"),
            Amplitude::PerAxis([x, z]) => format!("{x},{z}"),
        }
    }
}

/// Where a road's spectrum comes from.
#[derive(Clone, Debug, PartialEq)]
pub enum RoadProfile {
    /// ISO 8608 class, `A`–`H`.
    Class(char),
    /// A road-profile PSD file, CSV `n_cycles_per_m,G_d_m3` (one-sided).
    File(String),
}

/// How the inputs move; every number in SI.
#[derive(Clone, Debug, PartialEq)]
pub enum Excitation {
    Displacement {
        amplitude_m: Amplitude,
    },
    Acceleration {
        amplitude_m_s2: Amplitude,
    },
    Sine {
        freq_hz: f64,
        amplitude_m_s2: f64,
    },
    White {
        psd_m2_s4_per_hz: f64,
    },
    Road {
        profile: RoadProfile,
        speed_kmh: f64,
    },
    Record {
        path: String,
    },
    Psd {
        path: String,
    },
    Class {
        name: String,
    },
}

/// An excitation and, for `NAME=KIND:ARGS`, the one input it drives.
#[derive(Clone, Debug, PartialEq)]
pub struct Targeted {
    pub input: Option<String>,
    pub excitation: Excitation,
}

/// A number of an excitation: finite and positive (or ≥ 0 where an axis may be off).
fn number(option: &str, whole: &str, what: &str, t: &str, zero_ok: bool) -> Result<f64> {
    let v: f64 = t.trim().parse().map_err(|_| {
        Error::option(
            option,
            format!("{option} `{whole}`: {what} `{t}` is not a number"),
        )
    })?;
    let ok = v.is_finite() && if zero_ok { v >= 0.0 } else { v > 0.0 };
    if !ok {
        let sign = if zero_ok { "≥ 0" } else { "positive" };
        return Err(Error::option(
            option,
            format!("{option} `{whole}`: {what} must be finite and {sign}, got {t}"),
        ));
    }
    Ok(v)
}

fn amplitude(option: &str, whole: &str, args: &str, max: f64, unit: &str) -> Result<Amplitude> {
    let parts: Vec<&str> = args.split(',').collect();
    let check = |v: f64| {
        if v > max {
            return Err(Error::option(
                option,
                format!("{option} `{whole}`: the amplitude must be at most {max} {unit}"),
            ));
        }
        Ok(v)
    };
    match parts[..] {
        [v] => Ok(Amplitude::Both(check(number(
            option,
            whole,
            "amplitude",
            v,
            false,
        )?)?)),
        [x, z] => {
            let x = check(number(option, whole, "x0 amplitude", x, true)?)?;
            let z = check(number(option, whole, "z0 amplitude", z, true)?)?;
            if x == 0.0 && z == 0.0 {
                return Err(Error::option(
                    option,
                    format!("{option} `{whole}`: at least one axis needs a positive amplitude"),
                ));
            }
            Ok(Amplitude::PerAxis([x, z]))
        }
        _ => Err(Error::option(
            option,
            format!("{option} `{whole}`: give one amplitude or two (x0,z0)"),
        )),
    }
}

fn road(option: &str, whole: &str, args: &str) -> Result<Excitation> {
    let (profile, kmh) = args.rsplit_once(':').ok_or_else(|| {
        Error::option(
            option,
            format!("{option} `{whole}`: expected road:CLASS:KMH, e.g. road:C:60"),
        )
    })?;
    let speed_kmh = number(option, whole, "speed (km/h)", kmh, false)?;
    if !(MIN_SPEED_KMH..=MAX_SPEED_KMH).contains(&speed_kmh) {
        return Err(Error::option(
            option,
            format!("{option} `{whole}`: speed must be {MIN_SPEED_KMH} to {MAX_SPEED_KMH} km/h, got {kmh}"),
        ));
    }
    // One character is a class; anything longer names a road-profile PSD file (so a file
    // named `c` is never read as class C: a one-letter file name needs a path, `./c`).
    let profile = if profile.chars().count() == 1 {
        match profile.to_ascii_uppercase().as_str() {
            c @ ("A" | "B" | "C" | "D" | "E" | "F" | "G" | "H") => {
                RoadProfile::Class(c.chars().next().unwrap_or('C'))
            }
            _ => {
                return Err(Error::option(
                    option,
                    format!("{option} `{whole}`: ISO 8608 road class `{profile}` is not A to H (or give a road-profile PSD file, road:FILE.csv:KMH)"),
                ))
            }
        }
    } else {
        RoadProfile::File(profile.to_string())
    };
    Ok(Excitation::Road { profile, speed_kmh })
}

fn path(option: &str, whole: &str, kind: Kind, args: &str) -> Result<String> {
    if args.trim().is_empty() {
        return Err(Error::option(
            option,
            format!("{option} `{whole}`: expected {}", kind.grammar()),
        ));
    }
    Ok(args.to_string())
}

impl Excitation {
    /// Parse `KIND:ARGS` as written after `--excitation`.
    pub fn parse(text: &str) -> Result<Excitation> {
        Excitation::parse_as(OPTION, text)
    }

    /// Parse `KIND:ARGS` as written after `option` (the name the errors give).
    pub fn parse_as(option: &str, text: &str) -> Result<Excitation> {
        let (kind, args) = text.split_once(':').unwrap_or((text, ""));
        let Some(k) = Kind::from_name(kind.trim()) else {
            return Err(Error::option(
                option,
                format!(
                    "{option} `{text}`: unknown kind `{kind}`{} (kinds: {})",
                    seatdyn_core::suggest::did_you_mean(kind, Kind::ALL.map(Kind::name)),
                    Kind::ALL.map(Kind::grammar).join(", ")
                ),
            ));
        };
        if !text.contains(':') {
            return Err(Error::option(
                option,
                format!("{option} `{text}`: expected {}", k.grammar()),
            ));
        }
        Ok(match k {
            Kind::Displacement => Excitation::Displacement {
                amplitude_m: amplitude(option, text, args, MAX_DISPLACEMENT_M, "m")?,
            },
            Kind::Acceleration => Excitation::Acceleration {
                amplitude_m_s2: amplitude(option, text, args, MAX_ACCELERATION_M_S2, "m/s²")?,
            },
            Kind::Sine => {
                let (f, a) = args.split_once(':').ok_or_else(|| {
                    Error::option(
                        option,
                        format!("{option} `{text}`: expected sine:F_HZ:A_M_S2, e.g. sine:2:1.5"),
                    )
                })?;
                let freq_hz = number(option, text, "frequency (Hz)", f, false)?;
                let amplitude_m_s2 = number(option, text, "amplitude (m/s²)", a, false)?;
                if freq_hz < MIN_SINE_HZ {
                    return Err(Error::option(
                        option,
                        format!("{option} `{text}`: the frequency must be at least {MIN_SINE_HZ} Hz (the bottom of ISO 2631-1's band; the floor's displacement A/ω² grows as 1/F²)"),
                    ));
                }
                if freq_hz > MAX_SINE_HZ {
                    // The input history is sampled at 1 kHz: a faster tone would alias.
                    return Err(Error::option(
                        option,
                        format!("{option} `{text}`: the frequency must be at most {MAX_SINE_HZ} Hz (the top of ISO 2631-1's band; a faster tone would alias in the 1 kHz input history)"),
                    ));
                }
                if amplitude_m_s2 > MAX_ACCELERATION_M_S2 {
                    return Err(Error::option(
                        option,
                        format!("{option} `{text}`: the amplitude must be at most {MAX_ACCELERATION_M_S2} m/s²"),
                    ));
                }
                Excitation::Sine {
                    freq_hz,
                    amplitude_m_s2,
                }
            }
            Kind::White => Excitation::White {
                psd_m2_s4_per_hz: number(option, text, "PSD ((m/s²)²/Hz)", args, false)?,
            },
            Kind::Road => road(option, text, args)?,
            Kind::Record => Excitation::Record {
                path: path(option, text, k, args)?,
            },
            Kind::Psd => Excitation::Psd {
                path: path(option, text, k, args)?,
            },
            Kind::Class => Excitation::Class {
                name: path(option, text, k, args)?.trim().to_string(),
            },
        })
    }

    pub fn kind(&self) -> Kind {
        match self {
            Excitation::Displacement { .. } => Kind::Displacement,
            Excitation::Acceleration { .. } => Kind::Acceleration,
            Excitation::Sine { .. } => Kind::Sine,
            Excitation::White { .. } => Kind::White,
            Excitation::Road { .. } => Kind::Road,
            Excitation::Record { .. } => Kind::Record,
            Excitation::Psd { .. } => Kind::Psd,
            Excitation::Class { .. } => Kind::Class,
        }
    }

    /// Refuse a kind `command` cannot use, naming the kinds it accepts.
    pub fn accept(&self, command: &str, kinds: &[Kind]) -> Result<()> {
        if kinds.contains(&self.kind()) {
            return Ok(());
        }
        Err(Error::option(
            OPTION,
            format!(
                "{OPTION} {}: `{command}` cannot use a {} excitation; it accepts {}",
                self.text(),
                self.kind().name(),
                kinds
                    .iter()
                    .map(|k| k.grammar())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        ))
    }

    /// The canonical spelling (parsing it gives `self` back).
    pub fn text(&self) -> String {
        match self {
            Excitation::Displacement { amplitude_m } => {
                format!("displacement:{}", amplitude_m.text())
            }
            Excitation::Acceleration { amplitude_m_s2 } => {
                format!("acceleration:{}", amplitude_m_s2.text())
            }
            Excitation::Sine {
                freq_hz,
                amplitude_m_s2,
            } => format!("sine:{freq_hz}:{amplitude_m_s2}"),
            Excitation::White { psd_m2_s4_per_hz } => format!("white:{psd_m2_s4_per_hz}"),
            Excitation::Road { profile, speed_kmh } => match profile {
                RoadProfile::Class(c) => format!("road:{c}:{speed_kmh}"),
                RoadProfile::File(f) => format!("road:{f}:{speed_kmh}"),
            },
            Excitation::Record { path } => format!("record:{path}"),
            Excitation::Psd { path } => format!("psd:{path}"),
            Excitation::Class { name } => format!("class:{name}"),
        }
    }

    /// The file this excitation names, for the front end to read (`record:`, `psd:`, a
    /// road-profile `road:FILE:KMH`).
    pub fn path(&self) -> Option<&str> {
        match self {
            Excitation::Record { path } | Excitation::Psd { path } => Some(path),
            Excitation::Road {
                profile: RoadProfile::File(f),
                ..
            } => Some(f),
            _ => None,
        }
    }

    /// A tone amplitude as the power options take it (`displacement:0.005`,
    /// `acceleration:0,1`); `None` for the other kinds.
    pub fn amplitude_text(&self) -> Option<String> {
        matches!(self.kind(), Kind::Displacement | Kind::Acceleration).then(|| self.text())
    }
}

impl Targeted {
    /// `KIND:ARGS` or `NAME=KIND:ARGS`.
    pub fn parse_as(option: &str, text: &str) -> Result<Targeted> {
        // A `=` before the first `:` names an input; one after it is part of a path.
        let named = text
            .split_once('=')
            .filter(|(n, _)| !n.contains(':') && !n.trim().is_empty());
        match named {
            Some((name, spec)) => Ok(Targeted {
                input: Some(name.trim().to_string()),
                excitation: Excitation::parse_as(option, spec.trim())?,
            }),
            None => Ok(Targeted {
                input: None,
                excitation: Excitation::parse_as(option, text.trim())?,
            }),
        }
    }

    pub fn text(&self) -> String {
        match &self.input {
            Some(n) => format!("{n}={}", self.excitation.text()),
            None => self.excitation.text(),
        }
    }
}

/// The deprecation note an old spelling prints (once, on stderr; never in `--json` stdout;
/// a Python `DeprecationWarning`).
pub fn deprecated(old: &str, new: &str) -> String {
    format!("warning: `{old}` is deprecated and goes in the next release; write `{new}`")
}

mod cli;
pub use cli::{from_cli, one_input, Accepts, Drive, SIMULATE};

#[cfg(test)]
mod tests;
