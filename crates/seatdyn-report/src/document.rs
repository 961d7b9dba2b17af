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
    pub fn html(&self) -> String {
        let mut s = format!(
            "<div class=\"scroll\"><table id=\"{}\"><caption>{}</caption><thead><tr>",
            self.id,
            esc(&self.caption)
        );
        for h in &self.header {
            let _ = write!(s, "<th>{}</th>", esc(h));
        }
        s.push_str("</tr></thead><tbody>");
        for r in &self.rows {
            s.push_str("<tr>");
            for c in r {
                let _ = write!(s, "<td>{}</td>", esc(c));
            }
            s.push_str("</tr>");
        }
        s.push_str("</tbody></table></div>");
        if !self.note.is_empty() {
            let _ = write!(s, "<p class=\"note\">{}</p>", esc(&self.note));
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

/// CSV text in plain ASCII, so that a spreadsheet reads it right without a byte-order mark:
/// the symbols the report uses are spelled out (`m/s²` → `m/s^2`, `21°` → `21 deg`,
/// `∂P/∂ln x` → `dP/dln x`, `ζ` → `zeta`); anything else non-ASCII becomes `?`.
pub fn ascii(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            c if c.is_ascii() => out.push(c),
            '²' => out.push_str("^2"),
            '³' => out.push_str("^3"),
            '°' => out.push_str(" deg"),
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
pub fn series_csv(x_name: &str, series: &[Series]) -> String {
    let mut s = String::from(x_name);
    for se in series {
        s.push(',');
        s.push_str(&csv_field(&se.name));
    }
    s.push('\n');
    let n = series.first().map_or(0, |x| x.x.len());
    for i in 0..n {
        let _ = write!(s, "{}", series[0].x[i]);
        for se in series {
            let _ = write!(s, ",{}", se.y.get(i).copied().unwrap_or(f64::NAN));
        }
        s.push('\n');
    }
    s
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
    fn stacked_svg_is_as_tall_as_its_panels() {
        let one = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760\" height=\"420\"></svg>";
        let s = stack_svgs(&format!("{one}{one}"));
        assert!(
            s.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760\" height=\"840\"")
        );
        assert!(s.contains("<svg y=\"420\""));
    }
}
