//! `stepbeam compare`: the paper's Table 4 for any scenario — frequencies by
//! Timoshenko and Euler transfer matrices and by finite elements, with the
//! deviations from the finite elements — and the transit by each: the right
//! end at exit where it moves, each observation point's largest deflection.

use serde_json::json;

use super::flags::apply_load_flags;
use super::out::{Out, say};
use super::output::{json_number, load_summary, provenance, provenance_json, tidy, trim_number};
use super::{CliError, CompareArgs, Format, Method, load_scenario};
use crate::analysis::{Analysis, Compared, Comparisons, Probe, Request};
use crate::dynamics::LoadComparison;
use crate::model::BeamTheory;
use crate::text::exact;

/// The three models, in the paper's column order.
const MODELS: [&str; 3] = ["fem", "timoshenko", "euler"];

/// One compared quantity: its name in CSV and JSON (with its unit), its
/// label in the table, its scale there, and a value per model.
struct Quantity {
    name: String,
    label: String,
    table_scale: f64,
    values: [Option<f64>; 3],
}

/// The transit's quantities by every model: the right end at exit where it
/// moves (its slope only where it is held), λ_I, then each point's largest
/// deflection and λ_I there.
fn transit_quantities(
    transits: [&LoadComparison; 3],
    probes: [&[Probe]; 3],
    end: &str,
) -> Vec<Quantity> {
    let moves = transits[1].muzzle_moves;
    let of = |f: &dyn Fn(&LoadComparison) -> Option<f64>| transits.map(f);
    let mut out = Vec::new();
    let end_key = end.replace(' ', "_");
    if moves {
        out.push(Quantity {
            name: format!("{end_key}_inertial_exit_deflection_m"),
            label: "deflection, inertial (µm)".into(),
            table_scale: 1e6,
            values: of(&|c| Some(c.inertial.exit().deflection_m)),
        });
        out.push(Quantity {
            name: format!("{end_key}_gravity_only_exit_deflection_m"),
            label: "deflection, gravity-only (µm)".into(),
            table_scale: 1e6,
            values: of(&|c| Some(c.gravity_only.exit().deflection_m)),
        });
        out.push(Quantity {
            name: "inertia_coefficient_percent".into(),
            label: "inertia coefficient λ_I (%)".into(),
            table_scale: 1.0,
            values: of(&|c| c.inertia_coefficient_percent()),
        });
    }
    out.push(Quantity {
        name: format!("{end_key}_inertial_exit_slope_rad"),
        label: "slope, inertial (µrad)".into(),
        table_scale: 1e6,
        values: of(&|c| Some(c.inertial.exit().slope_rad)),
    });
    if moves {
        out.push(Quantity {
            name: "launch_angle_disturbance_mrad".into(),
            label: "launch-angle disturbance (mrad)".into(),
            table_scale: 1.0,
            values: of(&|c| Some(c.inertial.exit().launch_angle_disturbance_rad() * 1e3)),
        });
    }
    for (j, p) in probes[1].iter().enumerate() {
        let x = exact(p.x_m);
        let at = |k: usize| probes[k].get(j).filter(|q| q.x_m == p.x_m);
        out.push(Quantity {
            name: format!("max_abs_deflection_at_{x}m_inertial_m"),
            label: format!("x = {} m: max |y|, inertial (mm)", trim_number(p.x_m)),
            table_scale: 1e3,
            values: [0, 1, 2].map(|k| at(k).map(|q| q.summaries[0].max_abs_deflection_m)),
        });
        out.push(Quantity {
            name: format!("inertia_coefficient_at_{x}m_percent"),
            label: format!("x = {} m: λ_I (%)", trim_number(p.x_m)),
            table_scale: 1.0,
            values: [0, 1, 2].map(|k| at(k).and_then(|q| q.inertia_coefficient_percent)),
        });
    }
    out
}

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
    // The points are compared where the right end is held, or where asked.
    let with_probes = scenario.beam.supports.right_end_held() || !scenario.probes_m.is_empty();
    let analysis = Analysis::run(
        scenario,
        &Request {
            method: Method::TransferMatrix(BeamTheory::Timoshenko),
            comparisons: Comparisons::default(),
            envelope: false,
            probes: with_probes,
        },
    )?;
    // FEM, Timoshenko, Euler: the paper's Table 4 columns.
    let fem = Compared::run(
        scenario,
        Method::FiniteElements {
            elements_per_segment: loaded.elements_per_segment,
        },
        with_probes,
    )?;
    let euler = Compared::run(
        scenario,
        Method::TransferMatrix(BeamTheory::Euler),
        with_probes,
    )?;
    let frequencies = [
        fem.frequencies_hz.clone(),
        analysis.frequencies_hz().to_vec(),
        euler.frequencies_hz.clone(),
    ];
    let end = scenario.beam.supports.end_names().right;
    let quantities = transit_quantities(
        [&fem.transits, &analysis.transits, &euler.transits],
        [&fem.probes, &analysis.probes, &euler.probes],
        end,
    );
    let deviation =
        |f: f64, reference: f64| (reference != 0.0).then(|| (f / reference - 1.0) * 100.0);
    let made = provenance(scenario);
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
                let d = |k: usize| f[k].zip(f[0]).and_then(|(v, r)| deviation(v, r));
                say!(
                    out,
                    "deviation_from_fem_percent,{},0,{},{}",
                    i + 1,
                    show(d(1)),
                    show(d(2))
                );
            }
            for q in &quantities {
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
                .zip(&frequencies[1])
                .zip(&frequencies[2]);
            for (i, ((&fem, &t), &e)) in rows.enumerate() {
                say!(
                    out,
                    "{:>5}  {fem:>12.4}  {t:>12.4}  {e:>12.4}  {:>13}  {:>10}",
                    i + 1,
                    show(deviation(t, fem)),
                    show(deviation(e, fem))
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
            for q in &quantities {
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
        Format::Json => {
            let list = |f: &[f64]| f.iter().map(|&x| json_number(x)).collect::<Vec<_>>();
            let deviations = |k: usize| {
                frequencies[k]
                    .iter()
                    .zip(&frequencies[0])
                    .map(|(&f, &r)| deviation(f, r).map_or(serde_json::Value::Null, json_number))
                    .collect::<Vec<_>>()
            };
            let mut transit = serde_json::Map::new();
            for (k, model) in MODELS.iter().enumerate() {
                let mut m = serde_json::Map::new();
                for q in &quantities {
                    m.insert(
                        q.name.clone(),
                        q.values[k].map_or(serde_json::Value::Null, json_number),
                    );
                }
                transit.insert(model.to_string(), serde_json::Value::Object(m));
            }
            let v = json!({
                "elements_per_segment": loaded.elements_per_segment,
                "frequencies_hz": {
                    "fem": list(&frequencies[0]),
                    "timoshenko": list(&frequencies[1]),
                    "euler": list(&frequencies[2]),
                },
                "deviation_from_fem_percent": {
                    "timoshenko": deviations(1),
                    "euler": deviations(2),
                },
                "transit": transit,
                "provenance": provenance_json(&made),
            });
            say!(out, "{v:#}");
        }
    }
    Ok(())
}
