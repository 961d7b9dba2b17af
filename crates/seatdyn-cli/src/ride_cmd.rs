//! `seatdyn ride`: the files the request names read here (bounded), the ride computed by
//! `seatdyn_app::ride`, its histories written here (`--history`).

use crate::model::Loaded;
use seatdyn_app::ride::{Histories, Request as AppRequest, Text};
use serde_json::Value;

pub struct Request<'a> {
    pub road: &'a str,
    /// User road PSD, CSV `n_cycles_per_m,G_d_m3` (replaces the class).
    pub road_psd: Option<&'a str>,
    pub speed_kmh: f64,
    pub duration_s: f64,
    pub seed: u64,
    pub fs_hz: f64,
    pub fore_aft_psd: Option<&'a str>,
    pub floor_accel: Option<&'a str>,
    pub exposure_h: f64,
    /// `--history FILE`: write the simulated time histories there as CSV.
    pub history: Option<&'a str>,
}

/// A CSV the user named, read whole (bounded).
pub(crate) fn read_text(path: &str) -> Result<Text, String> {
    let text = crate::files::read_bounded(path.as_ref(), crate::files::MAX_CSV_BYTES)
        .map_err(|e| format!("{path}: {e}"))?;
    Ok(Text {
        name: path.to_string(),
        text,
    })
}

/// `f_hz,psd` rows (one-sided m²/Hz) from a CSV file; `#` comments and a header allowed.
pub(crate) fn read_psd(path: &str) -> Result<Vec<(f64, f64)>, String> {
    Ok(seatdyn_app::ride::psd_table(&read_text(path)?)?)
}

impl Request<'_> {
    /// The application layer's request, the files it names read.
    pub fn to_app(&self) -> Result<AppRequest, String> {
        let read = |p: Option<&str>| p.map(read_text).transpose();
        Ok(AppRequest {
            road: self.road.to_string(),
            road_psd: read(self.road_psd)?,
            speed_kmh: self.speed_kmh,
            duration_s: self.duration_s,
            seed: self.seed,
            fs_hz: self.fs_hz,
            fore_aft_psd: read(self.fore_aft_psd)?,
            floor_accel: read(self.floor_accel)?,
            exposure_h: self.exposure_h,
            history: self.history.is_some(),
        })
    }
}

/// Evaluate the ride, write `--history`, and give the JSON document.
pub fn run(l: &Loaded, r: &Request, app: &AppRequest) -> Result<Value, String> {
    let ride = seatdyn_app::ride::run(l, app)?;
    if let (Some(path), Some(h)) = (r.history, &ride.history) {
        write_history(path, h)?;
    }
    crate::csv_out::value(&ride)
}

/// `--history FILE`: the simulated time histories as CSV, `time_s`, the floor
/// displacements `x0_m`, `z0_m`, then each ISO 2631-1 channel's unweighted acceleration
/// (`seat_z_m_s2`, …).
fn write_history(path: &str, h: &Histories) -> Result<(), String> {
    use crate::csv_out::{name, num};
    let mut head = vec!["time_s".to_string(), "x0_m".into(), "z0_m".into()];
    head.extend(h.channels.iter().map(|(c, _)| format!("{}_m_s2", name(c))));
    let mut s = head.join(",") + "\n";
    let len = h
        .channels
        .iter()
        .map(|(_, a)| a.len())
        .fold(h.x0.len().min(h.z0.len()), usize::min);
    // t_k = k / fs (correctly rounded: 0.007, not 7 × 0.001 = 0.007000000000000001).
    let fs = 1.0 / h.dt;
    let fs = if (fs.round() - fs).abs() <= 1e-9 * fs {
        fs.round()
    } else {
        fs
    };
    for k in 0..len {
        let mut row = vec![num(k as f64 / fs)?, num(h.x0[k])?, num(h.z0[k])?];
        for (_, a) in &h.channels {
            row.push(num(a[k])?);
        }
        s += &(row.join(",") + "\n");
    }
    crate::outdir::write_file(path.as_ref(), "--history", s.as_bytes())
}
