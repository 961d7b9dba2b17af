//! An FMI 2.0 FMU for model exchange and co-simulation: [`sources`] gives the C source and
//! `modelDescription.xml`; the caller compiles the C into `binaries/<platform>/<id>.so` and
//! [`package`] zips the lot.
//!
//! Variables (value references in this order): the parameters (tunable, named as in the
//! spec, with units), the inputs `x0, z0, x0_dot, z0_dot`, the DOFs (outputs, also the
//! first half of the continuous states), their rates `<dof>_dot` (locals, the second half),
//! the state derivatives `der(<state>)`, and the tagged sites' `<tag>_x`, `<tag>_z`
//! (outputs). Co-simulation integrates with classical RK4 in substeps no longer than
//! `1 / (‖M⁻¹C‖∞ + √‖M⁻¹K‖∞)` (so `|λh| ≤ 1` for every pole), the inputs held over a
//! communication step.

mod c_source;

/// Nominal values of the continuous states (m or rad, then m/s or rad/s). Seat vibration
/// is millimetres, and an importer's absolute tolerance is `relTol × nominal` (FMI 2.0
/// §2.2.7): FMI's default of 1 let FMPy's CVode (relTol 1e-5) make 0.7% amplitude errors on
/// a 1 mm sine, 1 cm still 0.2%; 1 mm makes them 0.006%.
pub const NOMINAL_DISPLACEMENT: f64 = 1e-3;
pub const NOMINAL_RATE: f64 = 1e-2;
mod xml;

use crate::zip::{archive, Entry, TooLarge};
use crate::Export;

/// What goes into an FMU before compilation.
#[derive(Clone, Debug)]
pub struct Sources {
    /// The model identifier: the C file's stem and the shared library's name.
    pub id: String,
    pub guid: String,
    pub c_source: String,
    pub model_description: String,
}

/// The platform folder FMI 2.0 names for this build (`linux64`, `darwin64`, `win64`).
pub fn platform(os: &str, pointer_bits: usize) -> String {
    let os = match os {
        "macos" => "darwin",
        "windows" => "win",
        other => other,
    };
    format!("{os}{pointer_bits}")
}

/// The shared library's file extension for an OS.
pub fn library_extension(os: &str) -> &'static str {
    match os {
        "macos" => "dylib",
        "windows" => "dll",
        _ => "so",
    }
}

/// The C source and model description of `e`.
pub fn sources(e: &Export) -> Sources {
    let id = e.module_name();
    let body = c_source::source(e, "@GUID@");
    let guid = guid(&body);
    Sources {
        c_source: body.replace("@GUID@", &guid),
        model_description: xml::model_description(e, &id, &guid),
        id,
        guid,
    }
}

/// The FMU's bytes: description, sources and the compiled library.
pub fn package(
    s: &Sources,
    platform: &str,
    extension: &str,
    library: Vec<u8>,
) -> Result<Vec<u8>, TooLarge> {
    archive(&[
        Entry {
            path: "modelDescription.xml".into(),
            data: s.model_description.clone().into_bytes(),
            executable: false,
        },
        Entry {
            path: format!("sources/{}.c", s.id),
            data: s.c_source.clone().into_bytes(),
            executable: false,
        },
        Entry {
            path: format!("binaries/{platform}/{}.{extension}", s.id),
            data: library,
            executable: true,
        },
    ])
}

/// A GUID that is a function of the generated code (the same model, the same GUID): two
/// 64-bit FNV-1a hashes with different offsets, laid out as 8-4-4-4-12 hex digits.
fn guid(text: &str) -> String {
    let fnv = |offset: u64| {
        text.bytes().fold(offset, |h, b| {
            (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
        })
    };
    let (a, b) = (fnv(0xcbf2_9ce4_8422_2325), fnv(0x6c62_272e_07bb_0142));
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn guid_shape_and_determinism() {
        let g = super::guid("model");
        assert_eq!(g.len(), 38);
        assert_eq!(g, super::guid("model"));
        assert_ne!(g, super::guid("model2"));
        assert_eq!(super::platform("linux", 64), "linux64");
    }
}
