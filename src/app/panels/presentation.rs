//! Presentation mode's bar, for a classroom: play, reset, the view, the
//! load's mass, speed and acceleration on long linear sliders with large
//! labels, and λ_I.

use egui::{Color32, RichText, SliderClamping, Ui};

use super::AppState;
use super::load::LOAD_SLIDERS;
use super::widgets::ERROR;
use crate::scenario::{LoadKey, NumberField};
use crate::text;

/// Large, light-on-dark text a projector shows from the back of a room.
const TEXT: Color32 = Color32::from_rgb(240, 242, 246);

impl AppState {
    /// Play, reset, the view, the load's sliders and λ_I.
    pub(super) fn presentation_bar(&mut self, ui: &mut Ui) {
        let mut changed = false;
        let mut problem = None;
        ui.add_space(4.0);
        ui.horizontal(|ui| {
            self.play_button(ui);
            self.reset_button(ui);
            self.view_kind_button(ui);
            ui.separator();
            if let Some(frame) = &self.frame {
                let text = match frame.analysis.inertia_coefficient_percent() {
                    Some(lambda) => format!("λ_I = {lambda:.2} %"),
                    None => "λ_I undefined (the right end is held)".into(),
                };
                ui.label(RichText::new(text).size(20.0).strong().color(TEXT))
                    .on_hover_text(
                        "The inertia coefficient at exit: how far the inertial response is from the gravity-only one",
                    );
            }
            // What the last action did, where the class does not read it.
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                if let Some(error) = self.messages.latest_error() {
                    ui.add(egui::Label::new(RichText::new(error).color(ERROR)).truncate());
                } else if let Some(note) = self.messages.latest_note() {
                    ui.add(egui::Label::new(RichText::new(note).weak()).truncate());
                }
            });
        });
        // Each slider a third of the width: long enough that a drag moves
        // the value smoothly, on linear ranges a lesson uses.
        let width = ui.available_width();
        let mut load = self.editor.draft.load.clone();
        let on_table = load.motion.travel.is_some();
        ui.horizontal(|ui| {
            for (slider, value) in LOAD_SLIDERS.iter().zip([
                &mut load.mass_kg,
                &mut load.motion.speed_m_per_s,
                &mut load.motion.acceleration_m_per_s2,
            ]) {
                let spec = slider.field.spec();
                // A travel curve sets the speed and acceleration: no slider.
                if on_table && slider.field != NumberField::Load(LoadKey::Mass) {
                    continue;
                }
                ui.vertical(|ui| {
                    let shown = format!("{} {}", text::number_to(*value, 4), spec.unit);
                    let label = ui
                        .horizontal(|ui| {
                            let label =
                                ui.label(RichText::new(spec.label).size(18.0).strong().color(TEXT));
                            ui.label(RichText::new(shown).size(18.0).color(TEXT));
                            label
                        })
                        .inner;
                    ui.spacing_mut().slider_width = (width / 3.0 - 40.0).max(120.0);
                    let response = ui
                        .add(
                            egui::Slider::new(value, slider.classroom.clone())
                                .clamping(SliderClamping::Never)
                                .show_value(false),
                        )
                        // No tooltip: it would cover the bar while dragging.
                        .labelled_by(label.id);
                    changed |= response.changed();
                });
                if let Some(e) = self.editor.error(&slider.field.path()) {
                    problem = Some(format!("{}: {}", spec.label, e.reason));
                }
            }
        });
        self.editor.draft.load = load;
        if let Some(problem) = problem {
            ui.colored_label(ERROR, RichText::new(problem).size(16.0));
        }
        ui.add_space(4.0);
        if changed {
            self.commit();
        }
    }
}
