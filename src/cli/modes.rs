//! `stepbeam modes`: the natural frequencies, each mode's participation in
//! transverse translation, and (on request) the shapes as CSV and PNG.

use super::out::{Out, say};
use super::output::{Stamp, beam_summary, check_stations, json_text, provenance};
use super::{CliError, Format, ModesArgs, load_scenario};
use crate::analysis::BeamModel;
use crate::export;
use crate::files::{StagedFolder, check_outputs};
use crate::modal::ModeSet;
use crate::plots::shapes::write_mode_plots;
use crate::records::ModesRecord;
use crate::text::exact;

/// One mode's row of the record: its frequency, whether it is a
/// rigid-body mode, and where the model has shapes its participation factor
/// Γ (√kg), effective mass Γ² (kg) and the running share of the beam's mass.
struct Row {
    hz: f64,
    rad_per_s: f64,
    rigid: bool,
    participation: Option<(f64, f64, f64)>,
}

fn rows(r: &ModesRecord) -> Vec<Row> {
    (0..r.frequencies_hz.len())
        .map(|i| Row {
            hz: r.frequencies_hz[i],
            rad_per_s: r.angular_frequencies_rad_per_s[i],
            rigid: i < r.rigid_body_modes,
            participation: match (
                r.participation_factors_sqrt_kg[i],
                r.effective_masses_kg[i],
                r.cumulative_effective_mass_percent[i],
            ) {
                (Some(g), Some(m), Some(s)) => Some((g, m, s)),
                _ => None,
            },
        })
        .collect()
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
    let made = provenance(scenario);
    let record = ModesRecord::of(
        &model,
        method,
        count,
        scenario.beam.supports,
        (&made).into(),
    )?;
    let rows = rows(&record);
    if let Some(path) = &args.shapes {
        let modes = shapes_of(&model, "--shapes", path)?;
        let stations = if args.stations.is_empty() {
            modes.stations_m(200)
        } else {
            args.stations.clone()
        };
        let stamp = Stamp {
            provenance: &made,
            no_comment: args.csv.no_comment,
        };
        let comment = stamp.csv_comment(path)?;
        export::write_mode_shapes(path, &comment, modes, &stations).map_err(|source| {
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
                        r.rad_per_s,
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
                        r.rad_per_s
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
                    crate::text::number_to(record.beam_mass_kg.unwrap_or(0.0), 5)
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
                    exact(r.rad_per_s),
                    r.rigid
                );
            }
        }
        Format::Json => say!(out, "{}", json_text(&record)),
    }
    Ok(())
}
