//! Part reuse (`as:`, `connect:`) and model-level edits (`edit:`), checked against
//! independent computations: the symmetry of two identical occupants on one bench, closed
//! forms for the shoe added under case3-21's feet, and edits against hand-edited copies.

use nalgebra::{DMatrix, SymmetricEigen};
use seatdyn_suite::*;
use std::collections::HashMap;
use std::path::Path;

/// Natural frequencies (Hz) of `K φ = ω² M φ` for a diagonal M, ascending.
fn freqs(m: &DMatrix<f64>, k: &DMatrix<f64>) -> Vec<f64> {
    let n = m.nrows();
    let s = DMatrix::from_fn(n, n, |i, j| k[(i, j)] / (m[(i, i)] * m[(j, j)]).sqrt());
    let mut f: Vec<f64> = SymmetricEigen::new(s)
        .eigenvalues
        .iter()
        .map(|w2| w2.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    f.sort_by(f64::total_cmp);
    f
}

/// Two identical occupants on one bench: by symmetry the modes split into antisymmetric
/// ones (the occupants move opposite, the shared frame stays still: one occupant on
/// cushions on a fixed frame, case2-21) and symmetric ones (they move together: one
/// occupant on a suspension of half the frame mass and stiffness, case3-21 halved).
#[test]
fn two_occupants_on_a_bench_split_into_symmetric_and_antisymmetric_modes() {
    let bench = derive_spec(Path::new("model-spec/examples/bench-two-occupants.yaml")).description;
    let p = bench.defaults();
    let mb = bench.matrices(&p);
    let got = freqs(&mb.m, &mb.k);

    let c2 = derive_spec(Path::new("model-spec/models/case2-21.yaml")).description;
    let m2 = c2.matrices(&c2.defaults());
    let c3 = derive_spec(Path::new("model-spec/models/case3-21.yaml")).description;
    let mut p3 = c3.defaults();
    for name in ["m_st", "K_sh1", "K_sv1"] {
        p3[c3.param_index(name).unwrap()] *= 0.5;
    }
    let m3 = c3.matrices(&p3);
    let mut want = freqs(&m2.m, &m2.k);
    want.extend(freqs(&m3.m, &m3.k));
    want.sort_by(f64::total_cmp);
    assert_eq!(got.len(), want.len());
    for (g, w) in got.iter().zip(&want) {
        assert!((g - w).abs() <= 1e-9 * w, "bench {g} Hz vs {w} Hz");
    }
    // Every name the occupant defines is prefixed; what it needs is connected.
    for name in ["left_x1", "right_x1", "left_th3", "right_z5"] {
        assert!(bench.dof_index(name).is_some(), "{name}");
    }
    for name in ["left_K_h3", "right_K_h3", "left_K_cv1", "K_sv1"] {
        assert!(bench.param_index(name).is_some(), "{name}");
    }
    for name in [
        "left_c3.h3",
        "right_J1.x",
        "right_cushion.cv1",
        "suspension.sv1",
    ] {
        assert!(bench.element_index(name).is_some(), "{name}");
    }
    let c1 = &bench.elements[bench.element_index("right_c1.v1").unwrap()];
    assert_eq!(
        c1.bodies,
        ["right_thighs".to_string(), "right_cushion".to_string()]
    );
    assert_eq!(bench.sites.len(), 4, "the left occupant's four sites");
}

/// case3-21 with a shoe under the feet, by closed forms: the human's K is unchanged on its
/// own DOFs, the shoe carries the feet joint J1 and the sole, and the floor now drives the
/// feet only through the sole.
#[test]
fn the_shoe_edit_adds_exactly_the_shoe() {
    let c3 = derive_spec(Path::new("model-spec/models/case3-21.yaml")).description;
    let sh = derive_spec(Path::new("model-spec/examples/case3-21-shoes.yaml")).description;
    assert_eq!(sh.n_dof(), c3.n_dof() + 2);
    let p3 = c3.defaults();
    let ps = sh.defaults();
    let (k3, ks) = (c3.matrices(&p3), sh.matrices(&ps));
    let idx = |name: &str| sh.dof_index(name).unwrap();
    for (i, a) in c3.dofs.iter().enumerate() {
        for (j, b) in c3.dofs.iter().enumerate() {
            let v = ks.k[(idx(&a.name), idx(&b.name))];
            assert!(
                (v - k3.k[(i, j)]).abs() <= 1e-9 * k3.k[(i, j)].abs().max(1.0),
                "K {} {}",
                a.name,
                b.name
            );
        }
    }
    let val = |n: &str| ps[sh.param_index(n).unwrap()];
    let (xs, zs, x1, z1) = (idx("x_shoe"), idx("z_shoe"), idx("x1"), idx("z1"));
    assert_eq!(ks.k[(zs, zs)], val("K_1") + val("K_sole_v"));
    assert_eq!(ks.k[(xs, xs)], val("K_1") + val("K_sole_h"));
    assert_eq!(ks.k[(zs, z1)], -val("K_1"));
    assert_eq!(ks.k[(xs, x1)], -val("K_1"));
    assert_eq!(ks.m[(zs, zs)], val("m_shoe"));
    // Floor input: through the sole (f_c = −k r sᵀ with r = 1, s = −1), not through J1.
    assert_eq!(ks.f_c[(zs, 1)], val("K_sole_v"));
    assert_eq!(ks.f_c[(xs, 0)], val("K_sole_h"));
    assert_eq!(ks.f_c[(zs, 3)], val("C_sole_v"));
    assert_eq!(ks.f_c[(z1, 1)], 0.0);
    // The feet site now stands on the floor under the sole.
    assert!(sh.site(seatdyn_core::SiteTag::Feet).unwrap().on_ground());
}

fn load(files: &[(&str, &str)], model: &str) -> Result<seatdyn_spec::ResolvedModel, String> {
    let files: HashMap<String, String> = files
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect();
    let read = |p: &Path| -> std::io::Result<String> {
        files
            .get(p.to_str().unwrap())
            .cloned()
            .ok_or_else(|| std::io::Error::other("no such file"))
    };
    seatdyn_spec::load_model_with(Path::new(model), &read).map_err(|e| e.to_string())
}

const BOX: &str = "
part: box
length_unit: mm
parameters:
  m: {value: 2, unit: kg}
  k: {value: 1000, unit: N/m}
  c: {value: 10, unit: N*s/m}
bodies:
  - {name: box, mass: m, cg: [0, 0], points: {edge: [50, 10]}}
elements:
  - bushing: {name: mount, at: box.edge, to: ground, k: k}
  - contact: {name: pad, point: box, to: ground, axes: [{name: z, axis: z, c: c}]}
";

/// The same part as hand-edited copy: k = 2500, the edge moved, the pad removed, a new
/// point and a new damper on it.
const BOX_EDITED: &str = "
part: box
length_unit: mm
parameters:
  m: {value: 2, unit: kg}
  k: {value: 2500, unit: N/m}
  c2: {value: 30, unit: N*s/m}
bodies:
  - {name: box, mass: m, cg: [0, 0], points: {edge: [60, 20], nose: [100, 0]}}
elements:
  - bushing: {name: mount, at: box.edge, to: ground, k: k}
  - contact: {name: nose, point: box.nose, to: ground, axes: [{name: z, axis: z, c: c2}]}
";

#[test]
fn an_edit_equals_the_hand_edited_copy() {
    let edited = load(
        &[
            ("box.yaml", BOX),
            (
                "m.yaml",
                "model: m\nparts:\n  - file: box.yaml\n    edit:\n      parameters:\n        k: {value: 2.5, unit: kN/m}\n        c2: {value: 30, unit: N*s/m}\n      points:\n        box.edge: [60, 20]\n        box.nose: [100, 0]\n      remove: [pad]\n      elements:\n        - contact: {name: nose, point: box.nose, to: ground, axes: [{name: z, axis: z, c: c2}]}\n",
            ),
        ],
        "m.yaml",
    );
    // `c` is no longer used once the pad is gone: the usual validation says so, and
    // names the edit key that removes it (issue 27 item 19: there was none).
    let err = edited.unwrap_err();
    assert!(
        err.contains("parameter `c` is declared but never used")
            && err.contains("remove_parameters: [c]"),
        "{err}"
    );
    let with_removal = load(
        &[
            ("box.yaml", BOX),
            (
                "m.yaml",
                "model: m\nparts:\n  - file: box.yaml\n    edit:\n      parameters:\n        k: {value: 2.5, unit: kN/m}\n        c2: {value: 30, unit: N*s/m}\n      points:\n        box.edge: [60, 20]\n        box.nose: [100, 0]\n      remove: [pad]\n      remove_parameters: [c]\n      elements:\n        - contact: {name: nose, point: box.nose, to: ground, axes: [{name: z, axis: z, c: c2}]}\n",
            ),
        ],
        "m.yaml",
    )
    .unwrap();
    let copy = load(
        &[
            ("box.yaml", BOX_EDITED),
            ("m.yaml", "model: m\nparts:\n  - file: box.yaml\n"),
        ],
        "m.yaml",
    )
    .unwrap();
    let names = |m: &seatdyn_spec::ResolvedModel| {
        m.params.iter().map(|p| p.name.clone()).collect::<Vec<_>>()
    };
    assert_eq!(names(&with_removal), names(&copy));
    let edited = load(
        &[
            ("box.yaml", &BOX.replace("  c: {value: 10, unit: N*s/m}\n", "").replace(
                "  - contact: {name: pad, point: box, to: ground, axes: [{name: z, axis: z, c: c}]}\n",
                "",
            )),
            (
                "m.yaml",
                "model: m\nparts:\n  - file: box.yaml\n    edit:\n      parameters:\n        k: {value: 2.5, unit: kN/m}\n        c2: {value: 30, unit: N*s/m}\n      points:\n        box.edge: [60, 20]\n        box.nose: [100, 0]\n      elements:\n        - contact: {name: nose, point: box.nose, to: ground, axes: [{name: z, axis: z, c: c2}]}\n",
            ),
        ],
        "m.yaml",
    )
    .unwrap();
    let copy = load(
        &[
            ("box.yaml", BOX_EDITED),
            ("m.yaml", "model: m\nparts:\n  - file: box.yaml\n"),
        ],
        "m.yaml",
    )
    .unwrap();
    let vals = |m: &seatdyn_spec::ResolvedModel| {
        m.params
            .iter()
            .map(|p| (p.name.clone(), p.value))
            .collect::<Vec<_>>()
    };
    assert_eq!(vals(&edited), vals(&copy));
    assert_eq!(edited.bodies[0].points, copy.bodies[0].points);
    let geo = |m: &seatdyn_spec::ResolvedModel| {
        m.elements
            .iter()
            .map(|e| {
                (
                    e.name.clone(),
                    e.geometry.clone(),
                    e.stiffness(),
                    e.damping(),
                )
            })
            .collect::<Vec<_>>()
    };
    assert_eq!(geo(&edited), geo(&copy));
}

#[test]
fn a_part_composed_twice_needs_a_namespace() {
    let model = "model: m\nparts:\n  - file: box.yaml\n  - file: box.yaml\n";
    let err = load(&[("box.yaml", BOX), ("m.yaml", model)], "m.yaml").unwrap_err();
    assert!(err.contains("duplicate"), "{err}");
    let model = "model: m\nparts:\n  - file: box.yaml\n    as: a\n  - file: box.yaml\n    as: b\n";
    let m = load(&[("box.yaml", BOX), ("m.yaml", model)], "m.yaml").unwrap();
    let names: Vec<&str> = m.elements.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "a_mount.x",
            "a_mount.z",
            "a_pad.z",
            "b_mount.x",
            "b_mount.z",
            "b_pad.z"
        ]
    );
    let params: Vec<&str> = m.params.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(params, ["a_m", "a_k", "a_c", "b_m", "b_k", "b_c"]);
}
