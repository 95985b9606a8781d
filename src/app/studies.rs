//! The window's study panel: one parameter of the running scenario swept
//! in the background (a thread of its own, the points in parallel), drawn
//! with egui_plot as the points come in. The same [`Sweep`] as
//! `stepbeam sweep`.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;

use egui::Ui;
use egui_plot::{Line, Plot, PlotPoints, Points};

use crate::analysis::Method;
use crate::scenario::{LoadKey, MaterialKey, Scenario, SegmentKey, SolverKey};
use crate::studies::{Axis, Column, Parameter, Point, Sweep};

/// The points of a study so far, shared with its thread.
#[derive(Default)]
struct Shared {
    points: Mutex<Vec<Point>>,
    cancel: AtomicBool,
    finished: AtomicBool,
    error: Mutex<Option<String>>,
}

/// A study running (or run) in the background.
struct Running {
    shared: Arc<Shared>,
    columns: Vec<Column>,
    parameter: Parameter,
    total: usize,
    thread: Option<JoinHandle<()>>,
}

impl Drop for Running {
    fn drop(&mut self) {
        self.shared.cancel.store(true, Ordering::SeqCst);
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// What the panel asks for and shows.
pub struct StudyPanel {
    parameter: Parameter,
    from: f64,
    to: f64,
    steps: usize,
    /// The result column plotted.
    output: String,
    running: Option<Running>,
    message: String,
}

impl Default for StudyPanel {
    fn default() -> Self {
        StudyPanel {
            parameter: Parameter::Load(LoadKey::Mass),
            from: 5.0,
            to: 100.0,
            steps: 40,
            output: "inertia_coefficient_percent".into(),
            running: None,
            message: String::new(),
        }
    }
}

/// The parameters offered, for a beam of `segments` segments.
fn parameters(segments: usize) -> Vec<Parameter> {
    let mut p: Vec<Parameter> = [
        LoadKey::Mass,
        LoadKey::Speed,
        LoadKey::Acceleration,
        LoadKey::Start,
    ]
    .map(Parameter::Load)
    .into_iter()
    .collect();
    p.push(Parameter::Material(MaterialKey::ShearCoefficient));
    p.extend(
        [
            SolverKey::Modes,
            SolverKey::TimeStep,
            SolverKey::DampingRatio,
        ]
        .map(Parameter::Solver),
    );
    for i in 0..segments {
        p.extend(SegmentKey::GEOMETRY.map(|k| Parameter::Segment(i, k)));
    }
    p
}

impl StudyPanel {
    /// Whether a study is computing.
    pub fn is_running(&self) -> bool {
        self.running
            .as_ref()
            .is_some_and(|r| !r.shared.finished.load(Ordering::SeqCst))
    }

    /// The points computed so far.
    pub fn points_done(&self) -> usize {
        self.running
            .as_ref()
            .map_or(0, |r| r.shared.points.lock().map_or(0, |p| p.len()))
    }

    /// Starts the study on `scenario`; `wake` asks for a repaint.
    pub fn start(&mut self, scenario: &Scenario, wake: impl Fn() + Send + Sync + 'static) {
        self.running = None;
        let values: Vec<f64> = (0..=self.steps)
            .map(|k| self.from + (self.to - self.from) * k as f64 / self.steps.max(1) as f64)
            .map(|v| {
                if self.parameter.is_whole() {
                    v.round()
                } else {
                    v
                }
            })
            .collect();
        let mut values = values;
        values.dedup();
        let axis = Axis {
            parameter: self.parameter,
            values,
        };
        let method = Method::TransferMatrix(scenario.solver.theory);
        let sweep = match Sweep::new(scenario.clone(), method, vec![axis]) {
            Ok(s) => s,
            Err(e) => {
                self.message = e.to_string();
                return;
            }
        };
        self.message.clear();
        let shared = Arc::new(Shared::default());
        let columns = sweep.columns();
        let total = sweep.len();
        let thread_shared = shared.clone();
        let thread = std::thread::Builder::new()
            .name("stepbeam study".into())
            .spawn(move || {
                let s = &thread_shared;
                let result = sweep.run(
                    &|p| {
                        if let Ok(mut points) = s.points.lock() {
                            points.push(p.clone());
                        }
                        wake();
                    },
                    &s.cancel,
                );
                if let (Err(e), Ok(mut error)) = (result, s.error.lock()) {
                    *error = Some(e.to_string());
                }
                s.finished.store(true, Ordering::SeqCst);
                wake();
            })
            .ok();
        self.running = Some(Running {
            shared,
            columns,
            parameter: self.parameter,
            total,
            thread,
        });
    }

    pub fn stop(&mut self) {
        if let Some(r) = &self.running {
            r.shared.cancel.store(true, Ordering::SeqCst);
        }
    }

    /// The panel: what to vary and over what, what to plot, run and stop,
    /// and the plot. Returns whether a study should start on the running
    /// scenario (the caller has it, and the repaint hook).
    pub fn ui(&mut self, ui: &mut Ui, scenario: &Scenario) -> bool {
        let mut start = false;
        let offered = parameters(scenario.beam.segments.len());
        egui::Grid::new("study").num_columns(2).show(ui, |ui| {
            let label = ui.label("vary").on_hover_text(
                "The parameter the study changes, from the running scenario; the CLI's \
                 `stepbeam sweep` varies up to two",
            );
            let before = self.parameter;
            egui::ComboBox::from_id_salt("study parameter")
                .selected_text(self.parameter.axis_label())
                .show_ui(ui, |ui| {
                    for p in &offered {
                        ui.selectable_value(&mut self.parameter, *p, p.axis_label());
                    }
                })
                .response
                .labelled_by(label.id);
            if self.parameter != before {
                // A range around the scenario's value.
                let v = self.parameter.get(scenario);
                let v = if v.is_finite() && v != 0.0 { v } else { 1.0 };
                (self.from, self.to) = if self.parameter == Parameter::Solver(SolverKey::Modes) {
                    (1.0, 24.0)
                } else {
                    (0.5 * v, 2.0 * v)
                };
            }
            ui.end_row();
            let speed = 0.01 * self.from.abs().max(self.to.abs()).max(1e-6);
            let label = ui.label("from").on_hover_text("The first value");
            ui.add(
                egui::DragValue::new(&mut self.from)
                    .speed(speed)
                    .max_decimals(6),
            )
            .labelled_by(label.id);
            ui.end_row();
            let label = ui.label("to").on_hover_text("The last value");
            ui.add(
                egui::DragValue::new(&mut self.to)
                    .speed(speed)
                    .max_decimals(6),
            )
            .labelled_by(label.id);
            ui.end_row();
            let label = ui.label("steps").on_hover_text("Points − 1, evenly spaced");
            ui.add(egui::DragValue::new(&mut self.steps).range(1..=2000))
                .labelled_by(label.id);
            ui.end_row();
            let label = ui
                .label("plot")
                .on_hover_text("The result drawn against the parameter");
            let columns = self
                .running
                .as_ref()
                .map(|r| r.columns.clone())
                .unwrap_or_else(|| preview_columns(scenario));
            let selected = columns
                .iter()
                .find(|c| c.name == self.output)
                .map_or(self.output.clone(), |c| c.label.clone());
            egui::ComboBox::from_id_salt("study output")
                .selected_text(selected)
                .width(220.0)
                .show_ui(ui, |ui| {
                    for c in &columns {
                        ui.selectable_value(&mut self.output, c.name.clone(), &c.label);
                    }
                })
                .response
                .labelled_by(label.id);
            ui.end_row();
        });
        ui.horizontal(|ui| {
            if self.is_running() {
                if ui
                    .button("Stop")
                    .on_hover_text("Keep the points done")
                    .clicked()
                {
                    self.stop();
                }
            } else if ui
                .button("Run study")
                .on_hover_text("Sweep the parameter in the background; the plot fills in")
                .clicked()
            {
                start = true;
            }
            if let Some(r) = &self.running {
                ui.label(format!("{} of {} points", self.points_done(), r.total));
            }
        });
        if !self.message.is_empty() {
            ui.colored_label(egui::Color32::from_rgb(200, 30, 30), &self.message);
        }
        if let Some(r) = &self.running
            && let Ok(error) = r.shared.error.lock()
            && let Some(e) = error.as_ref()
        {
            ui.colored_label(egui::Color32::from_rgb(200, 30, 30), e);
        }
        self.plot(ui);
        start
    }

    fn plot(&self, ui: &mut Ui) {
        let Some(r) = &self.running else {
            return;
        };
        let Some(k) = r.columns.iter().position(|c| c.name == self.output) else {
            return;
        };
        let mut xy: Vec<[f64; 2]> = r
            .shared
            .points
            .lock()
            .map(|points| {
                points
                    .iter()
                    .map(|p| [p.values[0], p.outputs[k]])
                    .filter(|v| v[1].is_finite())
                    .collect()
            })
            .unwrap_or_default();
        xy.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let label = r.columns[k].label.clone();
        Plot::new("study plot")
            .height(220.0)
            .x_axis_label(r.parameter.axis_label())
            .y_axis_label(label.clone())
            .show(ui, |plot| {
                plot.line(Line::new(label.clone(), PlotPoints::from(xy.clone())));
                plot.points(Points::new("points", PlotPoints::from(xy)).radius(2.5));
            });
    }
}

/// The result columns of a sweep of the scenario (before one has run).
fn preview_columns(scenario: &Scenario) -> Vec<Column> {
    let axis = Axis {
        parameter: Parameter::Load(LoadKey::Mass),
        values: vec![scenario.load.mass_kg],
    };
    Sweep::new(
        scenario.clone(),
        Method::TransferMatrix(scenario.solver.theory),
        vec![axis],
    )
    .map(|s| s.columns())
    .unwrap_or_default()
}
