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
        "bushing-isotropic-and-per-axis",
        "parts/bushing-isotropic-and-per-axis.yaml:10:",
        "bushing `mount`: give either the isotropic value or `kz`, not both",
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
        "expression-unclosed",
        "parts/expression-unclosed.yaml:4:6",
        "in `($a + 2 * 4`: unclosed `(`",
    ),
    (
        "expression-unmatched",
        "parts/expression-unmatched.yaml:4:12",
        "in `$a + 2) * 4`: unmatched `)`",
    ),
    (
        "expression-dangling",
        "parts/expression-dangling.yaml:4:11",
        "in `$a *`: the expression ends where a value is expected",
    ),
    (
        "bad-prefix",
        "bad-prefix.yaml:4:9",
        "`as: 2nd`: a prefix must be letters, digits and `_`",
    ),
    (
        "edit-unknown-parameter",
        "edit-unknown-parameter.yaml:6:9",
        "part `box` has no parameter `kk` to change (it declares: m, k); a new parameter needs a `unit`",
    ),
    (
        "edit-parameter-empty",
        "edit-parameter-empty.yaml:6:12",
        "edit of parameter `k` gives neither `value` nor `unit`",
    ),
    (
        "edit-point-key",
        "edit-point-key.yaml:6:9",
        "`edge`: a point edit is keyed `body.point`",
    ),
    (
        "edit-point-unknown-body",
        "edit-point-unknown-body.yaml:6:9",
        "part `box` has no body `lid` (its bodies: box)",
    ),
    (
        "edit-cg-at",
        "edit-cg-at.yaml:6:17",
        "the `cg` of a body takes coordinates [x, z]",
    ),
    (
        "edit-remove-unknown",
        "edit-remove-unknown.yaml:5:16",
        "part `box` has no element `mounting` (its elements: mount)",
    ),
    (
        "edit-retarget-unknown",
        "edit-retarget-unknown.yaml:6:9",
        "part `box` has no element `mounting` (its elements: mount)",
    ),
    (
        "edit-remove-unknown-site",
        "edit-remove-unknown-site.yaml:5:22",
        "part `box` declares no site `feet` (its sites: head)",
    ),
    (
        "edit-added-element-error",
        "edit-added-element-error.yaml:6:52",
        "unknown body or interface `crate`",
    ),
    (
        "joint-same-body",
        "parts/joint-same-body.yaml:14:39",
        "joint `hinge` must join two different bodies",
    ),
    (
        "joint-points-apart",
        "parts/joint-points-apart.yaml:14:39",
        "a joint's two points must coincide",
    ),
    (
        "slider-without-axis",
        "parts/slider-without-axis.yaml:14:11",
        "slider `guide`: give exactly one of `axis` or `angle_deg`",
    ),
    (
        "slider-unknown-rotation",
        "parts/slider-unknown-rotation.yaml:14:64",
        "unknown rotation `fixed` (use locked or free)",
    ),
    (
        "duplicate-joint",
        "parts/duplicate-joint.yaml:15:20",
        "duplicate joint name `hinge`",
    ),
    (
        "joint-to-moving-ground",
        "joint-to-moving-ground.yaml: ",
        "joint `hinge` ties its x motion to a moving ground",
    ),
    (
        "redundant-joints",
        "redundant-joints.yaml: ",
        "redundant joints: the x condition of joint `hinge` already follows from `glue`",
    ),
    (
        "joints-fix-everything",
        "joints-fix-everything.yaml: ",
        "the joints fix every coordinate",
    ),
    (
        "expression-syntax",
        "parts/expression-syntax.yaml:11:88",
        "in `$tilt + * 2`: unexpected `*` (expected a number, `$variable` or `(`)",
    ),
    (
        "expression-unknown-variable",
        "parts/expression-unknown-variable.yaml:13:34",
        "in `2 * $height`: unknown variable `$height`",
    ),
    (
        "expression-division-by-zero",
        "parts/expression-division-by-zero.yaml:8:19",
        "in `1000 / $b`: division by zero",
    ),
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
        "normal-not-bool",
        "parts/normal-not-bool.yaml:9:",
        "normal: `yes` is not `true` or `false`",
    ),
    (
        "gravity-not-bool",
        "gravity-not-bool.yaml:2:10",
        "gravity: `9.81` is not `true` or `false`",
    ),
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
    // Issue 27 item 19: a second YAML document was ignored.
    (
        "second-document",
        "parts/second-document.yaml:10:1",
        "`---` starts a second YAML document, which would be ignored",
    ),
    // Issue 27 item 19: a variable used before its declaration was "unknown".
    (
        "variable-declared-later",
        "parts/variable-declared-later.yaml:3:7",
        "variable `$a` is declared after `b`; a variable may use only those declared before it",
    ),
    // Issue 27 item 11: input names that collide with `x0`/`z0` or with another input's
    // rate column, and an input that drives nothing (its f_c columns were all zero).
    (
        "input-reserved-name",
        "parts/input-reserved-name.yaml:9:3",
        "input name `x0` is reserved",
    ),
    (
        "input-rate-collision",
        "parts/input-rate-collision.yaml:10:3",
        "input names `z` and `z_dot` collide: `z_dot` names the rate column of input `z`",
    ),
    (
        "input-drives-nothing",
        "parts/input-drives-nothing.yaml:10:3",
        "input `push` drives nothing (its body has no DOF that moves along its direction)",
    ),
    // Issue 27 item 10: angles beyond one turn (21° + 360e13° lost its 21° to rounding;
    // 1e300° was called a free mode), literals that underflow (read as 0).
    (
        "angle-out-of-range",
        "parts/angle-out-of-range.yaml:9:57",
        "angle `21 + 360 * 1e13` = 3.600000000000021e15° is outside -360° to 360°",
    ),
    (
        "angle-huge",
        "parts/angle-huge.yaml:9:",
        "angle `1e300` = 1e300° is outside -360° to 360°: write it within one turn",
    ),
    (
        "underflow",
        "parts/underflow.yaml:5:14",
        "`1e-400` is below the smallest normal double",
    ),
    (
        "underflow-subnormal",
        "parts/underflow-subnormal.yaml:5:14",
        "`1e-310` is below the smallest normal double",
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

/// The `nan` fixture's part with `k` set to `value` (a YAML scalar), loaded from memory.
fn load_with_k(value: &str) -> Result<seatdyn_spec::ResolvedModel, String> {
    let part = std::fs::read_to_string(root().join(dir()).join("parts/nan.yaml"))
        .unwrap()
        .replace("value: NaN", &format!("value: {value}"));
    let read = |p: &Path| -> std::io::Result<String> {
        if p.ends_with("parts/k.yaml") {
            Ok(part.clone())
        } else {
            Ok("model: k\nparts:\n  - file: parts/k.yaml\n".into())
        }
    };
    seatdyn_spec::load_model_with(Path::new("k.yaml"), &read).map_err(|e| e.to_string())
}

/// Issue 27 item 18: an expression nested 10 000 deep and one of 100 000 signs overflowed
/// the stack (exit 134). Now the first is refused at the parenthesis past the limit, and
/// the second is read (99 999 minus signs: the negation, caught as a negative stiffness).
#[test]
fn deep_expressions_are_bounded_not_a_stack_overflow() {
    let deep = format!("\"{}1000{}\"", "(".repeat(10_000), ")".repeat(10_000));
    let err = load_with_k(&deep).unwrap_err();
    // Column 14 is the opening quote; the 65th `(` is past the limit of 64.
    assert!(
        err.starts_with("parts/k.yaml:5:79:"),
        "{}",
        &err[..err.len().min(200)]
    );
    assert!(
        err.contains("parentheses nest deeper than 64 levels"),
        "{}",
        &err[..200]
    );
    assert!(
        err.len() < 500,
        "the message repeats the expression: {} bytes",
        err.len()
    );
    let signs = format!("\"{}1000\"", "-".repeat(99_999));
    let err = load_with_k(&signs).unwrap_err();
    assert!(
        err.contains("must not be negative, got `-----"),
        "{}",
        &err[..err.len().min(300)]
    );
    assert!(
        err.ends_with("(100003 characters)` = -1000"),
        "{}",
        &err[..err.len().min(300)]
    );
}

/// Issue 27 item 19: a NUL byte in a spec was reported as "missing key parts".
#[test]
fn a_nul_byte_is_named_as_such() {
    let err = load_with_k("\"10\u{0}00\"").unwrap_err();
    assert!(err.starts_with("parts/k.yaml:5:"), "{err}");
    assert!(err.contains("a NUL character is not text"), "{err}");
}
