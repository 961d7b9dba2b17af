//! Comparing the report's CSVs with their reviewed fixtures, number by number.
//!
//! Invariant (d) used to hold the report bit for bit, which kept duplicate kernels alive only
//! to keep the last bits. It is now: a transcribed thesis value (a column the report itself
//! shows as printed, [`seatdyn_report::transcribed`]) and every text cell are equal to the
//! letter; every computed number
//! is within [`REL_TOL`] relative (or [`ABS_TOL`] absolute, for values that should be zero)
//! of the fixture. Re-blessing prints, per file, how many numbers moved and the largest move.

use seatdyn_report::transcribed;

/// Relative tolerance of a computed number against its fixture.
pub const REL_TOL: f64 = 1e-12;
/// Absolute floor of the tolerance (for numbers that are zero up to rounding).
pub const ABS_TOL: f64 = 1e-15;

/// One cell that differs.
#[derive(Debug, Clone, PartialEq)]
pub struct Moved {
    /// 1-based line of the CSV.
    pub line: usize,
    /// The column's header.
    pub column: String,
    pub expected: String,
    pub actual: String,
    /// Relative change for numbers (`None` for text or a transcribed value).
    pub relative: Option<f64>,
}

/// How one CSV differs from its fixture.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CsvDiff {
    /// Cells outside the tolerance (or any change of text or of a transcribed value).
    pub failures: Vec<Moved>,
    /// Computed numbers that moved at all, within the tolerance or not.
    pub numbers_moved: usize,
    /// Largest relative move of a computed number.
    pub max_relative: f64,
    /// A difference of shape (lines or columns), if any.
    pub shape: Option<String>,
}

impl CsvDiff {
    /// Within the invariant: same shape, no failing cell.
    pub fn holds(&self) -> bool {
        self.shape.is_none() && self.failures.is_empty()
    }

    /// Nothing moved at all (not even within the tolerance).
    pub fn identical(&self) -> bool {
        self.holds() && self.numbers_moved == 0
    }

    /// One line for a person: what moved and by how much.
    pub fn summary(&self) -> String {
        if let Some(s) = &self.shape {
            return s.clone();
        }
        let mut s = format!(
            "{} number(s) moved, largest relative change {:.2e}",
            self.numbers_moved, self.max_relative
        );
        if let Some(f) = self.failures.first() {
            s.push_str(&format!(
                "; {} cell(s) beyond the tolerance, first at line {} ({}): {} -> {}",
                self.failures.len(),
                f.line,
                f.column,
                f.expected,
                f.actual
            ));
        }
        s
    }
}

/// Splits one CSV line into fields (RFC 4180 quoting, as `document::csv` writes it).
pub fn fields(line: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                cur.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => out.push(std::mem::take(&mut cur)),
            _ => cur.push(c),
        }
    }
    out.push(cur);
    out
}

/// A number cell: its value, or `None` for text (a number with a unit suffix such as
/// `39 %` is text and is compared to the letter, as rounded display text).
fn number(cell: &str) -> Option<f64> {
    cell.trim().parse::<f64>().ok().filter(|x| x.is_finite())
}

/// Compares a written CSV with its fixture.
pub fn compare(expected: &str, actual: &str) -> CsvDiff {
    let exp: Vec<&str> = expected.lines().collect();
    let act: Vec<&str> = actual.lines().collect();
    let mut diff = CsvDiff::default();
    if exp.len() != act.len() {
        diff.shape = Some(format!(
            "{} lines expected, {} written",
            exp.len(),
            act.len()
        ));
        return diff;
    }
    let header = exp.first().map(|h| fields(h)).unwrap_or_default();
    for (i, (e, a)) in exp.iter().zip(&act).enumerate() {
        let (ef, af) = (fields(e), fields(a));
        if ef.len() != af.len() {
            diff.shape = Some(format!(
                "line {}: {} fields expected, {} written",
                i + 1,
                ef.len(),
                af.len()
            ));
            return diff;
        }
        for (j, (ec, ac)) in ef.iter().zip(&af).enumerate() {
            let column = header.get(j).cloned().unwrap_or_default();
            compare_cell(&mut diff, i + 1, &column, ec, ac);
        }
    }
    diff
}

fn compare_cell(diff: &mut CsvDiff, line: usize, column: &str, e: &str, a: &str) {
    if e == a {
        return;
    }
    let moved = |relative| Moved {
        line,
        column: column.to_string(),
        expected: e.to_string(),
        actual: a.to_string(),
        relative,
    };
    match (number(e), number(a)) {
        (Some(x), Some(y)) if line > 1 && !transcribed(column) => {
            let d = (y - x).abs();
            let rel = if x == 0.0 { d } else { d / x.abs() };
            diff.numbers_moved += 1;
            diff.max_relative = diff.max_relative.max(rel);
            if d > REL_TOL * x.abs() + ABS_TOL {
                diff.failures.push(moved(Some(rel)));
            }
        }
        _ => diff.failures.push(moved(None)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const HEAD: &str = "f_hz,\"a, printed\",a seatdyn,label\n";

    fn csv(rows: &[&str]) -> String {
        let mut s = HEAD.to_string();
        for r in rows {
            s.push_str(r);
            s.push('\n');
        }
        s
    }

    #[test]
    fn quoted_fields_keep_their_commas() {
        assert_eq!(fields("x,\"a, b\",\"q\"\"t\""), ["x", "a, b", "q\"t"]);
    }

    #[test]
    fn a_computed_number_may_move_within_the_tolerance_only() {
        let e = csv(&["1,2.5,1.0,x"]);
        let within = compare(&e, &csv(&["1,2.5,1.0000000000001,x"]));
        assert!(within.holds() && !within.identical(), "{within:?}");
        assert_eq!(within.numbers_moved, 1);
        let beyond = compare(&e, &csv(&["1,2.5,1.00000000001,x"]));
        assert!(!beyond.holds());
        assert!(beyond.summary().contains("line 2 (a seatdyn)"));
    }

    #[test]
    fn transcribed_values_text_and_shape_are_held_to_the_letter() {
        let e = csv(&["1,2.5,1.0,x"]);
        assert!(!compare(&e, &csv(&["1,2.5000000000001,1.0,x"])).holds());
        assert!(!compare(&e, &csv(&["1,2.5,1.0,y"])).holds());
        assert!(!compare(&e, &csv(&["1,2.5,1.0,x", "2,1,1,x"])).holds());
        assert!(!compare(&e, &csv(&["1,2.5,1.0"])).holds());
        assert!(compare(&e, &e).identical());
    }

    /// The report's headers (fig-5-01, table-5-1, table-val-2, fig-val-02): the thesis's
    /// own parameter values are transcribed, a power or a curve computed at them is not.
    #[test]
    fn a_number_computed_at_the_thesis_values_is_a_computed_number() {
        let head = "K_sv1 (N/m),thesis GA (displacement),thesis,\"thesis GA optimum, displacement (W)\",thesis values (-)\n";
        let e = format!("{head}1,5867.675,16710.0,1.01186172931802595,1.0238387833311373\n");
        let moved = |col: usize| {
            let mut cells: Vec<String> = fields(e.lines().nth(1).unwrap());
            cells[col] = format!("{}", cells[col].parse::<f64>().unwrap() * (1.0 + 1e-14));
            format!("{head}{}\n", cells.join(","))
        };
        assert!(!compare(&e, &moved(1)).holds(), "the GA's printed value");
        assert!(!compare(&e, &moved(2)).holds(), "the thesis's parameter");
        assert!(compare(&e, &moved(3)).holds(), "power at the GA optimum");
        assert!(
            compare(&e, &moved(4)).holds(),
            "a curve at the thesis values"
        );
    }

    #[test]
    fn zero_is_compared_absolutely() {
        let e = csv(&["1,2.5,0,x"]);
        assert!(compare(&e, &csv(&["1,2.5,1e-16,x"])).holds());
        assert!(!compare(&e, &csv(&["1,2.5,1e-14,x"])).holds());
    }
}
