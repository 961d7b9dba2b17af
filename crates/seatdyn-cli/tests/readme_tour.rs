//! The README's five-minute tour stays true: every `$S …` command in it runs and succeeds
//! (from the repository root, as the README says; a report's `--out` goes to a temporary
//! folder instead of the working tree).

use std::path::Path;
use std::process::Command;

#[test]
fn every_tour_command_runs() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let tour = readme
        .split("## Five-minute tour")
        .nth(1)
        .and_then(|t| t.split("```sh").nth(1))
        .and_then(|t| t.split("```").next())
        .expect("the README has a tour block");
    let mut ran = 0;
    for line in tour.lines().filter_map(|l| l.trim().strip_prefix("$S ")) {
        let cmd = line.split(" #").next().unwrap().split('|').next().unwrap();
        let mut args: Vec<String> = cmd.split_whitespace().map(String::from).collect();
        if let Some(i) = args.iter().position(|a| a == "--out") {
            let dir = std::env::temp_dir().join(format!("seatdyn-tour-{}", std::process::id()));
            let _ = std::fs::remove_dir_all(&dir);
            args[i + 1] = dir.to_string_lossy().into_owned();
        }
        let out = Command::new(env!("CARGO_BIN_EXE_seatdyn"))
            .args(&args)
            .current_dir(&root)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "README tour `{line}` failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        ran += 1;
    }
    assert!(ran >= 10, "the tour has its commands ({ran})");
}
