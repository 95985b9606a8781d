//! `stepbeam compare`: the paper's Table 4 for any scenario — frequencies by
//! Timoshenko and Euler transfer matrices and by finite elements, with the
//! deviations from the finite elements — and the transit by each: the right
//! end at exit where it moves, each observation point's largest deflection.

use super::flags::apply_load_flags;
use super::out::{Out, say};
use super::output::{json_text, load_summary, provenance, tidy, trim_number};
use super::{CliError, CompareArgs, Format, load_scenario};
use crate::records::{CompareRecord, deviation_percent};
use crate::text::exact;

pub fn execute(args: &CompareArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    if let Some(model) = &args.scenario.model {
        return Err(CliError::Flag {
            flag: "--model",
            value: format!("{model:?}").to_lowercase(),
            reason: "compare runs every model side by side; --model chooses one for modes, run, shape and render".into(),
        });
    }
    let loaded = load_scenario(&args.scenario, |draft| apply_load_flags(&args.load, draft))?;
    let scenario = &loaded.scenario;
    let made = provenance(scenario);
    let record = CompareRecord::compute(scenario, loaded.elements_per_segment, (&made).into())?;
    let f = &record.frequencies_hz;
    let frequencies = [f.fem.as_slice(), &f.timoshenko, &f.euler];
    let quantities = &record.quantities;
    let end = scenario.beam.end_names().right;
    match args.scenario.format {
        Format::Csv => {
            // One long table: a row per quantity (per mode for the
            // frequencies), a column per model.
            say!(out, "quantity,mode,fem,timoshenko,euler");
            let show = |v: Option<f64>| v.map_or(String::new(), exact);
            for i in 0..frequencies[0].len() {
                let f = [0, 1, 2].map(|k| frequencies[k].get(i).copied());
                say!(
                    out,
                    "frequency_hz,{},{},{},{}",
                    i + 1,
                    show(f[0]),
                    show(f[1]),
                    show(f[2])
                );
                let d = |k: usize| f[k].zip(f[0]).and_then(|(v, r)| deviation_percent(v, r));
                say!(
                    out,
                    "deviation_from_fem_percent,{},0,{},{}",
                    i + 1,
                    show(d(1)),
                    show(d(2))
                );
            }
            for q in quantities {
                say!(
                    out,
                    "{},,{},{},{}",
                    q.name,
                    show(q.values[0]),
                    show(q.values[1]),
                    show(q.values[2])
                );
            }
        }
        Format::Table => {
            let beam = &scenario.beam;
            say!(
                out,
                "Model comparison: {} segments, L = {} m, {}–{}",
                beam.segments.len(),
                trim_number(beam.length_m()),
                beam.supports.left,
                beam.supports.right
            );
            say!(out, "Scenario: {}", loaded.source);
            say!(
                out,
                "FEM: {} Timoshenko elements per segment (interdependent interpolation)",
                loaded.elements_per_segment
            );
            say!(out);
            say!(
                out,
                "Natural frequencies (Hz); Δ from FEM, as in the paper's Table 4"
            );
            say!(
                out,
                "{:>5}  {:>12}  {:>12}  {:>12}  {:>13}  {:>10}",
                "mode",
                "FEM",
                "Timoshenko",
                "Euler",
                "Timoshenko Δ",
                "Euler Δ"
            );
            let show = |d: Option<f64>| d.map_or("—".to_string(), |d| format!("{d:+.3} %"));
            let rows = frequencies[0]
                .iter()
                .zip(frequencies[1])
                .zip(frequencies[2]);
            for (i, ((&fem, &t), &e)) in rows.enumerate() {
                say!(
                    out,
                    "{:>5}  {fem:>12.4}  {t:>12.4}  {e:>12.4}  {:>13}  {:>10}",
                    i + 1,
                    show(deviation_percent(t, fem)),
                    show(deviation_percent(e, fem))
                );
            }
            say!(out);
            // The modes belong to the transit's line, not to the last
            // line of the load's (a sprung mass, the followers).
            let summary = load_summary(scenario);
            let (first, rest) = summary.split_once('\n').unwrap_or((&summary, ""));
            say!(out, "{first}, {} modes", scenario.solver.mode_count);
            if !rest.is_empty() {
                say!(out, "{rest}");
            }
            say!(
                out,
                "{:<40}{:>14}{:>14}{:>14}",
                format!("{end} at exit"),
                "FEM",
                "Timoshenko",
                "Euler"
            );
            say!(
                out,
                "{:<40}{:>14}{:>14}{:>14}",
                "  (resolution)",
                format!(
                    "{} elements",
                    loaded.elements_per_segment * beam.segments.len()
                ),
                format!("{} modes", scenario.solver.mode_count),
                format!("{} modes", scenario.solver.mode_count)
            );
            for q in quantities {
                let cell = |v: Option<f64>| {
                    v.map_or("—".into(), |v| {
                        let v = v * q.table_scale;
                        format!("{:.4}", tidy(v))
                    })
                };
                say!(
                    out,
                    "{:<40}{:>14}{:>14}{:>14}",
                    format!("  {}", q.label),
                    cell(q.values[0]),
                    cell(q.values[1]),
                    cell(q.values[2])
                );
            }
            // Only the paper's kinematics under a point mass lacks a limit.
            let point = scenario
                .load
                .patch_length_m(scenario.beam.length_m())
                .is_none();
            if point && scenario.load.kinematics == crate::dynamics::Kinematics::Paper {
                say!(
                    out,
                    "\nThe inertial Timoshenko figures depend on the resolution: under a point mass\n\
                     the centreline has a shear kink, and the centripetal term mṡ²y″ samples it\n\
                     (docs/guide.md, \"Known limits\"). Gravity-only and Euler figures converge;\n\
                     so do the centreline kinematics and a contact length."
                );
            }
        }
        Format::Json => say!(out, "{}", json_text(&record)),
    }
    Ok(())
}
