//! Large outputs on stdout: one buffer on the locked stream. Rust's stdout is line-buffered
//! (a kilobyte at most between writes), so a 2000-DOF model's 144 MB of `matrices` text
//! spent most of its 8.3 s in writes (issue 27 item 20).

use std::io::{BufWriter, StdoutLock, Write};

/// A buffered writer on the locked stdout; flush it with [`done`].
pub fn buffered() -> BufWriter<StdoutLock<'static>> {
    BufWriter::with_capacity(1 << 16, std::io::stdout().lock())
}

/// Flush `out`, with the error (a closed pipe, a full disk) as the CLI's message.
pub fn done(mut out: impl Write) -> Result<(), String> {
    out.flush().map_err(write_error)
}

/// The message for a failed write to stdout.
pub fn write_error(e: impl std::fmt::Display) -> String {
    format!("writing the output: {e}")
}

/// `v` as JSON and a newline, written as it is serialised (no document held in memory).
pub fn json<T: serde::Serialize + ?Sized>(v: &T, pretty: bool) -> Result<(), String> {
    let mut out = buffered();
    if pretty {
        serde_json::to_writer_pretty(&mut out, v)
    } else {
        serde_json::to_writer(&mut out, v)
    }
    .map_err(write_error)?;
    writeln!(out).map_err(write_error)?;
    done(out)
}
