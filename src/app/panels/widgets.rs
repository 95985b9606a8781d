//! The widgets every panel shares: a labelled row that turns red with its
//! field's problem, drag values and sliders.

use std::ops::RangeInclusive;

use egui::{Color32, RichText, SliderClamping, Stroke, Ui};

use crate::app::editor::ScenarioEditor;
use crate::scenario::NumberField;

/// The colour of a problem.
pub const ERROR: Color32 = Color32::from_rgb(200, 30, 30);

/// Label (with its tooltip) and widget in a grid row, a red frame and the
/// reason under it when the field has a problem. Returns whether it changed.
pub(super) fn row(
    ui: &mut Ui,
    editor: &ScenarioEditor,
    path: &str,
    label: &str,
    help: &str,
    add: impl FnOnce(&mut Ui) -> egui::Response,
) -> bool {
    let label = ui.label(label).on_hover_text(help);
    let response = add(ui).labelled_by(label.id).on_hover_text(help);
    let changed = response.changed();
    ui.end_row();
    if let Some(e) = editor.error(path) {
        ui.painter().rect_stroke(
            response.rect.expand(2.0),
            2.0,
            Stroke::new(1.5, ERROR),
            egui::StrokeKind::Outside,
        );
        ui.label("");
        ui.label(RichText::new(&e.reason).color(ERROR).small());
        ui.end_row();
    }
    changed
}

/// A number of the scenario in a grid row: its label, help and unit from
/// the registry of fields, its problem by its own path.
pub fn field_row(
    ui: &mut Ui,
    editor: &ScenarioEditor,
    field: NumberField,
    add: impl FnOnce(&mut Ui) -> egui::Response,
) -> bool {
    let spec = field.spec();
    let help = if spec.unit.is_empty() {
        spec.help.to_string()
    } else {
        format!("{} ({})", spec.help, spec.unit)
    };
    row(ui, editor, &field.path(), spec.label, &help, add)
}

pub(super) fn drag(
    value: &mut f64,
    speed: f64,
    suffix: &str,
) -> impl FnOnce(&mut Ui) -> egui::Response {
    let suffix = suffix.to_string();
    move |ui| {
        ui.add(
            egui::DragValue::new(value)
                .speed(speed)
                .suffix(suffix)
                .max_decimals(6),
        )
    }
}

pub(super) fn slider(
    value: &mut f64,
    range: RangeInclusive<f64>,
    log: bool,
    suffix: &str,
) -> impl FnOnce(&mut Ui) -> egui::Response {
    let suffix = suffix.to_string();
    move |ui| {
        ui.add(
            egui::Slider::new(value, range)
                .logarithmic(log)
                .clamping(SliderClamping::Never)
                .suffix(suffix),
        )
    }
}
