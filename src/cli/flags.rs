//! The load and solver flags shared by `run` and `render`.

use super::LoadFlags;
use crate::scenario::{Draft, Scenario};

/// A numeric flag: scenario field, flag name, value given, and where it goes.
type NumericFlag = (
    &'static str,
    &'static str,
    Option<f64>,
    fn(&mut Scenario) -> &mut f64,
);

/// The load and solver flags over the scenario, each origin recorded.
pub fn apply_load_flags(args: &LoadFlags, draft: &mut Draft) {
    let flags: [NumericFlag; 7] = [
        ("load.mass", "--mass", args.mass, |s| &mut s.load.mass_kg),
        ("load.speed", "--speed", args.speed, |s| {
            &mut s.load.motion.speed_m_per_s
        }),
        (
            "load.acceleration",
            "--acceleration",
            args.acceleration,
            |s| &mut s.load.motion.acceleration_m_per_s2,
        ),
        ("load.start", "--start", args.start, |s| {
            &mut s.load.motion.start_m
        }),
        ("solver.time_step", "--time-step", args.time_step, |s| {
            &mut s.solver.transit.time_step_s
        }),
        (
            "solver.damping_ratio",
            "--damping-ratio",
            args.damping_ratio,
            |s| &mut s.solver.transit.damping_ratio,
        ),
        (
            "solver.free_vibration",
            "--free-vibration",
            args.free_vibration,
            |s| &mut s.solver.transit.free_vibration_s,
        ),
    ];
    for (field, flag, value, target) in flags {
        if let Some(v) = value {
            *target(&mut draft.scenario) = v;
            draft.set_origin(field, flag);
        }
    }
    if !args.probes.is_empty() {
        draft.scenario.probes_m = args.probes.clone();
        for i in 0..args.probes.len() {
            draft.set_origin(&format!("probes.{}", i + 1), "--probe");
        }
    }
    if let Some(model) = args.load_model {
        draft.scenario.load.model = model.into();
    }
    if let Some(k) = args.kinematics {
        draft.scenario.load.kinematics = k.into();
    }
}
