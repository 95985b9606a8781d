//! The supports at each end.

use egui::Ui;

use crate::model::Support;
use crate::scenario::Scenario;

pub(super) fn supports(ui: &mut Ui, scenario: &mut Scenario) -> bool {
    let mut changed = false;
    egui::Grid::new("supports").num_columns(2).show(ui, |ui| {
        for (label, help, support) in [
            ("breech (x = 0)", "The support at the left end: clamped holds y and θ, pinned y, sliding θ; free holds nothing", &mut scenario.beam.supports.left),
            ("muzzle (x = L)", "The support at the right end: clamped holds y and θ, pinned y, sliding θ; free holds nothing", &mut scenario.beam.supports.right),
        ] {
            let l = ui.label(label).on_hover_text(help);
            egui::ComboBox::from_id_salt(label)
                .selected_text(support.name())
                .show_ui(ui, |ui| {
                    for s in Support::ALL {
                        changed |= ui.selectable_value(support, s, s.name()).changed();
                    }
                })
                .response
                .labelled_by(l.id);
            ui.end_row();
        }
    });
    changed
}
