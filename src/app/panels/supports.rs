//! The supports at each end, named as the beam's ends are: a cantilever's
//! breech and muzzle, any other beam's left and right end.

use egui::Ui;

use crate::model::Support;
use crate::scenario::Scenario;

pub(super) fn supports(ui: &mut Ui, scenario: &mut Scenario) -> bool {
    let mut changed = false;
    let names = scenario.beam.supports.end_names();
    let help = "clamped holds y and θ, pinned y, sliding θ; free holds nothing";
    egui::Grid::new("supports").num_columns(2).show(ui, |ui| {
        for (id, label, help, support) in [
            (
                "left support",
                format!("{} (x = 0)", names.left),
                format!("The support at x = 0: {help}"),
                &mut scenario.beam.supports.left,
            ),
            (
                "right support",
                format!("{} (x = L)", names.right),
                format!("The support at x = L: {help}"),
                &mut scenario.beam.supports.right,
            ),
        ] {
            let l = ui.label(label).on_hover_text(help);
            egui::ComboBox::from_id_salt(id)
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
