//! From the newest frame to the scene the renderer draws.

use super::simulation::Frame;
use crate::dynamics::LoadModel;
use crate::render::{
    OrbitCamera, PlotCurve, ProbeMarker, Scene, ViewShape, colors, default_exaggeration,
    probes_to_plot,
};

/// The scene of a frame: its deflection, the shown curve so far and the
/// ghosts up to the same time; the camera and exaggeration if given, else the
/// defaults for a 3D view of `shape`.
pub fn scene_of(
    frame: &Frame,
    camera: Option<OrbitCamera>,
    exaggeration: Option<f64>,
    shape: ViewShape,
) -> Scene {
    let prepared = &frame.prepared;
    let geometry = &prepared.geometry;
    let length = geometry.length_m();
    let (label, color) = match prepared.scenario.load.model {
        LoadModel::Inertial => ("inertial", colors::INERTIAL),
        LoadModel::GravityOnly => ("gravity only", colors::GRAVITY_ONLY),
    };
    let mut curves = Vec::new();
    if prepared.muzzle_moves {
        curves.push(PlotCurve {
            label: label.into(),
            color,
            points: frame.curve.to_vec(),
            ghost: false,
        });
    }
    // The precomputed curves, up to the frame's time (in mode view, the
    // transit's time stands still).
    for whole in prepared.ghosts.iter().chain(&prepared.probe_curves) {
        curves.push(PlotCurve {
            points: whole
                .points
                .iter()
                .copied()
                .take_while(|&(t, _)| t <= frame.time_s * (1.0 + 1e-12))
                .collect(),
            ..whole.clone()
        });
    }
    let range = prepared
        .history
        .muzzle
        .iter()
        .map(|m| m.deflection_m)
        .chain(
            prepared
                .ghosts
                .iter()
                .chain(&prepared.probe_curves)
                .flat_map(|g| g.points.iter().map(|p| p.1)),
        )
        .fold((0.0_f64, 0.0_f64), |(lo, hi), y| (lo.min(y), hi.max(y)));
    let title = match (frame.mode, frame.load_position_m) {
        (Some(i), _) => format!(
            "mode {} of {}: {:.2} Hz (animated, not to time)",
            i + 1,
            prepared.frequencies_hz.len(),
            prepared.frequencies_hz.get(i).copied().unwrap_or(0.0)
        ),
        (None, Some(s)) => format!(
            "t = {:.2} ms — load at x = {:.2} m of {} m",
            frame.time_s * 1e3,
            s,
            length
        ),
        (None, None) => format!(
            "t = {:.2} ms — {:.2} ms after the exit",
            frame.time_s * 1e3,
            (frame.time_s - prepared.exit_time_s) * 1e3
        ),
    };
    Scene {
        geometry: geometry.clone(),
        snapshot: frame.snapshot.clone(),
        load_position_m: frame.load_position_m,
        curves,
        probes: ProbeMarker::at(&probes_to_plot(
            &prepared.scenario.probe_positions_m(),
            length,
            prepared.muzzle_moves,
        )),
        time_s: frame.time_s,
        plot_end_s: prepared.end_time_s,
        plot_range_m: range,
        camera: camera.unwrap_or_else(|| {
            OrbitCamera::framing(length, geometry.max_outer_diameter_m(), shape)
        }),
        exaggeration: exaggeration
            .unwrap_or_else(|| default_exaggeration(length, prepared.max_deflection_m)),
        title,
    }
}
