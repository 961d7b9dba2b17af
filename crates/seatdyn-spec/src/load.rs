//! Reading, composing and validating spec files.

use crate::decl::*;
use crate::error::{Loc, SpecError};
use crate::units::{length_factor, param_unit, LENGTH_UNITS, PARAM_UNITS};
use crate::*;
use marked_yaml::{LoaderOptions, Node, Span};
use std::collections::HashMap;
use std::path::{Component, Path, PathBuf};

mod analysis;
use analysis::{slot_list, SLOT_NAMES};

type Result<T> = std::result::Result<T, SpecError>;

/// Read a model file from disk and everything it includes.
pub fn load_model(path: impl AsRef<Path>) -> Result<ResolvedModel> {
    load_model_with(path.as_ref(), &|p: &Path| std::fs::read_to_string(p))
}

/// Like [`load_model`] with a custom file reader (used by tests and embedding tools).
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

/// Lexically normalise `a/b/../c` to `a/c` so error messages name files readably.
fn normalise(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::ParentDir => {
                if !out.pop() {
                    out.push("..");
                }
            }
            Component::CurDir => {}
            other => out.push(other.as_os_str()),
        }
    }
    out
}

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

struct Interface {
    target: String,
    target_loc: Loc,
    angle: f64,
}

struct PartWork {
    name: String,
    role: PartRole,
    decl: PartFile,
    vars: HashMap<String, f64>,
    length: f64,
}

fn rot(a: f64, p: [f64; 2]) -> [f64; 2] {
    let (s, c) = a.sin_cos();
    [c * p[0] - s * p[1], s * p[0] + c * p[1]]
}

impl<'r> Loader<'r> {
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

    /// Read and parse one YAML file into nodes, registering it as a source.
    fn parse(&mut self, path: &Path) -> Result<(usize, Node)> {
        let shown = normalise(path).display().to_string();
        let text = (self.read)(path)
            .map_err(|e| SpecError::in_file(&shown, format!("cannot read file: {e}")))?;
        // A UTF-8 byte-order mark (some Windows editors write one) is not part of the YAML.
        let text = text
            .strip_prefix('\u{feff}')
            .map_or(text.clone(), str::to_string);
        let id = self.files.len();
        self.files.push(shown.clone());
        self.texts.push(text.clone());
        let opts = LoaderOptions::default()
            .error_on_duplicate_keys(true)
            .toplevel_mapping();
        let node = marked_yaml::parse_yaml_with_options(id, text, opts).map_err(|e| {
            use marked_yaml::LoadError::*;
            let full = e.to_string();
            let marker = match &e {
                TopLevelMustBeMapping(m)
                | TopLevelMustBeSequence(m)
                | UnexpectedAnchor(m)
                | MappingKeyMustBeScalar(m)
                | UnexpectedTag(m)
                | ScanError(m, _) => Some(*m),
                DuplicateKey(inner) => inner.key.span().start().copied(),
            };
            let msg = match &e {
                DuplicateKey(inner) => format!("duplicate key `{}`", inner.key.as_str()),
                _ => full
                    .split_once(": ")
                    .map(|(_, r)| r.to_string())
                    .unwrap_or(full.clone()),
            };
            match marker {
                Some(m) => SpecError {
                    file: shown.clone(),
                    position: Some((m.line(), m.column())),
                    message: format!("YAML syntax error: {msg}"),
                },
                None => SpecError::in_file(&shown, format!("YAML syntax error: {msg}")),
            }
        })?;
        Ok((id, node))
    }

    fn decode<T: serde::de::DeserializeOwned>(&self, file: usize, node: &Node) -> Result<T> {
        marked_yaml::from_node::<T>(node).map_err(|e| {
            let msg = crate::schema::describe(&e.to_string(), e.path());
            // An unknown key is found by name (the mark points at its mapping).
            let mark = match locate_key(&self.texts[file], &msg) {
                Some(_) => None,
                None => e.start_mark(),
            };
            match mark {
                Some(m) => SpecError {
                    file: self.files[m.source()].clone(),
                    position: Some((m.line(), m.column())),
                    message: msg,
                },
                None => match locate_key(&self.texts[file], &msg) {
                    // marked-yaml reports unknown fields without a position; find the key.
                    Some((l, c)) => SpecError {
                        file: self.files[file].clone(),
                        position: Some((l, c)),
                        message: msg,
                    },
                    None => SpecError::in_file(&self.files[file], msg),
                },
            }
        })
    }

    fn run(&mut self, path: &Path) -> Result<ResolvedModel> {
        let (mid, node) = self.parse(path)?;
        let top = node.as_mapping().expect("top level is a mapping");
        if top.get_node("model").is_none() {
            let what = if top.get_node("part").is_some() {
                "this is a part file; load a model file that lists it under `parts:`"
            } else {
                "not a seatdyn model: the top level needs a `model:` key"
            };
            return Err(SpecError {
                file: self.files[mid].clone(),
                position: Some((1, 1)),
                message: what.into(),
            });
        }
        let mf: ModelFile = self.decode(mid, &node)?;
        if mf.parts.is_empty() {
            return self.err(mf.model.span(), "the model lists no parts");
        }
        let base_dir = path.parent().unwrap_or(Path::new("")).to_path_buf();

        // Parts.
        let mut parts: Vec<PartWork> = Vec::new();
        let mut postures: Vec<Option<S<String>>> = Vec::new();
        // Extra parts (e.g. a vehicle below the seat) come first: they carry the floor.
        let refs: Vec<(PathBuf, Option<&PartRef>)> = self
            .extra
            .iter()
            .map(|p| (p.clone(), None))
            .chain(
                mf.parts
                    .iter()
                    .map(|r| (base_dir.join(r.file.as_str()), Some(&**r))),
            )
            .collect();
        for (ppath, pref) in refs {
            let (pid, pnode) = self.parse(&ppath)?;
            let ptop = pnode.as_mapping().expect("mapping");
            if ptop.get_node("part").is_none() {
                let msg = format!("`{}` is not a part file (no `part:` key)", ppath.display());
                return match pref {
                    Some(r) => self.err(r.file.span(), msg),
                    None => Err(SpecError::in_file(self.files[pid].clone(), msg)),
                };
            }
            let decl: PartFile = self.decode(pid, &pnode)?;
            let length = length_factor(decl.length_unit.as_str()).ok_or_else(|| {
                at(
                    &self.loc(decl.length_unit.span()),
                    format!(
                        "unknown length unit `{}` (use one of: {LENGTH_UNITS})",
                        decl.length_unit.as_str()
                    ),
                )
            })?;
            let mut vars = HashMap::new();
            for (k, v) in &decl.variables.0 {
                let x = self.number(v, &HashMap::new())?;
                if vars.insert(k.as_str().to_string(), x).is_some() {
                    return self.err(k.span(), format!("duplicate variable `{}`", k.as_str()));
                }
            }
            let empty = Ordered::default();
            for (k, v) in &pref.map_or(&empty, |r| &r.set).0 {
                if !vars.contains_key(k.as_str()) {
                    return self.err(
                        k.span(),
                        format!(
                            "part `{}` has no variable `{}` (it declares: {})",
                            decl.part.as_str(),
                            k.as_str(),
                            list(decl.variables.0.iter().map(|(k, _)| k.as_str()))
                        ),
                    );
                }
                let x = self.number(v, &HashMap::new())?;
                vars.insert(k.as_str().to_string(), x);
            }
            postures.push(pref.and_then(|r| r.posture.clone()));
            let role = match &decl.role {
                None => PartRole::Unassigned,
                Some(r) => PartRole::from_name(r.as_str()).ok_or_else(|| {
                    at(
                        &self.loc(r.span()),
                        format!(
                            "unknown role `{}` (use occupant, seat or vehicle)",
                            r.as_str()
                        ),
                    )
                })?,
            };
            parts.push(PartWork {
                name: decl.part.as_str().to_string(),
                role,
                decl,
                vars,
                length,
            });
        }

        // Parameters.
        let mut params: Vec<ResolvedParam> = Vec::new();
        let mut param_ix: HashMap<String, usize> = HashMap::new();
        let mut field_ix: HashMap<String, String> = HashMap::new();
        for part in &parts {
            for (name, d) in &part.decl.parameters.0 {
                let n = name.as_str();
                if !is_ident(n) {
                    return self.err(
                        name.span(),
                        format!("parameter name `{n}` must be letters, digits and `_`, starting with a letter"),
                    );
                }
                if param_ix.contains_key(n) {
                    return self.err(name.span(), format!("duplicate parameter name `{n}`"));
                }
                let field = n.to_ascii_lowercase();
                if let Some(other) = field_ix.get(&field) {
                    return self.err(
                        name.span(),
                        format!("parameter `{n}` differs from `{other}` only by case; generated code needs distinct lower-case names"),
                    );
                }
                let (role, factor) = param_unit(d.unit.as_str()).ok_or_else(|| {
                    at(
                        &self.loc(d.unit.span()),
                        format!(
                            "unknown unit `{}` for parameter `{n}` (use one of: {PARAM_UNITS})",
                            d.unit.as_str()
                        ),
                    )
                })?;
                let Some(v) = &d.value else {
                    return self.err(name.span(), format!("parameter `{n}` has no `value`"));
                };
                let x = self.number(v, &part.vars)? * factor;
                let bad = match role {
                    ParamRole::Mass | ParamRole::Inertia if x <= 0.0 => Some(format!(
                        "{} `{n}` must be positive, got {}",
                        role.describe(),
                        v.as_str()
                    )),
                    _ if x < 0.0 => Some(format!(
                        "{} `{n}` must not be negative, got {}",
                        role.describe(),
                        v.as_str()
                    )),
                    // Subnormal (or overflowing once in SI) values break the solver's scaling.
                    _ if !(x == 0.0 || x.is_normal()) => Some(format!(
                        "{} `{n}` = {} is not a representable value in SI (use 0 or a number \
                         between 2.2e-308 and 1.8e308)",
                        role.describe(),
                        v.as_str()
                    )),
                    _ => None,
                };
                if let Some(msg) = bad {
                    return self.err(v.span(), msg);
                }
                param_ix.insert(n.to_string(), params.len());
                field_ix.insert(field, n.to_string());
                params.push(ResolvedParam {
                    name: n.to_string(),
                    role,
                    value: x,
                    part: part.name.clone(),
                    part_role: part.role,
                    description: d.description.clone().unwrap_or_default(),
                    loc: self.loc(name.span()),
                });
            }
        }

        // Bodies, with base geometry.
        let mut bodies: Vec<BodyWork> = Vec::new();
        let mut body_ix: HashMap<String, usize> = HashMap::new();
        for (pi, part) in parts.iter().enumerate() {
            for b in &part.decl.bodies {
                let n = b.name.as_str();
                if n == "ground" || n == "world" || n == "floor" {
                    return self.err(
                        b.name.span(),
                        format!("`{n}` is reserved and cannot name a body"),
                    );
                }
                if !is_ident(n) {
                    return self.err(
                        b.name.span(),
                        format!("body name `{n}` must be letters, digits and `_`"),
                    );
                }
                if body_ix.contains_key(n) {
                    return self.err(b.name.span(), format!("duplicate body name `{n}`"));
                }
                let cg = self.coords(&b.cg, part)?;
                let mut points = vec![("cg".to_string(), PointVal::At(cg))];
                for (pn, pd) in &b.points.0 {
                    if points.iter().any(|(x, _)| x == pn.as_str()) {
                        return self.err(
                            pn.span(),
                            format!("duplicate point `{}` on body `{n}`", pn.as_str()),
                        );
                    }
                    let v = match &**pd {
                        PointDecl::Coords(c) => {
                            PointVal::At(self.coord_list(c, pd.span(), part)?)
                        }
                        PointDecl::At(r) => {
                            PointVal::Ref(r.as_str().to_string(), self.loc(r.span()))
                        }
                    };
                    points.push((pn.as_str().to_string(), v));
                }
                let base = points
                    .iter()
                    .map(|(_, v)| match v {
                        PointVal::At(p) => Some(*p),
                        PointVal::Ref(..) => None,
                    })
                    .collect();
                let dof_names = b.dof_names.as_ref().map(|d| {
                    (
                        d.iter().map(|s| s.as_str().to_string()).collect(),
                        self.loc(d.span()),
                    )
                });
                body_ix.insert(n.to_string(), bodies.len());
                bodies.push(BodyWork {
                    name: n.to_string(),
                    part: pi,
                    description: b.description.clone().unwrap_or_default(),
                    mass: (b.mass.as_str().to_string(), self.loc(b.mass.span())),
                    inertia: b
                        .inertia
                        .as_ref()
                        .map(|i| (i.as_str().to_string(), self.loc(i.span()))),
                    points,
                    base,
                    angle: 0.0,
                    shift: [0.0, 0.0],
                    dof_names,
                    dofs: b
                        .dofs
                        .as_ref()
                        .map(|d| (d.iter().cloned().collect(), self.loc(d.span()))),
                    loc: self.loc(b.span()),
                });
            }
        }

        // Postures.
        for (pi, sel) in postures.iter().enumerate() {
            let Some(sel) = sel else { continue };
            let part = &parts[pi];
            let Some((_, posture)) = part
                .decl
                .postures
                .0
                .iter()
                .find(|(k, _)| k.as_str() == sel.as_str())
            else {
                return self.err(
                    sel.span(),
                    format!(
                        "part `{}` has no posture `{}` (it declares: {})",
                        part.name,
                        sel.as_str(),
                        list(part.decl.postures.0.iter().map(|(k, _)| k.as_str()))
                    ),
                );
            };
            for step in &posture.steps {
                self.apply_step(step, part, pi, &mut bodies, &body_ix)?;
            }
        }

        // Resolve `at` points now that every literal point is in its final place.
        let mut final_points: Vec<Vec<(String, [f64; 2])>> = Vec::new();
        for bi in 0..bodies.len() {
            let mut pts = Vec::new();
            for (pn, _) in &bodies[bi].points {
                let p = self.point_pos(&bodies, &body_ix, bi, pn, 0)?;
                pts.push((pn.clone(), p));
            }
            final_points.push(pts);
        }

        // Interfaces.
        let mut interfaces: HashMap<String, Interface> = HashMap::new();
        for part in &parts {
            for (name, d) in &part.decl.interfaces.0 {
                let n = name.as_str();
                if n == "ground" || n == "world" {
                    return self.err(
                        name.span(),
                        format!("`{n}` is reserved and cannot name an interface"),
                    );
                }
                if body_ix.contains_key(n) {
                    return self.err(
                        name.span(),
                        format!("interface `{n}` has the name of a body"),
                    );
                }
                if interfaces.contains_key(n) {
                    return self.err(
                        name.span(),
                        format!("interface `{n}` is provided by two parts"),
                    );
                }
                let angle = match &d.angle_deg {
                    Some(a) => self.number(a, &part.vars)?.to_radians(),
                    None => 0.0,
                };
                interfaces.insert(
                    n.to_string(),
                    Interface {
                        target: d.body.as_str().to_string(),
                        target_loc: self.loc(d.body.span()),
                        angle,
                    },
                );
            }
        }
        // `floor` is the ground unless a part (a vehicle) provides it.
        interfaces
            .entry("floor".to_string())
            .or_insert_with(|| Interface {
                target: "ground".into(),
                target_loc: Loc {
                    file: self.files[mid].clone(),
                    line: 0,
                    column: 0,
                },
                angle: 0.0,
            });
        // An interface names a body, the ground, or another interface (e.g. a seat frame
        // bolted to `floor`).
        let names: Vec<String> = interfaces.keys().cloned().collect();
        for name in names {
            let mut t = interfaces[&name].target.clone();
            let loc = interfaces[&name].target_loc.clone();
            let mut seen = vec![name.clone()];
            while t != "ground" && !body_ix.contains_key(&t) {
                match interfaces.get(&t) {
                    Some(_) if seen.contains(&t) => {
                        seen.push(t.clone());
                        return Err(at(
                            &loc,
                            format!("interfaces form a cycle: {}", seen.join(" → ")),
                        ));
                    }
                    Some(next) => {
                        seen.push(t.clone());
                        t = next.target.clone();
                    }
                    None => {
                        return Err(at(
                            &loc,
                            format!("unknown body or interface `{t}` for interface `{name}`"),
                        ))
                    }
                }
            }
            interfaces.get_mut(&name).unwrap().target = t;
        }

        let mut cx = Ctx {
            l: self,
            params: &params,
            param_ix: &param_ix,
            used: vec![false; params.len()],
            bodies: &bodies,
            body_ix: &body_ix,
            points: &final_points,
            interfaces: &interfaces,
        };

        // Bodies: mass and inertia parameters.
        let mut rbodies = Vec::new();
        for (bi, b) in bodies.iter().enumerate() {
            let mass = cx.param_by_name(&b.mass.0, &b.mass.1, ParamRole::Mass)?;
            let inertia = match &b.inertia {
                Some((n, l)) => Some(cx.param_by_name(n, l, ParamRole::Inertia)?),
                None => None,
            };
            let dof_slots = self.dof_slots(b, inertia.is_some())?;
            let dof_names = match &b.dof_names {
                Some((names, loc)) => {
                    if names.len() != dof_slots.len() {
                        return Err(at(
                            loc,
                            format!(
                                "body `{}` has {} DOFs ({}), but {} dof_names are given",
                                b.name,
                                dof_slots.len(),
                                slot_list(&dof_slots),
                                names.len()
                            ),
                        ));
                    }
                    names.clone()
                }
                None => dof_slots
                    .iter()
                    .map(|&s| format!("{}.{}", b.name, SLOT_NAMES[s]))
                    .collect(),
            };
            rbodies.push(ResolvedBody {
                name: b.name.clone(),
                part: parts[b.part].name.clone(),
                part_role: parts[b.part].role,
                description: b.description.clone(),
                mass,
                inertia,
                cg: final_points[bi][0].1,
                orientation: b.angle,
                points: final_points[bi].clone(),
                dof_names,
                dof_slots,
                loc: b.loc.clone(),
            });
        }
        {
            let mut seen: HashMap<&str, &str> = HashMap::new();
            for b in &rbodies {
                for d in &b.dof_names {
                    if let Some(other) = seen.insert(d, &b.name) {
                        return Err(at(
                            &b.loc,
                            format!(
                                "DOF name `{d}` of body `{}` is also used by body `{other}`",
                                b.name
                            ),
                        ));
                    }
                }
            }
        }

        // Elements.
        let mut elements: Vec<ResolvedElement> = Vec::new();
        for part in &parts {
            for e in &part.decl.elements {
                let loc = cx.l.loc(e.span());
                let before = elements.len();
                cx.element(e, &part.name, &part.vars, loc.clone(), &mut elements)?;
                if elements.len() == before {
                    return Err(at(&loc, "element has neither stiffness nor damping"));
                }
                for el in &mut elements[before..] {
                    el.part_role = part.role;
                }
            }
        }
        {
            let mut seen: HashMap<&str, &Loc> = HashMap::new();
            for e in &elements {
                if seen.insert(&e.name, &e.loc).is_some() {
                    return Err(at(&e.loc, format!("duplicate element name `{}`", e.name)));
                }
            }
        }
        let analysis = cx.analysis(&parts, &elements, mf.design.as_ref())?;
        for (i, used) in cx.used.iter().enumerate() {
            if !used {
                return Err(at(
                    &params[i].loc,
                    format!("parameter `{}` is declared but never used", params[i].name),
                ));
            }
        }
        for (bi, b) in rbodies.iter().enumerate() {
            let touches = elements.iter().any(|e| match &e.geometry {
                ElementGeometry::Translational { a, b, .. } => {
                    a.anchor == Anchor::Body(bi) || b.anchor == Anchor::Body(bi)
                }
                ElementGeometry::Rotational { a, b } => {
                    *a == Anchor::Body(bi) || *b == Anchor::Body(bi)
                }
            });
            if !touches {
                return Err(at(
                    &b.loc,
                    format!(
                        "body `{}` is not connected to anything: no element acts on it",
                        b.name
                    ),
                ));
            }
        }

        // DOF order.
        let dof_order = match &mf.dof_order {
            None => None,
            Some(list) => {
                let all: Vec<&String> = rbodies.iter().flat_map(|b| b.dof_names.iter()).collect();
                let mut seen = Vec::new();
                for d in list {
                    if !all.iter().any(|a| *a == d.as_str()) {
                        return self.err(
                            d.span(),
                            format!("unknown DOF `{}` in dof_order", d.as_str()),
                        );
                    }
                    if seen.contains(&d.as_str().to_string()) {
                        return self.err(
                            d.span(),
                            format!("DOF `{}` listed twice in dof_order", d.as_str()),
                        );
                    }
                    seen.push(d.as_str().to_string());
                }
                let missing: Vec<&str> = all
                    .iter()
                    .filter(|a| !seen.contains(a))
                    .map(|s| s.as_str())
                    .collect();
                if !missing.is_empty() {
                    return self.err(
                        mf.model.span(),
                        format!("dof_order misses DOFs: {}", missing.join(", ")),
                    );
                }
                Some(seen)
            }
        };

        Ok(ResolvedModel {
            name: mf.model.as_str().to_string(),
            description: mf.description.clone().unwrap_or_default(),
            source: self.files[mid].clone(),
            files: self.files.clone(),
            params,
            bodies: rbodies,
            elements,
            dof_order,
            sites: analysis.sites,
            limits: analysis.limits,
            design: analysis.design,
            carried: analysis.carried,
        })
    }

    /// A scalar: a number, or `$var` / `-$var` referring to a part variable.
    fn number(&self, s: &S<String>, vars: &HashMap<String, f64>) -> Result<f64> {
        let t = s.as_str().trim();
        let (neg, body) = match t.strip_prefix('-') {
            Some(r) if r.starts_with('$') => (true, r),
            _ => (false, t),
        };
        let v = if let Some(name) = body.strip_prefix('$') {
            match vars.get(name) {
                Some(v) => *v,
                None => return self.err(s.span(), format!("unknown variable `${name}`")),
            }
        } else {
            match t.parse::<f64>() {
                Ok(v) => v,
                Err(_) => return self.err(s.span(), format!("`{t}` is not a number")),
            }
        };
        if !v.is_finite() {
            return self.err(s.span(), format!("`{t}` is not a finite number"));
        }
        Ok(if neg { -v } else { v })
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

    /// Current position of point `pn` of body `bi`, following `at` references.
    fn point_pos(
        &self,
        bodies: &[BodyWork],
        body_ix: &HashMap<String, usize>,
        bi: usize,
        pn: &str,
        depth: usize,
    ) -> Result<[f64; 2]> {
        let b = &bodies[bi];
        let Some((_, v)) = b.points.iter().find(|(n, _)| n == pn) else {
            unreachable!("caller checked the point exists")
        };
        match v {
            PointVal::At(p) => Ok(*p),
            PointVal::Ref(r, loc) => {
                if depth > 8 {
                    return Err(at(loc, format!("point reference `{r}` is circular")));
                }
                let (tb, tp) = self.split_point(r, loc, bodies, body_ix)?;
                self.point_pos(bodies, body_ix, tb, &tp, depth + 1)
            }
        }
    }

    fn split_point(
        &self,
        r: &str,
        loc: &Loc,
        bodies: &[BodyWork],
        body_ix: &HashMap<String, usize>,
    ) -> Result<(usize, String)> {
        let (bn, pn) = r.split_once('.').unwrap_or((r, "cg"));
        let Some(&bi) = body_ix.get(bn) else {
            return Err(at(
                loc,
                format!("unknown body `{bn}` in point reference `{r}`"),
            ));
        };
        if !bodies[bi].points.iter().any(|(n, _)| n == pn) {
            return Err(at(
                loc,
                format!(
                    "body `{bn}` has no point `{pn}` (its points: {})",
                    list(bodies[bi].points.iter().map(|(n, _)| n.as_str()))
                ),
            ));
        }
        Ok((bi, pn.to_string()))
    }

    fn apply_step(
        &self,
        step: &S<PostureStep>,
        part: &PartWork,
        pi: usize,
        bodies: &mut [BodyWork],
        body_ix: &HashMap<String, usize>,
    ) -> Result<()> {
        let pick = |names: &[S<String>]| -> Result<Vec<usize>> {
            names
                .iter()
                .map(|n| match body_ix.get(n.as_str()) {
                    Some(&i) if bodies[i].part == pi => Ok(i),
                    Some(_) => self.err(
                        n.span(),
                        format!(
                            "posture of part `{}` cannot move body `{}` of another part",
                            part.name,
                            n.as_str()
                        ),
                    ),
                    None => self.err(
                        n.span(),
                        format!("unknown body `{}` in posture", n.as_str()),
                    ),
                })
                .collect()
        };
        let move_body = |b: &mut BodyWork, angle: f64, pivot: [f64; 2], shift: [f64; 2]| {
            let tr = |p: [f64; 2]| {
                let r = rot(angle, [p[0] - pivot[0], p[1] - pivot[1]]);
                [r[0] + pivot[0] + shift[0], r[1] + pivot[1] + shift[1]]
            };
            for (_, v) in b.points.iter_mut() {
                if let PointVal::At(p) = v {
                    *p = tr(*p);
                }
            }
            b.angle += angle;
            let s = tr(b.shift);
            // shift maps base origin: T(p) = R p + t; composing with the step gives R' = Rs R,
            // t' = step(t) applied as a point.
            b.shift = [s[0], s[1]];
        };
        match &**step {
            PostureStep::Rotate(r) => {
                let ids = pick(&r.bodies)?;
                let loc = self.loc(r.about.span());
                let (pb, pp) = self.split_point(r.about.as_str(), &loc, bodies, body_ix)?;
                let pivot = self.point_pos(bodies, body_ix, pb, &pp, 0)?;
                let angle = self.number(&r.angle_deg, &part.vars)?.to_radians();
                for i in ids {
                    move_body(&mut bodies[i], angle, pivot, [0.0, 0.0]);
                }
            }
            PostureStep::Translate(t) => {
                let ids = pick(&t.bodies)?;
                let shift = match (&t.by, &t.attach, &t.to) {
                    (Some(by), None, None) => self.coords(by, part)?,
                    (None, Some(att), Some(to)) => {
                        let loc = self.loc(att.span());
                        let (ab, ap) = self.split_point(att.as_str(), &loc, bodies, body_ix)?;
                        if !ids.contains(&ab) {
                            return self.err(
                                att.span(),
                                format!("`attach` point `{}` must belong to one of the translated bodies", att.as_str()),
                            );
                        }
                        let Some(&tb) = body_ix.get(to.as_str()) else {
                            return self.err(to.span(), format!("unknown body `{}`", to.as_str()));
                        };
                        let k = bodies[ab].points.iter().position(|(n, _)| *n == ap).unwrap();
                        let Some(p0) = bodies[ab].base[k] else {
                            return self.err(att.span(), "`attach` needs a point given by coordinates");
                        };
                        let target = {
                            let b = &bodies[tb];
                            let r = rot(b.angle, p0);
                            [r[0] + b.shift[0], r[1] + b.shift[1]]
                        };
                        let b = &bodies[ab];
                        let r = rot(b.angle, p0);
                        let now = [r[0] + b.shift[0], r[1] + b.shift[1]];
                        [target[0] - now[0], target[1] - now[1]]
                    }
                    _ => {
                        return self.err(
                            step.span(),
                            "translate needs either `by: [dx, dz]` or both `attach: body.point` and `to: body`",
                        )
                    }
                };
                for i in ids {
                    move_body(&mut bodies[i], 0.0, [0.0, 0.0], shift);
                }
            }
        }
        Ok(())
    }
}

/// Position of the key named in an "Unknown field `x`" message: the first `x:` that
/// stands as a mapping key (after indentation, `{`, `,` or `- `).
fn locate_key(text: &str, msg: &str) -> Option<(usize, usize)> {
    let rest = msg.strip_prefix("Unknown field `")?;
    let key = &rest[..rest.find('`')?];
    if key.is_empty() {
        return None;
    }
    for (ln, line) in text.lines().enumerate() {
        let mut from = 0;
        while let Some(i) = line[from..].find(key) {
            let j = from + i;
            let before = line[..j].trim_end();
            let after = &line[j + key.len()..];
            let key_start = before.is_empty()
                || before.ends_with('{')
                || before.ends_with(',')
                || before.ends_with('-');
            if key_start && after.trim_start().starts_with(':') {
                return Some((ln + 1, line[..j].chars().count() + 1));
            }
            from = j + key.len();
        }
    }
    None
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

/// Resolution context for elements.
struct Ctx<'a, 'r> {
    l: &'a Loader<'r>,
    params: &'a [ResolvedParam],
    param_ix: &'a HashMap<String, usize>,
    used: Vec<bool>,
    bodies: &'a [BodyWork],
    body_ix: &'a HashMap<String, usize>,
    points: &'a [Vec<(String, [f64; 2])>],
    interfaces: &'a HashMap<String, Interface>,
}

/// A resolved element end reference.
struct Target {
    anchor: Anchor,
    /// Explicit point position if the reference named one.
    position: Option<[f64; 2]>,
    /// Frame angle if the reference is an interface.
    frame: Option<f64>,
    /// Whether the body has a rotation DOF.
    rotates: bool,
}

impl<'a, 'r> Ctx<'a, 'r> {
    fn param_by_name(&mut self, n: &str, loc: &Loc, role: ParamRole) -> Result<usize> {
        let Some(&i) = self.param_ix.get(n) else {
            return Err(at(loc, format!("unknown parameter `{n}`")));
        };
        let p = &self.params[i];
        if p.role != role {
            return Err(at(
                loc,
                format!(
                    "parameter `{n}` is a {} ({}) but is used as a {}",
                    p.role.describe(),
                    p.role.si_unit(),
                    role.describe()
                ),
            ));
        }
        self.used[i] = true;
        Ok(i)
    }

    fn param(&mut self, s: &Option<S<String>>, role: ParamRole) -> Result<Option<usize>> {
        match s {
            None => Ok(None),
            Some(s) => {
                let loc = self.l.loc(s.span());
                Ok(Some(self.param_by_name(s.as_str(), &loc, role)?))
            }
        }
    }

    fn weighting(&self, s: &Option<S<String>>, default: WeightingClass) -> Result<WeightingClass> {
        match s {
            None => Ok(default),
            Some(s) => WeightingClass::from_name(s.as_str()).ok_or_else(|| {
                at(
                    &self.l.loc(s.span()),
                    format!(
                        "unknown weighting `{}` (use Wk, Wd, Wc, We, Wj, Wf or none)",
                        s.as_str()
                    ),
                )
            }),
        }
    }

    /// Resolve `ground`, an interface, `body` or `body.point`.
    fn target(&self, s: &S<String>) -> Result<Target> {
        let r = s.as_str();
        let loc = self.l.loc(s.span());
        if r == "ground" {
            return Ok(Target {
                anchor: Anchor::Ground,
                position: None,
                frame: None,
                rotates: false,
            });
        }
        if let Some(itf) = self.interfaces.get(r) {
            let anchor = if itf.target == "ground" {
                Anchor::Ground
            } else {
                Anchor::Body(self.body_ix[&itf.target])
            };
            let rotates = match anchor {
                Anchor::Body(i) => self.bodies[i].inertia.is_some(),
                Anchor::Ground => false,
            };
            return Ok(Target {
                anchor,
                position: None,
                frame: Some(itf.angle),
                rotates,
            });
        }
        let (bn, pn) = match r.split_once('.') {
            Some((b, p)) => (b, Some(p)),
            None => (r, None),
        };
        let Some(&bi) = self.body_ix.get(bn) else {
            let hint = if pn.is_none() {
                format!("unknown body or interface `{bn}`")
            } else {
                format!("unknown body `{bn}` in `{r}`")
            };
            return Err(at(&loc, hint));
        };
        let position = match pn {
            None => None,
            Some(pn) => match self.points[bi].iter().find(|(n, _)| n == pn) {
                Some((_, p)) => Some(*p),
                None => {
                    return Err(at(
                        &loc,
                        format!(
                            "body `{bn}` has no point `{pn}` (its points: {})",
                            list(self.points[bi].iter().map(|(n, _)| n.as_str()))
                        ),
                    ))
                }
            },
        };
        Ok(Target {
            anchor: Anchor::Body(bi),
            position,
            frame: None,
            rotates: self.bodies[bi].inertia.is_some(),
        })
    }

    /// The first end of an element: must be a body point (`body` alone means its CG).
    fn point_end(&self, s: &S<String>) -> Result<(usize, [f64; 2])> {
        let t = self.target(s)?;
        match t.anchor {
            Anchor::Body(bi) if t.frame.is_none() => {
                Ok((bi, t.position.unwrap_or(self.points[bi][0].1)))
            }
            _ => Err(at(
                &self.l.loc(s.span()),
                format!("`{}` must be a body point (`body.point`)", s.as_str()),
            )),
        }
    }

    fn frame_angle(&self, s: &Option<S<String>>, default: f64) -> Result<f64> {
        let Some(s) = s else { return Ok(default) };
        let n = s.as_str();
        if n == "world" {
            return Ok(0.0);
        }
        if let Some(itf) = self.interfaces.get(n) {
            return Ok(itf.angle);
        }
        if let Some(&bi) = self.body_ix.get(n) {
            return Ok(self.bodies[bi].angle);
        }
        Err(at(
            &self.l.loc(s.span()),
            format!("unknown frame `{n}` (use world, a body or an interface)"),
        ))
    }

    fn default_weighting(axis: [f64; 2]) -> WeightingClass {
        if axis[0].abs() >= axis[1].abs() {
            WeightingClass::Wd
        } else {
            WeightingClass::Wk
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn push_translational(
        &mut self,
        out: &mut Vec<ResolvedElement>,
        name: String,
        group: &str,
        part: &str,
        a: End,
        b: End,
        axis: [f64; 2],
        k: &Option<S<String>>,
        c: &Option<S<String>>,
        w: &Option<S<String>>,
        loc: &Loc,
    ) -> Result<()> {
        let stiffness = self.param(k, ParamRole::TranslationalStiffness)?;
        let damping = self.param(c, ParamRole::TranslationalDamping)?;
        if stiffness.is_none() && damping.is_none() {
            return Ok(());
        }
        let weighting = self.weighting(w, Self::default_weighting(axis))?;
        out.push(ResolvedElement {
            name,
            group: group.to_string(),
            part: part.to_string(),
            part_role: PartRole::Unassigned,
            geometry: ElementGeometry::Translational { a, b, axis },
            stiffness,
            damping,
            weighting,
            loc: loc.clone(),
        });
        Ok(())
    }

    fn element(
        &mut self,
        e: &S<ElementDecl>,
        part: &str,
        vars: &HashMap<String, f64>,
        loc: Loc,
        out: &mut Vec<ResolvedElement>,
    ) -> Result<()> {
        match &**e {
            ElementDecl::Bushing(d) => {
                let g = d.name.as_str();
                let (ab, p) = self.point_end(&d.at)?;
                let t = self.target(&d.to)?;
                if t.anchor == Anchor::Body(ab) {
                    return Err(at(
                        &self.l.loc(d.to.span()),
                        "a bushing must join two different bodies",
                    ));
                }
                let (a, b) = ends(ab, p, t.anchor, t.position.unwrap_or(p));
                for (iso, per, axis_name) in [
                    (&d.k, &d.kx, "kx"),
                    (&d.k, &d.kz, "kz"),
                    (&d.c, &d.cx, "cx"),
                    (&d.c, &d.cz, "cz"),
                ] {
                    if iso.is_some() && per.is_some() {
                        return Err(at(&loc, format!("bushing `{g}`: give either the isotropic value or `{axis_name}`, not both")));
                    }
                }
                let w = d.weighting.as_ref();
                let kx = d.kx.clone().or_else(|| d.k.clone());
                let kz = d.kz.clone().or_else(|| d.k.clone());
                let cx = d.cx.clone().or_else(|| d.c.clone());
                let cz = d.cz.clone().or_else(|| d.c.clone());
                self.push_translational(
                    out,
                    format!("{g}.x"),
                    g,
                    part,
                    a,
                    b,
                    [1.0, 0.0],
                    &kx,
                    &cx,
                    &w.and_then(|w| w.x.clone()),
                    &loc,
                )?;
                self.push_translational(
                    out,
                    format!("{g}.z"),
                    g,
                    part,
                    a,
                    b,
                    [0.0, 1.0],
                    &kz,
                    &cz,
                    &w.and_then(|w| w.z.clone()),
                    &loc,
                )?;
                if d.kr.is_some() || d.cr.is_some() {
                    let rb = t.anchor;
                    // The other end may be a body without a rotation DOF (a point mass, e.g.
                    // a vehicle floor): its rotation is fixed at zero, like the ground's.
                    let _ = t.rotates;
                    if self.bodies[ab].inertia.is_none() {
                        return Err(at(&loc, format!("bushing `{g}`: rotational stiffness/damping needs the body it is declared on (`at`) to have inertia (a point mass has no rotation)")));
                    }
                    let stiffness = self.param(&d.kr, ParamRole::RotationalStiffness)?;
                    let damping = self.param(&d.cr, ParamRole::RotationalDamping)?;
                    let weighting =
                        self.weighting(&w.and_then(|w| w.rotation.clone()), WeightingClass::We)?;
                    out.push(ResolvedElement {
                        name: format!("{g}.rot"),
                        group: g.to_string(),
                        part: part.to_string(),
                        part_role: PartRole::Unassigned,
                        geometry: ElementGeometry::Rotational {
                            a: Anchor::Body(ab),
                            b: rb,
                        },
                        stiffness,
                        damping,
                        weighting,
                        loc: loc.clone(),
                    });
                }
                let _ = vars;
            }
            ElementDecl::Contact(d) => {
                let g = d.name.as_str();
                let (ab, p) = self.point_end(&d.point)?;
                let t = self.target(&d.to)?;
                if t.anchor == Anchor::Body(ab) {
                    return Err(at(
                        &self.l.loc(d.to.span()),
                        "a contact must join two different bodies",
                    ));
                }
                let frame = self.frame_angle(&d.frame, t.frame.unwrap_or(0.0))?;
                let (a, b) = ends(ab, p, t.anchor, t.position.unwrap_or(p));
                if d.axes.is_empty() {
                    return Err(at(&loc, format!("contact `{g}` has no axes")));
                }
                for ax in &d.axes {
                    let local = match (&ax.axis, &ax.angle_deg) {
                        (Some(a), None) => match a.as_str() {
                            "x" => 0.0,
                            "z" => std::f64::consts::FRAC_PI_2,
                            other => {
                                return Err(at(&self.l.loc(a.span()), format!("unknown axis `{other}` (use x or z of the frame, or angle_deg)")))
                            }
                        },
                        (None, Some(an)) => self.l.number(an, vars)?.to_radians(),
                        _ => return Err(at(&self.l.loc(ax.span()), "give exactly one of `axis` or `angle_deg`")),
                    };
                    if ax.k.is_none() && ax.c.is_none() {
                        return Err(at(
                            &self.l.loc(ax.span()),
                            format!(
                                "axis `{}` of contact `{g}` has neither `k` nor `c`",
                                ax.name.as_str()
                            ),
                        ));
                    }
                    let th = frame + local;
                    let axis = [th.cos(), th.sin()];
                    self.push_translational(
                        out,
                        format!("{g}.{}", ax.name.as_str()),
                        g,
                        part,
                        a,
                        b,
                        axis,
                        &ax.k,
                        &ax.c,
                        &ax.weighting,
                        &self.l.loc(ax.span()),
                    )?;
                }
            }
            ElementDecl::InclinedSpring(d) => {
                let g = d.name.as_str();
                let (ab, p) = self.point_end(&d.from)?;
                let t = self.target(&d.to)?;
                if t.anchor == Anchor::Body(ab) {
                    return Err(at(
                        &self.l.loc(d.to.span()),
                        "an inclined spring must join two different bodies",
                    ));
                }
                let axis = match (&d.angle_deg, &d.through) {
                    (Some(an), None) => {
                        let th = self.frame_angle(&d.frame, t.frame.unwrap_or(0.0))?
                            + self.l.number(an, vars)?.to_radians();
                        [th.cos(), th.sin()]
                    }
                    (None, Some(th)) => {
                        if th.len() != 2 {
                            return Err(at(&self.l.loc(th.span()), "`through` needs two points"));
                        }
                        let (_, p1) = self.point_end(&th[0])?;
                        let (_, p2) = self.point_end(&th[1])?;
                        unit(p1, p2).ok_or_else(|| {
                            at(&self.l.loc(th.span()), "the two `through` points coincide")
                        })?
                    }
                    _ => {
                        return Err(at(
                            &loc,
                            format!(
                            "inclined spring `{g}`: give exactly one of `angle_deg` or `through`"
                        ),
                        ))
                    }
                };
                let (a, b) = ends(ab, p, t.anchor, t.position.unwrap_or(p));
                self.push_translational(
                    out,
                    g.to_string(),
                    g,
                    part,
                    a,
                    b,
                    axis,
                    &d.k,
                    &d.c,
                    &d.weighting,
                    &loc,
                )?;
            }
            ElementDecl::SpringDamper(d) => {
                let g = d.name.as_str();
                let (ab, p) = self.point_end(&d.from)?;
                let t = self.target(&d.to)?;
                let Some(q) = t.position else {
                    return Err(at(&self.l.loc(d.to.span()), "a spring_damper needs `to: body.point` (its axis is the line between the points)"));
                };
                if t.anchor == Anchor::Body(ab) {
                    return Err(at(
                        &self.l.loc(d.to.span()),
                        "a spring_damper must join two different bodies",
                    ));
                }
                let axis = unit(p, q).ok_or_else(|| at(&loc, format!("spring_damper `{g}`: the two points coincide, so it has no axis; use a contact or inclined_spring")))?;
                let (a, b) = ends(ab, p, t.anchor, q);
                self.push_translational(
                    out,
                    g.to_string(),
                    g,
                    part,
                    a,
                    b,
                    axis,
                    &d.k,
                    &d.c,
                    &d.weighting,
                    &loc,
                )?;
            }
            ElementDecl::RotationalSpringDamper(d) => {
                let g = d.name.as_str();
                let ta = self.target(&d.from)?;
                let tb = self.target(&d.to)?;
                for (t, s) in [(&ta, &d.from), (&tb, &d.to)] {
                    if t.position.is_some() {
                        return Err(at(
                            &self.l.loc(s.span()),
                            format!(
                                "`{}`: a rotational spring-damper joins bodies, not points",
                                s.as_str()
                            ),
                        ));
                    }
                }
                let Anchor::Body(ab) = ta.anchor else {
                    return Err(at(&self.l.loc(d.from.span()), "`from` must be a body"));
                };
                if ta.anchor == tb.anchor {
                    return Err(at(
                        &self.l.loc(d.to.span()),
                        "a rotational spring-damper must join two different bodies",
                    ));
                }
                if !ta.rotates {
                    return Err(at(&loc, format!("rotational spring-damper `{g}` needs `from` to have inertia (a point mass has no rotation)")));
                }
                let stiffness = self.param(&d.k, ParamRole::RotationalStiffness)?;
                let damping = self.param(&d.c, ParamRole::RotationalDamping)?;
                if stiffness.is_none() && damping.is_none() {
                    return Ok(());
                }
                let weighting = self.weighting(&d.weighting, WeightingClass::We)?;
                out.push(ResolvedElement {
                    name: g.to_string(),
                    group: g.to_string(),
                    part: part.to_string(),
                    part_role: PartRole::Unassigned,
                    geometry: ElementGeometry::Rotational {
                        a: Anchor::Body(ab),
                        b: tb.anchor,
                    },
                    stiffness,
                    damping,
                    weighting,
                    loc,
                });
            }
        }
        Ok(())
    }
}

/// The two ends of a translational element: body `ab`'s point `p` and `b`'s point `q`.
fn ends(ab: usize, p: [f64; 2], b: Anchor, q: [f64; 2]) -> (End, End) {
    (
        End {
            anchor: Anchor::Body(ab),
            position: p,
        },
        End {
            anchor: b,
            position: q,
        },
    )
}

fn unit(p: [f64; 2], q: [f64; 2]) -> Option<[f64; 2]> {
    let d = [q[0] - p[0], q[1] - p[1]];
    let n = (d[0] * d[0] + d[1] * d[1]).sqrt();
    (n > 1e-9).then(|| [d[0] / n, d[1] / n])
}
