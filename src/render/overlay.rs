//! The 2D layer over the 3D view: the muzzle plot (axes, ticks, labels with
//! units, a legend, the curves) and the captions, as epaint shapes that
//! egui-wgpu draws with wgpu. egui does the text layout; nothing here
//! depends on a window.

use egui::epaint::{CircleShape, PathStroke};
use egui::{Align2, Color32, FontId, Pos2, Rect, Shape, Stroke, Vec2, pos2, vec2};

use glam::Vec3;

use super::camera::{OrbitCamera, ViewShape};
use super::scene::{PlotCurve, Scene};

/// Where the parts of a frame are, in points (pixels / pixels_per_point).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameLayout {
    pub size_points: Vec2,
    pub pixels_per_point: f32,
    /// The 3D view.
    pub viewport: Rect,
    pub plot: PlotLayout,
}

impl FrameLayout {
    /// The 3D view on top, the plot below, sized for a frame of `size_px`.
    pub fn new(size_px: [u32; 2], pixels_per_point: f32) -> FrameLayout {
        let size = vec2(size_px[0] as f32, size_px[1] as f32) / pixels_per_point;
        let split = 0.60 * size.y;
        let viewport = Rect::from_min_size(Pos2::ZERO, vec2(size.x, split));
        let margin_left = 78.0;
        let plot = Rect::from_min_max(
            pos2(margin_left, split + 18.0),
            pos2(size.x - 24.0, size.y - 46.0),
        );
        FrameLayout {
            size_points: size,
            pixels_per_point,
            viewport,
            plot: PlotLayout {
                rect: plot,
                time_ms: (0.0, 1.0),
                deflection: (-1.0, 1.0),
                unit: "µm",
                unit_per_m: 1e6,
            },
        }
    }

    /// Pixels from points.
    pub fn to_pixels(&self, p: Pos2) -> [f32; 2] {
        [p.x * self.pixels_per_point, p.y * self.pixels_per_point]
    }

    /// Where a world point lands in the 3D view (points), if in front of the camera.
    /// The 3D view's shape, for framing a camera.
    pub fn view_shape(&self) -> ViewShape {
        ViewShape {
            width_points: self.viewport.width(),
            height_points: self.viewport.height(),
        }
    }

    pub fn project(&self, camera: &OrbitCamera, world: Vec3) -> Option<Pos2> {
        let vp = self.viewport;
        let clip = camera.clip_from_world(vp.width() / vp.height()) * world.extend(1.0);
        (clip.w > 0.0).then(|| {
            let ndc = clip.truncate() / clip.w;
            pos2(
                vp.left() + 0.5 * (ndc.x + 1.0) * vp.width(),
                vp.top() + 0.5 * (1.0 - ndc.y) * vp.height(),
            )
        })
    }
}

/// The x along the beam under a point of the 3D view (points), if the point
/// lies on the deflected beam as drawn: within the tube's projected radius
/// of its centreline, and `slack_points` more.
pub fn beam_x_at(
    scene: &Scene,
    layout: &FrameLayout,
    point: Pos2,
    slack_points: f32,
) -> Option<f64> {
    if !layout.viewport.contains(point) {
        return None;
    }
    let length = scene.geometry.length_m();
    let stations = 400;
    let mut best: Option<(f32, f64)> = None;
    for k in 0..=stations {
        let x = length * k as f64 / stations as f64;
        let (y, _) = scene.snapshot.at(x);
        let drop = (scene.exaggeration * y) as f32;
        let radius = 0.5 * scene.geometry.segment_at(x).outer_diameter_m as f32;
        let centre = Vec3::new(x as f32, -drop, 0.0);
        let (Some(c), Some(top)) = (
            layout.project(&scene.camera, centre),
            layout.project(&scene.camera, centre + Vec3::new(0.0, radius, 0.0)),
        ) else {
            continue;
        };
        let reach = (top - c).length() + slack_points;
        let distance = (point - c).length();
        if distance <= reach && best.is_none_or(|(d, _)| distance < d) {
            best = Some((distance, x));
        }
    }
    best.map(|(_, x)| x)
}

/// The plot's frame and ranges.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlotLayout {
    pub rect: Rect,
    pub time_ms: (f64, f64),
    /// The deflection axis, in `unit`.
    pub deflection: (f64, f64),
    /// µm for a barrel's deflections, mm from 1 mm up (a bridge's).
    pub unit: &'static str,
    pub unit_per_m: f64,
}

impl PlotLayout {
    /// Ranges that hold every curve (and 0), padded, on nice ticks.
    pub fn fit(rect: Rect, scene: &Scene) -> PlotLayout {
        let end_ms = (scene.plot_end_s * 1e3).max(1e-6);
        let (mut lo, mut hi) = scene.plot_range_m;
        for c in &scene.curves {
            for &(_, y) in &c.points {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
        let (unit, unit_per_m) = if lo.abs().max(hi.abs()) >= 1e-3 {
            ("mm", 1e3)
        } else {
            ("µm", 1e6)
        };
        let (mut lo, mut hi) = (lo * unit_per_m, hi * unit_per_m);
        if hi - lo <= 0.0 {
            (lo, hi) = (-1.0, 1.0);
        }
        let pad = 0.08 * (hi - lo);
        let ticks = nice_ticks(lo - pad, hi + pad, 5);
        let step = if ticks.len() > 1 {
            ticks[1] - ticks[0]
        } else {
            1.0
        };
        let lo = (lo / step).floor() * step;
        let hi = (hi / step).ceil() * step;
        PlotLayout {
            rect,
            time_ms: (0.0, end_ms),
            deflection: (lo.min(hi - step), hi.max(lo + step)),
            unit,
            unit_per_m,
        }
    }

    /// The point of (t, y) in the frame, in points.
    pub fn to_screen(&self, t_s: f64, deflection_m: f64) -> Pos2 {
        let (t0, t1) = self.time_ms;
        let (y0, y1) = self.deflection;
        let u = ((t_s * 1e3 - t0) / (t1 - t0)) as f32;
        let v = ((deflection_m * self.unit_per_m - y0) / (y1 - y0)) as f32;
        pos2(
            self.rect.left() + u * self.rect.width(),
            self.rect.bottom() - v * self.rect.height(),
        )
    }
}

/// Tick values on 1, 2 or 5 × 10ᵏ covering [lo, hi] with about `count` steps.
pub fn nice_ticks(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    if !lo.is_finite() || !hi.is_finite() || hi <= lo {
        return vec![lo];
    }
    let raw = (hi - lo) / count.max(1) as f64;
    let power = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * power)
        .find(|&s| s >= raw)
        .unwrap_or(10.0 * power);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick's label: as many decimals as its step needs.
fn tick_label(value: f64, step: f64) -> String {
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    let text = format!("{value:.decimals$}");
    if text.starts_with('-') && text.trim_start_matches(['-', '0', '.']).is_empty() {
        text[1..].to_string()
    } else {
        text
    }
}

fn color(c: [u8; 3]) -> Color32 {
    Color32::from_rgb(c[0], c[1], c[2])
}

const INK: Color32 = Color32::from_rgb(40, 44, 52);
const GRID: Color32 = Color32::from_rgb(226, 230, 236);

/// The shapes of the 2D layer, and the layout they were drawn to.
pub fn shapes(
    scene: &Scene,
    size_px: [u32; 2],
    pixels_per_point: f32,
    fonts: &egui::Context,
) -> (Vec<Shape>, FrameLayout) {
    let mut layout = FrameLayout::new(size_px, pixels_per_point);
    layout.plot = PlotLayout::fit(layout.plot.rect, scene);
    let mut out = Vec::new();
    let painter_text =
        |out: &mut Vec<Shape>, pos: Pos2, anchor: Align2, text: &str, size: f32, color: Color32| {
            let galley = fonts.fonts_mut(|f| {
                f.layout_no_wrap(text.to_owned(), FontId::proportional(size), color)
            });
            let rect = anchor.anchor_size(pos, galley.size());
            out.push(Shape::galley(rect.min, galley, color));
        };

    // Captions over the 3D view.
    painter_text(
        &mut out,
        pos2(16.0, 12.0),
        Align2::LEFT_TOP,
        &scene.title,
        17.0,
        INK,
    );
    painter_text(
        &mut out,
        pos2(16.0, 36.0),
        Align2::LEFT_TOP,
        &format!(
            "deflection drawn ×{} (exaggerated); y positive along gravity",
            group_thousands(scene.exaggeration)
        ),
        13.0,
        Color32::from_rgb(90, 96, 108),
    );

    // The undeformed axis, dashed over the 3D view: the deflection reads against it.
    let length = scene.geometry.length_m() as f32;
    if let (Some(a), Some(b)) = (
        layout.project(&scene.camera, Vec3::ZERO),
        layout.project(&scene.camera, Vec3::new(length, 0.0, 0.0)),
    ) {
        let blue = Color32::from_rgb(60, 90, 150);
        out.extend(Shape::dashed_line(
            &[a, b],
            Stroke::new(1.2, blue),
            8.0,
            5.0,
        ));
        // The label above the line, near its muzzle end, turned with it.
        let galley = fonts.fonts_mut(|f| {
            f.layout_no_wrap("undeformed axis".into(), FontId::proportional(12.0), blue)
        });
        let along = (b - a).normalized();
        let angle = along.y.atan2(along.x);
        // Near the breech end: the projectile is at the muzzle end at exit.
        let anchor = a + (b - a) * 0.16 + along.rot90() * -24.0;
        out.push(Shape::Text(
            egui::epaint::TextShape::new(anchor, galley, blue).with_angle(angle),
        ));
    }

    // The observation points: a pin on top of the deflected tube, its head
    // in the colour of the point's curve, and its x.
    let head_height = 1.2 * scene.geometry.max_outer_diameter_m();
    for probe in &scene.probes {
        let (y, _) = scene.snapshot.at(probe.x_m);
        let radius = 0.5 * scene.geometry.segment_at(probe.x_m).outer_diameter_m;
        let x = probe.x_m as f32;
        let top = (-scene.exaggeration * y + radius) as f32;
        let ends = (
            layout.project(&scene.camera, Vec3::new(x, top, 0.0)),
            layout.project(&scene.camera, Vec3::new(x, top + head_height as f32, 0.0)),
        );
        if let (Some(base), Some(head)) = ends {
            let c = color(probe.color);
            out.push(Shape::line_segment([base, head], Stroke::new(2.0, c)));
            out.push(Shape::Circle(CircleShape::filled(head, 5.0, c)));
            out.push(Shape::Circle(CircleShape::stroke(
                head,
                5.0,
                Stroke::new(1.0, INK),
            )));
            painter_text(
                &mut out,
                head + vec2(0.0, -8.0),
                Align2::CENTER_BOTTOM,
                &probe.label,
                12.0,
                INK,
            );
        }
    }

    // The plot panel.
    let p = layout.plot;
    let panel = Rect::from_min_max(
        pos2(0.0, layout.viewport.bottom()),
        pos2(layout.size_points.x, layout.size_points.y),
    );
    out.push(Shape::rect_filled(panel, 0.0, Color32::WHITE));
    out.push(Shape::line_segment(
        [panel.left_top(), panel.right_top()],
        Stroke::new(1.0, Color32::from_rgb(200, 205, 214)),
    ));
    let x_ticks = nice_ticks(p.time_ms.0, p.time_ms.1, 8);
    let y_ticks = nice_ticks(p.deflection.0, p.deflection.1, 5);
    let x_step = step_of(&x_ticks);
    let y_step = step_of(&y_ticks);
    for &t in &x_ticks {
        let x = p.to_screen(t * 1e-3, 0.0).x;
        out.push(Shape::line_segment(
            [pos2(x, p.rect.top()), pos2(x, p.rect.bottom())],
            Stroke::new(1.0, GRID),
        ));
        out.push(Shape::line_segment(
            [pos2(x, p.rect.bottom()), pos2(x, p.rect.bottom() + 5.0)],
            Stroke::new(1.0, INK),
        ));
        painter_text(
            &mut out,
            pos2(x, p.rect.bottom() + 7.0),
            Align2::CENTER_TOP,
            &tick_label(t, x_step),
            12.0,
            INK,
        );
    }
    for &y in &y_ticks {
        let py = p.to_screen(0.0, y / p.unit_per_m).y;
        out.push(Shape::line_segment(
            [pos2(p.rect.left(), py), pos2(p.rect.right(), py)],
            Stroke::new(1.0, GRID),
        ));
        out.push(Shape::line_segment(
            [pos2(p.rect.left() - 5.0, py), pos2(p.rect.left(), py)],
            Stroke::new(1.0, INK),
        ));
        painter_text(
            &mut out,
            pos2(p.rect.left() - 8.0, py),
            Align2::RIGHT_CENTER,
            &tick_label(y, y_step),
            12.0,
            INK,
        );
    }
    // Zero line, frame.
    if p.deflection.0 < 0.0 && p.deflection.1 > 0.0 {
        let py = p.to_screen(0.0, 0.0).y;
        out.push(Shape::line_segment(
            [pos2(p.rect.left(), py), pos2(p.rect.right(), py)],
            Stroke::new(1.0, Color32::from_rgb(170, 176, 186)),
        ));
    }
    out.push(Shape::rect_stroke(
        p.rect,
        0.0,
        Stroke::new(1.0, INK),
        egui::StrokeKind::Middle,
    ));
    painter_text(
        &mut out,
        pos2(p.rect.center().x, p.rect.bottom() + 24.0),
        Align2::CENTER_TOP,
        "time t (ms)",
        13.0,
        INK,
    );
    // The muzzle's alone, or with (or without) the observation points'.
    let only_muzzle = scene.probes.is_empty()
        || !scene
            .curves
            .iter()
            .any(|c| scene.probes.iter().any(|p| p.label == c.label));
    let y_title = fonts.fonts_mut(|f| {
        f.layout_no_wrap(
            format!(
                "{} ({})",
                if only_muzzle {
                    "muzzle deflection"
                } else {
                    "deflection"
                },
                p.unit
            ),
            FontId::proportional(13.0),
            INK,
        )
    });
    let title_pos = pos2(14.0, p.rect.center().y + 0.5 * y_title.size().x);
    out.push(Shape::Text(
        egui::epaint::TextShape::new(title_pos, y_title, INK)
            .with_angle(-std::f32::consts::FRAC_PI_2),
    ));

    // Curves: ghosts first, the main one on top; a dot at each curve's end.
    let mut order: Vec<&PlotCurve> = scene.curves.iter().collect();
    order.sort_by_key(|c| !c.ghost);
    for c in &order {
        let points: Vec<Pos2> = c.points.iter().map(|&(t, y)| p.to_screen(t, y)).collect();
        if points.len() < 2 {
            continue;
        }
        let stroke = Stroke::new(if c.ghost { 1.6 } else { 2.4 }, color(c.color));
        if c.ghost {
            out.extend(Shape::dashed_line(&points, stroke, 7.0, 4.0));
        } else {
            out.push(Shape::line(points.clone(), PathStroke::from(stroke)));
        }
        if let Some(&last) = points.last() {
            out.push(Shape::Circle(CircleShape::filled(
                last,
                if c.ghost { 2.5 } else { 3.5 },
                color(c.color),
            )));
        }
    }
    // The current time.
    let x_now = p.to_screen(scene.time_s, 0.0).x;
    if x_now.is_finite() && x_now >= p.rect.left() && x_now <= p.rect.right() {
        out.extend(Shape::dashed_line(
            &[pos2(x_now, p.rect.top()), pos2(x_now, p.rect.bottom())],
            Stroke::new(1.0, Color32::from_rgb(120, 126, 138)),
            4.0,
            4.0,
        ));
    }
    // Legend, top left inside the plot, when there is more than one curve.
    if scene.curves.len() > 1 {
        let mut y = p.rect.top() + 12.0;
        for c in &scene.curves {
            let x = p.rect.left() + 12.0;
            let stroke = Stroke::new(if c.ghost { 1.6 } else { 2.4 }, color(c.color));
            if c.ghost {
                out.extend(Shape::dashed_line(
                    &[pos2(x, y), pos2(x + 26.0, y)],
                    stroke,
                    5.0,
                    3.0,
                ));
            } else {
                out.push(Shape::line_segment([pos2(x, y), pos2(x + 26.0, y)], stroke));
            }
            let value = c.points.last().map_or(String::new(), |&(_, d)| {
                format!("  {:.3} {}", d * p.unit_per_m, p.unit)
            });
            // Beside the points' curves, say which are the muzzle's.
            let is_probe = scene.probes.iter().any(|p| p.label == c.label);
            let prefix = if only_muzzle || is_probe {
                ""
            } else {
                "muzzle, "
            };
            painter_text(
                &mut out,
                pos2(x + 32.0, y),
                Align2::LEFT_CENTER,
                &format!("{prefix}{}{value}", c.label),
                12.0,
                INK,
            );
            y += 17.0;
        }
    }
    (out, layout)
}

fn step_of(ticks: &[f64]) -> f64 {
    if ticks.len() > 1 {
        ticks[1] - ticks[0]
    } else {
        1.0
    }
}

/// 15000 → "15 000".
fn group_thousands(x: f64) -> String {
    let digits = format!("{:.0}", x.round());
    let mut out = String::new();
    for (i, ch) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push('\u{2009}');
        }
        out.push(ch);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_ticks_fall_on_one_two_five() {
        assert_eq!(
            nice_ticks(0.0, 40.0, 8),
            vec![0.0, 5.0, 10.0, 15.0, 20.0, 25.0, 30.0, 35.0, 40.0]
        );
        assert_eq!(nice_ticks(-3.0, 14.0, 5), vec![0.0, 5.0, 10.0]);
        assert_eq!(
            nice_ticks(-3.0, 14.0, 9),
            vec![-2.0, 0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0]
        );
        assert_eq!(group_thousands(15000.0), "15\u{2009}000");
        assert_eq!(tick_label(-0.0, 2.0), "0");
        assert_eq!(tick_label(2.5, 0.5), "2.5");
    }
}
