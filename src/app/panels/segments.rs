//! The segments table (edit, add, remove, reorder) and a side-view sketch.

use egui::{Color32, Sense, Stroke, Ui, vec2};

use super::widgets::{ERROR, parse_number, problem};
use crate::app::editor::ScenarioEditor;
use crate::model::{Section, Segment};
use crate::scenario::{NumberField, Scenario, SegmentKey};

pub(super) fn segments_table(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let mut remove = None;
    let mut swap = None;
    let count = editor.draft.beam.segments.len();
    egui::Grid::new("segments")
        .num_columns(5)
        .striped(true)
        .show(ui, |ui| {
            ui.label("#");
            // A tube's diameters head their columns where a tube is in the
            // table; with none, the column says what the rows hold.
            let tubes = editor
                .draft
                .beam
                .segments
                .iter()
                .any(|s| s.section == Section::Tube);
            for key in SegmentKey::GEOMETRY {
                let spec = key.spec();
                match key {
                    SegmentKey::Length => {}
                    SegmentKey::InnerDiameter if !tubes => {
                        ui.label("section").on_hover_text(
                            "Each segment's section; its numbers on the row below (the … menu changes it)",
                        );
                        continue;
                    }
                    _ if !tubes => {
                        ui.label("");
                        continue;
                    }
                    _ => {}
                }
                ui.label(spec.label)
                    .on_hover_text(format!("{} ({})", spec.help, spec.unit));
            }
            ui.label("");
            ui.end_row();
            for i in 0..count {
                let n = i + 1;
                ui.label(format!("{n}"));
                let mut any = false;
                for key in SegmentKey::GEOMETRY {
                    let spec = key.spec();
                    let help = format!("{} ({})", spec.help, spec.unit);
                    let path = NumberField::Segment(i, key).path();
                    let s = &mut editor.draft.beam.segments[i];
                    // Another section than a tube is shown, not edited
                    // here (its file, or a study, sets its numbers).
                    if key != SegmentKey::Length && s.section != Section::Tube {
                        if key == SegmentKey::InnerDiameter {
                            ui.label(section_words(s.section)).on_hover_text(
                                "Its numbers are on the row below; the … menu changes the section",
                            );
                        } else {
                            ui.label("");
                        }
                        continue;
                    }
                    let value = match key {
                        SegmentKey::Length => &mut s.length_m,
                        SegmentKey::InnerDiameter => &mut s.inner_diameter_m,
                        _ => &mut s.outer_diameter_m,
                    };
                    let response = ui
                        .add(
                            egui::DragValue::new(value)
                                .speed(0.002)
                                .suffix(" m")
                                .custom_formatter(|v, _| crate::text::number_to(v, 4))
                                .custom_parser(parse_number),
                        )
                        .on_hover_text(help);
                    // The accessible name of the cell: "segment 2 length".
                    let name = format!("segment {n} {}", spec.key.replace('_', " "));
                    response.widget_info(|| {
                        egui::WidgetInfo::labeled(egui::Role::SpinButton, true, &name)
                    });
                    any |= response.changed();
                    if editor.error(&path).is_some() {
                        ui.painter().rect_stroke(
                            response.rect.expand(2.0),
                            2.0,
                            Stroke::new(1.5, ERROR),
                            egui::StrokeKind::Outside,
                        );
                    }
                }
                ui.horizontal(|ui| {
                    // Moving is rarer than removing: behind a small menu.
                    ui.menu_button("…", |ui| {
                        if ui
                            .add_enabled(i > 0, egui::Button::new("Move towards x = 0"))
                            .clicked()
                        {
                            swap = Some((i - 1, i));
                            ui.close();
                        }
                        if ui
                            .add_enabled(i + 1 < count, egui::Button::new("Move towards x = L"))
                            .clicked()
                        {
                            swap = Some((i, i + 1));
                            ui.close();
                        }
                        ui.separator();
                        let segment = &mut editor.draft.beam.segments[i];
                        for (name, shape) in section_choices(segment) {
                            if ui
                                .add_enabled(
                                    section_kind(segment.section) != name,
                                    egui::Button::new(format!("Section: {name}")),
                                )
                                .clicked()
                            {
                                segment.section = shape;
                                any = true;
                                ui.close();
                            }
                        }
                    })
                    .response
                    .on_hover_text("Move this segment, or change its section");
                    if ui
                        .small_button("×")
                        .on_hover_text("Remove this segment")
                        .clicked()
                    {
                        remove = Some(i);
                    }
                });
                ui.end_row();
                // A rectangle's or a handbook section's numbers, on a row
                // of their own.
                let shape_keys: &[SegmentKey] = match editor.draft.beam.segments[i].section {
                    Section::Tube => &[],
                    // A solid rectangle has no wall to edit (the menu makes
                    // it a box).
                    Section::Rectangle { wall_m, .. } if wall_m > 0.0 => {
                        &[SegmentKey::Width, SegmentKey::Height, SegmentKey::Wall]
                    }
                    Section::Rectangle { .. } => &[SegmentKey::Width, SegmentKey::Height],
                    Section::Properties { .. } => &[SegmentKey::Area, SegmentKey::SecondMoment],
                };
                if !shape_keys.is_empty() {
                    ui.label("");
                    for &key in shape_keys {
                        let spec = key.spec();
                        let segment = &mut editor.draft.beam.segments[i];
                        let mut value = key.get(segment);
                        let speed = 1e-3 * value.abs().max(1e-6);
                        let response = ui
                            .add(
                                egui::DragValue::new(&mut value)
                                    .speed(speed)
                                    .prefix(format!("{} ", spec.symbol))
                                    .suffix(format!(" {}", spec.unit))
                                    .custom_formatter(|v, _| crate::text::number_to(v, 4))
                                    .custom_parser(parse_number),
                            )
                            .on_hover_text(format!("{} ({})", spec.help, spec.unit));
                        let name = format!("segment {n} {}", spec.key.replace('_', " "));
                        response.widget_info(|| {
                            egui::WidgetInfo::labeled(egui::Role::SpinButton, true, &name)
                        });
                        if response.changed() {
                            key.set(segment, value);
                            any = true;
                        }
                    }
                    ui.end_row();
                }
                for key in SegmentKey::GEOMETRY.into_iter().chain(SegmentKey::SHAPE) {
                    if let Some(e) = editor.error(&NumberField::Segment(i, key).path()) {
                        // Under the field it is about: its column in the row
                        // of the geometry, or in the row of the section's
                        // numbers (after the number's column).
                        let column = SegmentKey::GEOMETRY
                            .iter()
                            .chain(shape_keys)
                            .position(|&k| k == key)
                            .map_or(0, |p| {
                                if p < SegmentKey::GEOMETRY.len() {
                                    p
                                } else {
                                    p - SegmentKey::GEOMETRY.len()
                                }
                            });
                        for _ in 0..=column {
                            ui.label("");
                        }
                        problem(ui, &format!("{}: {}", key.spec().label, e.reason));
                        ui.end_row();
                    }
                }
                changed |= any;
            }
        });
    let segments = &mut editor.draft.beam.segments;
    if let Some((a, b)) = swap {
        segments.swap(a, b);
        changed = true;
    }
    if let Some(i) = remove {
        segments.remove(i);
        changed = true;
    }
    if ui
        .button("+ Add a segment")
        .on_hover_text("A copy of the last segment, at x = L")
        .clicked()
    {
        let next = segments.last().copied().unwrap_or(Segment {
            length_m: 0.5,
            inner_diameter_m: 0.1,
            outer_diameter_m: 0.2,
            section: crate::model::Section::Tube,
            material: editor.draft.material,
        });
        segments.push(next);
        changed = true;
    }
    changed
}

/// A side view of the draft: each segment's outer and bore outline, to scale
/// in diameter (lengths scaled to the width).
pub(super) fn sketch(ui: &mut Ui, scenario: &Scenario) {
    let width = ui.available_width().min(300.0);
    let (rect, _) = ui.allocate_exact_size(vec2(width, 60.0), Sense::hover());
    let segments = &scenario.beam.segments;
    let length: f64 = segments.iter().map(|s| s.length_m).sum();
    let diameter = segments
        .iter()
        .map(|s| drawn_depths_m(s).0)
        .fold(0.0, f64::max);
    if !(length > 0.0 && diameter > 0.0) {
        return;
    }
    let painter = ui.painter_at(rect);
    let sx = rect.width() as f64 / length;
    let sy = (rect.height() as f64 - 6.0) / diameter;
    let mid = rect.center().y;
    let mut x = 0.0;
    for s in segments {
        let x0 = rect.left() + (x * sx) as f32;
        let x1 = rect.left() + ((x + s.length_m) * sx) as f32;
        x += s.length_m.max(0.0);
        let (outer, inner) = drawn_depths_m(s);
        if !(s.length_m > 0.0 && outer > 0.0) {
            continue;
        }
        let ro = (0.5 * outer * sy) as f32;
        // A thin wall (a box girder's 25 mm of 1.2 m) drawn at least 3 px,
        // so that it reads as a wall.
        let ri = if inner > 0.0 {
            ((0.5 * inner * sy) as f32).min(ro - 3.0).max(0.0)
        } else {
            0.0
        };
        painter.rect_filled(
            egui::Rect::from_min_max(egui::pos2(x0, mid - ro), egui::pos2(x1, mid + ro)),
            0.0,
            Color32::from_rgb(150, 158, 170),
        );
        if ri > 0.0 {
            painter.rect_filled(
                egui::Rect::from_min_max(egui::pos2(x0, mid - ri), egui::pos2(x1, mid + ri)),
                0.0,
                Color32::from_rgb(235, 238, 242),
            );
        }
    }
}

/// A segment's depth and its hollow's, as the sketch draws them (m): a
/// rectangle by its height and a box's inner height, a tube by its
/// diameters, a handbook section by its drawn tube or, without one, the
/// solid round of its area.
fn drawn_depths_m(s: &Segment) -> (f64, f64) {
    match s.section {
        Section::Rectangle {
            height_m, wall_m, ..
        } => (
            height_m,
            (height_m - 2.0 * wall_m).max(0.0) * f64::from(wall_m > 0.0),
        ),
        Section::Properties { area_m2, .. } if !(s.outer_diameter_m > 0.0) => {
            ((4.0 * area_m2.max(0.0) / std::f64::consts::PI).sqrt(), 0.0)
        }
        _ => (s.outer_diameter_m, s.inner_diameter_m.max(0.0)),
    }
}

/// The sections a segment can be changed to, each started from the
/// segment as it is: a rectangle as wide and deep as the drawn tube, a
/// handbook section of its A and I, a tube of its drawn diameters.
fn section_choices(segment: &Segment) -> [(&'static str, Section); 4] {
    let (area_m2, second_moment_m4) = segment.area_and_second_moment();
    let d = segment.outer_diameter_m;
    let (width_m, height_m) = match segment.section {
        Section::Rectangle {
            width_m, height_m, ..
        } => (width_m, height_m),
        _ => (d, d),
    };
    [
        ("tube", Section::Tube),
        (
            "rectangle",
            Section::Rectangle {
                width_m,
                height_m,
                wall_m: 0.0,
            },
        ),
        (
            "box",
            Section::Rectangle {
                width_m,
                height_m,
                // A tenth of the smaller side: a box to start from.
                wall_m: 0.1 * width_m.min(height_m),
            },
        ),
        (
            "properties",
            Section::Properties {
                area_m2,
                second_moment_m4,
            },
        ),
    ]
}

/// What the section menu calls a section: tube, rectangle, box or
/// properties.
fn section_kind(section: Section) -> &'static str {
    match section {
        Section::Tube => "tube",
        Section::Rectangle { wall_m, .. } if wall_m > 0.0 => "box",
        Section::Rectangle { .. } => "rectangle",
        Section::Properties { .. } => "properties",
    }
}

/// "rectangle 0.2 × 0.4 m", "box 0.2 × 0.4 m, wall 0.02", "A 0.01 m², I 1e-05 m⁴".
fn section_words(section: Section) -> String {
    let n = |x: f64| crate::text::number_to(x, 4);
    match section {
        Section::Tube => "tube".into(),
        Section::Rectangle {
            width_m,
            height_m,
            wall_m,
        } if wall_m > 0.0 => format!("box {} × {} m, wall {}", n(width_m), n(height_m), n(wall_m)),
        Section::Rectangle {
            width_m, height_m, ..
        } => format!("rectangle {} × {} m", n(width_m), n(height_m)),
        Section::Properties {
            area_m2,
            second_moment_m4,
        } => format!("A {} m², I {} m⁴", n(area_m2), n(second_moment_m4)),
    }
}
