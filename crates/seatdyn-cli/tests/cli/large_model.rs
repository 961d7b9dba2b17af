//! A model past the dense limit (a 210-DOF chain of rigid bodies on bushings, the spec
//! written here): `matrices --json` streams the same bytes a document tree prints, and a
//! load's progress reaches stderr only when asked for, never stdout (issue 27 item 20).

use std::path::{Path, PathBuf};
use std::process::Command;

/// A chain of `bodies` rigid bodies (three DOFs each), body i joined to body i − 1 (body 0
/// to the floor) by a bushing 50 mm behind its CG, written into a fresh folder.
fn chain(bodies: usize, tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("seatdyn-cli-chain-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut s = String::from(
        "part: chain\nrole: occupant\nlength_unit: mm\nparameters:\n  m: {value: 2, unit: kg}\n  I: {value: 0.01, unit: kg*m^2}\n  k: {value: 50000, unit: N/m}\n  c: {value: 100, unit: N*s/m}\n  kr: {value: 500, unit: N*m/rad}\n  cr: {value: 1, unit: N*m*s/rad}\nbodies:\n",
    );
    for i in 0..bodies {
        let (x, j) = (100 * i as i64, 100 * i as i64 - 50);
        s += &format!(
            "  - {{name: b{i}, mass: m, inertia: I, cg: [{x}, 0], points: {{j: [{j}, 0]}}}}\n"
        );
    }
    s += "elements:\n";
    for i in 0..bodies {
        let to = if i == 0 {
            "ground".to_string()
        } else {
            format!("b{}", i - 1)
        };
        s += &format!(
            "  - bushing: {{name: e{i}, at: b{i}.j, to: {to}, k: k, c: c, kr: kr, cr: cr}}\n"
        );
    }
    std::fs::write(dir.join("chain-part.yaml"), s).unwrap();
    let path = dir.join("chain.yaml");
    let model =
        "model: chain\ndescription: a chain on bushings\nparts:\n  - file: chain-part.yaml\n";
    std::fs::write(&path, model).unwrap();
    path
}

/// `seatdyn ARGS` from the repository root with `env` set: (success, stdout, stderr).
fn run(args: &[&str], env: &[(&str, &str)]) -> (bool, Vec<u8>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_seatdyn"))
        .args(args)
        .env_remove("SEATDYN_PROGRESS")
        .envs(env.iter().copied())
        .current_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("../.."))
        .output()
        .expect("runs");
    (
        out.status.success(),
        out.stdout,
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The result as the old path printed it: a `serde_json::Value` tree, then `{v}`.
fn tree(model: &str, gravity: bool) -> String {
    let read = |p: &Path| std::fs::read_to_string(p);
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let model = if Path::new(model).is_absolute() || !model.contains('/') {
        model.to_string()
    } else {
        root.join(model).display().to_string()
    };
    let req = seatdyn_app::LoadRequest {
        model: &model,
        gravity,
        ..Default::default()
    };
    let s = seatdyn_app::Session::load(&req, &read).expect("loads");
    let r = seatdyn_app::matrices::run(&s).expect("matrices");
    format!("{}\n", serde_json::to_value(&r).unwrap())
}

#[test]
fn streamed_matrices_json_is_the_document_trees_bytes() {
    let chain = chain(70, "stream");
    let chain = chain.to_str().unwrap();
    for (model, gravity) in [
        ("case3-21", false),
        ("case3-21", true),
        ("model-spec/examples/scissor-pinned.yaml", false),
        (chain, false),
    ] {
        let mut args = vec!["matrices", model, "--json"];
        if gravity {
            args.insert(0, "--gravity");
        }
        let (ok, out, err) = run(&args, &[]);
        assert!(ok, "{args:?}: {err}");
        let out = String::from_utf8(out).unwrap();
        let want = tree(model, gravity);
        assert!(
            out == want,
            "{args:?}: the streamed JSON differs from the tree's"
        );
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let n = v["dof"].as_array().unwrap().len();
        assert_eq!(v["state_space"]["A"].as_array().unwrap().len(), 2 * n);
    }
    // The chain took the sparse path (past 200 DOFs): its A is [[0, I], [-M^-1 K, -M^-1 C]]
    // with M = diag(2 kg, 2 kg, 0.01 kg m^2) per body.
    let (_, out, _) = run(&["matrices", chain, "--json"], &[]);
    let v: serde_json::Value = serde_json::from_slice(&out).unwrap();
    let (k, a) = (&v["K"], &v["state_space"]["A"]);
    let n = 210;
    for (i, j) in [(0, 0), (1, 4), (2, 2), (5, 8), (209, 209)] {
        let m = [2.0, 2.0, 0.01][i % 3];
        let want = -k[i][j].as_f64().unwrap() / m;
        let got = a[n + i][j].as_f64().unwrap();
        assert!(
            (got - want).abs() <= 1e-12 * want.abs().max(1.0),
            "A[{}][{j}]",
            n + i
        );
        assert_eq!(a[i][n + i].as_f64(), Some(1.0));
    }
    let _ = std::fs::remove_dir_all(Path::new(chain).parent().unwrap());
}

#[test]
fn a_loads_phases_reach_stderr_only_when_asked() {
    let chain = chain(70, "progress");
    let chain = chain.to_str().unwrap();
    let args = ["matrices", chain, "--json"];
    let (ok, quiet_out, quiet_err) = run(&args, &[]);
    assert!(ok, "{quiet_err}");
    // Not a terminal, no override: nothing.
    assert!(!quiet_err.contains("loading"), "{quiet_err}");
    // Forced from the first instant: one line per phase, in order, and stdout unchanged.
    let (ok, out, err) = run(&args, &[("SEATDYN_PROGRESS", "0")]);
    assert!(ok, "{err}");
    assert_eq!(out, quiet_out, "progress changed stdout");
    let phases: Vec<&str> = err
        .lines()
        .filter_map(|l| l.strip_prefix(&format!("loading {chain}: ")))
        .map(|l| l.rsplit_once(" (").map_or(l, |(p, _)| p))
        .collect();
    assert_eq!(
        phases,
        [
            "reading the spec",
            "element table",
            "symbolic matrices",
            "well-posedness check"
        ],
        "{err}"
    );
    // A threshold the load never reaches: nothing.
    let (_, _, err) = run(&args, &[("SEATDYN_PROGRESS", "1000")]);
    assert!(!err.contains("loading"), "{err}");
    // Under gravity the equilibrium is a phase too; `--quiet` silences all of them.
    let gravity = ["--gravity", "matrices", "case3-21", "--json"];
    let (_, _, err) = run(&gravity, &[("SEATDYN_PROGRESS", "0")]);
    assert!(
        err.contains("loading case3-21: static equilibrium under gravity"),
        "{err}"
    );
    let quiet = ["ride", "case3-21", "--duration-s", "1", "--quiet", "--json"];
    let (_, _, err) = run(&quiet, &[("SEATDYN_PROGRESS", "0")]);
    assert!(!err.contains("loading"), "{err}");
    let _ = std::fs::remove_dir_all(Path::new(chain).parent().unwrap());
}
