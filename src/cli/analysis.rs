//! The analyses the commands run, for whichever method was chosen.

use super::CliError;
use crate::dynamics::LoadComparison;
use crate::fem::{FemBeam, compare_load_models, fem_modes};
use crate::modal::{ModeSet, rigid_body_mode_count};
use crate::model::BeamTheory;
use crate::scenario::Scenario;

/// How the beam is analysed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Modes by transfer matrices, the transit on them.
    TransferMatrix(BeamTheory),
    /// Timoshenko finite elements, the transit by direct integration.
    FiniteElements { elements_per_segment: usize },
}

impl Method {
    /// As `--model` spells it.
    pub fn name(&self) -> &'static str {
        match self {
            Method::TransferMatrix(theory) => theory.name(),
            Method::FiniteElements { .. } => "fem",
        }
    }

    /// For headings: "Timoshenko beam" or "Timoshenko finite elements (20 per segment)".
    pub fn description(&self) -> String {
        match self {
            Method::TransferMatrix(BeamTheory::Timoshenko) => "Timoshenko beam".into(),
            Method::TransferMatrix(BeamTheory::Euler) => "Euler–Bernoulli beam".into(),
            Method::FiniteElements {
                elements_per_segment,
            } => format!("Timoshenko finite elements ({elements_per_segment} per segment)"),
        }
    }
}

/// The first `scenario.solver.mode_count` natural frequencies (Hz) and how
/// many of them are rigid-body modes.
pub fn frequencies_hz(scenario: &Scenario, method: Method) -> Result<(Vec<f64>, usize), CliError> {
    let count = scenario.solver.mode_count;
    match method {
        Method::TransferMatrix(theory) => {
            let modes = ModeSet::compute(&scenario.beam, theory, count)?;
            Ok((modes.frequencies_hz(), modes.rigid_body_mode_count()))
        }
        Method::FiniteElements {
            elements_per_segment,
        } => {
            let model = FemBeam::new(&scenario.beam, BeamTheory::Timoshenko, elements_per_segment)?;
            let modes = fem_modes(&model, count)?;
            let rigid = rigid_body_mode_count(scenario.beam.supports).min(count);
            Ok((modes.frequencies_hz(), rigid))
        }
    }
}

/// The scenario's transit under the inertial and the gravity-only load.
pub fn load_comparison(scenario: &Scenario, method: Method) -> Result<LoadComparison, CliError> {
    let transit = &scenario.solver.transit;
    match method {
        Method::TransferMatrix(theory) => {
            let modes = ModeSet::compute(&scenario.beam, theory, scenario.solver.mode_count)?;
            Ok(LoadComparison::run(&modes, &scenario.load, transit)?)
        }
        Method::FiniteElements {
            elements_per_segment,
        } => {
            let model = FemBeam::new(&scenario.beam, BeamTheory::Timoshenko, elements_per_segment)?;
            Ok(compare_load_models(&model, &scenario.load, transit)?)
        }
    }
}
