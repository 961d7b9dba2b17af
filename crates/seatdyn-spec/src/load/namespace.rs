//! Part reuse: a part referenced `as: PREFIX` has every name it defines — bodies (and so
//! their points and default DOF names), DOF names, parameters, elements, joints, carried
//! masses and the interfaces it provides — renamed `PREFIX_name`, and every reference
//! inside the part to one of those names follows. Names the part does not define (the
//! interfaces it needs, `ground`, `floor`, `world`) are left alone, so two copies of an
//! occupant attach to the same seat.

use crate::decl::*;
use std::collections::HashSet;

/// The names a part defines, by kind.
struct Defined {
    places: HashSet<String>,
    params: HashSet<String>,
    groups: HashSet<String>,
}

/// Rename `s` in place (keeping its span) when `f` gives a new name.
fn rename(s: &mut S<String>, f: &dyn Fn(&str) -> Option<String>) {
    if let Some(n) = f(s.as_str()) {
        *s = S::new(*s.span(), n);
    }
}

fn rename_opt(s: &mut Option<S<String>>, f: &dyn Fn(&str) -> Option<String>) {
    if let Some(s) = s {
        rename(s, f);
    }
}

/// Prefix the head of `head.rest` when `head` is in `set`.
fn head_in(set: &HashSet<String>, prefix: &str, r: &str) -> Option<String> {
    let (head, rest) = match r.split_once('.') {
        Some((h, t)) => (h, Some(t)),
        None => (r, None),
    };
    set.contains(head).then(|| match rest {
        Some(t) => format!("{prefix}_{head}.{t}"),
        None => format!("{prefix}_{head}"),
    })
}

/// Apply `as: prefix` (if any) and `connect:` (needed name → the name it attaches to) to
/// a part declaration.
pub(super) fn prefix_part(decl: &mut PartFile, prefix: Option<&str>, connect: &[(String, String)]) {
    let d = Defined {
        places: decl
            .bodies
            .iter()
            .map(|b| b.name.as_str().to_string())
            .chain(
                decl.interfaces
                    .0
                    .iter()
                    .map(|(k, _)| k.as_str().to_string()),
            )
            .chain(
                decl.carried_masses
                    .iter()
                    .map(|c| c.name.as_str().to_string()),
            )
            .collect(),
        params: decl
            .parameters
            .0
            .iter()
            .map(|(k, _)| k.as_str().to_string())
            .collect(),
        groups: decl.elements.iter().map(|e| group(e).to_string()).collect(),
    };
    let connected = |r: &str| {
        let (head, rest) = r.split_once('.').map_or((r, None), |(h, t)| (h, Some(t)));
        let (_, to) = connect.iter().find(|(k, _)| k == head)?;
        Some(rest.map_or(to.clone(), |t| format!("{to}.{t}")))
    };
    let Some(prefix) = prefix else {
        let place = |r: &str| connected(r);
        apply(decl, &place, &|_| None, &|_| None, &|_| None);
        return;
    };
    let place = |r: &str| head_in(&d.places, prefix, r).or_else(|| connected(r));
    let param = |r: &str| d.params.contains(r).then(|| format!("{prefix}_{r}"));
    let elem = |r: &str| head_in(&d.groups, prefix, r);
    let all = |r: &str| Some(format!("{prefix}_{r}"));
    apply(decl, &place, &param, &elem, &all);
}

/// The names a part defines as places (bodies, interfaces, carried masses): what other
/// parts and `connect:` values may attach to.
pub(super) fn defined_places(decl: &PartFile) -> impl Iterator<Item = &str> {
    let bodies = decl.bodies.iter().map(|b| b.name.as_str());
    let interfaces = decl.interfaces.0.iter().map(|(k, _)| k.as_str());
    let carried = decl.carried_masses.iter().map(|c| c.name.as_str());
    bodies.chain(interfaces).chain(carried)
}

/// The places a part refers to but does not define (the interfaces it needs, `ground`,
/// `floor`): the only names a `connect:` key may name. Every reference goes through
/// `apply`'s `place`, so recording its heads there misses none.
pub(super) fn needed_places(decl: &PartFile) -> Vec<String> {
    let defined: HashSet<&str> = defined_places(decl).collect();
    let seen = std::cell::RefCell::new(Vec::<String>::new());
    let record = |r: &str| {
        let head = r.split_once('.').map_or(r, |(h, _)| h);
        if !defined.contains(head) && !seen.borrow().iter().any(|s| s == head) {
            seen.borrow_mut().push(head.to_string());
        }
        None
    };
    apply(&mut decl.clone(), &record, &|_| None, &|_| None, &|_| None);
    seen.into_inner()
}

/// Rename every definition and reference of `decl`: `place` for bodies, points and
/// interfaces, `param` for parameters, `elem` for element names, `all` for the names
/// only defined here (DOFs, element groups, joints, carried masses, the part).
fn apply(decl: &mut PartFile, place: F, param: F, elem: F, all: F) {
    rename(&mut decl.part, all);
    for (k, _) in &mut decl.parameters.0 {
        rename(k, param);
    }
    for b in &mut decl.bodies {
        bodies(b, place, param, all);
    }
    for (k, i) in &mut decl.interfaces.0 {
        rename(k, place);
        modify(i, |i| rename(&mut i.body, place));
    }
    for e in &mut decl.elements {
        element(e, place, param, all);
    }
    for j in &mut decl.joints {
        joint(j, place, all);
    }
    for (_, p) in &mut decl.postures.0 {
        posture(p, place);
    }
    for c in &mut decl.carried_masses {
        carried(c, place, param, all);
    }
    for (_, s) in &mut decl.sites.0 {
        site(s, place, elem);
    }
    for (k, _) in &mut decl.limits.0 {
        rename(k, elem);
    }
    for (k, _) in &mut decl.design.0 {
        rename(k, param);
    }
}

type F<'a> = &'a dyn Fn(&str) -> Option<String>;

/// The group name of an element declaration (the name its resolved elements start with).
pub(super) fn group(e: &ElementDecl) -> &str {
    match e {
        ElementDecl::Bushing(d) => d.name.as_str(),
        ElementDecl::Contact(d) => d.name.as_str(),
        ElementDecl::InclinedSpring(d) => d.name.as_str(),
        ElementDecl::SpringDamper(d) => d.name.as_str(),
        ElementDecl::RotationalSpringDamper(d) => d.name.as_str(),
    }
}

/// Change a spanned declaration in place, keeping its span (`Spanned` has no `DerefMut`).
pub(super) fn modify<T: Clone>(s: &mut S<T>, f: impl FnOnce(&mut T)) {
    let mut v = (**s).clone();
    f(&mut v);
    *s = S::new(*s.span(), v);
}

fn bodies(b: &mut S<BodyDecl>, place: F, param: F, all: F) {
    modify(b, |b| {
        rename(&mut b.name, place);
        rename(&mut b.mass, param);
        rename_opt(&mut b.inertia, param);
        for (_, p) in &mut b.points.0 {
            modify(p, |p| {
                if let PointDecl::At(r) = p {
                    rename(r, place);
                }
            });
        }
        if let Some(names) = &mut b.dof_names {
            modify(names, |v| v.iter_mut().for_each(|n| rename(n, all)));
        }
    });
}

fn element(e: &mut S<ElementDecl>, place: F, param: F, all: F) {
    modify(e, |e| element_decl(e, place, param, all));
}

fn element_decl(e: &mut ElementDecl, place: F, param: F, all: F) {
    match e {
        ElementDecl::Bushing(d) => {
            rename(&mut d.name, all);
            rename(&mut d.at, place);
            rename(&mut d.to, place);
            for p in [
                &mut d.k, &mut d.c, &mut d.kx, &mut d.kz, &mut d.cx, &mut d.cz, &mut d.kr,
                &mut d.cr,
            ] {
                rename_opt(p, param);
            }
        }
        ElementDecl::Contact(d) => {
            rename(&mut d.name, all);
            rename(&mut d.point, place);
            rename(&mut d.to, place);
            rename_opt(&mut d.frame, place);
            for a in &mut d.axes {
                modify(a, |a| {
                    rename_opt(&mut a.k, param);
                    rename_opt(&mut a.c, param);
                    law_params(&mut a.stop, &mut a.friction, param);
                });
            }
        }
        ElementDecl::InclinedSpring(d) => {
            rename(&mut d.name, all);
            rename(&mut d.from, place);
            rename(&mut d.to, place);
            rename_opt(&mut d.frame, place);
            if let Some(t) = &mut d.through {
                modify(t, |v| v.iter_mut().for_each(|p| rename(p, place)));
            }
            rename_opt(&mut d.k, param);
            rename_opt(&mut d.c, param);
            law_params(&mut d.stop, &mut d.friction, param);
        }
        ElementDecl::SpringDamper(d) => {
            rename(&mut d.name, all);
            rename(&mut d.from, place);
            rename(&mut d.to, place);
            rename_opt(&mut d.k, param);
            rename_opt(&mut d.c, param);
            law_params(&mut d.stop, &mut d.friction, param);
        }
        ElementDecl::RotationalSpringDamper(d) => {
            rename(&mut d.name, all);
            rename(&mut d.from, place);
            rename(&mut d.to, place);
            rename_opt(&mut d.k, param);
            rename_opt(&mut d.c, param);
            law_params(&mut d.stop, &mut d.friction, param);
        }
    }
}

/// The parameters a stop and a friction law name.
fn law_params(stop: &mut Option<S<StopDecl>>, friction: &mut Option<S<FrictionDecl>>, param: F) {
    if let Some(s) = stop {
        modify(s, |s| {
            rename(&mut s.k, param);
            rename_opt(&mut s.c, param);
        });
    }
    if let Some(f) = friction {
        modify(f, |f| {
            rename(&mut f.force, param);
            rename_opt(&mut f.static_force, param);
        });
    }
}

fn joint(j: &mut S<JointDecl>, place: F, all: F) {
    modify(j, |j| joint_decl(j, place, all));
}

fn joint_decl(j: &mut JointDecl, place: F, all: F) {
    match j {
        JointDecl::Pin(d) | JointDecl::Weld(d) => {
            rename(&mut d.name, all);
            rename(&mut d.at, place);
            rename(&mut d.to, place);
        }
        JointDecl::Slider(d) => {
            rename(&mut d.name, all);
            rename(&mut d.at, place);
            rename(&mut d.to, place);
            rename_opt(&mut d.frame, place);
        }
    }
}

fn posture(p: &mut S<PostureDecl>, place: F) {
    modify(p, |p| {
        for step in &mut p.steps {
            modify(step, |step| match step {
                PostureStep::Rotate(r) => {
                    r.bodies.iter_mut().for_each(|b| rename(b, place));
                    rename(&mut r.about, place);
                }
                PostureStep::Translate(t) => {
                    t.bodies.iter_mut().for_each(|b| rename(b, place));
                    rename_opt(&mut t.attach, place);
                    rename_opt(&mut t.to, place);
                }
            });
        }
    });
}

fn carried(c: &mut S<CarriedDecl>, place: F, param: F, all: F) {
    modify(c, |c| {
        rename(&mut c.name, all);
        rename(&mut c.mass, param);
        rename(&mut c.on, place);
    });
}

fn site(s: &mut S<SiteDecl>, place: F, elem: F) {
    modify(s, |s| {
        rename_opt(&mut s.point, place);
        if let Some(g) = &mut s.support_of {
            modify(g, |g| match g {
                Names::One(n) => {
                    if let Some(m) = elem(n) {
                        *n = m;
                    }
                }
                Names::Many(v) => v.iter_mut().for_each(|n| rename(n, elem)),
            });
        }
    });
}
