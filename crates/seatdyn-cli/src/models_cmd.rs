//! `seatdyn models`: the built-in models, with what the analysis can do with each — the
//! roles of their parts, their measurement sites and declared design variables.

use seatdyn_core::{ModelDescription, PartRole, SiteTag};
use serde_json::{json, Value};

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

fn entry(d: &ModelDescription) -> Value {
    json!({
        "name": d.name,
        "description": d.description,
        "dof": d.n_dof(),
        "roles": roles(d),
        "sites": sites(d),
        "design_variables": d.design.iter().map(|b| b.param.as_str()).collect::<Vec<_>>(),
    })
}

/// `seatdyn models --csv`: one row per model; lists joined by `;`, the description quoted
/// (RFC 4180), anything outside ASCII replaced by `?`.
fn csv(models: &[ModelDescription]) -> String {
    let mut s = String::from("name,dof,roles,sites,design_variables,description\n");
    for d in models {
        let design: Vec<&str> = d.design.iter().map(|b| b.param.as_str()).collect();
        let desc: String = d
            .description
            .chars()
            .map(|c| if c.is_ascii() { c } else { '?' })
            .collect();
        s += &format!(
            "{},{},{},{},{},\"{}\"\n",
            d.name,
            d.n_dof(),
            roles(d).join(";"),
            sites(d).join(";"),
            design.join(";"),
            desc.replace('"', "\"\"")
        );
    }
    s
}

pub fn run(json_out: bool, csv_out: bool) {
    let models: Vec<ModelDescription> = seatdyn_models::MODELS.iter().map(|(_, f)| f()).collect();
    if csv_out {
        print!("{}", csv(&models));
        return;
    }
    if json_out {
        let v: Vec<Value> = models.iter().map(entry).collect();
        println!("{}", Value::Array(v));
        return;
    }
    println!(
        "{:<30} {:>4}  {:<22} {:<28} {:>6}  description",
        "model", "DOF", "roles", "sites", "design"
    );
    for d in &models {
        println!(
            "{:<30} {:>4}  {:<22} {:<28} {:>6}  {}",
            d.name,
            d.n_dof(),
            roles(d).join(","),
            sites(d).join(","),
            d.design.len(),
            d.description
        );
    }
}
