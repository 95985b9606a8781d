//! Results at exit: the muzzle under both loads, λ_I, the launch-angle
//! disturbance, and each observation point's peak and amplification.

use egui::Ui;

use super::AppState;
use crate::dynamics::LoadModel;
use crate::render::probe_label;

impl AppState {
    pub(super) fn results(&mut self, ui: &mut Ui) {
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
}
