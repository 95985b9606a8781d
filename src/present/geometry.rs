//! The beam as drawn, and its deflected shape at one time.

use crate::analysis::BeamModel;
use crate::dynamics::PointFields;
use crate::modal::{ModalValue, ModeSet};
use crate::model::{Beam, Section, Support};
use crate::render::{AttachmentMark, BeamGeometry, EndSupport, SegmentGeometry, Snapshot};

/// The beam's segments and supports, as the renderer draws them.
pub fn beam_geometry(beam: &Beam) -> BeamGeometry {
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
                rectangle: match s.section {
                    Section::Rectangle {
                        width_m,
                        height_m,
                        wall_m,
                    } => Some([
                        [width_m, height_m],
                        [
                            (width_m - 2.0 * wall_m).max(0.0) * f64::from(wall_m > 0.0),
                            (height_m - 2.0 * wall_m).max(0.0) * f64::from(wall_m > 0.0),
                        ],
                    ]),
                    _ => None,
                },
            };
            x += s.length_m;
            g
        })
        .collect();
    BeamGeometry {
        segments,
        supports: [beam.supports.left, beam.supports.right].map(end_support),
        attachments: beam
            .attachments
            .iter()
            .map(|a| AttachmentMark {
                x_m: a.x_m,
                mass: a.mass_kg > 0.0 || a.rotary_inertia_kg_m2 > 0.0,
                spring: a.has_springs(),
            })
            .collect(),
        intermediate_supports: beam
            .intermediate_supports
            .iter()
            .map(|s| {
                let kind = match s.hold {
                    crate::model::Hold::Pinned => EndSupport::Pinned,
                    crate::model::Hold::Clamped => EndSupport::Clamped,
                };
                (s.x_m, kind)
            })
            .collect(),
    }
}

fn end_support(support: Support) -> EndSupport {
    match support {
        Support::Clamped => EndSupport::Clamped,
        Support::Pinned => EndSupport::Pinned,
        Support::Free => EndSupport::Free,
        Support::Sliding => EndSupport::Sliding,
    }
}

/// The deflection and section rotation for coordinates `q` of `model`, at
/// about `count` stations, each segment's field on its own side of a step.
pub fn snapshot(model: &BeamModel, geometry: &BeamGeometry, q: &[f64], count: usize) -> Snapshot {
    match model {
        BeamModel::Modes(modes) => modal_snapshot(modes, geometry, q, count),
        BeamModel::Elements(mesh) => Snapshot::sample(geometry, count, |_, x| {
            mesh.weights_at(x).iter().fold((0.0, 0.0), |(y, r), w| {
                let qi = q[w.coordinate];
                (y + w.deflection * qi, r + w.rotation * qi)
            })
        }),
    }
}

/// The modal sum Σφᵢqᵢ, Σψᵢqᵢ.
fn modal_snapshot(modes: &ModeSet, geometry: &BeamGeometry, q: &[f64], count: usize) -> Snapshot {
    let mut values = vec![ModalValue::default(); modes.len()];
    Snapshot::sample(geometry, count, |segment, x| {
        modes.values_at_location(modes.locate_in(segment, x), &mut values);
        values.iter().zip(q).fold((0.0, 0.0), |(y, r), (v, qi)| {
            (y + v.deflection * qi, r + v.rotation * qi)
        })
    })
}
