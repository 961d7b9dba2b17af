//! `seatdyn models`: the built-in models, with what the analysis can do with each — the
//! roles of their parts, their measurement sites and declared design variables.

use seatdyn_app::models::Entry;

/// `seatdyn models --csv`: one row per model; lists joined by `;`, the description quoted
/// (RFC 4180), anything outside ASCII replaced by `?`.
fn csv(models: &[Entry]) -> String {
    let mut s = String::from("name,dof,roles,sites,design_variables,description\n");
    for d in models {
        let desc: String = d
            .description
            .chars()
            .map(|c| if c.is_ascii() { c } else { '?' })
            .collect();
        s += &format!(
            "{},{},{},{},{},\"{}\"\n",
            d.name,
            d.dof,
            d.roles.join(";"),
            d.sites.join(";"),
            d.design_variables.join(";"),
            desc.replace('"', "\"\"")
        );
    }
    s
}

pub fn run(json_out: bool, csv_out: bool) -> Result<(), String> {
    let models = seatdyn_app::models::run();
    if csv_out {
        print!("{}", csv(&models));
        return Ok(());
    }
    if json_out {
        println!("{}", crate::csv_out::value(&models)?);
        return Ok(());
    }
    println!(
        "{:<30} {:>4}  {:<22} {:<28} {:>6}  description",
        "model", "DOF", "roles", "sites", "design"
    );
    for d in &models {
        println!(
            "{:<30} {:>4}  {:<22} {:<28} {:>6}  {}",
            d.name,
            d.dof,
            d.roles.join(","),
            d.sites.join(","),
            d.design_variables.len(),
            d.description
        );
    }
    Ok(())
}
