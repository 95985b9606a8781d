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

mod load;
mod supports;

use super::scene::{AttachmentMark, Scene, SegmentGeometry};
use crate::palette as colors;
use load::{contact_band, projectile, sprung_body};
use supports::{intermediate_supports, supports};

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

/// A section's outline in its plane: a circle of radius r, or a rectangle
/// (half its width along z, half its height along the section's up).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Profile {
    Circle(f32),
    Rectangle { half_width: f32, half_height: f32 },
}

impl Profile {
    /// The outer and the inner (bore, box) outline of a segment; no inner
    /// one for a solid section.
    fn of(segment: &SegmentGeometry) -> (Profile, Option<Profile>) {
        match segment.rectangle {
            Some([[w, h], [wi, hi]]) => (
                Profile::Rectangle {
                    half_width: 0.5 * w as f32,
                    half_height: 0.5 * h as f32,
                },
                (wi > 0.0 && hi > 0.0).then_some(Profile::Rectangle {
                    half_width: 0.5 * wi as f32,
                    half_height: 0.5 * hi as f32,
                }),
            ),
            None => (
                Profile::Circle(0.5 * segment.outer_diameter_m as f32),
                (segment.inner_diameter_m > 0.0)
                    .then_some(Profile::Circle(0.5 * segment.inner_diameter_m as f32)),
            ),
        }
    }

    /// The distance from the centre to the outline at angle φ.
    fn radius(self, phi: f32) -> f32 {
        match self {
            Profile::Circle(r) => r,
            Profile::Rectangle {
                half_width,
                half_height,
            } => {
                let (c, s) = (phi.cos().abs(), phi.sin().abs());
                let to_top = if c > 1e-6 {
                    half_height / c
                } else {
                    f32::INFINITY
                };
                let to_side = if s > 1e-6 {
                    half_width / s
                } else {
                    f32::INFINITY
                };
                to_top.min(to_side)
            }
        }
    }

    /// The outward normal of the outline at angle φ.
    fn normal(self, frame: &Frame, phi: f32) -> Vec3 {
        match self {
            Profile::Circle(_) => frame.radial(phi),
            Profile::Rectangle {
                half_width,
                half_height,
            } => {
                let (c, s) = (phi.cos(), phi.sin());
                let on_top = half_height * s.abs() <= half_width * c.abs();
                if on_top {
                    c.signum() * frame.up
                } else {
                    s.signum() * Vec3::Z
                }
            }
        }
    }

    /// The same outline `k` times its size.
    fn scaled(self, k: f32) -> Profile {
        match self {
            Profile::Circle(r) => Profile::Circle(k * r),
            Profile::Rectangle {
                half_width,
                half_height,
            } => Profile::Rectangle {
                half_width: k * half_width,
                half_height: k * half_height,
            },
        }
    }

    /// The angles of its corners (none for a circle), so that a ring
    /// passes through them.
    fn corners(self) -> Vec<f32> {
        match self {
            Profile::Circle(_) => Vec::new(),
            Profile::Rectangle {
                half_width,
                half_height,
            } => {
                let c = half_width.atan2(half_height);
                vec![c, PI - c, PI + c, 2.0 * PI - c]
            }
        }
    }
}

/// The ring's angles with every corner of `profiles` inside its range.
fn with_corners(angles: &[f32], profiles: impl IntoIterator<Item = Profile>) -> Vec<f32> {
    let (lo, hi) = (angles[0], angles[angles.len() - 1]);
    let mut all: Vec<f32> = angles.to_vec();
    for p in profiles {
        all.extend(p.corners().into_iter().filter(|&c| c > lo && c < hi));
    }
    all.sort_by(f32::total_cmp);
    all.dedup_by(|a, b| (*a - *b).abs() < 1e-5);
    all
}

/// Where a load rides on a segment: the radius of the bore it runs in (a
/// tube's, or the largest circle in a box's hollow), or `None` on a solid
/// section; and the height of the section's top above its axis.
fn riding(segment: &SegmentGeometry) -> (Option<f32>, f32) {
    match Profile::of(segment) {
        (Profile::Circle(r), inner) => (inner.map(|p| p.radius(0.0)), r),
        (Profile::Rectangle { half_height, .. }, inner) => (
            inner.map(|p| match p {
                Profile::Rectangle {
                    half_width,
                    half_height,
                } => half_width.min(half_height),
                Profile::Circle(r) => r,
            }),
            half_height,
        ),
    }
}

/// The scene's triangles: the beam's segments (cut away where asked), its
/// supports and attachments, the load.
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
        let (outer, inner) = Profile::of(segment);
        let ring = with_corners(&angles, [outer].into_iter().chain(inner));
        surface(&mut mesh, &frames, &ring, outer, barrel, false);
        if let Some(inner) = inner {
            surface(&mut mesh, &frames, &ring, inner, bore, true);
        }
        if options.cutaway {
            cut_faces(&mut mesh, &frames, inner, outer, section);
        }
    }
    // Steps, and the two ends.
    let stations = &scene.snapshot.stations;
    for pair in geometry.segments.windows(2) {
        let x = pair[1].x_start_m;
        let (y, theta) = scene.snapshot.at(x);
        let frame = Frame::at(x, y, theta, e);
        let ((a_out, a_in), (b_out, b_in)) = (Profile::of(&pair[0]), Profile::of(&pair[1]));
        let ring = with_corners(&angles, [a_out, b_out].into_iter().chain(a_in).chain(b_in));
        // Where the outline shrinks the face looks to the muzzle, where it
        // grows to the breech; per angle, as a box meets a tube.
        face_between(
            &mut mesh,
            &frame,
            &ring,
            [Some(a_out), Some(b_out)],
            1.0,
            barrel,
        );
        // A bore's face is the other way round: the wall ends where it grows.
        face_between(&mut mesh, &frame, &ring, [a_in, b_in], -1.0, section);
    }
    if let (Some(first), Some(last)) = (stations.first(), stations.last()) {
        let (s0, s1) = (
            &geometry.segments[0],
            &geometry.segments[geometry.segments.len() - 1],
        );
        let f0 = Frame::at(first.x_m, first.deflection_m, first.rotation_rad, e);
        let f1 = Frame::at(last.x_m, last.deflection_m, last.rotation_rad, e);
        for (segment, frame, facing) in [(s0, &f0, -1.0), (s1, &f1, 1.0)] {
            let (outer, inner) = Profile::of(segment);
            let ring = with_corners(&angles, [outer].into_iter().chain(inner));
            annulus(&mut mesh, frame, &ring, inner, outer, facing, section);
        }
        supports(&mut mesh, scene, &f0, s0, &f1, s1);
    }
    for mark in &scene.geometry.attachments {
        attachment(&mut mesh, scene, mark, &angles);
    }
    intermediate_supports(&mut mesh, scene);
    if let Some(s) = scene.load_position_m {
        if scene.contact_length_m > 0.0 {
            contact_band(&mut mesh, scene, s, &angles);
        }
        projectile(&mut mesh, scene, s);
        if let Some(z) = scene.sprung_m {
            sprung_body(&mut mesh, scene, s, z);
        }
    }
    for &x in &scene.followers_m {
        if scene.contact_length_m > 0.0 {
            contact_band(&mut mesh, scene, x, &angles);
        }
        projectile(&mut mesh, scene, x);
    }
    mesh
}

/// An attachment: a collar around the beam where it has mass (a ring a
/// little wider than the section, a tenth of the largest diameter long on
/// each side), and a spring down to a ground block where it has stiffness.
fn attachment(mesh: &mut Mesh, scene: &Scene, mark: &AttachmentMark, angles: &[f32]) {
    let length = scene.geometry.length_m();
    let x = mark.x_m.clamp(0.0, length);
    let segment = scene.geometry.segment_at(x);
    let (outer, _) = Profile::of(segment);
    let (_, top) = riding(segment);
    let d = scene.geometry.max_outer_diameter_m();
    if mark.mass {
        let color = linear(colors::SUPPORT);
        let (lo, hi) = ((x - 0.15 * d).max(0.0), (x + 0.15 * d).min(length));
        let ring = with_corners(angles, [outer.scaled(1.25)]);
        let frames: Vec<Frame> = (0..=4)
            .map(|k| {
                let at = lo + (hi - lo) * k as f64 / 4.0;
                let (y, theta) = scene.snapshot.at(at);
                Frame::at(at, y, theta, scene.exaggeration)
            })
            .collect();
        surface(mesh, &frames, &ring, outer.scaled(1.25), color, false);
        for (frame, facing) in [(&frames[0], -1.0), (&frames[frames.len() - 1], 1.0)] {
            annulus(
                mesh,
                frame,
                &ring,
                Some(outer),
                outer.scaled(1.25),
                facing,
                color,
            );
        }
    }
    if mark.spring {
        let coil = linear(colors::SUPPORT);
        let (y, _) = scene.snapshot.at(x);
        let frame = Frame::at(x, y, 0.0, scene.exaggeration);
        let r = top;
        let base = frame.centre - frame.up * r;
        let height = 2.5 * r.max(0.15 * d as f32);
        let coils = 7;
        for i in 0..coils {
            let wide = if i % 2 == 0 { 0.6 } else { 0.35 };
            let centre = base - frame.up * (height * (i as f32 + 0.5) / coils as f32);
            mesh.cuboid(
                centre,
                Vec3::new(wide * r, 0.35 * height / coils as f32, wide * r),
                coil,
            );
        }
        let ground = Vec3::new(x as f32, base.y - height - 0.1 * r, 0.0);
        mesh.cuboid(ground, Vec3::new(1.2 * r, 0.1 * r, 1.2 * r), coil);
    }
}

/// The surface of an outline swept through the frames (outward normals, or
/// inward for a bore).
fn surface(
    mesh: &mut Mesh,
    frames: &[Frame],
    angles: &[f32],
    profile: Profile,
    color: [f32; 4],
    inward: bool,
) {
    let base = mesh.vertices.len() as u32;
    let ring = angles.len() as u32;
    for f in frames {
        for &phi in angles {
            let n = profile.normal(f, phi);
            mesh.vertex(
                f.point(profile.radius(phi), phi),
                if inward { -n } else { n },
                color,
            );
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

/// The two faces of the quarter cut: the wall from the inner outline to the
/// outer towards +z (facing up) and towards the top (facing +z).
fn cut_faces(
    mesh: &mut Mesh,
    frames: &[Frame],
    inner: Option<Profile>,
    outer: Profile,
    color: [f32; 4],
) {
    let at = |p: Option<Profile>, phi: f32| p.map_or(0.0, |p| p.radius(phi));
    let (z_in, z_out) = (at(inner, 0.5 * PI), outer.radius(0.5 * PI));
    let (up_in, up_out) = (at(inner, 0.0), outer.radius(0.0));
    for w in frames.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        let towards_z = |f: &Frame, r: f32| f.centre + r * Vec3::Z;
        mesh.quad(
            [
                towards_z(a, z_in),
                towards_z(a, z_out),
                towards_z(b, z_out),
                towards_z(b, z_in),
            ],
            a.up,
            color,
        );
        let towards_top = |f: &Frame, r: f32| f.centre + r * f.up;
        mesh.quad(
            [
                towards_top(a, up_in),
                towards_top(b, up_in),
                towards_top(b, up_out),
                towards_top(a, up_out),
            ],
            Vec3::Z,
            color,
        );
    }
}

/// The face at a step between two outlines (either may be none: a solid
/// section): a ring from the smaller to the larger at each angle, looking
/// to the muzzle where the outline shrinks and to the breech where it grows
/// (`sense` −1 for a bore, whose wall faces the other way).
fn face_between(
    mesh: &mut Mesh,
    frame: &Frame,
    angles: &[f32],
    [before, after]: [Option<Profile>; 2],
    sense: f32,
    color: [f32; 4],
) {
    let r = |p: Option<Profile>, phi: f32| p.map_or(0.0, |p| p.radius(phi));
    for w in angles.windows(2) {
        let mid = 0.5 * (w[0] + w[1]);
        let (rb, ra) = (r(before, mid), r(after, mid));
        if (rb - ra).abs() <= 0.0 {
            continue;
        }
        let facing = sense * if ra < rb { 1.0 } else { -1.0 };
        let (small, large) = if ra < rb {
            (after, before)
        } else {
            (before, after)
        };
        ring_piece(mesh, frame, w, small, large, facing, color);
    }
}

/// A ring (or the cutaway's part of one) between two outlines in the
/// section plane of `frame`, facing along ±axis.
fn annulus(
    mesh: &mut Mesh,
    frame: &Frame,
    angles: &[f32],
    inner: Option<Profile>,
    outer: Profile,
    facing: f32,
    color: [f32; 4],
) {
    for w in angles.windows(2) {
        ring_piece(mesh, frame, w, inner, Some(outer), facing, color);
    }
}

/// One quad of a ring between angles w[0] and w[1].
fn ring_piece(
    mesh: &mut Mesh,
    frame: &Frame,
    w: &[f32],
    inner: Option<Profile>,
    outer: Option<Profile>,
    facing: f32,
    color: [f32; 4],
) {
    let r = |p: Option<Profile>, phi: f32| p.map_or(0.0, |p| p.radius(phi));
    let normal = facing * frame.axis;
    let corners = [
        frame.point(r(inner, w[0]), w[0]),
        frame.point(r(outer, w[0]), w[0]),
        frame.point(r(outer, w[1]), w[1]),
        frame.point(r(inner, w[1]), w[1]),
    ];
    if facing > 0.0 {
        mesh.quad(corners, normal, color);
    } else {
        let [a, b, c, d] = corners;
        mesh.quad([a, d, c, b], normal, color);
    }
}
