//! `models`: the built-in models, with what the analyses can do with each — the roles of
//! their parts, their measurement sites and their declared design variables.

use seatdyn_core::{ModelDescription, PartRole, SiteTag};
use serde::Serialize;

#[derive(Clone, Debug, Serialize)]
pub struct Entry {
    pub name: String,
    pub description: String,
    pub dof: usize,
    pub roles: Vec<&'static str>,
    pub sites: Vec<&'static str>,
    pub design_variables: Vec<String>,
}

fn roles(d: &ModelDescription) -> Vec<&'static str> {
    [PartRole::Occupant, PartRole::Seat, PartRole::Vehicle]
        .into_iter()
        .filter(|r| d.params.iter().any(|p| p.part_role == *r) || d.has_role(*r))
        .map(PartRole::name)
        .collect()
}

fn sites(d: &ModelDescription) -> Vec<&'static str> {
    SiteTag::ALL
        .into_iter()
        .filter(|t| d.site(*t).is_some())
        .map(SiteTag::name)
        .collect()
}

/// What `models` says about one model.
pub fn entry(d: &ModelDescription) -> Entry {
    Entry {
        name: d.name.clone(),
        description: d.description.clone(),
        dof: d.n_dof(),
        roles: roles(d),
        sites: sites(d),
        design_variables: d.design.iter().map(|b| b.param.clone()).collect(),
    }
}

/// Every built-in model, in the order `seatdyn_models::MODELS` lists them.
pub fn run() -> Vec<Entry> {
    seatdyn_models::MODELS
        .iter()
        .map(|(_, f)| entry(&f()))
        .collect()
}
