//! Editing a spec makes the committed generated code stale, and regenerating changes it:
//! the generated modules follow the YAML, not a frozen copy.

use seatdyn_codegen::{check, generate, Stale, GENERATED_DIR};
use seatdyn_suite::root;
use std::path::{Path, PathBuf};

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()));
        } else {
            std::fs::copy(&p, to.join(e.file_name())).unwrap();
        }
    }
}

#[test]
fn moving_the_backrest_contact_makes_every_generated_model_stale() {
    let tmp: PathBuf =
        std::env::temp_dir().join(format!("seatdyn-codegen-edit-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    copy_dir(&root().join("model-spec"), &tmp.join("model-spec"));
    copy_dir(&root().join(GENERATED_DIR), &tmp.join(GENERATED_DIR));
    assert!(
        check(&tmp).unwrap().is_empty(),
        "the copy starts up to date"
    );

    // Move the torso's backrest contact c3 10 mm up, from wherever the spec has it (the
    // README invites this very edit, so the test must not assume today's coordinates).
    let human = tmp.join("model-spec/parts/human.yaml");
    let text = std::fs::read_to_string(&human).unwrap();
    let (line, c3_at) = point_after(&text, "c3: [", 0);
    let (_, g3) = point_before(&text, "cg: [", line);
    let moved = format!("c3: [{}, {}]", c3_at[0], c3_at[1] + 10.0);
    std::fs::write(&human, text.replacen(&text_of(&text, line), &moved, 1)).unwrap();

    let stale = check(&tmp).unwrap();
    let differs: Vec<&Stale> = stale
        .iter()
        .filter(|s| matches!(s, Stale::Differs(_)))
        .collect();
    assert_eq!(differs.len(), 6, "every model uses the human: {stale:?}");

    // The regenerated Case 3 module carries the new moment arm: the torso-rotation
    // coefficient of the backrest normal is cos 21° × (how far c3 is below G3) + sin 21° ×
    // (how far it is behind G3) — 92.3 mm and 5 mm in the thesis geometry, 0.0880 — and the
    // edit shortens the first by 10 mm.
    let files = generate(&tmp).unwrap();
    let c3 = files
        .iter()
        .find(|f| f.path.ends_with("case3_21.rs"))
        .unwrap();
    let old = std::fs::read_to_string(root().join(&c3.path)).unwrap();
    assert_ne!(c3.contents, old);
    let (below, behind) = ((g3[1] - c3_at[1]) / 1000.0, (c3_at[0] - g3[0]) / 1000.0);
    let arm =
        |below_cg: f64| 21f64.to_radians().cos() * below_cg + 21f64.to_radians().sin() * behind;
    let d = seatdyn_codegen::load(&tmp, Path::new("model-spec/models/case3-21.yaml"))
        .unwrap()
        .description;
    let e = &d.elements[d.element_index("c3.h3").unwrap()];
    let th3 = d.dof_index("th3").unwrap();
    let coef = e.dof_row.iter().find(|(i, _)| *i == th3).unwrap().1;
    assert!(
        (coef - arm(below - 0.010)).abs() < 1e-12,
        "{coef} vs {}",
        arm(below - 0.010)
    );
    let before = seatdyn_models::case3_21::description();
    let e0 = &before.elements[before.element_index("c3.h3").unwrap()];
    let coef0 = e0.dof_row.iter().find(|(i, _)| *i == th3).unwrap().1;
    assert!(
        (coef0 - arm(below)).abs() < 1e-12,
        "{coef0} vs {}",
        arm(below)
    );
    let _ = std::fs::remove_dir_all(&tmp);
}

/// The first line at or after `from` holding `key` (`c3: [`), and the point it gives (mm).
fn point_after(text: &str, key: &str, from: usize) -> (usize, [f64; 2]) {
    let lines: Vec<&str> = text.lines().collect();
    let i = (from..lines.len())
        .find(|&i| lines[i].contains(key))
        .unwrap_or_else(|| panic!("no `{key}` in the spec"));
    (i, point(lines[i], key))
}

/// The last line before `line` holding `key` (`cg: [`): the body the point belongs to.
fn point_before(text: &str, key: &str, line: usize) -> (usize, [f64; 2]) {
    let lines: Vec<&str> = text.lines().collect();
    let i = (0..line)
        .rev()
        .find(|&i| lines[i].contains(key))
        .unwrap_or_else(|| panic!("no `{key}` before line {line}"));
    (i, point(lines[i], key))
}

fn point(line: &str, key: &str) -> [f64; 2] {
    let inner = line.split(key).nth(1).unwrap().split(']').next().unwrap();
    let v: Vec<f64> = inner
        .split(',')
        .map(|x| x.trim().parse().unwrap())
        .collect();
    [v[0], v[1]]
}

/// The `key: [x, y]` text of line `i` (what the edit replaces).
fn text_of(text: &str, i: usize) -> String {
    let l = text.lines().nth(i).unwrap().trim();
    l.split_once(']').map(|(a, _)| format!("{a}]")).unwrap()
}

/// A model with ideal joints goes through codegen like any other: its module carries the
/// reduction (the full coordinates and `T`) and the reduced matrices, formatted (so it
/// parses) and naming only seatdyn-core.
#[test]
fn a_model_with_joints_is_emitted_with_its_reduction() {
    let tmp: PathBuf =
        std::env::temp_dir().join(format!("seatdyn-codegen-joints-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    copy_dir(&root().join("model-spec"), &tmp.join("model-spec"));
    let text = std::fs::read_to_string(tmp.join("model-spec/examples/scissor-pinned.yaml"))
        .unwrap()
        .replace("file: parts/", "file: ../examples/parts/");
    std::fs::write(tmp.join("model-spec/models/scissor-pinned.yaml"), text).unwrap();
    let files = generate(&tmp).unwrap();
    let module = files
        .iter()
        .find(|f| f.path.ends_with("scissor_pinned.rs"))
        .expect("a module for the model with joints");
    let code = &module.contents;
    assert!(
        code.contains("reduction: Some(seatdyn_core::Reduction"),
        "{code}"
    );
    assert!(
        code.contains("pub const N_DOF: usize = 7;"),
        "7 reduced DOFs"
    );
    assert!(code.contains("Tᵀ M_bodies T"));
    // Every other module keeps `reduction: None`.
    let others = files
        .iter()
        .filter(|f| f.path.extension().is_some_and(|e| e == "rs"))
        .filter(|f| !f.path.ends_with("scissor_pinned.rs") && !f.path.ends_with("mod.rs"));
    for f in others {
        assert!(
            f.contents.contains("reduction: None"),
            "{}",
            f.path.display()
        );
    }
    std::fs::remove_dir_all(&tmp).ok();
}
