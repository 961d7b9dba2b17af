//! Interfaces: named places where parts meet (`floor`, a seat pan), each resolved to the
//! body or ground it finally stands for, with its frame angle.

use super::{at, Interface, Loader, PartWork, Result};
use crate::error::Loc;
use std::collections::HashMap;

impl<'r> Loader<'r> {
    /// Every interface the parts provide, plus `floor` = ground unless provided.
    pub(super) fn interfaces(
        &self,
        parts: &[PartWork],
        body_ix: &HashMap<String, usize>,
        bases: &HashMap<String, usize>,
        mid: usize,
    ) -> Result<HashMap<String, Interface>> {
        let mut interfaces: HashMap<String, Interface> = HashMap::new();
        for part in parts {
            for (name, d) in &part.decl.interfaces.0 {
                let n = name.as_str();
                if n == "ground" || n == "world" {
                    return self.err(
                        name.span(),
                        format!("`{n}` is reserved and cannot name an interface"),
                    );
                }
                if body_ix.contains_key(n) {
                    return self.err(
                        name.span(),
                        format!("interface `{n}` has the name of a body"),
                    );
                }
                if interfaces.contains_key(n) {
                    return self.err(
                        name.span(),
                        format!("interface `{n}` is provided by two parts"),
                    );
                }
                let angle = match &d.angle_deg {
                    Some(a) => self.angle(a, &part.vars)?,
                    None => 0.0,
                };
                interfaces.insert(
                    n.to_string(),
                    Interface {
                        target: d.body.as_str().to_string(),
                        target_loc: self.loc(d.body.span()),
                        angle,
                    },
                );
            }
        }
        // `floor` is the ground unless a part (a vehicle) provides it.
        interfaces
            .entry("floor".to_string())
            .or_insert_with(|| Interface {
                target: "ground".into(),
                target_loc: Loc {
                    file: self.files[mid].clone(),
                    line: 0,
                    column: 0,
                },
                angle: 0.0,
            });
        // An interface names a body, the ground, or another interface (e.g. a seat frame
        // bolted to `floor`).
        let names: Vec<String> = interfaces.keys().cloned().collect();
        for name in names {
            let mut t = interfaces[&name].target.clone();
            let loc = interfaces[&name].target_loc.clone();
            let mut seen = vec![name.clone()];
            while t != "ground" && !body_ix.contains_key(&t) && !bases.contains_key(&t) {
                match interfaces.get(&t) {
                    Some(_) if seen.contains(&t) => {
                        seen.push(t.clone());
                        return Err(at(
                            &loc,
                            format!("interfaces form a cycle: {}", seen.join(" → ")),
                        ));
                    }
                    Some(next) => {
                        seen.push(t.clone());
                        t = next.target.clone();
                    }
                    None => {
                        return Err(at(
                            &loc,
                            format!("unknown body or interface `{t}` for interface `{name}`"),
                        ))
                    }
                }
            }
            interfaces.get_mut(&name).unwrap().target = t;
        }
        Ok(interfaces)
    }
}
