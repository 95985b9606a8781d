//! The window's panels: the scenario (segments, material, supports, load,
//! solver, presets), the playback and comparisons, the frequencies with the
//! mode viewer, the results, files, and the 3D view in the middle. Plain
//! egui over plain state, so that egui_kittest can drive it without a window.
//!
//! Every parameter has a tooltip: its symbol, its unit, and what it does.
//! A bad value turns its field red with the reason; the last valid scenario
//! keeps running.

use std::ops::RangeInclusive;
use std::path::PathBuf;
use std::sync::Arc;

use egui::{Color32, RichText, Sense, SliderClamping, Stroke, Ui, vec2};

use super::editor::ScenarioEditor;
use super::simulation::{Command, Comparisons, DEFAULT_SLOW_MOTION, Frame};
use super::studies::StudyPanel;
use super::view::scene_of;
use crate::dynamics::{Kinematics, LoadModel, MovingLoad};
use crate::model::{BeamTheory, Material, Segment, ShearCoefficient, Support};
use crate::present::{beam_geometry, transit_exaggeration};
use crate::render::{FrameLayout, OrbitCamera, beam_x_at, probe_label};
use crate::scenario::{Draft, PRESETS, Scenario};

const ERROR: Color32 = Color32::from_rgb(200, 30, 30);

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

    /// Play, reset, the load's mass, speed and acceleration, and λ_I.
    fn presentation_bar(&mut self, ui: &mut Ui) {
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
                let label = ui.label(spec.label).on_hover_text(spec.help);
                let response = spec.slider(value)(ui)
                    .labelled_by(label.id)
                    .on_hover_text(spec.help);
                changed |= response.changed();
                if let Some(e) = self.editor.error(spec.path) {
                    problem = Some(format!("{}: {}", spec.label, e.reason));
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

    fn scenario_panel(&mut self, ui: &mut Ui) {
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

    fn presets(&mut self, ui: &mut Ui) {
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

    /// Play or pause, as Space does.
    fn play_button(&mut self, ui: &mut Ui) {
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
    fn step_button(&mut self, ui: &mut Ui) {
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
    fn reset_button(&mut self, ui: &mut Ui) {
        if ui
            .button("Reset")
            .on_hover_text("R: back to t = 0")
            .clicked()
        {
            self.send(Command::Reset);
        }
    }

    fn playback_controls(&mut self, ui: &mut Ui) {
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
            let curves = super::view::curves(frame.analysis.scenario.load.model, frame.comparisons);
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

    fn results(&mut self, ui: &mut Ui) {
        let Some(frame) = &self.frame else {
            ui.label("computing…");
            return;
        };
        let p = &frame.analysis;
        let (inertial_exit, gravity_exit) =
            (p.exit(LoadModel::Inertial), p.exit(LoadModel::GravityOnly));
        // A held right end has no deflection to report, only 0 and rounding.
        let deflection = |y: f64| {
            if p.muzzle_moves() {
                format!("{:.4} µm", y * 1e6)
            } else {
                "— (right end held)".into()
            }
        };
        egui::Grid::new("results").num_columns(2).striped(true).show(ui, |ui| {
            ui.label("deflection, inertial").on_hover_text("y_I: muzzle deflection at exit under the inertial load (+ along gravity)");
            ui.label(deflection(inertial_exit.deflection_m));
            ui.end_row();
            ui.label("deflection, gravity only").on_hover_text("y_g: the same under gravity alone (a moving constant force)");
            ui.label(deflection(gravity_exit.deflection_m));
            ui.end_row();
            ui.label("inertia coefficient λ_I").on_hover_text("λ_I = |y_I − y_g| / |y_g| (paper Eq. 38): how much the load's inertia matters");
            ui.label(p.inertia_coefficient_percent().map_or("—".into(), |l| format!("{l:.3} %")));
            ui.end_row();
            let shown = p.exit(p.scenario.load.model);
            ui.label("muzzle slope").on_hover_text("∂y/∂x at the muzzle as the load leaves");
            ui.label(format!("{:.4} µrad", shown.slope_rad * 1e6));
            ui.end_row();
            ui.label("launch-angle disturbance").on_hover_text("Muzzle slope plus transverse velocity over exit speed: where the load points as it leaves");
            ui.label(format!("{:.5} mrad", shown.launch_angle_disturbance_rad() * 1e3));
            ui.end_row();
            ui.label("exit time");
            ui.label(format!("{:.3} ms", p.shown().exit_time_s * 1e3));
            ui.end_row();
            for s in p.probes.iter().map(|probe| probe.summary(p.scenario.load.model)) {
                let (unit, scale) = if s.max_abs_deflection_m >= 1e-3 { ("mm", 1e3) } else { ("µm", 1e6) };
                ui.label(format!("max |y| at {}", probe_label(s.x_m)))
                    .on_hover_text("The largest deflection at this point over the transit (and the free vibration after it), and when. Fields at a point add the static share of the modes left out (mode-acceleration method), so at the muzzle this can differ slightly from the plain modal sum above");
                ui.label(format!("{:.4} {unit} at {:.2} ms", s.max_abs_deflection_m * scale, s.time_of_max_s * 1e3));
                ui.end_row();
                ui.label("   dynamic amplification")
                    .on_hover_text("Largest dynamic deflection over the largest static one, with the load's weight standing anywhere on its path (exact static solution)");
                ui.label(s.dynamic_amplification.map_or("— (not held statically)".into(), |d| format!("{d:.4}")));
                ui.end_row();
            }
        });
    }

    fn frequencies(&mut self, ui: &mut Ui) {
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
            self.playback.mode = mode;
            self.send(Command::ShowMode(mode));
        }
    }

    fn files(&mut self, ui: &mut Ui) {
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

    /// The 3D view and plot, as drawn by the renderer into `view`; drag to
    /// orbit, scroll to zoom, double-click for the default camera.
    fn central(&mut self, ui: &mut Ui, view: Option<egui::TextureId>) {
        let size = ui.available_size();
        let ppp = ui.ctx().pixels_per_point();
        self.view_size_px = [
            (size.x * ppp).round().max(1.0) as u32,
            (size.y * ppp).round().max(1.0) as u32,
        ];
        let response = match view {
            Some(texture) => ui.add(
                egui::Image::new(egui::load::SizedTexture::new(texture, size))
                    .sense(Sense::click_and_drag()),
            ),
            None => {
                let (rect, response) = ui.allocate_exact_size(size, Sense::click_and_drag());
                ui.painter().text(
                    rect.center(),
                    egui::Align2::CENTER_CENTER,
                    "starting…",
                    egui::FontId::proportional(16.0),
                    ui.visuals().text_color(),
                );
                response
            }
        };
        if self.presentation {
            let corner = response.rect.right_top() + vec2(-150.0, 8.0);
            if ui
                .put(
                    egui::Rect::from_min_size(corner, vec2(142.0, 24.0)),
                    egui::Button::new("Leave presentation"),
                )
                .clicked()
            {
                self.set_presentation(ui.ctx(), false);
            }
        }
        let Some(frame) = &self.frame else {
            return;
        };
        let geometry = beam_geometry(&frame.analysis.scenario.beam);
        let layout = FrameLayout::new(self.view_size_px, ppp);
        let shape = layout.view_shape();
        // Framed only when a drag or a scroll takes the camera over.
        let (length_m, diameter_m) = (geometry.length_m(), geometry.max_outer_diameter_m());
        let default = move || OrbitCamera::framing(length_m, diameter_m, shape);
        if response.double_clicked() {
            self.camera = None;
        } else if response.clicked()
            && let Some(pointer) = response.interact_pointer_pos()
        {
            // A click on the beam adds an observation point there.
            let exaggeration =
                (!self.playback.auto_exaggeration).then_some(self.playback.exaggeration);
            let scene = scene_of(frame, self.camera, exaggeration, shape);
            let local = (pointer - response.rect.min).to_pos2();
            if let Some(x) = beam_x_at(&scene, &layout, local, 6.0) {
                self.add_probe(x);
            }
        } else if response.dragged() {
            let d = response.drag_delta();
            self.camera.get_or_insert_with(default).orbit(d.x, d.y);
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.camera
                    .get_or_insert_with(default)
                    .zoom((-scroll * 0.002).exp());
            }
        }
    }
}

/// Label (with its tooltip) and widget in a grid row, a red frame and the
/// reason under it when the field has a problem. Returns whether it changed.
fn row(
    ui: &mut Ui,
    editor: &ScenarioEditor,
    path: &str,
    label: &str,
    help: &str,
    add: impl FnOnce(&mut Ui) -> egui::Response,
) -> bool {
    let label = ui.label(label).on_hover_text(help);
    let response = add(ui).labelled_by(label.id).on_hover_text(help);
    let changed = response.changed();
    ui.end_row();
    if let Some(e) = editor.error(path) {
        ui.painter().rect_stroke(
            response.rect.expand(2.0),
            2.0,
            Stroke::new(1.5, ERROR),
            egui::StrokeKind::Outside,
        );
        ui.label("");
        ui.label(RichText::new(&e.reason).color(ERROR).small());
        ui.end_row();
    }
    changed
}

fn drag(value: &mut f64, speed: f64, suffix: &str) -> impl FnOnce(&mut Ui) -> egui::Response {
    let suffix = suffix.to_string();
    move |ui| {
        ui.add(
            egui::DragValue::new(value)
                .speed(speed)
                .suffix(suffix)
                .max_decimals(6),
        )
    }
}

fn slider(
    value: &mut f64,
    range: RangeInclusive<f64>,
    log: bool,
    suffix: &str,
) -> impl FnOnce(&mut Ui) -> egui::Response {
    let suffix = suffix.to_string();
    move |ui| {
        ui.add(
            egui::Slider::new(value, range)
                .logarithmic(log)
                .clamping(SliderClamping::Never)
                .suffix(suffix),
        )
    }
}

fn segments_table(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let mut remove = None;
    let mut swap = None;
    let count = editor.draft.beam.segments.len();
    egui::Grid::new("segments")
        .num_columns(5)
        .striped(true)
        .show(ui, |ui| {
            ui.label("#");
            ui.label("length L")
                .on_hover_text("L — segment length (m), from the breech side");
            ui.label("bore d")
                .on_hover_text("d — inner diameter (m), 0 for a solid section");
            ui.label("outer D").on_hover_text("D — outer diameter (m)");
            ui.label("");
            ui.end_row();
            for i in 0..count {
                let n = i + 1;
                ui.label(format!("{n}"));
                let mut any = false;
                for (key, help) in [
                    ("length", "L — segment length (m)"),
                    (
                        "inner_diameter",
                        "d — inner (bore) diameter (m); 0 for a solid section",
                    ),
                    (
                        "outer_diameter",
                        "D — outer diameter (m); the section's I grows as D⁴ − d⁴",
                    ),
                ] {
                    let path = format!("segment.{n}.{key}");
                    let s = &mut editor.draft.beam.segments[i];
                    let value = match key {
                        "length" => &mut s.length_m,
                        "inner_diameter" => &mut s.inner_diameter_m,
                        _ => &mut s.outer_diameter_m,
                    };
                    let response = ui
                        .add(
                            egui::DragValue::new(value)
                                .speed(0.002)
                                .suffix(" m")
                                .max_decimals(4),
                        )
                        .on_hover_text(help);
                    // The accessible name of the cell: "segment 2 length".
                    let name = format!("segment {n} {}", key.replace('_', " "));
                    response.widget_info(|| {
                        egui::WidgetInfo::labeled(egui::Role::SpinButton, true, &name)
                    });
                    any |= response.changed();
                    if editor.error(&path).is_some() {
                        ui.painter().rect_stroke(
                            response.rect.expand(2.0),
                            2.0,
                            Stroke::new(1.5, ERROR),
                            egui::StrokeKind::Outside,
                        );
                    }
                }
                ui.horizontal(|ui| {
                    if ui
                        .small_button("up")
                        .on_hover_text("Move towards the breech")
                        .clicked()
                        && i > 0
                    {
                        swap = Some((i - 1, i));
                    }
                    if ui
                        .small_button("down")
                        .on_hover_text("Move towards the muzzle")
                        .clicked()
                        && i + 1 < count
                    {
                        swap = Some((i, i + 1));
                    }
                    if ui
                        .small_button("×")
                        .on_hover_text("Remove this segment")
                        .clicked()
                    {
                        remove = Some(i);
                    }
                });
                ui.end_row();
                for key in ["length", "inner_diameter", "outer_diameter"] {
                    if let Some(e) = editor.error(&format!("segment.{n}.{key}")) {
                        ui.label("");
                        ui.label(
                            RichText::new(format!("{key}: {}", e.reason))
                                .color(ERROR)
                                .small(),
                        );
                        ui.end_row();
                    }
                }
                changed |= any;
            }
        });
    let segments = &mut editor.draft.beam.segments;
    if let Some((a, b)) = swap {
        segments.swap(a, b);
        changed = true;
    }
    if let Some(i) = remove {
        segments.remove(i);
        changed = true;
    }
    if ui
        .button("+ Add a segment")
        .on_hover_text("A copy of the last segment at the muzzle end")
        .clicked()
    {
        let next = segments.last().copied().unwrap_or(Segment {
            length_m: 0.5,
            inner_diameter_m: 0.1,
            outer_diameter_m: 0.2,
            material: editor.draft.material,
        });
        segments.push(next);
        changed = true;
    }
    changed
}

/// A side view of the draft: each segment's outer and bore outline, to scale
/// in diameter (lengths scaled to the width).
fn sketch(ui: &mut Ui, scenario: &Scenario) {
    let width = ui.available_width().min(300.0);
    let (rect, _) = ui.allocate_exact_size(vec2(width, 60.0), Sense::hover());
    let segments = &scenario.beam.segments;
    let length: f64 = segments.iter().map(|s| s.length_m).sum();
    let diameter = segments
        .iter()
        .map(|s| s.outer_diameter_m)
        .fold(0.0, f64::max);
    if !(length > 0.0 && diameter > 0.0) {
        return;
    }
    let painter = ui.painter_at(rect);
    let sx = rect.width() as f64 / length;
    let sy = (rect.height() as f64 - 6.0) / diameter;
    let mid = rect.center().y;
    let mut x = 0.0;
    for s in segments {
        if !(s.length_m > 0.0 && s.outer_diameter_m > 0.0) {
            continue;
        }
        let x0 = rect.left() + (x * sx) as f32;
        let x1 = rect.left() + ((x + s.length_m) * sx) as f32;
        let ro = (0.5 * s.outer_diameter_m * sy) as f32;
        let ri = (0.5 * s.inner_diameter_m.max(0.0) * sy) as f32;
        painter.rect_filled(
            egui::Rect::from_min_max(egui::pos2(x0, mid - ro), egui::pos2(x1, mid + ro)),
            0.0,
            Color32::from_rgb(150, 158, 170),
        );
        if ri > 0.0 {
            painter.rect_filled(
                egui::Rect::from_min_max(egui::pos2(x0, mid - ri), egui::pos2(x1, mid + ri)),
                0.0,
                Color32::from_rgb(235, 238, 242),
            );
        }
        x += s.length_m;
    }
}

fn material(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let old = editor.draft.material;
    let mut m: Material = old;
    let mut changed = false;
    let mut cowper = matches!(m.shear_coefficient, ShearCoefficient::Cowper);
    let mut k = match m.shear_coefficient {
        ShearCoefficient::Value(k) => k,
        ShearCoefficient::Cowper => 0.75,
    };
    egui::Grid::new("material").num_columns(2).show(ui, |ui| {
        // Shown in GPa, kept in Pa; written back only when edited, as the
        // round trip through GPa is not exact.
        let mut e_gpa = m.youngs_modulus_pa * 1e-9;
        if row(ui, editor, "material.youngs_modulus", "Young's modulus E", "E — Young's modulus (GPa here, Pa in files): the steel's stiffness; frequencies grow as √E", drag(&mut e_gpa, 1.0, " GPa")) {
            m.youngs_modulus_pa = e_gpa * 1e9;
            changed = true;
        }
        changed |= row(ui, editor, "material.poisson_ratio", "Poisson's ratio ν", "ν — Poisson's ratio (–), in (−1, 0.5): sets the shear modulus G = E/(2(1+ν))", drag(&mut m.poisson_ratio, 0.005, ""));
        changed |= row(ui, editor, "material.density", "density ρ", "ρ — density (kg/m³): the mass per length μ = ρA and the rotary inertia ρI", drag(&mut m.density_kg_per_m3, 10.0, " kg/m³"));
        let label = ui.label("shear factor k").on_hover_text("k — shear correction factor (–): the paper uses 3/4; Cowper's value depends on d/D and ν");
        ui.horizontal(|ui| {
            changed |= ui.checkbox(&mut cowper, "Cowper").labelled_by(label.id).changed();
            changed |= ui
                .add_enabled(!cowper, egui::DragValue::new(&mut k).speed(0.005).range(0.0..=1.5))
                .labelled_by(label.id)
                .changed();
        });
        ui.end_row();
        if let Some(e) = editor.error("material.shear_coefficient") {
            ui.label("");
            ui.label(RichText::new(&e.reason).color(ERROR).small());
            ui.end_row();
        }
    });
    m.shear_coefficient = if cowper {
        ShearCoefficient::Cowper
    } else {
        ShearCoefficient::Value(k)
    };
    if m != old {
        // Segments that used the shared material follow it.
        for s in &mut editor.draft.beam.segments {
            if s.material == old {
                s.material = m;
            }
        }
        editor.draft.material = m;
    }
    changed
}

fn supports(ui: &mut Ui, scenario: &mut Scenario) -> bool {
    let mut changed = false;
    egui::Grid::new("supports").num_columns(2).show(ui, |ui| {
        for (label, help, support) in [
            ("breech (x = 0)", "The support at the left end: clamped holds y and θ, pinned y, sliding θ; free holds nothing", &mut scenario.beam.supports.left),
            ("muzzle (x = L)", "The support at the right end: clamped holds y and θ, pinned y, sliding θ; free holds nothing", &mut scenario.beam.supports.right),
        ] {
            let l = ui.label(label).on_hover_text(help);
            egui::ComboBox::from_id_salt(label)
                .selected_text(support.name())
                .show_ui(ui, |ui| {
                    for s in Support::ALL {
                        changed |= ui.selectable_value(support, s, s.name()).changed();
                    }
                })
                .response
                .labelled_by(l.id);
            ui.end_row();
        }
    });
    changed
}

/// A slider of the load, the same in the Load panel and the presentation bar.
struct LoadSlider {
    path: &'static str,
    label: &'static str,
    help: &'static str,
    range: RangeInclusive<f64>,
    logarithmic: bool,
    suffix: &'static str,
}

impl LoadSlider {
    fn slider<'a>(&self, value: &'a mut f64) -> impl FnOnce(&mut Ui) -> egui::Response + 'a {
        slider(value, self.range.clone(), self.logarithmic, self.suffix)
    }
}

const MASS: LoadSlider = LoadSlider {
    path: "load.mass",
    label: "mass m",
    help: "m — mass of the moving load (kg): its weight mg drives the beam, its inertia changes the answer",
    range: 0.1..=1000.0,
    logarithmic: true,
    suffix: " kg",
};
const SPEED: LoadSlider = LoadSlider {
    path: "load.speed",
    label: "speed v₀",
    help: "v₀ — speed at the start (m/s): faster loads leave before the beam can follow",
    range: 1.0..=2000.0,
    logarithmic: true,
    suffix: " m/s",
};
const ACCELERATION: LoadSlider = LoadSlider {
    path: "load.acceleration",
    label: "acceleration a",
    help: "a — constant acceleration (m/s²): a gun's projectile accelerates down the bore",
    range: -2000.0..=20000.0,
    logarithmic: false,
    suffix: " m/s²",
};

/// The load's sliders, each with the value it moves.
fn load_sliders(load: &mut MovingLoad) -> [(&'static LoadSlider, &mut f64); 3] {
    [
        (&MASS, &mut load.mass_kg),
        (&SPEED, &mut load.motion.speed_m_per_s),
        (&ACCELERATION, &mut load.motion.acceleration_m_per_s2),
    ]
}

fn load(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let length = editor.draft.beam.length_m().max(1e-3);
    let mut l = editor.draft.load;
    egui::Grid::new("load").num_columns(2).show(ui, |ui| {
        for (spec, value) in load_sliders(&mut l) {
            changed |= row(ui, editor, spec.path, spec.label, spec.help, spec.slider(value));
        }
        changed |= row(ui, editor, "load.start", "start s₀", "s₀ — where the load starts (m from the breech)", slider(&mut l.motion.start_m, 0.0..=length, false, " m"));
        changed |= row(ui, editor, "load.gravity", "gravity g", "g — gravitational acceleration (m/s²); y is positive along it", drag(&mut l.gravity_m_per_s2, 0.01, " m/s²"));
        let label = ui.label("model").on_hover_text("Inertial: gravity plus the transverse, Coriolis, centripetal and tangential inertia of the mass. Gravity only: a moving constant force.");
        egui::ComboBox::from_id_salt("load model")
            .selected_text(match l.model {
                LoadModel::Inertial => "inertial",
                LoadModel::GravityOnly => "gravity only",
            })
            .show_ui(ui, |ui| {
                changed |= ui.selectable_value(&mut l.model, LoadModel::Inertial, "inertial").changed();
                changed |= ui.selectable_value(&mut l.model, LoadModel::GravityOnly, "gravity only").changed();
            })
            .response
            .labelled_by(label.id);
        ui.end_row();
        let label = ui.label("kinematics").on_hover_text("Which slope the path follows in the Coriolis and tangential terms: the section rotation θ (the paper) or the centreline slope y′");
        egui::ComboBox::from_id_salt("kinematics")
            .selected_text(l.kinematics.name())
            .show_ui(ui, |ui| {
                changed |= ui.selectable_value(&mut l.kinematics, Kinematics::Paper, "paper").changed();
                changed |= ui.selectable_value(&mut l.kinematics, Kinematics::Centreline, "centreline").changed();
            })
            .response
            .labelled_by(label.id);
        ui.end_row();
    });
    editor.draft.load = l;
    changed
}

/// The observation points: each one's x, a button to remove it, one to add
/// a point; the defaults (free end, else midspan) while none are set.
fn probes(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let length = editor.draft.beam.length_m().max(1e-3);
    if editor.draft.probes_m.is_empty() {
        let defaults: Vec<String> = editor
            .draft
            .probe_positions_m()
            .iter()
            .map(|&x| probe_label(x))
            .collect();
        ui.label(format!("the default: {}", defaults.join(", ")))
            .on_hover_text("With none set: the free end if there is one, else midspan");
    }
    let mut remove = None;
    let count = editor.draft.probes_m.len();
    for i in 0..count {
        let field = format!("probes.{}", i + 1);
        let problem = editor.error(&field).map(|e| e.reason.clone());
        ui.horizontal(|ui| {
            ui.label(format!("P{}", i + 1));
            let response = ui
                .add(
                    egui::DragValue::new(&mut editor.draft.probes_m[i])
                        .speed(length / 500.0)
                        .suffix(" m")
                        .max_decimals(4),
                )
                .on_hover_text("x — metres from the left end; the history, envelope and amplification are read here");
            if problem.is_some() {
                ui.painter().rect_stroke(
                    response.rect.expand(1.0),
                    2.0,
                    Stroke::new(1.5, ERROR),
                    egui::StrokeKind::Outside,
                );
            }
            changed |= response.changed();
            if ui.small_button("×").on_hover_text("Remove this point").clicked() {
                remove = Some(i);
            }
        });
        if let Some(reason) = problem {
            ui.colored_label(ERROR, reason);
        }
    }
    if let Some(i) = remove {
        editor.draft.probes_m.remove(i);
        changed = true;
    }
    ui.horizontal(|ui| {
        if ui
            .button("Add")
            .on_hover_text("A point at midspan, to drag where you want it")
            .clicked()
        {
            let mut probes = editor.draft.probe_positions_m();
            probes.push(0.5 * length);
            editor.draft.probes_m = probes;
            changed = true;
        }
        ui.weak("or click on the beam");
    });
    changed
}

fn solver(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let mut s = editor.draft.solver;
    let mut modes = s.mode_count as f64;
    egui::Grid::new("solver").num_columns(2).show(ui, |ui| {
        let label = ui.label("theory").on_hover_text(
            "Timoshenko includes shear deformation and rotary inertia; Euler–Bernoulli does not",
        );
        egui::ComboBox::from_id_salt("theory")
            .selected_text(s.theory.name())
            .show_ui(ui, |ui| {
                changed |= ui
                    .selectable_value(&mut s.theory, BeamTheory::Timoshenko, "timoshenko")
                    .changed();
                changed |= ui
                    .selectable_value(&mut s.theory, BeamTheory::Euler, "euler")
                    .changed();
            })
            .response
            .labelled_by(label.id);
        ui.end_row();
        changed |= row(
            ui,
            editor,
            "solver.modes",
            "modes n",
            "n — number of natural modes in the modal sum (–)",
            drag(&mut modes, 0.1, ""),
        );
        changed |= row(
            ui,
            editor,
            "solver.time_step",
            "time step Δt",
            "Δt — Newmark time step (s); the last step before the exit is shortened to land on it",
            drag(&mut s.transit.time_step_s, 1e-6, " s"),
        );
        changed |= row(
            ui,
            editor,
            "solver.beta",
            "Newmark β",
            "β — Newmark parameter (–): 1/4 is the unconditionally stable average acceleration",
            drag(&mut s.transit.newmark.beta, 0.005, ""),
        );
        changed |= row(
            ui,
            editor,
            "solver.gamma",
            "Newmark γ",
            "γ — Newmark parameter (–): 1/2 adds no numerical damping",
            drag(&mut s.transit.newmark.gamma, 0.005, ""),
        );
        changed |= row(
            ui,
            editor,
            "solver.damping_ratio",
            "damping ζ",
            "ζ — modal damping ratio (–) of every mode; the paper has none",
            drag(&mut s.transit.damping_ratio, 0.001, ""),
        );
        changed |= row(
            ui,
            editor,
            "solver.free_vibration",
            "after exit",
            "How long to follow the free vibration after the load leaves (s)",
            drag(&mut s.transit.free_vibration_s, 0.001, " s"),
        );
    });
    s.mode_count = modes.round().max(0.0) as usize;
    editor.draft.solver = s;
    changed
}

/// How far `value` is from `reference`, in per cent (none for a rigid-body
/// mode, whose reference is 0).
fn percent_from(value: f64, reference: f64) -> Option<f64> {
    (reference > 0.0).then(|| 100.0 * (value - reference) / reference)
}
