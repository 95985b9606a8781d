//! The sizes of the drawn supports, shared by the mesh that draws them and
//! the camera that frames them (so that neither imports the other).

use glam::Vec3;

/// Half the size of the wall drawn at a clamped end of outer radius
/// `end_radius_m`, on a beam whose largest diameter is `max_diameter_m`.
pub fn clamped_wall_half_size(max_diameter_m: f32, end_radius_m: f32) -> Vec3 {
    let d = max_diameter_m;
    let half_height = 1.5 * end_radius_m.max(0.35 * d);
    Vec3::new(0.12 * d, half_height, half_height)
}
