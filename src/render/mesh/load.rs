//! The load as drawn: a projectile in the bore or a block on a solid beam,
//! the band of its contact patch, a sprung body on its coils.

use std::f32::consts::PI;

use glam::Vec3;

use super::{Frame, Mesh, Profile, linear, riding, surface, with_corners};
use crate::palette as colors;
use crate::render::scene::Scene;

/// A sprung mass over the load at s: a block on a spring (a stack of
/// coils, wide and narrow in turn) standing on the beam's top, the block
/// raised or lowered by its own displacement z (exaggerated as the beam's
/// deflection is), so that the spring stretches and squeezes as it works.
pub(super) fn sprung_body(mesh: &mut Mesh, scene: &Scene, s_m: f64, z_m: f64) {
    let color = linear(colors::PROJECTILE);
    let coil = linear(colors::SUPPORT);
    let segment = scene.geometry.segment_at(s_m);
    let (bore, r) = riding(segment);
    let (y, _) = scene.snapshot.at(s_m);
    let base = Frame::at(s_m, y, 0.0, scene.exaggeration);
    let lifted = Frame::at(s_m, z_m, 0.0, scene.exaggeration);
    // The top of the beam (or of the load's box on a solid beam), and the
    // block's underside 2.5 r above where it started.
    let rest = if bore.is_some() { r } else { 2.2 * r };
    let floor = base.centre + base.up * rest;
    let ceiling = lifted.centre + lifted.up * (rest + 2.5 * r);
    let height = (ceiling - floor).dot(base.up).max(0.3 * r);
    let coils = 7;
    for i in 0..coils {
        let wide = if i % 2 == 0 { 0.7 } else { 0.45 };
        let centre = floor + base.up * (height * (i as f32 + 0.5) / coils as f32);
        let half = Vec3::new(wide * r, 0.35 * height / coils as f32, wide * r);
        mesh.cuboid(centre, half, coil);
    }
    let half = Vec3::new(1.6 * r, 0.8 * r, 1.1 * r);
    mesh.cuboid(floor + base.up * (height + half.y), half, color);
}

/// Where a load bears over a length: a sleeve just inside the bore (or
/// just outside a solid beam) over the part of the patch on the beam, in
/// a lighter shade of the load's colour.
pub(super) fn contact_band(mesh: &mut Mesh, scene: &Scene, s_m: f64, angles: &[f32]) {
    // A lighter shade of the load's colour, so that the shell stands out.
    let [r, g, b] = colors::PROJECTILE;
    let color = linear([r, g.saturating_add(90), b.saturating_add(90)]);
    let length = scene.geometry.length_m();
    let half = 0.5 * scene.contact_length_m;
    let (lo, hi) = ((s_m - half).max(0.0), (s_m + half).min(length));
    if !(hi > lo) {
        return;
    }
    // Piece by piece, each within one segment (its own outline).
    let mut cuts: Vec<f64> = vec![lo, hi];
    cuts.extend(
        scene
            .geometry
            .segments
            .iter()
            .map(|g| g.x_start_m)
            .filter(|&x| x > lo && x < hi),
    );
    cuts.sort_by(f64::total_cmp);
    for w in cuts.windows(2) {
        let segment = scene.geometry.segment_at(0.5 * (w[0] + w[1]));
        let (outer, inner) = Profile::of(segment);
        let (sleeve, inward) = match inner {
            Some(bore) => (bore.scaled(0.97), true),
            None => (outer.scaled(1.02), false),
        };
        let steps = 12;
        let frames: Vec<Frame> = (0..=steps)
            .map(|k| {
                let x = w[0] + (w[1] - w[0]) * k as f64 / steps as f64;
                let (y, theta) = scene.snapshot.at(x);
                Frame::at(x, y, theta, scene.exaggeration)
            })
            .collect();
        let ring = with_corners(angles, [sleeve]);
        surface(mesh, &frames, &ring, sleeve, color, inward);
    }
}

/// The load: a shell in the bore (nose to the muzzle), or, on a solid beam, a
/// block riding on top.
pub(super) fn projectile(mesh: &mut Mesh, scene: &Scene, s_m: f64) {
    let color = linear(colors::PROJECTILE);
    let segment = scene.geometry.segment_at(s_m);
    let (y, theta) = scene.snapshot.at(s_m);
    let frame = Frame::at(s_m, y, theta, scene.exaggeration);
    let (bore, top) = riding(segment);
    if let Some(bore) = bore {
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
        let half = Vec3::new(1.2 * top, 0.6 * top, 0.9 * top);
        mesh.cuboid(frame.centre + frame.up * (top + half.y), half, color);
    }
}
