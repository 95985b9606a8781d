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

/// A point mass running along the beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingLoad {
    pub mass_kg: f64,
    pub gravity_m_per_s2: f64,
    pub motion: LoadMotion,
    pub model: LoadModel,
    pub kinematics: Kinematics,
}

impl MovingLoad {
    /// The paper's load: 10 kg at 100 m/s from the breech, inertial.
    pub fn paper() -> MovingLoad {
        MovingLoad {
            mass_kg: 10.0,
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
