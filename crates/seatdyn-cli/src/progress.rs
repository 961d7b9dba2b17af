//! What a long silent phase is doing, on stderr (issue 26 item 5, issue 27 item 20): only
//! when stderr is a terminal, never with `--quiet`, never on stdout (so `--json` output is
//! untouched and a script capturing stderr sees no chatter).
//!
//! `SEATDYN_PROGRESS=SECONDS` shows a model load's phases as if stderr were a terminal,
//! once the load has run that long (the tests' way in; the default is a terminal and 1 s).

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::{Duration, Instant};

/// `--quiet` of the running command (set once by `main`).
static QUIET: AtomicBool = AtomicBool::new(false);

pub fn set_quiet(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
}

/// Say on stderr that `what` is under way, unless quiet or stderr is not a terminal.
pub fn phase(quiet: bool, what: &str) {
    if !quiet && std::io::stderr().is_terminal() {
        eprintln!("{what}");
    }
}

/// After how long a load's phases are shown, or `None` for never.
fn threshold() -> Option<Duration> {
    if QUIET.load(Ordering::Relaxed) {
        return None;
    }
    match std::env::var("SEATDYN_PROGRESS") {
        Ok(s) => s
            .trim()
            .parse::<f64>()
            .ok()
            .and_then(|s| Duration::try_from_secs_f64(s).ok()),
        Err(_) => std::io::stderr()
            .is_terminal()
            .then_some(Duration::from_secs(1)),
    }
}

/// What the watcher knows of the load: the phase under way, whether the threshold has
/// passed (then every new phase is printed as it starts), whether the load is over.
#[derive(Default)]
struct State {
    phase: Option<String>,
    live: bool,
    done: bool,
}

/// Run `load`, handing it a callback for its phases; once it has run past the threshold,
/// print the phase under way and then each new one, one line each on stderr.
pub fn during_load<T>(what: &str, load: impl FnOnce(&(dyn Fn(&str) + Sync)) -> T) -> T {
    let Some(after) = threshold() else {
        return load(&|_| {});
    };
    let start = Instant::now();
    // A zero threshold is live from the start: the watcher thread might otherwise first see
    // the lock after a fast load has ended, and print nothing.
    let state = Mutex::new(State {
        live: after.is_zero(),
        ..State::default()
    });
    let wake = Condvar::new();
    let line = |phase: &str| {
        eprintln!(
            "loading {what}: {phase} ({:.1} s)",
            start.elapsed().as_secs_f64()
        )
    };
    std::thread::scope(|scope| {
        scope.spawn(|| {
            let guard = state.lock().unwrap_or_else(|e| e.into_inner());
            let (mut s, _) = wake
                .wait_timeout_while(guard, after, |s| !s.done)
                .unwrap_or_else(|e| e.into_inner());
            if !s.done && !s.live {
                s.live = true;
                if let Some(p) = &s.phase {
                    line(p);
                }
            }
        });
        let say = |phase: &str| {
            let mut s = state.lock().unwrap_or_else(|e| e.into_inner());
            s.phase = Some(phase.to_string());
            if s.live {
                line(phase);
            }
        };
        let out = load(&say);
        state.lock().unwrap_or_else(|e| e.into_inner()).done = true;
        wake.notify_all();
        out
    })
}
