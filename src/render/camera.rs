//! An orbit camera: it circles a target point at a distance, turned by a yaw
//! about the vertical and a pitch above the horizon. World axes: x along the
//! beam (breech to muzzle), y up, z towards the default viewer.

use glam::{Mat4, Vec3};

use super::proportions::clamped_wall_half_size;

/// How far the two caption lines over the 3D view reach down from its top,
/// with a margin (points): the camera frames the beam below them, and the
/// overlay draws them there.
pub const CAPTION_HEIGHT_POINTS: f32 = 58.0;

/// The 3D view a camera is framed for, in points (egui's logical pixels):
/// its aspect, and how much of its top the captions take.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewShape {
    pub width_points: f32,
    pub height_points: f32,
}

impl ViewShape {
    pub fn aspect(self) -> f32 {
        self.width_points / self.height_points.max(1.0)
    }

    /// The share of the height kept clear at the top for the captions: more
    /// in a short view, or with the larger text of the presentation mode.
    pub fn caption_share(self) -> f32 {
        (CAPTION_HEIGHT_POINTS / self.height_points.max(1.0)).min(0.35)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OrbitCamera {
    pub target: Vec3,
    /// About +y, from the +z side: 0 looks straight at the beam's side.
    pub yaw_deg: f32,
    /// Above the horizontal plane.
    pub pitch_deg: f32,
    pub distance_m: f32,
    pub fov_y_deg: f32,
    /// A parallel projection (the side elevation): the view is as high as a
    /// perspective one's at the target, `distance · tan(fov/2)` each way.
    pub orthographic: bool,
}

impl OrbitCamera {
    /// A three-quarter view of a beam of length `length_m` and largest
    /// diameter `diameter_m`, framed to fill `view` below its captions, from
    /// slightly in front of the muzzle and above.
    pub fn framing(length_m: f64, diameter_m: f64, view: ViewShape) -> OrbitCamera {
        OrbitCamera::framing_drawn(length_m, diameter_m, (0.0, 0.0), view)
    }

    /// The same, keeping in view the deflection drawn too (`drawn_y_m`: the
    /// lowest and highest centreline heights drawn, world metres) and the
    /// length scale drawn under the beam.
    pub fn framing_drawn(
        length_m: f64,
        diameter_m: f64,
        drawn_y_m: (f64, f64),
        view: ViewShape,
    ) -> OrbitCamera {
        let aspect = view.aspect();
        let fov_y_deg: f32 = 30.0;
        let half_width = 0.56 * length_m as f32 + diameter_m as f32;
        let half_fov_x = ((fov_y_deg.to_radians() / 2.0).tan() * aspect).atan();
        let mut camera = OrbitCamera {
            target: Vec3::new(0.5 * length_m as f32, 0.0, 0.0),
            yaw_deg: 22.0,
            pitch_deg: 24.0,
            distance_m: half_width / half_fov_x.tan(),
            fov_y_deg,
            orthographic: false,
        };
        // Seen from in front of the muzzle, its end looms larger: a slender
        // beam (a girder) can run off the side, and the breech, high on the
        // left, can run under the captions. Keep the framed points inside
        // 92 % of the view and below the captions: slide the view down where
        // the beam fits in height, else back off.
        let mut corners = Self::framed_points(length_m, diameter_m).to_vec();
        let (low, high) = (drawn_y_m.0.min(0.0) as f32, drawn_y_m.1.max(0.0) as f32);
        let (length, d) = (length_m as f32, diameter_m as f32);
        if low < 0.0 || high > 0.0 {
            corners.extend([
                Vec3::new(length, low - 0.5 * d, 0.0),
                Vec3::new(length, high + 0.5 * d, 0.0),
                // The length scale under the lowest point.
                Vec3::new(0.3 * length, low - 1.6 * d, 0.0),
            ]);
        }
        let (bottom, top) = (-0.92, 0.92 - 2.0 * view.caption_share());
        for _ in 0..80 {
            let clip_from_world = camera.clip_from_world(aspect);
            let mut ndc = corners.iter().map(|&p| {
                let clip = clip_from_world * p.extend(1.0);
                (clip.w > 0.0).then(|| (clip.x / clip.w, clip.y / clip.w))
            });
            let Some((x_max, y_min, y_max)) = ndc.try_fold(
                (0.0_f32, f32::INFINITY, f32::NEG_INFINITY),
                |(x_max, y_min, y_max), p| {
                    p.map(|(x, y)| (x_max.max(x.abs()), y_min.min(y), y_max.max(y)))
                },
            ) else {
                camera.distance_m *= 1.05;
                continue;
            };
            if x_max <= 0.92 && y_min >= bottom && y_max <= top {
                break;
            }
            if x_max <= 0.92 && y_max - y_min <= top - bottom {
                // NDC to metres at the target's depth; moving the target up
                // along the camera's up moves the picture down.
                let shift_ndc = if y_max > top {
                    y_max - top
                } else {
                    y_min - bottom
                };
                let metres_per_ndc =
                    camera.distance_m * (camera.fov_y_deg.to_radians() / 2.0).tan();
                camera.target += camera.up() * (shift_ndc * metres_per_ndc);
            } else {
                camera.distance_m *= 1.05;
            }
        }
        camera
    }

    /// The side elevation: the beam along the screen, seen square from the
    /// side in parallel projection, deflection up and down as drawn. Frames
    /// the beam, its supports and the drawn deflection (`drawn_y_m`: the
    /// lowest and highest centreline heights drawn, in world metres) below
    /// the captions, with room under it for the segment numbers and the
    /// length scale.
    pub fn side(
        length_m: f64,
        diameter_m: f64,
        drawn_y_m: (f64, f64),
        view: ViewShape,
    ) -> OrbitCamera {
        let (length, d) = (length_m as f32, diameter_m as f32);
        let radius = 0.5 * d;
        let wall = clamped_wall_half_size(d, radius);
        let (x0, x1) = (-2.0 * wall.x - 0.03 * length, length * 1.03 + d);
        let lowest = (drawn_y_m.0 as f32).min(0.0) - radius;
        let highest = (drawn_y_m.1 as f32).max(0.0) + radius;
        let (y0, y1) = (lowest.min(-wall.y), highest.max(wall.y));
        // NDC bands: captions at the top, labels and the scale at the bottom.
        let top = 0.92 - 2.0 * view.caption_share();
        let bottom = -0.62;
        let half_height = (0.5 * (x1 - x0) / 0.94 / view.aspect())
            .max((y1 - y0) / (top - bottom))
            .max(1e-6);
        let centre_ndc = 0.5 * (top + bottom);
        let fov_y_deg: f32 = 30.0;
        let target = Vec3::new(
            0.5 * (x0 + x1),
            0.5 * (y0 + y1) - centre_ndc * half_height,
            0.0,
        );
        OrbitCamera {
            target,
            yaw_deg: 0.0,
            pitch_deg: 0.0,
            distance_m: half_height / (fov_y_deg.to_radians() / 2.0).tan(),
            fov_y_deg,
            orthographic: true,
        }
    }

    /// What the default framing keeps in view: both ends of the beam, their
    /// tops and bottoms, and the top of the largest wall a clamped breech
    /// gets.
    fn framed_points(length_m: f64, diameter_m: f64) -> [Vec3; 6] {
        let (length, radius, d) = (length_m as f32, 0.5 * diameter_m as f32, diameter_m as f32);
        let wall = clamped_wall_half_size(d, radius);
        [
            Vec3::new(0.0, radius, 0.0),
            Vec3::new(0.0, -radius, 0.0),
            Vec3::new(length, radius, 0.0),
            Vec3::new(length, -radius, 0.0),
            Vec3::new(-2.0 * wall.x, wall.y, wall.z),
            Vec3::new(-2.0 * wall.x, wall.y, -wall.z),
        ]
    }

    /// The camera's up direction in the world (perpendicular to its line of sight).
    fn up(&self) -> Vec3 {
        let forward = (self.target - self.eye()).normalize();
        forward.cross(Vec3::Y).normalize().cross(forward)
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
        let projection = if self.orthographic {
            let half_height = self.half_height_m();
            let half_width = half_height * aspect;
            glam::camera::rh::proj::directx::orthographic(
                -half_width,
                half_width,
                -half_height,
                half_height,
                near,
                far,
            )
        } else {
            glam::camera::rh::proj::directx::perspective(
                self.fov_y_deg.to_radians(),
                aspect,
                near,
                far,
            )
        };
        projection * view
    }

    /// Half the height the view shows at the target's depth (m).
    pub fn half_height_m(&self) -> f32 {
        self.distance_m * (self.fov_y_deg.to_radians() / 2.0).tan()
    }

    /// Moves the target across the view by a drag of (dx, dy) points in a
    /// view `height_points` high: the side elevation's drag.
    pub fn pan(&mut self, dx_points: f32, dy_points: f32, height_points: f32) {
        let metres_per_point = 2.0 * self.half_height_m() / height_points.max(1.0);
        let forward = (self.target - self.eye()).normalize();
        let right = forward.cross(Vec3::Y).normalize();
        self.target += metres_per_point * (-dx_points * right + dy_points * self.up());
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
