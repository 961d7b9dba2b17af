//! The weighted metrics of every ISO 2631-1 channel of a simulated ride, and the SEAT
//! value (ISO 10326-1) of the seat over the floor. Moved from the CLI's `ride_cmd.rs`, so
//! Python's `ride` has VDV and MTVV too.

use crate::error::{analysis, Result};
use crate::Named;
use seatdyn::iso2631::Location;
use seatdyn::metrics;
use seatdyn::ride::{seat_values, weight_history, Channel, History, RideSpectrum, Simulator};

/// The weighted metrics of every channel of the simulation, by channel, and the values the
/// combined ones need (vector sum, health, seat pan).
pub struct ChannelMetrics {
    pub a_w: Named<f64>,
    pub a_w_time: Named<f64>,
    pub vdv: Named<f64>,
    pub mtvv: Named<f64>,
    pub crest: Named<f64>,
    /// The seat pan's vertical summary and its a_w.
    pub seat_z: Option<(metrics::Summary, f64)>,
    pub aw_vals: Vec<(Channel, f64)>,
    pub vdv_vals: Vec<(Channel, f64)>,
    /// Channels that do not move, so have no crest factor.
    pub still: Vec<String>,
}

pub fn channel_metrics(
    sim: &Simulator,
    hist: &History,
    spec: Option<&RideSpectrum>,
    fs: f64,
) -> Result<ChannelMetrics> {
    let mut m = ChannelMetrics {
        a_w: Named::default(),
        a_w_time: Named::default(),
        vdv: Named::default(),
        mtvv: Named::default(),
        crest: Named::default(),
        seat_z: None,
        aw_vals: Vec::new(),
        vdv_vals: Vec::new(),
        still: Vec::new(),
    };
    for (i, c) in sim.channels().iter().enumerate() {
        let w = weight_history(c, &hist.accel[i], fs).map_err(analysis)?;
        let s = metrics::summarize(&w, fs).map_err(analysis)?;
        // Frequency-domain a_w is exact for a road PSD; a measured record has only its own.
        let aw = spec.map_or(s.a_w, |sp| sp.a_w[i]);
        let name = || c.name.clone();
        m.aw_vals.push((c.clone(), aw));
        m.a_w.0.push((name(), aw));
        m.a_w_time.0.push((name(), s.a_w));
        m.vdv.0.push((name(), s.vdv));
        m.vdv_vals.push((c.clone(), s.vdv));
        m.mtvv.0.push((name(), s.mtvv));
        // A channel that does not move (no fore-aft input, say) has no crest factor.
        if s.crest_factor.is_finite() {
            m.crest.0.push((name(), s.crest_factor));
        } else {
            m.still.push(name());
        }
        if c.name == "seat.z" {
            m.seat_z = Some((s, aw));
        }
    }
    Ok(m)
}

/// SEAT (ISO 10326-1): seat-surface over floor weighted r.m.s., per axis.
pub fn seat_values_percent(
    sim: &Simulator,
    spec: Option<&RideSpectrum>,
    measured_floor: Option<&[Vec<f64>; 2]>,
    aw_vals: &[(Channel, f64)],
    fs: f64,
) -> Result<[Option<f64>; 2]> {
    Ok(match (spec, measured_floor) {
        (Some(sp), _) => sp.seat_value_percent(),
        (None, Some(floor)) => {
            let mut floor_aw = [0.0; 2];
            for c in sim
                .channels()
                .iter()
                .filter(|c| c.location == Location::SeatSurface)
            {
                let w = weight_history(c, &floor[c.axis], fs).map_err(analysis)?;
                floor_aw[c.axis] = metrics::rms(&w);
            }
            let aws: Vec<f64> = aw_vals.iter().map(|(_, a)| *a).collect();
            seat_values(sim.channels(), &aws, floor_aw)
        }
        (None, None) => [None, None],
    })
}
