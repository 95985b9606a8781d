//! The scene of a natural mode, animated.

use super::SNAPSHOT_STATIONS;
use super::geometry::{beam_geometry, snapshot};
use super::transit::{SceneSettings, transit_scene};
use crate::analysis::{Analysis, BeamModel};
use crate::render::Scene;

/// Mode `index` (from 0) at phase `phase` (−1 to 1) of its cycle, scaled so
/// its largest deflection is the transit's (the same exaggeration shows
/// it), over the transit's scene at `transit_time_s` (its curves stand
/// still while the mode plays).
pub fn mode_scene(
    analysis: &Analysis,
    index: usize,
    phase: f64,
    transit_time_s: f64,
    settings: &SceneSettings,
) -> Scene {
    let mut scene = transit_scene(analysis, transit_time_s, settings);
    let BeamModel::Modes(modes) = &analysis.beam.model else {
        return scene;
    };
    if index >= modes.len() {
        return scene;
    }
    let geometry = beam_geometry(&analysis.scenario.beam);
    let length = geometry.length_m();
    let peak = (0..=64)
        .map(|k| {
            modes
                .value(index, length * k as f64 / 64.0)
                .deflection
                .abs()
        })
        .fold(0.0, f64::max);
    let shown = analysis.shown();
    let largest = shown
        .muzzle
        .iter()
        .map(|m| m.deflection_m.abs())
        .fold(0.0, f64::max)
        .max(1e-9);
    let mut q = vec![0.0; modes.len()];
    q[index] = phase * largest / peak.max(1e-300);
    scene.snapshot = snapshot(&analysis.beam.model, &geometry, &q, SNAPSHOT_STATIONS);
    scene.load_position_m = None;
    let frequencies = analysis.frequencies_hz();
    scene.title = format!(
        "mode {} of {}: {:.2} Hz (animated, not to time)",
        index + 1,
        frequencies.len(),
        frequencies.get(index).copied().unwrap_or(0.0)
    );
    scene
}
