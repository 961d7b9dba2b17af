//! What drives `ride`, in the one excitation grammar: `--excitation road:CLASS:KMH` (the
//! default, `road:C:60`), `road:FILE.csv:KMH` (a road-profile PSD `n_cycles_per_m,G_d_m3`)
//! or `record:FILE.csv` (a measured floor acceleration, replacing road and vehicle). The old
//! `--road`, `--speed-kmh`, `--road-psd` and `--floor-accel` are read with a note each.

use crate::error::{Error, Result};
use crate::excitation::{deprecated, Excitation, Kind, RoadProfile, OPTION};

/// The kinds `ride` takes.
pub const KINDS: &[Kind] = &[Kind::Road, Kind::Record];

/// The default: an ISO 8608 class C road at 60 km/h.
pub const DEFAULT: &str = "road:C:60";

/// The deprecated options, as given (`None`: not given).
#[derive(Clone, Copy, Debug, Default)]
pub struct Old<'a> {
    pub road: Option<&'a str>,
    pub speed_kmh: Option<f64>,
    pub road_psd: Option<&'a str>,
    pub floor_accel: Option<&'a str>,
}

impl Old<'_> {
    fn any(&self) -> bool {
        self.road.is_some()
            || self.speed_kmh.is_some()
            || self.road_psd.is_some()
            || self.floor_accel.is_some()
    }

    /// The old options in the new grammar, and how they were written.
    fn spelled(&self) -> (String, String) {
        let mut old = Vec::new();
        let kmh = self.speed_kmh.unwrap_or(60.0);
        let new = if let Some(f) = self.floor_accel {
            old.push(format!("--floor-accel {f}"));
            format!("record:{f}")
        } else if let Some(f) = self.road_psd {
            old.push(format!("--road-psd {f}"));
            format!("road:{f}:{kmh}")
        } else {
            format!("road:{}:{kmh}", self.road.unwrap_or("C"))
        };
        if let Some(r) = self.road {
            old.push(format!("--road {r}"));
        }
        if let Some(v) = self.speed_kmh {
            old.push(format!("--speed-kmh {v}"));
        }
        (old.join(" "), new)
    }
}

/// `--excitation` (at most one) or the old options, to the excitation `ride` runs.
pub fn parse(excitation: &[String], old: &Old, notes: &mut Vec<String>) -> Result<Excitation> {
    let text = match (excitation, old.any()) {
        ([_, _, ..], _) => {
            return Err(Error::option(
                OPTION,
                format!("{OPTION}: ride takes one excitation (a road or a record)"),
            ))
        }
        ([e], true) => {
            let (was, _) = old.spelled();
            return Err(Error::option(
                OPTION,
                format!("{OPTION} {e}: drop the old `{was}` (the excitation says it all)"),
            ));
        }
        ([e], false) => e.clone(),
        ([], true) => {
            let (was, new) = old.spelled();
            notes.push(deprecated(&was, &format!("{OPTION} {new}")));
            new
        }
        ([], false) => DEFAULT.to_string(),
    };
    let e = Excitation::parse(&text)?;
    e.accept("ride", KINDS)?;
    Ok(e)
}

/// The request's road, speed and record from the excitation; `read` gives a named file's
/// text (the front end's I/O).
pub fn apply(
    r: &mut super::Request,
    e: &Excitation,
    read: &dyn Fn(&str) -> Result<super::Text>,
) -> Result<()> {
    match e {
        Excitation::Road { profile, speed_kmh } => {
            r.speed_kmh = *speed_kmh;
            match profile {
                RoadProfile::Class(c) => r.road = c.to_string(),
                RoadProfile::File(f) => r.road_psd = Some(read(f)?),
            }
        }
        Excitation::Record { path } => r.floor_accel = Some(read(path)?),
        other => other.accept("ride", KINDS)?,
    }
    Ok(())
}
