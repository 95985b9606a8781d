//! `stepbeam shape`: the beam at one instant — deflection, section
//! rotation, bending moment and shear force along it — as a table, CSV or
//! JSON, and as a plot.

use super::flags::apply_load_flags;
use super::out::{Out, say};
use super::output::{
    check_stations, deflection_unit, instant_asked, json_number, load_summary, provenance,
    provenance_json, tidy, transit_summary,
};
use super::{CliError, Format, ShapeArgs, load_scenario};
use crate::analysis::{Analysis, Comparisons, Request};
use crate::dynamics::{PointState, beam_at_step};
use crate::files::check_outputs;
use crate::plots::shapes::write_beam_at;
use crate::text::{exact, number};

/// Default stations: every L/40 and every step of section.
const DEFAULT_INTERVALS: usize = 40;

pub fn execute(args: &ShapeArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    let loaded = load_scenario(&args.scenario, |draft| apply_load_flags(&args.load, draft))?;
    if let Some(plot) = &args.plot {
        if !plot
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("png"))
        {
            return Err(CliError::Flag {
                flag: "--plot",
                value: plot.display().to_string(),
                reason: "stepbeam writes PNG images: name the file .png".into(),
            });
        }
        check_outputs(&loaded.inputs(), &[("--plot", plot)])?;
    }
    let mut scenario = loaded.scenario;
    check_stations(&args.stations, scenario.beam.length_m())?;
    let t_s = instant_asked(&mut scenario, args.time, args.at_exit)?;
    let analysis = Analysis::run(
        &scenario,
        &Request {
            method: loaded.method,
            comparisons: Comparisons::default(),
            envelope: false,
            probes: false,
        },
    )?;
    let result = analysis.shown();
    // The recorded step nearest the time asked.
    let k = result
        .times_s
        .iter()
        .enumerate()
        .min_by(|a, b| (a.1 - t_s).abs().total_cmp(&(b.1 - t_s).abs()))
        .map_or(0, |(k, _)| k);
    let time_s = result.times_s[k];
    let stations = if args.stations.is_empty() {
        scenario.beam.stations_m(DEFAULT_INTERVALS)
    } else {
        let mut xs = args.stations.clone();
        xs.sort_by(f64::total_cmp);
        xs
    };
    let states = beam_at_step(result, analysis.beam.model.fields(), &stations, k);
    let load_at = result.load_position_m(k);
    let made = provenance(&scenario);
    let model = scenario.load.model.name();
    if let Some(plot) = &args.plot {
        write_beam_at(
            plot,
            &states,
            &format!(
                "t = {} ms, {model} load {}",
                number(time_s * 1e3),
                load_at.map_or("off the beam".to_string(), |s| format!(
                    "at x = {} m",
                    number(s)
                ))
            ),
            &format!(
                "{} · {}",
                transit_summary(&scenario, loaded.method),
                made.line()
            ),
        )?;
    }
    match args.scenario.format {
        Format::Table => {
            say!(out, "{}", load_summary(&scenario));
            say!(out, "{}", transit_summary(&scenario, loaded.method));
            say!(out, "Scenario: {}", loaded.source);
            say!(out);
            say!(
                out,
                "The beam at t = {:.4} ms ({} load, {})",
                time_s * 1e3,
                model,
                load_at.map_or("the load has left".to_string(), |s| format!(
                    "the load at x = {:.4} m",
                    s
                ))
            );
            let largest = states
                .iter()
                .fold(0.0_f64, |m, p| m.max(p.deflection_m.abs()));
            let (unit, scale) = deflection_unit(largest);
            say!(
                out,
                "{:>10}{:>14}{:>14}{:>14}{:>14}",
                "x (m)",
                format!("y ({unit})"),
                "θ (µrad)",
                "M (kN·m)",
                "Q (kN)"
            );
            for p in &states {
                say!(
                    out,
                    "{:>10.4}{:>14.4}{:>14.4}{:>14.4}{:>14.4}",
                    p.x_m,
                    tidy(p.deflection_m * scale),
                    tidy(p.rotation_rad * 1e6),
                    tidy(p.moment_n_m * 1e-3),
                    tidy(p.shear_n * 1e-3)
                );
            }
            say!(
                out,
                "(y positive along gravity, M = EI θ′ positive where the beam hogs, Q = −M′; Q jumps under the load)"
            );
        }
        Format::Csv => {
            say!(
                out,
                "time_s,x_m,deflection_m,rotation_rad,velocity_m_per_s,moment_n_m,shear_n"
            );
            for p in &states {
                say!(
                    out,
                    "{},{},{},{},{},{},{}",
                    exact(time_s),
                    exact(p.x_m),
                    exact(p.deflection_m),
                    exact(p.rotation_rad),
                    exact(p.velocity_m_per_s),
                    exact(p.moment_n_m),
                    exact(p.shear_n)
                );
            }
        }
        Format::Json => {
            let column = |f: fn(&PointState) -> f64| {
                states.iter().map(|p| json_number(f(p))).collect::<Vec<_>>()
            };
            let json = serde_json::json!({
                "time_s": json_number(time_s),
                "load_model": model,
                "load_position_m": load_at.map_or(serde_json::Value::Null, json_number),
                "x_m": column(|p| p.x_m),
                "deflection_m": column(|p| p.deflection_m),
                "rotation_rad": column(|p| p.rotation_rad),
                "velocity_m_per_s": column(|p| p.velocity_m_per_s),
                "moment_n_m": column(|p| p.moment_n_m),
                "shear_n": column(|p| p.shear_n),
                "provenance": provenance_json(&made),
            });
            say!(out, "{json:#}");
        }
    }
    Ok(())
}
