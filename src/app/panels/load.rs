//! The load: mass, speed, acceleration (sliders, shared with the
//! presentation bar), start, gravity, load model and kinematics.

use std::ops::RangeInclusive;

use egui::Ui;

use super::widgets::{drag, field_row, slider};
use crate::app::editor::ScenarioEditor;
use crate::dynamics::{Kinematics, LoadModel};
use crate::scenario::{LoadKey, NumberField};

/// A slider of the load: logarithmic over a wide range in the Load panel,
/// linear over the range a lesson uses in the presentation bar.
pub(super) struct LoadSlider {
    pub field: NumberField,
    range: RangeInclusive<f64>,
    logarithmic: bool,
    suffix: &'static str,
    /// The presentation bar's range.
    pub classroom: RangeInclusive<f64>,
}

impl LoadSlider {
    pub(super) fn slider<'a>(
        &self,
        value: &'a mut f64,
    ) -> impl FnOnce(&mut Ui) -> egui::Response + 'a {
        slider(value, self.range.clone(), self.logarithmic, self.suffix)
    }
}

/// Mass, speed and acceleration, in that order.
pub(super) const LOAD_SLIDERS: [LoadSlider; 3] = [
    LoadSlider {
        field: NumberField::Load(LoadKey::Mass),
        range: 0.1..=1000.0,
        logarithmic: true,
        suffix: " kg",
        classroom: 0.0..=100.0,
    },
    LoadSlider {
        field: NumberField::Load(LoadKey::Speed),
        range: 1.0..=2000.0,
        logarithmic: true,
        suffix: " m/s",
        classroom: 10.0..=1000.0,
    },
    LoadSlider {
        field: NumberField::Load(LoadKey::Acceleration),
        range: -2000.0..=20000.0,
        logarithmic: false,
        suffix: " m/s²",
        classroom: 0.0..=2000.0,
    },
];

pub(super) fn load(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let length = editor.draft.beam.length_m().max(1e-3);
    let mut l = editor.draft.load.clone();
    let on_table = l.motion.travel.is_some();
    egui::Grid::new("load").num_columns(2).show(ui, |ui| {
        for (spec, value) in LOAD_SLIDERS.iter().zip([
            &mut l.mass_kg,
            &mut l.motion.speed_m_per_s,
            &mut l.motion.acceleration_m_per_s2,
        ]) {
            if on_table && spec.field != NumberField::Load(LoadKey::Mass) {
                by_travel_curve(ui, spec.field);
                continue;
            }
            changed |= field_row(ui, editor, spec.field, spec.slider(value));
        }
        if on_table {
            by_travel_curve(ui, NumberField::Load(LoadKey::Start));
        } else {
            changed |= field_row(ui, editor, NumberField::Load(LoadKey::Start), slider(&mut l.motion.start_m, 0.0..=length, false, " m"));
        }
        changed |= field_row(ui, editor, NumberField::Load(LoadKey::Gravity), drag(&mut l.gravity_m_per_s2, 0.01, " m/s²"));
        changed |= field_row(ui, editor, NumberField::Load(LoadKey::ContactLength), slider(&mut l.contact_length_m, 0.0..=(0.25 * length), false, " m"));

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

/// A row whose value the travel curve sets.
fn by_travel_curve(ui: &mut Ui, field: NumberField) {
    ui.label(field.spec().label);
    ui.weak("set by the travel curve")
        .on_hover_text("The travel curve (below) gives the load's position, speed and acceleration; clear it to set them here");
    ui.end_row();
}
