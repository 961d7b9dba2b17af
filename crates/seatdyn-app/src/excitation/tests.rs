use super::*;
use crate::options::limit;

fn err(text: &str) -> String {
    Excitation::parse(text).unwrap_err().to_string()
}

#[test]
fn every_kind_parses_to_si_and_back() {
    let cases = [
        (
            "displacement:0.005",
            Excitation::Displacement {
                amplitude_m: Amplitude::Both(0.005),
            },
        ),
        (
            "acceleration:0,1",
            Excitation::Acceleration {
                amplitude_m_s2: Amplitude::PerAxis([0.0, 1.0]),
            },
        ),
        (
            "sine:2:1.5",
            Excitation::Sine {
                freq_hz: 2.0,
                amplitude_m_s2: 1.5,
            },
        ),
        (
            "white:0.1",
            Excitation::White {
                psd_m2_s4_per_hz: 0.1,
            },
        ),
        (
            "road:C:60",
            Excitation::Road {
                profile: RoadProfile::Class('C'),
                speed_kmh: 60.0,
            },
        ),
        (
            "road:my-road.csv:45",
            Excitation::Road {
                profile: RoadProfile::File("my-road.csv".into()),
                speed_kmh: 45.0,
            },
        ),
        (
            "record:examples/records/cab-floor.csv",
            Excitation::Record {
                path: "examples/records/cab-floor.csv".into(),
            },
        ),
        (
            "psd:floor.csv",
            Excitation::Psd {
                path: "floor.csv".into(),
            },
        ),
        ("class:EM6", Excitation::Class { name: "EM6".into() }),
    ];
    for (text, want) in cases {
        let got = Excitation::parse(text).unwrap();
        assert_eq!(got, want, "{text}");
        assert_eq!(got.text(), text);
        assert_eq!(Excitation::parse(&got.text()).unwrap(), want);
    }
    // The kinds above cover every kind there is.
    let kinds: Vec<Kind> = Kind::ALL.to_vec();
    for k in kinds {
        assert!(cases_cover(k), "{k:?}");
    }
}

fn cases_cover(k: Kind) -> bool {
    let texts = [
        "displacement:1",
        "acceleration:1",
        "sine:1:1",
        "white:1",
        "road:A:1",
        "record:f",
        "psd:f",
        "class:x",
    ];
    texts
        .iter()
        .any(|t| Excitation::parse(t).is_ok_and(|e| e.kind() == k))
}

#[test]
fn a_mistyped_kind_is_named_with_the_nearest() {
    let e = err("acceleraton:1");
    assert!(e.contains("unknown kind `acceleraton`"), "{e}");
    assert!(e.contains("did you mean `acceleration`?"), "{e}");
    assert!(err("raod:C:60").contains("did you mean `road`?"));
    // A stranger gets the list, no guess.
    let e = err("quux:1");
    assert!(!e.contains("did you mean"), "{e}");
    assert!(e.contains("sine:F_HZ:A_M_S2"), "{e}");
}

#[test]
fn bad_numbers_and_shapes_are_refused_by_the_option() {
    for (text, says) in [
        ("displacement:-1", "positive"),
        ("displacement:2", "at most 1 m"),
        ("acceleration:0,0", "at least one axis"),
        ("acceleration:NaN", "finite"),
        ("sine:2", "expected sine:F_HZ:A_M_S2"),
        ("sine:1e-300:1", "at least 0.1 Hz"),
        ("sine:81:1", "at most 80 Hz"),
        ("white:0", "positive"),
        ("road:C", "expected road:CLASS:KMH"),
        ("road:J:60", "not A to H"),
        ("road:C:600", "1 to 500 km/h"),
        ("record:", "expected record:FILE.csv"),
        ("white", "expected white:S_M2_S4_PER_HZ"),
    ] {
        let e = Excitation::parse(text).unwrap_err();
        assert_eq!(e.option_name(), Some("--excitation"), "{text}");
        assert!(e.to_string().contains(says), "{text}: {e}");
    }
}

#[test]
fn a_command_refuses_a_kind_it_cannot_use_and_lists_what_it_takes() {
    let sine = Excitation::parse("sine:2:1").unwrap();
    let e = sine
        .accept("power", &[Kind::Displacement, Kind::White])
        .unwrap_err()
        .to_string();
    assert!(e.contains("`power` cannot use a sine excitation"), "{e}");
    assert!(e.contains("displacement:M, white:S_M2_S4_PER_HZ"), "{e}");
    assert!(sine.accept("simulate", &[Kind::Sine]).is_ok());
}

const POWER: Accepts = Accepts {
    command: "power",
    kinds: &[Kind::Displacement, Kind::Acceleration, Kind::White],
    per_input: true,
    default: Some("displacement:0.005"),
};

#[test]
fn from_cli_splits_names_from_excitations_and_notes_old_spellings() {
    let s = |v: &[&str]| v.iter().map(|t| t.to_string()).collect::<Vec<_>>();
    let mut notes = Vec::new();
    let d = from_cli(&s(&["x0,z0"]), &[], &POWER, &mut notes).unwrap();
    assert_eq!(d.inputs, ["x0", "z0"]);
    assert_eq!(d.single().unwrap().text(), "displacement:0.005");
    assert!(notes.is_empty());
    // The old amplitude in --input: the same excitation, one note naming the new spelling.
    let d = from_cli(&s(&["acceleration:0,1"]), &[], &POWER, &mut notes).unwrap();
    assert!(d.inputs.is_empty());
    assert_eq!(d.single().unwrap().text(), "acceleration:0,1");
    assert_eq!(notes.len(), 1);
    assert!(notes[0].contains("write `--excitation acceleration:0,1`"));
    // Both spellings at once is ambiguous.
    let e = from_cli(
        &s(&["acceleration:1"]),
        &s(&["white:1"]),
        &POWER,
        &mut notes,
    );
    assert_eq!(e.unwrap_err().option_name(), Some("--input"));
    // Per input, each once.
    let d = from_cli(&[], &s(&["u1=white:1", "u2=white:2"]), &POWER, &mut notes).unwrap();
    assert_eq!(d.excitations.len(), 2);
    assert!(d.single().is_none());
    let e = from_cli(&[], &s(&["u1=white:1", "u1=white:2"]), &POWER, &mut notes);
    assert!(e.unwrap_err().to_string().contains("given twice"));
    let e = from_cli(&[], &s(&["white:1", "u1=white:2"]), &POWER, &mut notes);
    assert!(e
        .unwrap_err()
        .to_string()
        .contains("one NAME=KIND:ARGS per input"));
    let one = Accepts {
        per_input: false,
        ..POWER
    };
    let e = from_cli(&[], &s(&["u1=white:1"]), &one, &mut notes);
    assert!(e.unwrap_err().to_string().contains("one excitation"));
    // A path with `=` after the kind is a path, not a name.
    let t = Targeted::parse_as(OPTION, "psd:a=b.csv").unwrap();
    assert_eq!(t.input, None);
}

#[test]
fn limits_are_metres_and_the_old_millimetres_say_so() {
    let mut notes = Vec::new();
    let (el, st, m) = limit("suspension.sv1:static_m=0.06", &mut notes).unwrap();
    assert_eq!((el.as_str(), st, m), ("suspension.sv1", true, 0.06));
    assert!(notes.is_empty());
    // The old mm spelling: the same metres (60/1000 rounds to the double nearest 0.06).
    let (_, st, m) = limit("suspension.sv1:static=60", &mut notes).unwrap();
    assert_eq!((st, m), (true, 0.06));
    assert!(
        notes[0].contains("write `--limit suspension.sv1:static_m=0.06`"),
        "{notes:?}"
    );
    let (_, st, m) = limit("sv:travel_m=0", &mut notes).unwrap();
    assert_eq!((st, m), (false, 0.0));
    // A millimetre number under the metre key is too long a seat, not silently mm.
    let e = limit("sv:static_m=60", &mut notes).unwrap_err().to_string();
    assert!(e.contains("[0, 1) m") && e.contains("write 0.06 m"), "{e}");
    // 5 meaning 5 mm would be a limit that never binds: refused too.
    let e = limit("sv:travel_m=5", &mut notes).unwrap_err().to_string();
    assert!(e.contains("[0, 1) m"), "{e}");
    // A negative limit is not a millimetre number: no hint to write -0.001 m.
    let e = limit("sv:travel_m=-1", &mut notes).unwrap_err().to_string();
    assert!(e.contains("[0, 1) m") && !e.contains("in mm"), "{e}");
    let e = limit("sv:statc_m=0.1", &mut notes).unwrap_err().to_string();
    assert!(e.contains("did you mean `static_m`?"), "{e}");
}

#[test]
fn simulates_old_input_is_exactly_its_excitation() {
    let s = |v: &[&str]| v.iter().map(|t| t.to_string()).collect::<Vec<_>>();
    let mut notes = Vec::new();
    let old = from_cli(&s(&["sine:2:1.5"]), &[], &SIMULATE, &mut notes).unwrap();
    let new = from_cli(&[], &s(&["sine:2:1.5"]), &SIMULATE, &mut Vec::new()).unwrap();
    assert_eq!(old, new);
    assert_eq!(
        old.single(),
        Some(&Excitation::Sine {
            freq_hz: 2.0,
            amplitude_m_s2: 1.5
        })
    );
    assert_eq!(notes.len(), 1);
    for k in [
        "road:C:60",
        "record:examples/records/cab-floor.csv",
        "class:EM6",
    ] {
        let d = from_cli(&s(&[k]), &[], &SIMULATE, &mut notes).unwrap();
        assert_eq!(d.single().unwrap().text(), k);
    }
    let e = from_cli(&[], &s(&["white:1"]), &SIMULATE, &mut notes).unwrap_err();
    assert!(e
        .to_string()
        .contains("`simulate` cannot use a white excitation"));
}
