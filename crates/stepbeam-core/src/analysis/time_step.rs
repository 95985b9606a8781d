//! Whether the time step resolves the transit: the same transit with Δt
//! halved, and how far that moves the result. The average-acceleration
//! rule errs as Δt², so halving the step removes three quarters of its
//! error, and the change is of the error's size (step doubling, as in
//! Richardson's extrapolation; docs/theory.md, "Is Δt fine enough?").
//!
//! The paper's Δt = 0.2 ms follows its 100 m/s transit to 0.02 %. A fast
//! load crosses the barrel in a few dozen such steps and drives the high
//! modes near their own frequencies, which that step does not follow: at
//! 750 m/s λ_I comes out 9.41 % against 8.83 % with steps 40 times finer.
//! Nothing in the transit itself shows it, so the analysis asks.

use super::run::Analysis;
use crate::dynamics::{ProbeHistory, TransitResult};

/// The change of the result, relative to it, beyond which
/// [`Analysis::time_step_spread`] reports: 0.1 %.
pub const TIME_STEP_SPREAD: f64 = 1e-3;

/// The change of λ_I, relative to it, beyond which
/// [`Analysis::time_step_spread`] reports: 1 %. λ_I is a difference of two
/// deflections over one of them, so it moves about 1/λ_I times as much as
/// they do (the paper's 0.70 % moves 0.1 % when they move 0.001 %).
pub const TIME_STEP_SPREAD_INERTIA: f64 = 1e-2;

/// The scenario's transit against the same with Δt halved, where the two
/// differ by more than [`TIME_STEP_SPREAD`] in the result or
/// [`TIME_STEP_SPREAD_INERTIA`] in λ_I.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeStepSpread {
    /// The scenario's Δt (s).
    pub time_step_s: f64,
    /// The result compared, with the scenario's Δt: the selected load
    /// model's exit deflection at the muzzle, or where the right end is
    /// held the first observation point's largest deflection.
    pub result_m: f64,
    /// The same with Δt halved.
    pub halved_m: f64,
    /// λ_I (%) with the scenario's Δt and with it halved, where the muzzle
    /// moves.
    pub inertia_coefficient_percent: Option<(f64, f64)>,
}

impl TimeStepSpread {
    /// (result − halved)/|halved|.
    pub fn spread(&self) -> f64 {
        (self.result_m - self.halved_m) / self.halved_m.abs()
    }

    /// What halving Δt moves the result by, in percent of it: the change
    /// the front ends print.
    pub fn change_percent(&self) -> f64 {
        (self.halved_m - self.result_m) / self.result_m.abs() * 100.0
    }

    /// (λ_I − λ_I halved)/|λ_I halved|, where there is a λ_I.
    pub fn inertia_spread(&self) -> Option<f64> {
        self.inertia_coefficient_percent
            .map(|(at, halved)| (at - halved) / halved.abs())
    }
}

impl Analysis {
    /// The scenario's transit run again with Δt halved, on the same beam,
    /// and the two compared (see [`TimeStepSpread`]): `Some` where halving
    /// the step moves the result or λ_I past the spreads above. Two more
    /// transits where the muzzle moves (exit values only), one more (with
    /// its history) where the result is an observation point's; `None`
    /// also where the finer transit is refused (too many steps), or there
    /// is nothing to compare (a held right end without observation
    /// points).
    pub fn time_step_spread(&self) -> Option<TimeStepSpread> {
        let scenario = &self.scenario;
        let model = scenario.load.model;
        let mut halved = scenario.solver.transit;
        halved.time_step_s *= 0.5;
        // The load as the transits ran it (with its droop, where it has one).
        let load = &self.transits.inertial.load;
        let (result_m, halved_m, inertia_coefficient_percent) = if self.muzzle_moves() {
            let exits = self.beam.model.exits(load, &halved).ok()?;
            (
                self.exit(model).deflection_m,
                exits.of(model).deflection_m,
                self.inertia_coefficient_percent()
                    .zip(exits.inertia_coefficient_percent()),
            )
        } else {
            let x = self.probes.first()?.x_m;
            let finer = self
                .beam
                .model
                .transit(&load.with_model(model), &halved)
                .ok()?;
            let fields = self.beam.model.fields();
            let peak = |r: &TransitResult| ProbeHistory::of(r, fields, x).peak().0;
            (peak(self.shown()), peak(&finer), None)
        };
        let spread = TimeStepSpread {
            time_step_s: scenario.solver.transit.time_step_s,
            result_m,
            halved_m,
            inertia_coefficient_percent,
        };
        let beyond = spread.spread().abs() > TIME_STEP_SPREAD
            || spread
                .inertia_spread()
                .is_some_and(|s| s.abs() > TIME_STEP_SPREAD_INERTIA);
        beyond.then_some(spread)
    }
}
