//! The YAML schema as written by the user (before resolution). Every value that an error
//! may need to point at is `Spanned`.

// `description` fields are documentation for readers of the YAML; the loader accepts them
// and does not need all of them.
#![allow(dead_code)]

use marked_yaml::Spanned;
use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer};
use std::fmt;
use std::marker::PhantomData;

pub type S<T> = Spanned<T>;

pub use crate::law_decl::*;

/// A mapping that keeps the order of its keys (parameter order is the generated struct's).
#[derive(Debug, Clone)]
pub struct Ordered<V>(pub Vec<(S<String>, V)>);

impl<V> Default for Ordered<V> {
    fn default() -> Self {
        Ordered(Vec::new())
    }
}

impl<'de, V: Deserialize<'de>> Deserialize<'de> for Ordered<V> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V2<V>(PhantomData<V>);
        impl<'de, V: Deserialize<'de>> Visitor<'de> for V2<V> {
            type Value = Ordered<V>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a mapping")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Self::Value, A::Error> {
                let mut v = Vec::new();
                while let Some((k, val)) = m.next_entry::<S<String>, V>()? {
                    v.push((k, val));
                }
                Ok(Ordered(v))
            }
        }
        d.deserialize_map(V2(PhantomData))
    }
}

/// Top-level keys decide what a file is.
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct ModelFile {
    pub model: S<String>,
    #[serde(default)]
    pub description: Option<String>,
    pub parts: Vec<S<PartRef>>,
    #[serde(default)]
    pub dof_order: Option<Vec<S<String>>>,
    /// Design variables of this model; replaces those its parts declare.
    #[serde(default)]
    pub design: Option<S<Ordered<S<BoundDecl>>>>,
    /// `true`: linearise about the static equilibrium under gravity.
    #[serde(default)]
    pub gravity: Option<S<String>>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct PartRef {
    pub file: S<String>,
    /// Namespace: every name the part defines gets this prefix (`PREFIX_name`).
    #[serde(default, rename = "as")]
    pub prefix: Option<S<String>>,
    /// Places the part uses but does not define, attached elsewhere: `seat_pan: left_seat_pan`.
    #[serde(default)]
    pub connect: Ordered<S<String>>,
    #[serde(default)]
    pub posture: Option<S<String>>,
    #[serde(default)]
    pub set: Ordered<S<String>>,
    /// Model-level edits of the part (after the prefix): overrides, additions, removals.
    #[serde(default)]
    pub edit: Option<S<PartEdit>>,
}

/// What a model file changes in one part, in the part's (prefixed) names.
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct PartEdit {
    /// New values (and units) of existing parameters, or new parameters (with a unit).
    #[serde(default)]
    pub parameters: Ordered<S<ParamEdit>>,
    /// `body.point: [x, z]` (or `{at: …}`): moves an existing point (`body.cg` moves the
    /// CG) or adds one.
    #[serde(default)]
    pub points: Ordered<S<PointDecl>>,
    /// Bodies added to the part.
    #[serde(default)]
    pub bodies: Vec<S<BodyDecl>>,
    /// Element declarations added to the part.
    #[serde(default)]
    pub elements: Vec<S<ElementDecl>>,
    /// Element groups (declaration names) removed from the part.
    #[serde(default)]
    pub remove: Vec<S<String>>,
    /// Element groups given a new `to` end.
    #[serde(default)]
    pub retarget: Ordered<S<RetargetDecl>>,
    /// Site tags the part declares that this model does not take from it.
    #[serde(default)]
    pub remove_sites: Vec<S<String>>,
    /// Parameters removed from the part (those only removed element groups used).
    #[serde(default)]
    pub remove_parameters: Vec<S<String>>,
    /// Sites added to the part or replacing one it declares.
    #[serde(default)]
    pub sites: Ordered<S<SiteDecl>>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct ParamEdit {
    #[serde(default)]
    pub value: Option<S<String>>,
    #[serde(default)]
    pub unit: Option<S<String>>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct RetargetDecl {
    pub to: S<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct PartFile {
    pub part: S<String>,
    #[serde(default)]
    pub description: Option<String>,
    /// `occupant`, `seat` or `vehicle`: what the part is to the analysis.
    #[serde(default)]
    pub role: Option<S<String>>,
    pub length_unit: S<String>,
    #[serde(default)]
    pub variables: Ordered<S<String>>,
    #[serde(default)]
    pub parameters: Ordered<S<ParamDecl>>,
    #[serde(default)]
    pub bodies: Vec<S<BodyDecl>>,
    #[serde(default)]
    pub interfaces: Ordered<S<InterfaceDecl>>,
    #[serde(default)]
    pub elements: Vec<S<ElementDecl>>,
    /// Ideal joints: exact constraints between bodies (`pin`, `slider`, `weld`).
    #[serde(default)]
    pub joints: Vec<S<JointDecl>>,
    #[serde(default)]
    pub postures: Ordered<S<PostureDecl>>,
    /// Masses that move rigidly with a body, an interface or the ground.
    #[serde(default)]
    pub carried_masses: Vec<S<CarriedDecl>>,
    /// Measurement sites by tag (`seat_pan`, `backrest`, `feet`, `head`).
    #[serde(default)]
    pub sites: Ordered<S<SiteDecl>>,
    /// Deflection limits on this part's elements (mm).
    #[serde(default)]
    pub limits: Ordered<S<LimitDecl>>,
    /// Design variables: parameter name → bounds (SI).
    #[serde(default)]
    pub design: Ordered<S<BoundDecl>>,
    /// Named prescribed inputs: input name → declaration.
    #[serde(default)]
    pub inputs: Ordered<S<InputDecl>>,
}

/// A prescribed input: a ground (base) moving along an axis, a ground rotating about a
/// point, or a force at a body point.
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct InputDecl {
    pub kind: S<String>,
    /// The base it moves (displacement, rotation); `ground` by default.
    #[serde(default)]
    pub ground: Option<S<String>>,
    /// The body point a force acts at.
    #[serde(default)]
    pub point: Option<S<String>>,
    /// `x` or `z` (world), for a displacement or a force.
    #[serde(default)]
    pub axis: Option<S<String>>,
    /// Direction (world, degrees), instead of `axis`.
    #[serde(default)]
    pub angle_deg: Option<S<String>>,
    /// Rotation centre, or the base point's position (its x sets the wheelbase delay).
    #[serde(default)]
    pub at: Option<S<Vec<S<String>>>>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct CarriedDecl {
    pub name: S<String>,
    #[serde(default)]
    pub description: Option<String>,
    pub mass: S<String>,
    /// What carries it: `ground`, an interface or a body.
    pub on: S<String>,
}

/// A site is a material point (`point: body.point`) or the supporting surface of element
/// groups (`support_of: c2`, or `[c2, c1]`: the material point of the first group's `to`
/// end; together the groups are the contacts that rest on that surface).
#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct SiteDecl {
    #[serde(default)]
    pub point: Option<S<String>>,
    #[serde(default)]
    pub support_of: Option<S<Names>>,
    #[serde(default)]
    pub description: Option<String>,
}

/// One name (its span is the enclosing value's) or a list of names.
#[derive(Debug, Clone)]
pub enum Names {
    One(String),
    Many(Vec<S<String>>),
}

impl<'de> Deserialize<'de> for Names {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct NV;
        impl<'de> Visitor<'de> for NV {
            type Value = Names;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a name or a list of names")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Names, E> {
                Ok(Names::One(v.to_string()))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<Names, A::Error> {
                let mut v = Vec::new();
                while let Some(x) = s.next_element::<S<String>>()? {
                    v.push(x);
                }
                Ok(Names::Many(v))
            }
        }
        d.deserialize_any(NV)
    }
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct LimitDecl {
    #[serde(default)]
    pub static_mm: Option<S<String>>,
    #[serde(default)]
    pub travel_mm: Option<S<String>>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct BoundDecl {
    pub min: S<String>,
    pub max: S<String>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct ParamDecl {
    #[serde(default)]
    pub value: Option<S<String>>,
    pub unit: S<String>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct BodyDecl {
    pub name: S<String>,
    #[serde(default)]
    pub description: Option<String>,
    pub mass: S<String>,
    #[serde(default)]
    pub inertia: Option<S<String>>,
    pub cg: S<Vec<S<String>>>,
    #[serde(default)]
    pub points: Ordered<S<PointDecl>>,
    #[serde(default)]
    pub dof_names: Option<S<Vec<S<String>>>>,
    /// Which of `x`, `z`, `theta` the body has (default: all it can have).
    #[serde(default)]
    pub dofs: Option<S<Vec<S<String>>>>,
}

/// A point is either coordinates `[x, z]` or `{at: body.point}` (the same place as another
/// point, resolved after postures are applied).
#[derive(Debug, Clone)]
pub enum PointDecl {
    Coords(Vec<S<String>>),
    At(S<String>),
}

impl<'de> Deserialize<'de> for PointDecl {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct PV;
        impl<'de> Visitor<'de> for PV {
            type Value = PointDecl;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("coordinates [x, z] or a mapping {at: body.point}")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<PointDecl, A::Error> {
                let mut v = Vec::new();
                while let Some(x) = s.next_element::<S<String>>()? {
                    v.push(x);
                }
                Ok(PointDecl::Coords(v))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<PointDecl, A::Error> {
                let mut at = None;
                while let Some(k) = m.next_key::<String>()? {
                    if k == "at" {
                        at = Some(m.next_value::<S<String>>()?);
                    } else {
                        return Err(de::Error::unknown_field(&k, &["at"]));
                    }
                }
                at.map(PointDecl::At)
                    .ok_or_else(|| de::Error::missing_field("at"))
            }
        }
        d.deserialize_any(PV)
    }
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct InterfaceDecl {
    pub body: S<String>,
    #[serde(default)]
    pub angle_deg: Option<S<String>>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(rename_all = "snake_case")]
#[allow(clippy::large_enum_variant)] // parsed once per element; boxing buys nothing here
pub enum ElementDecl {
    Bushing(BushingDecl),
    Contact(ContactDecl),
    InclinedSpring(InclinedDecl),
    SpringDamper(SpringDamperDecl),
    RotationalSpringDamper(RotationalDecl),
}

/// An ideal joint: a pin (the points coincide), a slider (relative motion only along one
/// axis) or a weld (no relative motion).
#[derive(Deserialize, Debug, Clone)]
#[serde(rename_all = "snake_case")]
#[allow(clippy::large_enum_variant)] // parsed once per joint; boxing buys nothing here
pub enum JointDecl {
    Pin(PinDecl),
    Slider(SliderDecl),
    Weld(PinDecl),
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct PinDecl {
    pub name: S<String>,
    pub at: S<String>,
    pub to: S<String>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct SliderDecl {
    pub name: S<String>,
    pub at: S<String>,
    pub to: S<String>,
    #[serde(default)]
    pub axis: Option<S<String>>,
    #[serde(default)]
    pub angle_deg: Option<S<String>>,
    #[serde(default)]
    pub frame: Option<S<String>>,
    /// `locked` (a prismatic guide, the default) or `free` (a roller or pin in a slot).
    #[serde(default)]
    pub rotation: Option<S<String>>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct BushingDecl {
    pub name: S<String>,
    pub at: S<String>,
    pub to: S<String>,
    #[serde(default)]
    pub k: Option<S<String>>,
    #[serde(default)]
    pub c: Option<S<String>>,
    #[serde(default)]
    pub kx: Option<S<String>>,
    #[serde(default)]
    pub kz: Option<S<String>>,
    #[serde(default)]
    pub cx: Option<S<String>>,
    #[serde(default)]
    pub cz: Option<S<String>>,
    #[serde(default)]
    pub kr: Option<S<String>>,
    #[serde(default)]
    pub cr: Option<S<String>>,
    #[serde(default)]
    pub weighting: Option<BushingWeighting>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct BushingWeighting {
    #[serde(default)]
    pub x: Option<S<String>>,
    #[serde(default)]
    pub z: Option<S<String>>,
    #[serde(default)]
    pub rotation: Option<S<String>>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct ContactDecl {
    pub name: S<String>,
    pub point: S<String>,
    pub to: S<String>,
    #[serde(default)]
    pub frame: Option<S<String>>,
    pub axes: Vec<S<AxisDecl>>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct AxisDecl {
    pub name: S<String>,
    #[serde(default)]
    pub axis: Option<S<String>>,
    #[serde(default)]
    pub angle_deg: Option<S<String>>,
    #[serde(default)]
    pub k: Option<S<String>>,
    #[serde(default)]
    pub c: Option<S<String>>,
    #[serde(default)]
    pub stop: Option<S<StopDecl>>,
    #[serde(default)]
    pub friction: Option<S<FrictionDecl>>,
    #[serde(default)]
    pub curve: Option<S<CurveDecl>>,
    #[serde(default)]
    pub damper_curve: Option<S<DamperCurveDecl>>,
    #[serde(default)]
    pub weighting: Option<S<String>>,
    /// `true`: this axis is the contact's surface normal (it can only push).
    #[serde(default)]
    pub normal: Option<S<String>>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct InclinedDecl {
    pub name: S<String>,
    pub from: S<String>,
    pub to: S<String>,
    #[serde(default)]
    pub angle_deg: Option<S<String>>,
    #[serde(default)]
    pub through: Option<S<Vec<S<String>>>>,
    #[serde(default)]
    pub frame: Option<S<String>>,
    #[serde(default)]
    pub k: Option<S<String>>,
    #[serde(default)]
    pub c: Option<S<String>>,
    #[serde(default)]
    pub stop: Option<S<StopDecl>>,
    #[serde(default)]
    pub friction: Option<S<FrictionDecl>>,
    #[serde(default)]
    pub curve: Option<S<CurveDecl>>,
    #[serde(default)]
    pub damper_curve: Option<S<DamperCurveDecl>>,
    #[serde(default)]
    pub weighting: Option<S<String>>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct SpringDamperDecl {
    pub name: S<String>,
    pub from: S<String>,
    pub to: S<String>,
    #[serde(default)]
    pub k: Option<S<String>>,
    #[serde(default)]
    pub c: Option<S<String>>,
    #[serde(default)]
    pub stop: Option<S<StopDecl>>,
    #[serde(default)]
    pub friction: Option<S<FrictionDecl>>,
    #[serde(default)]
    pub curve: Option<S<CurveDecl>>,
    #[serde(default)]
    pub damper_curve: Option<S<DamperCurveDecl>>,
    #[serde(default)]
    pub weighting: Option<S<String>>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct RotationalDecl {
    pub name: S<String>,
    pub from: S<String>,
    pub to: S<String>,
    #[serde(default)]
    pub k: Option<S<String>>,
    #[serde(default)]
    pub c: Option<S<String>>,
    #[serde(default)]
    pub stop: Option<S<StopDecl>>,
    #[serde(default)]
    pub friction: Option<S<FrictionDecl>>,
    #[serde(default)]
    pub curve: Option<S<CurveDecl>>,
    #[serde(default)]
    pub damper_curve: Option<S<DamperCurveDecl>>,
    #[serde(default)]
    pub weighting: Option<S<String>>,
    #[serde(default)]
    pub description: Option<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct PostureDecl {
    #[serde(default)]
    pub description: Option<String>,
    pub steps: Vec<S<PostureStep>>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(rename_all = "snake_case")]
pub enum PostureStep {
    /// Rigidly rotate bodies about a point (positive = counter-clockwise, x forward, z up).
    Rotate(RotateStep),
    /// Translate bodies, either by a vector or so that one of their points re-attaches to the
    /// material point of another body that it was attached to before the earlier steps.
    Translate(TranslateStep),
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct RotateStep {
    pub bodies: Vec<S<String>>,
    pub about: S<String>,
    pub angle_deg: S<String>,
}

#[derive(Deserialize, Debug, Clone)]
#[serde(deny_unknown_fields)]
pub struct TranslateStep {
    pub bodies: Vec<S<String>>,
    #[serde(default)]
    pub by: Option<S<Vec<S<String>>>>,
    #[serde(default)]
    pub attach: Option<S<String>>,
    #[serde(default)]
    pub to: Option<S<String>>,
}
