//! The scene's triangles, built on the CPU each frame from a snapshot: the
//! deformed hollow stepped tube (in cutaway, so that the bore, the wall and
//! the projectile show), its steps and end faces, the projectile, and a
//! symbol for each support.
//!
//! Each station's ring is centred on the exaggerated deflection and turned by
//! the exaggerated section rotation θ (not the slope): with shear, the rings
//! tilt less than the centreline, as in Timoshenko's theory.

use std::f32::consts::PI;

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

use super::scene::{EndSupport, Scene, SegmentGeometry};
use crate::palette as colors;

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable, PartialEq)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    /// Linear RGB, alpha 1.
    pub color: [f32; 4],
}

/// sRGB bytes to linear RGBA.
pub fn linear(srgb: [u8; 3]) -> [f32; 4] {
    let channel = |c: u8| {
        let c = c as f32 / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    [channel(srgb[0]), channel(srgb[1]), channel(srgb[2]), 1.0]
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshOptions {
    /// Vertices around a full circle.
    pub ring_segments: usize,
    /// Remove the quarter of the tube between its top and the +z side (the
    /// default viewer's): the outside stays visible, the bore shows.
    pub cutaway: bool,
}

impl Default for MeshOptions {
    fn default() -> Self {
        MeshOptions {
            ring_segments: 48,
            cutaway: true,
        }
    }
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    pub vertices: Vec<Vertex>,
    pub indices: Vec<u32>,
}

impl Mesh {
    fn vertex(&mut self, position: Vec3, normal: Vec3, color: [f32; 4]) -> u32 {
        self.vertices.push(Vertex {
            position: position.to_array(),
            normal: normal.normalize_or_zero().to_array(),
            color,
        });
        (self.vertices.len() - 1) as u32
    }

    /// A flat quad a-b-c-d (counter-clockwise seen from `normal`).
    fn quad(&mut self, [a, b, c, d]: [Vec3; 4], normal: Vec3, color: [f32; 4]) {
        let i = [a, b, c, d].map(|p| self.vertex(p, normal, color));
        self.indices
            .extend_from_slice(&[i[0], i[1], i[2], i[0], i[2], i[3]]);
    }

    /// An axis-aligned box.
    fn cuboid(&mut self, centre: Vec3, half: Vec3, color: [f32; 4]) {
        let c =
            |sx: f32, sy: f32, sz: f32| centre + Vec3::new(sx * half.x, sy * half.y, sz * half.z);
        let faces = [
            (
                [
                    c(1., -1., -1.),
                    c(1., 1., -1.),
                    c(1., 1., 1.),
                    c(1., -1., 1.),
                ],
                Vec3::X,
            ),
            (
                [
                    c(-1., -1., 1.),
                    c(-1., 1., 1.),
                    c(-1., 1., -1.),
                    c(-1., -1., -1.),
                ],
                -Vec3::X,
            ),
            (
                [
                    c(-1., 1., -1.),
                    c(-1., 1., 1.),
                    c(1., 1., 1.),
                    c(1., 1., -1.),
                ],
                Vec3::Y,
            ),
            (
                [
                    c(-1., -1., 1.),
                    c(-1., -1., -1.),
                    c(1., -1., -1.),
                    c(1., -1., 1.),
                ],
                -Vec3::Y,
            ),
            (
                [
                    c(-1., -1., 1.),
                    c(1., -1., 1.),
                    c(1., 1., 1.),
                    c(-1., 1., 1.),
                ],
                Vec3::Z,
            ),
            (
                [
                    c(1., -1., -1.),
                    c(-1., -1., -1.),
                    c(-1., 1., -1.),
                    c(1., 1., -1.),
                ],
                -Vec3::Z,
            ),
        ];
        for (corners, normal) in faces {
            self.quad(corners, normal, color);
        }
    }
}

/// The frame of a deformed section: centre, axis (normal to the section),
/// and "up" within it.
#[derive(Debug, Clone, Copy)]
struct Frame {
    centre: Vec3,
    axis: Vec3,
    up: Vec3,
}

impl Frame {
    /// y along gravity becomes −y in the world; θ > 0 turns the section
    /// downwards towards the muzzle.
    fn at(x_m: f64, deflection_m: f64, rotation_rad: f64, exaggeration: f64) -> Frame {
        let drop = (exaggeration * deflection_m) as f32;
        let turn = (exaggeration * rotation_rad).atan() as f32;
        Frame {
            centre: Vec3::new(x_m as f32, -drop, 0.0),
            axis: Vec3::new(turn.cos(), -turn.sin(), 0.0),
            up: Vec3::new(turn.sin(), turn.cos(), 0.0),
        }
    }

    /// The point at radius r and angle φ (φ = 0 up, π/2 towards +z).
    fn point(&self, radius: f32, phi: f32) -> Vec3 {
        self.centre + radius * (phi.cos() * self.up + phi.sin() * Vec3::Z)
    }

    fn radial(&self, phi: f32) -> Vec3 {
        phi.cos() * self.up + phi.sin() * Vec3::Z
    }
}

/// The angles of a ring (φ = 0 up, π/2 towards +z): [π/2, 2π] in cutaway,
/// else the full circle.
fn ring_angles(options: &MeshOptions) -> Vec<f32> {
    let n = options.ring_segments.max(8);
    if options.cutaway {
        let m = 3 * n / 4;
        (0..=m)
            .map(|i| 0.5 * PI + 1.5 * PI * i as f32 / m as f32)
            .collect()
    } else {
        (0..=n).map(|i| 2.0 * PI * i as f32 / n as f32).collect()
    }
}

pub fn build(scene: &Scene, options: &MeshOptions) -> Mesh {
    let mut mesh = Mesh::default();
    let e = scene.exaggeration;
    let angles = ring_angles(options);
    let barrel = linear(colors::BARREL);
    let bore = linear([150, 150, 158]);
    let section = linear(colors::SECTION);
    let geometry = &scene.geometry;

    // Stations grouped by segment (each has its own ends).
    for (k, segment) in geometry.segments.iter().enumerate() {
        let frames: Vec<Frame> = scene
            .snapshot
            .stations
            .iter()
            .filter(|s| s.segment == k)
            .map(|s| Frame::at(s.x_m, s.deflection_m, s.rotation_rad, e))
            .collect();
        let (r_out, r_in) = (
            0.5 * segment.outer_diameter_m as f32,
            0.5 * segment.inner_diameter_m as f32,
        );
        tube_surface(&mut mesh, &frames, &angles, r_out, barrel, false);
        if r_in > 0.0 {
            tube_surface(&mut mesh, &frames, &angles, r_in, bore, true);
        }
        if options.cutaway {
            cut_faces(&mut mesh, &frames, r_in, r_out, section);
        }
    }
    // Steps, and the two ends.
    let stations = &scene.snapshot.stations;
    for pair in geometry.segments.windows(2) {
        let x = pair[1].x_start_m;
        let (y, theta) = scene.snapshot.at(x);
        let frame = Frame::at(x, y, theta, e);
        let (a, b) = (&pair[0], &pair[1]);
        let facing = if b.outer_diameter_m < a.outer_diameter_m {
            1.0
        } else {
            -1.0
        };
        annulus(
            &mut mesh,
            &frame,
            &angles,
            radius_pair(a.outer_diameter_m, b.outer_diameter_m),
            facing,
            barrel,
        );
        let bore_facing = if b.inner_diameter_m > a.inner_diameter_m {
            1.0
        } else {
            -1.0
        };
        annulus(
            &mut mesh,
            &frame,
            &angles,
            radius_pair(a.inner_diameter_m, b.inner_diameter_m),
            bore_facing,
            section,
        );
    }
    if let (Some(first), Some(last)) = (stations.first(), stations.last()) {
        let (s0, s1) = (
            &geometry.segments[0],
            &geometry.segments[geometry.segments.len() - 1],
        );
        let f0 = Frame::at(first.x_m, first.deflection_m, first.rotation_rad, e);
        annulus(
            &mut mesh,
            &f0,
            &angles,
            radius_pair(s0.inner_diameter_m, s0.outer_diameter_m),
            -1.0,
            section,
        );
        let f1 = Frame::at(last.x_m, last.deflection_m, last.rotation_rad, e);
        annulus(
            &mut mesh,
            &f1,
            &angles,
            radius_pair(s1.inner_diameter_m, s1.outer_diameter_m),
            1.0,
            section,
        );
        supports(&mut mesh, scene, &f0, s0, &f1, s1);
    }
    if let Some(s) = scene.load_position_m {
        projectile(&mut mesh, scene, s);
    }
    mesh
}

fn radius_pair(d1: f64, d2: f64) -> (f32, f32) {
    let (a, b) = (0.5 * d1 as f32, 0.5 * d2 as f32);
    (a.min(b), a.max(b))
}

/// A surface of revolution at radius r through the frames (outward normals,
/// or inward for the bore).
fn tube_surface(
    mesh: &mut Mesh,
    frames: &[Frame],
    angles: &[f32],
    r: f32,
    color: [f32; 4],
    inward: bool,
) {
    let base = mesh.vertices.len() as u32;
    let ring = angles.len() as u32;
    for f in frames {
        for &phi in angles {
            let n = f.radial(phi);
            mesh.vertex(f.point(r, phi), if inward { -n } else { n }, color);
        }
    }
    for i in 0..frames.len().saturating_sub(1) as u32 {
        for j in 0..ring - 1 {
            let (a, b) = (base + i * ring + j, base + i * ring + j + 1);
            let (c, d) = (a + ring, b + ring);
            if inward {
                mesh.indices.extend_from_slice(&[a, c, b, b, c, d]);
            } else {
                mesh.indices.extend_from_slice(&[a, b, c, b, d, c]);
            }
        }
    }
}

/// The two faces of the quarter cut: the wall from r_in to r_out towards +z
/// (facing up) and towards the top (facing +z).
fn cut_faces(mesh: &mut Mesh, frames: &[Frame], r_in: f32, r_out: f32, color: [f32; 4]) {
    for w in frames.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let towards_z = |f: &Frame, r: f32| f.centre + r * Vec3::Z;
        mesh.quad(
            [
                towards_z(a, r_in),
                towards_z(a, r_out),
                towards_z(b, r_out),
                towards_z(b, r_in),
            ],
            a.up,
            color,
        );
        let towards_top = |f: &Frame, r: f32| f.centre + r * f.up;
        mesh.quad(
            [
                towards_top(a, r_in),
                towards_top(b, r_in),
                towards_top(b, r_out),
                towards_top(a, r_out),
            ],
            Vec3::Z,
            color,
        );
    }
}

/// A ring (or the cutaway's part of one) between radii in the section plane of `frame`, facing
/// along ±axis.
fn annulus(
    mesh: &mut Mesh,
    frame: &Frame,
    angles: &[f32],
    (r1, r2): (f32, f32),
    facing: f32,
    color: [f32; 4],
) {
    if r2 - r1 <= 0.0 {
        return;
    }
    let normal = facing * frame.axis;
    for w in angles.windows(2) {
        let corners = [
            frame.point(r1, w[0]),
            frame.point(r2, w[0]),
            frame.point(r2, w[1]),
            frame.point(r1, w[1]),
        ];
        if facing > 0.0 {
            mesh.quad(corners, normal, color);
        } else {
            let [a, b, c, d] = corners;
            mesh.quad([a, d, c, b], normal, color);
        }
    }
}

/// The load: a shell in the bore (nose to the muzzle), or, on a solid beam, a
/// block riding on top.
fn projectile(mesh: &mut Mesh, scene: &Scene, s_m: f64) {
    let color = linear(colors::PROJECTILE);
    let segment = scene.geometry.segment_at(s_m);
    let (y, theta) = scene.snapshot.at(s_m);
    let frame = Frame::at(s_m, y, theta, scene.exaggeration);
    let bore = 0.5 * segment.inner_diameter_m as f32;
    if bore > 0.0 {
        let r = 0.9 * bore;
        let (body, nose) = (2.2 * r, 1.6 * r);
        // (x along the axis from the load point, radius): a cylinder and an
        // ogive-like nose towards the muzzle.
        let profile = [
            (-0.5 * body, r),
            (0.5 * body, r),
            (0.5 * body + 0.5 * nose, 0.7 * r),
            (0.5 * body + 0.85 * nose, 0.3 * r),
            (0.5 * body + nose, 0.0),
        ];
        let n = 24;
        for w in profile.windows(2) {
            let ((x1, r1), (x2, r2)) = (w[0], w[1]);
            let first = mesh.vertices.len() as u32;
            for i in 0..=n {
                let phi = 2.0 * PI * i as f32 / n as f32;
                // Normal of a surface of revolution: Δx·radial − Δr·axis.
                let normal = frame.radial(phi) * (x2 - x1) - frame.axis * (r2 - r1);
                let on = |x: f32, radius: f32| {
                    frame.centre + x * frame.axis + radius * frame.radial(phi)
                };
                mesh.vertex(on(x1, r1), normal, color);
                mesh.vertex(on(x2, r2), normal, color);
            }
            for i in 0..n as u32 {
                let (a, b, c, d) = (
                    first + 2 * i,
                    first + 2 * i + 1,
                    first + 2 * i + 2,
                    first + 2 * i + 3,
                );
                mesh.indices.extend_from_slice(&[a, c, b, b, c, d]);
            }
        }
        // The base, a disc facing back along the bore.
        let centre = mesh.vertex(frame.centre - 0.5 * body * frame.axis, -frame.axis, color);
        let rim = mesh.vertices.len() as u32;
        for i in 0..=n {
            let phi = 2.0 * PI * i as f32 / n as f32;
            mesh.vertex(
                frame.centre - 0.5 * body * frame.axis + r * frame.radial(phi),
                -frame.axis,
                color,
            );
        }
        for i in 0..n as u32 {
            mesh.indices
                .extend_from_slice(&[centre, rim + i + 1, rim + i]);
        }
    } else {
        let r_out = 0.5 * segment.outer_diameter_m as f32;
        let half = Vec3::new(1.2 * r_out, 0.6 * r_out, 0.9 * r_out);
        mesh.cuboid(frame.centre + frame.up * (r_out + half.y), half, color);
    }
}

/// Half the size of the wall drawn at a clamped end of outer radius
/// `end_radius_m`, on a beam whose largest diameter is `max_diameter_m`.
pub fn clamped_wall_half_size(max_diameter_m: f32, end_radius_m: f32) -> Vec3 {
    let d = max_diameter_m;
    let half_height = 1.5 * end_radius_m.max(0.35 * d);
    Vec3::new(0.12 * d, half_height, half_height)
}

/// A wall for a clamped end, a wedge for a pinned one, guides for a sliding
/// one; nothing for a free end.
fn supports(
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
            EndSupport::Pinned => {
                // A wedge under the end, apex at the bottom of the section.
                let apex = Vec3::new(end.x, -r, 0.0);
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
