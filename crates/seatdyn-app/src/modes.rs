//! `modes`: undamped natural frequencies (with each mode's dominant DOF and its share of
//! the modal energy) and the damped poles (eigenvalues of the state matrix).

use crate::error::{Error, Result};
use crate::Session;
use serde::Serialize;

/// The modes of the session's model at its parameters.
#[derive(Clone, Debug, Serialize)]
pub struct Modes {
    pub model: String,
    pub undamped_hz: Vec<f64>,
    pub undamped: Vec<Undamped>,
    pub damped: Vec<Pole>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Undamped {
    pub freq_hz: f64,
    pub dominant_dof: String,
    pub energy_share: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct Pole {
    pub freq_hz: f64,
    pub zeta: f64,
    pub damped_hz: f64,
    pub real: bool,
    /// A pole with no dominant DOF has no such key (rather than a `null`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dominant_dof: Option<String>,
    pub re: f64,
    pub im: f64,
}

pub fn run(s: &Session) -> Result<Modes> {
    let m = seatdyn::modes::modes(&s.desc, &s.params);
    let dof = |i: usize| s.desc.dofs[i].name.clone();
    let finite = m
        .undamped
        .iter()
        .all(|x| x.freq_hz.is_finite() && x.share.is_finite())
        && m.damped.iter().all(|p| {
            p.freq_hz.is_finite()
                && p.zeta.is_finite()
                && p.damped_hz.is_finite()
                && p.lambda.is_finite()
        });
    if !finite {
        return Err(Error::Analysis(
            "the modes are not finite for these parameters; nothing was printed".into(),
        ));
    }
    Ok(Modes {
        model: s.desc.name.clone(),
        undamped_hz: m.undamped.iter().map(|x| x.freq_hz).collect(),
        undamped: m
            .undamped
            .iter()
            .map(|x| Undamped {
                freq_hz: x.freq_hz,
                dominant_dof: dof(x.dominant),
                energy_share: x.share,
            })
            .collect(),
        damped: m
            .damped
            .iter()
            .map(|p| Pole {
                freq_hz: p.freq_hz,
                zeta: p.zeta,
                damped_hz: p.damped_hz,
                real: p.real,
                dominant_dof: p.dominant.map(dof),
                re: p.lambda.re,
                im: p.lambda.im,
            })
            .collect(),
    })
}
