//! Reading the files the user names, bounded: the CLI's half of model loading (the
//! embedded specs and how they combine with the disk are `seatdyn_app::specs`).

use std::path::Path;

/// The largest spec file read: the shipped human model is 20 kB.
pub const MAX_SPEC_BYTES: u64 = 4 << 20;
/// The largest CSV (road PSD, measured record) read: 16 Mi samples of three columns.
pub const MAX_CSV_BYTES: u64 = 1 << 30;

/// The reader the CLI gives the application layer: a spec file from disk, bounded.
pub fn read_spec(p: &Path) -> std::io::Result<String> {
    read_bounded(p, MAX_SPEC_BYTES)
}

/// Read a regular file of at most `limit` bytes as UTF-8. Devices, pipes and folders are
/// refused before reading (`/dev/zero` would never end), and a file that grows past the
/// limit while read is refused too.
pub fn read_bounded(p: &Path, limit: u64) -> std::io::Result<String> {
    use std::io::{Error, ErrorKind, Read};
    let meta = std::fs::metadata(p)?;
    if !meta.is_file() {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            "not a regular file (a device, pipe or folder)",
        ));
    }
    let too_big = || {
        Error::new(
            ErrorKind::InvalidInput,
            format!("larger than {} MiB", limit >> 20),
        )
    };
    if meta.len() > limit {
        return Err(too_big());
    }
    let mut bytes = Vec::new();
    std::fs::File::open(p)?
        .take(limit + 1)
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > limit {
        return Err(too_big());
    }
    String::from_utf8(bytes)
        .map_err(|e| Error::new(ErrorKind::InvalidData, format!("not UTF-8 text: {e}")))
}
