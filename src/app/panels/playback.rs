//! Playback: play, step, reset, slow motion (in ms of the transit per
//! second), loop, the view (3D or side), the exaggeration and whether the
//! scale is held, and the run before the last change.

use egui::Ui;

use super::{AppState, PACE_RANGE_S, SLOW_MOTION_RANGE_MS_PER_S};
use crate::app::simulation::Command;
use crate::app::view::Exaggeration;
use crate::present::ViewKind;

/// A typed rate: "2", "2 ms/s", "2 ms per s", "real time" (1000 ms/s).
pub fn parse_rate_ms_per_s(text: &str) -> Option<f64> {
    let t = text.trim().to_lowercase();
    if t.starts_with("real") {
        return Some(1000.0);
    }
    let number = t
        .trim_end_matches("per second")
        .trim_end_matches("per s")
        .trim_end_matches("/s")
        .trim()
        .trim_end_matches("ms")
        .trim();
    let value: f64 = number.parse().ok()?;
    let (lo, hi) = SLOW_MOTION_RANGE_MS_PER_S;
    (value.is_finite() && value > 0.0).then(|| value.clamp(lo, hi))
}

/// A rate as the slider shows it: "10 ms/s", "real time".
pub fn rate_text(ms_per_s: f64) -> String {
    if (ms_per_s - 1000.0).abs() < 1e-9 {
        "real time".into()
    } else {
        format!("{} ms/s", crate::text::number_to(ms_per_s, 3))
    }
}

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
            .on_hover_text("Right arrow key: one time step")
            .clicked()
        {
            self.step();
        }
    }

    /// Back to t = 0, as R does.
    pub(super) fn reset_button(&mut self, ui: &mut Ui) {
        if ui
            .button("Reset")
            .on_hover_text("R: back to t = 0")
            .clicked()
        {
            self.reset();
        }
    }

    /// 3D or side view, as V does.
    pub(super) fn view_kind_button(&mut self, ui: &mut Ui) {
        let label = match self.view.kind {
            ViewKind::ThreeD => "Side view",
            ViewKind::Side => "3D view",
        };
        if ui
            .button(label)
            .on_hover_text("V: the side elevation (the beam along the screen, deflection up and down) or the 3D view")
            .clicked()
        {
            self.toggle_view_kind();
        }
    }

    pub(super) fn toggle_view_kind(&mut self) {
        self.view.kind = match self.view.kind {
            ViewKind::ThreeD => ViewKind::Side,
            ViewKind::Side => ViewKind::ThreeD,
        };
        self.view.camera = None;
        self.messages.note(match self.view.kind {
            ViewKind::ThreeD => "3D view: drag to orbit, scroll to zoom, double-click to frame",
            ViewKind::Side => "Side view: drag to pan, scroll to zoom, double-click to frame",
        });
    }

    /// Sets the playback rate (clamped to the slider's range); it replaces
    /// a pace.
    pub fn set_slow_motion(&mut self, ms_per_s: f64) {
        let (lo, hi) = SLOW_MOTION_RANGE_MS_PER_S;
        let rate = ms_per_s.clamp(lo, hi);
        self.playback.slow_motion_ms_per_s = rate;
        self.playback.pace_s = None;
        self.send(Command::SetSlowMotion(rate * 1e-3));
    }

    /// Sets a lesson's pace (the transit's seconds on screen, clamped to
    /// [`PACE_RANGE_S`]), or `None` for the slow-motion rate.
    pub fn set_pace(&mut self, pace_s: Option<f64>) {
        let (lo, hi) = PACE_RANGE_S;
        let pace = pace_s.filter(|p| p.is_finite()).map(|p| p.clamp(lo, hi));
        self.playback.pace_s = pace;
        match pace {
            Some(_) => self.send(Command::SetPace(pace)),
            None => self.set_slow_motion(self.playback.slow_motion_ms_per_s),
        }
    }

    /// "the transit lasts [4 s]", and whether it is on: a lesson's pace.
    pub(super) fn pace_control(&mut self, ui: &mut Ui, text_size: Option<f32>) {
        let sized = |t: &str| match text_size {
            Some(size) => egui::RichText::new(t).size(size),
            None => egui::RichText::new(t),
        };
        let mut on = self.playback.pace_s.is_some();
        let help = "A lesson's pace: the transit, from t = 0 to the load's exit, lasts this many seconds on screen whatever the speed and the beam (the slow motion otherwise)";
        let toggled = ui
            .checkbox(&mut on, sized("pace"))
            .on_hover_text(help)
            .changed();
        let mut seconds = self.playback.pace_s.unwrap_or(4.0);
        let (lo, hi) = PACE_RANGE_S;
        let dragged = ui
            .add_enabled(
                on,
                egui::DragValue::new(&mut seconds)
                    .range(lo..=hi)
                    .speed(0.1)
                    .suffix(" s"),
            )
            .on_hover_text(help)
            .changed();
        if toggled || dragged {
            self.set_pace(on.then_some(seconds));
        }
    }

    /// The time scrubber: drag to any moment of the record (pauses).
    pub(super) fn scrubber(&mut self, ui: &mut Ui, width: f32) {
        let Some(frame) = &self.frame else {
            return;
        };
        let shown = frame.analysis.shown();
        let end = shown.times_s.last().copied().unwrap_or(0.0);
        if !(end > 0.0) {
            return;
        }
        let exit_ms = shown.exit_time_s * 1e3;
        let mut t_ms = frame.time_s * 1e3;
        ui.spacing_mut().slider_width = width.max(120.0);
        let response = ui
            .add(
                egui::Slider::new(&mut t_ms, 0.0..=end * 1e3)
                    .custom_formatter(|v, _| format!("t = {} ms", crate::text::number_to(v, 4)))
                    .custom_parser(|s| {
                        s.trim()
                            .trim_start_matches("t =")
                            .trim_end_matches("ms")
                            .trim()
                            .parse()
                            .ok()
                    }),
            )
            .on_hover_text(format!(
                "Drag to any moment of the record (it pauses); the load leaves at t = {} ms",
                crate::text::number_to(exit_ms, 4)
            ));
        if response.changed() {
            if self.playback.playing {
                self.toggle_play();
            }
            self.send(Command::Seek(t_ms * 1e-3));
        }
    }

    pub(super) fn playback_controls(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            self.play_button(ui);
            self.step_button(ui);
            self.reset_button(ui);
            self.view_kind_button(ui);
        });
        let mut rate = self.playback.slow_motion_ms_per_s;
        let (lo, hi) = SLOW_MOTION_RANGE_MS_PER_S;
        let help = "Milliseconds of the transit per second of wall time: at 10 ms/s a 40 ms transit plays in 4 s; 1000 ms/s is real time. Type a number (\"2\", \"2 ms/s\") or \"real time\".";
        ui.horizontal_wrapped(|ui| {
            let label = ui.label("slow motion").on_hover_text(help);
            let response = ui
                .add(
                    egui::Slider::new(&mut rate, lo..=hi)
                        .logarithmic(true)
                        .custom_formatter(|v, _| rate_text(v))
                        .custom_parser(parse_rate_ms_per_s),
                )
                .labelled_by(label.id)
                .on_hover_text(help);
            if response.changed() {
                self.set_slow_motion(rate);
            }
            if ui
                .button("real time")
                .on_hover_text("1000 ms per second: the transit as fast as it happens")
                .clicked()
            {
                self.set_slow_motion(1000.0);
            }
        });
        ui.horizontal_wrapped(|ui| self.pace_control(ui, None));
        ui.horizontal(|ui| {
            let width = ui.available_width() - 90.0;
            self.scrubber(ui, width);
        });
        if ui
            .checkbox(&mut self.playback.looping, "loop")
            .on_hover_text("Start the transit again when it ends")
            .changed()
        {
            self.send(Command::SetLooping(self.playback.looping));
        }
        self.scale_controls(ui);
    }

    /// The exaggeration (automatic or fixed), the hold, the previous run.
    fn scale_controls(&mut self, ui: &mut Ui) {
        let current = self
            .frame
            .as_ref()
            .map_or(2e4, |f| self.view.exaggeration_of(f));
        ui.horizontal(|ui| {
            let mut auto = self.view.exaggeration == Exaggeration::Auto;
            if ui
                .checkbox(&mut auto, "auto")
                .on_hover_text("Exaggeration chosen for each result: its largest deflection drawn as 8 % of the length")
                .changed()
            {
                self.view.exaggeration = if auto {
                    Exaggeration::Auto
                } else {
                    Exaggeration::Fixed(current)
                };
            }
            let mut factor = current;
            let response = ui
                .add_enabled(
                    !auto,
                    egui::Slider::new(&mut factor, 1.0..=1e7)
                        .logarithmic(true)
                        .custom_formatter(|v, _| format!("×{}", crate::text::grouped(v)))
                        .custom_parser(|s| {
                            s.trim()
                                .trim_start_matches(['×', 'x'])
                                .replace([' ', '\u{2009}'], "")
                                .parse()
                                .ok()
                        }),
                )
                .on_hover_text("Deflections are drawn this many times their size");
            if response.changed() {
                self.view.exaggeration = Exaggeration::Fixed(factor);
            }
        });
        let mut hold = self.view.hold_scale;
        if ui
            .checkbox(&mut hold, "hold the scale")
            .on_hover_text("H: keep the exaggeration and the plot's axes when the scenario changes, so a heavier load bends the beam more on screen (on in presentation mode)")
            .changed()
        {
            self.hold_scale(hold);
        }
        ui.checkbox(&mut self.view.show_previous, "show the run before")
            .on_hover_text("Its shape as a faint outline, its curve faint and dashed: drag a slider and compare");
    }
}
