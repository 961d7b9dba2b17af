//! Seat-test input spectral classes (EN ISO 7096, EN 13490, ISO 5007) as data: each class's
//! platform acceleration PSD, its r.m.s. target and the band it is measured over. The table
//! ships as YAML (`model-spec/seat-test/input-classes.yaml`, with its source and the one
//! disagreement found); a user's own table has the same format. Model-free.

use crate::weighting::Weighting;
use crate::Error;
use marked_yaml::types::MarkedMappingNode;
use marked_yaml::Node;

/// The shipped table's text (parsed by [`builtin`]).
pub const BUILTIN_YAML: &str = include_str!("../../../../model-spec/seat-test/input-classes.yaml");
/// The name errors give the shipped table.
pub const BUILTIN_FILE: &str = "model-spec/seat-test/input-classes.yaml";

/// A Butterworth filter of the class definition: its order and corner frequency.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Butterworth {
    pub order: u32,
    pub hz: f64,
}

/// One input class.
#[derive(Clone, Debug, PartialEq)]
pub struct InputClass {
    pub name: String,
    pub high_pass: Butterworth,
    pub low_pass: Butterworth,
    /// Plateau PSD `G0` ((m/s²)²/Hz).
    pub g0: f64,
    /// The printed unweighted r.m.s. target over the band (m/s²).
    pub rms_target: f64,
    /// The band the PSD and the r.m.s. are checked over (Hz).
    pub band_hz: (f64, f64),
}

impl InputClass {
    /// The target PSD `G0 |H_HP H_LP|²` ((m/s²)²/Hz) at `f_hz`.
    pub fn psd(&self, f_hz: f64) -> f64 {
        if !(f_hz > 0.0) {
            return 0.0;
        }
        let hp = (self.high_pass.hz / f_hz).powi(2 * self.high_pass.order as i32);
        let lp = (f_hz / self.low_pass.hz).powi(2 * self.low_pass.order as i32);
        self.g0 / ((1.0 + hp) * (1.0 + lp))
    }

    /// `∫ w(f) G(f) df` over the band (Simpson's rule, 4000 intervals).
    fn band_integral(&self, w: impl Fn(f64) -> f64) -> f64 {
        let (a, b) = self.band_hz;
        let n = 4000;
        let h = (b - a) / n as f64;
        let mut s = 0.0;
        for k in 0..=n {
            let f = a + k as f64 * h;
            let c = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            s += c * w(f) * self.psd(f);
        }
        s * h / 3.0
    }

    /// The r.m.s. the PSD gives over the band (m/s²): the printed target rounds it, except
    /// where the table disagrees with itself (EM7).
    pub fn psd_rms(&self) -> f64 {
        self.band_integral(|_| 1.0).sqrt()
    }

    /// The intended W_k-weighted r.m.s. of the platform, `a*_wP` (m/s²): what the SEAT
    /// value is multiplied by for the corrected seat value `a*_wS` (ISO 10326-1).
    pub fn weighted_rms(&self) -> f64 {
        self.band_integral(|f| Weighting::Wk.magnitude_squared(f))
            .sqrt()
    }

    /// The PSD's largest value in the band ((m/s²)²/Hz), the scale of the tolerance.
    pub fn peak_psd(&self) -> f64 {
        let (a, b) = self.band_hz;
        (0..=2000)
            .map(|k| self.psd(a * (b / a).powf(k as f64 / 2000.0)))
            .fold(0.0, f64::max)
    }
}

/// The shipped table.
pub fn builtin() -> Result<Vec<InputClass>, Error> {
    parse(BUILTIN_YAML, BUILTIN_FILE)
}

/// The class named `name` in `classes`, or why not (with the nearest name).
pub fn find<'a>(classes: &'a [InputClass], name: &str) -> Result<&'a InputClass, Error> {
    classes
        .iter()
        .find(|c| c.name.eq_ignore_ascii_case(name.trim()))
        .ok_or_else(|| {
            let names: Vec<&str> = classes.iter().map(|c| c.name.as_str()).collect();
            Error::Invalid(format!(
                "--class {name}: no such input class{} (classes: {})",
                seatdyn_core::suggest::did_you_mean(name.trim(), names.iter().copied()),
                names.join(", ")
            ))
        })
}

/// `file:line:column` of a node, for messages.
pub(crate) fn at(file: &str, node: &Node) -> String {
    match node.span().start() {
        Some(m) => format!("{file}:{}:{}", m.line(), m.column()),
        None => file.to_string(),
    }
}

/// A positive finite number under `key` of `map`.
pub(crate) fn number(file: &str, map: &MarkedMappingNode, key: &str) -> Result<f64, Error> {
    let node = map.get_node(key).ok_or_else(|| {
        let here = match map.span().start() {
            Some(m) => format!("{file}:{}:{}", m.line(), m.column()),
            None => file.to_string(),
        };
        Error::Invalid(format!("{here}: `{key}` is missing"))
    })?;
    let v = node
        .as_scalar()
        .and_then(|s| s.as_str().trim().parse::<f64>().ok())
        .filter(|v| v.is_finite() && *v > 0.0);
    v.ok_or_else(|| {
        Error::Invalid(format!(
            "{}: `{key}` must be a positive number",
            at(file, node)
        ))
    })
}

/// A user's YAML file (a class table, limits): a leading byte-order mark is not part of the
/// first key, and a key written twice is refused at its line and column (the loader would
/// keep the last one without a word).
pub(super) fn yaml(text: &str, file: &str) -> Result<marked_yaml::Node, Error> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let opts = marked_yaml::LoaderOptions::default().error_on_duplicate_keys(true);
    marked_yaml::parse_yaml_with_options(0, text, opts).map_err(|e| match e {
        marked_yaml::LoadError::DuplicateKey(d) => {
            let key = &d.key;
            let line = key.span().start().map_or(0, |m| m.line());
            let col = key.span().start().map_or(0, |m| m.column());
            Error::Invalid(format!(
                "{file}:{line}:{col}: `{}` is given twice (each key once)",
                key.as_str()
            ))
        }
        e => Error::Invalid(format!("{file}: not YAML: {e}")),
    })
}

/// Parse a class table (`classes: {NAME: {high_pass, low_pass, g0, rms, band_hz} | {same_as}}`).
pub fn parse(text: &str, file: &str) -> Result<Vec<InputClass>, Error> {
    let root = yaml(text, file)?;
    let table = root
        .as_mapping()
        .and_then(|m| m.get_mapping("classes"))
        .ok_or_else(|| Error::Invalid(format!("{file}: expected a mapping `classes:`")))?;
    let mut out: Vec<InputClass> = Vec::new();
    for (key, node) in table.iter() {
        let name = key.as_str().to_string();
        let map = node.as_mapping().ok_or_else(|| {
            Error::Invalid(format!(
                "{}: class {name} must be a mapping",
                at(file, node)
            ))
        })?;
        let class = if let Some(other) = map.get_scalar("same_as") {
            let base = out
                .iter()
                .find(|c| c.name == other.as_str())
                .ok_or_else(|| {
                    Error::Invalid(format!(
                        "{}: same_as `{}`: no class of that name above it",
                        at(file, node),
                        other.as_str()
                    ))
                })?;
            InputClass {
                name: name.clone(),
                ..base.clone()
            }
        } else {
            one(file, &name, map, node)?
        };
        out.push(class);
    }
    if out.is_empty() {
        return Err(Error::Invalid(format!("{file}: no classes")));
    }
    Ok(out)
}

fn one(file: &str, name: &str, map: &MarkedMappingNode, node: &Node) -> Result<InputClass, Error> {
    let filter = |key: &str| -> Result<Butterworth, Error> {
        let f = map.get_mapping(key).ok_or_else(|| {
            Error::Invalid(format!(
                "{}: class {name}: `{key}: {{order, hz}}` is missing",
                at(file, node)
            ))
        })?;
        let order = number(file, f, "order")?;
        if order.fract() != 0.0 || order > 12.0 {
            return Err(Error::Invalid(format!(
                "{}: class {name}: {key} order {order} must be a whole number 1-12",
                at(file, node)
            )));
        }
        Ok(Butterworth {
            order: order as u32,
            hz: number(file, f, "hz")?,
        })
    };
    let band = map.get_sequence("band_hz");
    let band_hz = match band.map(|s| s.iter().collect::<Vec<_>>()).as_deref() {
        Some([a, b]) => {
            let num = |n: &Node| {
                n.as_scalar()
                    .and_then(|s| s.as_str().trim().parse::<f64>().ok())
            };
            match (num(a), num(b)) {
                (Some(a), Some(b)) if a > 0.0 && b > a && b.is_finite() => (a, b),
                _ => {
                    return Err(Error::Invalid(format!(
                        "{}: class {name}: band_hz must be [low, high] with 0 < low < high",
                        at(file, node)
                    )))
                }
            }
        }
        _ => {
            return Err(Error::Invalid(format!(
                "{}: class {name}: `band_hz: [low, high]` is missing",
                at(file, node)
            )))
        }
    };
    if band_hz.1 > 200.0 {
        return Err(Error::Invalid(format!(
            "{}: class {name}: band up to {} Hz; seat tests stop far below 200 Hz",
            at(file, node),
            band_hz.1
        )));
    }
    Ok(InputClass {
        name: name.to_string(),
        high_pass: filter("high_pass")?,
        low_pass: filter("low_pass")?,
        g0: number(file, map, "g0")?,
        rms_target: number(file, map, "rms")?,
        band_hz,
    })
}
