//! The spec of a long chain of rigid bodies on bushings, the large-model workload of issue 27
//! item 20 (`tests/large_chain.rs`, `examples/large_model.rs`): body i at x = 100 i mm,
//! joined to body i − 1 (body 0 to the floor) by a bushing 50 mm behind its CG with
//! translational and rotational springs and dampers. Three DOFs per body.

/// The part file's text for `bodies` bodies.
pub fn part_text(bodies: usize) -> String {
    let mut part = String::from(
        "part: chain\nrole: occupant\nlength_unit: mm\nparameters:\n  m: {value: 2, unit: kg}\n  I: {value: 0.01, unit: kg*m^2}\n  k: {value: 50000, unit: N/m}\n  c: {value: 100, unit: N*s/m}\n  kr: {value: 500, unit: N*m/rad}\n  cr: {value: 1, unit: N*m*s/rad}\nbodies:\n",
    );
    for i in 0..bodies {
        part += &format!(
            "  - {{name: b{i}, mass: m, inertia: I, cg: [{}, 0], points: {{j: [{}, 0]}}}}\n",
            100 * i,
            100 * i as i64 - 50
        );
    }
    part +=
        "elements:\n  - bushing: {name: e0, at: b0.j, to: ground, k: k, c: c, kr: kr, cr: cr}\n";
    for i in 1..bodies {
        part += &format!(
            "  - bushing: {{name: e{i}, at: b{i}.j, to: b{}, k: k, c: c, kr: kr, cr: cr}}\n",
            i - 1
        );
    }
    part
}

/// The model file's text, composing `chain-part.yaml`.
pub fn model_text(bodies: usize) -> String {
    format!(
        "model: chain\ndescription: {bodies} rigid bodies on bushings\nparts:\n  - file: chain-part.yaml\n"
    )
}

/// Load the chain in memory (no files): the model is `chain.yaml`, its part
/// `chain-part.yaml`, served by the loader's `read` callback.
pub fn load(bodies: usize) -> Result<seatdyn_spec::ResolvedModel, seatdyn_spec::SpecError> {
    let (model, part) = (model_text(bodies), part_text(bodies));
    let read = move |p: &std::path::Path| -> std::io::Result<String> {
        match p.file_name().and_then(|n| n.to_str()) {
            Some("chain.yaml") => Ok(model.clone()),
            Some("chain-part.yaml") => Ok(part.clone()),
            _ => Err(std::io::Error::from(std::io::ErrorKind::NotFound)),
        }
    };
    seatdyn_spec::load_model_with(std::path::Path::new("chain.yaml"), &read)
}
