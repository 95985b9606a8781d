//! `stepbeam compare`: the paper's Table 4 for any scenario — frequencies by
//! Timoshenko and Euler transfer matrices and by finite elements, with the
//! deviations from the finite elements — and the exit response of each.

use serde_json::json;

use super::out::{Out, say};
use super::output::{json_number, load_summary, trim_number};
use super::{CliError, CompareArgs, Format, Method, load_scenario};
use crate::analysis::{Analysis, Compared, Comparisons, Request};
use crate::dynamics::LoadComparison;
use crate::model::BeamTheory;

pub fn execute(args: &CompareArgs, out: &mut Out<'_>) -> Result<(), CliError> {
    let loaded = load_scenario(&args.scenario, |_| {})?;
    let scenario = &loaded.scenario;
    let analysis = Analysis::run(
        scenario,
        &Request {
            method: Method::TransferMatrix(BeamTheory::Timoshenko),
            comparisons: Comparisons::default(),
            envelope: false,
            probes: false,
        },
    )?;
    // FEM, Timoshenko, Euler: the paper's Table 4 columns.
    let fem = Compared::run(
        scenario,
        Method::FiniteElements {
            elements_per_segment: loaded.elements_per_segment,
        },
        false,
    )?;
    let euler = Compared::run(scenario, Method::TransferMatrix(BeamTheory::Euler), false)?;
    let frequencies = [
        fem.frequencies_hz.clone(),
        analysis.frequencies_hz().to_vec(),
        euler.frequencies_hz.clone(),
    ];
    let transits = [&fem.transits, &analysis.transits, &euler.transits];
    let deviation =
        |f: f64, reference: f64| (reference != 0.0).then(|| (f / reference - 1.0) * 100.0);
    match args.scenario.format {
        Format::Csv => {
            say!(
                out,
                "mode,fem_hz,timoshenko_hz,euler_hz,timoshenko_deviation_percent,euler_deviation_percent"
            );
            let rows = frequencies[0]
                .iter()
                .zip(&frequencies[1])
                .zip(&frequencies[2]);
            for (i, ((&fem, &t), &e)) in rows.enumerate() {
                let show = |d: Option<f64>| d.map_or(String::new(), |d| d.to_string());
                say!(
                    out,
                    "{},{fem},{t},{e},{},{}",
                    i + 1,
                    show(deviation(t, fem)),
                    show(deviation(e, fem))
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
            say!(
                out,
                "{}, {} modes",
                load_summary(scenario),
                scenario.solver.mode_count
            );
            say!(
                out,
                "{:<36}{:>14}{:>14}{:>14}",
                "muzzle at exit",
                "FEM",
                "Timoshenko",
                "Euler"
            );
            type Row = fn(&LoadComparison) -> Option<f64>;
            let rows: [(&str, Row); 5] = [
                ("  deflection, inertial (µm)", |c| {
                    Some(c.inertial.exit().deflection_m * 1e6)
                }),
                ("  deflection, gravity-only (µm)", |c| {
                    Some(c.gravity_only.exit().deflection_m * 1e6)
                }),
                ("  inertia coefficient λ_I (%)", |c| {
                    c.inertia_coefficient_percent()
                }),
                ("  slope, inertial (µrad)", |c| {
                    Some(c.inertial.exit().slope_rad * 1e6)
                }),
                ("  launch-angle disturbance (mrad)", |c| {
                    Some(c.inertial.exit().launch_angle_disturbance_rad() * 1e3)
                }),
            ];
            say!(
                out,
                "{:<36}{:>14}{:>14}{:>14}",
                "  (resolution)",
                format!(
                    "{} elements",
                    loaded.elements_per_segment * beam.segments.len()
                ),
                format!("{} modes", scenario.solver.mode_count),
                format!("{} modes", scenario.solver.mode_count)
            );
            for (label, value) in rows {
                let cell =
                    |c: &LoadComparison| value(c).map_or("—".into(), |v| format!("{v:.4}"));
                say!(
                    out,
                    "{label:<36}{:>14}{:>14}{:>14}",
                    cell(transits[0]),
                    cell(transits[1]),
                    cell(transits[2])
                );
            }
            say!(
                out,
                "\nThe inertial Timoshenko figures depend on the resolution: under a point mass\n\
                 the centreline has a shear kink, and the centripetal term mṡ²y″ samples it\n\
                 (README, \"Known limits\"). Gravity-only and Euler figures converge."
            );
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
            let transit = |c: &LoadComparison| {
                let e = c.inertial.exit();
                json!({
                    "inertial_exit_deflection_m": json_number(e.deflection_m),
                    "gravity_only_exit_deflection_m": json_number(c.gravity_only.exit().deflection_m),
                    "inertia_coefficient_percent":
                        c.inertia_coefficient_percent().map_or(serde_json::Value::Null, json_number),
                    "exit_slope_rad": json_number(e.slope_rad),
                    "launch_angle_disturbance_mrad": json_number(e.launch_angle_disturbance_rad() * 1e3),
                })
            };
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
                "transit": {
                    "fem": transit(transits[0]),
                    "timoshenko": transit(transits[1]),
                    "euler": transit(transits[2]),
                },
            });
            say!(out, "{v:#}");
        }
    }
    Ok(())
}
