//! An orbit camera: it circles a target point at a distance, turned by a yaw
//! about the vertical and a pitch above the horizon. World axes: x along the
//! beam (breech to muzzle), y up, z towards the default viewer.

use glam::{Mat4, Vec3};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitCamera {
    pub target: Vec3,
    /// About +y, from the +z side: 0 looks straight at the beam's side.
    pub yaw_deg: f32,
    /// Above the horizontal plane.
    pub pitch_deg: f32,
    pub distance_m: f32,
    pub fov_y_deg: f32,
}

impl OrbitCamera {
    /// A three-quarter view of a beam of length `length_m` and largest
    /// diameter `diameter_m`, framed to fill a view of aspect `aspect` (width
    /// over height), from slightly in front of the muzzle and above.
    pub fn framing(length_m: f64, diameter_m: f64, aspect: f32) -> OrbitCamera {
        let fov_y_deg: f32 = 30.0;
        let half_width = 0.56 * length_m as f32 + diameter_m as f32;
        let half_fov_x = ((fov_y_deg.to_radians() / 2.0).tan() * aspect).atan();
        let mut camera = OrbitCamera {
            target: Vec3::new(0.5 * length_m as f32, 0.0, 0.0),
            yaw_deg: 22.0,
            pitch_deg: 24.0,
            distance_m: half_width / half_fov_x.tan(),
            fov_y_deg,
        };
        // Seen from in front of the muzzle, its end looms larger: a slender
        // beam (a girder) can run off the side. Back off until both ends,
        // their tops and bottoms, are inside 92 % of the view.
        let (length, radius) = (length_m as f32, 0.5 * diameter_m as f32);
        let corners =
            [0.0, length].map(|x| [Vec3::new(x, radius, 0.0), Vec3::new(x, -radius, 0.0)]);
        for _ in 0..40 {
            let clip_from_world = camera.clip_from_world(aspect);
            let inside = corners.iter().flatten().all(|&p| {
                let clip = clip_from_world * p.extend(1.0);
                clip.w > 0.0 && (clip.x / clip.w).abs() <= 0.92 && (clip.y / clip.w).abs() <= 0.92
            });
            if inside {
                break;
            }
            camera.distance_m *= 1.05;
        }
        camera
    }

    pub fn eye(&self) -> Vec3 {
        let (yaw, pitch) = (self.yaw_deg.to_radians(), self.pitch_deg.to_radians());
        self.target
            + self.distance_m
                * Vec3::new(
                    yaw.sin() * pitch.cos(),
                    pitch.sin(),
                    yaw.cos() * pitch.cos(),
                )
    }

    /// Clip from world for a view of aspect `aspect`; depth in [0, 1] as wgpu wants.
    pub fn clip_from_world(&self, aspect: f32) -> Mat4 {
        let view = glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Y);
        let near = (0.01 * self.distance_m).max(1e-3);
        let far = 100.0 * self.distance_m;
        // wgpu: depth in [0, 1], NDC y up (glam's "directx" convention).
        let projection = glam::camera::rh::proj::directx::perspective(
            self.fov_y_deg.to_radians(),
            aspect,
            near,
            far,
        );
        projection * view
    }

    /// Turns the camera by a drag of (dx, dy) pixels.
    pub fn orbit(&mut self, dx_px: f32, dy_px: f32) {
        self.yaw_deg -= 0.3 * dx_px;
        self.pitch_deg = (self.pitch_deg + 0.3 * dy_px).clamp(-85.0, 85.0);
    }

    /// Moves towards (factor < 1) or away from the target.
    pub fn zoom(&mut self, factor: f32) {
        self.distance_m = (self.distance_m * factor).clamp(0.05, 1e4);
    }
}
