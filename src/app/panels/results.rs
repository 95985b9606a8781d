//! Results at exit, one column per model compared: the right end under
//! both loads, λ_I, its slope and (for a barrel) the launch-angle
//! disturbance, and each observation point's peak and amplification. The
//! words follow the beam: a cantilever has a breech and a muzzle, any other
//! beam a left and a right end.

use egui::{RichText, Ui};

use super::AppState;
use super::widgets::ERROR;
use crate::analysis::{Analysis, Probe};
use crate::dynamics::{ExitResponse, LoadComparison, LoadModel};
use crate::model::BeamTheory;
use crate::render::probe_label;

/// One model's column: its name, transits and observation points.
struct Column<'a> {
    name: &'static str,
    transits: &'a LoadComparison,
    probes: &'a [Probe],
}

fn columns(analysis: &Analysis) -> Vec<Column<'_>> {
    let own = match analysis.scenario.solver.theory {
        BeamTheory::Timoshenko => "Timoshenko",
        BeamTheory::Euler => "Euler–B.",
    };
    let mut out = vec![Column {
        name: own,
        transits: &analysis.transits,
        probes: &analysis.probes,
    }];
    if let Some(c) = &analysis.euler {
        out.push(Column {
            name: "Euler–B.",
            transits: &c.transits,
            probes: &c.probes,
        });
    }
    if let Some(c) = &analysis.fem {
        out.push(Column {
            name: "FEM",
            transits: &c.transits,
            probes: &c.probes,
        });
    }
    out
}

/// A length in µm, or mm from 1 mm.
fn length(m: f64) -> String {
    if m.abs() >= 1e-3 {
        format!("{:.4} mm", m * 1e3)
    } else {
        format!("{:.4} µm", m * 1e6)
    }
}

impl AppState {
    pub(super) fn results(&mut self, ui: &mut Ui) {
        ui.horizontal(|ui| {
            ui.heading("Results at exit");
            // Words, not a spinner: the analysis takes milliseconds, and an
            // animation would keep the window repainting.
            if self.computing {
                ui.weak("computing…");
            }
        });
        if let Some(reason) = &self.failure {
            ui.add(
                egui::Label::new(
                    RichText::new(format!("Not computed: {reason}"))
                        .color(ERROR)
                        .small(),
                )
                .wrap(),
            );
        }
        let Some(frame) = &self.frame else {
            if self.failure.is_none() {
                ui.label("computing…");
            }
            return;
        };
        if self.results_are_stale() && !self.computing {
            ui.add(
                egui::Label::new(
                    RichText::new("These are the results of the last scenario that ran.").italics(),
                )
                .wrap(),
            );
        }
        let analysis = std::sync::Arc::clone(&frame.analysis);
        results_table(ui, &analysis);
    }
}

fn results_table(ui: &mut Ui, p: &Analysis) {
    let names = p.scenario.beam.end_names();
    let selected = p.scenario.load.model;
    let columns = columns(p);
    let each = |ui: &mut Ui, f: &dyn Fn(&Column) -> String| {
        for c in &columns {
            ui.label(f(c));
        }
        ui.end_row();
    };
    let exit = |c: &Column, m: LoadModel| -> ExitResponse { c.transits.of(m).exit() };
    egui::Grid::new("results")
        .num_columns(1 + columns.len())
        .striped(true)
        .show(ui, |ui| {
            if columns.len() > 1 {
                ui.label("");
                for c in &columns {
                    ui.strong(c.name);
                }
                ui.end_row();
            }
            if p.muzzle_moves() {
                let right = names.right;
                ui.label(format!("{right}, inertial"))
                    .on_hover_text(format!("y_I: the {right}'s deflection as the load leaves, under the inertial load (+ along gravity)"));
                each(ui, &|c| length(exit(c, LoadModel::Inertial).deflection_m));
                ui.label(format!("{right}, gravity only"))
                    .on_hover_text("y_g: the same under gravity alone (a moving constant force)");
                each(ui, &|c| length(exit(c, LoadModel::GravityOnly).deflection_m));
                ui.label("inertia coefficient λ_I")
                    .on_hover_text("λ_I = |y_I − y_g| / |y_g| (paper Eq. 38): how much the load's inertia matters");
                each(ui, &|c| {
                    c.transits
                        .inertia_coefficient_percent()
                        .map_or("—".into(), |l| format!("{l:.3} %"))
                });
                ui.label(format!("{right} slope"))
                    .on_hover_text(format!("∂y/∂x at the {right} as the load leaves"));
                each(ui, &|c| format!("{:.4} µrad", exit(c, selected).slope_rad * 1e6));
                if names.barrel {
                    ui.label("launch-angle disturbance")
                        .on_hover_text("Muzzle slope plus transverse velocity over exit speed: where the projectile points as it leaves");
                    each(ui, &|c| {
                        format!(
                            "{:.5} mrad",
                            exit(c, selected).launch_angle_disturbance_rad() * 1e3
                        )
                    });
                }
            }
            ui.label("exit time");
            each(ui, &|c| format!("{:.3} ms", c.transits.of(selected).exit_time_s * 1e3));
            for (j, probe) in p.probes.iter().enumerate() {
                ui.label(format!("max |y| at {}", probe_label(probe.x_m)))
                    .on_hover_text("The largest deflection at this point over the transit (and the free vibration after it), and when");
                each(ui, &|c| {
                    c.probes
                        .get(j)
                        .map_or("—".into(), |q| length(q.summary(selected).max_abs_deflection_m))
                });
                ui.label("   when").on_hover_text("The time of that largest deflection");
                each(ui, &|c| {
                    c.probes.get(j).map_or("—".into(), |q| {
                        format!("{:.2} ms", q.summary(selected).time_of_max_s * 1e3)
                    })
                });
                ui.label("   dynamic amplification")
                    .on_hover_text("Largest dynamic deflection over the largest static one, with the load's weight standing anywhere on its path (exact static solution)");
                each(ui, &|c| {
                    c.probes.get(j).map_or("—".into(), |q| {
                        q.summary(selected)
                            .dynamic_amplification
                            .map_or("— (not held statically)".into(), |d| format!("{d:.4}"))
                    })
                });
            }
        });
    // One point, one number: a point at the free right end reads the
    // recovered field, the rows above the plain modal sum.
    let length_m = p.scenario.beam.length_m();
    if p.muzzle_moves()
        && let Some(probe) = p
            .probes
            .iter()
            .find(|q| (q.x_m - length_m).abs() <= 1e-9 * length_m)
    {
        let shown = p.shown();
        let at_exit = probe
            .history(selected)
            .deflection_m
            .get(shown.exit_index)
            .copied()
            .unwrap_or(f64::NAN);
        let sum = shown.exit().deflection_m;
        ui.add(
            egui::Label::new(
                RichText::new(format!(
                    "{} is the {}: the point's values add the static share of the modes left out \
                     (the mode-acceleration method), {} at exit against the plain modal sum's {} \
                     above ({:+.2} %), the better converged of the two.",
                    probe_label(probe.x_m),
                    names.right,
                    length(at_exit),
                    length(sum),
                    (at_exit / sum - 1.0) * 100.0
                ))
                // Readable: the body's size less a little, in the text's own
                // colour (not the weak grey on grey).
                .size(12.0),
            )
            .wrap(),
        );
    }
}
