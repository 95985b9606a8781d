//! The Scenario panel: presets, then the segments, material, supports,
//! load, observation points and solver, each in its own file.

use egui::Ui;

use super::AppState;
use super::load::load;
use super::material::material;
use super::probes::probes;
use super::segments::{segments_table, sketch};
use super::solver::solver;
use super::supports::supports;
use super::widgets::ERROR;
use crate::app::simulation::Command;
use crate::scenario::{Draft, PRESETS};

impl AppState {
    pub(super) fn scenario_panel(&mut self, ui: &mut Ui) {
        let mut changed = false;
        ui.heading("Scenario");
        self.presets(ui);
        egui::CollapsingHeader::new("Segments")
            .default_open(true)
            .show(ui, |ui| {
                changed |= segments_table(ui, &mut self.editor);
                sketch(ui, &self.editor.draft);
            });
        egui::CollapsingHeader::new("Material")
            .default_open(true)
            .show(ui, |ui| {
                changed |= material(ui, &mut self.editor);
            });
        egui::CollapsingHeader::new("Supports")
            .default_open(true)
            .show(ui, |ui| {
                changed |= supports(ui, &mut self.editor.draft);
            });
        egui::CollapsingHeader::new("Load")
            .default_open(true)
            .show(ui, |ui| {
                changed |= load(ui, &mut self.editor);
            });
        egui::CollapsingHeader::new("Observation points")
            .default_open(true)
            .show(ui, |ui| {
                changed |= probes(ui, &mut self.editor);
            });
        egui::CollapsingHeader::new("Solver")
            .default_open(false)
            .show(ui, |ui| {
                changed |= solver(ui, &mut self.editor);
            });
        if changed && let Some(scenario) = self.editor.commit() {
            self.send(Command::SetScenario(Box::new(scenario)));
        }
        for e in self.editor.errors() {
            if e.field == "segment" {
                ui.colored_label(ERROR, format!("{e}"));
            }
        }
    }

    pub(super) fn presets(&mut self, ui: &mut Ui) {
        let mut chosen = None;
        ui.horizontal(|ui| {
            let label = ui
                .label("Preset")
                .on_hover_text("The paper's beams, built in");
            egui::ComboBox::from_id_salt("preset")
                .selected_text("load one…")
                .show_ui(ui, |ui| {
                    for p in PRESETS {
                        if ui
                            .selectable_label(false, p.name)
                            .on_hover_text(p.description)
                            .clicked()
                        {
                            chosen = Some(p.name);
                        }
                    }
                })
                .response
                .labelled_by(label.id);
        });
        if let Some(name) = chosen {
            match Draft::preset(name).and_then(Draft::validate) {
                Ok(s) => {
                    self.status = format!("preset {name}");
                    self.set_scenario(s);
                }
                Err(e) => self.status = e.to_string(),
            }
        }
    }
}
