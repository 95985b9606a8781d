//! The solver: theory, modes, Δt, Newmark's β and γ, damping, free vibration.

use egui::Ui;

use super::widgets::{drag, field_row, whole};
use crate::app::editor::ScenarioEditor;
use crate::model::BeamTheory;
use crate::scenario::{NumberField, SolverKey};

pub(super) fn solver(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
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
        changed |= field_row(
            ui,
            editor,
            NumberField::Solver(SolverKey::Modes),
            whole(&mut modes),
        );
        changed |= field_row(
            ui,
            editor,
            NumberField::Solver(SolverKey::TimeStep),
            drag(&mut s.transit.time_step_s, 1e-6, " s"),
        );
        changed |= field_row(
            ui,
            editor,
            NumberField::Solver(SolverKey::Beta),
            drag(&mut s.transit.newmark.beta, 0.005, ""),
        );
        changed |= field_row(
            ui,
            editor,
            NumberField::Solver(SolverKey::Gamma),
            drag(&mut s.transit.newmark.gamma, 0.005, ""),
        );
        changed |= field_row(
            ui,
            editor,
            NumberField::Solver(SolverKey::DampingRatio),
            drag(&mut s.transit.damping_ratio, 0.001, ""),
        );
        changed |= field_row(
            ui,
            editor,
            NumberField::Solver(SolverKey::FreeVibration),
            drag(&mut s.transit.free_vibration_s, 0.001, " s"),
        );
    });
    s.mode_count = modes.round().max(0.0) as usize;
    editor.draft.solver = s;
    changed
}
