//! The beam at one instant — deflection, section rotation, velocity,
//! bending moment and shear force along it — `stepbeam shape` and
//! `stepbeam.shape` in Python.

use serde::Serialize;

use super::ProvenanceRecord;
use crate::analysis::Analysis;
use crate::dynamics::beam_at_step;
use crate::scenario::Scenario;

/// Default stations: every L/40 and every step of section.
pub const DEFAULT_SHAPE_INTERVALS: usize = 40;

/// The beam at the recorded step nearest the instant asked.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShapeRecord {
    /// The recorded instant (from the load's start).
    pub time_s: f64,
    /// The load model of the transit shown.
    pub load_model: &'static str,
    /// Where the load is; `None` once it has left.
    pub load_position_m: Option<f64>,
    /// The stations (m from the left end).
    pub x_m: Vec<f64>,
    /// The deflection at each (m, positive along gravity).
    pub deflection_m: Vec<f64>,
    /// The section rotation (rad).
    pub rotation_rad: Vec<f64>,
    /// The transverse velocity (m/s).
    pub velocity_m_per_s: Vec<f64>,
    /// The bending moment (N·m).
    pub moment_n_m: Vec<f64>,
    /// The shear force (N).
    pub shear_n: Vec<f64>,
    /// What made the record.
    pub provenance: ProvenanceRecord,
}

impl ShapeRecord {
    /// Stretches the scenario's free vibration to reach `time_s` where it
    /// is after the load's exit, so that a transit records that instant.
    pub fn reach(scenario: &mut Scenario, time_s: f64) {
        // Validated: the load exits.
        let exit_s = scenario
            .load
            .exit_time_s(scenario.beam.length_m())
            .unwrap_or(0.0);
        let transit = &mut scenario.solver.transit;
        transit.free_vibration_s = transit.free_vibration_s.max(time_s - exit_s);
    }

    /// The instant the load leaves the beam.
    pub fn exit_time_s(scenario: &Scenario) -> f64 {
        scenario
            .load
            .exit_time_s(scenario.beam.length_m())
            .unwrap_or(0.0)
    }

    /// The shown transit of `analysis` at the recorded step nearest
    /// `time_s`, at `stations_m` (any order, on the beam; empty for every
    /// L/40 and every step).
    pub fn of(
        analysis: &Analysis,
        time_s: f64,
        stations_m: &[f64],
        provenance: ProvenanceRecord,
    ) -> ShapeRecord {
        let result = analysis.shown();
        let k = result
            .times_s
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - time_s).abs().total_cmp(&(b.1 - time_s).abs()))
            .map_or(0, |(k, _)| k);
        let stations = if stations_m.is_empty() {
            analysis.scenario.beam.stations_m(DEFAULT_SHAPE_INTERVALS)
        } else {
            let mut xs = stations_m.to_vec();
            xs.sort_by(f64::total_cmp);
            xs
        };
        let states = beam_at_step(result, analysis.beam.model.fields(), &stations, k);
        ShapeRecord {
            time_s: result.times_s.get(k).copied().unwrap_or(0.0),
            load_model: analysis.scenario.load.model.name(),
            load_position_m: result.load_position_m(k),
            x_m: states.iter().map(|p| p.x_m).collect(),
            deflection_m: states.iter().map(|p| p.deflection_m).collect(),
            rotation_rad: states.iter().map(|p| p.rotation_rad).collect(),
            velocity_m_per_s: states.iter().map(|p| p.velocity_m_per_s).collect(),
            moment_n_m: states.iter().map(|p| p.moment_n_m).collect(),
            shear_n: states.iter().map(|p| p.shear_n).collect(),
            provenance,
        }
    }
}
