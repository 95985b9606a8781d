//! The attachments table: what is fixed to the beam at a point — a mass
//! with its rotary inertia (a muzzle brake), springs to the ground (an
//! elastic bearing) — one row each, with a row to add one.

use egui::Ui;

use super::widgets::{finish_rows, number_cell, remove_button};
use crate::app::editor::ScenarioEditor;
use crate::model::{Attachment, MAX_ATTACHMENTS};
use crate::scenario::{AttachmentKey, NumberField};

/// The table; whether it changed.
pub(super) fn attachments(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let mut list = editor.draft.beam.attachments.clone();
    let mut remove = None;
    if list.is_empty() {
        ui.weak("None: the beam carries only the load.");
    } else {
        egui::Grid::new("attachments")
            .num_columns(AttachmentKey::ALL.len() + 2)
            .striped(true)
            .show(ui, |ui| {
                ui.strong("#");
                let headers: Vec<egui::Id> = AttachmentKey::ALL
                    .iter()
                    .map(|k| {
                        let spec = k.spec();
                        ui.strong(format!("{} ({})", spec.symbol, spec.unit))
                            .on_hover_text(spec.help)
                            .id
                    })
                    .collect();
                ui.label("");
                ui.end_row();
                for (i, a) in list.iter_mut().enumerate() {
                    ui.label(format!("{}", i + 1));
                    for (key, header) in AttachmentKey::ALL.into_iter().zip(&headers) {
                        let mut value = key.get(a);
                        let speed = drag_speed(key, value);
                        let path = NumberField::Attachment(i, key).path();
                        if number_cell(ui, editor, &path, &mut value, speed, *header) {
                            key.set(a, value);
                            changed = true;
                        }
                    }
                    remove_button(ui, "attachment", i, &mut remove);
                    ui.end_row();
                }
            });
    }
    changed |= finish_rows(
        ui,
        &mut list,
        remove,
        MAX_ATTACHMENTS,
        (
            "+ attachment",
            "A mass (with its rotary inertia) or springs to the ground at a point: a muzzle brake, an elastic bearing",
        ),
        |_| Attachment {
            x_m: editor.draft.beam.length_m(),
            mass_kg: 10.0,
            ..Attachment::default()
        },
    );
    editor.draft.beam.attachments = list;
    changed
}

/// A drag moves a value by about a hundredth of itself (positions by cm).
fn drag_speed(key: AttachmentKey, value: f64) -> f64 {
    match key {
        AttachmentKey::Position => 0.01,
        _ => (0.01 * value.abs()).max(0.1),
    }
}
