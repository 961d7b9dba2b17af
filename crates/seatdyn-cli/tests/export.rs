//! `seatdyn export`: every format is run in the tool it is for — the Python module imported
//! by python3 (numpy), the function files run by GNU Octave, the FMU validated and simulated
//! by FMPy — and the numbers it gives there are compared with seatdyn's own (`matrices
//! --json`, `frf`). A missing tool fails the test (`.ci/run` installs them); none is skipped.

use crate::common;

use common::{json, seatdyn};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A fresh temporary folder for one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("seatdyn-export-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs an outside tool; a tool that is not installed fails the test, naming it.
fn tool(program: &str, args: &[&str], dir: &Path) -> String {
    let out = Command::new(program)
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| {
            panic!("`{program}` is needed for this test and could not be run ({e}); .ci/run installs it")
        });
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{program} {args:?} failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

fn export(model: &str, format: &str, out: &Path, extra: &[&str]) -> Vec<String> {
    let mut args = vec![
        "export",
        model,
        "--format",
        format,
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend(extra);
    let (ok, stdout, err) = seatdyn(&args);
    assert!(ok, "seatdyn {args:?}: {err}");
    stdout.lines().map(String::from).collect()
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect()
}

/// `got` equals `want` to `tol` relative to the largest entry of `want`.
fn assert_close(what: &str, got: &[Vec<f64>], want: &[Vec<f64>], tol: f64) {
    assert_eq!(got.len(), want.len(), "{what}: rows");
    let scale = want
        .iter()
        .flatten()
        .fold(0.0f64, |m, x| m.max(x.abs()))
        .max(f64::MIN_POSITIVE);
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert_eq!(g.len(), w.len(), "{what}: columns of row {i}");
        for (j, (a, b)) in g.iter().zip(w).enumerate() {
            assert!(
                (a - b).abs() <= tol * scale,
                "{what}[{i}][{j}]: {a} vs {b} (scale {scale})"
            );
        }
    }
}

/// The first parameter of a role (`models --json` does not list parameters; the JSON
/// export does, from the spec).
fn param_of(export_json: &Value, role: &str) -> (String, f64) {
    let p = export_json["params"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["role"] == role)
        .unwrap();
    (
        p["name"].as_str().unwrap().to_string(),
        p["default"].as_f64().unwrap(),
    )
}

/// The cases each tool is checked on: defaults, and a stiffness and a mass changed.
fn cases(model: &str, dir: &Path) -> (Value, Vec<Vec<String>>) {
    let j = dir.join(format!("{model}.json"));
    export(model, "json", &j, &[]);
    let e: Value = serde_json::from_str(&std::fs::read_to_string(&j).unwrap()).unwrap();
    let (k, kv) = param_of(&e, "translational stiffness");
    let (m, mv) = param_of(&e, "mass");
    let overrides = vec![
        vec![],
        vec![format!("{k}={}", kv * 0.37), format!("{m}={}", mv * 1.9)],
    ];
    (e, overrides)
}

/// The frequency at which each tool's state space, driven by `z0` alone, is checked against
/// `seatdyn frf --input z0`.
const CHECK_HZ: f64 = 3.0;

/// seatdyn's matrices, (through the JSON export) state space, and `|frf|` to `z0` at
/// [`CHECK_HZ`] of every DOF, for these overrides.
fn reference(model: &str, overrides: &[String], dir: &Path) -> (Value, Value, Vec<f64>) {
    let mut args = vec!["matrices", model, "--json"];
    for o in overrides {
        args.extend(["--param", o.as_str()]);
    }
    let m = json(&args);
    let params: Vec<&str> = overrides.iter().map(String::as_str).collect();
    let f = frf_z0(model, CHECK_HZ, &params);
    let h: Vec<f64> = m["dof"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| {
            let c = &f["response"][d.as_str().unwrap()][0];
            c[0].as_f64().unwrap().hypot(c[1].as_f64().unwrap())
        })
        .collect();
    let j = dir.join("ref.json");
    let extra: Vec<&str> = overrides
        .iter()
        .flat_map(|o| ["--param", o.as_str()])
        .collect();
    export(model, "json", &j, &extra);
    let e = serde_json::from_str(&std::fs::read_to_string(&j).unwrap()).unwrap();
    (m, e, h)
}

/// The tool's printout `NAME` then rows of numbers, as matrices by name.
fn parse_dump(text: &str) -> std::collections::HashMap<String, Vec<Vec<f64>>> {
    let mut out = std::collections::HashMap::new();
    let mut cur: Option<String> = None;
    for line in text.lines().map(str::trim).filter(|l| !l.is_empty()) {
        if let Some(name) = line.strip_prefix("== ") {
            cur = Some(name.to_string());
            out.insert(name.to_string(), Vec::new());
        } else if let Some(c) = &cur {
            let row: Vec<f64> = line
                .split_whitespace()
                .map(|x| x.parse().unwrap_or_else(|_| panic!("{c}: `{x}`")))
                .collect();
            out.get_mut(c).unwrap().push(row);
        }
    }
    out
}

/// The tool's matrices and state space equal seatdyn's, and its state space driven by `z0`
/// alone (`|C (jωI − A)⁻¹ B[:, z0]|`, computed by the tool as `ss_H`) gives `seatdyn frf`.
fn check_against_seatdyn(tool_name: &str, dump: &str, m: &Value, e: &Value, frf: &[f64]) {
    let got = parse_dump(dump);
    let h = &got["ss_H"][0];
    // Norm-wise: `frf` takes the modal path, the tool a dense solve; a DOF that barely moves
    // agrees to rounding of the largest response, not of its own.
    let scale = frf.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    for (i, want) in frf.iter().enumerate() {
        assert!(
            (h[i] - want).abs() <= 1e-9 * scale,
            "{tool_name}: state space driven by z0 alone, DOF {i}: {} vs frf {want}",
            h[i]
        );
    }
    for k in ["M", "C", "K", "f_c"] {
        assert_close(&format!("{tool_name} {k}"), &got[k], &matrix(&m[k]), 1e-12);
    }
    for k in ["A", "B", "C", "D"] {
        let g = &got[&format!("ss_{k}")];
        let w = matrix(&e["state_space"][k]);
        if w.iter().flatten().all(|x| *x == 0.0) {
            assert!(
                g.iter().flatten().all(|x| *x == 0.0),
                "{tool_name} {k} is zero"
            );
        } else {
            assert_close(&format!("{tool_name} state space {k}"), g, &w, 1e-12);
        }
    }
}

const PY_DUMP: &str = r#"
import sys, importlib
sys.path.insert(0, ".")
mod = importlib.import_module(sys.argv[1])
kw = {a.split("=")[0]: float(a.split("=")[1]) for a in sys.argv[2:]}
m = mod.matrices(**kw)
ss = dict(zip("ABCD", mod.state_space(**kw)))
for k in ["M", "C", "K", "f_c"]:
    print("==", k)
    for row in m[k]:
        print(" ".join(repr(float(x)) for x in row))
for k, v in ss.items():
    print("== ss_" + k)
    for row in v:
        print(" ".join(repr(float(x)) for x in row))
A, B, C = ss["A"], ss["B"], ss["C"]
s = 2j * np.pi * float(HZ)
H = C @ np.linalg.solve(s * np.eye(A.shape[0]) - A, B[:, 1])
print("== ss_H")
print(" ".join(repr(float(abs(x))) for x in H))
"#;

#[test]
fn python_module_matches_seatdyn() {
    let dir = scratch("python");
    let script = PY_DUMP.replace("HZ", &CHECK_HZ.to_string()).replace(
        "import sys, importlib",
        "import sys, importlib\nimport numpy as np",
    );
    std::fs::write(dir.join("dump.py"), script).unwrap();
    for model in ["case3-21", "boileau-rakheja4-suspension", "coermann1-hard"] {
        let (e0, overrides) = cases(model, &dir);
        let written = export(model, "python", &dir, &[]);
        let module = Path::new(&written[0])
            .file_stem()
            .unwrap()
            .to_str()
            .unwrap()
            .to_string();
        for o in &overrides {
            let (m, e, h) = reference(model, o, &dir);
            let mut args = vec!["dump.py", module.as_str()];
            args.extend(o.iter().map(String::as_str));
            let dump = tool("python3", &args, &dir);
            check_against_seatdyn("python", &dump, &m, &e, &h);
        }
        // The contract's names, the defaults, and a clear error for an unknown parameter.
        let check = format!(
            "import sys; sys.path.insert(0, '.'); import {module} as m\n\
             assert list(m.DOF_NAMES) == {dofs}, m.DOF_NAMES\n\
             assert m.PARAMS == {{{params}}}, m.PARAMS\n\
             assert list(m.OUTPUT_NAMES) == {outputs}\n\
             try:\n    m.matrices(no_such_param=1.0)\n    raise SystemExit('no error')\n\
             except TypeError as err:\n    assert 'no_such_param' in str(err), err\n    print('ok')\n",
            dofs = e0["dof"],
            outputs = e0["outputs"],
            params = e0["params"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| format!("{}: {:?}", p["name"], p["default"].as_f64().unwrap()))
                .collect::<Vec<_>>()
                .join(", ")
        );
        std::fs::write(dir.join("check.py"), check).unwrap();
        assert_eq!(tool("python3", &["check.py"], &dir).trim(), "ok", "{model}");
    }
}

/// An Octave script printing the matrices and the state space of `module` for the struct
/// built from `overrides`.
fn octave_dump(module: &str, overrides: &[String]) -> String {
    let mut s = String::from("p = struct();\n");
    for o in overrides {
        let (k, v) = o.split_once('=').unwrap();
        s.push_str(&format!("p.{k} = {v};\n"));
    }
    s.push_str(&format!(
        "[M, C, K, f_c] = {module}_matrices(p);\n[A, B, Cy, D, names] = {module}_state_space(p);\n"
    ));
    for (name, var) in [
        ("M", "M"),
        ("C", "C"),
        ("K", "K"),
        ("f_c", "f_c"),
        ("ss_A", "A"),
        ("ss_B", "B"),
        ("ss_C", "Cy"),
        ("ss_D", "D"),
    ] {
        s.push_str(&format!(
            "printf('== {name}\\n'); for i = 1:rows({var}), printf('%.17g ', {var}(i, :)); printf('\\n'); end\n"
        ));
    }
    s.push_str(&format!(
        "H = Cy * ((2i * pi * {CHECK_HZ} * eye(rows(A)) - A) \\ B(:, 2));\n\
         printf('== ss_H\\n'); printf('%.17g ', abs(H)); printf('\\n');\n"
    ));
    s.push_str("printf('== outputs\\n'); printf('%s\\n', names.OutputName{:});\n");
    s
}

#[test]
fn octave_functions_match_seatdyn() {
    let dir = scratch("octave");
    for model in ["case3-21", "allen2-suspension", "wei-griffin1-hard"] {
        let (e0, overrides) = cases(model, &dir);
        let written = export(model, "matlab", &dir, &[]);
        assert_eq!(written.len(), 3, "{written:?}");
        let module = seatdyn_module(model);
        for o in &overrides {
            let (m, e, h) = reference(model, o, &dir);
            std::fs::write(dir.join("dump.m"), octave_dump(&module, o)).unwrap();
            let out = tool("octave-cli", &["--no-gui", "--quiet", "dump.m"], &dir);
            let (numbers, names) = out.split_once("== outputs").unwrap();
            check_against_seatdyn("octave", numbers, &m, &e, &h);
            let want: Vec<&str> = e0["outputs"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_str().unwrap())
                .collect();
            assert_eq!(names.split_whitespace().collect::<Vec<_>>(), want);
        }
        // An empty struct and no argument give the defaults; an unknown field is an error.
        std::fs::write(
            dir.join("errors.m"),
            format!(
                "a = {module}_matrices(struct()); b = {module}_matrices(); assert(isequal(a, b));\n\
                 try\n  {module}_matrices(struct('no_such_param', 1)); disp('no error');\n\
                 catch err\n  disp(err.message);\nend\n"
            ),
        )
        .unwrap();
        let out = tool("octave-cli", &["--no-gui", "--quiet", "errors.m"], &dir);
        assert!(out.contains("has no parameter no_such_param"), "{out}");
    }
}

fn seatdyn_module(model: &str) -> String {
    model.replace('-', "_")
}

const FMPY: &str = r#"
import json, sys, zipfile
import numpy as np
import fmpy
from fmpy.validation import validate_fmu

path, f_hz, outputs = sys.argv[1], float(sys.argv[2]), sys.argv[3].split(",")
start = json.loads(sys.argv[4])
names = zipfile.ZipFile(path).namelist()
problems = validate_fmu(path)
w, amp, stop = 2 * np.pi * f_hz, 1e-3, 30.0
t = np.linspace(0.0, stop, int(stop * 1000) + 1)
# The floor displacement z0 alone: the FMU's only inputs are x0 and z0.
u = np.zeros(len(t), dtype=[("time", float), ("x0", float), ("z0", float)])
u["time"] = t
u["z0"] = amp * np.sin(w * t)
result = {"files": names, "problems": problems}
for kind in ["ModelExchange", "CoSimulation"]:
    r = fmpy.simulate_fmu(path, fmi_type=kind, stop_time=stop, output_interval=1e-3, input=u,
                          output=outputs, start_values=start)
    sel = r["time"] >= stop - 8.0
    tt = r["time"][sel]
    X = np.column_stack([np.sin(w * tt), np.cos(w * tt), np.ones(len(tt))])
    result[kind] = {}
    for o in outputs:
        c = np.linalg.lstsq(X, r[o][sel], rcond=None)[0]
        result[kind][o] = float(np.hypot(c[0], c[1]) / amp)
print(json.dumps(result))
"#;

/// `seatdyn frf MODEL --input z0` at one frequency with `--param` overrides, as JSON.
fn frf_z0(model: &str, f_hz: f64, params: &[&str]) -> Value {
    let grid = format!("{f_hz}:{f_hz}:1");
    let mut args = vec![
        "frf",
        model,
        "--input",
        "z0",
        "--freq",
        grid.as_str(),
        "--json",
    ];
    for p in params {
        args.extend(["--param", p]);
    }
    json(&args)
}

/// |H| to z0 at `f_hz` of an output: a DOF's from `seatdyn frf`; a site's from the DOFs'
/// complex responses through the site's row of the exported output matrix.
fn frf_magnitude(model: &str, f_hz: f64, output: &str, params: &[&str], dir: &Path) -> f64 {
    let v = frf_z0(model, f_hz, params);
    let extra: Vec<&str> = params.iter().flat_map(|p| ["--param", p]).collect();
    let h = |dof: &str| {
        let c = &v["response"][dof][0];
        (c[0].as_f64().unwrap(), c[1].as_f64().unwrap())
    };
    if v["response"].get(output).is_some() {
        let (re, im) = h(output);
        return re.hypot(im);
    }
    let j = dir.join("outputs.json");
    export(model, "json", &j, &extra);
    let e: Value = serde_json::from_str(&std::fs::read_to_string(&j).unwrap()).unwrap();
    let k = e["outputs"]
        .as_array()
        .unwrap()
        .iter()
        .position(|o| o == output)
        .unwrap_or_else(|| panic!("{model} has no output {output}"));
    let row = matrix(&e["state_space"]["C"]).swap_remove(k);
    let (mut re, mut im) = (0.0, 0.0);
    for (j, d) in e["dof"].as_array().unwrap().iter().enumerate() {
        let (a, b) = h(d.as_str().unwrap());
        re += row[j] * a;
        im += row[j] * b;
    }
    re.hypot(im)
}

// The FMU in FMPy: the thesis's Case 3, a literature occupant, and a changed stiffness as a
// tunable parameter; one test each, so that their C builds and simulations run side by side.
#[test]
fn fmu_validates_and_its_sine_response_matches_frf() {
    fmu_matches_frf(
        "case3",
        "case3-21",
        4.0,
        "z4,x1,z_st,seat_pan.z,backrest.x",
        None,
    );
}

#[test]
fn fmu_of_a_literature_occupant_matches_frf() {
    fmu_matches_frf(
        "boileau",
        "boileau-rakheja4-suspension",
        2.5,
        "z1,z3,seat_pan.z",
        None,
    );
}

#[test]
fn fmu_with_a_tuned_parameter_matches_frf() {
    fmu_matches_frf("tuned", "case3-21", 2.0, "z4,z_st", Some(("K_sv1", 4000.0)));
}

/// `model`'s FMU validates in FMPy and its ModelExchange and CoSimulation responses to a sine
/// at `f_hz` give `frf`'s magnitude (0.5 %) for each of `dofs`, `start` set as a parameter.
fn fmu_matches_frf(tag: &str, model: &str, f_hz: f64, dofs: &str, start: Option<(&str, f64)>) {
    let dir = scratch(&format!("fmu-{tag}"));
    std::fs::write(dir.join("sim.py"), FMPY).unwrap();
    let fmu = dir.join(format!("{}.fmu", seatdyn_module(model)));
    export(model, "fmu", &fmu, &[]);
    let start_json = match start {
        Some((k, v)) => format!("{{\"{k}\": {v}}}"),
        None => "{}".into(),
    };
    let out = tool(
        "python3",
        &[
            "sim.py",
            fmu.to_str().unwrap(),
            &f_hz.to_string(),
            dofs,
            &start_json,
        ],
        &dir,
    );
    let r: Value = serde_json::from_str(out.lines().last().unwrap()).unwrap();
    assert_eq!(
        r["problems"],
        serde_json::json!([]),
        "{model}: fmpy.validate_fmu"
    );
    let files: Vec<&str> = r["files"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f.as_str().unwrap())
        .collect();
    let id = seatdyn_module(model);
    for f in [
        "modelDescription.xml".to_string(),
        format!("sources/{id}.c"),
        format!("binaries/linux64/{id}.so"),
    ] {
        assert!(files.contains(&f.as_str()), "{model}: {f} in {files:?}");
    }
    let param = start.map(|(k, v)| format!("{k}={v}"));
    let params: Vec<&str> = param.iter().map(String::as_str).collect();
    for dof in dofs.split(',') {
        let want = frf_magnitude(model, f_hz, dof, &params, &dir);
        for kind in ["ModelExchange", "CoSimulation"] {
            let got = r[kind][dof].as_f64().unwrap();
            assert!(
                ((got - want) / want).abs() < 0.005,
                "{model} {kind} {dof} at {f_hz} Hz: FMU {got} vs frf {want}"
            );
        }
    }
}

/// The JSON export's state space is eq. 3.5 of its own M, C, K, f_c (M·A₂₁ = −K, M·A₂₂ = −C,
/// M·B₂ = f_c, A₁₂ = I), its symbolic entries give its numbers, and its CSV holds the same
/// numbers with units.
#[test]
fn json_and_csv_hold_the_state_space_with_names_and_units() {
    let dir = scratch("json");
    let model = "case3-21";
    let j = dir.join("m.json");
    export(model, "json", &j, &[]);
    let e: Value = serde_json::from_str(&std::fs::read_to_string(&j).unwrap()).unwrap();
    let m = json(&["matrices", model, "--json"]);
    assert_eq!(e["dof"], m["dof"]);
    for k in ["M", "C", "K", "f_c"] {
        assert_eq!(e[k], m[k], "{k} as `seatdyn matrices` prints it");
    }
    let n = e["dof"].as_array().unwrap().len();
    let (mm, a, b) = (
        matrix(&e["M"]),
        matrix(&e["state_space"]["A"]),
        matrix(&e["state_space"]["B"]),
    );
    let times_m = |x: &[Vec<f64>], col0: usize, cols: usize| -> Vec<Vec<f64>> {
        (0..n)
            .map(|i| {
                (0..cols)
                    .map(|j| (0..n).map(|k| mm[i][k] * x[n + k][col0 + j]).sum())
                    .collect()
            })
            .collect()
    };
    let neg = |x: Vec<Vec<f64>>| -> Vec<Vec<f64>> {
        x.into_iter()
            .map(|r| r.into_iter().map(|v| -v).collect())
            .collect()
    };
    assert_close("M A21", &times_m(&a, 0, n), &neg(matrix(&e["K"])), 1e-12);
    assert_close("M A22", &times_m(&a, n, n), &neg(matrix(&e["C"])), 1e-12);
    // B = [[G], [M⁻¹ (F_d − C G)]], G = M⁻¹ F_r (f_c = [F_d, F_r]): M·G = F_r and
    // M·B₂ + C·G = F_d.
    let f_c = matrix(&e["f_c"]);
    let cd = matrix(&e["C"]);
    let m_g: Vec<Vec<f64>> = (0..n)
        .map(|i| {
            (0..2)
                .map(|j| (0..n).map(|k| mm[i][k] * b[k][j]).sum())
                .collect()
        })
        .collect();
    let f_r: Vec<Vec<f64>> = f_c.iter().map(|r| r[2..4].to_vec()).collect();
    assert_close("M G", &m_g, &f_r, 1e-12);
    let m_b2_c_g: Vec<Vec<f64>> = times_m(&b, 0, 2)
        .into_iter()
        .enumerate()
        .map(|(i, r)| {
            r.into_iter()
                .enumerate()
                .map(|(j, v)| v + (0..n).map(|k| cd[i][k] * b[k][j]).sum::<f64>())
                .collect()
        })
        .collect();
    let f_d: Vec<Vec<f64>> = f_c.iter().map(|r| r[0..2].to_vec()).collect();
    assert_close("M B2 + C G", &m_b2_c_g, &f_d, 1e-12);
    for (i, row) in a.iter().take(n).enumerate() {
        for jj in 0..n {
            assert_eq!(row[n + jj], if i == jj { 1.0 } else { 0.0 });
            assert_eq!(row[jj], 0.0);
        }
    }
    // The contract (issue 26): the state space's inputs are the floor displacements.
    assert_eq!(e["inputs"], serde_json::json!(["x0", "z0"]));
    assert_eq!(e["state_space"]["inputs"], serde_json::json!(["x0", "z0"]));
    assert_eq!(
        e["f_c_columns"],
        serde_json::json!(["x0", "z0", "x0_dot", "z0_dot"])
    );
    assert_eq!(e["state_space"]["states"], e["states"]);
    assert_eq!(e["states"].as_array().unwrap().len(), 2 * n);
    // Units follow the DOF kinds: th1 is a rotation, z1 a translation.
    let th1 = e["dof"]
        .as_array()
        .unwrap()
        .iter()
        .position(|d| d == "th1")
        .unwrap();
    let z1 = e["dof"]
        .as_array()
        .unwrap()
        .iter()
        .position(|d| d == "z1")
        .unwrap();
    assert_eq!(e["units"]["K"][th1][th1], "N m/rad");
    assert_eq!(e["units"]["K"][z1][z1], "N/m");
    assert_eq!(e["units"]["M"][th1][th1], "kg m^2");
    assert_eq!(e["units"]["C"][z1][z1], "N s/m");
    assert_eq!(e["units"]["f_c"][z1][3], "N s/m");
    // The symbolic entries give M, C, K, f_c again at the defaults.
    let defaults: Vec<f64> = e["params"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["default"].as_f64().unwrap())
        .collect();
    let names: Vec<&str> = e["params"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["name"].as_str().unwrap())
        .collect();
    for k in ["M", "C", "K", "f_c"] {
        let sym = &e["symbolic"][k];
        let mut dense = vec![vec![0.0; sym["cols"].as_u64().unwrap() as usize]; n];
        for en in sym["entries"].as_array().unwrap() {
            let v: f64 = en["terms"]
                .as_array()
                .unwrap()
                .iter()
                .map(|t| {
                    let i = names.iter().position(|p| *p == t["param"]).unwrap();
                    t["coef"].as_f64().unwrap() * defaults[i]
                })
                .sum();
            dense[en["row"].as_u64().unwrap() as usize][en["col"].as_u64().unwrap() as usize] = v;
        }
        assert_close(&format!("symbolic {k}"), &dense, &matrix(&e[k]), 1e-13);
    }

    let c = dir.join("m.csv");
    export(model, "csv", &c, &[]);
    let text = std::fs::read_to_string(&c).unwrap();
    assert!(text.is_ascii());
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("matrix,row,col,row_name,col_name,value,unit")
    );
    let mut count = 0;
    for line in lines {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 7, "{line}");
        let (i, jj): (usize, usize) = (f[1].parse().unwrap(), f[2].parse().unwrap());
        let v: f64 = f[5].parse().unwrap();
        let want = match f[0].strip_prefix("state_space.") {
            Some(k) => &e["state_space"][k],
            None => &e[f[0]],
        };
        // serde_json's default parser may round the last bit (no `float_roundtrip`), so one
        // ulp apart is the same number here; Rust's own parse of the CSV text is exact.
        let w = want[i - 1][jj - 1].as_f64().unwrap();
        assert!((v - w).abs() <= 2.0 * f64::EPSILON * w.abs(), "{line}: {w}");
        let unit_key = f[0];
        assert_eq!(f[6], e["units"][unit_key][i - 1][jj - 1], "{line}");
        count += 1;
    }
    let outputs = e["outputs"].as_array().unwrap().len();
    assert_eq!(
        count,
        3 * n * n + 4 * n + 4 * n * n + 4 * n + outputs * (2 * n + 2)
    );
}

#[test]
fn bad_requests_get_clear_errors() {
    let dir = scratch("errors");
    let out = dir.to_str().unwrap();
    for (args, needle) in [
        (
            vec!["export", "case3-21", "--format", "simulink", "--out", out],
            "--format",
        ),
        (
            vec![
                "export",
                "no-such-model",
                "--format",
                "python",
                "--out",
                out,
            ],
            "neither a built-in model",
        ),
        (
            vec![
                "export", "case3-21", "--format", "json", "--out", out, "--param", "K_nope=1",
            ],
            "no parameter `K_nope`",
        ),
        (
            vec!["export", "case3-21", "--format", "matlab", "--out", "-"],
            "--out",
        ),
        (
            vec!["export", "case3-21", "--format", "fmu", "--out", "-"],
            "--out",
        ),
        (
            vec![
                "--gravity",
                "export",
                "case3-21",
                "--format",
                "json",
                "--out",
                out,
            ],
            "--gravity",
        ),
        (
            vec![
                "export",
                "model-spec/examples/half-car-seat.yaml",
                "--format",
                "json",
                "--out",
                out,
            ],
            "named inputs",
        ),
    ] {
        let (ok, _, err) = seatdyn(&args);
        assert!(!ok && err.contains(needle), "{args:?}: {err}");
    }
    // No C compiler: the FMU says what it needs instead of failing obscurely.
    let o = Command::new(env!("CARGO_BIN_EXE_seatdyn"))
        .args(["export", "case3-21", "--format", "fmu", "--out", out])
        .env("CC", "/nonexistent/cc")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("C compiler"), "{err}");
}

const ALL_PY: &str = r#"
import importlib, json, sys
import numpy as np
from fmpy.validation import validate_fmu
sys.path.insert(0, ".")
for name in sys.argv[1:]:
    mod = importlib.import_module(name)
    ref = json.load(open(name + ".json"))
    got = mod.matrices()
    for k in ["M", "C", "K", "f_c"]:
        want = np.array(ref[k])
        err = np.max(np.abs(got[k] - want)) / max(np.max(np.abs(want)), 1e-300)
        assert err <= 1e-12, (name, k, err)
    A, B, C, D = mod.state_space()
    for k, v in zip("ABCD", (A, B, C, D)):
        want = np.array(ref["state_space"][k])
        err = np.max(np.abs(v - want)) / max(np.max(np.abs(want)), 1e-300)
        assert err <= 1e-12 or not want.any() and not v.any(), (name, k, err)
    problems = validate_fmu(name + ".fmu")
    assert problems == [], (name, problems)
print("ok", len(sys.argv) - 1)
"#;

/// Every built-in model, and one read from a spec in a temporary folder, exports in every
/// format; the Python modules give the JSON export's numbers and every FMU validates.
#[test]
fn every_model_exports_in_every_format() {
    let dir = scratch("every");
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let copy = dir.join("specs");
    copy_tree(&root.join("model-spec"), &copy);
    // A description that would end or escape a C comment, a Python docstring, a MATLAB
    // string or format, or an XML attribute, were it pasted in raw.
    let spec = copy.join("models/wei-griffin2-hard.yaml");
    let text = std::fs::read_to_string(&spec).unwrap();
    let hostile = r#"description: 'W&G <2> it''s 100% */ """ \ back\slash θ'"#;
    let text = text
        .lines()
        .map(|l| {
            if l.starts_with("description:") {
                hostile
            } else {
                l
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    std::fs::write(&spec, text).unwrap();
    let mut models: Vec<String> = json(&["models", "--json"])
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["name"].as_str().unwrap().to_string())
        .collect();
    models.push(
        copy.join("models/wei-griffin2-hard.yaml")
            .to_string_lossy()
            .into_owned(),
    );
    let mut modules = Vec::new();
    for model in &models {
        // A spec path exports under its model name, like a built-in.
        let json_out = export(model, "json", &dir, &[]);
        let module = Path::new(&json_out[0])
            .file_stem()
            .unwrap()
            .to_str()
            .unwrap()
            .to_string();
        for f in ["python", "fmu", "csv"] {
            export(model, f, &dir, &[]);
        }
        export(model, "matlab", &dir.join("octave"), &[]);
        modules.push(module);
    }
    // The temporary spec shadows the built-in of the same name: the same model.
    assert_eq!(modules.last().unwrap(), "wei_griffin2_hard");
    std::fs::write(dir.join("all.py"), ALL_PY).unwrap();
    let mut args = vec!["all.py"];
    args.extend(modules.iter().map(String::as_str));
    let out = tool("python3", &args, &dir);
    assert_eq!(out.trim(), format!("ok {}", models.len()));
    let mut script = String::new();
    for m in &modules {
        script.push_str(&format!(
            "ref = jsondecode(fileread('../{m}.json')); [M, C, K, f_c] = {m}_matrices(); \
             assert(norm(K - ref.K, 1) <= 1e-12 * norm(ref.K, 1)); \
             [A, B, Cy, D, names] = {m}_state_space(); \
             assert(isequal(size(Cy), [numel(names.OutputName), 2 * size(M, 1)]));\n"
        ));
    }
    script.push_str("disp('done');\n");
    std::fs::write(dir.join("octave/check_every.m"), script).unwrap();
    let out = tool(
        "octave-cli",
        &["--no-gui", "--quiet", "check_every.m"],
        &dir.join("octave"),
    );
    assert_eq!(out.trim(), "done");
}

fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            copy_tree(&p, &to.join(e.file_name()));
        } else {
            std::fs::copy(&p, to.join(e.file_name())).unwrap();
        }
    }
}

/// The one-mass occupant of Wei & Griffin (1998), thesis §1.3 (m = 43.4 kg, k = 44130 N/m,
/// c = 1485 N s/m on a rigid seat): the FMU's sine response against the closed-form base
/// transmissibility |H| = √((k² + (cω)²) / ((k − mω²)² + (cω)²)), below, near and above
/// resonance (f_n = 5.07 Hz).
#[test]
fn fmu_one_mass_occupant_matches_the_closed_form() {
    let dir = scratch("fmu-closed-form");
    std::fs::write(dir.join("sim.py"), FMPY).unwrap();
    let fmu = dir.join("wg1.fmu");
    export("wei-griffin1-hard", "fmu", &fmu, &[]);
    let (m, k, c) = (43.4, 44130.0, 1485.0);
    for f_hz in [2.0, 5.0, 9.0] {
        let w = 2.0 * std::f64::consts::PI * f_hz;
        let want = ((k * k + (c * w).powi(2)) / ((k - m * w * w).powi(2) + (c * w).powi(2))).sqrt();
        let out = tool(
            "python3",
            &[
                "sim.py",
                fmu.to_str().unwrap(),
                &f_hz.to_string(),
                "z1",
                "{}",
            ],
            &dir,
        );
        let r: Value = serde_json::from_str(out.lines().last().unwrap()).unwrap();
        for kind in ["ModelExchange", "CoSimulation"] {
            let got = r[kind]["z1"].as_f64().unwrap();
            assert!(
                ((got - want) / want).abs() < 0.005,
                "{kind} at {f_hz} Hz: FMU {got} vs closed form {want}"
            );
        }
    }
}
