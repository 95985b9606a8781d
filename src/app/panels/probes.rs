//! The observation points: add, drag, remove; the defaults while none are set.

use egui::{Stroke, Ui};

use super::widgets::{self, ERROR};
use crate::app::editor::ScenarioEditor;
use crate::render::probe_label;
use crate::scenario::NumberField;

/// The observation points: each one's x, a button to remove it, one to add
/// a point; the defaults (free end, else midspan) while none are set.
pub(super) fn probes(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let length = editor.draft.beam.length_m().max(1e-3);
    if editor.draft.probes_m.is_empty() {
        let defaults: Vec<String> = editor
            .draft
            .probe_positions_m()
            .iter()
            .map(|&x| probe_label(x))
            .collect();
        ui.label(format!("the default: {}", defaults.join(", ")))
            .on_hover_text("With none set: the free end if there is one, else midspan");
    }
    let mut remove = None;
    let count = editor.draft.probes_m.len();
    for i in 0..count {
        let field = NumberField::Probe(i).path();
        let problem = editor.error(&field).map(|e| e.reason.clone());
        ui.horizontal(|ui| {
            ui.label(format!("P{}", i + 1));
            let response = ui
                .add(
                    egui::DragValue::new(&mut editor.draft.probes_m[i])
                        .speed(length / 500.0)
                        .suffix(" m")
                        .custom_formatter(|v, _| crate::text::number_to(v, 5))
                        .custom_parser(widgets::parse_number),
                )
                .on_hover_text("x — metres from the left end; the history, envelope and amplification are read here");
            if problem.is_some() {
                ui.painter().rect_stroke(
                    response.rect.expand(1.0),
                    2.0,
                    Stroke::new(1.5, ERROR),
                    egui::StrokeKind::Outside,
                );
            }
            changed |= response.changed();
            if ui.small_button("×").on_hover_text("Remove this point").clicked() {
                remove = Some(i);
            }
        });
        if let Some(reason) = problem {
            widgets::problem(ui, &reason);
        }
    }
    if let Some(i) = remove {
        editor.draft.probes_m.remove(i);
        changed = true;
    }
    ui.horizontal(|ui| {
        if ui
            .button("Add")
            .on_hover_text("A point at midspan, to drag where you want it")
            .clicked()
        {
            let mut probes = editor.draft.probe_positions_m();
            probes.push(0.5 * length);
            editor.draft.probes_m = probes;
            changed = true;
        }
        ui.weak("or click on the beam");
    });
    changed
}
