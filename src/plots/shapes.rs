//! Plots of the beam itself: each natural mode along the beam (φ and ψ,
//! nodes marked) and, for a transit, its histories and its envelope.

use std::path::{Path, PathBuf};

use super::chart::{LineChart, PlotError, Series, write_line_chart};
use crate::modal::ModeSet;
use crate::palette;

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
                footer: format!("{beam} · {footer}"),
            },
        )?;
        written.push(path);
    }
    Ok(written)
}
