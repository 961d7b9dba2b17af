//! A minimal ZIP writer (PKWARE APPNOTE 6.3: stored entries, CRC-32, no ZIP64), enough for
//! an FMU and byte-reproducible: every entry is dated 1980-01-01 00:00.

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), as ZIP requires.
pub fn crc32(data: &[u8]) -> u32 {
    let mut table = [0u32; 256];
    for (i, t) in table.iter_mut().enumerate() {
        let mut c = i as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
        *t = c;
    }
    !data.iter().fold(!0u32, |c, &b| {
        table[((c ^ b as u32) & 0xFF) as usize] ^ (c >> 8)
    })
}

/// One file of the archive: its path (with `/`), contents and whether it is executable.
pub struct Entry {
    pub path: String,
    pub data: Vec<u8>,
    pub executable: bool,
}

/// Entries or sizes beyond the classic format's 4 GiB and 65535-entry limits.
#[derive(Debug, Clone, PartialEq)]
pub struct TooLarge;

/// DOS date of 1980-01-01 (the format's epoch); the time is 00:00:00.
const DOS_DATE: u16 = (1 << 5) | 1;

/// The archive's bytes.
pub fn archive(entries: &[Entry]) -> Result<Vec<u8>, TooLarge> {
    let mut out: Vec<u8> = Vec::new();
    let mut central: Vec<u8> = Vec::new();
    let u32_of = |n: usize| u32::try_from(n).map_err(|_| TooLarge);
    for e in entries {
        let offset = u32_of(out.len())?;
        let size = u32_of(e.data.len())?;
        let name = e.path.as_bytes();
        let name_len = u16::try_from(name.len()).map_err(|_| TooLarge)?;
        let crc = crc32(&e.data);
        // Local file header.
        out.extend(0x0403_4b50u32.to_le_bytes());
        for v in [20u16, 0, 0, 0, DOS_DATE] {
            out.extend(v.to_le_bytes());
        }
        for v in [crc, size, size] {
            out.extend(v.to_le_bytes());
        }
        out.extend(name_len.to_le_bytes());
        out.extend(0u16.to_le_bytes());
        out.extend(name);
        out.extend(&e.data);
        // Central directory header: made by Unix (3), version 2.0, with the file mode.
        central.extend(0x0201_4b50u32.to_le_bytes());
        for v in [0x0314u16, 20, 0, 0, 0, DOS_DATE] {
            central.extend(v.to_le_bytes());
        }
        for v in [crc, size, size] {
            central.extend(v.to_le_bytes());
        }
        for v in [name_len, 0, 0, 0, 0] {
            central.extend(v.to_le_bytes());
        }
        let mode: u32 = if e.executable { 0o100755 } else { 0o100644 };
        central.extend((mode << 16).to_le_bytes());
        central.extend(offset.to_le_bytes());
        central.extend(name);
    }
    let count = u16::try_from(entries.len()).map_err(|_| TooLarge)?;
    let cd_offset = u32_of(out.len())?;
    let cd_size = u32_of(central.len())?;
    out.extend(central);
    out.extend(0x0605_4b50u32.to_le_bytes());
    for v in [0u16, 0, count, count] {
        out.extend(v.to_le_bytes());
    }
    out.extend(cd_size.to_le_bytes());
    out.extend(cd_offset.to_le_bytes());
    out.extend(0u16.to_le_bytes());
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc32_check_value() {
        // The standard check value of CRC-32/ISO-HDLC (the catalogue's "123456789").
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
    }

    #[test]
    fn archive_layout() {
        let z = archive(&[Entry {
            path: "a.txt".into(),
            data: b"hi".to_vec(),
            executable: false,
        }])
        .unwrap();
        // 30 + 5 + 2 local, 46 + 5 central, 22 end record.
        assert_eq!(z.len(), 37 + 51 + 22);
        assert_eq!(&z[..4], b"PK\x03\x04");
        assert_eq!(&z[z.len() - 22..z.len() - 18], b"PK\x05\x06");
    }
}
