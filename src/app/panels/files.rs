//! Files: load and save scenarios, export the history, screenshots — each
//! through a file dialog; nothing is replaced without asking.

use egui::Ui;

use super::{AppState, FileTask, ScreenshotSize, Source};

impl AppState {
    pub(super) fn files(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            if ui
                .button("Load…")
                .on_hover_text("Open a scenario file (TOML)")
                .clicked()
            {
                self.open_dialog(FileTask::Load);
            }
            let save_help = match &self.source {
                Source::File(path) => format!(
                    "Write the scenario to {} (written whole or not at all)",
                    path.display()
                ),
                Source::Preset(_) => "Choose a file for the scenario".to_string(),
            };
            if ui.button("Save").on_hover_text(save_help).clicked() {
                self.save();
            }
            if ui
                .button("Save as…")
                .on_hover_text("Write the scenario to another file")
                .clicked()
            {
                self.open_dialog(FileTask::Save);
            }
        });
        ui.horizontal_wrapped(|ui| {
            if ui
                .button("Export CSV…")
                .on_hover_text(
                    "The shown transit, one row per time step: the muzzle's deflection, \
                     slope and velocity, then each observation point's deflection, rotation, \
                     velocity, bending moment and shear force (the columns of `stepbeam run --history`)",
                )
                .clicked()
            {
                self.open_dialog(FileTask::ExportCsv);
            }
            ui.checkbox(&mut self.files.csv_comment_line, "# line")
                .on_hover_text(
                    "Start the CSV with a # line saying what made it (pandas, numpy and \
                     MATLAB's CommentStyle skip it). Untick for Excel and MATLAB's default \
                     import: the provenance then goes beside the file, as NAME.provenance.json",
                );
            if ui
                .button("Screenshot…")
                .on_hover_text("The view and plot as PNG, the same drawing as `stepbeam render`; F12 writes the next numbered file at once")
                .clicked()
            {
                self.open_dialog(FileTask::Screenshot);
            }
        });
        ui.horizontal(|ui| {
            let label = ui.label("screenshot size");
            egui::ComboBox::from_id_salt("screenshot size")
                .selected_text(self.files.screenshot_size.name())
                .show_ui(ui, |ui| {
                    for size in ScreenshotSize::ALL {
                        ui.selectable_value(&mut self.files.screenshot_size, size, size.name());
                    }
                })
                .response
                .labelled_by(label.id)
                .on_hover_text(
                    "Standard sizes are drawn offscreen, as `stepbeam render --size` does",
                );
        });
        ui.weak(format!("folder: {}", self.files.folder.display()));
    }
}
