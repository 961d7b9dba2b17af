//! What a long silent phase is doing, on stderr (issue 26 item 5): only when stderr is a
//! terminal, never with `--quiet`, never on stdout (so `--json` output is untouched and a
//! script capturing stderr sees no chatter).

use std::io::IsTerminal;

/// Say on stderr that `what` is under way, unless quiet or stderr is not a terminal.
pub fn phase(quiet: bool, what: &str) {
    if !quiet && std::io::stderr().is_terminal() {
        eprintln!("{what}");
    }
}
