//! Forced vibration under the moving load (docs/theory.md §3): the load's motion, the
//! modal equations with its inertia, Newmark-β, and the transit's results.

mod motion;
mod moving_load;
mod newmark;
mod probes;
mod transit;

pub use motion::LoadMotion;
pub use moving_load::{Kinematics, LoadModel, ModalLoadSystem, MovingLoad};
pub use newmark::{Newmark, NewmarkParameters, NewmarkState, SecondOrderSystem};
pub use probes::{
    Envelope, EnvelopePoint, FieldWeight, PointFields, ProbeHistory, ProbeSummary, default_probes,
    summarise,
};
pub use transit::{
    ExitResponse, LoadedModel, MAX_COORDINATE_STEPS, MAX_RECORD_BYTES, MAX_STEPS, MuzzleSample,
    Transit, TransitError, TransitResult, TransitSettings, inertia_coefficient_percent, run_to_end,
    simulate,
};

use crate::modal::ModeSet;

/// The same transit under the inertial load and under gravity alone, and the
/// inertia coefficient between them.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadComparison {
    pub inertial: TransitResult,
    pub gravity_only: TransitResult,
    /// Whether the right end's deflection is free (a muzzle), so that λ_I
    /// at it means something.
    pub muzzle_moves: bool,
}

impl LoadComparison {
    pub fn run(
        modes: &ModeSet,
        load: &MovingLoad,
        settings: &TransitSettings,
    ) -> Result<LoadComparison, TransitError> {
        let with = |model| MovingLoad { model, ..*load };
        Ok(LoadComparison {
            inertial: simulate(modes, &with(LoadModel::Inertial), settings)?,
            gravity_only: simulate(modes, &with(LoadModel::GravityOnly), settings)?,
            muzzle_moves: !modes.supports().right.holds_displacements()[0],
        })
    }

    /// λ_I at the muzzle at exit, in percent; `None` where the right end is
    /// held (its deflection is 0 but for rounding) or the gravity-only exit
    /// deflection is 0.
    pub fn inertia_coefficient_percent(&self) -> Option<f64> {
        if !self.muzzle_moves {
            return None;
        }
        inertia_coefficient_percent(
            self.inertial.exit().deflection_m,
            self.gravity_only.exit().deflection_m,
        )
    }

    /// The result of the given load model.
    pub fn of(&self, model: LoadModel) -> &TransitResult {
        match model {
            LoadModel::Inertial => &self.inertial,
            LoadModel::GravityOnly => &self.gravity_only,
        }
    }
}
