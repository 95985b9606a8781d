//! The material: E, ν, ρ and k (or Cowper's).

use egui::Ui;

use super::widgets::{drag, field_row, problem};
use crate::app::editor::ScenarioEditor;
use crate::model::{Material, ShearCoefficient};
use crate::scenario::{MaterialKey, NumberField};

pub(super) fn material(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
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
        if field_row(ui, editor, NumberField::Material(MaterialKey::YoungsModulus), drag(&mut e_gpa, 1.0, " GPa")) {
            m.youngs_modulus_pa = e_gpa * 1e9;
            changed = true;
        }
        changed |= field_row(ui, editor, NumberField::Material(MaterialKey::PoissonRatio), drag(&mut m.poisson_ratio, 0.005, ""));
        changed |= field_row(ui, editor, NumberField::Material(MaterialKey::Density), drag(&mut m.density_kg_per_m3, 10.0, " kg/m³"));
        let label = ui.label("shear factor k").on_hover_text("k — shear correction factor (–): the paper uses 3/4; Cowper's value depends on d/D and ν");
        ui.horizontal(|ui| {
            changed |= ui.checkbox(&mut cowper, "Cowper").labelled_by(label.id).changed();
            changed |= ui
                .add_enabled(!cowper, egui::DragValue::new(&mut k).speed(0.005).range(0.0..=1.5))
                .labelled_by(label.id)
                .changed();
        });
        ui.end_row();
        if let Some(e) = editor.error(&NumberField::Material(MaterialKey::ShearCoefficient).path()) {
            ui.label("");
            problem(ui, &e.reason);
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
