//! The checks before a transit runs: a suspension the step can follow, and
//! the loads' coupling to the beam within what double precision carries.

use super::errors::TransitError;
use super::limits::{MAX_MASS_COUPLING, SUSPENSION_STEP};
use super::settings::TransitSettings;
use crate::dynamics::load::MovingLoad;
use crate::dynamics::load::{LoadModel, Suspension};

/// Refuses a suspension the time grid cannot follow.
pub(super) fn check_suspension(
    suspension: &Suspension,
    settings: &TransitSettings,
) -> Result<(), TransitError> {
    let newmark = settings.newmark;
    if !newmark.is_unconditionally_stable() {
        return Err(TransitError::SuspensionNeedsStableScheme {
            beta: newmark.beta,
            gamma: newmark.gamma,
        });
    }
    let omega = suspension.frequency_rad_s();
    if !(omega * settings.time_step_s <= SUSPENSION_STEP) {
        return Err(TransitError::SuspensionUnresolved {
            frequency_hz: omega / std::f64::consts::TAU,
            time_step_s: settings.time_step_s,
            largest_time_step_s: SUSPENSION_STEP / omega,
        });
    }
    Ok(())
}

/// [`Transit::coupling_norm_limit`] for `load`.
pub(super) fn coupling_norm_limit(load: &MovingLoad) -> f64 {
    if load.model != LoadModel::Inertial {
        return f64::INFINITY;
    }
    let least = load
        .bearing_masses()
        .map(|(_, m)| m)
        .filter(|&m| m > 0.0)
        .fold(f64::INFINITY, f64::min);
    MAX_MASS_COUPLING * least
}
