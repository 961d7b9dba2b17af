//! Checks and sample charts shared by the modules' tests.

use crate::*;

/// Parse-free well-formedness check: tags balance, attributes are quoted,
/// no stray `<` or `&`, and no NaN/inf leaked into the output.
pub(crate) fn assert_well_formed(svg: &str) {
    assert!(
        svg.starts_with("<svg xmlns=\"http://www.w3.org/2000/svg\""),
        "root: {}",
        &svg[..80.min(svg.len())]
    );
    assert!(svg.contains("viewBox=\"0 0 "));
    assert!(svg.contains(" width=\"") && svg.contains(" height=\""));
    let mut stack: Vec<String> = Vec::new();
    let mut rest = svg;
    while let Some(start) = rest.find('<') {
        let text = &rest[..start];
        assert!(!text.contains('>'), "stray '>' in text {text:?}");
        check_entities(text);
        let after = &rest[start + 1..];
        let end = after.find('>').expect("unterminated tag");
        let tag = &after[..end];
        assert!(!tag.contains('<'), "'<' inside tag {tag:?}");
        assert_eq!(
            tag.matches('"').count() % 2,
            0,
            "unbalanced quotes in {tag:?}"
        );
        if let Some(name) = tag.strip_prefix('/') {
            let open = stack
                .pop()
                .unwrap_or_else(|| panic!("closing </{name}> with nothing open"));
            assert_eq!(open, name.trim(), "mismatched tags");
        } else if !tag.ends_with('/') {
            let name = tag
                .split_whitespace()
                .next()
                .expect("empty tag")
                .to_string();
            stack.push(name);
        }
        check_entities(tag);
        rest = &after[end + 1..];
    }
    assert!(stack.is_empty(), "unclosed tags: {stack:?}");
    for bad in ["NaN", "inf\"", "=\"inf", "-inf"] {
        assert!(!svg.contains(bad), "output contains {bad}");
    }
}

pub(crate) fn check_entities(s: &str) {
    for (i, _) in s.match_indices('&') {
        let tail = &s[i..];
        assert!(
            ["&amp;", "&lt;", "&gt;", "&quot;", "&apos;"]
                .iter()
                .any(|e| tail.starts_with(e)),
            "bare '&' in {s:?}"
        );
    }
}

pub(crate) fn transmissibility(f: f64, fn_: f64, zeta: f64) -> f64 {
    let r = f / fn_;
    ((1.0 + (2.0 * zeta * r).powi(2)) / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2))).sqrt()
}

pub(crate) fn sample_line_chart() -> LineChart {
    let f: Vec<f64> = (0..200)
        .map(|i| 0.5 * 10f64.powf(i as f64 * (80f64 / 0.5).log10() / 199.0))
        .collect();
    let series = [
        ("Seat A <foam>", 4.0, 0.25),
        ("Seat B & spring", 3.0, 0.4),
        ("Seat C", 5.5, 0.15),
    ]
    .iter()
    .map(|&(n, fn_, z)| {
        Series::new(
            n,
            f.clone(),
            f.iter().map(|&x| transmissibility(x, fn_, z)).collect(),
        )
    })
    .collect();
    LineChart {
        title: "Seat transmissibility".into(),
        x_label: "Frequency (Hz)".into(),
        y_label: "Transmissibility |T| (–)".into(),
        x_scale: Scale::Log,
        y_scale: Scale::Log,
        x_range: None,
        y_range: None,
        series,
    }
}
