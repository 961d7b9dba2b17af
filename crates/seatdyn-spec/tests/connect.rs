//! `connect:` (issue 27 item 19): a key must name a place the part needs, and a value a
//! place some part defines; each refusal points at the model file's `connect:` entry, with
//! a did-you-mean.

use seatdyn_spec::{load_model_with, SpecError};
use std::path::Path;

/// A seat pan on the floor, composed `as: left`, so it provides `left_seat_pan`.
const SEAT: &str = "part: seat
role: seat
length_unit: mm
parameters:
  m_c: {value: 5, unit: kg}
  k_c: {value: 50000, unit: N/m}
bodies:
  - {name: cushion, mass: m_c, dofs: [z], cg: [0, 0]}
interfaces:
  seat_pan: {body: cushion}
elements:
  - contact: {name: c, point: cushion, to: floor, axes: [{name: z, axis: z, k: k_c}]}
";

/// A mass resting on the `seat_pan` it needs.
const SITTER: &str = "part: sitter
role: occupant
length_unit: mm
parameters:
  m: {value: 60, unit: kg}
  k: {value: 40000, unit: N/m}
bodies:
  - {name: torso, mass: m, dofs: [z], cg: [0, 300]}
elements:
  - contact: {name: s, point: torso, to: seat_pan, axes: [{name: z, axis: z, k: k}]}
";

fn load(connect: &str) -> Result<seatdyn_spec::ResolvedModel, SpecError> {
    let model = format!(
        "model: m\ndescription: connect\nparts:\n  - file: seat.yaml\n    as: left\n  - file: sitter.yaml\n    connect: {connect}\n"
    );
    let read = move |p: &Path| -> std::io::Result<String> {
        Ok(match p.file_name().and_then(|n| n.to_str()) {
            Some("seat.yaml") => SEAT.to_string(),
            Some("sitter.yaml") => SITTER.to_string(),
            _ => model.clone(),
        })
    };
    load_model_with(Path::new("m.yaml"), &read)
}

#[test]
fn a_correct_connect_loads() {
    let m = load("{seat_pan: left_seat_pan}").expect("loads");
    assert_eq!(m.bodies.len(), 2);
}

#[test]
fn a_mistyped_connect_key_is_refused_at_the_key_with_a_suggestion() {
    let e = load("{seat_pann: left_seat_pan}").expect_err("typo");
    assert_eq!(e.file, "m.yaml", "{e:?}");
    // Line 7 of the model file, the key just after `connect: {`.
    assert_eq!(e.position, Some((7, 15)), "{e:?}");
    assert!(
        e.message.contains("makes no reference to `seat_pann`"),
        "{}",
        e.message
    );
    assert!(
        e.message.contains("did you mean `seat_pan`?"),
        "{}",
        e.message
    );
}

#[test]
fn a_connect_key_the_part_defines_is_refused() {
    let e = load("{torso: left_seat_pan}").expect_err("torso is the part's own");
    assert!(
        e.message.contains("defines `torso` itself"),
        "{}",
        e.message
    );
}

#[test]
fn an_unknown_connect_target_is_blamed_on_the_model_file_not_the_part() {
    let e = load("{seat_pan: lft_seat_pan}").expect_err("no such place");
    assert_eq!(e.file, "m.yaml", "{e:?}");
    assert_eq!(e.position, Some((7, 25)), "{e:?}");
    assert!(
        e.message.contains("no part defines `lft_seat_pan`"),
        "{}",
        e.message
    );
    assert!(
        e.message.contains("did you mean `left_seat_pan`?"),
        "{}",
        e.message
    );
}
