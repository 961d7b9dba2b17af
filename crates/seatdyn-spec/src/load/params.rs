//! Parameters: every part's declared parameters, named uniquely (also by case, for the
//! generated struct), converted to SI by their unit and checked for sign and range.

use super::{at, is_ident, Loader, PartWork, Result};
use crate::units::{param_unit, PARAM_UNITS};
use crate::*;
use std::collections::HashMap;

/// The resolved parameters in declaration order and their index by name.
pub(super) type Params = (Vec<ResolvedParam>, HashMap<String, usize>);

impl<'r> Loader<'r> {
    /// Every part's parameters, in part then declaration order.
    pub(super) fn params(&self, parts: &[PartWork]) -> Result<Params> {
        let mut params: Vec<ResolvedParam> = Vec::new();
        let mut param_ix: HashMap<String, usize> = HashMap::new();
        let mut field_ix: HashMap<String, String> = HashMap::new();
        for part in parts {
            for (name, d) in &part.decl.parameters.0 {
                let n = name.as_str();
                if !is_ident(n) {
                    return self.err(
                        name.span(),
                        format!("parameter name `{n}` must be letters, digits and `_`, starting with a letter"),
                    );
                }
                if param_ix.contains_key(n) {
                    return self.err(name.span(), format!("duplicate parameter name `{n}`"));
                }
                let field = n.to_ascii_lowercase();
                if let Some(other) = field_ix.get(&field) {
                    return self.err(
                        name.span(),
                        format!("parameter `{n}` differs from `{other}` only by case; generated code needs distinct lower-case names"),
                    );
                }
                let (role, factor) = param_unit(d.unit.as_str()).ok_or_else(|| {
                    at(
                        &self.loc(d.unit.span()),
                        format!(
                            "unknown unit `{}` for parameter `{n}` (use one of: {PARAM_UNITS})",
                            d.unit.as_str()
                        ),
                    )
                })?;
                let Some(v) = &d.value else {
                    return self.err(name.span(), format!("parameter `{n}` has no `value`"));
                };
                let x0 = self.number(v, &part.vars)?;
                let x = x0 * factor;
                // The value as written (an expression abbreviated, with its value).
                let written = match v.as_str().trim().parse::<f64>() {
                    Ok(_) => v.as_str().trim().to_string(),
                    Err(_) => format!("`{}` = {x0}", crate::expr::abbrev(v.as_str().trim())),
                };
                let bad = match role {
                    ParamRole::Mass | ParamRole::Inertia if x <= 0.0 => Some(format!(
                        "{} `{n}` must be positive, got {written}",
                        role.describe(),
                    )),
                    _ if x < 0.0 => Some(format!(
                        "{} `{n}` must not be negative, got {written}",
                        role.describe(),
                    )),
                    // Subnormal (or overflowing once in SI) values break the solver's scaling.
                    _ if !(x == 0.0 || x.is_normal()) => Some(format!(
                        "{} `{n}` = {written} is not a representable value in SI (use 0 or a \
                         number between 2.2e-308 and 1.8e308)",
                        role.describe(),
                    )),
                    _ => None,
                };
                if let Some(msg) = bad {
                    return self.err(v.span(), msg);
                }
                param_ix.insert(n.to_string(), params.len());
                field_ix.insert(field, n.to_string());
                params.push(ResolvedParam {
                    name: n.to_string(),
                    role,
                    value: x,
                    part: part.name.clone(),
                    part_role: part.role,
                    description: d.description.clone().unwrap_or_default(),
                    loc: self.loc(name.span()),
                });
            }
        }
        Ok((params, param_ix))
    }
}
