//! Reading: one file's text through the `read` callback, a byte-order mark dropped, YAML
//! parsed with positions and decoded into the declarations of `decl`, every failure
//! turned into a `file:line:column` error.

use super::{Loader, Result};
use crate::decl::ModelFile;
use crate::error::SpecError;
use marked_yaml::{LoaderOptions, Node};
use std::path::{Component, Path, PathBuf};

/// Lexically normalise `a/b/../c` to `a/c` so error messages name files readably.
fn normalise(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            // `..` cancels a name before it, not another `..` (`../../x` stays as written).
            Component::ParentDir => {
                let last_is_name =
                    matches!(out.components().next_back(), Some(Component::Normal(_)));
                if !(last_is_name && out.pop()) {
                    out.push("..");
                }
            }
            Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    if out.as_os_str().is_empty() {
        out.push(".");
    }
    out
}

impl<'r> Loader<'r> {
    /// The model file itself: it must be a model (not a part) and list at least one part.
    pub(super) fn read_model(&mut self, path: &Path) -> Result<(usize, ModelFile)> {
        let (mid, node) = self.parse(path)?;
        let top = node.as_mapping().expect("top level is a mapping");
        if top.get_node("model").is_none() {
            let what = if top.get_node("part").is_some() {
                "this is a part file; load a model file that lists it under `parts:`"
            } else {
                "not a seatdyn model: the top level needs a `model:` key"
            };
            return Err(SpecError {
                file: self.files[mid].clone(),
                position: Some((1, 1)),
                message: what.into(),
            });
        }
        let mf: ModelFile = self.decode(mid, &node)?;
        if mf.parts.is_empty() {
            return self.err(mf.model.span(), "the model lists no parts");
        }
        Ok((mid, mf))
    }

    /// Read and parse one YAML file into nodes, registering it as a source.
    pub(super) fn parse(&mut self, path: &Path) -> Result<(usize, Node)> {
        let shown = normalise(path).display().to_string();
        let text = (self.read)(path)
            .map_err(|e| SpecError::in_file(&shown, format!("cannot read file: {e}")))?;
        // A UTF-8 byte-order mark (some Windows editors write one) is not part of the YAML.
        let text = text
            .strip_prefix('\u{feff}')
            .map_or(text.clone(), str::to_string);
        if let Some(e) = not_one_document(&shown, &text) {
            return Err(e);
        }
        let id = self.files.len();
        self.files.push(shown.clone());
        self.texts.push(text.clone());
        let opts = LoaderOptions::default()
            .error_on_duplicate_keys(true)
            .toplevel_mapping();
        let node = marked_yaml::parse_yaml_with_options(id, text, opts).map_err(|e| {
            use marked_yaml::LoadError::*;
            let full = e.to_string();
            let marker = match &e {
                TopLevelMustBeMapping(m)
                | TopLevelMustBeSequence(m)
                | UnexpectedAnchor(m)
                | MappingKeyMustBeScalar(m)
                | UnexpectedTag(m)
                | ScanError(m, _) => Some(*m),
                DuplicateKey(inner) => inner.key.span().start().copied(),
            };
            let msg = match &e {
                DuplicateKey(inner) => format!("duplicate key `{}`", inner.key.as_str()),
                _ => full
                    .split_once(": ")
                    .map(|(_, r)| r.to_string())
                    .unwrap_or(full.clone()),
            };
            match marker {
                Some(m) => SpecError {
                    file: shown.clone(),
                    position: Some((m.line(), m.column())),
                    message: format!("YAML syntax error: {msg}"),
                },
                None => SpecError::in_file(&shown, format!("YAML syntax error: {msg}")),
            }
        })?;
        Ok((id, node))
    }

    /// Decode a parsed file into its declaration, locating schema errors in the text.
    pub(super) fn decode<T: serde::de::DeserializeOwned>(
        &self,
        file: usize,
        node: &Node,
    ) -> Result<T> {
        // Decoded without path tracking first: `from_node`'s `serde_path_to_error` wrapper
        // records every key and index on the way down (clones of its path per node), three
        // quarters of a 600-DOF spec's decode (22 of 28 ms). Only a file that fails is
        // decoded again with it, for the path its message names; the two decodes accept
        // the same documents (the wrapper only observes).
        let plain = marked_yaml::spanned_serde::NodeDeserializer::new(node);
        if let Ok(v) = T::deserialize(plain) {
            return Ok(v);
        }
        marked_yaml::from_node::<T>(node).map_err(|e| {
            let msg = crate::schema::describe(&e.to_string(), e.path());
            // An unknown key is found by name (the mark points at its mapping).
            let mark = match locate_key(&self.texts[file], &msg) {
                Some(_) => None,
                None => e.start_mark(),
            };
            match mark {
                Some(m) => SpecError {
                    file: self.files[m.source()].clone(),
                    position: Some((m.line(), m.column())),
                    message: msg,
                },
                None => match locate_key(&self.texts[file], &msg) {
                    // marked-yaml reports unknown fields without a position; find the key.
                    Some((l, c)) => SpecError {
                        file: self.files[file].clone(),
                        position: Some((l, c)),
                        message: msg,
                    },
                    None => SpecError::in_file(&self.files[file], msg),
                },
            }
        })
    }
}

/// Position of the key named in an "Unknown field `x`" message: the first `x:` that
/// stands as a mapping key (after indentation, `{`, `,` or `- `).
fn locate_key(text: &str, msg: &str) -> Option<(usize, usize)> {
    let rest = msg.strip_prefix("Unknown field `")?;
    let key = &rest[..rest.find('`')?];
    if key.is_empty() {
        return None;
    }
    for (ln, line) in text.lines().enumerate() {
        let mut from = 0;
        while let Some(i) = line[from..].find(key) {
            let j = from + i;
            let before = line[..j].trim_end();
            let after = &line[j + key.len()..];
            let key_start = before.is_empty()
                || before.ends_with('{')
                || before.ends_with(',')
                || before.ends_with('-');
            if key_start && after.trim_start().starts_with(':') {
                return Some((ln + 1, line[..j].chars().count() + 1));
            }
            from = j + key.len();
        }
    }
    None
}

/// A NUL character (a binary or damaged file; it was reported as a missing key) or a
/// second YAML document (silently ignored before) is refused at its line and column.
fn not_one_document(shown: &str, text: &str) -> Option<SpecError> {
    let mut content = false;
    for (i, line) in text.lines().enumerate() {
        if let Some(c) = line.find('\0') {
            return Some(SpecError {
                file: shown.to_string(),
                position: Some((i + 1, line[..c].chars().count() + 1)),
                message: "a NUL character is not text: the file is binary or damaged".into(),
            });
        }
        let marker = line == "---" || line.starts_with("--- ") || line == "...";
        if marker && content {
            return Some(SpecError {
                file: shown.to_string(),
                position: Some((i + 1, 1)),
                message: format!(
                    "`{}` starts a second YAML document, which would be ignored: a spec file \
                     holds one document",
                    line.trim_end()
                ),
            });
        }
        let t = line.trim();
        content |= !(t.is_empty() || t.starts_with('#') || marker);
    }
    None
}
