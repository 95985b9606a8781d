//! What one frame shows, as plain data (no GPU objects): the beam's
//! geometry, a deflection snapshot, the load's position, the muzzle curves so
//! far, the camera and the exaggeration. The window's simulation thread and
//! `stepbeam render` both build one; the renderer draws it.

use super::camera::OrbitCamera;
use crate::dynamics::{ProbeHistory, TransitResult};
use crate::modal::{ModalValue, ModeSet};
use crate::model::{Beam, Supports};

/// One segment as drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentGeometry {
    pub x_start_m: f64,
    pub length_m: f64,
    pub inner_diameter_m: f64,
    pub outer_diameter_m: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct BeamGeometry {
    pub segments: Vec<SegmentGeometry>,
    pub supports: Supports,
}

impl BeamGeometry {
    pub fn of(beam: &Beam) -> BeamGeometry {
        let mut x = 0.0;
        let segments = beam
            .segments
            .iter()
            .map(|s| {
                let g = SegmentGeometry {
                    x_start_m: x,
                    length_m: s.length_m,
                    inner_diameter_m: s.inner_diameter_m,
                    outer_diameter_m: s.outer_diameter_m,
                };
                x += s.length_m;
                g
            })
            .collect();
        BeamGeometry {
            segments,
            supports: beam.supports,
        }
    }

    pub fn length_m(&self) -> f64 {
        self.segments
            .last()
            .map_or(0.0, |s| s.x_start_m + s.length_m)
    }

    pub fn max_outer_diameter_m(&self) -> f64 {
        self.segments
            .iter()
            .map(|s| s.outer_diameter_m)
            .fold(0.0, f64::max)
    }

    /// The segment holding x (on a step: the one on its right).
    pub fn segment_at(&self, x_m: f64) -> &SegmentGeometry {
        self.segments
            .iter()
            .find(|s| x_m < s.x_start_m + s.length_m)
            .unwrap_or(&self.segments[self.segments.len() - 1])
    }
}

/// The deflected shape at one time: deflection (along gravity) and section
/// rotation at stations along x. Each segment's stations include both of its
/// ends, so a step appears twice, once per side.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Snapshot {
    pub stations: Vec<Station>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    pub x_m: f64,
    pub segment: usize,
    pub deflection_m: f64,
    pub rotation_rad: f64,
}

impl Snapshot {
    /// Stations spaced at most `spacing_m` apart in every segment.
    pub fn sample(
        geometry: &BeamGeometry,
        count: usize,
        mut at: impl FnMut(usize, f64) -> (f64, f64),
    ) -> Snapshot {
        let length = geometry.length_m();
        let spacing = length / count.max(1) as f64;
        let mut stations = Vec::with_capacity(count + 2 * geometry.segments.len());
        for (k, s) in geometry.segments.iter().enumerate() {
            let n = ((s.length_m / spacing).ceil() as usize).max(1);
            for i in 0..=n {
                let x = s.x_start_m + s.length_m * i as f64 / n as f64;
                let (deflection_m, rotation_rad) = at(k, x);
                stations.push(Station {
                    x_m: x,
                    segment: k,
                    deflection_m,
                    rotation_rad,
                });
            }
        }
        Snapshot { stations }
    }

    /// The modal sum Σφᵢqᵢ, Σψᵢqᵢ at about `count` stations, each segment's
    /// field on its own side of a step.
    pub fn from_modes(
        geometry: &BeamGeometry,
        modes: &ModeSet,
        q: &[f64],
        count: usize,
    ) -> Snapshot {
        let mut values = vec![ModalValue::default(); modes.len()];
        Snapshot::sample(geometry, count, |segment, x| {
            modes.values_at_location(modes.locate_in(segment, x), &mut values);
            values.iter().zip(q).fold((0.0, 0.0), |(y, r), (v, qi)| {
                (y + v.deflection * qi, r + v.rotation * qi)
            })
        })
    }

    pub fn max_abs_deflection_m(&self) -> f64 {
        self.stations
            .iter()
            .map(|s| s.deflection_m.abs())
            .fold(0.0, f64::max)
    }

    /// Deflection and rotation at x, linear between stations.
    pub fn at(&self, x_m: f64) -> (f64, f64) {
        let s = &self.stations;
        if s.is_empty() {
            return (0.0, 0.0);
        }
        let k = s.partition_point(|st| st.x_m < x_m).clamp(1, s.len() - 1);
        let (a, b) = (&s[k - 1], &s[k]);
        let span = b.x_m - a.x_m;
        let u = if span > 0.0 {
            ((x_m - a.x_m) / span).clamp(0.0, 1.0)
        } else {
            1.0
        };
        (
            a.deflection_m + u * (b.deflection_m - a.deflection_m),
            a.rotation_rad + u * (b.rotation_rad - a.rotation_rad),
        )
    }
}

/// A curve of the muzzle plot.
#[derive(Debug, Clone, PartialEq)]
pub struct PlotCurve {
    pub label: String,
    /// sRGB.
    pub color: [u8; 3],
    /// (t in s, deflection in m).
    pub points: Vec<(f64, f64)>,
    /// Drawn as a ghost (thinner, dashed): a comparison curve.
    pub ghost: bool,
}

impl PlotCurve {
    /// The deflection at an observation point up to time `until_s`.
    pub fn probe_history(
        color: [u8; 3],
        result: &TransitResult,
        history: &ProbeHistory,
        until_s: f64,
    ) -> PlotCurve {
        PlotCurve {
            label: probe_label(history.x_m),
            color,
            points: result
                .times_s
                .iter()
                .zip(&history.deflection_m)
                .take_while(|(t, _)| **t <= until_s * (1.0 + 1e-12))
                .map(|(t, y)| (*t, *y))
                .collect(),
            ghost: false,
        }
    }

    /// The muzzle deflection of a transit up to time `until_s`.
    pub fn muzzle_history(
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
}

/// An observation point as drawn: a pin on the beam, in its curve's colour.
#[derive(Debug, Clone, PartialEq)]
pub struct ProbeMarker {
    pub x_m: f64,
    pub color: [u8; 3],
    pub label: String,
}

impl ProbeMarker {
    /// The markers of these points, coloured as their curves.
    pub fn at(xs_m: &[f64]) -> Vec<ProbeMarker> {
        xs_m.iter()
            .enumerate()
            .map(|(i, &x_m)| ProbeMarker {
                x_m,
                color: colors::probe(i),
                label: probe_label(x_m),
            })
            .collect()
    }
}

/// "x = 2 m", "x = 7.5 m": at most millimetres.
pub fn probe_label(x_m: f64) -> String {
    let text = format!("{x_m:.3}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    format!("x = {text} m")
}

/// Everything one frame shows.
#[derive(Debug, Clone, PartialEq)]
pub struct Scene {
    pub geometry: BeamGeometry,
    pub snapshot: Snapshot,
    /// Where the load is, or `None` once it has left.
    pub load_position_m: Option<f64>,
    pub curves: Vec<PlotCurve>,
    /// The observation points, marked on the beam.
    pub probes: Vec<ProbeMarker>,
    pub time_s: f64,
    /// The plot's time axis: 0 to this.
    pub plot_end_s: f64,
    /// The plot's deflection axis holds this range (m) whatever the curves
    /// hold so far, so that it does not rescale as a transit plays.
    pub plot_range_m: (f64, f64),
    pub camera: OrbitCamera,
    /// Deflections and rotations are drawn this many times their size.
    pub exaggeration: f64,
    /// Drawn at the top left: what is shown.
    pub title: String,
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

/// Colours of the muzzle plot's curves (sRGB).
pub mod colors {
    pub const INERTIAL: [u8; 3] = [0, 114, 189];
    pub const GRAVITY_ONLY: [u8; 3] = [217, 83, 25];
    pub const EULER: [u8; 3] = [119, 172, 48];
    pub const FEM: [u8; 3] = [126, 47, 142];
    /// The projectile: a saturated red-orange no other part of the picture uses.
    pub const PROJECTILE: [u8; 3] = [255, 64, 0];
    pub const BARREL: [u8; 3] = [118, 128, 140];
    /// The cut faces of the cutaway view.
    pub const SECTION: [u8; 3] = [196, 180, 150];
    pub const SUPPORT: [u8; 3] = [70, 70, 78];
    pub const BACKGROUND_TOP: [u8; 3] = [250, 251, 253];
    pub const BACKGROUND_BOTTOM: [u8; 3] = [222, 228, 236];
    /// Observation points, in turn (Okabe–Ito colours the others do not use).
    pub const PROBES: [[u8; 3]; 5] = [
        [0, 158, 115],
        [204, 121, 167],
        [230, 159, 0],
        [86, 180, 233],
        [60, 60, 60],
    ];

    /// The colour of observation point i.
    pub fn probe(i: usize) -> [u8; 3] {
        PROBES[i % PROBES.len()]
    }
}
