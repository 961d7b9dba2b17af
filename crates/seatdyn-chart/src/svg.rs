//! The drawing layer: the SVG document writer, style (palette, dashes, markers, sizes), XML
//! escaping, number formatting and text metrics. Knows nothing of axes or data.

use crate::*;
use std::fmt::Write as _;

// ---------------------------------------------------------------------------
// Style
// ---------------------------------------------------------------------------

pub(crate) const TITLE_SIZE: f64 = 16.0;
pub(crate) const LABEL_SIZE: f64 = 13.0;
pub(crate) const TICK_SIZE: f64 = 12.0;
pub(crate) const LEGEND_SIZE: f64 = 12.0;
pub(crate) const VALUE_SIZE: f64 = 11.0;
pub(crate) const TICK_LEN: f64 = 5.0;
pub(crate) const MINOR_TICK_LEN: f64 = 3.0;

/// Okabe-Ito colour-blind-safe palette (yellow left out: unreadable on white).
pub(crate) const COLORS: [&str; 7] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000",
];
/// Dash patterns for stroke-width 2 lines; `None` is solid.
pub(crate) const DASHES: [Option<&str>; 6] = [
    None,
    Some("9,4"),
    Some("2,3"),
    Some("10,3,2,3"),
    Some("5,2"),
    Some("12,3,2,3,2,3"),
];
pub(crate) const N_MARKERS: usize = 7;
pub(crate) const N_HATCHES: usize = 7;

pub(crate) const MAX_SIZE: u32 = 20_000;
pub(crate) const MIN_W: u32 = 160;
pub(crate) const MIN_H: u32 = 120;

// ---------------------------------------------------------------------------
// Small helpers: XML escaping, number output, text metrics
// ---------------------------------------------------------------------------

/// Escapes text for XML content and attribute values; drops characters that
/// XML 1.0 does not allow.
pub fn escape_xml(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' | '\n' | '\r' => out.push(' '),
            c if (c as u32) < 0x20 || c == '\u{FFFE}' || c == '\u{FFFF}' => {}
            c => out.push(c),
        }
    }
    out
}

/// A coordinate as a short decimal (2 decimals, trailing zeros trimmed).
/// Non-finite input (never produced by the layout code) becomes 0.
pub(crate) fn num(v: f64) -> String {
    if !v.is_finite() {
        return "0".to_string();
    }
    let mut s = format!("{:.2}", v);
    if s.contains('.') {
        while s.ends_with('0') {
            s.pop();
        }
        if s.ends_with('.') {
            s.pop();
        }
    }
    if s == "-0" {
        s = "0".to_string();
    }
    s
}

/// Approximate advance width of `s` in DejaVu Sans at `size` px.
pub(crate) fn text_width(s: &str, size: f64) -> f64 {
    let em: f64 = s
        .chars()
        .map(|c| match c {
            'i' | 'j' | 'l' | '.' | ',' | ':' | ';' | '|' | '!' | '\'' | 'I' => 0.30,
            ' ' => 0.32,
            'f' | 't' | 'r' | '(' | ')' | '[' | ']' | '/' | '-' => 0.42,
            'm' | 'w' => 0.93,
            'M' | 'W' => 0.95,
            '0'..='9' => 0.64,
            'A'..='Z' => 0.72,
            'a'..='z' => 0.61,
            '\u{2070}'..='\u{209F}' | '\u{00B2}' | '\u{00B3}' | '\u{00B9}' => 0.42,
            _ => 0.70,
        })
        .sum();
    em * size
}

pub(crate) fn bold_width(s: &str, size: f64) -> f64 {
    text_width(s, size) * 1.1
}

/// Replaces the ASCII hyphen-minus of a number by a typographic minus sign.
pub(crate) fn minus(s: String) -> String {
    if let Some(rest) = s.strip_prefix('-') {
        format!("\u{2212}{rest}")
    } else {
        s
    }
}

pub(crate) fn superscript(n: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut out = String::new();
    if n < 0 {
        out.push('⁻');
    }
    for c in n.unsigned_abs().to_string().chars() {
        out.push(DIGITS[c.to_digit(10).unwrap_or(0) as usize]);
    }
    out
}

/// Rounds away binary noise (3 * 0.1 -> 0.3) by a round trip through 10
/// significant digits.
pub(crate) fn clean(v: f64) -> f64 {
    if !v.is_finite() || v == 0.0 {
        return if v == 0.0 { 0.0 } else { v };
    }
    format!("{:.9e}", v).parse().unwrap_or(v)
}

/// `m×10ⁿ` with up to `sig` significant digits in the mantissa.
pub(crate) fn format_sci(v: f64, sig: usize) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let s = format!("{:.*e}", sig.saturating_sub(1), v);
    let (mant, exp) = s.split_once('e').unwrap_or((&s, "0"));
    let exp: i32 = exp.parse().unwrap_or(0);
    let mut mant = mant.to_string();
    if mant.contains('.') {
        while mant.ends_with('0') {
            mant.pop();
        }
        if mant.ends_with('.') {
            mant.pop();
        }
    }
    let mant = minus(mant);
    if mant == "1" {
        format!("10{}", superscript(exp))
    } else if mant == "\u{2212}1" {
        format!("\u{2212}10{}", superscript(exp))
    } else {
        format!("{mant}×10{}", superscript(exp))
    }
}

/// Formats a value for a bar label: 3 significant digits (integers from 100
/// up), scientific outside 1e-3..1e6.
pub(crate) fn format_value(v: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    let a = v.abs();
    if !(1e-3..1e6).contains(&a) {
        return format_sci(v, 3);
    }
    let s = if a >= 100.0 {
        format!("{:.0}", v)
    } else {
        let decimals = (2 - a.log10().floor() as i32).clamp(0, 6) as usize;
        let mut s = format!("{:.*}", decimals, v);
        if s.contains('.') {
            while s.ends_with('0') {
                s.pop();
            }
            if s.ends_with('.') {
                s.pop();
            }
        }
        s
    };
    minus(s)
}

/// FNV-1a, used to give every chart's `id`s a prefix of its own so that
/// several inlined SVGs do not clash.
pub(crate) struct Fnv(pub(crate) u64);
impl Fnv {
    pub(crate) fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
    pub(crate) fn bytes(&mut self, b: &[u8]) {
        for &x in b {
            self.0 ^= x as u64;
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
    pub(crate) fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
        self.bytes(&[0xff]);
    }
    pub(crate) fn f64(&mut self, v: f64) {
        self.bytes(&v.to_bits().to_le_bytes());
    }
}

// ---------------------------------------------------------------------------
// Ticks and ranges
// ---------------------------------------------------------------------------

/// Largest magnitude accepted on a linear axis (keeps spans finite).

#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) w: f64,
    pub(crate) h: f64,
}

impl Rect {
    pub(crate) fn right(&self) -> f64 {
        self.x + self.w
    }
    pub(crate) fn bottom(&self) -> f64 {
        self.y + self.h
    }
    pub(crate) fn contains(&self, p: (f64, f64)) -> bool {
        p.0 >= self.x && p.0 <= self.right() && p.1 >= self.y && p.1 <= self.bottom()
    }
}

// ---------------------------------------------------------------------------
// SVG writing
// ---------------------------------------------------------------------------

pub(crate) struct Svg {
    pub(crate) out: String,
}

impl Svg {
    pub(crate) fn new(w: f64, h: f64, title: &str) -> Self {
        let mut out = String::with_capacity(16 * 1024);
        let _ = writeln!(
            out,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"{w}\" height=\"{h}\" \
             viewBox=\"0 0 {w} {h}\" font-family=\"{FONT_FAMILY}\">",
            w = num(w),
            h = num(h),
        );
        if !title.is_empty() {
            let _ = writeln!(out, "<title>{}</title>", escape_xml(title));
        }
        let _ = writeln!(
            out,
            "<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>",
            num(w),
            num(h)
        );
        Svg { out }
    }

    pub(crate) fn raw(&mut self, s: &str) {
        self.out.push_str(s);
    }

    pub(crate) fn line(&mut self, x1: f64, y1: f64, x2: f64, y2: f64, stroke: &str, width: f64) {
        let _ = writeln!(
            self.out,
            "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{stroke}\" stroke-width=\"{}\"/>",
            num(x1),
            num(y1),
            num(x2),
            num(y2),
            num(width)
        );
    }

    /// Text with its baseline at `y`; `anchor` is start, middle or end.
    pub(crate) fn text(&mut self, x: f64, y: f64, s: &str, size: f64, anchor: &str, extra: &str) {
        let _ = writeln!(
            self.out,
            "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{anchor}\"{extra}>{}</text>",
            num(x),
            num(y),
            num(size),
            escape_xml(s)
        );
    }

    /// Text rotated by `angle` degrees about its anchor point.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn text_rotated(
        &mut self,
        x: f64,
        y: f64,
        angle: f64,
        s: &str,
        size: f64,
        anchor: &str,
        extra: &str,
    ) {
        let _ = writeln!(
            self.out,
            "<text transform=\"translate({},{}) rotate({})\" x=\"0\" y=\"0\" font-size=\"{}\" \
             text-anchor=\"{anchor}\"{extra}>{}</text>",
            num(x),
            num(y),
            num(angle),
            num(size),
            escape_xml(s)
        );
    }

    pub(crate) fn finish(mut self) -> String {
        self.out.push_str("</svg>\n");
        self.out
    }
}

/// Font size at which `s` fits in `max_w` px (not below 9 px).
pub(crate) fn fit_size(s: &str, size: f64, max_w: f64, bold: bool) -> f64 {
    let w = if bold {
        bold_width(s, size)
    } else {
        text_width(s, size)
    };
    if w <= max_w || w <= 0.0 {
        size
    } else {
        (size * max_w / w).max(9.0)
    }
}

/// The SVG path of marker `kind` (cycling through [`N_MARKERS`] shapes) of radius `r` at
/// (`x`, `y`), and whether it is filled (the crosses are strokes only).
pub(crate) fn marker_path(kind: usize, x: f64, y: f64, r: f64) -> (String, bool) {
    match kind % N_MARKERS {
        0 => (
            format!(
                "M{} {}a{r} {r} 0 1 0 {d} 0a{r} {r} 0 1 0 -{d} 0z",
                num(x - r),
                num(y),
                r = num(r),
                d = num(2.0 * r)
            ),
            true,
        ),
        1 => {
            let s = r * 0.9;
            let (x0, y0, d) = (num(x - s), num(y - s), num(2.0 * s));
            (format!("M{x0} {y0}h{d}v{d}h-{d}z"), true)
        }
        // Triangle up, diamond, triangle down.
        2 => {
            let s = r * 1.15;
            let (w, h) = (s * 0.95, s * 0.7);
            (polygon(&[(x, y - s), (x + w, y + h), (x - w, y + h)]), true)
        }
        3 => {
            let s = r * 1.2;
            (
                polygon(&[(x, y - s), (x + s, y), (x, y + s), (x - s, y)]),
                true,
            )
        }
        4 => {
            let s = r * 1.15;
            let (w, h) = (s * 0.95, s * 0.7);
            (polygon(&[(x, y + s), (x + w, y - h), (x - w, y - h)]), true)
        }
        // Diagonal cross, upright cross.
        5 => {
            let s = r;
            let a = [(x - s, y - s), (x + s, y + s)];
            let b = [(x - s, y + s), (x + s, y - s)];
            (strokes(&[a, b]), false)
        }
        _ => {
            let s = r * 1.2;
            let a = [(x - s, y), (x + s, y)];
            let b = [(x, y - s), (x, y + s)];
            (strokes(&[a, b]), false)
        }
    }
}

/// A closed polygon through `points`: `M x y L x y … z`.
fn polygon(points: &[(f64, f64)]) -> String {
    let mut d = String::new();
    for (i, (x, y)) in points.iter().enumerate() {
        d.push(if i == 0 { 'M' } else { 'L' });
        d.push_str(&format!("{} {}", num(*x), num(*y)));
    }
    d.push('z');
    d
}

/// Open line segments, each `M x y L x y`.
fn strokes(segments: &[[(f64, f64); 2]]) -> String {
    segments
        .iter()
        .map(|[(x0, y0), (x1, y1)]| format!("M{} {}L{} {}", num(*x0), num(*y0), num(*x1), num(*y1)))
        .collect()
}

pub(crate) fn draw_marker(svg: &mut Svg, kind: usize, color: &str, x: f64, y: f64) {
    let (d, filled) = marker_path(kind, x, y, 4.0);
    if filled {
        let _ = writeln!(
            svg.out,
            "<path d=\"{d}\" fill=\"{color}\" stroke=\"#ffffff\" stroke-width=\"0.8\"/>"
        );
    } else {
        let _ = writeln!(
            svg.out,
            "<path d=\"{d}\" fill=\"none\" stroke=\"{color}\" stroke-width=\"2\"/>"
        );
    }
}

pub(crate) fn line_style(i: usize) -> String {
    let color = COLORS[i % COLORS.len()];
    let mut s =
        format!("fill=\"none\" stroke=\"{color}\" stroke-width=\"2\" stroke-linejoin=\"round\"");
    if let Some(d) = DASHES[i % DASHES.len()] {
        let _ = write!(s, " stroke-dasharray=\"{d}\"");
    }
    s
}

pub(crate) fn polyline_d(line: &[(f64, f64)]) -> String {
    let mut d = String::with_capacity(line.len() * 14);
    for (k, p) in line.iter().enumerate() {
        let _ = write!(
            d,
            "{}{} {}",
            if k == 0 { "M" } else { "L" },
            num(p.0),
            num(p.1)
        );
    }
    d
}

pub(crate) fn draw_titles(
    svg: &mut Svg,
    w: f64,
    title: &str,
    x_label: Option<(&str, f64, f64)>,
    y_label: Option<(&str, f64, f64, f64)>,
) {
    if !title.is_empty() {
        let size = fit_size(title, TITLE_SIZE, w - 20.0, true);
        svg.text(
            w / 2.0,
            10.0 + size,
            title,
            size,
            "middle",
            " font-weight=\"bold\"",
        );
    }
    if let Some((label, cx, baseline)) = x_label {
        if !label.is_empty() {
            let size = fit_size(label, LABEL_SIZE, w - 20.0, false);
            svg.text(cx, baseline, label, size, "middle", "");
        }
    }
    if let Some((label, x, cy, max_len)) = y_label {
        if !label.is_empty() {
            let size = fit_size(label, LABEL_SIZE, max_len, false);
            svg.text_rotated(x, cy, -90.0, label, size, "middle", "");
        }
    }
}

pub(crate) fn dims(width: u32, height: u32) -> (f64, f64) {
    (
        width.clamp(MIN_W, MAX_SIZE) as f64,
        height.clamp(MIN_H, MAX_SIZE) as f64,
    )
}

pub(crate) fn title_block(title: &str) -> f64 {
    if title.is_empty() {
        12.0
    } else {
        10.0 + TITLE_SIZE + 14.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::axis::log_label;

    #[test]
    fn formatting() {
        assert_eq!(format_value(1.234), "1.23");
        assert_eq!(format_value(-0.5), "\u{2212}0.5");
        assert_eq!(format_value(123.4), "123");
        assert_eq!(format_value(0.0), "0");
        assert_eq!(format_value(2.5e-5), "2.5×10⁻⁵");
        assert_eq!(format_value(3e7), "3×10⁷");
        assert_eq!(log_label(1e6), "10⁶");
        assert_eq!(log_label(0.5), "0.5");
        assert_eq!(
            escape_xml("a<b>&\"c\"'\u{1}"),
            "a&lt;b&gt;&amp;&quot;c&quot;&apos;"
        );
        assert_eq!(num(-0.001), "0");
        assert_eq!(num(12.5), "12.5");
        assert_eq!(num(f64::NAN), "0");
    }
}
