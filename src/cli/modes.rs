//! `stepbeam modes`: the natural frequencies, each mode's participation in
//! transverse translation, and (on request) the shapes as CSV and PNG.

use std::f64::consts::TAU;

use super::out::{Out, say};
use super::output::{beam_summary, check_stations, json_number, provenance, provenance_json};
use super::{CliError, Format, ModesArgs, load_scenario};
use crate::analysis::BeamModel;
use crate::export;
use crate::files::{StagedFolder, check_outputs};
use crate::modal::ModeSet;
use crate::plots::shapes::write_mode_plots;
use crate::text::exact;

/// One mode's row: its frequency and, where the model has shapes, its
/// participation factor Γ (kg^½), effective mass Γ² (kg) and the running
/// share of the beam's mass.
struct Row {
    hz: f64,
    rigid: bool,
    participation: Option<(f64, f64, f64)>,
}

/// The model holds the scenario's number of modes (`count`), so its mode
/// set is used as it is.
fn rows(model: &BeamModel, count: usize) -> Result<Vec<Row>, CliError> {
    let (hz, rigid) = model.frequencies_hz(count)?;
    let participation: Option<Vec<(f64, f64, f64)>> = model.modes().map(|modes| {
        let mass = modes.mass_kg();
        let mut sum = 0.0;
        (0..modes.len())
            .map(|i| {
                let gamma = modes.translation_participation(i);
                sum += gamma * gamma;
                (gamma, gamma * gamma, 100.0 * sum / mass)
            })
            .collect()
    });
    Ok(hz
        .iter()
        .enumerate()
        .map(|(i, &hz)| Row {
            hz,
            rigid: i < rigid,
            participation: participation.as_ref().and_then(|p| p.get(i).copied()),
        })
        .collect())
}

fn shapes_of<'a>(
    model: &'a BeamModel,
    flag: &'static str,
    value: &std::path::Path,
) -> Result<&'a ModeSet, CliError> {
    model.modes().ok_or_else(|| CliError::Flag {
        flag,
        value: value.display().to_string(),
        reason: "the shapes come from the transfer matrices; with the finite elements only the frequencies are written (use --model timoshenko or euler)".into(),
    })
}

pub fn execute(args: &ModesArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    let loaded = load_scenario(&args.scenario, |_| {})?;
    let (scenario, method) = (&loaded.scenario, loaded.method);
    let outputs: Vec<(&str, &std::path::Path)> =
        [("--shapes", &args.shapes), ("--plot", &args.plot)]
            .into_iter()
            .filter_map(|(flag, p)| p.as_deref().map(|p| (flag, p)))
            .collect();
    check_outputs(&loaded.inputs(), &outputs)?;
    check_stations(&args.stations, scenario.beam.length_m())?;
    let model = BeamModel::build(scenario, method)?;
    let count = scenario.solver.mode_count;
    let rows = rows(&model, count)?;
    let made = provenance(scenario);
    if let Some(path) = &args.shapes {
        let modes = shapes_of(&model, "--shapes", path)?;
        let stations = if args.stations.is_empty() {
            modes.stations_m(200)
        } else {
            args.stations.clone()
        };
        export::write_mode_shapes(path, &made.line(), modes, &stations).map_err(|source| {
            CliError::Write {
                path: path.display().to_string(),
                source,
            }
        })?;
    }
    if let Some(dir) = &args.plot {
        let modes = shapes_of(&model, "--plot", dir)?;
        let staged = StagedFolder::new(dir)?;
        write_mode_plots(
            staged.path(),
            modes,
            &beam_summary(scenario, method),
            &made.line(),
        )?;
        staged
            .commit(&made.line(), "complete")
            .map_err(|source| CliError::Write {
                path: dir.display().to_string(),
                source,
            })?;
    }
    match args.scenario.format {
        Format::Table => {
            say!(
                out,
                "Natural frequencies: {}",
                beam_summary(scenario, method)
            );
            if let Some(line) = super::output::attachments_summary(scenario) {
                say!(out, "{line}");
            }
            say!(out, "Scenario: {}", loaded.source);
            say!(out);
            let shapes = rows.iter().any(|r| r.participation.is_some());
            if shapes {
                say!(
                    out,
                    "{:>5}  {:>16}  {:>16}  {:>12}  {:>18}  {:>8}",
                    "mode",
                    "frequency (Hz)",
                    "ω (rad/s)",
                    "Γ (√kg)",
                    "effective mass (kg)",
                    "Σ (%)"
                );
            } else {
                say!(
                    out,
                    "{:>5}  {:>16}  {:>16}",
                    "mode",
                    "frequency (Hz)",
                    "ω (rad/s)"
                );
            }
            for (i, r) in rows.iter().enumerate() {
                let note = if r.rigid { "  rigid-body" } else { "" };
                match r.participation {
                    Some((gamma, mass, share)) => say!(
                        out,
                        "{:>5}  {:>16.4}  {:>16.4}  {:>12.4}  {:>18.4}  {:>8.2}{note}",
                        i + 1,
                        r.hz,
                        r.hz * TAU,
                        // An antisymmetric mode's Γ is rounding, of either sign.
                        super::output::tidy(gamma),
                        mass,
                        share
                    ),
                    None => say!(
                        out,
                        "{:>5}  {:>16.4}  {:>16.4}{note}",
                        i + 1,
                        r.hz,
                        r.hz * TAU
                    ),
                }
            }
            if shapes {
                let (gamma, whose) = if scenario.beam.attachments.is_empty() {
                    ("∫μφ dx", "the beam's")
                } else {
                    (
                        "∫μφ dx + Σ m φ(x) at the attachments",
                        "the beam's and its attachments'",
                    )
                };
                say!(
                    out,
                    "(Γ = {gamma} of the mass-normalised shape; effective mass Γ², Σ its running share of {whose} {} kg)",
                    crate::text::number_to(model.modes().map_or(0.0, ModeSet::mass_kg), 5)
                );
            }
        }
        Format::Csv => {
            say!(
                out,
                "mode,frequency_hz,angular_frequency_rad_per_s,rigid_body,participation_factor_sqrt_kg,effective_mass_kg,cumulative_effective_mass_percent"
            );
            for (i, r) in rows.iter().enumerate() {
                let (g, m, s) = r
                    .participation
                    .map_or(
                        [String::new(), String::new(), String::new()],
                        |(g, m, s)| [exact(g), exact(m), exact(s)],
                    )
                    .into();
                say!(
                    out,
                    "{},{},{},{},{g},{m},{s}",
                    i + 1,
                    exact(r.hz),
                    exact(r.hz * TAU),
                    r.rigid
                );
            }
        }
        Format::Json => {
            let optional = |f: fn(&(f64, f64, f64)) -> f64| {
                rows.iter()
                    .map(|r| {
                        r.participation
                            .as_ref()
                            .map_or(serde_json::Value::Null, |p| json_number(f(p)))
                    })
                    .collect::<Vec<_>>()
            };
            let json = serde_json::json!({
                "model": method.name(),
                "frequencies_hz": rows.iter().map(|r| json_number(r.hz)).collect::<Vec<_>>(),
                "angular_frequencies_rad_per_s":
                    rows.iter().map(|r| json_number(r.hz * TAU)).collect::<Vec<_>>(),
                "rigid_body_modes": rows.iter().filter(|r| r.rigid).count(),
                "participation_factors_sqrt_kg": optional(|p| p.0),
                "effective_masses_kg": optional(|p| p.1),
                "cumulative_effective_mass_percent": optional(|p| p.2),
                "beam_mass_kg": model.modes().map_or(serde_json::Value::Null, |m| json_number(m.mass_kg())),
                "supports": {
                    "left": scenario.beam.supports.left.name(),
                    "right": scenario.beam.supports.right.name(),
                },
                "provenance": provenance_json(&made),
            });
            say!(out, "{json:#}");
        }
    }
    Ok(())
}
