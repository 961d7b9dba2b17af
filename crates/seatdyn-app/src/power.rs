//! `power`: the thesis's tone sum of absorbed power (eq. 4.60–4.61), by damper, body,
//! frequency and floor axis.

pub mod drive;
pub mod mean;

use crate::error::Result;
use crate::{Named, Session};
use seatdyn::power::{absorbed_power, Amplitude, Combination, PowerOptions};
use serde::Serialize;

/// What the tone sum is, said beside every total.
pub const TONE_SUM: &str = "sum over the grid's tones of the mean power of each tone (thesis \
eq. 4.60-4.61): it grows with the number of tones; a random --excitation (white:, road:, psd:) gives a grid-independent mean power";

#[derive(Clone, Debug)]
pub struct Request {
    /// From [`crate::options::power`].
    pub options: PowerOptions,
    /// The amplitude as written (echoed in the label).
    pub input: String,
    pub freq_hz: Vec<f64>,
}

#[derive(Clone, Debug, Serialize)]
pub struct ToneSum {
    pub model: String,
    pub weighted: bool,
    pub freq_hz: Vec<f64>,
    pub total_w: f64,
    pub per_damper_w: Named<f64>,
    pub per_body_w: Named<f64>,
    pub per_freq_w: Vec<f64>,
    pub definition: &'static str,
    pub amplitude: String,
    pub tones: usize,
    /// Independent tones only: the total split by floor axis (coherent ones do not split).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub per_axis_w: Option<PerAxis>,
    /// The counted dampers, in the order of the rows below.
    #[serde(skip)]
    pub dampers: Vec<String>,
    /// Each counted damper's power at each tone (damper × frequency), for the CSV.
    #[serde(skip)]
    pub per_damper_per_freq: Vec<Vec<f64>>,
}

#[derive(Clone, Copy, Debug, Serialize)]
pub struct PerAxis {
    pub x: f64,
    pub z: f64,
}

/// The amplitude as people say it: kind, value with unit, and that it is a peak.
fn amplitude_label(opts: &PowerOptions, input: &str) -> String {
    let (what, unit, v) = match opts.amplitude {
        Amplitude::Displacement(x) => ("displacement", "m", x),
        Amplitude::Acceleration(a) => ("acceleration", "m/s2", a),
    };
    let [sx, sz] = opts.axis_scale;
    format!(
        "{what} amplitude (peak) x0 {} {unit}, z0 {} {unit} per tone ({input})",
        v * sx,
        v * sz
    )
}

fn per_axis(s: &Session, opts: &PowerOptions, f: &[f64]) -> Option<PerAxis> {
    if opts.combination != Combination::Independent {
        return None;
    }
    let part = |k: usize| {
        let mut o = opts.clone();
        o.axis_scale = [0.0, 0.0];
        o.axis_scale[k] = opts.axis_scale[k];
        if o.axis_scale[k] == 0.0 {
            return 0.0;
        }
        absorbed_power(&s.desc, &s.params, f, &o).total()
    };
    Some(PerAxis {
        x: part(0),
        z: part(1),
    })
}

pub fn run(s: &Session, req: &Request) -> Result<ToneSum> {
    let f = &req.freq_hz;
    let opts = &req.options;
    let ap = absorbed_power(&s.desc, &s.params, f, opts);
    Ok(ToneSum {
        model: s.desc.name.clone(),
        weighted: opts.weighted,
        freq_hz: f.clone(),
        total_w: ap.total(),
        per_damper_w: ap.per_damper_total().into_iter().collect(),
        per_body_w: ap.by_body().into_iter().collect(),
        per_freq_w: ap.per_freq(),
        definition: TONE_SUM,
        amplitude: amplitude_label(opts, &req.input),
        tones: f.len(),
        per_axis_w: per_axis(s, opts, f),
        dampers: ap.dampers.clone(),
        per_damper_per_freq: (0..ap.dampers.len())
            .map(|i| ap.per_damper.row(i).iter().copied().collect())
            .collect(),
    })
}

/// `total_w` of [`run`] alone, for a batch of designs (Python's `power_batch`): the same
/// runtime call, without the split by axis.
pub fn total(desc: &seatdyn_core::ModelDescription, p: &[f64], req: &Request) -> f64 {
    absorbed_power(desc, p, &req.freq_hz, &req.options).total()
}
