//! What the load carries and what follows it: a sprung mass on a spring
//! and damper (a moving oscillator), and a table of followers (a train of
//! axles), each row its offset behind the lead and its mass.

use egui::Ui;

use super::widgets::{drag, field_row, finish_rows, number_cell, remove_button};
use crate::app::editor::ScenarioEditor;
use crate::dynamics::{Follower, MAX_FOLLOWERS};
use crate::scenario::{FollowerKey, LoadKey, NumberField};

/// The bore's elevation and the beam's own weight; whether they changed.
pub(super) fn gravity(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let mut l = editor.draft.load.clone();
    egui::Grid::new("gravity").num_columns(2).show(ui, |ui| {
        changed |= field_row(
            ui,
            editor,
            NumberField::Load(LoadKey::Elevation),
            super::widgets::slider(&mut l.elevation_deg, -90.0..=90.0, false, "°"),
        );
        let label = ui.label("self-weight").on_hover_text(
            "The beam's own weight (and its attachments') loads it too: the transit runs over its static droop; the results are the load's part, and run gives the totals",
        );
        changed |= ui
            .checkbox(&mut l.self_weight, "the beam's own weight")
            .labelled_by(label.id)
            .changed();
        ui.end_row();
    });
    editor.draft.load = l;
    changed
}

/// The sprung mass, its spring and damper; whether they changed.
pub(super) fn suspension(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let mut s = editor.draft.load.suspension;
    egui::Grid::new("suspension").num_columns(2).show(ui, |ui| {
        changed |= field_row(
            ui,
            editor,
            NumberField::Load(LoadKey::SprungMass),
            drag(&mut s.sprung_mass_kg, 1.0, " kg"),
        );
        changed |= field_row(
            ui,
            editor,
            NumberField::Load(LoadKey::SuspensionStiffness),
            drag(&mut s.stiffness_n_per_m, 1e3, " N/m"),
        );
        changed |= field_row(
            ui,
            editor,
            NumberField::Load(LoadKey::SuspensionDamping),
            drag(&mut s.damping_n_s_per_m, 10.0, " N·s/m"),
        );
    });
    if s.sprung_mass_kg > 0.0 && s.stiffness_n_per_m > 0.0 {
        ui.weak(format!(
            "Its own frequency on its spring: {} Hz; the mass above is the unsprung one.",
            crate::text::number_to(s.frequency_rad_s() / std::f64::consts::TAU, 4)
        ));
    }
    editor.draft.load.suspension = s;
    changed
}

/// The followers' table, with a row to add one; whether it changed.
pub(super) fn followers(ui: &mut Ui, editor: &mut ScenarioEditor) -> bool {
    let mut changed = false;
    let mut list = editor.draft.load.followers.clone();
    let mut remove = None;
    if list.is_empty() {
        ui.weak("None: the lead load runs alone.");
    } else {
        egui::Grid::new("followers")
            .num_columns(4)
            .striped(true)
            .show(ui, |ui| {
                ui.strong("#");
                let headers = [
                    ui.strong("offset d (m)")
                        .on_hover_text(FollowerKey::Offset.spec().help)
                        .id,
                    ui.strong("mass (kg)")
                        .on_hover_text(FollowerKey::Mass.spec().help)
                        .id,
                ];
                ui.label("");
                ui.end_row();
                for (i, f) in list.iter_mut().enumerate() {
                    ui.label(format!("{}", i + 1));
                    for ((key, value, speed), header) in [
                        (FollowerKey::Offset, &mut f.offset_m, 0.05),
                        (FollowerKey::Mass, &mut f.mass_kg, 1.0),
                    ]
                    .into_iter()
                    .zip(headers)
                    {
                        let path = NumberField::Follower(i, key).path();
                        changed |= number_cell(ui, editor, &path, value, speed, header);
                    }
                    remove_button(ui, "follower", i, &mut remove);
                    ui.end_row();
                }
            });
    }
    changed |= finish_rows(
        ui,
        &mut list,
        remove,
        MAX_FOLLOWERS,
        (
            "+ follower",
            "Another mass behind the lead, moving with it: an axle of a train",
        ),
        |list| {
            let spacing = 0.25 * editor.draft.beam.length_m();
            let last = list.last().map_or(0.0, |f| f.offset_m);
            Follower {
                offset_m: last + spacing,
                mass_kg: editor.draft.load.mass_kg.max(1.0),
            }
        },
    );
    editor.draft.load.followers = list;
    changed
}
