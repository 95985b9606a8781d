//! From an analysis to what is drawn: the one scene builder. The window,
//! `stepbeam render` and the golden images all turn (analysis, time, view
//! settings) into a [`Scene`](crate::render::Scene) here, so what the window
//! shows is what the tests check. The renderer below draws plain data and
//! knows no physics.

mod geometry;
mod mode;
mod transit;

pub use geometry::{beam_geometry, snapshot};
pub use mode::mode_scene;
pub use transit::{
    Curve, SceneSettings, View, ViewKind, default_camera, default_exaggeration, probes_to_plot,
    transit_exaggeration, transit_plot_range_m, transit_scene,
};

/// Stations along the beam in a snapshot: enough for a smooth curve.
pub const SNAPSHOT_STATIONS: usize = 200;
