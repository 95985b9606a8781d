//! The renderer, with no window in it (docs/theory.md §6): a [`Scene`] of plain data
//! drawn into any wgpu texture view — a window's surface, or an offscreen
//! texture read back to PNG ([`headless`]). The shaded 3D stepped tube
//! deformed by the snapshot, the projectile in the bore, the supports, and
//! the muzzle plot with axes, units and a legend.

mod camera;
pub mod headless;
mod mesh;
mod overlay;
mod renderer;
mod scene;

pub use camera::{OrbitCamera, ViewShape};
pub use mesh::{Mesh, MeshOptions, Vertex, build as build_mesh, linear};
pub use overlay::{CAPTION_HEIGHT_POINTS, FrameLayout, PlotLayout, beam_x_at, nice_ticks};
pub use renderer::{DEPTH_FORMAT, Renderer, SHADER, prepare_overlay};
pub use scene::{
    BeamGeometry, PlotCurve, ProbeMarker, Scene, SegmentGeometry, Snapshot, Station, colors,
    default_exaggeration, probe_label,
};

use crate::dynamics::{ProbeHistory, TransitResult};
use crate::modal::ModeSet;

/// Stations along the beam in a snapshot: enough for a smooth curve.
pub const SNAPSHOT_STATIONS: usize = 200;

/// The observation points worth a curve of their own: all of them, but a
/// point at the right end where the muzzle's curves are plotted (they are
/// its curves).
pub fn probes_to_plot(xs_m: &[f64], length_m: f64, muzzle_plotted: bool) -> Vec<f64> {
    xs_m.iter()
        .copied()
        .filter(|&x| !(muzzle_plotted && (x - length_m).abs() <= 1e-9 * length_m))
        .collect()
}

/// A transit's curve for the muzzle plot.
pub struct CurveSource<'a> {
    pub label: &'a str,
    pub color: [u8; 3],
    pub result: &'a TransitResult,
    pub ghost: bool,
}

/// How a scene is viewed; `None` takes the default.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    pub camera: Option<OrbitCamera>,
    pub exaggeration: Option<f64>,
    /// The 3D view's shape (for the default framing).
    pub shape: ViewShape,
}

/// The scene of a modal transit at time `t_s`: the deflected shape of
/// `shown` (on `modes`), the load where it is then, and every curve up to
/// `t_s` — the muzzle's of `curves`, then those of the observation points
/// (`probes`, histories of `shown`), each marked on the beam — with the
/// default camera and exaggeration (the largest deflection of the plotted
/// histories at 8 % of the length) unless `view` gives them.
pub fn transit_scene(
    geometry: &BeamGeometry,
    modes: &ModeSet,
    shown: &TransitResult,
    curves: &[CurveSource<'_>],
    probes: &[ProbeHistory],
    t_s: f64,
    view: View,
) -> Scene {
    let q = shown.coordinates_at_time(t_s);
    let snapshot = Snapshot::from_modes(geometry, modes, &q, SNAPSHOT_STATIONS);
    let length = geometry.length_m();
    let probe_values = || probes.iter().flat_map(|p| p.deflection_m.iter().copied());
    let largest = shown
        .muzzle
        .iter()
        .map(|m| m.deflection_m)
        .chain(probe_values())
        .map(f64::abs)
        .fold(snapshot.max_abs_deflection_m(), f64::max);
    let load_position_m = (t_s <= shown.exit_time_s * (1.0 + 1e-12))
        .then(|| shown.load.motion.position_m(t_s).min(length));
    let title = match load_position_m {
        Some(s) => format!(
            "t = {:.2} ms — load at x = {:.2} m of {} m",
            t_s * 1e3,
            s,
            length
        ),
        None => format!(
            "t = {:.2} ms — {:.2} ms after the exit",
            t_s * 1e3,
            (t_s - shown.exit_time_s) * 1e3
        ),
    };
    Scene {
        geometry: geometry.clone(),
        snapshot,
        load_position_m,
        curves: curves
            .iter()
            .map(|c| PlotCurve::muzzle_history(c.label, c.color, c.result, t_s, c.ghost))
            .chain(
                probes
                    .iter()
                    .enumerate()
                    .map(|(i, p)| PlotCurve::probe_history(colors::probe(i), shown, p, t_s)),
            )
            .collect(),
        probes: ProbeMarker::at(&probes.iter().map(|p| p.x_m).collect::<Vec<_>>()),
        time_s: t_s,
        plot_end_s: shown.times_s.last().copied().unwrap_or(t_s),
        plot_range_m: curves
            .iter()
            .flat_map(|c| c.result.muzzle.iter().map(|m| m.deflection_m))
            .chain(probe_values())
            .fold((0.0, 0.0), |(lo, hi), y| (f64::min(lo, y), f64::max(hi, y))),
        camera: view.camera.unwrap_or_else(|| {
            OrbitCamera::framing(length, geometry.max_outer_diameter_m(), view.shape)
        }),
        exaggeration: view
            .exaggeration
            .unwrap_or_else(|| default_exaggeration(length, largest)),
        title,
    }
}
