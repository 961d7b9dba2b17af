//! Composition: the part files a model lists (after any extra parts, which come first),
//! each with its length unit, its variables overridden by the model's `set`, its role and
//! the posture the model selects for it.

use super::{at, is_ident, list, namespace, Loader, PartWork, Result};
use crate::decl::*;
use crate::error::SpecError;
use crate::units::{length_factor, LENGTH_UNITS};
use crate::*;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The composed parts, in order, and the posture selected for each (if any).
pub(super) type Composed = (Vec<PartWork>, Vec<Option<S<String>>>);

impl<'r> Loader<'r> {
    /// Parse and decode every part file of `mf` (extra parts first) and apply `set`.
    pub(super) fn compose(&mut self, path: &Path, mf: &ModelFile) -> Result<Composed> {
        let base_dir = path.parent().unwrap_or(Path::new("")).to_path_buf();
        let mut parts: Vec<PartWork> = Vec::new();
        let mut postures: Vec<Option<S<String>>> = Vec::new();
        // Extra parts (e.g. a vehicle below the seat) come first: they carry the floor.
        let refs: Vec<(PathBuf, Option<&PartRef>)> = self
            .extra
            .iter()
            .map(|p| (p.clone(), None))
            .chain(
                mf.parts
                    .iter()
                    .map(|r| (base_dir.join(r.file.as_str()), Some(&**r))),
            )
            .collect();
        for (ppath, pref) in refs {
            let (pid, pnode) = self.parse(&ppath)?;
            let ptop = pnode.as_mapping().expect("mapping");
            if ptop.get_node("part").is_none() {
                let msg = format!("`{}` is not a part file (no `part:` key)", ppath.display());
                return match pref {
                    Some(r) => self.err(r.file.span(), msg),
                    None => Err(SpecError::in_file(self.files[pid].clone(), msg)),
                };
            }
            let mut decl: PartFile = self.decode(pid, &pnode)?;
            if let Some(r) = pref {
                self.namespace(&mut decl, r)?;
            }
            if let Some(edit) = pref.and_then(|r| r.edit.as_ref()) {
                self.apply_edit(&mut decl, edit)?;
            }
            let length = length_factor(decl.length_unit.as_str()).ok_or_else(|| {
                at(
                    &self.loc(decl.length_unit.span()),
                    format!(
                        "unknown length unit `{}` (use one of: {LENGTH_UNITS})",
                        decl.length_unit.as_str()
                    ),
                )
            })?;
            let empty = Ordered::default();
            let set = &pref.map_or(&empty, |r| &r.set).0;
            for (k, _) in set {
                if !decl
                    .variables
                    .0
                    .iter()
                    .any(|(d, _)| d.as_str() == k.as_str())
                {
                    return self.err(
                        k.span(),
                        format!(
                            "part `{}` has no variable `{}` (it declares: {})",
                            decl.part.as_str(),
                            k.as_str(),
                            list(decl.variables.0.iter().map(|(k, _)| k.as_str()))
                        ),
                    );
                }
            }
            // In declaration order: a value (or the model's `set` of it) may use the
            // variables declared before it, so `b: $a + 90` follows a `set` of `a`.
            let mut vars = HashMap::new();
            for (k, v) in &decl.variables.0 {
                if vars.contains_key(k.as_str()) {
                    return self.err(k.span(), format!("duplicate variable `{}`", k.as_str()));
                }
                let given = set.iter().rev().find(|(s, _)| s.as_str() == k.as_str());
                let x = self
                    .number(given.map_or(v, |(_, g)| g), &vars)
                    .map_err(|e| later_variable(e, &decl.variables.0, k.as_str()))?;
                vars.insert(k.as_str().to_string(), x);
            }
            postures.push(pref.and_then(|r| r.posture.clone()));
            let role = match &decl.role {
                None => PartRole::Unassigned,
                Some(r) => PartRole::from_name(r.as_str()).ok_or_else(|| {
                    at(
                        &self.loc(r.span()),
                        format!(
                            "unknown role `{}` (use occupant, seat or vehicle)",
                            r.as_str()
                        ),
                    )
                })?,
            };
            parts.push(PartWork {
                name: decl.part.as_str().to_string(),
                role,
                decl,
                vars,
                length,
            });
        }
        self.connect_targets(mf, &parts)?;
        Ok((parts, postures))
    }

    /// `as:` and `connect:` of a part reference.
    fn namespace(&self, decl: &mut PartFile, r: &PartRef) -> Result<()> {
        if let Some(prefix) = &r.prefix {
            if !is_ident(prefix.as_str()) {
                return self.err(
                    prefix.span(),
                    format!(
                        "`as: {}`: a prefix must be letters, digits and `_`, starting with a letter",
                        prefix.as_str()
                    ),
                );
            }
        }
        self.connect_keys(decl, r)?;
        let connect: Vec<(String, String)> = r
            .connect
            .0
            .iter()
            .map(|(k, v)| (k.as_str().to_string(), v.as_str().to_string()))
            .collect();
        if r.prefix.is_some() || !connect.is_empty() {
            namespace::prefix_part(decl, r.prefix.as_ref().map(|p| p.as_str()), &connect);
        }
        Ok(())
    }
}

impl<'r> Loader<'r> {
    /// Every `connect:` key names a place the part needs but does not define: a typo
    /// (`seat_pann`) used to be accepted and ignored, leaving the part on the default.
    fn connect_keys(&self, decl: &PartFile, r: &PartRef) -> Result<()> {
        if r.connect.0.is_empty() {
            return Ok(());
        }
        let needed = namespace::needed_places(decl);
        for (k, _) in &r.connect.0 {
            let key = k.as_str();
            if needed.iter().any(|n| n == key) {
                continue;
            }
            let part = decl.part.as_str();
            let why = if namespace::defined_places(decl).any(|d| d == key) {
                format!("part `{part}` defines `{key}` itself (`as:` renames what a part defines)")
            } else {
                format!("part `{part}` makes no reference to `{key}`")
            };
            let hint = seatdyn_core::suggest::nearest(key, needed.iter().map(String::as_str))
                .map(|n| format!("; did you mean `{n}`?"))
                .unwrap_or_default();
            return self.err(
                k.span(),
                format!(
                    "`connect: {{{key}: …}}`: {why}; it can attach only the places it needs: \
                     {}{hint}",
                    list(needed.iter().map(String::as_str))
                ),
            );
        }
        Ok(())
    }

    /// Every `connect:` value names a place some part defines (after `as:`), checked once
    /// all parts are composed. An unknown one used to be reported at the part's
    /// reference, in the part file, rather than at the `connect:` in the model file.
    pub(super) fn connect_targets(&self, mf: &ModelFile, parts: &[PartWork]) -> Result<()> {
        let mut places: Vec<&str> = vec!["ground", "floor", "world"];
        for p in parts {
            places.extend(namespace::defined_places(&p.decl));
            places.extend(
                p.decl
                    .inputs
                    .0
                    .iter()
                    .filter_map(|(_, d)| Some(d.ground.as_ref()?.as_str())),
            );
        }
        for r in &mf.parts {
            for (k, v) in &r.connect.0 {
                let head = v.as_str().split_once('.').map_or(v.as_str(), |(h, _)| h);
                if places.contains(&head) {
                    continue;
                }
                let hint = seatdyn_core::suggest::nearest(head, places.iter().copied())
                    .map(|n| format!("; did you mean `{n}`?"))
                    .unwrap_or_default();
                return self.err(
                    v.span(),
                    format!(
                        "`connect: {{{}: {}}}`: no part defines `{head}` (a body, an interface \
                         or a ground of the composed parts, after their `as:` prefixes){hint}",
                        k.as_str(),
                        v.as_str()
                    ),
                );
            }
        }
        Ok(())
    }
}

/// An unknown `$name` that the part declares after `at` is not unknown: it is used before
/// its declaration, which the message now says.
fn later_variable<V>(mut e: SpecError, vars: &[(S<String>, V)], at: &str) -> SpecError {
    let Some(name) = e
        .message
        .split("unknown variable `$")
        .nth(1)
        .and_then(|r| r.split('`').next())
        .map(str::to_string)
    else {
        return e;
    };
    let pos = |n: &str| vars.iter().position(|(k, _)| k.as_str() == n);
    if let (Some(i), Some(j)) = (pos(&name), pos(at)) {
        if i > j {
            e.message = e.message.replace(
                &format!("unknown variable `${name}`"),
                &format!(
                    "variable `${name}` is declared after `{at}`; a variable may use only those \
                     declared before it (move `{name}` up)"
                ),
            );
        }
    }
    e
}
