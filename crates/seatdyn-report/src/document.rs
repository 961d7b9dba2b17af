//! The report's content as data: figures (SVG + the CSV behind them) and tables (header,
//! rows, note), with their CSV and HTML forms, and the formatting rules the tables share.

use seatdyn_chart::Series;
use std::fmt::Write as _;

/// One figure: its chart, the CSV behind it and its caption in the thesis's numbering.
pub struct Figure {
    pub id: String,
    pub caption: String,
    pub svg: String,
    pub csv: String,
}

/// One table, kept as cells so that CSV and HTML show the same strings.
pub struct Table {
    pub id: String,
    pub caption: String,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
    pub note: String,
}

impl Table {
    /// The table for reading: long computed numbers rounded to [`READING_DIGITS`]
    /// significant digits (the CSV keeps every digit), transcribed thesis values as printed,
    /// text cells left-aligned and numbers right-aligned, backticked names as code.
    pub fn html(&self) -> String {
        // The caption stands above the scrolling box, so a wide table never clips it.
        let mut s = format!(
            "<p class=\"caption\">{}</p><div class=\"scroll\"><table id=\"{}\"><thead><tr>",
            prose(&self.caption),
            self.id
        );
        let text_col: Vec<bool> = (0..self.header.len())
            .map(|j| {
                self.rows
                    .iter()
                    .filter_map(|r| r.get(j))
                    .any(|c| !is_numeric_cell(c))
            })
            .collect();
        for (j, h) in self.header.iter().enumerate() {
            let class = if text_col[j] { " class=\"t\"" } else { "" };
            let _ = write!(s, "<th{class}>{}</th>", prose(h));
        }
        s.push_str("</tr></thead><tbody>");
        for r in &self.rows {
            s.push_str("<tr>");
            for (j, c) in r.iter().enumerate() {
                let printed = self.header.get(j).is_some_and(|h| transcribed(h));
                let shown = if printed { c.clone() } else { reading(c) };
                let class = if is_numeric_cell(c) {
                    ""
                } else {
                    " class=\"t\""
                };
                let _ = write!(s, "<td{class}>{}</td>", esc(&shown));
            }
            s.push_str("</tr>");
        }
        s.push_str("</tbody></table></div>");
        if !self.note.is_empty() {
            let _ = write!(s, "<p class=\"note\">{}</p>", prose(&self.note));
        }
        s
    }

    pub fn csv(&self) -> String {
        let mut s = self
            .header
            .iter()
            .map(|h| csv_field(h))
            .collect::<Vec<_>>()
            .join(",");
        s.push('\n');
        for r in &self.rows {
            s.push_str(&r.iter().map(|c| csv_field(c)).collect::<Vec<_>>().join(","));
            s.push('\n');
        }
        s
    }
}

/// Significant digits a long computed number is shown with in the HTML tables.
pub const READING_DIGITS: usize = 4;

/// Whether a column holds values transcribed from the thesis, shown as printed here and
/// held to the letter against the reviewed fixtures (`seatdyn_suite::fixture_diff`): its
/// header says `printed`, or it is a column of the thesis's own parameter values (`thesis`,
/// `thesis GA (…)`). A number computed *at* the thesis's values — `thesis GA optimum, …`,
/// `thesis values (-)`, `thesis_ga_w`, `Thesis 14-DOF …` — is seatdyn's, rounded for reading
/// and held within the computed tolerance like any other.
pub fn transcribed(header: &str) -> bool {
    let h = header.trim().to_ascii_lowercase();
    h.contains("printed") || h == "thesis" || h.starts_with("thesis ga (")
}

/// A cell that reads as a number (with an optional trailing unit or `%`): right-aligned.
fn is_numeric_cell(c: &str) -> bool {
    let head = c.split_whitespace().next().unwrap_or("");
    !head.is_empty() && head.trim_start_matches(['+', '-']).parse::<f64>().is_ok()
}

/// A cell for reading: a plain number printed with more than six significant digits (a
/// raw computed float) is rounded to [`READING_DIGITS`]; a rounded negative zero loses its
/// sign; anything else is shown as it is.
pub fn reading(cell: &str) -> String {
    let Ok(x) = cell.trim().parse::<f64>() else {
        return strip_negative_zero(cell);
    };
    let digits = cell
        .trim()
        .split(['e', 'E'])
        .next()
        .unwrap_or("")
        .chars()
        .filter(char::is_ascii_digit)
        .collect::<String>();
    let significant = digits.trim_start_matches('0').len();
    if significant <= 6 || !x.is_finite() || x == 0.0 {
        return strip_negative_zero(cell);
    }
    significant_digits(x, READING_DIGITS)
}

/// `x` with `digits` significant digits, in plain notation from 1e-4 to 1e6, else
/// scientific.
pub fn significant_digits(x: f64, digits: usize) -> String {
    let mag = x.abs().log10().floor() as i32;
    if !(-4..6).contains(&mag) {
        return format!("{:.*e}", digits.saturating_sub(1), x);
    }
    let decimals = (digits as i32 - 1 - mag).max(0) as usize;
    strip_negative_zero(&format!("{x:.decimals$}"))
}

/// `-0`, `-0.0`, `-0 %`, … (a negative number that rounded to zero) without the sign.
fn strip_negative_zero(s: &str) -> String {
    match s.strip_prefix('-') {
        Some(rest)
            if rest
                .split_whitespace()
                .next()
                .is_some_and(|n| n.parse::<f64>() == Ok(0.0)) =>
        {
            rest.to_string()
        }
        _ => s.to_string(),
    }
}

/// A percentage with a sign, `decimals` after the point; a change that rounds to zero is
/// `0 %`, never `-0 %` or `+0 %`.
pub fn signed_percent(x: f64, decimals: usize) -> String {
    let s = format!("{x:+.decimals$}");
    let zero = s[1..].parse::<f64>() == Ok(0.0);
    if zero {
        format!("{} %", &s[1..])
    } else {
        format!("{s} %")
    }
}

/// Caption or note text as HTML: escaped, with `backticked` names set as code (the captions
/// are written once for the HTML and the docs, in the docs' markdown).
pub fn prose(s: &str) -> String {
    code_spans(&esc(s))
}

/// HTML with `backticked` names set as `<code>`; an unpaired backtick stays as it is.
pub fn code_spans(html: &str) -> String {
    if html.matches('`').count() % 2 == 1 {
        return html.to_string();
    }
    let mut out = String::with_capacity(html.len());
    for (i, part) in html.split('`').enumerate() {
        if i % 2 == 1 {
            let _ = write!(out, "<code>{part}</code>");
        } else {
            out.push_str(part);
        }
    }
    out
}

/// What the DOF names of a model mean, for a table that names DOFs: each body's DOFs
/// (`x1, z1, th1: pelvis`), then what x, z and th are.
pub fn dof_legend(d: &seatdyn_core::ModelDescription) -> String {
    let mut bodies: Vec<(&str, Vec<&str>)> = Vec::new();
    for dof in &d.dofs {
        match bodies.iter_mut().find(|(b, _)| *b == dof.body) {
            Some((_, names)) => names.push(&dof.name),
            None => bodies.push((&dof.body, vec![&dof.name])),
        }
    }
    let list: Vec<String> = bodies
        .iter()
        .map(|(b, names)| format!("{}: {}", names.join(", "), b.replace('_', " ")))
        .collect();
    format!(
        "DOFs ({}): {}. x is fore-aft and z vertical displacement of the body's centre of \
         gravity (m), th its pitch rotation (rad).",
        d.name,
        list.join("; ")
    )
}

/// CSV text in plain ASCII, so that a spreadsheet reads it right without a byte-order mark:
/// the symbols the report uses are spelled out (`m/s²` → `m/s^2`, `21°` → `21 deg`, `(°)` → `(deg)`,
/// `∂P/∂ln x` → `dP/dln x`, `ζ` → `zeta`); anything else non-ASCII becomes `?`.
pub fn ascii(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            c if c.is_ascii() => out.push(c),
            '²' => out.push_str("^2"),
            '³' => out.push_str("^3"),
            '°' if out.ends_with(|p: char| p.is_ascii_digit()) => out.push_str(" deg"),
            '°' => out.push_str("deg"),
            '∂' => out.push('d'),
            'ζ' => out.push_str("zeta"),
            'ω' => out.push('w'),
            'λ' => out.push_str("lambda"),
            'φ' => out.push_str("phi"),
            'θ' => out.push_str("theta"),
            'Δ' => out.push_str("delta"),
            '½' => out.push_str("1/2"),
            '·' | '×' => out.push('*'),
            '–' | '—' | '−' => out.push('-'),
            '…' => out.push_str("..."),
            '≤' => out.push_str("<="),
            '≥' => out.push_str(">="),
            '‘' | '’' => out.push('\''),
            '“' | '”' => out.push('"'),
            _ => out.push('?'),
        }
    }
    out
}

/// A CSV field, quoted only when it must be.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// HTML escaping for text and attribute values.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// CSV of series sharing one x column (the first series' x values; a shorter series gets NaN).
///
/// `x_header` names the x column with its unit (`f_hz`); every y column is headed by its
/// series' name and `y_unit` (`Case 1 (hard seat) (W)`; `-` for a ratio), so a CSV read on
/// its own says what its numbers are. Series that share their x values share one x column;
/// otherwise each series gets its own x column beside its y column (`<name>: <x_header>`),
/// so no y value is ever written against another series' x.
pub fn series_csv(x_header: &str, y_unit: &str, series: &[Series]) -> String {
    let shared = series.iter().all(|se| se.x == series[0].x);
    let mut s = String::new();
    for (k, se) in series.iter().enumerate() {
        if k == 0 && shared {
            s.push_str(x_header);
        } else if !shared {
            if k > 0 {
                s.push(',');
            }
            s.push_str(&csv_field(&format!("{}: {x_header}", se.name)));
        }
        s.push(',');
        s.push_str(&csv_field(&format!("{} ({y_unit})", se.name)));
    }
    s.push('\n');
    let n = series.iter().map(|se| se.x.len()).max().unwrap_or(0);
    for i in 0..n {
        for (k, se) in series.iter().enumerate() {
            if !shared || k == 0 {
                if k > 0 {
                    s.push(',');
                }
                let x = if shared { &series[0].x } else { &se.x };
                if let Some(x) = x.get(i) {
                    let _ = write!(s, "{x}");
                }
            }
            s.push(',');
            if let Some(y) = se.y.get(i) {
                let _ = write!(s, "{y}");
            }
        }
        s.push('\n');
    }
    s
}

/// A parameter's name with its SI unit (`K_sh1 (N/m)`), for a header or a row label.
pub fn param_label(d: &seatdyn_core::ModelDescription, name: &str) -> String {
    match d.params.iter().find(|p| p.name == name) {
        Some(p) => format!("{name} ({})", p.role.si_unit()),
        None => name.to_string(),
    }
}

/// A thesis value with exactly the digits the thesis prints (shortest round-trip form of
/// the transcribed number), so rounding never alters a quoted value.
pub fn as_printed(x: f64) -> String {
    format!("{x}")
}

/// Fixed decimals, so a column lines up.
pub fn fx(x: f64, decimals: usize) -> String {
    format!("{x:.decimals$}")
}

/// First letter upper case ("weighted" → "Weighted").
pub fn cap(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

/// Standalone SVGs concatenated in `many`, one above the other, as one standalone SVG (the
/// thesis's two-panel figures).
pub fn stack_svgs(many: &str) -> String {
    let parts: Vec<&str> = many
        .split("<svg")
        .filter(|s| !s.trim().is_empty())
        .collect();
    let mut body = String::new();
    let mut y = 0;
    let mut width = 0;
    for p in &parts {
        let full = format!("<svg{p}");
        let h = attr(&full, "height").unwrap_or(420);
        width = width.max(attr(&full, "width").unwrap_or(760));
        let inner = full.replacen("<svg", &format!("<svg y=\"{y}\""), 1);
        body.push_str(&inner);
        y += h;
    }
    format!("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{y}\" viewBox=\"0 0 {width} {y}\">{body}</svg>")
}

/// A numeric attribute of an SVG's root element (`px` allowed).
fn attr(svg: &str, name: &str) -> Option<u32> {
    let head = &svg[..svg.find('>')?];
    let key = format!(" {name}=\"");
    let i = head.find(&key)? + key.len();
    let rest = &head[i..];
    rest[..rest.find('"')?].trim_end_matches("px").parse().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_quotes_only_when_needed() {
        assert_eq!(csv_field("Case 1"), "Case 1");
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
    }

    #[test]
    fn long_computed_numbers_are_rounded_for_reading_only() {
        assert_eq!(reading("58.99595001278165"), "59.00");
        assert_eq!(reading("0.000123456789"), "0.0001235");
        assert_eq!(reading("118.00000000000001"), "118.0");
        assert_eq!(reading("3652.6"), "3652.6");
        assert_eq!(reading("-0 %"), "0 %");
        assert_eq!(reading("-0.00"), "0.00");
        assert_eq!(reading("Case 1"), "Case 1");
        assert_eq!(reading("1234567.891"), "1.235e6");
        let t = Table {
            id: "t".into(),
            caption: "a `code` caption".into(),
            // The thesis's own value as printed; seatdyn's number at it, rounded.
            header: vec!["name".into(), "thesis".into(), "thesis values (W)".into()],
            rows: vec![vec!["x".into(), "3304.444123".into(), "3304.444123".into()]],
            note: String::new(),
        };
        let h = t.html();
        assert!(h.contains("<td>3304.444123</td><td>3304</td>"), "{h}");
        assert!(h.contains("<code>code</code>") && !h.contains('`'), "{h}");
        assert!(h.contains("<td class=\"t\">x</td>"), "{h}");
        assert!(t.csv().contains("3304.444123,3304.444123"));
    }

    #[test]
    fn signed_percent_has_no_signed_zero() {
        assert_eq!(signed_percent(-0.3, 0), "0 %");
        assert_eq!(signed_percent(0.04, 1), "0.0 %");
        assert_eq!(signed_percent(-2.6, 0), "-3 %");
        assert_eq!(signed_percent(12.0, 1), "+12.0 %");
    }

    #[test]
    fn stacked_svg_is_as_tall_as_its_panels() {
        let one = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760\" height=\"420\"></svg>";
        let s = stack_svgs(&format!("{one}{one}"));
        assert!(
            s.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760\" height=\"840\"")
        );
        assert!(s.contains("<svg y=\"420\""));
    }

    #[test]
    fn series_csv_puts_units_in_headers_and_never_mixes_x_columns() {
        let a = Series::new("a", vec![1.0, 2.0], vec![10.0, 20.0]);
        let b = Series::new("b", vec![1.0, 2.0], vec![30.0, 40.0]);
        assert_eq!(
            series_csv("f_hz", "W", &[a.clone(), b]),
            "f_hz,a (W),b (W)\n1,10,30\n2,20,40\n"
        );
        // Another x grid: each series keeps its own x column, and a shorter one ends early.
        let c = Series::new("c", vec![5.0], vec![50.0]);
        assert_eq!(
            series_csv("use (-)", "W", &[a, c]),
            "a: use (-),a (W),c: use (-),c (W)\n1,10,5,50\n2,20,,\n"
        );
    }
}
