//! The analyses every front end runs (the command line, the studies), for
//! whichever method was chosen: transfer-matrix modes or finite elements.

use crate::dynamics::{
    Envelope, LoadComparison, LoadModel, MAX_RECORD_BYTES, MovingLoad, PointFields, ProbeHistory,
    ProbeSummary, TransitError, TransitResult, TransitSettings, summarise,
};
use crate::fem::{self, FemBeam, FemError, fem_modes};
use crate::modal::{ModalError, ModeSet, rigid_body_mode_count};
use crate::model::BeamTheory;
use crate::scenario::Scenario;
use crate::statics::StaticBeam;

/// What can stop an analysis.
#[derive(Debug, thiserror::Error)]
pub enum AnalysisError {
    #[error(transparent)]
    Modal(#[from] ModalError),
    #[error(transparent)]
    Transit(#[from] TransitError),
    #[error(transparent)]
    Fem(#[from] FemError),
    #[error(
        "the observation points' histories would take {} ({points} points × {steps} steps × 2 load models); at most {} is kept: use fewer points or a larger time step",
        crate::text::bytes(*bytes),
        crate::text::bytes(MAX_RECORD_BYTES)
    )]
    ProbesTooLarge {
        points: usize,
        steps: usize,
        bytes: f64,
    },
}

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
pub fn frequencies_hz(
    scenario: &Scenario,
    method: Method,
) -> Result<(Vec<f64>, usize), AnalysisError> {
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

/// Points of the envelope along the beam besides the steps.
pub const ENVELOPE_STATIONS: usize = 200;

/// Load positions along the path for the static envelope.
const STATIC_PATH_SAMPLES: usize = 400;

/// A beam ready for transits: its modes, or its finite-element mesh. What
/// a study keeps while only the load changes.
#[derive(Debug, Clone)]
pub enum BeamModel {
    Modes(ModeSet),
    Elements(FemBeam),
}

impl BeamModel {
    /// The model of the scenario's beam (its theory and number of modes, or
    /// Timoshenko elements).
    pub fn build(scenario: &Scenario, method: Method) -> Result<BeamModel, AnalysisError> {
        Ok(match method {
            Method::TransferMatrix(theory) => BeamModel::Modes(ModeSet::compute(
                &scenario.beam,
                theory,
                scenario.solver.mode_count,
            )?),
            Method::FiniteElements {
                elements_per_segment,
            } => BeamModel::Elements(FemBeam::new(
                &scenario.beam,
                BeamTheory::Timoshenko,
                elements_per_segment,
            )?),
        })
    }

    /// The transit of `load` under the inertial and the gravity-only model.
    pub fn transits(
        &self,
        load: &MovingLoad,
        settings: &TransitSettings,
    ) -> Result<LoadComparison, AnalysisError> {
        Ok(match self {
            BeamModel::Modes(modes) => LoadComparison::run(modes, load, settings)?,
            BeamModel::Elements(mesh) => {
                let moves = !mesh.supports.right.holds_displacements()[0];
                LoadComparison::with(load, moves, |l| fem::simulate(mesh, l, settings))?
            }
        })
    }

    /// The fields anywhere along the beam from a transit's coordinates.
    pub fn fields(&self) -> &dyn PointFields {
        match self {
            BeamModel::Modes(modes) => modes,
            BeamModel::Elements(mesh) => mesh,
        }
    }

    pub fn theory(&self) -> BeamTheory {
        match self {
            BeamModel::Modes(modes) => modes.theory(),
            BeamModel::Elements(mesh) => mesh.theory,
        }
    }
}

/// The scenario's transit under both load models, and what turns its
/// coordinates into fields anywhere along the beam.
pub struct TransitAnalysis {
    pub comparison: LoadComparison,
    pub model: BeamModel,
    pub statics: StaticBeam,
}

impl TransitAnalysis {
    pub fn run(scenario: &Scenario, method: Method) -> Result<TransitAnalysis, AnalysisError> {
        let model = BeamModel::build(scenario, method)?;
        let comparison = model.transits(&scenario.load, &scenario.solver.transit)?;
        // Five fields per point per step, for each load model.
        let points = scenario.probe_positions_m().len();
        let steps = comparison.inertial.times_s.len();
        let bytes = (points * steps * 5 * 8 * 2) as f64;
        if bytes > MAX_RECORD_BYTES {
            return Err(AnalysisError::ProbesTooLarge {
                points,
                steps,
                bytes,
            });
        }
        Ok(TransitAnalysis {
            comparison,
            statics: StaticBeam::new(&scenario.beam, model.theory()),
            model,
        })
    }

    /// The histories at the scenario's observation points under one load model.
    pub fn probe_histories(&self, scenario: &Scenario, model: LoadModel) -> Vec<ProbeHistory> {
        let result = self.comparison.of(model);
        scenario
            .probe_positions_m()
            .into_iter()
            .map(|x| ProbeHistory::of(result, self.model.fields(), x))
            .collect()
    }

    pub fn probe_summaries(
        &self,
        model: LoadModel,
        histories: &[ProbeHistory],
    ) -> Vec<ProbeSummary> {
        summarise(self.comparison.of(model), histories, &self.statics)
    }

    pub fn envelope(&self, result: &TransitResult) -> Envelope {
        Envelope::of(result, self.model.fields(), ENVELOPE_STATIONS)
    }

    /// The largest static deflection at each point of `envelope` with the
    /// load's weight anywhere on its path; `None` where the supports do not
    /// hold the beam statically.
    pub fn static_envelope_m(
        &self,
        result: &TransitResult,
        envelope: &Envelope,
    ) -> Option<Vec<f64>> {
        let load = &result.load;
        let xs: Vec<f64> = envelope.points.iter().map(|p| p.x_m).collect();
        self.statics
            .deflection_envelope_m(
                load.mass_kg * load.gravity_m_per_s2,
                &xs,
                load.motion.start_m,
                self.statics.length_m(),
                STATIC_PATH_SAMPLES,
            )
            .ok()
    }
}

/// The scenario's transit under the inertial and the gravity-only load.
pub fn load_comparison(
    scenario: &Scenario,
    method: Method,
) -> Result<LoadComparison, AnalysisError> {
    Ok(TransitAnalysis::run(scenario, method)?.comparison)
}
