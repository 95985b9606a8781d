//! The moving load as a user describes it (docs/theory.md §3): a point mass,
//! its motion along the beam, what it puts on the beam (the load model) and
//! which slope its path follows (the kinematics).

use super::motion::LoadMotion;

/// What the moving load puts on the beam.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LoadModel {
    /// Gravity plus the transverse, Coriolis, centripetal and tangential
    /// inertia of the mass.
    Inertial,
    /// Gravity alone: a moving constant force m·g.
    GravityOnly,
}

/// Which slope the load's path follows in the Coriolis and tangential terms.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kinematics {
    /// The section rotation θ, as in the paper.
    Paper,
    /// The centreline slope y′ = θ + γ, the exact path of a point on the axis.
    Centreline,
}

impl LoadModel {
    pub fn name(self) -> &'static str {
        match self {
            LoadModel::Inertial => "inertial",
            LoadModel::GravityOnly => "gravity",
        }
    }
}

impl Kinematics {
    pub fn name(self) -> &'static str {
        match self {
            Kinematics::Paper => "paper",
            Kinematics::Centreline => "centreline",
        }
    }
}

/// A mass running along the beam: a point (the paper's), or bearing
/// uniformly over a contact length centred on its position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingLoad {
    pub mass_kg: f64,
    /// The length it bears on, centred on s(t); 0 for a point.
    pub contact_length_m: f64,
    pub gravity_m_per_s2: f64,
    pub motion: LoadMotion,
    pub model: LoadModel,
    pub kinematics: Kinematics,
}

impl MovingLoad {
    /// The length the load bears over on a beam of `length_m`, or `None`
    /// for a point. A contact length under 10⁻⁹ L is a point: at a step of
    /// section the point takes each side's rows in turn and a patch
    /// straddling it both at once (10⁻⁷ apart at most), and the point is
    /// the model a vanishing patch stands for.
    pub fn patch_length_m(&self, length_m: f64) -> Option<f64> {
        (self.contact_length_m > 1e-9 * length_m).then_some(self.contact_length_m)
    }

    /// When the load has left a beam of `length_m`: a point as it passes
    /// the right end; a patch once its trailing edge has (its centre ℓ/2
    /// beyond), so that a vanishing patch leaves as the point does.
    pub fn exit_time_s(&self, length_m: f64) -> Option<f64> {
        let patch = self.patch_length_m(length_m).unwrap_or(0.0);
        self.motion.exit_time_s(length_m + 0.5 * patch)
    }

    /// The paper's load: 10 kg at 100 m/s from the breech, inertial.
    pub fn paper() -> MovingLoad {
        MovingLoad {
            mass_kg: 10.0,
            contact_length_m: 0.0,
            gravity_m_per_s2: 9.81,
            motion: LoadMotion {
                start_m: 0.0,
                speed_m_per_s: 100.0,
                acceleration_m_per_s2: 0.0,
            },
            model: LoadModel::Inertial,
            kinematics: Kinematics::Paper,
        }
    }
}
