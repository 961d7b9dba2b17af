//! The prescribed inputs of a model: the default floor motion `x0, z0` and the named
//! inputs a spec declares (moving grounds, a ground rotation, forces).

use crate::GROUND;

/// Names of the thesis's input vector `X0` (columns of `f_c` of a model that declares no
/// inputs: the ground moving rigidly in x0 and z0, then their derivatives, named by
/// [`derivative_name`]).
pub const INPUTS: [&str; 4] = ["x0", "z0", "x0_dot", "z0_dot"];

/// The suffix that names a time derivative: `x0_dot` is `ẋ0`, `a_dot` the rate of input
/// `a` (docs/json.md, "Names").
pub const DERIVATIVE_SUFFIX: &str = "_dot";

/// The name of the time derivative of the input (or DOF) `name`: `name` + `_dot`. The one
/// place the spelling is made; `f_c`'s rate columns and every front end use it.
pub fn derivative_name(name: &str) -> String {
    format!("{name}{DERIVATIVE_SUFFIX}")
}

/// The name of one axis of a site or point: `<site>.<axis>` (`seat_pan.z`, `head.x`;
/// docs/json.md, "Names"), as `tf --output` reads it (`seatdyn::transfer::output_row`) and
/// the exports' outputs write it; a target language that needs an identifier mangles it
/// (`seatdyn_export::identifier`: `seat_pan_z`).
pub fn channel_name(site: &str, axis: &str) -> String {
    format!("{site}.{axis}")
}

/// The name `name` is the derivative of, if it is spelled as one (`a_dot` → `a`).
pub fn derivative_of(name: &str) -> Option<&str> {
    name.strip_suffix(DERIVATIVE_SUFFIX)
}

/// What a prescribed input is physically; fixes its unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum InputKind {
    /// A ground (base) moving along a fixed world direction (m).
    Displacement,
    /// A ground (base) rotating about a point (rad, counter-clockwise).
    Rotation,
    /// A force on a body point along a fixed world direction (N).
    Force,
}

impl InputKind {
    /// The spelling used in specs (`kind: displacement`).
    pub fn name(self) -> &'static str {
        match self {
            InputKind::Displacement => "displacement",
            InputKind::Rotation => "rotation",
            InputKind::Force => "force",
        }
    }

    pub fn from_name(s: &str) -> Option<Self> {
        Some(match s {
            "displacement" => InputKind::Displacement,
            "rotation" => InputKind::Rotation,
            "force" => InputKind::Force,
            _ => return None,
        })
    }

    /// SI unit of the input signal.
    pub fn unit(self) -> &'static str {
        match self {
            InputKind::Displacement => "m",
            InputKind::Rotation => "rad",
            InputKind::Force => "N",
        }
    }
}

/// One named prescribed input `u_j`: column `j` of `f_c` multiplies `u_j`, column `m + j`
/// its rate `u̇_j` (`NAME_dot`; zero for a force).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInput {
    pub name: String,
    pub kind: InputKind,
    /// The base (moving ground) a displacement or rotation moves (`ground` for the
    /// default), or the body a force acts on.
    pub body: String,
    /// World direction of a displacement or force (unit vector; `[0, 0]` for a rotation).
    pub axis: [f64; 2],
    /// The rotation's centre, the force's point of application, or the base point's
    /// position along the road (m; the wheelbase delay follows from the x coordinates).
    pub position: [f64; 2],
    /// Generalised force per unit force input (sparse over the DOFs); empty otherwise.
    pub force_row: Vec<(usize, f64)>,
}

impl ModelInput {
    /// Unit of the input signal (`m`, `rad` or `N`).
    pub fn unit(&self) -> &'static str {
        self.kind.unit()
    }

    /// The two inputs of a model that declares none: the ground moving in x (`x0`) and z (`z0`).
    pub fn defaults() -> Vec<ModelInput> {
        [("x0", [1.0, 0.0]), ("z0", [0.0, 1.0])]
            .into_iter()
            .map(|(n, axis)| ModelInput {
                name: n.into(),
                kind: InputKind::Displacement,
                body: GROUND.into(),
                axis,
                position: [0.0, 0.0],
                force_row: Vec::new(),
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_are_spelled_dot_and_read_back() {
        assert_eq!(derivative_name("a"), "a_dot");
        assert_eq!(derivative_of("a_dot"), Some("a"));
        assert_eq!(derivative_of("a"), None);
        // The defaults' rate columns are the same spelling as a named input's.
        assert_eq!(INPUTS[2], derivative_name(INPUTS[0]));
        assert_eq!(INPUTS[3], derivative_name(INPUTS[1]));
        assert_eq!(channel_name("seat_pan", "z"), "seat_pan.z");
    }
}
