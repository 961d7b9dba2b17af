//! Broken specs are rejected with a clear message, with file:line:column where the problem
//! has a place in the file, and nothing panics — including on randomly mangled input.

use seatdyn_suite::*;
use std::path::{Path, PathBuf};

/// (spec file, expected location prefix or file only, expected message fragment).
const CASES: &[(&str, &str, &str)] = &[
    (
        "yaml-syntax",
        "parts/yaml-syntax.yaml:5:",
        "YAML syntax error",
    ),
    (
        "unknown-body",
        "parts/unknown-body.yaml:9:44",
        "unknown body or interface `crate`",
    ),
    (
        "unknown-point",
        "parts/unknown-point.yaml:9:35",
        "body `box` has no point `edge` (its points: cg, corner)",
    ),
    (
        "duplicate-name",
        "parts/duplicate-name.yaml:8:12",
        "duplicate body name `box`",
    ),
    (
        "missing-value",
        "parts/missing-value.yaml:5:3",
        "parameter `k` has no `value`",
    ),
    (
        "zero-mass",
        "parts/zero-mass.yaml:4:14",
        "mass `m` must be positive, got 0",
    ),
    (
        "negative-stiffness",
        "parts/negative-stiffness.yaml:5:14",
        "translational stiffness `k` must not be negative, got -1000",
    ),
    ("nan", "parts/nan.yaml:5:14", "`NaN` is not a finite number"),
    (
        "unknown-unit",
        "parts/unknown-unit.yaml:5:26",
        "unknown unit `lbf/in` for parameter `k`",
    ),
    (
        "body-without-elements",
        "parts/body-without-elements.yaml:9:5",
        "body `lid` is not connected to anything",
    ),
    (
        "free-mode",
        "free-mode.yaml: ",
        "singular system: the model has a free (zero-stiffness) mode moving box.x",
    ),
    (
        "point-on-unknown-body",
        "parts/point-on-unknown-body.yaml:11:18",
        "unknown body `ghost` in point reference `ghost.cg`",
    ),
    (
        "unknown-parameter",
        "parts/unknown-parameter.yaml:9:107",
        "unknown parameter `k_z`",
    ),
    (
        "wrong-role",
        "parts/wrong-role.yaml:9:87",
        "parameter `k` is a translational stiffness (N/m) but is used as a translational damping",
    ),
    (
        "unknown-field",
        "parts/unknown-field.yaml:9:78",
        "stiffness",
    ),
    (
        "rotation-on-point-mass",
        "parts/rotation-on-point-mass.yaml:10:",
        "a point mass has no rotation",
    ),
    (
        "duplicate-key",
        "parts/duplicate-key.yaml:5:3",
        "duplicate key `m`",
    ),
    (
        "unknown-length-unit",
        "parts/unknown-length-unit.yaml:2:14",
        "unknown length unit `inch`",
    ),
    (
        "not-grounded",
        "not-grounded.yaml: ",
        "free (zero-stiffness) mode",
    ),
    ("is-a-part", "is-a-part.yaml:1:1", "this is a part file"),
    (
        "unknown-posture",
        "unknown-posture.yaml:4:14",
        "part `human` has no posture `slouched` (it declares: upright)",
    ),
    (
        "missing-file",
        "parts/does-not-exist.yaml: ",
        "cannot read file",
    ),
    ("no-parts", "no-parts.yaml:1:8", "the model lists no parts"),
    (
        "axis-without-spring",
        "parts/axis-without-spring.yaml:9:",
        "axis `z` of contact `mount` has neither `k` nor `c`",
    ),
    (
        "reserved-name",
        "parts/reserved-name.yaml:7:12",
        "`floor` is reserved and cannot name a body",
    ),
    (
        "unknown-role",
        "parts/unknown-role.yaml:2:7",
        "unknown role `passenger` (use occupant, seat or vehicle)",
    ),
    (
        "theta-without-inertia",
        "parts/theta-without-inertia.yaml:7:",
        "body `box` has a `theta` DOF but no `inertia`",
    ),
    (
        "unknown-site",
        "parts/unknown-site.yaml:11:3",
        "unknown site `seatpan` (use one of: seat_pan, backrest, feet, head, floor)",
    ),
    (
        "site-on-unknown-element",
        "parts/site-on-unknown-element.yaml:11:26",
        "`support_of`: no element `mounting` in the model",
    ),
    (
        "limit-on-unknown-element",
        "parts/limit-on-unknown-element.yaml:11:3",
        "limit on unknown element `mount.y` (elements of part `box`: mount.x, mount.z)",
    ),
    (
        "design-on-a-mass",
        "parts/design-on-a-mass.yaml:11:3",
        "design variable `m` is a mass; only stiffness and damping can be varied",
    ),
    (
        "design-bounds-reversed",
        "parts/design-bounds-reversed.yaml:11:3",
        "bounds must satisfy 0 < min < max",
    ),
    (
        "carried-on-rotating-body",
        "parts/carried-on-rotating-body.yaml:12:",
        "carried mass `lid`: `box` rotates",
    ),
    // Named inputs.
    (
        "input-unknown-kind",
        "parts/input-unknown-kind.yaml:9:18",
        "unknown input kind `velocity` (use displacement, rotation or force)",
    ),
    (
        "input-without-axis",
        "parts/input-without-axis.yaml:9:3",
        "input `z_road`: give exactly one of `axis` or `angle_deg`",
    ),
    (
        "input-rotation-without-centre",
        "parts/input-rotation-without-centre.yaml:10:3",
        "input `pitch`: a rotation needs `at: [x, z]`, its centre",
    ),
    (
        "input-force-without-point",
        "parts/input-force-without-point.yaml:10:3",
        "input `push`: a force needs `point: body.point`",
    ),
    (
        "input-point-on-displacement",
        "parts/input-point-on-displacement.yaml:9:62",
        "input `z_road`: `point` is for forces; a displacement moves a `ground`",
    ),
    (
        "input-redundant",
        "parts/input-redundant.yaml:10:3",
        "input `z_again` moves the same ground in the same way as input `z_road`",
    ),
    (
        "input-ground-is-a-body",
        "parts/input-ground-is-a-body.yaml:10:39",
        "ground `box` has the name of a body",
    ),
    (
        "input-ground-unused",
        "parts/input-ground-unused.yaml:10:3",
        "input `z_kerb` moves a ground that no element attaches to",
    ),
    (
        "input-duplicate",
        "parts/input-duplicate-2.yaml:4:3",
        "duplicate input name `z_road`",
    ),
];

fn dir() -> PathBuf {
    PathBuf::from("tests/specs-invalid")
}

#[test]
fn every_broken_spec_gets_its_error() {
    let mut files: Vec<String> = std::fs::read_dir(root().join(dir()))
        .unwrap()
        .flatten()
        .filter_map(|e| e.file_name().to_str().map(String::from))
        .filter(|n| n.ends_with(".yaml"))
        .collect();
    files.sort();
    for f in &files {
        let stem = f.trim_end_matches(".yaml");
        assert!(
            CASES.iter().any(|c| c.0 == stem),
            "{f} has no expected error in CASES"
        );
    }
    assert!(CASES.len() >= 12);
    for (name, loc, msg) in CASES {
        let rel = dir().join(format!("{name}.yaml"));
        let err = match seatdyn_codegen::load(&root(), &rel) {
            Ok(_) => panic!("{name}: accepted a broken spec"),
            Err(e) => e.to_string(),
        };
        let expected_prefix = format!("tests/specs-invalid/{loc}");
        assert!(
            err.starts_with(&expected_prefix),
            "{name}: error `{err}` does not start with `{expected_prefix}`"
        );
        assert!(
            err.contains(msg),
            "{name}: error `{err}` does not mention `{msg}`"
        );
    }
}

/// Tiny deterministic generator (xorshift) so the mangling is reproducible.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

#[test]
fn mangled_specs_never_panic() {
    let human = std::fs::read_to_string(root().join("model-spec/parts/human.yaml")).unwrap();
    let model = std::fs::read_to_string(root().join("model-spec/models/case3-0.yaml")).unwrap();
    let alphabet: &[u8] = b" :-[]{},.$#\n\t0123456789abcxyzJKC_\"'";
    let mut rng = Rng(0x9e3779b97f4a7c15);
    let mut rejected = 0;
    for _ in 0..400 {
        let mut bytes = human.clone().into_bytes();
        for _ in 0..1 + rng.below(4) {
            let i = rng.below(bytes.len());
            match rng.below(3) {
                0 => {
                    bytes.remove(i);
                }
                1 => bytes.insert(i, alphabet[rng.below(alphabet.len())]),
                _ => bytes[i] = alphabet[rng.below(alphabet.len())],
            }
        }
        let text = String::from_utf8_lossy(&bytes).into_owned();
        let read = |p: &Path| -> std::io::Result<String> {
            if p.ends_with("human.yaml") {
                Ok(text.clone())
            } else if p.ends_with("case3-0.yaml") {
                Ok(model.clone())
            } else {
                std::fs::read_to_string(root().join("model-spec/models").join(p))
            }
        };
        let result = std::panic::catch_unwind(|| {
            seatdyn_spec::load_model_with(Path::new("case3-0.yaml"), &read)
                .ok()
                .map(|m| seatdyn_derive::derive(&m).is_ok())
        });
        match result {
            Ok(None) | Ok(Some(false)) => rejected += 1,
            Ok(Some(true)) => {}
            Err(_) => panic!("loader panicked on:\n{text}"),
        }
    }
    assert!(
        rejected > 50,
        "mangling should break most specs, broke {rejected}"
    );
}
