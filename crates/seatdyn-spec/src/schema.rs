//! Schema errors in the spec's own words.
//!
//! The YAML is decoded by serde, whose messages name Rust types (`expected struct
//! BodyDecl`) and serde's model (`Expected map with one value, got 2 values`). A spec
//! author knows bodies, elements and keys, so each message is rewritten here, and the
//! logical path of the failing value (`elements[2].bushing`) is added so the element is
//! named even where the position is the enclosing mapping's.

/// What each declaration type is called in docs/spec.md.
const NOUNS: &[(&str, &str)] = &[
    (
        "ModelFile",
        "a model file (a mapping with `model`, `parts`, …)",
    ),
    ("PartRef", "a part reference (`{file: …}`)"),
    (
        "PartEdit",
        "a part edit (a mapping with `parameters`, `points`, `bodies`, `elements`, `remove`, `retarget`, `remove_sites`, `sites`)",
    ),
    ("ParamEdit", "a parameter edit (`{value: …}` or `{value: …, unit: …}`)"),
    ("RetargetDecl", "a retarget (`{to: …}`)"),
    (
        "PartFile",
        "a part file (a mapping with `part`, `bodies`, `elements`, …)",
    ),
    ("ParamDecl", "a parameter (`{value: …, unit: …}`)"),
    (
        "BodyDecl",
        "a body (a mapping with `name`, `mass`, `cg`, …)",
    ),
    ("PointDecl", "a point (`[x, z]` or `{at: body.point}`)"),
    (
        "InterfaceDecl",
        "an interface (`{body: …}` or `{point: …}`)",
    ),
    (
        "ElementDecl",
        "an element (`bushing: {…}`, `contact: {…}`, …)",
    ),
    (
        "JointDecl",
        "a joint (`pin: {…}`, `slider: {…}` or `weld: {…}`)",
    ),
    (
        "PinDecl",
        "a pin or weld (a mapping with `name`, `at`, `to`)",
    ),
    (
        "SliderDecl",
        "a slider (a mapping with `name`, `at`, `to`, `axis`, …)",
    ),
    (
        "BushingDecl",
        "a bushing (a mapping with `name`, `at`, `to`, …)",
    ),
    (
        "BushingWeighting",
        "a bushing weighting (a class or `{x: …, z: …, rot: …}`)",
    ),
    (
        "ContactDecl",
        "a contact (a mapping with `name`, `point`, `to`, `axes`)",
    ),
    (
        "AxisDecl",
        "a contact axis (a mapping with `name`, `axis`, `k`, …)",
    ),
    (
        "InclinedDecl",
        "an inclined spring (a mapping with `name`, `from`, `to`, `k`, …)",
    ),
    (
        "SpringDamperDecl",
        "a spring-damper (a mapping with `name`, `from`, `to`, `k`, …)",
    ),
    (
        "StopDecl",
        "an end-stop (`{compression: …, rebound: …, k: …, exponent: …, c: …}`)",
    ),
    (
        "FrictionDecl",
        "a friction law (`{force: …, static: …, stribeck_velocity: …}`)",
    ),
    (
        "CurveDecl",
        "a force-deflection curve (`{deflection: [...], force: [...]}`)",
    ),
    (
        "DamperCurveDecl",
        "a force-velocity curve (`{velocity: [...], force: [...]}`)",
    ),
    (
        "RotationalDecl",
        "a rotational spring-damper (a mapping with `name`, `from`, `to`, …)",
    ),
    (
        "PostureDecl",
        "a posture (a mapping with `description` and `steps`)",
    ),
    (
        "PostureStep",
        "a posture step (`rotate: {…}` or `translate: {…}`)",
    ),
    ("RotateStep", "a rotation step"),
    ("TranslateStep", "a translation step"),
];

/// The message for a decoding error `msg` at logical path `path` (if known).
pub fn describe(msg: &str, path: Option<&str>) -> String {
    // serde-path prefixes the path itself; take it off to place it at the end.
    let bare = match path {
        Some(p) => msg.strip_prefix(&format!("{p}: ")).unwrap_or(msg),
        None => msg,
    };
    let mut m = bare.to_string();
    if let Some(n) = m
        .strip_prefix("Expected map with one value, got ")
        .and_then(|r| r.strip_suffix(" values"))
    {
        m = format!(
            "expected a mapping with exactly one key naming its kind (e.g. `bushing: {{…}}`), \
             got {n} keys"
        );
    } else if m == "Expected map with one value, got empty map" {
        m = "expected a mapping with exactly one key naming its kind, got an empty one".into();
    }
    m = m.replace("missing field `", "missing key `");
    // A list where a mapping belongs: serde reads a struct from a sequence too and
    // complains about its length ("invalid length 1, expected struct ParamDecl with 3
    // elements"), which counts the struct's Rust fields.
    if let Some(ty) = m
        .strip_prefix("invalid length ")
        .and_then(|r| r.split_once(", expected struct "))
        .and_then(|(_, r)| r.split_once(" with "))
        .map(|(ty, _)| ty.to_string())
    {
        m = format!("expected struct {ty}, got a list");
    }
    for (ty, noun) in NOUNS {
        m = m
            .replace(&format!("struct {ty}"), noun)
            .replace(&format!("enum {ty}"), noun);
    }
    // `?` stands for a map key serde-path cannot spell (`parameters.?`); the position
    // already points at it, so the path ends before it.
    let path = path.map(|p| p.split(".?").next().unwrap_or(p));
    match path.filter(|p| !p.is_empty() && *p != ".") {
        Some(p) => format!("{m} (in `{p}`)"),
        None => m,
    }
}

#[cfg(test)]
mod tests {
    use super::describe;

    #[test]
    fn rust_and_serde_words_become_spec_words() {
        let m = describe(
            "bodies[0]: invalid type: string \"box\", expected struct BodyDecl",
            Some("bodies[0]"),
        );
        assert!(m.contains("expected a body"), "{m}");
        assert!(!m.contains("BodyDecl"), "{m}");
        assert!(m.ends_with("(in `bodies[0]`)"), "{m}");
        let m = describe("Expected map with one value, got 2 values", None);
        assert!(
            m.contains("exactly one key") && m.contains("got 2 keys"),
            "{m}"
        );
        assert_eq!(describe("missing field `to`", None), "missing key `to`");
    }

    #[test]
    fn a_list_for_a_parameter_is_called_a_list_and_the_unnamed_key_is_dropped() {
        // Issue 27 item 19: `m: [2]` gave "invalid length 1, expected … with 3 elements (in
        // `parameters.?`)".
        let m = describe(
            "parameters.?: invalid length 1, expected struct ParamDecl with 3 elements",
            Some("parameters.?"),
        );
        assert_eq!(
            m,
            "expected a parameter (`{value: …, unit: …}`), got a list (in `parameters`)"
        );
    }
}
