//! Files: load and save scenarios, export the history, screenshots.

use std::path::PathBuf;

use egui::Ui;

use super::{Action, AppState};

impl AppState {
    pub(super) fn files(&mut self, ui: &mut Ui) {
        let field = |ui: &mut Ui, text: &mut String, help: &str| {
            ui.add(egui::TextEdit::singleline(text).desired_width(160.0))
                .on_hover_text(help);
        };
        ui.horizontal(|ui| {
            field(ui, &mut self.files.scenario, "Scenario file (TOML)");
            if ui.button("Load").clicked() {
                self.actions
                    .push(Action::LoadScenario(PathBuf::from(&self.files.scenario)));
            }
            if ui
                .button("Save")
                .on_hover_text("Written atomically: a crash never leaves half a file")
                .clicked()
            {
                self.actions
                    .push(Action::SaveScenario(PathBuf::from(&self.files.scenario)));
            }
        });
        ui.horizontal(|ui| {
            field(ui, &mut self.files.csv, "History (CSV)");
            if ui
                .button("Export CSV")
                .on_hover_text(
                    "The shown transit, one row per time step: the muzzle's deflection, \
                     slope and velocity, then each observation point's deflection, rotation, \
                     velocity, bending moment and shear force (the columns of `stepbeam run --history`)",
                )
                .clicked()
            {
                self.actions
                    .push(Action::ExportCsv(PathBuf::from(&self.files.csv)));
            }
        });
        ui.horizontal(|ui| {
            field(
                ui,
                &mut self.files.screenshot,
                "Screenshot (PNG), the same drawing as `stepbeam render`",
            );
            if ui.button("Screenshot").on_hover_text("F12").clicked() {
                self.actions
                    .push(Action::Screenshot(PathBuf::from(&self.files.screenshot)));
            }
        });
    }
}
