//! `stepbeam modes`: the natural frequencies.

use std::f64::consts::TAU;

use super::out::{Out, say};
use super::output::{beam_summary, json_number};
use super::{CliError, Format, ModesArgs, load_scenario};
use crate::analysis::frequencies_hz;

pub fn execute(args: &ModesArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    let loaded = load_scenario(&args.scenario, |_| {})?;
    let (scenario, method) = (&loaded.scenario, loaded.method);
    let (hz, rigid) = frequencies_hz(scenario, method)?;
    match args.scenario.format {
        Format::Table => {
            say!(
                out,
                "Natural frequencies: {}",
                beam_summary(scenario, method)
            );
            say!(out, "Scenario: {}", loaded.source);
            say!(out);
            say!(
                out,
                "{:>5}  {:>16}  {:>16}",
                "mode",
                "frequency (Hz)",
                "ω (rad/s)"
            );
            for (i, f) in hz.iter().enumerate() {
                let note = if i < rigid { "  rigid-body" } else { "" };
                say!(out, "{:>5}  {:>16.4}  {:>16.4}{note}", i + 1, f, f * TAU);
            }
        }
        Format::Csv => {
            say!(
                out,
                "mode,frequency_hz,angular_frequency_rad_per_s,rigid_body"
            );
            for (i, f) in hz.iter().enumerate() {
                say!(out, "{},{},{},{}", i + 1, f, f * TAU, i < rigid);
            }
        }
        Format::Json => {
            let json = serde_json::json!({
                "model": method.name(),
                "frequencies_hz": hz.iter().map(|&f| json_number(f)).collect::<Vec<_>>(),
                "angular_frequencies_rad_per_s":
                    hz.iter().map(|&f| json_number(f * TAU)).collect::<Vec<_>>(),
                "rigid_body_modes": rigid,
                "supports": {
                    "left": scenario.beam.supports.left.name(),
                    "right": scenario.beam.supports.right.name(),
                },
            });
            say!(out, "{json:#}");
        }
    }
    Ok(())
}
