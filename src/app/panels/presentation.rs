//! Presentation mode's bar, for a classroom: play, reset, the view, the
//! pace, a re-fit of the held scale, λ_I, the load's mass, speed and
//! acceleration on long linear sliders with large labels, and a time
//! scrubber. What the teacher should know (a convergence note) sits behind
//! an icon, not on the class's screen.

use egui::text::LayoutJob;
use egui::{Align, Color32, FontId, RichText, SliderClamping, TextFormat, Ui};

use super::AppState;
use super::load::LOAD_SLIDERS;
use super::widgets::ERROR;
use crate::scenario::{LoadKey, NumberField};
use crate::text;

/// Large, light-on-dark text a projector shows from the back of a room.
const TEXT: Color32 = Color32::from_rgb(240, 242, 246);

/// The bar's text size (points): at the presentation's zoom of 1.6, no
/// text under 18 px on a 1600×1000 screen.
const SIZE: f32 = 20.0;

/// Every text of `ui` (buttons, fields, labels) at the bar's size.
fn large_text(ui: &mut Ui) {
    for style in [egui::TextStyle::Button, egui::TextStyle::Body] {
        ui.style_mut()
            .text_styles
            .insert(style, FontId::proportional(SIZE));
    }
}

/// "λ" with a real subscript "I", then `rest`, at `size`.
pub fn lambda_i(rest: &str, size: f32, color: Color32) -> LayoutJob {
    let mut job = LayoutJob::default();
    let normal = TextFormat {
        font_id: FontId::proportional(size),
        color,
        ..Default::default()
    };
    job.append("λ", 0.0, normal.clone());
    job.append(
        "I",
        0.0,
        TextFormat {
            font_id: FontId::proportional(size * 0.65),
            valign: Align::BOTTOM,
            ..normal.clone()
        },
    );
    job.append(rest, 0.0, normal);
    job
}

/// The mass slider's range in a lesson: 0 to 100 kg for a barrel's
/// projectile, and to twice the scenario's own mass where that is more
/// (a girder's 20 t), at a round number; a typed value may go beyond.
fn lesson_mass_range_kg(scenario_mass_kg: f64) -> std::ops::RangeInclusive<f64> {
    let wanted = (2.0 * scenario_mass_kg).max(100.0);
    let decade = 10f64.powf(wanted.log10().floor());
    let top = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * decade)
        .find(|&t| t >= wanted)
        .unwrap_or(wanted);
    0.0..=top
}

impl AppState {
    /// Three short rows, so that the plot keeps its height on a projector:
    /// play, reset, the view, re-fit, the pace, λ_I and the teacher's note;
    /// the load's three sliders, each with its value (typed, it may go
    /// beyond the slider); the time scrubber.
    pub(super) fn presentation_bar(&mut self, ui: &mut Ui) {
        ui.add_space(4.0);
        ui.horizontal(|ui| {
            large_text(ui);
            self.play_button(ui);
            self.reset_button(ui);
            self.view_kind_button(ui);
            if self.view.hold_scale
                && ui
                    .button("Re-fit")
                    .on_hover_text("Fit the held scale to the result on screen (a heavy load set it; a light one looks flat)")
                    .clicked()
            {
                self.view.refit(self.frame.as_ref());
                self.messages.note("Scale fitted again to the result on screen, and held");
            }
            ui.separator();
            self.pace_control(ui, Some(SIZE));
            ui.separator();
            ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                self.teachers_note(ui);
                self.lambda_label(ui);
            });
        });
        self.load_sliders(ui);
        ui.horizontal(|ui| {
            large_text(ui);
            let width = ui.available_width() - 190.0;
            self.scrubber(ui, width);
        });
        ui.add_space(4.0);
    }

    /// λ_I at exit; where the right end is held, at the first observation
    /// point (on its largest deflection).
    fn lambda_label(&self, ui: &mut Ui) {
        let Some(frame) = &self.frame else {
            return;
        };
        let analysis = &frame.analysis;
        let (job, help) = match (
            analysis.inertia_coefficient_percent(),
            analysis.probes.first(),
        ) {
            (Some(lambda), _) => (
                lambda_i(&format!(" = {lambda:.2} %"), SIZE + 4.0, TEXT),
                "The inertia coefficient at exit: how far the inertial response is from the gravity-only one".to_string(),
            ),
            (None, Some(probe)) => (
                lambda_i(
                    &format!(
                        " = {} at x = {} m",
                        probe
                            .inertia_coefficient_percent
                            .map_or("—".into(), |l| format!("{l:.2} %")),
                        text::number_to(probe.x_m, 4)
                    ),
                    SIZE + 4.0,
                    TEXT,
                ),
                "The right end is held: the inertia coefficient on the observation point's largest deflection, inertial against gravity only".to_string(),
            ),
            (None, None) => (
                lambda_i(" —", SIZE + 4.0, TEXT),
                "The right end is held and there is no observation point".to_string(),
            ),
        };
        ui.label(job).on_hover_text(help);
    }

    /// What the last action did, for the teacher: an error in red (cut
    /// short), a note (a convergence note above all) behind an icon.
    fn teachers_note(&self, ui: &mut Ui) {
        if let Some(error) = self.messages.latest_error() {
            ui.add(egui::Label::new(RichText::new(error).color(ERROR)).truncate())
                .on_hover_text(error);
        } else if let Some(note) = self.messages.latest_note() {
            ui.label(RichText::new("ℹ").size(SIZE + 4.0).color(TEXT))
                .on_hover_text(note);
        }
    }

    /// The load's mass, speed and acceleration, each a third of the width:
    /// its name, its value (typed, beyond the slider if need be) and a
    /// slider long enough that a drag moves the value smoothly, on linear
    /// ranges a lesson uses.
    fn load_sliders(&mut self, ui: &mut Ui) {
        let mut changed = false;
        let mut problem = None;
        let third = ui.available_width() / 3.0;
        let mut load = self.editor.draft.load.clone();
        let on_table = load.motion.travel.is_some();
        ui.horizontal(|ui| {
            large_text(ui);
            for (slider, value) in LOAD_SLIDERS.iter().zip([
                &mut load.mass_kg,
                &mut load.motion.speed_m_per_s,
                &mut load.motion.acceleration_m_per_s2,
            ]) {
                // A travel curve sets the speed and acceleration: no slider.
                if on_table && slider.field != NumberField::Load(LoadKey::Mass) {
                    continue;
                }
                let spec = slider.field.spec();
                let range = if slider.field == NumberField::Load(LoadKey::Mass) {
                    lesson_mass_range_kg(self.saved.load.mass_kg)
                } else {
                    slider.classroom.clone()
                };
                let start = ui.cursor().min.x;
                let label = ui.label(RichText::new(spec.label).strong().color(TEXT));
                let typed = ui.add(
                    egui::DragValue::new(value)
                        .speed(0.0)
                        .suffix(format!(" {}", spec.unit))
                        .custom_formatter(|v, _| text::number_to(v, 4)),
                );
                changed |= typed.changed();
                let used = ui.cursor().min.x - start;
                ui.spacing_mut().slider_width = (third - used - 48.0).max(80.0);
                let response = ui
                    .add(
                        egui::Slider::new(value, range)
                            .clamping(SliderClamping::Never)
                            .show_value(false),
                    )
                    // No tooltip: it would cover the bar while dragging.
                    .labelled_by(label.id);
                changed |= response.changed();
                if let Some(e) = self.editor.error(&slider.field.path()) {
                    problem = Some(format!("{}: {}", spec.label, e.reason));
                }
            }
        });
        self.editor.draft.load = load;
        if let Some(problem) = problem {
            ui.colored_label(ERROR, RichText::new(problem).size(SIZE));
        }
        if changed {
            self.commit();
        }
    }
}
