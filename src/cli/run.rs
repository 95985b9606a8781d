//! `stepbeam run`: one transit, inertial and gravity-only side by side.

use serde_json::json;

use super::analysis::load_comparison;
use super::flags::apply_load_flags;
use super::output::{beam_summary, json_number, trim_number};
use super::{CliError, Format, Method, RunArgs, load_scenario};
use crate::dynamics::{ExitResponse, LoadComparison, LoadModel};
use crate::export;
use crate::scenario::Scenario;

pub fn execute(args: &RunArgs) -> Result<(), CliError> {
    let loaded = load_scenario(&args.scenario, |draft| apply_load_flags(&args.load, draft))?;
    let comparison = load_comparison(&loaded.scenario, loaded.method)?;
    let selected = comparison.of(loaded.scenario.load.model);
    if let Some(path) = &args.history {
        export::write_muzzle_history(path, selected).map_err(|source| CliError::Write {
            path: path.display().to_string(),
            source,
        })?;
    }
    let report = Report {
        scenario: &loaded.scenario,
        method: loaded.method,
        comparison: &comparison,
    };
    match args.scenario.format {
        Format::Table => report.print_table(&loaded.source),
        Format::Csv => report.print_csv(),
        Format::Json => println!("{:#}", report.json()),
    }
    Ok(())
}

struct Report<'a> {
    scenario: &'a Scenario,
    method: Method,
    comparison: &'a LoadComparison,
}

impl Report<'_> {
    fn selected(&self) -> ExitResponse {
        self.comparison.of(self.scenario.load.model).exit()
    }

    fn print_table(&self, source: &str) {
        let s = self.scenario;
        let load = &s.load;
        let transit = &s.solver.transit;
        let (inertial, gravity) = (
            self.comparison.inertial.exit(),
            self.comparison.gravity_only.exit(),
        );
        println!(
            "Transit: {} kg from x = {} m at {} m/s, a = {} m/s², {} kinematics",
            trim_number(load.mass_kg),
            trim_number(load.motion.start_m),
            trim_number(load.motion.speed_m_per_s),
            trim_number(load.motion.acceleration_m_per_s2),
            load.kinematics.name(),
        );
        println!(
            "{}; {}Δt = {} ms, Newmark β = {}, γ = {}, ζ = {}",
            beam_summary(s, self.method),
            match self.method {
                Method::TransferMatrix(_) => format!("{} modes, ", s.solver.mode_count),
                Method::FiniteElements { .. } => String::new(),
            },
            trim_number(transit.time_step_s * 1e3),
            trim_number(transit.newmark.beta),
            trim_number(transit.newmark.gamma),
            trim_number(transit.damping_ratio),
        );
        println!("Scenario: {source}");
        println!();
        println!(
            "Exit at t = {:.4} ms, load speed {:.2} m/s",
            inertial.time_s * 1e3,
            inertial.load_speed_m_per_s
        );
        let mark = |model: LoadModel| if load.model == model { " *" } else { "  " };
        println!(
            "{:<34}{:>14}{}{:>14}{}",
            "muzzle at exit",
            "inertial",
            mark(LoadModel::Inertial),
            "gravity-only",
            mark(LoadModel::GravityOnly)
        );
        let row = |label: &str, scale: f64, f: fn(&ExitResponse) -> f64| {
            println!(
                "{:<34}{:>14.4}  {:>14.4}",
                label,
                f(&inertial) * scale,
                f(&gravity) * scale
            );
        };
        row("  deflection (µm)", 1e6, |e| e.deflection_m);
        row("  slope (µrad)", 1e6, |e| e.slope_rad);
        row("  transverse velocity (mm/s)", 1e3, |e| e.velocity_m_per_s);
        row("  launch-angle disturbance (mrad)", 1e3, |e| {
            e.launch_angle_disturbance_rad()
        });
        println!();
        match self.comparison.inertia_coefficient_percent() {
            Some(l) => println!("Inertia coefficient λ_I = |y_I − y_g| / |y_g| = {l:.3} %"),
            None => println!(
                "Inertia coefficient λ_I: undefined (the gravity-only exit deflection is 0)"
            ),
        }
        println!("(y positive along gravity; * the load model selected with --load)");
    }

    fn print_csv(&self) {
        let e = self.selected();
        println!(
            "load_model,exit_time_s,exit_deflection_m,exit_slope_rad,exit_velocity_m_per_s,\
             gravity_only_exit_deflection_m,inertial_exit_deflection_m,inertia_coefficient_percent,\
             launch_angle_disturbance_mrad"
        );
        println!(
            "{},{},{},{},{},{},{},{},{}",
            self.scenario.load.model.name(),
            e.time_s,
            e.deflection_m,
            e.slope_rad,
            e.velocity_m_per_s,
            self.comparison.gravity_only.exit().deflection_m,
            self.comparison.inertial.exit().deflection_m,
            self.comparison
                .inertia_coefficient_percent()
                .map_or(String::new(), |l| l.to_string()),
            e.launch_angle_disturbance_rad() * 1e3,
        );
    }

    fn json(&self) -> serde_json::Value {
        let s = self.scenario;
        let exit_json = |e: &ExitResponse| {
            json!({
                "time_s": json_number(e.time_s),
                "deflection_m": json_number(e.deflection_m),
                "slope_rad": json_number(e.slope_rad),
                "velocity_m_per_s": json_number(e.velocity_m_per_s),
                "load_speed_m_per_s": json_number(e.load_speed_m_per_s),
                "launch_angle_disturbance_mrad": json_number(e.launch_angle_disturbance_rad() * 1e3),
            })
        };
        let selected = self.selected();
        json!({
            "model": self.method.name(),
            "load_model": s.load.model.name(),
            "kinematics": s.load.kinematics.name(),
            "modes": s.solver.mode_count,
            "time_step_s": s.solver.transit.time_step_s,
            "exit": exit_json(&selected),
            "inertial_exit_deflection_m": json_number(self.comparison.inertial.exit().deflection_m),
            "gravity_only_exit_deflection_m":
                json_number(self.comparison.gravity_only.exit().deflection_m),
            "inertia_coefficient_percent":
                self.comparison.inertia_coefficient_percent().map_or(serde_json::Value::Null, json_number),
            "launch_angle_disturbance_mrad": json_number(selected.launch_angle_disturbance_rad() * 1e3),
            "inertial": exit_json(&self.comparison.inertial.exit()),
            "gravity_only": exit_json(&self.comparison.gravity_only.exit()),
        })
    }
}
