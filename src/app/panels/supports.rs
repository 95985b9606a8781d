//! The supports at each end, named as the beam's ends are: a cantilever's
//! breech and muzzle, any other beam's left and right end; and the
//! supports between them (a continuous beam's piers, a shaft's bearings).

use egui::Ui;

use super::widgets::{finish_rows, remove_button};
use crate::model::{Hold, IntermediateSupport, MAX_INTERMEDIATE_SUPPORTS, Support};
use crate::scenario::Scenario;

pub(super) fn supports(ui: &mut Ui, scenario: &mut Scenario) -> bool {
    let mut changed = false;
    let names = scenario.beam.end_names();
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
    changed |= intermediate(ui, scenario);
    changed
}

/// The supports between the ends: x and pinned or clamped, a row each.
fn intermediate(ui: &mut Ui, scenario: &mut Scenario) -> bool {
    let mut changed = false;
    let length = scenario.beam.length_m();
    let list = &mut scenario.beam.intermediate_supports;
    let mut remove = None;
    if !list.is_empty() {
        egui::Grid::new("intermediate supports")
            .num_columns(4)
            .show(ui, |ui| {
                for (i, s) in list.iter_mut().enumerate() {
                    let label = ui.label(format!("support {} at x", i + 1)).on_hover_text(
                        "A support between the ends: pinned holds y, clamped y and θ",
                    );
                    changed |= ui
                        .add(
                            egui::DragValue::new(&mut s.x_m)
                                .speed(0.01)
                                .range(0.0..=length)
                                .suffix(" m"),
                        )
                        .labelled_by(label.id)
                        .changed();
                    egui::ComboBox::from_id_salt(("intermediate kind", i))
                        .selected_text(s.hold.name())
                        .show_ui(ui, |ui| {
                            for h in [Hold::Pinned, Hold::Clamped] {
                                changed |= ui.selectable_value(&mut s.hold, h, h.name()).changed();
                            }
                        })
                        .response
                        .labelled_by(label.id);
                    remove_button(ui, "support", i, &mut remove);
                    ui.end_row();
                }
            });
    }
    changed |= finish_rows(
        ui,
        list,
        remove,
        MAX_INTERMEDIATE_SUPPORTS,
        (
            "+ intermediate support",
            "A pier or a bearing between the ends: a continuous beam over spans",
        ),
        |_list| IntermediateSupport {
            x_m: 0.5 * length,
            hold: Hold::Pinned,
        },
    );
    changed
}
