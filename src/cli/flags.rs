//! The load and solver flags shared by `run` and `render`.

use super::LoadFlags;
use crate::scenario::{Draft, LoadKey, NumberField, SolverKey};

/// The load and solver flags over the scenario, each origin recorded.
pub fn apply_load_flags(args: &LoadFlags, draft: &mut Draft) {
    let numbers = [
        (LoadKey::Mass, args.mass),
        (LoadKey::Speed, args.speed),
        (LoadKey::Acceleration, args.acceleration),
        (LoadKey::Start, args.start),
        (LoadKey::Gravity, args.gravity),
        (LoadKey::ContactLength, args.contact_length),
        (LoadKey::SprungMass, args.sprung_mass),
        (LoadKey::SuspensionStiffness, args.suspension_stiffness),
        (LoadKey::SuspensionDamping, args.suspension_damping),
        (LoadKey::Elevation, args.elevation),
    ]
    .map(|(k, v)| (NumberField::Load(k), v))
    .into_iter()
    .chain(
        [
            (SolverKey::TimeStep, args.time_step),
            (SolverKey::Beta, args.beta),
            (SolverKey::Gamma, args.gamma),
            (SolverKey::DampingRatio, args.damping_ratio),
            (SolverKey::FreeVibration, args.free_vibration),
        ]
        .map(|(k, v)| (NumberField::Solver(k), v)),
    );
    for (field, value) in numbers {
        if let Some(v) = value {
            draft.set_from_flag(field, v);
        }
    }
    if args.self_weight {
        draft.scenario.load.self_weight = true;
        draft.set_origin("load.self_weight", "--self-weight");
    }
    if !args.followers.is_empty() {
        draft.set_followers_from_flag(&args.followers, "--follower");
    }
    if let Some(path) = &args.travel {
        draft.set_travel_from_flag(path, "--travel");
    }
    if !args.probes.is_empty() {
        draft.set_probes_from_flag(&args.probes, "--probe");
    }
    if let Some(model) = args.load_model {
        draft.scenario.load.model = model;
    }
    if let Some(k) = args.kinematics {
        draft.scenario.load.kinematics = k;
    }
}
