//! Presentation mode's bar, for a classroom: play, reset, the load's
//! sliders and λ_I below the view.

use egui::Ui;

use super::AppState;
use super::load::load_sliders;
use super::widgets::ERROR;
use crate::app::simulation::Command;

impl AppState {
    /// Play, reset, the load's mass, speed and acceleration, and λ_I.
    pub(super) fn presentation_bar(&mut self, ui: &mut Ui) {
        let mut changed = false;
        let mut problem = None;
        ui.horizontal_wrapped(|ui| {
            // Short sliders: the whole bar fits one line of a 1280 px projector.
            ui.spacing_mut().slider_width = 50.0;
            self.play_button(ui);
            self.reset_button(ui);
            ui.separator();
            let mut l = self.editor.draft.load;
            for (spec, value) in load_sliders(&mut l) {
                let (label, help) = (spec.field.spec().label, spec.field.spec().help);
                let label = ui.label(label).on_hover_text(help);
                let response = spec.slider(value)(ui)
                    .labelled_by(label.id)
                    .on_hover_text(help);
                changed |= response.changed();
                if let Some(e) = self.editor.error(&spec.field.path()) {
                    problem = Some(format!("{}: {}", spec.field.spec().label, e.reason));
                }
            }
            self.editor.draft.load = l;
            ui.separator();
            if let Some(frame) = &self.frame {
                let text = match frame.analysis.inertia_coefficient_percent() {
                    Some(lambda) => format!("λ_I = {lambda:.2} %"),
                    None => "λ_I undefined (the right end is held)".into(),
                };
                ui.strong(text).on_hover_text(
                    "The inertia coefficient at exit: how far the inertial response is from the gravity-only one",
                );
            }
        });
        if let Some(problem) = problem {
            ui.colored_label(ERROR, problem);
        }
        if changed && let Some(scenario) = self.editor.commit() {
            self.send(Command::SetScenario(Box::new(scenario)));
        }
    }
}
