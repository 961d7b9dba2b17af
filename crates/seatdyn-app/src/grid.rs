//! Frequency grids as every `--freq` takes them: `START:STOP:STEP` (linear),
//! `log:START:STOP:N` (N points, geometric, both ends exact) or an explicit list `F1,F2,…`
//! (increasing). Points are computed as `start + i·step` or `start·(stop/start)^(i/(N−1))`,
//! never by repeated addition, so `0.5:20:0.5` gives exactly 0.5, 1, 1.5, … and prints so.

use crate::bounds::{FREQ_MAX_HZ, FREQ_MIN_HZ, MAX_FREQS};
use crate::error::{Error, Result};

/// A grid as every `--freq` writes it (the forms above), within the bounds of
/// [`crate::bounds`]; errors name `option`.
pub fn parse(option: &str, s: &str) -> Result<Vec<f64>> {
    let f = if let Some(rest) = s.strip_prefix("log:") {
        log(option, s, rest)?
    } else if s.contains(':') {
        let (start, stop, step) = crate::bounds::freq_grid(option, s)?;
        let f = seatdyn::frf::grid(start, stop, step);
        // The points of a grid written in decimals are decimals with no more places than
        // START and STEP: round `start + i·step` to them, so 0.05:0.3:0.05 gives 0.15, not
        // 0.15000000000000002.
        let parts: Vec<&str> = s.split(':').collect();
        match (decimals(parts[0]), decimals(parts[2])) {
            (Some(a), Some(b)) if a.max(b) <= 12 => {
                let d = a.max(b);
                f.into_iter()
                    .map(|x| format!("{x:.d$}").parse().unwrap_or(x))
                    .collect()
            }
            _ => f,
        }
    } else {
        list(option, s)?
    };
    if f.is_empty() {
        return Err(Error::option(
            option,
            format!("{option} `{s}`: no frequencies"),
        ));
    }
    Ok(f)
}

/// Places after the decimal point of a number written without an exponent.
fn decimals(p: &str) -> Option<usize> {
    let p = p.trim();
    if p.contains(['e', 'E']) {
        return None;
    }
    Some(p.split_once('.').map_or(0, |(_, frac)| frac.len()))
}

fn number(option: &str, s: &str, p: &str) -> Result<f64> {
    p.trim()
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| Error::option(option, format!("{option} `{s}`: `{p}` is not a number")))
}

fn in_range(option: &str, s: &str, f: &[f64]) -> Result<()> {
    if f.iter().any(|x| !(*x >= FREQ_MIN_HZ && *x <= FREQ_MAX_HZ)) {
        return Err(Error::option(
            option,
            format!("{option} `{s}`: frequencies must lie in [{FREQ_MIN_HZ}, {FREQ_MAX_HZ}] Hz"),
        ));
    }
    Ok(())
}

/// `log:START:STOP:N`.
fn log(option: &str, s: &str, rest: &str) -> Result<Vec<f64>> {
    let shape = || {
        Error::option(
            option,
            format!("{option} `{s}`: expected log:START:STOP:N (Hz, START < STOP, N >= 2)"),
        )
    };
    let parts: Vec<&str> = rest.split(':').collect();
    let [a, b, n] = parts[..] else {
        return Err(shape());
    };
    let (start, stop) = (number(option, s, a)?, number(option, s, b)?);
    let n: usize = n.trim().parse().map_err(|_| shape())?;
    if !(start < stop) || n < 2 {
        return Err(shape());
    }
    if n > MAX_FREQS {
        return Err(Error::option(
            option,
            format!("{option} `{s}`: {n} frequencies; at most {MAX_FREQS} are allowed"),
        ));
    }
    in_range(option, s, &[start, stop])?;
    let ratio = stop / start;
    let mut f: Vec<f64> = (0..n)
        .map(|i| start * ratio.powf(i as f64 / (n - 1) as f64))
        .collect();
    f[n - 1] = stop;
    Ok(f)
}

/// `F1,F2,…` (one value is a list of one).
fn list(option: &str, s: &str) -> Result<Vec<f64>> {
    let f: Vec<f64> = s
        .split(',')
        .map(|p| number(option, s, p))
        .collect::<Result<_>>()?;
    if f.len() > MAX_FREQS {
        return Err(Error::option(
            option,
            format!(
                "{option} `{s}`: {} frequencies; at most {MAX_FREQS} are allowed",
                f.len()
            ),
        ));
    }
    in_range(option, s, &f)?;
    if f.windows(2).any(|w| !(w[1] > w[0])) {
        return Err(Error::option(
            option,
            format!("{option} `{s}`: list the frequencies in increasing order, each once"),
        ));
    }
    Ok(f)
}

/// A grid given as numbers (Python's sequences): the bounds and order of a written list.
pub fn from_values(option: &str, f: &[f64]) -> Result<Vec<f64>> {
    let s = format!("{f:?}");
    if f.is_empty() {
        return Err(Error::option(
            option,
            format!("{option} `{s}`: no frequencies"),
        ));
    }
    if f.len() > MAX_FREQS {
        return Err(Error::option(
            option,
            format!(
                "{option}: {} frequencies; at most {MAX_FREQS} are allowed",
                f.len()
            ),
        ));
    }
    in_range(option, &s, f)?;
    if f.windows(2).any(|w| !(w[1] > w[0])) {
        return Err(Error::option(
            option,
            format!("{option}: list the frequencies in increasing order, each once"),
        ));
    }
    Ok(f.to_vec())
}

#[cfg(test)]
mod tests {
    use super::parse;

    #[test]
    fn the_three_forms() {
        assert_eq!(
            parse("--freq", "1,2,4,8").unwrap(),
            vec![1.0, 2.0, 4.0, 8.0]
        );
        assert_eq!(parse("--freq", "5").unwrap(), vec![5.0]);
        let l = parse("--freq", "log:0.5:80:200").unwrap();
        assert_eq!((l.len(), l[0], l[199]), (200, 0.5, 80.0));
        // Geometric: a constant ratio (80/0.5)^(1/199) between neighbours.
        let r = (80.0f64 / 0.5).powf(1.0 / 199.0);
        assert!(l.windows(2).all(|w| (w[1] / w[0] - r).abs() < 1e-12));
        let lin = parse("--freq", "0.05:0.3:0.05").unwrap();
        // 0.05 + 2·0.05 is 0.15000000000000002 in binary; the grid point is 0.15.
        assert_eq!(lin, vec![0.05, 0.1, 0.15, 0.2, 0.25, 0.3]);
        assert_eq!(lin[2].to_string(), "0.15");
        // Exponent notation is left as computed.
        assert_eq!(parse("--freq", "1e0:3:1").unwrap(), vec![1.0, 2.0, 3.0]);
    }

    #[test]
    fn a_grid_of_numbers_has_the_written_lists_bounds() {
        use super::from_values;
        assert_eq!(from_values("--freq", &[1.0, 2.0]).unwrap(), vec![1.0, 2.0]);
        for bad in [&[][..], &[2.0, 1.0], &[0.001], &[f64::NAN], &[1.0, 1.0]] {
            let e = from_values("--freq", bad).unwrap_err();
            assert_eq!(e.option_name(), Some("--freq"), "{bad:?}");
        }
    }

    #[test]
    fn bad_grids_name_the_option() {
        for bad in [
            "log:0.5:80:1",
            "log:80:0.5:10",
            "log:0:80:10",
            "log:0.5:80",
            "1,1,2",
            "2,1",
            "1,x",
            "",
            "1e9",
        ] {
            let e = parse("--freq", bad).unwrap_err().to_string();
            assert!(e.starts_with("--freq"), "{bad}: {e}");
        }
    }
}
