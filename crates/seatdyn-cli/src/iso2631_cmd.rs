//! `seatdyn iso2631 <record.csv>`: a measured acceleration time history evaluated per
//! ISO 2631-1. The CSV names its columns with units: `time_s` and any of `ax_m_s2`,
//! `ay_m_s2`, `az_m_s2` (or `ax_g`, … in units of standard gravity), read by
//! `seatdyn::record_csv` (the reader `ride --floor-accel` uses too). Each axis's mean is
//! removed before weighting and reported.

use seatdyn_app::iso2631::{axis_name, zone, Iso2631};

pub struct Request<'a> {
    pub path: &'a str,
    pub axis: &'a str,
    pub site: &'a str,
    pub exposure_h: f64,
    pub json: bool,
    /// CSV `quantity,value`: every number of the JSON under its path.
    pub csv: bool,
}

pub(crate) use seatdyn_app::iso2631::Record;

/// A record read and parsed (means removed), for `simulate --excitation record:FILE`.
pub(crate) fn read(path: &str) -> Result<Record, String> {
    Ok(seatdyn_app::iso2631::record(&crate::ride_cmd::read_text(
        path,
    )?)?)
}

/// The text: every axis, `>` marking the `--axis` one (the axis `--json` reports on top).
fn text(r: &Request, out: &Iso2631) -> String {
    let (ev, picked) = (&out.evaluation, out.picked);
    let mut s = format!(
        "{}: {} samples at {} Hz, {} site\n{:>4} {:>6} {:>10} {:>10} {:>10} {:>7}\n",
        r.path,
        out.samples,
        out.fs_hz,
        r.site,
        "axis",
        "W",
        "a_w m/s2",
        "MTVV m/s2",
        "VDV m/s1.75",
        "crest"
    );
    for e in &ev.axes {
        let crest = if e.summary.crest_factor.is_finite() {
            format!("{:.2}", e.summary.crest_factor)
        } else {
            "-".into() // no vibration on this axis: peak over r.m.s. is undefined
        };
        s += &format!(
            "{}{:>3} {:>6} {:>10.4} {:>10.4} {:>10.4} {:>7}{}\n",
            if e.axis == picked { ">" } else { " " },
            axis_name(e.axis),
            e.weighting.name(),
            e.summary.a_w,
            e.summary.mtvv,
            e.summary.vdv,
            crest,
            if e.additional_methods_needed {
                "  (additional method advised, 6.3.3)"
            } else {
                ""
            }
        );
    }
    s += &format!(
        "> the --axis axis ({}): the one `--json` reports as a_w_m_s2, vdv_m_s1_75, mtvv_m_s2\n",
        axis_name(picked)
    );
    let means: Vec<String> = out
        .means
        .iter()
        .filter(|m| m.1 != 0.0)
        .map(|(a, m)| format!("{} {m:.4}", axis_name(*a)))
        .collect();
    if !means.is_empty() {
        s += &format!(
            "mean removed before weighting (a static offset, not vibration): {} m/s2\n",
            means.join(", ")
        );
    }
    s += &format!(
        "vibration total value a_v = {:.4} m/s2: {}\n",
        ev.vector_sum,
        ev.comfort.primary.label()
    );
    if let Some(h) = &ev.health {
        s += &format!(
            "health: a_w = {:.4} m/s2, A({}) = {:.4} m/s2, {}\n",
            h.a_w,
            h.exposure_h,
            h.a8,
            zone(h.zone)
        );
    }
    if let Some(m) = ev.msdv_z {
        s += &format!("MSDV_z = {m:.4} m/s1.5 (W_f)\n");
    }
    s
}

/// `seatdyn iso2631`: the options checked, the record read, evaluated by
/// `seatdyn_app::iso2631`, rendered as text, JSON or CSV.
pub fn run(r: &Request) -> Result<String, String> {
    let options = seatdyn_app::iso2631::Options {
        axis: r.axis.to_string(),
        site: r.site.to_string(),
        exposure_h: r.exposure_h,
    };
    options.check()?;
    let record = crate::ride_cmd::read_text(r.path)?;
    let out = seatdyn_app::iso2631::run(&options, &record)?;
    Ok(if r.json || r.csv {
        let v = crate::csv_out::value(&out)?;
        crate::validate::whole(&v)?;
        if r.csv {
            crate::csv_out::leaves(&v)?
        } else {
            v.to_string() + "\n"
        }
    } else {
        text(r, &out)
    })
}
