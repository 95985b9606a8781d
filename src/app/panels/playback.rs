//! Playback: play, step, reset, slow motion, loop, exaggeration, and the
//! comparison curves.

use egui::Ui;

use super::AppState;
use crate::app::simulation::Command;
use crate::present::transit_exaggeration;

impl AppState {
    /// Play or pause, as Space does.
    pub(super) fn play_button(&mut self, ui: &mut Ui) {
        let label = if self.playback.playing {
            "Pause"
        } else {
            "Play"
        };
        if ui
            .button(label)
            .on_hover_text("Space: play or pause the transit")
            .clicked()
        {
            self.toggle_play();
        }
    }

    /// One time step, as → does.
    pub(super) fn step_button(&mut self, ui: &mut Ui) {
        if ui
            .button("Step")
            .on_hover_text("→: one time step")
            .clicked()
        {
            self.playback.playing = false;
            self.send(Command::Step);
        }
    }

    /// Back to t = 0, as R does.
    pub(super) fn reset_button(&mut self, ui: &mut Ui) {
        if ui
            .button("Reset")
            .on_hover_text("R: back to t = 0")
            .clicked()
        {
            self.send(Command::Reset);
        }
    }

    pub(super) fn playback_controls(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            self.play_button(ui);
            self.step_button(ui);
            self.reset_button(ui);
        });
        let mut slow = self.playback.slow_motion;
        let response = ui
            .add(
                egui::Slider::new(&mut slow, 1e-4..=1.0)
                    .logarithmic(true)
                    .text("slow motion")
                    .custom_formatter(|v, _| format!("{:.3} ms per s", v * 1e3)),
            )
            .on_hover_text(
                "Simulated time per second of wall time: at 0.01 a 40 ms transit takes 4 s",
            );
        if response.changed() {
            self.playback.slow_motion = slow;
            self.send(Command::SetSlowMotion(slow));
        }
        if ui
            .checkbox(&mut self.playback.looping, "loop")
            .on_hover_text("Start the transit again when it ends")
            .changed()
        {
            self.send(Command::SetLooping(self.playback.looping));
        }
        // While automatic, the slider shows (and a switch to manual starts
        // from) the value in use.
        if self.playback.auto_exaggeration
            && let Some(frame) = &self.frame
        {
            let curves =
                crate::app::view::curves(frame.analysis.scenario.load.model, frame.comparisons);
            self.playback.exaggeration = transit_exaggeration(&frame.analysis, &curves);
        }
        ui.horizontal(|ui| {
            ui.checkbox(&mut self.playback.auto_exaggeration, "auto")
                .on_hover_text(
                    "Exaggeration chosen so the largest deflection is 8 % of the length",
                );
            ui.add_enabled(
                !self.playback.auto_exaggeration,
                egui::Slider::new(&mut self.playback.exaggeration, 1.0..=1e6)
                    .logarithmic(true)
                    .text("exaggeration ×"),
            )
            .on_hover_text("Deflections are drawn this many times their size");
        });
    }
}
