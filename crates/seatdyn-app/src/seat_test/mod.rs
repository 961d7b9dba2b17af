//! `seat-test`: the virtual seat-test lab (ISO 7096 / EN 13490 / ISO 5007 input classes by
//! the ISO 10326-1 procedure, ISO 2631-5 spinal dose). The request names the model, the class
//! and the persons; this resolves the class table and the limits, composes the seat with
//! another occupant and with the 75 kg inert mass of the damping test (`compose`), and runs
//! the runtime's procedure (`seatdyn::seat_test`). The front end reads the files and renders.

mod compose;
mod document;

use crate::error::{Error, Result};
use crate::specs::{self, Read};
use crate::{LoadRequest, Session};
use seatdyn::seat_test::{self, classes, limits, spinal::Exposure, SeatTest};
use seatdyn_core::{ModelDescription, PartRole, SiteTag};

pub use compose::INERT_MASS;
pub use document::{document, Document};

/// A text the front end read, and the name it was read under (for file:line:column).
#[derive(Clone, Debug)]
pub struct Source {
    pub name: String,
    pub text: String,
}

/// What a seat test is asked to do.
#[derive(Clone, Debug)]
pub struct Request<'a> {
    /// A built-in model name or a spec path.
    pub model: &'a str,
    /// `--param NAME=VALUE` overrides.
    pub params: &'a [String],
    /// The input class's name (`EM6`).
    pub class: &'a str,
    /// A class table of the user's own (`--classes`); the shipped table otherwise.
    pub classes: Option<Source>,
    /// The user's acceptance limits (`--limits`); none ship.
    pub limits: Option<Source>,
    /// The test persons' masses, `55,98` (kg).
    pub persons: &'a str,
    /// `--occupant NAME|SPEC`, and the CLI's absolute path of it when it is a file.
    pub occupant: Option<(&'a str, Option<String>)>,
    pub runs: usize,
    pub seed: u64,
    pub duration_s: f64,
    /// `--gravity` was given (refused: the procedure chooses its own operating point).
    pub gravity: bool,
}

/// A finished seat test, with what its renderers need.
pub struct Outcome {
    pub test: SeatTest,
    /// The model tested (with the swapped occupant, if any).
    pub model: String,
    /// A hard seat: the seat pan is the floor, so there is no damping test.
    pub hard: bool,
}

/// Run the seat test of `req`; `read` is the front end's file reader.
pub fn run(req: &Request, read: &Read) -> Result<Outcome> {
    if req.gravity {
        return Err(Error::option("--gravity", "--gravity: seat-test runs a linear seat about its drawn reference (the thesis's convention) and a nonlinear one from its static equilibrium under gravity, which it solves itself; run it without --gravity"));
    }
    let table = match &req.classes {
        Some(s) => classes::parse(&s.text, &s.name),
        None => classes::builtin(),
    }
    .map_err(|e| Error::option("--classes", e.to_string()))?;
    let class =
        classes::find(&table, req.class).map_err(|e| Error::option("--class", e.to_string()))?;
    let limits = match &req.limits {
        Some(s) => limits::parse(&s.text, &s.name, &class.name)
            .map_err(|e| Error::option("--limits", e.to_string()))?,
        None => limits::Limits::default(),
    };
    let persons = persons(req.persons)?;
    let main = Session::load(
        &LoadRequest {
            model: req.model,
            params: req.params,
            reference: true,
            ..Default::default()
        },
        read,
    )?;
    let on_floor = |d: &ModelDescription| d.site(SiteTag::SeatPan).is_some_and(|s| s.on_ground());
    // A hard seat's part has no bodies of its own (the seat pan is the floor), so the model
    // shows no seat role; any other seat must have one.
    if !main.desc.has_role(PartRole::Seat) && !on_floor(&main.desc) {
        return Err(Error::Model(format!(
            "model `{}` has no part with `role: seat`: the seat test tests a seat (its \
             suspension and cushions), and the damping test loads that seat with an inert mass",
            main.desc.name
        )));
    }
    let model_read = specs::for_model(req.model, read);
    let (desc, params) = match &req.occupant {
        Some((o, canonical)) => {
            let part = compose::occupant_part(o, canonical.as_deref())?;
            let d = compose::with_part(req.model, &part, "occupant", &*model_read)
                .map_err(|e| Error::option("--occupant", format!("--occupant {o}: {e}")))?;
            let p = overrides(&d, req.params)?;
            (d, p)
        }
        None => (main.desc.clone(), main.params.clone()),
    };
    let hard = on_floor(&desc);
    let inert = if hard {
        None
    } else {
        let d = compose::with_part(
            req.model,
            &format!("/{INERT_MASS}"),
            "damping-test",
            &*model_read,
        )
        .map_err(|e| Error::Model(format!("damping test: {e}")))?;
        let p = overrides(&d, req.params)?;
        Some((d, p))
    };
    let procedure = seat_test::Request {
        class,
        persons_kg: &persons,
        runs: req.runs,
        seed: req.seed,
        duration_s: req.duration_s,
        limits,
        exposure: Exposure::default(),
        damping_amplitude_m: damping_amplitude(&main.desc),
    };
    let test = seat_test::seat_test(
        &desc,
        &params,
        inert.as_ref().map(|(d, p)| (d, p.as_slice())),
        &procedure,
    )
    .map_err(|e| Error::Analysis(format!("model `{}`: {e}", desc.name)))?;
    Ok(Outcome {
        test,
        model: desc.name.clone(),
        hard,
    })
}

/// `--persons 55,98`: masses in kg (the procedure checks their range).
fn persons(s: &str) -> Result<Vec<f64>> {
    s.split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    Error::option(
                        "--persons",
                        format!("--persons {s}: `{x}` is not a mass in kg"),
                    )
                })
        })
        .collect::<Result<Vec<f64>>>()
        .and_then(|v| match crate::options::first_repeat(&v) {
            // The same person twice is the same test twice.
            Some(m) => Err(Error::option(
                "--persons",
                format!("--persons {s}: {m} kg is listed twice"),
            )),
            None => Ok(v),
        })
}

/// `--param` overrides on a composed model: those it has (a swapped-out occupant's
/// parameters are gone with it).
fn overrides(desc: &ModelDescription, given: &[String]) -> Result<Vec<f64>> {
    let mut p = desc.defaults();
    for o in given {
        if let Some((n, v)) = o.split_once('=') {
            if let Some(i) = desc.param_index(n.trim()) {
                p[i] = v
                    .trim()
                    .parse()
                    .map_err(|_| Error::option("--param", format!("--param {o}: not a number")))?;
            }
        }
    }
    Ok(p)
}

/// The damping test's platform amplitude: 40 % of the seat's stroke peak to peak (the
/// stroke twice the largest `travel_mm` limit the seat declares), else ±15 mm.
fn damping_amplitude(desc: &ModelDescription) -> f64 {
    let travel = desc
        .limits
        .iter()
        .filter(|l| {
            desc.element_index(&l.element)
                .is_some_and(|i| desc.elements[i].part_role == PartRole::Seat)
        })
        .filter_map(|l| l.travel_m)
        .fold(0.0f64, f64::max);
    if travel > 0.0 {
        0.4 * travel
    } else {
        0.015
    }
}
