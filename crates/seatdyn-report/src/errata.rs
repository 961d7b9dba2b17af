//! The thesis errata as a page of the report (`errata.html`), rendered from
//! `docs/thesis-errata.md` — itself generated in part from `tests/fixtures/thesis-errata.yaml`
//! — so that the report carries the reasons it cites instead of pointing outside itself.
//!
//! The Markdown is the project's own and uses a small subset (headings, paragraphs, `-`
//! lists, pipe tables, `code`, **bold**), which this renders; nothing else is needed.

use crate::document::esc;

/// The errata source, embedded at build time (no I/O in this crate).
const ERRATA_MD: &str = include_str!("../../../docs/thesis-errata.md");

/// Inline Markdown: `code` and **bold**, everything else escaped.
fn inline(s: &str) -> String {
    let mut out = String::new();
    for (i, part) in esc(s).split('`').enumerate() {
        if i % 2 == 1 {
            out.push_str(&format!("<code>{part}</code>"));
        } else {
            let mut bold = false;
            for (j, b) in part.split("**").enumerate() {
                if j > 0 {
                    out.push_str(if bold { "</b>" } else { "<b>" });
                    bold = !bold;
                }
                out.push_str(b);
            }
            if bold {
                out.push_str("</b>");
            }
        }
    }
    out
}

fn cells(line: &str) -> Vec<String> {
    line.trim()
        .trim_matches('|')
        .split('|')
        .map(|c| inline(c.trim()))
        .collect()
}

/// Renders the supported Markdown subset to HTML.
pub fn markdown_to_html(md: &str) -> String {
    let mut html = String::new();
    let mut para: Vec<&str> = Vec::new();
    let mut in_list = false;
    let mut in_table = false;
    let flush = |html: &mut String, para: &mut Vec<&str>| {
        if !para.is_empty() {
            html.push_str(&format!("<p>{}</p>", inline(&para.join(" "))));
            para.clear();
        }
    };
    for line in md.lines() {
        let t = line.trim_start();
        let list_item = t.starts_with("- ");
        let continues_list = in_list && !t.is_empty() && line.starts_with("  ");
        if in_list && !list_item && !continues_list {
            html.push_str("</li></ul>");
            in_list = false;
        }
        if in_table && !t.starts_with('|') {
            html.push_str("</tbody></table></div>");
            in_table = false;
        }
        if t.starts_with('#') {
            flush(&mut html, &mut para);
            let level = t.chars().take_while(|c| *c == '#').count().min(4);
            html.push_str(&format!(
                "<h{level}>{}</h{level}>",
                inline(t[level..].trim())
            ));
        } else if t.starts_with('|') {
            flush(&mut html, &mut para);
            if t.contains("---") {
                continue;
            }
            if !in_table {
                html.push_str("<div class=\"scroll\"><table><thead><tr>");
                for c in cells(t) {
                    html.push_str(&format!("<th>{c}</th>"));
                }
                html.push_str("</tr></thead><tbody>");
                in_table = true;
            } else {
                html.push_str("<tr>");
                for c in cells(t) {
                    html.push_str(&format!("<td>{c}</td>"));
                }
                html.push_str("</tr>");
            }
        } else if list_item {
            flush(&mut html, &mut para);
            html.push_str(if in_list { "</li><li>" } else { "<ul><li>" });
            html.push_str(&inline(&t[2..]));
            in_list = true;
        } else if continues_list {
            html.push(' ');
            html.push_str(&inline(t));
        } else if t.is_empty() || t.starts_with("<!--") {
            flush(&mut html, &mut para);
        } else {
            para.push(t);
        }
    }
    flush(&mut html, &mut para);
    if in_list {
        html.push_str("</li></ul>");
    }
    if in_table {
        html.push_str("</tbody></table></div>");
    }
    html
}

/// The errata page.
pub fn page(style: &str) -> String {
    format!(
        "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>seatdyn — thesis errata</title><style>{style}</style></head><body><p><a href=\"index.html\">← back to the report</a></p>{}<p class=\"note\">Rendered from <code>docs/thesis-errata.md</code> by <code>seatdyn report</code>.</p></body></html>",
        markdown_to_html(ERRATA_MD)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn renders_the_subset() {
        let h = markdown_to_html(
            "# T\n\nsome `x` **b**\n- one\n  more\n- two\n\n| a | b |\n|---|---|\n| 1 | 2 |\n",
        );
        assert_eq!(
            h,
            "<h1>T</h1><p>some <code>x</code> <b>b</b></p><ul><li>one more</li><li>two</li></ul><div class=\"scroll\"><table><thead><tr><th>a</th><th>b</th></tr></thead><tbody><tr><td>1</td><td>2</td></tr></tbody></table></div>"
        );
        // The real errata page: every section heading of the document arrives.
        let page = page("");
        for heading in ERRATA_MD.lines().filter(|l| l.starts_with("## ")) {
            assert!(page.contains(&inline(heading[3..].trim())), "{heading}");
        }
    }
}
