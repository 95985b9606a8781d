//! The supports as drawn: a wall for a clamped end, a wedge for a pinned
//! one, guides for a sliding one, and the intermediate supports.

use glam::Vec3;

use super::{Frame, Mesh, linear, riding};
use crate::palette as colors;
use crate::render::proportions::clamped_wall_half_size;
use crate::render::scene::{EndSupport, Scene, SegmentGeometry};

/// A wedge under the beam at x, apex at the bottom of a section of outer
/// radius r, on a base plate: a pinned support.
pub(super) fn wedge(mesh: &mut Mesh, x: f32, r: f32, d: f32, color: [f32; 4]) {
    let apex = Vec3::new(x, -r, 0.0);
    let h = 0.9 * r.max(0.25 * d);
    let (w, z) = (0.6 * h, 0.9 * r.max(0.25 * d));
    let (a, b) = (apex + Vec3::new(-w, -h, 0.0), apex + Vec3::new(w, -h, 0.0));
    let zf = Vec3::new(0.0, 0.0, z);
    mesh.quad(
        [apex - zf, a - zf, a + zf, apex + zf],
        Vec3::new(-h, w, 0.0),
        color,
    );
    mesh.quad(
        [apex + zf, b + zf, b - zf, apex - zf],
        Vec3::new(h, w, 0.0),
        color,
    );
    mesh.quad([a + zf, a - zf, b - zf, b + zf], -Vec3::Y, color);
    mesh.quad([apex + zf, a + zf, b + zf, b + zf], Vec3::Z, color);
    mesh.cuboid(
        apex + Vec3::new(0.0, -h - 0.06 * h, 0.0),
        Vec3::new(1.4 * w, 0.06 * h, z),
        color,
    );
}

/// The supports between the ends: a wedge under a pinned one; for a
/// clamped one, blocks gripping the beam above and below.
pub(super) fn intermediate_supports(mesh: &mut Mesh, scene: &Scene) {
    let color = linear(colors::SUPPORT);
    let d = scene.geometry.max_outer_diameter_m() as f32;
    for &(x, kind) in &scene.geometry.intermediate_supports {
        let segment = scene.geometry.segment_at(x);
        let (_, r) = riding(segment);
        match kind {
            EndSupport::Clamped => {
                let half = Vec3::new(0.12 * d, 0.5 * r.max(0.35 * d), 1.2 * r.max(0.35 * d));
                for side in [1.0_f32, -1.0] {
                    let centre = Vec3::new(x as f32, side * (r + half.y), 0.0);
                    mesh.cuboid(centre, half, color);
                }
            }
            _ => wedge(mesh, x as f32, r, d, color),
        }
    }
}

/// A wall for a clamped end, a wedge for a pinned one, guides for a sliding
/// one; nothing for a free end.
pub(super) fn supports(
    mesh: &mut Mesh,
    scene: &Scene,
    left: &Frame,
    first: &SegmentGeometry,
    right: &Frame,
    last: &SegmentGeometry,
) {
    let color = linear(colors::SUPPORT);
    let d = scene.geometry.max_outer_diameter_m() as f32;
    for (support, frame, segment, outward) in [
        (scene.geometry.supports[0], left, first, -1.0_f32),
        (scene.geometry.supports[1], right, last, 1.0),
    ] {
        let r = 0.5 * segment.outer_diameter_m as f32;
        let end = frame.centre;
        match support {
            EndSupport::Free => {}
            EndSupport::Clamped => {
                let half = clamped_wall_half_size(d, r);
                mesh.cuboid(Vec3::new(end.x + outward * half.x, 0.0, 0.0), half, color);
            }
            EndSupport::Pinned => wedge(mesh, end.x, r, d, color),
            EndSupport::Sliding => {
                // Guides above and below: the end may move along y, not turn.
                let half = Vec3::new(0.6 * r, 0.12 * r, 1.2 * r);
                for side in [1.0_f32, -1.0] {
                    let centre =
                        Vec3::new(end.x - outward * 0.6 * r, side * (1.45 * r + half.y), 0.0);
                    mesh.cuboid(centre, half, color);
                }
            }
        }
    }
}
