//! The scene of a transit at one time.

use super::SNAPSHOT_STATIONS;
use super::geometry::{beam_geometry, snapshot};
use crate::analysis::Analysis;
use crate::dynamics::{LoadModel, TransitResult};
use crate::palette;
use crate::render::{OrbitCamera, PlotCurve, ProbeMarker, Scene, ViewShape};
use crate::text;

/// A curve of the plot, besides the observation points'.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Curve {
    /// The muzzle under the inertial load.
    Inertial,
    /// The muzzle under gravity alone.
    GravityOnly,
    /// The muzzle of the same load model on an Euler–Bernoulli beam (where
    /// the analysis has that comparison).
    Euler,
    /// The same from the finite elements (where the analysis has them).
    Fem,
}

/// How a scene is viewed; `None` takes the default.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    pub camera: Option<OrbitCamera>,
    pub exaggeration: Option<f64>,
    /// The 3D view's shape (for the default framing).
    pub shape: ViewShape,
}

/// What a scene shows besides the analysis and the time.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneSettings {
    /// The muzzle's curves, in order (none where the right end is held).
    pub curves: Vec<Curve>,
    pub view: View,
}

/// The observation points worth a curve of their own: all of them, but a
/// point at the right end where the muzzle's curves are plotted (they are
/// its curves).
pub fn probes_to_plot(xs_m: &[f64], length_m: f64, muzzle_plotted: bool) -> Vec<f64> {
    xs_m.iter()
        .copied()
        .filter(|&x| !(muzzle_plotted && (x - length_m).abs() <= 1e-9 * length_m))
        .collect()
}

/// The default exaggeration: the largest deflection drawn as 8 % of the
/// beam's length (1.5e4 for the paper's beam and load), rounded to 1, 2 or 5
/// times a power of ten so that it reads well on screen.
pub fn default_exaggeration(beam_length_m: f64, max_deflection_m: f64) -> f64 {
    if max_deflection_m.is_nan() || max_deflection_m <= 0.0 {
        return 1.0;
    }
    let raw = 0.08 * beam_length_m / max_deflection_m;
    let power = 10f64.powf(raw.log10().floor());
    let mantissa = raw / power;
    let nice = if mantissa >= 5.0 {
        5.0
    } else if mantissa >= 2.0 {
        2.0
    } else {
        1.0
    };
    (nice * power).max(1.0)
}

/// The deflection of a transit's muzzle up to time `until_s`.
fn muzzle_curve(
    label: &str,
    color: [u8; 3],
    result: &TransitResult,
    until_s: f64,
    ghost: bool,
) -> PlotCurve {
    PlotCurve {
        label: label.into(),
        color,
        points: result
            .times_s
            .iter()
            .zip(&result.muzzle)
            .take_while(|(t, _)| **t <= until_s * (1.0 + 1e-12))
            .map(|(t, m)| (*t, m.deflection_m))
            .collect(),
        ghost,
    }
}

/// The muzzle curves asked that the analysis has: (label, colour, transit,
/// drawn as a ghost).
fn muzzle_sources<'a>(
    analysis: &'a Analysis,
    curves: &[Curve],
) -> Vec<(&'static str, [u8; 3], &'a TransitResult, bool)> {
    let selected = analysis.scenario.load.model;
    let mut out: Vec<(&'static str, [u8; 3], &TransitResult, bool)> = Vec::new();
    if !analysis.muzzle_moves() {
        // A held right end does not move: its curves would be flat lines at 0.
        return out;
    }
    for curve in curves {
        let source = match curve {
            Curve::Inertial => Some((
                "inertial",
                palette::INERTIAL,
                &analysis.transits.inertial,
                selected != LoadModel::Inertial,
            )),
            Curve::GravityOnly => Some((
                "gravity only",
                palette::GRAVITY_ONLY,
                &analysis.transits.gravity_only,
                selected != LoadModel::GravityOnly,
            )),
            Curve::Euler => analysis.euler.as_ref().map(|c| {
                (
                    "Euler–Bernoulli",
                    palette::EULER,
                    c.transits.of(selected),
                    true,
                )
            }),
            Curve::Fem => analysis.fem.as_ref().map(|c| {
                (
                    "finite elements",
                    palette::FEM,
                    c.transits.of(selected),
                    true,
                )
            }),
        };
        if let Some(s) = source
            && !out.iter().any(|o| o.0 == s.0)
        {
            out.push(s);
        }
    }
    out
}

/// The largest |deflection| of the plotted histories of the load model
/// selected: the muzzle's and those of the points at `plotted`.
fn largest_plotted_m(analysis: &Analysis, plotted: &[f64]) -> f64 {
    let selected = analysis.scenario.load.model;
    let shown = analysis.shown();
    shown
        .muzzle
        .iter()
        .map(|m| m.deflection_m)
        .chain(
            analysis
                .probes
                .iter()
                .filter(|p| plotted.contains(&p.x_m))
                .flat_map(|p| p.history(selected).deflection_m.iter().copied()),
        )
        .map(f64::abs)
        .fold(0.0, f64::max)
}

/// The exaggeration a transit's scene takes by default (constant over its
/// playback): the largest plotted deflection at 8 % of the length.
pub fn transit_exaggeration(analysis: &Analysis, curves: &[Curve]) -> f64 {
    let length = analysis.scenario.beam.length_m();
    let plotted = probes_to_plot(
        &analysis.probes.iter().map(|p| p.x_m).collect::<Vec<_>>(),
        length,
        !muzzle_sources(analysis, curves).is_empty(),
    );
    default_exaggeration(length, largest_plotted_m(analysis, &plotted))
}

/// The scene of the analysis's transit at time `t_s`: the deflected shape
/// of the load model selected, the load where it is then, and every curve
/// up to `t_s` — the muzzle's asked, then those of the observation points
/// (each marked on the beam) — with the default camera and exaggeration
/// (the largest deflection of the plotted histories at 8 % of the length)
/// unless the view gives them. The exaggeration does not change with time.
pub fn transit_scene(analysis: &Analysis, t_s: f64, settings: &SceneSettings) -> Scene {
    let scenario = &analysis.scenario;
    let geometry = beam_geometry(&scenario.beam);
    let shown = analysis.shown();
    let selected = scenario.load.model;
    let q = shown.coordinates_at_time(t_s);
    let snapshot = snapshot(&analysis.beam.model, &geometry, &q, SNAPSHOT_STATIONS);
    let length = geometry.length_m();
    let sources = muzzle_sources(analysis, &settings.curves);
    let plotted = probes_to_plot(
        &analysis.probes.iter().map(|p| p.x_m).collect::<Vec<_>>(),
        length,
        !sources.is_empty(),
    );
    let probes: Vec<_> = analysis
        .probes
        .iter()
        .filter(|p| plotted.contains(&p.x_m))
        .map(|p| p.history(selected))
        .collect();
    let probe_values = || probes.iter().flat_map(|p| p.deflection_m.iter().copied());
    let largest = largest_plotted_m(analysis, &plotted);
    let load_position_m = (t_s <= shown.exit_time_s * (1.0 + 1e-12))
        .then(|| shown.load.motion.position_m(t_s).min(length));
    let title = match load_position_m {
        Some(s) => format!(
            "t = {:.2} ms — load at x = {:.2} m of {} m",
            t_s * 1e3,
            s,
            text::number(length)
        ),
        None => format!(
            "t = {:.2} ms — {:.2} ms after the exit",
            t_s * 1e3,
            (t_s - shown.exit_time_s) * 1e3
        ),
    };
    let mut curves: Vec<PlotCurve> = sources
        .iter()
        .map(|&(label, color, result, ghost)| muzzle_curve(label, color, result, t_s, ghost))
        .collect();
    for (i, p) in probes.iter().enumerate() {
        curves.push(PlotCurve {
            label: crate::render::probe_label(p.x_m),
            color: palette::probe(i),
            points: shown
                .times_s
                .iter()
                .zip(&p.deflection_m)
                .take_while(|(t, _)| **t <= t_s * (1.0 + 1e-12))
                .map(|(t, y)| (*t, *y))
                .collect(),
            ghost: false,
        });
    }
    let view = &settings.view;
    Scene {
        snapshot,
        load_position_m,
        curves,
        probes: ProbeMarker::at(&plotted),
        time_s: t_s,
        plot_end_s: shown.times_s.last().copied().unwrap_or(t_s),
        plot_range_m: sources
            .iter()
            .flat_map(|s| s.2.muzzle.iter().map(|m| m.deflection_m))
            .chain(probe_values())
            .fold((0.0, 0.0), |(lo, hi), y| (f64::min(lo, y), f64::max(hi, y))),
        camera: view.camera.unwrap_or_else(|| {
            OrbitCamera::framing(length, geometry.max_outer_diameter_m(), view.shape)
        }),
        exaggeration: view
            .exaggeration
            .unwrap_or_else(|| default_exaggeration(length, largest)),
        title,
        geometry,
    }
}
