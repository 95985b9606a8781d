//! The natural modes' record: frequencies, each mode's participation in
//! transverse translation and its effective mass — `stepbeam modes
//! --format json` and `stepbeam.modes` in Python — and the shapes at
//! stations along the beam.

use std::f64::consts::TAU;

use serde::Serialize;

use super::ProvenanceRecord;
use crate::analysis::{AnalysisError, BeamModel, Method};
use crate::modal::{ModalValue, ModeSet};
use crate::model::Supports;

/// The end conditions, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct SupportsRecord {
    /// At x = 0: `clamped`, `pinned`, `sliding` or `free`.
    pub left: &'static str,
    /// At x = L.
    pub right: &'static str,
}

impl From<Supports> for SupportsRecord {
    fn from(s: Supports) -> Self {
        SupportsRecord {
            left: s.left.name(),
            right: s.right.name(),
        }
    }
}

/// The first modes of a beam model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModesRecord {
    /// `timoshenko`, `euler` or `fem`.
    pub model: &'static str,
    /// Rigid-body modes first, at 0.
    pub frequencies_hz: Vec<f64>,
    /// The same as ω (rad/s).
    pub angular_frequencies_rad_per_s: Vec<f64>,
    /// How many of them are rigid-body modes (at 0).
    pub rigid_body_modes: usize,
    /// Γ = ∫μφ dx (+ Σ m φ at the attachments) of the mass-normalised
    /// shape (√kg); `None` on the finite elements, which give frequencies
    /// alone.
    pub participation_factors_sqrt_kg: Vec<Option<f64>>,
    /// Γ² (kg).
    pub effective_masses_kg: Vec<Option<f64>>,
    /// The running sum of Γ² as a share of the beam's mass (%).
    pub cumulative_effective_mass_percent: Vec<Option<f64>>,
    /// The beam's mass with its attachments; `None` on the finite elements.
    pub beam_mass_kg: Option<f64>,
    /// The end conditions.
    pub supports: SupportsRecord,
    /// What made the record.
    pub provenance: ProvenanceRecord,
}

impl ModesRecord {
    /// The record of the first `count` modes of `model`, built by `method`.
    pub fn of(
        model: &BeamModel,
        method: Method,
        count: usize,
        supports: Supports,
        provenance: ProvenanceRecord,
    ) -> Result<ModesRecord, AnalysisError> {
        let (hz, rigid) = model.frequencies_hz(count)?;
        let n = hz.len();
        let mut gamma = vec![None; n];
        let mut mass = vec![None; n];
        let mut share = vec![None; n];
        if let Some(modes) = model.modes() {
            let total = modes.mass_kg();
            let mut sum = 0.0;
            for i in 0..modes.len().min(n) {
                let g = modes.translation_participation(i);
                sum += g * g;
                gamma[i] = Some(g);
                mass[i] = Some(g * g);
                share[i] = Some(100.0 * sum / total);
            }
        }
        Ok(ModesRecord {
            model: method.name(),
            angular_frequencies_rad_per_s: hz.iter().map(|f| f * TAU).collect(),
            frequencies_hz: hz,
            rigid_body_modes: rigid,
            participation_factors_sqrt_kg: gamma,
            effective_masses_kg: mass,
            cumulative_effective_mass_percent: share,
            beam_mass_kg: model.modes().map(ModeSet::mass_kg),
            supports: supports.into(),
            provenance,
        })
    }
}

/// The mass-normalised shapes at stations: per mode, per station, the
/// deflection φ, the section rotation ψ, the bending moment and the shear
/// force of the shape.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShapes {
    /// Where along the beam (m from the left end).
    pub stations_m: Vec<f64>,
    /// `[mode][station]`.
    pub deflection: Vec<Vec<f64>>,
    /// The section rotation ψ, `[mode][station]`.
    pub rotation: Vec<Vec<f64>>,
    /// The bending moment, `[mode][station]`.
    pub moment: Vec<Vec<f64>>,
    /// The shear force, `[mode][station]`.
    pub shear: Vec<Vec<f64>>,
}

impl ModeShapes {
    /// The shapes of `modes` at `stations_m`.
    pub fn of(modes: &ModeSet, stations_m: &[f64]) -> ModeShapes {
        let n = modes.len();
        let empty = || vec![Vec::with_capacity(stations_m.len()); n];
        let mut shapes = ModeShapes {
            stations_m: stations_m.to_vec(),
            deflection: empty(),
            rotation: empty(),
            moment: empty(),
            shear: empty(),
        };
        let mut values = vec![ModalValue::default(); n];
        for &x in stations_m {
            modes.values_at(x, &mut values);
            for (i, v) in values.iter().enumerate() {
                shapes.deflection[i].push(v.deflection);
                shapes.rotation[i].push(v.rotation);
                shapes.moment[i].push(v.moment);
                shapes.shear[i].push(v.shear);
            }
        }
        shapes
    }
}
