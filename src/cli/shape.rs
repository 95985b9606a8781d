//! `stepbeam shape`: the beam at one instant — deflection, section
//! rotation, bending moment and shear force along it — as a table, CSV or
//! JSON, and as a plot.

use super::flags::apply_load_flags;
use super::out::{Out, say};
use super::output::{
    check_stations, deflection_unit, instant_asked, json_text, load_summary, provenance, tidy,
    transit_summary,
};
use super::{CliError, Format, ShapeArgs, load_scenario};
use crate::analysis::{Analysis, Comparisons, Request};
use crate::dynamics::PointState;
use crate::files::check_outputs;
use crate::plots::shapes::write_beam_at;
use crate::records::ShapeRecord;
use crate::text::{exact, number};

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
    let made = provenance(&scenario);
    let record = ShapeRecord::of(&analysis, t_s, &args.stations, (&made).into());
    let time_s = record.time_s;
    let load_at = record.load_position_m;
    let states: Vec<PointState> = (0..record.x_m.len())
        .map(|i| PointState {
            x_m: record.x_m[i],
            deflection_m: record.deflection_m[i],
            rotation_rad: record.rotation_rad[i],
            velocity_m_per_s: record.velocity_m_per_s[i],
            moment_n_m: record.moment_n_m[i],
            shear_n: record.shear_n[i],
        })
        .collect();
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
        Format::Json => say!(out, "{}", json_text(&record)),
    }
    Ok(())
}
