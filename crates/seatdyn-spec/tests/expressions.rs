//! Expressions in spec scalars (`$angle + 90`, `-$w / 2`, `2 * $k`) give the same model as
//! the numbers worked out by hand, variables may use earlier variables, and a model's
//! `set` flows through every expression that uses the variable.

use std::collections::HashMap;
use std::path::Path;

const PART_EXPR: &str = r#"
part: box
length_unit: mm
variables:
  tilt: 30
  normal: $tilt + 90          # follows a `set` of tilt
  width: 300
  k0: 1000
parameters:
  m: {value: 2, unit: kg}
  I: {value: 0.02, unit: kg*m^2}
  k: {value: 2 * $k0, unit: N/m}
  kr: {value: "($k0 + 500) / 3", unit: N*m/rad}
bodies:
  - name: box
    mass: m
    inertia: I
    cg: [0, 0]
    points:
      edge: ["-$width / 2", "-(10 + 2 * 5)"]
elements:
  - contact:
      name: mount
      point: box.edge
      to: ground
      axes:
        - {name: a, angle_deg: $normal - 90, k: k}
        - {name: b, angle_deg: -$tilt / 2 + 90, k: k}
  - rotational_spring_damper: {name: tw, from: box, to: ground, k: kr}
"#;

fn part_literal(tilt: f64) -> String {
    format!(
        r#"
part: box
length_unit: mm
parameters:
  m: {{value: 2, unit: kg}}
  I: {{value: 0.02, unit: kg*m^2}}
  k: {{value: 2000, unit: N/m}}
  kr: {{value: 500, unit: N*m/rad}}
bodies:
  - name: box
    mass: m
    inertia: I
    cg: [0, 0]
    points:
      edge: [-150, -20]
elements:
  - contact:
      name: mount
      point: box.edge
      to: ground
      axes:
        - {{name: a, angle_deg: {a}, k: k}}
        - {{name: b, angle_deg: {b}, k: k}}
  - rotational_spring_damper: {{name: tw, from: box, to: ground, k: kr}}
"#,
        a = tilt,
        b = 90.0 - tilt / 2.0
    )
}

fn load(model: &str, part: &str) -> seatdyn_spec::ResolvedModel {
    let files: HashMap<&str, String> =
        [("m.yaml", model.to_string()), ("p.yaml", part.to_string())].into();
    let read = |p: &Path| -> std::io::Result<String> {
        files
            .get(p.to_str().unwrap())
            .cloned()
            .ok_or_else(|| std::io::Error::other("no such file"))
    };
    seatdyn_spec::load_model_with(Path::new("m.yaml"), &read).unwrap_or_else(|e| panic!("{e}"))
}

fn same(a: &seatdyn_spec::ResolvedModel, b: &seatdyn_spec::ResolvedModel) {
    assert_eq!(a.params.len(), b.params.len());
    for (x, y) in a.params.iter().zip(&b.params) {
        assert!(
            (x.value - y.value).abs() <= 1e-12 * y.value.abs(),
            "{}",
            x.name
        );
    }
    let pts = |m: &seatdyn_spec::ResolvedModel| m.bodies[0].points.clone();
    assert_eq!(pts(a), pts(b));
    assert_eq!(a.elements.len(), b.elements.len());
    for (x, y) in a.elements.iter().zip(&b.elements) {
        let g = |e: &seatdyn_spec::ResolvedElement| match &e.geometry {
            seatdyn_spec::ElementGeometry::Translational { axis, .. } => *axis,
            _ => [0.0, 0.0],
        };
        let (ga, gb) = (g(x), g(y));
        assert!(
            (ga[0] - gb[0]).abs() < 1e-12 && (ga[1] - gb[1]).abs() < 1e-12,
            "{}: {ga:?} vs {gb:?}",
            x.name
        );
    }
}

#[test]
fn expressions_equal_the_hand_worked_numbers() {
    let model = "model: e\nparts:\n  - file: p.yaml\n";
    same(&load(model, PART_EXPR), &load(model, &part_literal(30.0)));
}

#[test]
fn set_flows_through_dependent_variables() {
    let model = "model: e\nparts:\n  - file: p.yaml\n    set: {tilt: 45}\n";
    let plain = "model: e\nparts:\n  - file: p.yaml\n";
    same(&load(model, PART_EXPR), &load(plain, &part_literal(45.0)));
}
