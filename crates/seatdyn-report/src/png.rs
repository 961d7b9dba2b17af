//! SVG → PNG rasterisation with `resvg`, using embedded DejaVu Sans fonts.
//!
//! No system fonts are consulted: the regular and bold DejaVu Sans faces from
//! the `dejavu` crate (Bitstream Vera / DejaVu licence, permissive) are
//! compiled in, so output is identical on every machine, with or without
//! fontconfig. Every font family an SVG asks for resolves to DejaVu Sans.
//!
//! Required dependencies (default features off: no system fonts, no
//! memory-mapped fonts, no svgz, no embedded raster images):
//!
//! ```toml
//! resvg = { version = "0.50.0", default-features = false, features = ["text"] }
//! dejavu = "2.37.0"
//! ```

use std::sync::{Arc, OnceLock};

use resvg::tiny_skia;
use resvg::usvg;
use resvg::usvg::fontdb;

/// Largest PNG side, in pixels, that [`svg_to_png`] will produce.
pub const MAX_PNG_SIDE: u32 = 16_384;

/// Why an SVG could not be rasterised (the message names the cause).
#[derive(Debug, Clone, PartialEq)]
pub struct PngError(pub String);

impl std::fmt::Display for PngError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PngError {}

/// The font database: DejaVu Sans regular and bold, shared (not copied) from
/// the binary, with every generic family mapped to DejaVu Sans so any
/// `font-family` an SVG asks for resolves to it.
fn fonts() -> Arc<fontdb::Database> {
    static DB: OnceLock<Arc<fontdb::Database>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = fontdb::Database::new();
        db.load_font_source(fontdb::Source::Binary(Arc::new(dejavu::sans::regular())));
        db.load_font_source(fontdb::Source::Binary(Arc::new(dejavu::sans::bold())));
        db.set_serif_family("DejaVu Sans");
        db.set_sans_serif_family("DejaVu Sans");
        db.set_monospace_family("DejaVu Sans");
        db.set_cursive_family("DejaVu Sans");
        db.set_fantasy_family("DejaVu Sans");
        Arc::new(db)
    })
    .clone()
}

/// Rasterises an SVG document to PNG bytes at `scale` × its own size (e.g.
/// 2.0 for a crisp figure in a report). The image is composited on white.
///
/// Errors: unparsable SVG, a non-positive or non-finite `scale`, or an image
/// larger than [`MAX_PNG_SIDE`] on either side.
pub fn svg_to_png(svg: &str, scale: f32) -> Result<Vec<u8>, PngError> {
    if !(scale.is_finite() && scale > 0.0) {
        return Err(PngError(format!("invalid scale {scale}")));
    }
    let opt = usvg::Options {
        font_family: "DejaVu Sans".to_string(),
        fontdb: fonts(),
        ..usvg::Options::default()
    };
    let tree =
        usvg::Tree::from_str(svg, &opt).map_err(|e| PngError(format!("SVG parse error: {e}")))?;

    let size = tree.size();
    let w = (size.width() * scale).ceil();
    let h = (size.height() * scale).ceil();
    if !(w >= 1.0 && h >= 1.0 && w <= MAX_PNG_SIDE as f32 && h <= MAX_PNG_SIDE as f32) {
        return Err(PngError(format!(
            "PNG size {w}×{h} px is outside 1..={MAX_PNG_SIDE}"
        )));
    }
    let mut pixmap = tiny_skia::Pixmap::new(w as u32, h as u32)
        .ok_or_else(|| PngError(format!("cannot allocate a {w}×{h} pixmap")))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| PngError(format!("PNG encoding failed: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;

    const SVG: &str = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"120\" height=\"40\" viewBox=\"0 0 120 40\">\
        <rect width=\"120\" height=\"40\" fill=\"#fff\"/>\
        <text x=\"10\" y=\"28\" font-size=\"20\" font-family=\"DejaVu Sans, Arial, sans-serif\">Hz 10⁻³</text></svg>";

    fn png_size(png: &[u8]) -> (u32, u32) {
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
        let w = u32::from_be_bytes(png[16..20].try_into().unwrap());
        let h = u32::from_be_bytes(png[20..24].try_into().unwrap());
        (w, h)
    }

    #[test]
    fn renders_text_at_scale() {
        let png = svg_to_png(SVG, 2.0).unwrap();
        assert_eq!(png_size(&png), (240, 80));
        // Text must have produced dark pixels: the PNG of a blank image is
        // much smaller than one with glyphs, so compare against a text-free one.
        let blank = svg_to_png(&SVG.replace("Hz 10⁻³", ""), 2.0).unwrap();
        assert!(
            png.len() > blank.len() + 200,
            "text was not rendered ({} vs {} bytes)",
            png.len(),
            blank.len()
        );
    }

    #[test]
    fn rejects_bad_input() {
        assert!(svg_to_png("not svg", 1.0).is_err());
        assert!(svg_to_png(SVG, 0.0).is_err());
        assert!(svg_to_png(SVG, f32::NAN).is_err());
        assert!(svg_to_png(SVG, 1000.0).is_err());
    }
}
