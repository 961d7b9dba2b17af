//! Embeds the commit the binary is built from (`SEATDYN_COMMIT`), for the report's footer.
//! Outside a git checkout (a crate tarball) the commit is `unknown`. Reruns only when the
//! checked-out commit changes (the files git keeps HEAD and the branch in), so an ordinary
//! edit does not rebuild the binary for it.

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
        .filter(|s| !s.is_empty())
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let commit = git(&["rev-parse", "--short=12", "HEAD"]).unwrap_or_else(|| "unknown".into());
    println!("cargo:rustc-env=SEATDYN_COMMIT={commit}");
    let mut watched = vec!["HEAD".to_string(), "packed-refs".to_string()];
    if let Some(branch) = git(&["symbolic-ref", "-q", "HEAD"]) {
        watched.push(branch);
    }
    for w in watched {
        if let Some(path) = git(&["rev-parse", "--git-path", &w]) {
            // Only existing files: a missing one would make cargo rerun this on every build.
            if std::path::Path::new(&path).exists() {
                let abs = std::fs::canonicalize(&path).unwrap_or(path.into());
                println!("cargo:rerun-if-changed={}", abs.display());
            }
        }
    }
}
