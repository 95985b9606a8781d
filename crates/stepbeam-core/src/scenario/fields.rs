//! Every value a scenario holds, named once: its key in the file, its
//! command-line flag, its label, symbol, unit and help text, the rule it
//! must follow, and how it is read from and written to a [`Scenario`]. The
//! file reader, the flags, the studies' parameters and the window's panels
//! all take them from here, so a field is spelled in one place and a typo
//! is a compile error, not a silent miss.
//!
//! Names (supports, load model, kinematics, theory) follow one rule in a
//! file and on the command line: any case, with the listed aliases.

use std::fmt;

use super::Scenario;
use crate::dynamics::{Kinematics, LoadModel};
use crate::model::{BeamTheory, Material, NumberRule, Section, Segment, ShearCoefficient, Support};

/// A key of `[material]`, which a `[[segment]]` may also override.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MaterialKey {
    YoungsModulus,
    PoissonRatio,
    Density,
    ShearCoefficient,
}

/// A key of a `[[segment]]` table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SegmentKey {
    Length,
    InnerDiameter,
    OuterDiameter,
    /// A rectangle's width, height and wall (`section = "rectangle"`).
    Width,
    Height,
    Wall,
    /// Any section's area and second moment (`section = "properties"`).
    Area,
    SecondMoment,
    /// The segment's own value of a `[material]` key.
    Material(MaterialKey),
}

/// A key of `[load]` that holds a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LoadKey {
    Mass,
    Speed,
    Acceleration,
    Start,
    Gravity,
    ContactLength,
    /// A sprung mass on the load, its spring and damper.
    SprungMass,
    SuspensionStiffness,
    SuspensionDamping,
    /// The bore's elevation: gravity's part across the beam is g·cos.
    Elevation,
}

/// A key of an `[[attachment]]` table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AttachmentKey {
    Position,
    Mass,
    RotaryInertia,
    Stiffness,
    RotationalStiffness,
}

/// A key of a `[[load.follower]]` table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FollowerKey {
    Offset,
    Mass,
}

/// A key of `[solver]` that holds a number.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SolverKey {
    Modes,
    TimeStep,
    Beta,
    Gamma,
    DampingRatio,
    FreeVibration,
}

/// A number of the scenario: what a study varies, a flag sets, a panel edits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NumberField {
    Material(MaterialKey),
    /// Segment index from 0 (the file counts from 1).
    Segment(usize, SegmentKey),
    Load(LoadKey),
    Solver(SolverKey),
    /// Observation point index from 0.
    Probe(usize),
    /// A follower's key, index from 0 (the file counts from 1).
    Follower(usize, FollowerKey),
    /// An attachment's key, index from 0 (the file counts from 1).
    Attachment(usize, AttachmentKey),
    /// An intermediate support's position, index from 0.
    IntermediateSupport(usize),
}

/// What a field is, for people.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spec {
    /// The key within its table: `mass`, `outer_diameter`.
    pub key: &'static str,
    /// A label for a panel: `mass m`.
    pub label: &'static str,
    pub symbol: &'static str,
    /// SI, as the file holds it; empty for a pure number.
    pub unit: &'static str,
    pub help: &'static str,
    pub rule: NumberRule,
    /// The command-line flag that sets it, if any.
    pub flag: Option<&'static str>,
    /// Short names a study may use (`--vary k=…`).
    pub aliases: &'static [&'static str],
}

impl MaterialKey {
    pub const ALL: [MaterialKey; 4] = [
        MaterialKey::YoungsModulus,
        MaterialKey::PoissonRatio,
        MaterialKey::Density,
        MaterialKey::ShearCoefficient,
    ];

    pub fn spec(self) -> &'static Spec {
        match self {
            MaterialKey::YoungsModulus => &Spec {
                key: "youngs_modulus",
                label: "Young's modulus E",
                symbol: "E",
                unit: "Pa",
                help: "E — Young's modulus: the material's stiffness; frequencies grow as √E",
                rule: NumberRule::Positive,
                flag: None,
                aliases: &["e"],
            },
            MaterialKey::PoissonRatio => &Spec {
                key: "poisson_ratio",
                label: "Poisson's ratio ν",
                symbol: "ν",
                unit: "",
                help: "ν — Poisson's ratio, in (−1, 0.5): sets the shear modulus G = E/(2(1+ν))",
                rule: NumberRule::OpenRange {
                    min: -1.0,
                    max: 0.5,
                },
                flag: None,
                aliases: &["nu"],
            },
            MaterialKey::Density => &Spec {
                key: "density",
                label: "density ρ",
                symbol: "ρ",
                unit: "kg/m³",
                help: "ρ — density: the mass per length μ = ρA and the rotary inertia ρI",
                rule: NumberRule::Positive,
                flag: None,
                aliases: &["rho"],
            },
            MaterialKey::ShearCoefficient => &Spec {
                key: "shear_coefficient",
                label: "shear coefficient k",
                symbol: "k",
                unit: "",
                help: "k — the shear correction factor of Timoshenko theory, in (0, 1] (the paper uses 3/4), or \"cowper\" for Cowper's value of each section",
                rule: NumberRule::Range { min: 0.0, max: 1.0 },
                flag: Some("--shear-coefficient"),
                aliases: &["k"],
            },
        }
    }

    pub fn get(self, m: &Material) -> f64 {
        match self {
            MaterialKey::YoungsModulus => m.youngs_modulus_pa,
            MaterialKey::PoissonRatio => m.poisson_ratio,
            MaterialKey::Density => m.density_kg_per_m3,
            MaterialKey::ShearCoefficient => match m.shear_coefficient {
                ShearCoefficient::Value(k) => k,
                ShearCoefficient::Cowper => f64::NAN,
            },
        }
    }

    pub fn set(self, m: &mut Material, value: f64) {
        match self {
            MaterialKey::YoungsModulus => m.youngs_modulus_pa = value,
            MaterialKey::PoissonRatio => m.poisson_ratio = value,
            MaterialKey::Density => m.density_kg_per_m3 = value,
            MaterialKey::ShearCoefficient => m.shear_coefficient = ShearCoefficient::Value(value),
        }
    }

    /// Whether two materials hold the same value of this key.
    pub fn same(self, a: &Material, b: &Material) -> bool {
        match self {
            MaterialKey::ShearCoefficient => a.shear_coefficient == b.shear_coefficient,
            _ => self.get(a) == self.get(b),
        }
    }
}

impl SegmentKey {
    pub const GEOMETRY: [SegmentKey; 3] = [
        SegmentKey::Length,
        SegmentKey::InnerDiameter,
        SegmentKey::OuterDiameter,
    ];

    /// The keys of the other sections than the tube.
    pub const SHAPE: [SegmentKey; 5] = [
        SegmentKey::Width,
        SegmentKey::Height,
        SegmentKey::Wall,
        SegmentKey::Area,
        SegmentKey::SecondMoment,
    ];

    /// Every number key of a `[[segment]]` table.
    pub fn all() -> impl Iterator<Item = SegmentKey> {
        SegmentKey::GEOMETRY
            .into_iter()
            .chain(SegmentKey::SHAPE)
            .chain(MaterialKey::ALL.map(SegmentKey::Material))
    }

    /// The section whose key this is; `None` for the length and the
    /// material's keys, which every section has.
    pub fn section(self) -> Option<&'static str> {
        match self {
            SegmentKey::InnerDiameter | SegmentKey::OuterDiameter => Some("tube"),
            SegmentKey::Width | SegmentKey::Height | SegmentKey::Wall => Some("rectangle"),
            SegmentKey::Area | SegmentKey::SecondMoment => Some("properties"),
            SegmentKey::Length | SegmentKey::Material(_) => None,
        }
    }

    pub fn spec(self) -> &'static Spec {
        match self {
            SegmentKey::Width => &Spec {
                key: "width",
                label: "width b",
                symbol: "b",
                unit: "m",
                help: "b — the rectangle's width, across the plane of bending",
                rule: NumberRule::Positive,
                flag: None,
                aliases: &[],
            },
            SegmentKey::Height => &Spec {
                key: "height",
                label: "height h",
                symbol: "h",
                unit: "m",
                help: "h — the rectangle's depth, in the plane of bending",
                rule: NumberRule::Positive,
                flag: None,
                aliases: &[],
            },
            SegmentKey::Wall => &Spec {
                key: "wall",
                label: "wall t",
                symbol: "t",
                unit: "m",
                help: "t — a box section's wall thickness; 0 for a solid rectangle",
                rule: NumberRule::NonNegative,
                flag: None,
                aliases: &[],
            },
            SegmentKey::Area => &Spec {
                key: "area",
                label: "area A",
                symbol: "A",
                unit: "m²",
                help: "A — the section's area",
                rule: NumberRule::Positive,
                flag: None,
                aliases: &[],
            },
            SegmentKey::SecondMoment => &Spec {
                key: "second_moment_of_area",
                label: "second moment I",
                symbol: "I",
                unit: "m⁴",
                help: "I — the section's second moment of area about the bending axis",
                rule: NumberRule::Positive,
                flag: None,
                aliases: &["i"],
            },
            SegmentKey::Length => &Spec {
                key: "length",
                label: "length",
                symbol: "l",
                unit: "m",
                help: "l — the segment's length along the beam",
                rule: NumberRule::Positive,
                flag: None,
                aliases: &[],
            },
            SegmentKey::InnerDiameter => &Spec {
                key: "inner_diameter",
                label: "bore d",
                symbol: "d",
                unit: "m",
                help: "d — the inner diameter (the bore); 0 for a solid section",
                rule: NumberRule::NonNegative,
                flag: None,
                aliases: &["bore"],
            },
            SegmentKey::OuterDiameter => &Spec {
                key: "outer_diameter",
                label: "outer D",
                symbol: "D",
                unit: "m",
                help: "D — the outer diameter",
                rule: NumberRule::Positive,
                flag: None,
                aliases: &[],
            },
            SegmentKey::Material(key) => key.spec(),
        }
    }

    pub fn get(self, s: &Segment) -> f64 {
        match self {
            SegmentKey::Length => s.length_m,
            SegmentKey::InnerDiameter => s.inner_diameter_m,
            SegmentKey::OuterDiameter => s.outer_diameter_m,
            SegmentKey::Width | SegmentKey::Height | SegmentKey::Wall => match s.section {
                Section::Rectangle {
                    width_m,
                    height_m,
                    wall_m,
                } => match self {
                    SegmentKey::Width => width_m,
                    SegmentKey::Height => height_m,
                    _ => wall_m,
                },
                _ => f64::NAN,
            },
            SegmentKey::Area | SegmentKey::SecondMoment => match s.section {
                Section::Properties {
                    area_m2,
                    second_moment_m4,
                } => {
                    if self == SegmentKey::Area {
                        area_m2
                    } else {
                        second_moment_m4
                    }
                }
                _ => f64::NAN,
            },
            SegmentKey::Material(key) => key.get(&s.material),
        }
    }

    pub fn set(self, s: &mut Segment, value: f64) {
        match self {
            SegmentKey::Length => s.length_m = value,
            SegmentKey::InnerDiameter => s.inner_diameter_m = value,
            SegmentKey::OuterDiameter => s.outer_diameter_m = value,
            // A rectangle's or a handbook section's number makes the
            // segment that section (its other numbers unknown until set).
            SegmentKey::Width | SegmentKey::Height | SegmentKey::Wall => {
                let (mut b, mut h, mut t) = match s.section {
                    Section::Rectangle {
                        width_m,
                        height_m,
                        wall_m,
                    } => (width_m, height_m, wall_m),
                    _ => (f64::NAN, f64::NAN, 0.0),
                };
                match self {
                    SegmentKey::Width => b = value,
                    SegmentKey::Height => h = value,
                    _ => t = value,
                }
                s.section = Section::Rectangle {
                    width_m: b,
                    height_m: h,
                    wall_m: t,
                };
            }
            SegmentKey::Area | SegmentKey::SecondMoment => {
                let (mut a, mut i) = match s.section {
                    Section::Properties {
                        area_m2,
                        second_moment_m4,
                    } => (area_m2, second_moment_m4),
                    _ => (f64::NAN, f64::NAN),
                };
                if self == SegmentKey::Area {
                    a = value;
                } else {
                    i = value;
                }
                s.section = Section::Properties {
                    area_m2: a,
                    second_moment_m4: i,
                };
            }
            SegmentKey::Material(key) => key.set(&mut s.material, value),
        }
    }

    /// From the key as written in a `[[segment]]` table.
    pub fn from_key(key: &str) -> Option<SegmentKey> {
        SegmentKey::all().find(|k| k.spec().key == key)
    }
}

impl LoadKey {
    pub const ALL: [LoadKey; 10] = [
        LoadKey::Mass,
        LoadKey::Speed,
        LoadKey::Acceleration,
        LoadKey::Start,
        LoadKey::Gravity,
        LoadKey::ContactLength,
        LoadKey::SprungMass,
        LoadKey::SuspensionStiffness,
        LoadKey::SuspensionDamping,
        LoadKey::Elevation,
    ];

    pub fn spec(self) -> &'static Spec {
        match self {
            LoadKey::Mass => &Spec {
                key: "mass",
                label: "mass m",
                symbol: "m",
                unit: "kg",
                help: "m — mass of the moving load (the unsprung mass under a suspension): its weight mg drives the beam, its inertia changes the answer",
                rule: NumberRule::NonNegative,
                flag: Some("--mass"),
                aliases: &[],
            },
            LoadKey::Speed => &Spec {
                key: "speed",
                label: "speed v₀",
                symbol: "v₀",
                unit: "m/s",
                help: "v₀ — speed at the start: faster loads leave before the beam can follow",
                rule: NumberRule::NonNegative,
                flag: Some("--speed"),
                aliases: &["v"],
            },
            LoadKey::Acceleration => &Spec {
                key: "acceleration",
                label: "acceleration a",
                symbol: "a",
                unit: "m/s²",
                help: "a — constant acceleration along the beam: a gun's projectile accelerates down the bore",
                rule: NumberRule::Any,
                flag: Some("--acceleration"),
                aliases: &["a"],
            },
            LoadKey::Start => &Spec {
                key: "start",
                label: "start s₀",
                symbol: "s₀",
                unit: "m",
                help: "s₀ — where the load starts, from the left end",
                rule: NumberRule::NonNegative,
                flag: Some("--start"),
                aliases: &[],
            },
            LoadKey::Gravity => &Spec {
                key: "gravity",
                label: "gravity g",
                symbol: "g",
                unit: "m/s²",
                help: "g — gravitational acceleration; y is positive along it",
                rule: NumberRule::Positive,
                flag: Some("--gravity"),
                aliases: &["g"],
            },
            LoadKey::ContactLength => &Spec {
                key: "contact_length",
                label: "contact length ℓ",
                symbol: "ℓ",
                unit: "m",
                help: "ℓ — the length the mass bears on, centred on its position (0: a point, as in the paper); a few calibres makes the inertial Timoshenko transit converge in the number of modes",
                rule: NumberRule::NonNegative,
                flag: Some("--contact-length"),
                aliases: &[],
            },
            LoadKey::SprungMass => &Spec {
                key: "sprung_mass",
                label: "sprung mass m_s",
                symbol: "m_s",
                unit: "kg",
                help: "m_s — a mass on a spring and damper above the load (a vehicle's body on its axle); 0: none",
                rule: NumberRule::NonNegative,
                flag: Some("--sprung-mass"),
                aliases: &[],
            },
            LoadKey::SuspensionStiffness => &Spec {
                key: "suspension_stiffness",
                label: "suspension stiffness k_s",
                symbol: "k_s",
                unit: "N/m",
                help: "k_s — the spring between the sprung mass and the load; with m_s it sets the body's frequency √(k_s/m_s)",
                rule: NumberRule::NonNegative,
                flag: Some("--suspension-stiffness"),
                aliases: &[],
            },
            LoadKey::Elevation => &Spec {
                key: "elevation_deg",
                label: "elevation",
                symbol: "φ",
                unit: "°",
                help: "φ — the bore's elevation above the horizontal, from −90° to 90°: gravity's part across the beam, g·cos φ, loads it and the load (the part along it is not modelled)",
                rule: NumberRule::Range {
                    min: -90.0,
                    max: 90.0,
                },
                flag: Some("--elevation"),
                aliases: &["elevation"],
            },
            LoadKey::SuspensionDamping => &Spec {
                key: "suspension_damping",
                label: "suspension damping c_s",
                symbol: "c_s",
                unit: "N·s/m",
                help: "c_s — the damper beside the suspension's spring",
                rule: NumberRule::NonNegative,
                flag: Some("--suspension-damping"),
                aliases: &[],
            },
        }
    }
}

impl AttachmentKey {
    pub const ALL: [AttachmentKey; 5] = [
        AttachmentKey::Position,
        AttachmentKey::Mass,
        AttachmentKey::RotaryInertia,
        AttachmentKey::Stiffness,
        AttachmentKey::RotationalStiffness,
    ];

    pub fn spec(self) -> &'static Spec {
        match self {
            AttachmentKey::Position => &Spec {
                key: "x",
                label: "at x",
                symbol: "x",
                unit: "m",
                help: "x — where it is attached, m from the left end",
                rule: NumberRule::NonNegative,
                flag: None,
                aliases: &[],
            },
            AttachmentKey::Mass => &Spec {
                key: "mass",
                label: "mass",
                symbol: "m",
                unit: "kg",
                help: "m — a lumped mass at the point (a muzzle brake, a sight, a motor)",
                rule: NumberRule::NonNegative,
                flag: None,
                aliases: &[],
            },
            AttachmentKey::RotaryInertia => &Spec {
                key: "rotary_inertia",
                label: "rotary inertia",
                symbol: "J",
                unit: "kg·m²",
                help: "J — its rotary inertia about the bending axis",
                rule: NumberRule::NonNegative,
                flag: None,
                aliases: &[],
            },
            AttachmentKey::Stiffness => &Spec {
                key: "stiffness",
                label: "spring",
                symbol: "k",
                unit: "N/m",
                help: "k — a spring to the ground along y (an elastic bearing)",
                rule: NumberRule::NonNegative,
                flag: None,
                aliases: &[],
            },
            AttachmentKey::RotationalStiffness => &Spec {
                key: "rotational_stiffness",
                label: "rotational spring",
                symbol: "k_r",
                unit: "N·m/rad",
                help: "k_r — a rotational spring to the ground",
                rule: NumberRule::NonNegative,
                flag: None,
                aliases: &[],
            },
        }
    }

    pub fn get(self, a: &crate::model::Attachment) -> f64 {
        match self {
            AttachmentKey::Position => a.x_m,
            AttachmentKey::Mass => a.mass_kg,
            AttachmentKey::RotaryInertia => a.rotary_inertia_kg_m2,
            AttachmentKey::Stiffness => a.stiffness_n_per_m,
            AttachmentKey::RotationalStiffness => a.rotational_stiffness_n_m_per_rad,
        }
    }

    pub fn set(self, a: &mut crate::model::Attachment, value: f64) {
        match self {
            AttachmentKey::Position => a.x_m = value,
            AttachmentKey::Mass => a.mass_kg = value,
            AttachmentKey::RotaryInertia => a.rotary_inertia_kg_m2 = value,
            AttachmentKey::Stiffness => a.stiffness_n_per_m = value,
            AttachmentKey::RotationalStiffness => a.rotational_stiffness_n_m_per_rad = value,
        }
    }
}

impl FollowerKey {
    pub const ALL: [FollowerKey; 2] = [FollowerKey::Offset, FollowerKey::Mass];

    pub fn spec(self) -> &'static Spec {
        match self {
            FollowerKey::Offset => &Spec {
                key: "offset",
                label: "offset d",
                symbol: "d",
                unit: "m",
                help: "d — how far the follower runs behind the lead load, along the path",
                rule: NumberRule::NonNegative,
                flag: None,
                aliases: &[],
            },
            FollowerKey::Mass => &Spec {
                key: "mass",
                label: "mass m",
                symbol: "m",
                unit: "kg",
                help: "m — the follower's mass: it bears and carries inertia as the lead does",
                rule: NumberRule::Positive,
                flag: None,
                aliases: &[],
            },
        }
    }
}

impl SolverKey {
    pub const ALL: [SolverKey; 6] = [
        SolverKey::Modes,
        SolverKey::TimeStep,
        SolverKey::Beta,
        SolverKey::Gamma,
        SolverKey::DampingRatio,
        SolverKey::FreeVibration,
    ];

    pub fn spec(self) -> &'static Spec {
        match self {
            SolverKey::Modes => &Spec {
                key: "modes",
                label: "modes n",
                symbol: "n",
                unit: "",
                help: "n — number of natural modes in the modal sum",
                rule: NumberRule::Whole {
                    min: 1,
                    max: crate::modal::MAX_MODES as i64,
                },
                flag: Some("--modes"),
                aliases: &["n"],
            },
            SolverKey::TimeStep => &Spec {
                key: "time_step",
                label: "time step Δt",
                symbol: "Δt",
                unit: "s",
                help: "Δt — Newmark time step; the last step before the exit is shortened to land on it",
                rule: NumberRule::Positive,
                flag: Some("--time-step"),
                aliases: &["dt"],
            },
            SolverKey::Beta => &Spec {
                key: "beta",
                label: "Newmark β",
                symbol: "β",
                unit: "",
                help: "β — Newmark parameter: 1/4 with γ = 1/2 is the unconditionally stable average acceleration rule",
                rule: NumberRule::Range { min: 0.0, max: 1.0 },
                flag: Some("--beta"),
                aliases: &[],
            },
            SolverKey::Gamma => &Spec {
                key: "gamma",
                label: "Newmark γ",
                symbol: "γ",
                unit: "",
                help: "γ — Newmark parameter: 1/2 adds no numerical damping; above it damps the highest modes",
                rule: NumberRule::Range { min: 0.5, max: 1.0 },
                flag: Some("--gamma"),
                aliases: &[],
            },
            SolverKey::DampingRatio => &Spec {
                key: "damping_ratio",
                label: "damping ζ",
                symbol: "ζ",
                unit: "",
                help: "ζ — modal damping ratio of every mode; the paper has none",
                rule: NumberRule::Range { min: 0.0, max: 1.0 },
                flag: Some("--damping-ratio"),
                aliases: &["zeta"],
            },
            SolverKey::FreeVibration => &Spec {
                key: "free_vibration",
                label: "after exit",
                symbol: "T_f",
                unit: "s",
                help: "How long to follow the free vibration after the load leaves",
                rule: NumberRule::NonNegative,
                flag: Some("--free-vibration"),
                aliases: &[],
            },
        }
    }
}

const INTERMEDIATE_SPEC: Spec = Spec {
    key: "x",
    label: "support at x",
    symbol: "x",
    unit: "m",
    help: "x — where an intermediate support holds the beam, m from the left end",
    rule: NumberRule::Positive,
    flag: None,
    aliases: &[],
};

const PROBE_SPEC: Spec = Spec {
    key: "probes",
    label: "observation point x",
    symbol: "x",
    unit: "m",
    help: "x — an observation point, from the left end: its histories, envelope and amplification are read there",
    rule: NumberRule::NonNegative,
    flag: Some("--probe"),
    aliases: &[],
};

impl NumberField {
    /// Every number of `scenario` but the observation points, in file order.
    pub fn all(scenario: &Scenario) -> Vec<NumberField> {
        let mut out: Vec<NumberField> = MaterialKey::ALL
            .into_iter()
            .map(NumberField::Material)
            .collect();
        for i in 0..scenario.beam.segments.len() {
            out.extend(
                SegmentKey::GEOMETRY
                    .into_iter()
                    .chain(MaterialKey::ALL.map(SegmentKey::Material))
                    .map(|k| NumberField::Segment(i, k)),
            );
        }
        out.extend(LoadKey::ALL.into_iter().map(NumberField::Load));
        out.extend(
            (0..scenario.beam.intermediate_supports.len()).map(NumberField::IntermediateSupport),
        );
        for i in 0..scenario.beam.attachments.len() {
            out.extend(AttachmentKey::ALL.map(|k| NumberField::Attachment(i, k)));
        }
        for i in 0..scenario.load.followers.len() {
            out.extend(FollowerKey::ALL.map(|k| NumberField::Follower(i, k)));
        }
        out.extend(SolverKey::ALL.into_iter().map(NumberField::Solver));
        out
    }

    pub fn spec(self) -> &'static Spec {
        match self {
            NumberField::Material(k) => k.spec(),
            NumberField::Segment(_, k) => k.spec(),
            NumberField::Load(k) => k.spec(),
            NumberField::Solver(k) => k.spec(),
            NumberField::Probe(_) => &PROBE_SPEC,
            NumberField::Follower(_, k) => k.spec(),
            NumberField::Attachment(_, k) => k.spec(),
            NumberField::IntermediateSupport(_) => &INTERMEDIATE_SPEC,
        }
    }

    /// As the file spells it: `load.mass`, `segment.3.outer_diameter`
    /// (segments from 1), `probes.2`.
    pub fn path(self) -> String {
        let key = self.spec().key;
        match self {
            NumberField::Material(_) => format!("material.{key}"),
            NumberField::Segment(i, _) => format!("segment.{}.{key}", i + 1),
            NumberField::Load(_) => format!("load.{key}"),
            NumberField::Solver(_) => format!("solver.{key}"),
            NumberField::Probe(i) => format!("probes.{}", i + 1),
            NumberField::Follower(i, _) => format!("follower.{}.{key}", i + 1),
            NumberField::Attachment(i, _) => format!("attachment.{}.{key}", i + 1),
            NumberField::IntermediateSupport(i) => format!("supports.intermediate.{}.x", i + 1),
        }
    }

    /// From the path, or (for the fields outside a segment) the key alone or
    /// an alias: `load.mass`, `mass`, `segment.3.bore`, `k`, `dt`.
    pub fn parse(name: &str) -> Option<NumberField> {
        let lower = name.trim().to_ascii_lowercase();
        if let Some(rest) = lower
            .strip_prefix("supports.intermediate.")
            .or_else(|| lower.strip_prefix("intermediate."))
        {
            let (index, key) = rest.split_once('.')?;
            let index: usize = index.parse().ok().filter(|&i| i >= 1)?;
            return (key == "x").then_some(NumberField::IntermediateSupport(index - 1));
        }
        if let Some(rest) = lower.strip_prefix("attachment.") {
            let (index, key) = rest.split_once('.')?;
            let index: usize = index.parse().ok().filter(|&i| i >= 1)?;
            let key = AttachmentKey::ALL
                .into_iter()
                .find(|k| k.spec().key == key)?;
            return Some(NumberField::Attachment(index - 1, key));
        }
        let follower = lower.strip_prefix("load.").unwrap_or(&lower);
        if let Some(rest) = follower.strip_prefix("follower.") {
            let (index, key) = rest.split_once('.')?;
            let index: usize = index.parse().ok().filter(|&i| i >= 1)?;
            let key = FollowerKey::ALL.into_iter().find(|k| k.spec().key == key)?;
            return Some(NumberField::Follower(index - 1, key));
        }
        if let Some(rest) = lower.strip_prefix("segment.") {
            let (index, key) = rest.split_once('.')?;
            let index: usize = index.parse().ok().filter(|&i| i >= 1)?;
            let key = SegmentKey::all()
                .find(|k| k.spec().key == key || k.spec().aliases.contains(&key))?;
            return Some(NumberField::Segment(index - 1, key));
        }
        let (table, key) = match lower.split_once('.') {
            Some((t, k)) => (Some(t), k),
            None => (None, lower.as_str()),
        };
        let candidates = MaterialKey::ALL
            .into_iter()
            .map(NumberField::Material)
            .chain(LoadKey::ALL.into_iter().map(NumberField::Load))
            .chain(SolverKey::ALL.into_iter().map(NumberField::Solver));
        for field in candidates {
            let table_of = match field {
                NumberField::Material(_) => "material",
                NumberField::Load(_) => "load",
                _ => "solver",
            };
            let spec = field.spec();
            let named = spec.key == key || (table.is_none() && spec.aliases.contains(&key));
            if named && table.is_none_or(|t| t == table_of) {
                return Some(field);
            }
        }
        None
    }

    /// The value in `scenario` (NaN for Cowper's k, a missing segment or point).
    pub fn get(self, s: &Scenario) -> f64 {
        match self {
            NumberField::Material(k) => k.get(&s.material),
            NumberField::Segment(i, k) => s.beam.segments.get(i).map_or(f64::NAN, |g| k.get(g)),
            NumberField::Load(k) => match k {
                LoadKey::Mass => s.load.mass_kg,
                LoadKey::Speed => s.load.motion.speed_m_per_s,
                LoadKey::Acceleration => s.load.motion.acceleration_m_per_s2,
                LoadKey::Start => s.load.motion.start_m,
                LoadKey::Gravity => s.load.gravity_m_per_s2,
                LoadKey::ContactLength => s.load.contact_length_m,
                LoadKey::SprungMass => s.load.suspension.sprung_mass_kg,
                LoadKey::SuspensionStiffness => s.load.suspension.stiffness_n_per_m,
                LoadKey::SuspensionDamping => s.load.suspension.damping_n_s_per_m,
                LoadKey::Elevation => s.load.elevation_deg,
            },
            NumberField::IntermediateSupport(i) => s
                .beam
                .intermediate_supports
                .get(i)
                .map_or(f64::NAN, |p| p.x_m),
            NumberField::Attachment(i, k) => {
                s.beam.attachments.get(i).map_or(f64::NAN, |a| k.get(a))
            }
            NumberField::Follower(i, k) => s.load.followers.get(i).map_or(f64::NAN, |f| match k {
                FollowerKey::Offset => f.offset_m,
                FollowerKey::Mass => f.mass_kg,
            }),
            NumberField::Solver(k) => {
                let t = &s.solver.transit;
                match k {
                    SolverKey::Modes => s.solver.mode_count as f64,
                    SolverKey::TimeStep => t.time_step_s,
                    SolverKey::Beta => t.newmark.beta,
                    SolverKey::Gamma => t.newmark.gamma,
                    SolverKey::DampingRatio => t.damping_ratio,
                    SolverKey::FreeVibration => t.free_vibration_s,
                }
            }
            NumberField::Probe(i) => s.probes_m.get(i).copied().unwrap_or(f64::NAN),
        }
    }

    /// Sets the value (checking is the scenario's own). A `[material]` value
    /// also goes to every segment that does not override it; a missing
    /// segment or point is left alone; the number of modes is rounded.
    pub fn set(self, s: &mut Scenario, value: f64) {
        match self {
            NumberField::Material(k) => {
                let shared = s.material;
                k.set(&mut s.material, value);
                for segment in &mut s.beam.segments {
                    if k.same(&segment.material, &shared) {
                        k.set(&mut segment.material, value);
                    }
                }
            }
            NumberField::Segment(i, k) => {
                if let Some(segment) = s.beam.segments.get_mut(i) {
                    k.set(segment, value);
                }
            }
            NumberField::Load(k) => {
                let l = &mut s.load;
                match k {
                    LoadKey::Mass => l.mass_kg = value,
                    LoadKey::Speed => l.motion.speed_m_per_s = value,
                    LoadKey::Acceleration => l.motion.acceleration_m_per_s2 = value,
                    LoadKey::Start => l.motion.start_m = value,
                    LoadKey::Gravity => l.gravity_m_per_s2 = value,
                    LoadKey::ContactLength => l.contact_length_m = value,
                    LoadKey::SprungMass => l.suspension.sprung_mass_kg = value,
                    LoadKey::SuspensionStiffness => l.suspension.stiffness_n_per_m = value,
                    LoadKey::SuspensionDamping => l.suspension.damping_n_s_per_m = value,
                    LoadKey::Elevation => l.elevation_deg = value,
                }
            }
            NumberField::Attachment(i, k) => {
                if let Some(a) = s.beam.attachments.get_mut(i) {
                    k.set(a, value);
                }
            }
            NumberField::IntermediateSupport(i) => {
                if let Some(p) = s.beam.intermediate_supports.get_mut(i) {
                    p.x_m = value;
                }
            }
            NumberField::Follower(i, k) => {
                if let Some(f) = s.load.followers.get_mut(i) {
                    match k {
                        FollowerKey::Offset => f.offset_m = value,
                        FollowerKey::Mass => f.mass_kg = value,
                    }
                }
            }
            NumberField::Solver(k) => {
                let t = &mut s.solver.transit;
                match k {
                    // Out of range is kept out of range (0), for the check to refuse.
                    SolverKey::Modes => {
                        s.solver.mode_count = if value.is_finite() && value >= 0.0 {
                            value.round().min(usize::MAX as f64) as usize
                        } else {
                            0
                        }
                    }
                    SolverKey::TimeStep => t.time_step_s = value,
                    SolverKey::Beta => t.newmark.beta = value,
                    SolverKey::Gamma => t.newmark.gamma = value,
                    SolverKey::DampingRatio => t.damping_ratio = value,
                    SolverKey::FreeVibration => t.free_vibration_s = value,
                }
            }
            NumberField::Probe(i) => {
                if let Some(x) = s.probes_m.get_mut(i) {
                    *x = value;
                }
            }
        }
    }

    /// Whether it takes only whole numbers (the number of modes).
    pub fn is_whole(self) -> bool {
        matches!(self.spec().rule, NumberRule::Whole { .. })
    }

    /// Whether a change needs the beam's modes (or mesh) again; the others
    /// change only the transit.
    pub fn changes_the_beam(self) -> bool {
        matches!(
            self,
            NumberField::Material(_)
                | NumberField::Segment(..)
                | NumberField::Attachment(..)
                | NumberField::IntermediateSupport(_)
                | NumberField::Solver(SolverKey::Modes)
        )
    }

    /// The CSV column: the path with its unit (`mass_kg`,
    /// `segment3_outer_diameter_m`, `youngs_modulus_pa`).
    pub fn column(self) -> String {
        let spec = self.spec();
        let unit = match spec.unit {
            "" => "",
            "Pa" => "_pa",
            "kg" => "_kg",
            "m" => "_m",
            "s" => "_s",
            "m/s" => "_m_per_s",
            "m/s²" => "_m_per_s2",
            "kg/m³" => "_kg_per_m3",
            "N/m" => "_n_per_m",
            "N·s/m" => "_n_s_per_m",
            "kg·m²" => "_kg_m2",
            "°" => "",
            "N·m/rad" => "_n_m_per_rad",
            _ => "",
        };
        match self {
            NumberField::Segment(i, _) => format!("segment{}_{}{unit}", i + 1, spec.key),
            NumberField::Follower(i, _) => format!("follower{}_{}{unit}", i + 1, spec.key),
            NumberField::Attachment(i, _) => format!("attachment{}_{}{unit}", i + 1, spec.key),
            NumberField::IntermediateSupport(i) => format!("support{}_x_m", i + 1),
            NumberField::Probe(i) => format!("probe{}_x_m", i + 1),
            _ => format!("{}{unit}", spec.key),
        }
    }

    /// An axis title: what it is and its unit, as people write it.
    pub fn axis_label(self) -> String {
        let spec = self.spec();
        let what = match self {
            NumberField::Segment(i, _) => format!("segment {} {}", i + 1, spec.label),
            NumberField::Follower(i, _) => format!("follower {} {}", i + 1, spec.label),
            NumberField::Attachment(i, _) => format!("attachment {} {}", i + 1, spec.label),
            NumberField::IntermediateSupport(i) => format!("intermediate support {} at x", i + 1),
            _ => spec.label.to_string(),
        };
        if spec.unit.is_empty() {
            what
        } else {
            format!("{what} ({})", spec.unit)
        }
    }
}

impl fmt::Display for NumberField {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.path())
    }
}

/// A field whose value is a name from a fixed list.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NameField {
    LeftSupport,
    RightSupport,
    LoadModel,
    Kinematics,
    Theory,
}

/// The spellings of a name field: the canonical name first in each entry,
/// then its aliases.
pub struct Names<T: 'static> {
    pub entries: &'static [(&'static [&'static str], T)],
}

impl<T: Copy> Names<T> {
    /// The value named (any case, surrounding space ignored).
    pub fn parse(&self, name: &str) -> Option<T> {
        let lower = name.trim().to_ascii_lowercase();
        self.entries
            .iter()
            .find(|(spellings, _)| spellings.contains(&lower.as_str()))
            .map(|(_, v)| *v)
    }

    /// "clamped, pinned, free, sliding": the canonical names.
    pub fn listed(&self) -> String {
        self.entries
            .iter()
            .map(|(s, _)| s[0])
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Every spelling accepted, for help texts and completions.
    pub fn spellings(&self) -> impl Iterator<Item = &'static str> {
        self.entries.iter().flat_map(|(s, _)| s.iter().copied())
    }
}

pub const SUPPORTS: Names<Support> = Names {
    entries: &[
        (&["clamped", "fixed"], Support::Clamped),
        (&["pinned", "hinged", "simply-supported"], Support::Pinned),
        (&["free"], Support::Free),
        (&["sliding", "guided"], Support::Sliding),
    ],
};

pub const LOAD_MODELS: Names<LoadModel> = Names {
    entries: &[
        (&["inertial"], LoadModel::Inertial),
        (
            &["gravity", "gravity-only", "gravity_only"],
            LoadModel::GravityOnly,
        ),
    ],
};

pub const KINEMATICS: Names<Kinematics> = Names {
    entries: &[
        (&["paper"], Kinematics::Paper),
        (&["centreline", "centerline"], Kinematics::Centreline),
    ],
};

pub const THEORIES: Names<BeamTheory> = Names {
    entries: &[
        (&["timoshenko"], BeamTheory::Timoshenko),
        (
            &["euler", "euler-bernoulli", "euler_bernoulli"],
            BeamTheory::Euler,
        ),
    ],
};

impl NameField {
    pub const ALL: [NameField; 5] = [
        NameField::LeftSupport,
        NameField::RightSupport,
        NameField::LoadModel,
        NameField::Kinematics,
        NameField::Theory,
    ];

    pub fn path(self) -> &'static str {
        match self {
            NameField::LeftSupport => "supports.left",
            NameField::RightSupport => "supports.right",
            NameField::LoadModel => "load.model",
            NameField::Kinematics => "load.kinematics",
            NameField::Theory => "solver.theory",
        }
    }

    /// Every spelling it takes, the canonical one of each first:
    /// "clamped (fixed), pinned (hinged, simply-supported), …".
    pub fn spellings(self) -> String {
        fn of<T>(names: &Names<T>) -> String {
            names
                .entries
                .iter()
                .map(|(s, _)| match s {
                    [one] => format!("`{one}`"),
                    [first, rest @ ..] => format!(
                        "`{first}` ({})",
                        rest.iter()
                            .map(|r| format!("`{r}`"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                    [] => String::new(),
                })
                .collect::<Vec<_>>()
                .join(", ")
        }
        match self {
            NameField::LeftSupport | NameField::RightSupport => of(&SUPPORTS),
            NameField::LoadModel => of(&LOAD_MODELS),
            NameField::Kinematics => of(&KINEMATICS),
            NameField::Theory => of(&THEORIES),
        }
    }

    /// The names it takes, canonical ones listed.
    pub fn listed(self) -> String {
        match self {
            NameField::LeftSupport | NameField::RightSupport => SUPPORTS.listed(),
            NameField::LoadModel => LOAD_MODELS.listed(),
            NameField::Kinematics => KINEMATICS.listed(),
            NameField::Theory => THEORIES.listed(),
        }
    }

    /// The refusal of a value (as shown) that is not one of its names.
    pub fn not_one_of(self, shown: &str) -> crate::model::FieldError {
        crate::model::FieldError::new(
            self.path(),
            shown,
            format!("must be one of {}", self.listed()),
        )
    }

    /// Sets the field from a name; `false` (and nothing changed) when the
    /// name is not one of its own.
    pub fn set(self, s: &mut Scenario, name: &str) -> bool {
        match self {
            NameField::LeftSupport => SUPPORTS.parse(name).map(|v| s.beam.supports.left = v),
            NameField::RightSupport => SUPPORTS.parse(name).map(|v| s.beam.supports.right = v),
            NameField::LoadModel => LOAD_MODELS.parse(name).map(|v| s.load.model = v),
            NameField::Kinematics => KINEMATICS.parse(name).map(|v| s.load.kinematics = v),
            NameField::Theory => THEORIES.parse(name).map(|v| s.solver.theory = v),
        }
        .is_some()
    }

    /// The field's canonical name in `s`.
    pub fn get(self, s: &Scenario) -> &'static str {
        match self {
            NameField::LeftSupport => s.beam.supports.left.name(),
            NameField::RightSupport => s.beam.supports.right.name(),
            NameField::LoadModel => s.load.model.name(),
            NameField::Kinematics => s.load.kinematics.name(),
            NameField::Theory => s.solver.theory.name(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every number reads back what was set, and its path parses back to it.
    #[test]
    fn every_field_round_trips() {
        let s = Scenario {
            probes_m: vec![1.0, 2.0],
            ..Scenario::default()
        };
        let mut fields = NumberField::all(&s);
        fields.extend([NumberField::Probe(0), NumberField::Probe(1)]);
        for field in fields {
            let value = if field == NumberField::Solver(SolverKey::Modes) {
                7.0
            } else {
                0.123
            };
            let mut t = s.clone();
            field.set(&mut t, value);
            assert_eq!(field.get(&t), value, "{field}");
            if !matches!(field, NumberField::Probe(_)) {
                assert_eq!(NumberField::parse(&field.path()), Some(field), "{field}");
            }
        }
        assert_eq!(
            NumberField::parse("k"),
            Some(NumberField::Material(MaterialKey::ShearCoefficient))
        );
        assert_eq!(
            NumberField::parse("segment.2.bore"),
            Some(NumberField::Segment(1, SegmentKey::InnerDiameter))
        );
        assert_eq!(NumberField::parse("load.modes"), None);
    }

    #[test]
    fn names_follow_one_rule() {
        assert_eq!(SUPPORTS.parse(" Free "), Some(Support::Free));
        assert_eq!(KINEMATICS.parse("CenterLine"), Some(Kinematics::Centreline));
        assert_eq!(THEORIES.parse("Euler-Bernoulli"), Some(BeamTheory::Euler));
        assert_eq!(LOAD_MODELS.parse("heavy"), None);
    }
}
