//! `cargo xtask test`: the README's test command. The tests run the models in the tools
//! they are exported for (GNU Octave, a C compiler for the FMU, numpy, python-control,
//! FMPy) and lay the report out in headless Chromium, and they fail, not skip, when one is
//! missing. So this command first provides them — Python packages in a project venv
//! (`target/test-venv`, never the system Python), system packages by `apt-get` where it can
//! (as root), otherwise one line naming the command to run — then runs
//! `cargo test --workspace --release` with the venv first on `PATH`.
//!
//! `cargo xtask bless` re-records the report fixtures through the same cargo.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode, Stdio};

/// Python packages the tests import (exports run in numpy, python-control, FMPy; scipy for
/// the fitting and simulation baselines).
const PY_PACKAGES: [&str; 5] = ["numpy", "scipy", "control", "fmpy", "pytest"];
/// The import names of [`PY_PACKAGES`], to see whether a Python already has them.
const PY_IMPORTS: &str = "import numpy, scipy, control, fmpy, pytest";

/// A program the tests run, and the Debian package that provides it.
struct SystemTool {
    program: &'static str,
    package: &'static str,
    what: &'static str,
}

const SYSTEM_TOOLS: [SystemTool; 3] = [
    SystemTool {
        program: "octave-cli",
        package: "octave",
        what: "GNU Octave (the MATLAB export's tests)",
    },
    SystemTool {
        program: "cc",
        package: "gcc",
        what: "a C compiler (the FMU export compiles its C source)",
    },
    SystemTool {
        program: "chromium",
        package: "chromium",
        what: "headless Chromium (the report's layout test)",
    },
];

fn found(program: &str) -> bool {
    Command::new("sh")
        .args(["-c", &format!("command -v {program} >/dev/null 2>&1")])
        .status()
        .is_ok_and(|s| s.success())
}

fn ok(cmd: &mut Command) -> bool {
    cmd.status().is_ok_and(|s| s.success())
}

/// Whether `python` imports every package the tests need (silently: a miss is expected).
fn has_packages(python: &Path) -> bool {
    ok(Command::new(python)
        .args(["-c", PY_IMPORTS])
        .stdout(Stdio::null())
        .stderr(Stdio::null()))
}

fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .is_ok_and(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
}

/// Installs the missing system tools with apt-get when it can, else names the command.
fn system_tools() -> Result<(), String> {
    let missing: Vec<&SystemTool> = SYSTEM_TOOLS.iter().filter(|t| !found(t.program)).collect();
    if missing.is_empty() {
        return Ok(());
    }
    let mut packages: Vec<&str> = missing.iter().map(|t| t.package).collect();
    if missing.iter().any(|t| t.program == "cc") {
        packages.push("libc6-dev");
    }
    if missing.iter().any(|t| t.program == "chromium") {
        packages.push("fonts-dejavu-core");
    }
    let line = format!("apt-get install {}", packages.join(" "));
    let names: Vec<&str> = missing.iter().map(|t| t.what).collect();
    if !(found("apt-get") && is_root()) {
        return Err(format!(
            "the tests need {}: install with `sudo {line}` (or your system's package manager), then run `cargo xtask test` again",
            names.join(", ")
        ));
    }
    eprintln!("xtask test: installing {} ({line})", names.join(", "));
    let quiet = |args: &[&str]| {
        ok(Command::new("apt-get")
            .args(args)
            .env("DEBIAN_FRONTEND", "noninteractive"))
    };
    let mut install = vec!["install", "-y", "-qq", "--no-install-recommends"];
    install.extend(&packages);
    if !(quiet(&["update", "-qq"]) && quiet(&install)) {
        return Err(format!("`{line}` failed"));
    }
    Ok(())
}

/// A Python with [`PY_PACKAGES`]: the system's if it has them, else the project venv
/// (created and filled on first use). Returns the folder to put first on `PATH`, if any.
fn python_tools(root: &Path) -> Result<Option<PathBuf>, String> {
    if has_packages(Path::new("python3")) {
        return Ok(None);
    }
    let venv = root.join("target/test-venv");
    let bin = venv.join("bin");
    let python = bin.join("python3");
    if !has_packages(&python) {
        eprintln!(
            "xtask test: installing {} into {} (once)",
            PY_PACKAGES.join(", "),
            venv.display()
        );
        if !python.exists() && !ok(Command::new("python3").args(["-m", "venv"]).arg(&venv)) {
            return Err(
                "python3 cannot create a venv: install it with `sudo apt-get install python3-venv` (Debian, Ubuntu)"
                    .into(),
            );
        }
        let pip = |args: &[&str]| ok(Command::new(&python).args(["-m", "pip"]).args(args));
        if !pip(&["install", "--quiet", "--upgrade", "pip"]) {
            return Err("pip could not run in the test venv".into());
        }
        let mut args = vec!["install", "--quiet"];
        args.extend(PY_PACKAGES);
        if !pip(&args) {
            return Err(format!(
                "pip could not install {} into {}",
                PY_PACKAGES.join(", "),
                venv.display()
            ));
        }
    }
    Ok(Some(bin))
}

/// `cargo xtask test [ARGS…]`: provide the tools, then `cargo test --workspace --release
/// ARGS…`.
pub fn run(root: &Path, extra: &[&str]) -> ExitCode {
    let path_first = match system_tools().and_then(|()| python_tools(root)) {
        Ok(p) => p,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let mut cmd = cargo(root);
    cmd.args(["test", "--release"]);
    // `--workspace` would win over a `-p NAME` in the extra arguments (cargo runs every
    // package then), so a package asked for runs alone.
    if !extra
        .iter()
        .any(|a| *a == "-p" || a.starts_with("--package"))
    {
        cmd.arg("--workspace");
    }
    cmd.args(extra);
    if let Some(bin) = path_first {
        let path = std::env::var_os("PATH").unwrap_or_default();
        let mut dirs = vec![bin];
        dirs.extend(std::env::split_paths(&path));
        cmd.env("PATH", std::env::join_paths(dirs).expect("PATH entries"));
    }
    status(cmd, "the tests")
}

/// Re-records the report fixtures: the acceptance test that holds invariant (d), in bless
/// mode, prints what moved. Running the test (not a copy of it) keeps one comparison.
pub fn bless(root: &Path) -> ExitCode {
    let mut cmd = cargo(root);
    cmd.env("SEATDYN_BLESS", "1")
        .args(["test", "--release", "--quiet", "--test", "acceptance"])
        .args([
            "--",
            "report_expected::default_report_tables_and_figure_data_are_unchanged",
        ])
        .args(["--nocapture", "--test-threads", "1"]);
    if status(cmd, "the bless run of the report") != ExitCode::SUCCESS {
        return ExitCode::FAILURE;
    }
    println!("the Case 3 errata against the thesis's print (tests/fixtures/thesis-errata.yaml):");
    let mut cmd = cargo(root);
    cmd.env("SEATDYN_BLESS", "1")
        .args(["test", "--release", "--quiet", "--test", "acceptance"])
        .args([
            "--",
            "thesis_case3::generated_case3_matches_the_print_or_is_listed_in_the_errata",
        ])
        .args(["--nocapture", "--test-threads", "1"]);
    status(cmd, "the bless run of the errata")
}

fn cargo(root: &Path) -> Command {
    let mut cmd = Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
    cmd.current_dir(root);
    cmd
}

fn status(mut cmd: Command, what: &str) -> ExitCode {
    match cmd.status() {
        Ok(s) if s.success() => ExitCode::SUCCESS,
        Ok(s) => {
            eprintln!("error: {what} failed ({s})");
            ExitCode::FAILURE
        }
        Err(e) => {
            eprintln!("error: could not run cargo: {e}");
            ExitCode::FAILURE
        }
    }
}
