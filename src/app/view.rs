//! From the newest frame to the scene the renderer draws: the one scene
//! builder of `present`, with the window's curves and view.

use super::simulation::{Comparisons, Frame};
use crate::dynamics::LoadModel;
use crate::present::{Curve, SceneSettings, View, mode_scene, transit_scene};
use crate::render::{OrbitCamera, Scene, ViewShape};

/// The curves the window shows: the load model selected, then the ones the
/// comparisons turn on.
pub fn curves(selected: LoadModel, comparisons: Comparisons) -> Vec<Curve> {
    let (shown, other) = match selected {
        LoadModel::Inertial => (Curve::Inertial, Curve::GravityOnly),
        LoadModel::GravityOnly => (Curve::GravityOnly, Curve::Inertial),
    };
    let mut out = vec![shown];
    if comparisons.gravity_only {
        out.push(other);
    }
    if comparisons.euler {
        out.push(Curve::Euler);
    }
    if comparisons.fem {
        out.push(Curve::Fem);
    }
    out
}

/// The scene of a frame: the transit at its time (or the mode it animates),
/// with the camera and exaggeration if given, else the defaults for a 3D
/// view of `shape`.
pub fn scene_of(
    frame: &Frame,
    camera: Option<OrbitCamera>,
    exaggeration: Option<f64>,
    shape: ViewShape,
) -> Scene {
    let settings = SceneSettings {
        curves: curves(frame.analysis.scenario.load.model, frame.comparisons),
        view: View {
            camera,
            exaggeration,
            shape,
        },
    };
    match frame.mode {
        Some(i) => mode_scene(
            &frame.analysis,
            i,
            frame.mode_phase,
            frame.time_s,
            &settings,
        ),
        None => transit_scene(&frame.analysis, frame.time_s, &settings),
    }
}
