//! The load's travel curve: a table loaded from CSV (time_s,position_m),
//! drawn as the position and the speed it gives against time, or cleared
//! to go back to the speed and acceleration.

use std::sync::Arc;

use egui::Ui;
use egui_plot::{Line, Plot, PlotPoints, Points};

use super::AppState;
use super::dialogs::FileTask;
use crate::dynamics::TravelCurve;

impl AppState {
    /// The travel curve's row of buttons and its plot; whether it changed.
    pub(super) fn travel(&mut self, ui: &mut Ui) -> bool {
        let mut changed = false;
        let curve = self.editor.draft.load.motion.travel.clone();
        ui.horizontal(|ui| {
            if ui
                .button("Load a table…")
                .on_hover_text(
                    "A CSV table with the columns time_s,position_m (interior ballistics gives one): \
                     it sets the load's position, speed and acceleration, interpolated by PCHIP",
                )
                .clicked()
            {
                self.open_dialog(FileTask::Travel);
            }
            if curve.is_some()
                && ui
                    .button("Clear")
                    .on_hover_text("Back to the speed and acceleration above")
                    .clicked()
            {
                self.editor.draft.load.motion.travel = None;
                self.messages
                    .note("Travel curve cleared: the load moves at its speed and acceleration");
                changed = true;
            }
        });
        match &curve {
            None => {
                ui.weak("None: the load moves at the speed and acceleration above.");
            }
            Some(curve) => travel_plot(ui, curve),
        }
        changed
    }

    /// Reads a travel table chosen in the dialog into the draft.
    pub fn load_travel(&mut self, path: &std::path::Path) {
        match crate::scenario::read_travel(path) {
            Ok(curve) => {
                self.messages.note(format!(
                    "Travel curve {} loaded: {} rows, to x = {} m at {} m/s",
                    path.display(),
                    curve.len(),
                    crate::text::number_to(curve.end_m(), 4),
                    crate::text::number_to(curve.end_speed_m_per_s(), 4)
                ));
                self.editor.draft.load.motion.travel = Some(Arc::new(curve));
                self.commit();
            }
            Err(reason) => self
                .messages
                .error(format!("Travel curve not loaded: {reason}")),
        }
    }
}

/// s(t) through the rows (marked), and ṡ(t) as the interpolation gives it.
fn travel_plot(ui: &mut Ui, curve: &TravelCurve) {
    let name = curve
        .source
        .as_ref()
        .and_then(|p| p.file_name())
        .map_or_else(|| "the table".into(), |n| n.to_string_lossy().into_owned());
    ui.label(format!(
        "{name}: {} rows, x = {} to {} m in {} ms, {} m/s at its end",
        curve.len(),
        crate::text::number_to(curve.start_m(), 4),
        crate::text::number_to(curve.end_m(), 4),
        crate::text::number_to(curve.end_time_s() * 1e3, 4),
        crate::text::number_to(curve.end_speed_m_per_s(), 4),
    ));
    let end = curve.end_time_s();
    let samples = 200;
    let along = |f: &dyn Fn(f64) -> f64| -> Vec<[f64; 2]> {
        (0..=samples)
            .map(|k| {
                let t = end * k as f64 / samples as f64;
                [t * 1e3, f(t)]
            })
            .collect()
    };
    let rows: Vec<[f64; 2]> = curve
        .rows()
        .zip(0..)
        .map(|((_, s), k)| [curve_time_ms(curve, k), s])
        .collect();
    let position = along(&|t| curve.state_at(t).0);
    let speed = along(&|t| curve.state_at(t).1);
    ui.columns(2, |columns| {
        Plot::new("travel position")
            .height(110.0)
            .allow_scroll(false)
            .x_axis_label("t (ms)")
            .y_axis_label("x (m)")
            .show(&mut columns[0], |plot| {
                plot.line(Line::new("position", PlotPoints::from(position)));
                plot.points(Points::new("rows", PlotPoints::from(rows)).radius(2.0));
            });
        Plot::new("travel speed")
            .height(110.0)
            .allow_scroll(false)
            .x_axis_label("t (ms)")
            .y_axis_label("v (m/s)")
            .show(&mut columns[1], |plot| {
                plot.line(Line::new("speed", PlotPoints::from(speed)));
            });
    });
}

/// The k-th row's time from the first, in ms.
fn curve_time_ms(curve: &TravelCurve, k: usize) -> f64 {
    let first = curve.rows().next().map_or(0.0, |r| r.0);
    curve.rows().nth(k).map_or(0.0, |r| (r.0 - first) * 1e3)
}
