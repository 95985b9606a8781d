//! Plots of the beam itself: each natural mode along the beam (φ and ψ,
//! nodes marked) and, for a transit, its histories and its envelope.

use std::path::{Path, PathBuf};

use super::chart::{LineChart, PlotError, Series, write_line_chart};
use crate::dynamics::PointState;
use crate::modal::ModeSet;
use crate::palette;
use crate::text::deflection_unit;

/// Points along the beam of a plotted shape.
const SHAPE_INTERVALS: usize = 400;

/// `values` over their largest magnitude (all 0 where they are).
fn normalised(values: &[f64]) -> Vec<f64> {
    let peak = values.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    values
        .iter()
        .map(|v| if peak > 0.0 { v / peak } else { 0.0 })
        .collect()
}

/// Marks at the points (x, 0): lone points between breaks, which the chart
/// draws as dots.
pub fn marks(xs: &[f64]) -> Vec<(f64, f64)> {
    xs.iter().flat_map(|&x| [(x, 0.0), (x, f64::NAN)]).collect()
}

/// A PNG per mode into `dir`, `mode-01.png`, …: φ/max|φ| and ψ/max|ψ| along
/// the beam with the nodes marked, the frequency in the title; `beam` names
/// the beam and theory, `footer` what made the plot. The files written.
pub fn write_mode_plots(
    dir: &Path,
    modes: &ModeSet,
    beam: &str,
    footer: &str,
) -> Result<Vec<PathBuf>, PlotError> {
    let xs = modes.stations_m(SHAPE_INTERVALS);
    let mut written = Vec::new();
    let width = modes.len().to_string().len().max(2);
    for (i, mode) in modes.modes().iter().enumerate() {
        let values: Vec<_> = xs.iter().map(|&x| modes.value(i, x)).collect();
        let phi = normalised(&values.iter().map(|v| v.deflection).collect::<Vec<_>>());
        let psi = normalised(&values.iter().map(|v| v.rotation).collect::<Vec<_>>());
        let nodes = modes.nodes_m(i);
        let mut series = vec![
            Series {
                label: "φ / max |φ|, deflection".into(),
                color: palette::INERTIAL,
                points: xs.iter().copied().zip(phi).collect(),
                dashed: false,
            },
            Series {
                label: "ψ / max |ψ|, section rotation".into(),
                color: palette::GRAVITY_ONLY,
                points: xs.iter().copied().zip(psi).collect(),
                dashed: true,
            },
        ];
        if !nodes.is_empty() {
            series.push(Series {
                label: format!(
                    "node{} at x = {} m",
                    if nodes.len() == 1 { "" } else { "s" },
                    nodes
                        .iter()
                        .map(|x| crate::text::number_to(*x, 4))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
                color: [40, 44, 52],
                points: marks(&nodes),
                dashed: false,
            });
        }
        let path = dir.join(format!("mode-{:0width$}.png", i + 1));
        write_line_chart(
            &path,
            &LineChart {
                title: format!(
                    "Mode {}: {} Hz ({} rad/s), mass-normalised shape",
                    i + 1,
                    crate::text::number_to(mode.frequency_hz(), 6),
                    crate::text::number_to(mode.omega_rad_s, 6)
                ),
                x_label: "x along the beam (m)".into(),
                y_label: "shape / its largest value".into(),
                series,
                log_x: false,
                y_down: false,
                footer: format!("{beam} · {footer}"),
            },
        )?;
        written.push(path);
    }
    Ok(written)
}

/// The series of one quantity under both load models over time.
fn both_models(label: &str, times_s: [&[f64]; 2], values: [&[f64]; 2], scale: f64) -> Vec<Series> {
    [
        ("inertial", palette::INERTIAL, false),
        ("gravity only", palette::GRAVITY_ONLY, true),
    ]
    .iter()
    .enumerate()
    .map(|(i, &(model, color, dashed))| Series {
        label: format!("{label}, {model}"),
        color,
        points: times_s[i]
            .iter()
            .zip(values[i])
            .map(|(t, v)| (t * 1e3, v * scale))
            .collect(),
        dashed,
    })
    .collect()
}

/// A transit's plots into `dir`: the right end's deflection history (where
/// it moves) and each observation point's, under both load models, and the
/// envelope along the beam. `beam` names the beam, `footer` what made the
/// plots. The files written.
pub fn write_transit_plots(
    dir: &Path,
    analysis: &crate::analysis::Analysis,
    beam: &str,
    footer: &str,
) -> Result<Vec<PathBuf>, PlotError> {
    let footer = format!("{beam} · {footer}");
    let names = analysis.scenario.beam.end_names();
    let (inertial, gravity) = (&analysis.transits.inertial, &analysis.transits.gravity_only);
    let times = [inertial.times_s.as_slice(), gravity.times_s.as_slice()];
    let mut written = Vec::new();
    let load = &analysis.scenario.load;
    let what = load.caption();
    if analysis.muzzle_moves() {
        let values: [Vec<f64>; 2] =
            [inertial, gravity].map(|r| r.muzzle.iter().map(|m| m.deflection_m).collect());
        let largest = values.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
        let (unit, scale) = deflection_unit(largest);
        let path = dir.join(format!("{}-deflection.png", names.right.replace(' ', "-")));
        write_history_pair(
            &path,
            &format!("The {}'s deflection, {what}", names.right),
            both_models(names.right, times, [&values[0], &values[1]], scale),
            unit,
            [&values[0], &values[1]],
            times,
            &footer,
        )?;
        written.push(path);
    }
    for (j, probe) in analysis.probes.iter().enumerate() {
        let values = [
            probe.histories[0].deflection_m.as_slice(),
            probe.histories[1].deflection_m.as_slice(),
        ];
        let largest = values
            .iter()
            .copied()
            .flatten()
            .fold(0.0_f64, |m, v| m.max(v.abs()));
        let (unit, scale) = deflection_unit(largest);
        let x = crate::text::number(probe.x_m);
        let path = dir.join(format!("point-{}-deflection.png", j + 1));
        write_history_pair(
            &path,
            &format!("Deflection at x = {x} m, {what}"),
            both_models(&format!("x = {x} m"), times, values, scale),
            unit,
            values,
            times,
            &footer,
        )?;
        written.push(path);
    }
    if let Some((envelope, _)) = &analysis.envelope {
        use crate::dynamics::Field;
        let largest = envelope
            .largest(Field::Deflection)
            .map_or(0.0, |p| p.deflection_m.largest_abs());
        let (unit, scale) = deflection_unit(largest);
        let panel = |field: Field, title: &str, y_label: String, scale: f64| {
            along_beam(
                title,
                y_label,
                vec![
                    Series {
                        label: "largest".into(),
                        color: palette::INERTIAL,
                        points: envelope
                            .points
                            .iter()
                            .map(|p| (p.x_m, p.of(field).max * scale))
                            .collect(),
                        dashed: false,
                    },
                    Series {
                        label: "smallest".into(),
                        color: palette::GRAVITY_ONLY,
                        points: envelope
                            .points
                            .iter()
                            .map(|p| (p.x_m, p.of(field).min * scale))
                            .collect(),
                        dashed: true,
                    },
                ],
            )
        };
        let model = analysis.scenario.load.model.name();
        let charts = [
            panel(
                Field::Deflection,
                &format!("Envelope, {model} load, {what}: deflection"),
                format!("y ({unit}, + down, along gravity)"),
                scale,
            ),
            panel(Field::Moment, "bending moment", "M (kN·m)".into(), 1e-3),
            panel(Field::Shear, "shear force", "Q (kN)".into(), 1e-3),
        ];
        let path = dir.join("envelope.png");
        super::chart::write_stacked_charts(&path, &charts, &footer)?;
        written.push(path);
    }
    Ok(written)
}

/// A deflection's history under both load models (`series`, in `unit`),
/// and below it, on its own axis, the inertial minus the gravity-only one:
/// the two curves lie within a few per cent of each other, and λ_I is
/// their difference.
fn write_history_pair(
    path: &Path,
    title: &str,
    series: Vec<Series>,
    unit: &str,
    values_m: [&[f64]; 2],
    times_s: [&[f64]; 2],
    footer: &str,
) -> Result<(), PlotError> {
    // The two records share their time steps up to the shorter's end.
    let steps = values_m[0].len().min(values_m[1].len());
    let difference_m: Vec<f64> = (0..steps)
        .map(|k| values_m[0][k] - values_m[1][k])
        .collect();
    let largest = difference_m.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let (difference_unit, difference_scale) = deflection_unit(largest);
    let history = |title: &str, y_label: String, series: Vec<Series>| LineChart {
        title: title.to_string(),
        x_label: "time t (ms)".into(),
        y_label,
        series,
        log_x: false,
        y_down: true,
        footer: String::new(),
    };
    let charts = [
        history(title, format!("deflection ({unit}, + down)"), series),
        history(
            "inertial minus gravity only",
            format!("difference ({difference_unit}, + down)"),
            vec![Series {
                label: "inertial − gravity only".into(),
                color: palette::INERTIAL,
                points: times_s[0][..steps]
                    .iter()
                    .zip(&difference_m)
                    .map(|(t, d)| (t * 1e3, d * difference_scale))
                    .collect(),
                dashed: false,
            }],
        ),
    ];
    super::chart::write_stacked_charts(path, &charts, footer)
}

/// A chart of `series` along the beam (x in m), for a stack whose footer
/// is drawn once below it.
fn along_beam(title: &str, y_label: String, series: Vec<Series>) -> LineChart {
    LineChart {
        title: title.to_string(),
        x_label: "x along the beam (m)".into(),
        // A deflection's label says "+ down": drawn so.
        y_down: y_label.contains("+ down"),
        y_label,
        series,
        log_x: false,
        footer: String::new(),
    }
}

/// The beam at one instant, `when` (its time and where the load is):
/// deflection, rotation, moment and shear along it, stacked.
pub fn write_beam_at(
    path: &Path,
    states: &[PointState],
    when: &str,
    footer: &str,
) -> Result<(), PlotError> {
    let largest = states
        .iter()
        .fold(0.0_f64, |m, p| m.max(p.deflection_m.abs()));
    let (unit, scale) = deflection_unit(largest);
    let panel = |title: &str, y_label: String, f: &dyn Fn(&PointState) -> f64, color| {
        along_beam(
            title,
            y_label,
            vec![Series {
                label: title.to_string(),
                color,
                points: states.iter().map(|p| (p.x_m, f(p))).collect(),
                dashed: false,
            }],
        )
    };
    let charts = [
        panel(
            &format!("The beam at {when}: deflection"),
            format!("y ({unit}, + down, along gravity)"),
            &|p| p.deflection_m * scale,
            palette::INERTIAL,
        ),
        panel(
            "section rotation",
            "θ (µrad)".into(),
            &|p| p.rotation_rad * 1e6,
            palette::GRAVITY_ONLY,
        ),
        panel(
            "bending moment",
            "M (kN·m)".into(),
            &|p| p.moment_n_m * 1e-3,
            palette::EULER,
        ),
        panel(
            "shear force",
            "Q (kN)".into(),
            &|p| p.shear_n * 1e-3,
            palette::FEM,
        ),
    ];
    super::chart::write_stacked_charts(path, &charts, footer)
}
