//! The names a spec gives things the analyses dispatch on: parameter roles (and their SI
//! units), part roles, site tags and ISO 2631-1 weighting classes.

/// What a parameter is physically; fixes its SI unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ParamRole {
    Mass,
    Inertia,
    TranslationalStiffness,
    TranslationalDamping,
    RotationalStiffness,
    RotationalDamping,
    /// A force (a friction element's Coulomb force), N.
    Force,
    /// A moment (a rotational friction element's), N m.
    Moment,
}

impl ParamRole {
    /// The SI unit every value of this role is stored in.
    pub fn si_unit(self) -> &'static str {
        match self {
            ParamRole::Mass => "kg",
            ParamRole::Inertia => "kg m^2",
            ParamRole::TranslationalStiffness => "N/m",
            ParamRole::TranslationalDamping => "N s/m",
            ParamRole::RotationalStiffness => "N m/rad",
            ParamRole::RotationalDamping => "N m s/rad",
            ParamRole::Force => "N",
            ParamRole::Moment => "N m",
        }
    }

    /// Short human-readable name, used in error messages.
    pub fn describe(self) -> &'static str {
        match self {
            ParamRole::Mass => "mass",
            ParamRole::Inertia => "rotational inertia",
            ParamRole::TranslationalStiffness => "translational stiffness",
            ParamRole::TranslationalDamping => "translational damping",
            ParamRole::RotationalStiffness => "rotational stiffness",
            ParamRole::RotationalDamping => "rotational damping",
            ParamRole::Force => "force",
            ParamRole::Moment => "moment",
        }
    }

    pub fn is_stiffness(self) -> bool {
        matches!(
            self,
            ParamRole::TranslationalStiffness | ParamRole::RotationalStiffness
        )
    }

    pub fn is_damping(self) -> bool {
        matches!(
            self,
            ParamRole::TranslationalDamping | ParamRole::RotationalDamping
        )
    }
}

/// What a part is to the analysis. The runtime never looks at part names: damper sets,
/// "by body" tables and the optimiser's knobs come from roles declared in the spec.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum PartRole {
    /// The seated person: their dampers absorb the power that fatigues them.
    Occupant,
    /// Cushions, frames, suspensions: what a seat designer may change.
    Seat,
    /// What carries the seat (a car's sprung and unsprung masses).
    Vehicle,
    /// No role declared (`role:` omitted).
    #[default]
    Unassigned,
}

impl PartRole {
    /// The spelling used in specs (`role: occupant`).
    pub fn name(self) -> &'static str {
        match self {
            PartRole::Occupant => "occupant",
            PartRole::Seat => "seat",
            PartRole::Vehicle => "vehicle",
            PartRole::Unassigned => "unassigned",
        }
    }

    pub fn from_name(s: &str) -> Option<Self> {
        Some(match s {
            "occupant" => PartRole::Occupant,
            "seat" => PartRole::Seat,
            "vehicle" => PartRole::Vehicle,
            _ => return None,
        })
    }
}

/// A measurement site a spec tags: where ISO 2631-1 places its accelerometers and where
/// biodynamic responses are taken.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SiteTag {
    /// The seat surface under the occupant (ISO 2631-1 seat-surface channels, SEAT, STHT).
    SeatPan,
    /// The backrest surface (ISO 2631-1 backrest channel).
    Backrest,
    /// The floor under the feet (ISO 2631-1 feet channels).
    Feet,
    /// The head (seat-to-head transmissibility).
    Head,
    /// The floor the seat is mounted on (the reference of the SEAT value); where no part
    /// tags it, the floor is the prescribed input.
    Floor,
}

impl SiteTag {
    pub const ALL: [SiteTag; 5] = [
        SiteTag::SeatPan,
        SiteTag::Backrest,
        SiteTag::Feet,
        SiteTag::Head,
        SiteTag::Floor,
    ];

    /// The spelling used in specs (`sites: {seat_pan: …}`).
    pub fn name(self) -> &'static str {
        match self {
            SiteTag::SeatPan => "seat_pan",
            SiteTag::Backrest => "backrest",
            SiteTag::Feet => "feet",
            SiteTag::Head => "head",
            SiteTag::Floor => "floor",
        }
    }

    pub fn from_name(s: &str) -> Option<Self> {
        SiteTag::ALL.into_iter().find(|t| t.name() == s)
    }
}

/// ISO 2631-1 frequency weighting class an element's absorbed power is weighted with.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WeightingClass {
    Wk,
    Wd,
    Wc,
    We,
    Wj,
    Wf,
    /// Unweighted (factor 1 at every frequency).
    None,
}

impl WeightingClass {
    pub fn name(self) -> &'static str {
        match self {
            WeightingClass::Wk => "Wk",
            WeightingClass::Wd => "Wd",
            WeightingClass::Wc => "Wc",
            WeightingClass::We => "We",
            WeightingClass::Wj => "Wj",
            WeightingClass::Wf => "Wf",
            WeightingClass::None => "none",
        }
    }

    pub fn from_name(s: &str) -> Option<Self> {
        let t: String = s
            .chars()
            .filter(|c| *c != '_')
            .collect::<String>()
            .to_ascii_lowercase();
        Some(match t.as_str() {
            "wk" => WeightingClass::Wk,
            "wd" => WeightingClass::Wd,
            "wc" => WeightingClass::Wc,
            "we" => WeightingClass::We,
            "wj" => WeightingClass::Wj,
            "wf" => WeightingClass::Wf,
            "none" | "unweighted" => WeightingClass::None,
            _ => return None,
        })
    }
}
