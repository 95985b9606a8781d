//! The natural frequencies, with the comparisons' columns, and the mode
//! viewer's choice.

use std::sync::Arc;

use egui::Ui;

use super::AppState;
use crate::app::simulation::Command;
use crate::model::BeamTheory;
use crate::present::ViewKind;

impl AppState {
    pub(super) fn frequencies(&mut self, ui: &mut Ui) {
        let Some(frame) = &self.frame else {
            return;
        };
        let analysis = Arc::clone(&frame.analysis);
        let theory = match analysis.scenario.solver.theory {
            BeamTheory::Timoshenko => "Timoshenko",
            BeamTheory::Euler => "Euler",
        };
        let euler = analysis.euler.as_ref().map(|c| c.frequencies_hz.as_slice());
        let fem = analysis.fem.as_ref().map(|c| c.frequencies_hz.as_slice());
        // With a comparison column, ω moves into the tooltip to keep the
        // table within the panel.
        let compared = euler.is_some() || fem.is_some();
        let mut mode = self.playback.mode;
        ui.radio_value(&mut mode, None, "the transit")
            .on_hover_text("Show the transit of the load");
        egui::Grid::new("frequencies")
            .num_columns(
                2 + usize::from(!compared)
                    + usize::from(euler.is_some())
                    + usize::from(fem.is_some()),
            )
            .striped(true)
            .show(ui, |ui| {
                ui.label("");
                ui.strong(format!("{theory} (Hz)"))
                    .on_hover_text("The transfer matrix method: exact for the stepped beam");
                if !compared {
                    ui.strong("ω (rad/s)");
                }
                if euler.is_some() {
                    ui.strong("Euler (Hz)")
                        .on_hover_text("The same beam without shear and rotary inertia");
                }
                if fem.is_some() {
                    ui.strong("FEM (Hz)").on_hover_text(
                        "The finite-element reference: Timoshenko elements, 20 per segment",
                    );
                }
                ui.end_row();
                for (i, &f) in analysis.frequencies_hz().iter().enumerate() {
                    ui.radio_value(&mut mode, Some(i), format!("mode {}", i + 1))
                        .on_hover_text("Animate this natural mode (not to time)");
                    let omega = f * std::f64::consts::TAU;
                    let value = ui.label(format!("{f:.3}"));
                    if compared {
                        value.on_hover_text(format!("ω = {omega:.1} rad/s"));
                    } else {
                        ui.label(format!("{omega:.1}"));
                    }
                    let reference = fem.and_then(|m| m.get(i).copied());
                    if let Some(e) = euler {
                        let e = e.get(i).copied();
                        let label = ui.label(e.map_or("–".into(), |e| format!("{e:.3}")));
                        if let Some(d) = e.and_then(|e| percent_from(e, reference?)) {
                            label.on_hover_text(format!("{d:+.2} % from the FEM"));
                        }
                    }
                    if fem.is_some() {
                        let label = ui.label(reference.map_or("–".into(), |r| format!("{r:.3}")));
                        if let Some(d) = reference.and_then(|r| percent_from(f, r)) {
                            label.on_hover_text(format!("{theory}: {d:+.2} % from the FEM"));
                        }
                    }
                    ui.end_row();
                }
            });
        if mode != self.playback.mode {
            self.show_mode(mode);
        }
    }
}

impl AppState {
    /// Animates mode `mode` (from 0) in the side view, or returns to the
    /// transit in the view it had.
    pub fn show_mode(&mut self, mode: Option<usize>) {
        match (self.playback.mode, mode) {
            (None, Some(_)) => {
                self.kind_before_mode = Some(self.view.kind);
                self.view.kind = ViewKind::Side;
                self.view.camera = None;
            }
            (Some(_), None) => {
                if let Some(kind) = self.kind_before_mode.take() {
                    self.view.kind = kind;
                    self.view.camera = None;
                }
            }
            _ => {}
        }
        self.playback.mode = mode;
        self.send(Command::ShowMode(mode));
        let hz = self
            .frame
            .as_ref()
            .and_then(|f| mode.and_then(|i| f.analysis.frequencies_hz().get(i).copied()));
        self.messages.note(match (mode, hz) {
            (Some(i), Some(hz)) => format!(
                "Mode {}: {hz:.2} Hz; its shape φ(x) and rotation ψ(x) along the beam in the plot",
                i + 1
            ),
            _ => "The transit".to_string(),
        });
    }
}

/// How far `value` is from `reference`, in per cent (none for a rigid-body
/// mode, whose reference is 0).
fn percent_from(value: f64, reference: f64) -> Option<f64> {
    (reference > 0.0).then(|| 100.0 * (value - reference) / reference)
}
