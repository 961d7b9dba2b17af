//! The prescribed inputs of a model: the default floor motion `x0, z0` and the named
//! inputs a spec declares (moving grounds, a ground rotation, forces).

use crate::GROUND;

/// Names of the thesis's input vector `X0` (columns of `f_c` of a model that declares no
/// inputs: the ground moving rigidly in x0 and z0).
pub const INPUTS: [&str; 4] = ["x0", "z0", "xd0", "zd0"];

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
/// its rate `u̇_j` (zero for a force).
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
