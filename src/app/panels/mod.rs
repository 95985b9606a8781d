//! The window's panels: the scenario (segments, material, supports, load,
//! observation points, solver, presets), the playback and comparisons, the
//! results, the frequencies with the mode viewer, files, and the 3D view in
//! the middle — one file each. Plain egui over plain state, so that
//! egui_kittest can drive it without a window.
//!
//! Every parameter has a tooltip: its symbol, its unit and what it does,
//! from the registry of fields. A bad value turns its field red with the
//! reason; the last valid scenario keeps running.

mod files;
mod frequencies;
mod load;
mod material;
mod playback;
mod presentation;
mod probes;
mod results;
mod scenario;
mod segments;
mod solver;
mod supports;
mod view;
mod widgets;

use std::path::PathBuf;

use egui::Ui;

use super::editor::ScenarioEditor;
use super::simulation::{Command, Comparisons, DEFAULT_SLOW_MOTION, Frame};
use super::studies::StudyPanel;
use crate::render::OrbitCamera;
use crate::scenario::Scenario;
use widgets::ERROR;

/// What the panels ask the window to do.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    Simulate(Command),
    SaveScenario(PathBuf),
    LoadScenario(PathBuf),
    ExportCsv(PathBuf),
    Screenshot(PathBuf),
    Fullscreen(bool),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Playback {
    pub playing: bool,
    /// Simulated seconds per wall second.
    pub slow_motion: f64,
    pub looping: bool,
    pub auto_exaggeration: bool,
    pub exaggeration: f64,
    pub comparisons: Comparisons,
    pub mode: Option<usize>,
}

impl Default for Playback {
    fn default() -> Self {
        Playback {
            playing: true,
            slow_motion: DEFAULT_SLOW_MOTION,
            looping: true,
            auto_exaggeration: true,
            exaggeration: 2e4,
            comparisons: Comparisons::default(),
            mode: None,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct FilePaths {
    pub scenario: String,
    pub csv: String,
    pub screenshot: String,
}

/// Everything the window's UI shows and changes.
pub struct AppState {
    pub editor: ScenarioEditor,
    pub playback: Playback,
    pub frame: Option<Frame>,
    /// `None`: the default framing.
    pub camera: Option<OrbitCamera>,
    pub files: FilePaths,
    pub status: String,
    pub presentation: bool,
    /// The 3D view's size in pixels, as the central panel last laid it out.
    pub view_size_px: [u32; 2],
    /// A parameter study of the running scenario.
    pub study: StudyPanel,
    actions: Vec<Action>,
}

impl AppState {
    pub fn new(scenario: Scenario) -> AppState {
        AppState {
            editor: ScenarioEditor::new(scenario),
            playback: Playback::default(),
            frame: None,
            camera: None,
            files: FilePaths {
                scenario: "scenario.toml".into(),
                csv: "history.csv".into(),
                screenshot: "stepbeam.png".into(),
            },
            status: String::new(),
            presentation: false,
            view_size_px: [1, 1],
            study: StudyPanel::default(),
            actions: Vec::new(),
        }
    }

    /// The actions asked for since the last call.
    pub fn take_actions(&mut self) -> Vec<Action> {
        std::mem::take(&mut self.actions)
    }

    fn send(&mut self, command: Command) {
        self.actions.push(Action::Simulate(command));
    }

    /// A new scenario from outside (preset, file): shown and run.
    pub fn set_scenario(&mut self, scenario: Scenario) {
        let s = self.editor.replace(scenario);
        self.camera = None;
        self.send(Command::SetScenario(Box::new(s)));
    }

    /// Adds an observation point at x (snapped to a round step of about
    /// L/100), after the ones shown so far (the defaults if none were set).
    pub fn add_probe(&mut self, x_m: f64) {
        let draft = &mut self.editor.draft;
        let length = draft.beam.length_m();
        let snap = 10f64.powf((length / 100.0).log10().floor());
        let x = ((x_m / snap).round() * snap).clamp(0.0, length);
        let mut probes = draft.probe_positions_m();
        if probes.iter().any(|p| (p - x).abs() < 0.5 * snap) {
            return;
        }
        probes.push(x);
        draft.probes_m = probes;
        self.status = format!("observation point added at x = {x} m");
        if let Some(scenario) = self.editor.commit() {
            self.send(Command::SetScenario(Box::new(scenario)));
        }
    }

    /// The whole window: panels around the 3D view. `view` is the texture
    /// the 3D view was drawn to last, if any.
    pub fn ui(&mut self, ui: &mut Ui, view: Option<egui::TextureId>) {
        self.shortcuts(ui.ctx());
        if !self.presentation {
            egui::Panel::top("menu").show(ui, |ui| self.top_bar(ui));
            egui::Panel::bottom("status").show(ui, |ui| self.status_bar(ui));
            egui::Panel::left("scenario")
                .resizable(true)
                .default_size(330.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| self.scenario_panel(ui));
                });
            egui::Panel::right("controls")
                .resizable(true)
                .default_size(300.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| self.control_panel(ui));
                });
        } else {
            // The classroom: the view fills the screen, and the teacher keeps
            // the sliders the class watches the barrel answer.
            egui::Panel::bottom("presentation").show(ui, |ui| self.presentation_bar(ui));
        }
        egui::CentralPanel::default().show(ui, |ui| self.central(ui, view));
    }

    /// Space play/pause, R reset, → one step, F12 screenshot, F11 presentation.
    fn shortcuts(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let (space, r, right, f11, f12) = ctx.input(|i| {
            (
                i.key_pressed(egui::Key::Space),
                i.key_pressed(egui::Key::R),
                i.key_pressed(egui::Key::ArrowRight),
                i.key_pressed(egui::Key::F11),
                i.key_pressed(egui::Key::F12),
            )
        });
        if space {
            self.toggle_play();
        }
        if r {
            self.send(Command::Reset);
        }
        if right {
            self.playback.playing = false;
            self.send(Command::Step);
        }
        if f12 {
            self.actions
                .push(Action::Screenshot(PathBuf::from(&self.files.screenshot)));
        }
        if f11 {
            self.set_presentation(ctx, !self.presentation);
        }
    }

    fn toggle_play(&mut self) {
        self.playback.playing = !self.playback.playing;
        self.send(if self.playback.playing {
            Command::Play
        } else {
            Command::Pause
        });
    }

    /// Presentation: full screen, larger text, panels folded away.
    fn set_presentation(&mut self, ctx: &egui::Context, on: bool) {
        self.presentation = on;
        ctx.set_zoom_factor(if on { 1.6 } else { 1.0 });
        self.actions.push(Action::Fullscreen(on));
    }

    fn top_bar(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.strong("stepbeam");
            ui.separator();
            self.play_button(ui);
            self.step_button(ui);
            self.reset_button(ui);
            ui.separator();
            if ui
                .button("Presentation")
                .on_hover_text("F11: full screen, larger text, panels folded away")
                .clicked()
            {
                self.set_presentation(ui.ctx(), true);
            }
        });
    }

    fn status_bar(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            if self.editor.has_errors() {
                ui.colored_label(
                    ERROR,
                    "The scenario has errors (in red); the last valid one keeps running.",
                );
            } else {
                ui.label(&self.status);
            }
        });
    }

    fn control_panel(&mut self, ui: &mut Ui) {
        ui.heading("Playback");
        self.playback_controls(ui);
        ui.separator();
        ui.heading("Compare with");
        let mut c = self.playback.comparisons;
        ui.checkbox(
            &mut c.gravity_only,
            "the other load model (gravity only / inertial)",
        )
        .on_hover_text("A ghost curve of the same transit under the other load model");
        ui.checkbox(&mut c.euler, "Euler–Bernoulli beam")
            .on_hover_text("A ghost curve of the same transit on an Euler–Bernoulli beam (no shear, no rotary inertia)");
        ui.checkbox(&mut c.fem, "finite elements").on_hover_text(
            "A ghost curve from the finite-element reference (Timoshenko elements, 20 per segment)",
        );
        if c != self.playback.comparisons {
            self.playback.comparisons = c;
            self.send(Command::SetComparisons(c));
        }
        ui.separator();
        ui.heading("Results at exit");
        self.results(ui);
        ui.separator();
        egui::CollapsingHeader::new(egui::RichText::new("Study").heading())
            .id_salt("study")
            .default_open(false)
            .show(ui, |ui| {
                let scenario = self.editor.running.clone();
                if self.study.ui(ui, &scenario) {
                    let ctx = ui.ctx().clone();
                    self.study.start(&scenario, move || ctx.request_repaint());
                }
            });
        ui.separator();
        ui.heading("Natural frequencies");
        self.frequencies(ui);
        ui.separator();
        ui.heading("Files");
        self.files(ui);
    }
}
