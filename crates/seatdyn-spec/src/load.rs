//! Reading, composing and validating spec files.
//!
//! The loader runs in phases, each in its own file under `load/` and each handing the next
//! a typed intermediate: `read` (files → declarations), `compose` (parts, variables,
//! `set`), `params`, `bodies` (geometry, postures, `at` points, resolved bodies),
//! `interfaces`, `elements` (one file per element kind), `analysis` (sites, limits,
//! design) and `validate` (whole-model checks, `dof_order`). `context` is the name
//! resolution the later phases share.

use crate::decl::*;
use crate::error::{Loc, SpecError};
use crate::*;
use marked_yaml::Span;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

mod analysis;
mod bodies;
mod compose;
mod context;
mod edit;
mod elements;
mod inputs;
mod interfaces;
mod joints;
mod namespace;
mod params;
mod read;
mod validate;

use context::Ctx;

type Result<T> = std::result::Result<T, SpecError>;

/// Read a model file from disk and everything it includes.
pub fn load_model(path: impl AsRef<Path>) -> Result<ResolvedModel> {
    load_model_with(path.as_ref(), &|p: &Path| std::fs::read_to_string(p))
}

/// Like [`load_model`] with a custom file reader (used by tests and embedding tools).
///
/// Every file, the model and each part it lists, is read through `read`; a problem is
/// reported at its `file:line:column`:
///
/// ```
/// use std::path::Path;
/// let model = "model: m\ndescription: one mass\nparts: [{file: p.yaml}]\n";
/// let part = "part: p\nlength_unit: mm\nparameters:\n  m: {value: 2, unit: kg}\n  \
///             k: {value: 800, unit: N/m}\nbodies:\n  - {name: b, mass: m, dofs: [z], \
///             cg: [0, 500]}\nelements:\n  - contact: {name: s, point: b, to: ground, \
///             axes: [{name: z, axis: z, k: k}]}\n";
/// let read = |p: &Path| Ok(if p.ends_with("p.yaml") { part } else { model }.to_string());
/// let m = seatdyn_spec::load_model_with(Path::new("m.yaml"), &read).unwrap();
/// assert_eq!(m.bodies[0].cg, [0.0, 0.5]); // millimetres read as metres
///
/// let typo = |p: &Path| Ok(if p.ends_with("p.yaml") { part.replace("k: k}", "k: kk}") }
///                          else { model.to_string() });
/// let e = seatdyn_spec::load_model_with(Path::new("m.yaml"), &typo).unwrap_err();
/// assert_eq!(e.file, "p.yaml");
/// assert!(e.position.is_some(), "{e}");
/// ```
pub fn load_model_with(
    path: &Path,
    read: &dyn Fn(&Path) -> std::io::Result<String>,
) -> Result<ResolvedModel> {
    load_model_composed(path, &[], read)
}

/// Load a model with extra part files placed before its own parts — e.g. a vehicle that
/// provides the `floor` interface the seat and the feet stand on.
pub fn load_model_composed(
    path: &Path,
    extra_parts: &[PathBuf],
    read: &dyn Fn(&Path) -> std::io::Result<String>,
) -> Result<ResolvedModel> {
    let mut l = Loader {
        files: Vec::new(),
        texts: Vec::new(),
        extra: extra_parts.to_vec(),
        read,
    };
    l.run(path)
}

/// The loader's state: every file read so far (names as shown in errors, and texts for
/// locating keys), the extra part files and the reader.
struct Loader<'r> {
    files: Vec<String>,
    texts: Vec<String>,
    extra: Vec<PathBuf>,
    read: &'r dyn Fn(&Path) -> std::io::Result<String>,
}

/// The state of a point of a body while postures are applied.
#[derive(Clone, Debug)]
enum PointVal {
    At([f64; 2]),
    Ref(String, Loc),
}

/// A body between the `bodies` phase and the resolved model, while postures move it.
struct BodyWork {
    name: String,
    part: usize,
    description: String,
    mass: (String, Loc),
    inertia: Option<(String, Loc)>,
    /// Base (pre-posture) positions and current ones; `cg` is the first point.
    points: Vec<(String, PointVal)>,
    base: Vec<Option<[f64; 2]>>,
    /// Accumulated rigid motion from base to current: angle and translation.
    angle: f64,
    shift: [f64; 2],
    dof_names: Option<(Vec<String>, Loc)>,
    /// Declared coordinates (`dofs: [z]`), if any.
    dofs: Option<(Vec<S<String>>, Loc)>,
    loc: Loc,
}

/// An interface: the body (or `ground`) it stands for once chains are followed, and its
/// frame angle.
struct Interface {
    target: String,
    target_loc: Loc,
    angle: f64,
}

/// A composed part: its declaration with variables after `set`, role and length factor.
struct PartWork {
    name: String,
    role: PartRole,
    decl: PartFile,
    vars: HashMap<String, f64>,
    length: f64,
}

/// `p` rotated by `a` radians about the origin.
fn rot(a: f64, p: [f64; 2]) -> [f64; 2] {
    let (s, c) = a.sin_cos();
    [c * p[0] - s * p[1], s * p[0] + c * p[1]]
}

impl<'r> Loader<'r> {
    /// The `file:line:column` of a span (line 0 when the span has no start).
    fn loc(&self, span: &Span) -> Loc {
        match span.start() {
            Some(m) => Loc {
                file: self.files.get(m.source()).cloned().unwrap_or_default(),
                line: m.line(),
                column: m.column(),
            },
            None => Loc {
                file: self.files.last().cloned().unwrap_or_default(),
                line: 0,
                column: 0,
            },
        }
    }

    fn err<T>(&self, span: &Span, msg: impl Into<String>) -> Result<T> {
        Err(at(&self.loc(span), msg))
    }

    /// The phases in order; each error is the first one a reader of the spec would meet.
    fn run(&mut self, path: &Path) -> Result<ResolvedModel> {
        let (mid, mf) = self.read_model(path)?;
        let (parts, postures) = self.compose(path, &mf)?;
        let (params, param_ix) = self.params(&parts)?;
        let mut bodies = self.bodies(&parts)?;
        self.apply_postures(&parts, &postures, &mut bodies)?;
        let final_points = self.final_points(&bodies)?;
        let (bodies, body_ix) = bodies;
        let bases = self.bases(&parts, &body_ix)?;
        let interfaces = self.interfaces(&parts, &body_ix, &bases, mid)?;

        let mut cx = Ctx {
            l: self,
            params: &params,
            param_ix: &param_ix,
            used: vec![false; params.len()],
            bodies: &bodies,
            body_ix: &body_ix,
            points: &final_points,
            interfaces: &interfaces,
            bases: &bases,
            scope: (1.0, HashMap::new()),
        };
        let rbodies = cx.resolved_bodies(&parts)?;
        let elements = cx.elements(&parts)?;
        validate::element_names_unique(&elements)?;
        let joints = cx.joints(&parts)?;
        let analysis = cx.analysis(&parts, &elements, mf.design.as_ref())?;
        let inputs = cx.inputs(&parts)?;
        validate::bases_used(&inputs, &elements, &analysis.sites)?;
        cx.params_used()?;
        validate::bodies_connected(&rbodies, &elements, &joints)?;
        // Parts composed from outside the model (a vehicle under `ride`) keep their natural
        // DOF order, ahead of the model's own `dof_order`.
        let extra: Vec<&str> = parts[..self.extra.len()]
            .iter()
            .map(|p| p.name.as_str())
            .collect();
        let dof_order = self.dof_order(&mf, &rbodies, &extra)?;
        let gravity = match &mf.gravity {
            None => false,
            Some(g) => match g.as_str().trim() {
                "true" => true,
                "false" => false,
                other => {
                    return self.err(
                        g.span(),
                        format!("gravity: `{other}` is not `true` or `false`"),
                    )
                }
            },
        };

        Ok(ResolvedModel {
            name: mf.model.as_str().to_string(),
            description: mf.description.clone().unwrap_or_default(),
            source: self.files[mid].clone(),
            files: self.files.clone(),
            params,
            bodies: rbodies,
            elements,
            joints,
            dof_order,
            sites: analysis.sites,
            limits: analysis.limits,
            design: analysis.design,
            carried: analysis.carried,
            gravity,
            bases: base_names(&bases),
            inputs,
        })
    }

    /// A scalar: a number, or an expression over numbers and part variables
    /// (`$angle + 90`, `-$x / 2`); errors point at the offending character.
    fn number(&self, s: &S<String>, vars: &HashMap<String, f64>) -> Result<f64> {
        let t = s.as_str().trim();
        let short = crate::expr::abbrev(t);
        // A plain number reads exactly as before (and `NaN`/`inf` are caught below).
        let v = match t.parse::<f64>() {
            Ok(v) if v.is_finite() => match crate::expr::literal_range(t, v) {
                Ok(v) => v,
                Err(e) => return self.err(s.span(), e.message),
            },
            Ok(v) => v,
            Err(_) => match crate::expr::eval(t, vars) {
                Ok(v) => v,
                Err(e) if e.offset == 0 && !t.contains(['$', '+', '-', '*', '/', '(', ')']) => {
                    return self.err(s.span(), format!("`{short}` is not a number"))
                }
                Err(e) => {
                    let lead = s.as_str().len() - s.as_str().trim_start().len();
                    let loc = self.loc_in_scalar(s.span(), lead + e.offset);
                    return Err(at(&loc, format!("in `{short}`: {}", e.message)));
                }
            },
        };
        if !v.is_finite() {
            return self.err(s.span(), format!("`{short}` is not a finite number"));
        }
        Ok(v)
    }

    /// An angle in degrees (a scalar), in radians. Refused outside one turn either way:
    /// `21 + 360e13` would lose the 21° to rounding and `1e300` has no direction at all.
    pub(crate) fn angle(&self, s: &S<String>, vars: &HashMap<String, f64>) -> Result<f64> {
        let deg = self.number(s, vars)?;
        if deg.abs() > 360.0 {
            let shown = if deg.abs() < 1e6 {
                format!("{deg}")
            } else {
                format!("{deg:e}")
            };
            return self.err(
                s.span(),
                format!(
                    "angle `{}` = {shown}° is outside -360° to 360°: write it within one turn",
                    crate::expr::abbrev(s.as_str().trim())
                ),
            );
        }
        Ok(deg.to_radians())
    }

    /// The location of character `offset` of a one-line scalar (after its opening quote,
    /// if it is quoted).
    fn loc_in_scalar(&self, span: &Span, offset: usize) -> Loc {
        let mut loc = self.loc(span);
        if loc.line == 0 {
            return loc;
        }
        let quoted = span.start().and_then(|m| {
            let line = self
                .texts
                .get(m.source())?
                .lines()
                .nth(m.line().checked_sub(1)?)?;
            line.chars().nth(m.column().checked_sub(1)?)
        });
        let q = usize::from(matches!(quoted, Some('"' | '\'')));
        loc.column += q + offset;
        loc
    }

    fn coord_list(&self, c: &[S<String>], span: &Span, part: &PartWork) -> Result<[f64; 2]> {
        if c.len() != 2 {
            return self.err(
                span,
                format!("coordinates need two numbers [x, z], got {}", c.len()),
            );
        }
        Ok([
            self.number(&c[0], &part.vars)? * part.length,
            self.number(&c[1], &part.vars)? * part.length,
        ])
    }

    fn coords(&self, c: &S<Vec<S<String>>>, part: &PartWork) -> Result<[f64; 2]> {
        self.coord_list(c, c.span(), part)
    }
}

/// Base names in index order.
fn base_names(bases: &HashMap<String, usize>) -> Vec<String> {
    let mut v: Vec<(usize, String)> = bases.iter().map(|(n, i)| (*i, n.clone())).collect();
    v.sort();
    v.into_iter().map(|(_, n)| n).collect()
}

fn at(loc: &Loc, msg: impl Into<String>) -> SpecError {
    if loc.line == 0 {
        SpecError::in_file(&loc.file, msg)
    } else {
        SpecError::at(loc, msg)
    }
}

fn list<'a>(it: impl Iterator<Item = &'a str>) -> String {
    let v: Vec<&str> = it.collect();
    if v.is_empty() {
        "none".into()
    } else {
        v.join(", ")
    }
}

fn is_ident(s: &str) -> bool {
    let mut c = s.chars();
    matches!(c.next(), Some(ch) if ch.is_ascii_alphabetic())
        && c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
}
