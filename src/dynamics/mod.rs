//! Forced vibration under the moving load (SPEC §3): the load's motion, the
//! modal equations with its inertia, Newmark-β, and the transit's results.

mod motion;
mod moving_load;
mod newmark;
mod transit;

pub use motion::LoadMotion;
pub use moving_load::{Kinematics, LoadModel, ModalLoadSystem, MovingLoad};
pub use newmark::{Newmark, NewmarkParameters, NewmarkState, SecondOrderSystem};
pub use transit::{
    ExitResponse, LoadedModel, MAX_STEPS, MuzzleSample, Transit, TransitError, TransitResult,
    TransitSettings, inertia_coefficient_percent, run_to_end, simulate,
};

use crate::modal::ModeSet;

/// The same transit under the inertial load and under gravity alone, and the
/// inertia coefficient between them.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadComparison {
    pub inertial: TransitResult,
    pub gravity_only: TransitResult,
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
        })
    }

    /// λ_I at the muzzle at exit, in percent; `None` where the gravity-only
    /// exit deflection is zero (a held right end).
    pub fn inertia_coefficient_percent(&self) -> Option<f64> {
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
