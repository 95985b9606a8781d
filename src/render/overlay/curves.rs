//! The plot's curves: each in its style (solid, dashed, dotted, dash-dot,
//! faint), the result shown on top, a dot at each one's end, the cursor.

use egui::epaint::{CircleShape, PathStroke};
use egui::{Color32, Pos2, Shape, Stroke, pos2};

use super::{FAINT, INK, PlotLayout, color};
use crate::render::scene::{CurveStyle, Plot, PlotCurve};

pub(super) fn stroke_of(style: CurveStyle, c: [u8; 3]) -> Stroke {
    match style {
        CurveStyle::Solid => Stroke::new(2.4, color(c)),
        CurveStyle::Dashed | CurveStyle::Dotted | CurveStyle::DashDot => Stroke::new(1.6, color(c)),
        CurveStyle::Faint => Stroke::new(1.6, FAINT),
    }
}

/// `points` as `style` draws them: a line, dashes, dots, or dash and dot.
pub(super) fn styled_line(
    out: &mut Vec<Shape>,
    points: &[Pos2],
    style: CurveStyle,
    stroke: Stroke,
) {
    match style {
        CurveStyle::Solid => out.push(Shape::line(points.to_vec(), PathStroke::from(stroke))),
        CurveStyle::Dashed => out.extend(Shape::dashed_line(points, stroke, 7.0, 4.0)),
        CurveStyle::Dotted => out.extend(Shape::dotted_line(points, stroke.color, 4.0, 1.1)),
        // Dash, gap, dot, gap: a long and a short dash alternating.
        CurveStyle::DashDot => out.extend(Shape::dashed_line_with_offset(
            points,
            stroke,
            &[9.0, 2.0],
            &[3.0, 3.0],
            0.0,
        )),
        CurveStyle::Faint => out.extend(Shape::dashed_line(points, stroke, 4.0, 4.0)),
    }
}

/// The curves (the previous run under the comparisons, the result shown on
/// top), a dot at each one's end, the cursor and the marks.
pub(super) fn plot_curves(out: &mut Vec<Shape>, plot: &Plot, p: &PlotLayout) {
    let mut order: Vec<&PlotCurve> = plot.curves.iter().collect();
    order.sort_by_key(|c| match c.style {
        CurveStyle::Faint => 0,
        CurveStyle::Dashed | CurveStyle::Dotted | CurveStyle::DashDot => 1,
        CurveStyle::Solid => 2,
    });
    for c in &order {
        let points: Vec<Pos2> = c
            .points
            .iter()
            .filter(|(_, y)| y.is_finite())
            .map(|&(x, y)| p.to_screen(x, y))
            .collect();
        if points.len() < 2 {
            continue;
        }
        let stroke = stroke_of(c.style, c.color);
        styled_line(out, &points, c.style, stroke);
        if let Some(&last) = points.last() {
            let radius = if c.style == CurveStyle::Solid {
                3.5
            } else {
                2.5
            };
            out.push(Shape::Circle(CircleShape::filled(
                last,
                radius,
                stroke.color,
            )));
        }
    }
    if let Some(x) = plot.cursor_x {
        let x_now = p.to_screen(x, 0.0).x;
        if x_now.is_finite() && x_now >= p.rect.left() && x_now <= p.rect.right() {
            out.extend(Shape::dashed_line(
                &[pos2(x_now, p.rect.top()), pos2(x_now, p.rect.bottom())],
                Stroke::new(1.0, Color32::from_rgb(120, 126, 138)),
                4.0,
                4.0,
            ));
        }
    }
    for &x in &plot.marks_x {
        let at = p.to_screen(x, 0.0);
        out.push(Shape::Circle(CircleShape::filled(at, 4.0, Color32::WHITE)));
        out.push(Shape::Circle(CircleShape::stroke(
            at,
            4.0,
            Stroke::new(1.5, INK),
        )));
    }
}
