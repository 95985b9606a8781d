//! The widgets every panel shares: a labelled row that turns red with its
//! field's problem (the reason wrapped under it, so a long one never widens
//! the panel), and drag values and sliders that show numbers to six
//! significant digits (1e300, not three hundred of them) and read what is
//! typed with or without its unit.

use std::ops::RangeInclusive;

use egui::{Color32, RichText, SliderClamping, Stroke, Ui};

use crate::app::editor::ScenarioEditor;
use crate::scenario::NumberField;
use crate::text;

/// The colour of a problem.
pub const ERROR: Color32 = Color32::from_rgb(230, 60, 60);

/// The widest a problem's text runs before it wraps (points).
const PROBLEM_WIDTH: f32 = 210.0;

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
        problem(ui, &e.reason);
        ui.end_row();
    }
    changed
}

/// A problem's reason, small, red and wrapped.
pub(super) fn problem(ui: &mut Ui, reason: &str) {
    let width = ui.available_width().clamp(120.0, PROBLEM_WIDTH);
    ui.scope(|ui| {
        ui.set_max_width(width);
        ui.add(egui::Label::new(RichText::new(reason).color(ERROR).small()).wrap());
    });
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

/// What is typed into a number field: a number, with or without the unit
/// after it ("210e9", "0.2 m", "7800 kg/m³").
pub fn parse_number(text: &str) -> Option<f64> {
    let t = text.trim().replace(['\u{2009}', ' '], " ");
    let number = t.split(' ').next().unwrap_or("");
    let end = number
        .char_indices()
        .take_while(|(_, c)| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'))
        .map(|(i, c)| i + c.len_utf8())
        .last()
        .unwrap_or(0);
    number[..end].parse().ok()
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
                .custom_formatter(|v, _| text::number(v))
                .custom_parser(parse_number),
        )
    }
}

/// A whole number (the number of modes).
pub(super) fn whole(value: &mut f64) -> impl FnOnce(&mut Ui) -> egui::Response {
    move |ui| {
        ui.add(
            egui::DragValue::new(value)
                .speed(0.1)
                .fixed_decimals(0)
                .custom_parser(|s| parse_number(s).map(f64::round)),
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
                .suffix(suffix)
                .custom_formatter(|v, _| text::number_to(v, 4))
                .custom_parser(parse_number),
        )
    }
}

/// A number in a table's cell, named by its column's header for screen
/// readers, its problem (by the field's path) shown in red on hover;
/// whether it changed.
pub(super) fn number_cell(
    ui: &mut Ui,
    editor: &ScenarioEditor,
    path: &str,
    value: &mut f64,
    speed: f64,
    header: egui::Id,
) -> bool {
    let response = ui
        .add(
            egui::DragValue::new(value)
                .speed(speed)
                .custom_formatter(|v, _| text::number(v))
                .custom_parser(parse_number),
        )
        .labelled_by(header);
    let response = match editor.error(path) {
        Some(e) => response.on_hover_text(egui::RichText::new(e.to_string()).color(ERROR)),
        None => response,
    };
    response.changed()
}

/// A table row's "remove" button: `remove` is set to the row when clicked.
pub(super) fn remove_button(ui: &mut Ui, what: &str, row: usize, remove: &mut Option<usize>) {
    if ui
        .small_button("remove")
        .on_hover_text(format!("Remove this {what}"))
        .clicked()
    {
        *remove = Some(row);
    }
}

/// Below a table of rows: removes the row asked for, and adds the one
/// `make` gives when the add button is clicked (below `limit` rows);
/// whether the list changed.
pub(super) fn finish_rows<T>(
    ui: &mut Ui,
    list: &mut Vec<T>,
    remove: Option<usize>,
    limit: usize,
    (button, hover): (&str, &str),
    make: impl FnOnce(&[T]) -> T,
) -> bool {
    let mut changed = false;
    if let Some(i) = remove.filter(|&i| i < list.len()) {
        list.remove(i);
        changed = true;
    }
    if list.len() < limit && ui.button(button).on_hover_text(hover).clicked() {
        let row = make(list);
        list.push(row);
        changed = true;
    }
    changed
}
