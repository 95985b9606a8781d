//! Results to files other programs read.

use std::path::Path;

use crate::dynamics::{Envelope, ProbeHistory, TransitResult};
use crate::studies::SweepResult;

/// The header of the columns of one observation point at x.
pub fn probe_columns(x_m: f64) -> [String; 5] {
    [
        format!("deflection_at_{x_m}m_m"),
        format!("rotation_at_{x_m}m_rad"),
        format!("velocity_at_{x_m}m_m_per_s"),
        format!("moment_at_{x_m}m_n_m"),
        format!("shear_at_{x_m}m_n"),
    ]
}

/// The muzzle history and the histories at the observation points, one row
/// per time step: the muzzle's columns, then five per point, named by its x
/// (`deflection_at_2m_m`, `rotation_at_2m_rad`, `velocity_at_2m_m_per_s`,
/// `moment_at_2m_n_m`, `shear_at_2m_n`).
pub fn write_history(
    path: &Path,
    result: &TransitResult,
    probes: &[ProbeHistory],
) -> std::io::Result<()> {
    crate::files::write_atomically(path, |file| {
        write_history_to(&mut csv::Writer::from_writer(file), result, probes)
    })
}

/// The history's rows into any CSV writer.
fn write_history_to<W: std::io::Write>(
    writer: &mut csv::Writer<W>,
    result: &TransitResult,
    probes: &[ProbeHistory],
) -> std::io::Result<()> {
    let mut header: Vec<String> = [
        "time_s",
        "load_position_m",
        "muzzle_deflection_m",
        "muzzle_slope_rad",
        "muzzle_velocity_m_per_s",
    ]
    .map(String::from)
    .to_vec();
    for p in probes {
        header.extend(probe_columns(p.x_m));
    }
    writer.write_record(&header).map_err(std::io::Error::from)?;
    let mut row = Vec::with_capacity(header.len());
    for (i, (t, m)) in result.times_s.iter().zip(&result.muzzle).enumerate() {
        row.clear();
        row.push(t.to_string());
        row.push(
            result
                .load_position_m(i)
                .map_or(String::new(), |s| s.to_string()),
        );
        row.extend([m.deflection_m, m.slope_rad, m.velocity_m_per_s].map(|v| v.to_string()));
        for p in probes {
            row.extend(
                [
                    p.deflection_m[i],
                    p.rotation_rad[i],
                    p.velocity_m_per_s[i],
                    p.moment_n_m[i],
                    p.shear_n[i],
                ]
                .map(|v| v.to_string()),
            );
        }
        writer.write_record(&row).map_err(std::io::Error::from)?;
    }
    writer.flush()
}

/// The envelope as CSV, one row per point along the beam: the largest
/// |deflection| and |bending moment| and when they occur, the largest static
/// deflection with the load anywhere on its path (empty where the beam is
/// not held statically) and the dynamic amplification, their ratio.
pub fn write_envelope(
    path: &Path,
    envelope: &Envelope,
    static_deflection_m: Option<&[f64]>,
) -> std::io::Result<()> {
    crate::files::write_atomically(path, |file| {
        write_envelope_to(
            &mut csv::Writer::from_writer(file),
            envelope,
            static_deflection_m,
        )
    })
}

fn write_envelope_to<W: std::io::Write>(
    writer: &mut csv::Writer<W>,
    envelope: &Envelope,
    static_deflection_m: Option<&[f64]>,
) -> std::io::Result<()> {
    writer
        .write_record([
            "x_m",
            "max_abs_deflection_m",
            "time_of_max_deflection_s",
            "max_abs_moment_n_m",
            "time_of_max_moment_s",
            "static_max_deflection_m",
            "dynamic_amplification",
        ])
        .map_err(std::io::Error::from)?;
    for (i, p) in envelope.points.iter().enumerate() {
        let statics = static_deflection_m.map(|s| s[i]);
        let ratio = statics
            .filter(|s| *s > 0.0)
            .map(|s| p.max_abs_deflection_m / s);
        let text = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
        writer
            .write_record([
                p.x_m.to_string(),
                p.max_abs_deflection_m.to_string(),
                p.deflection_time_s.to_string(),
                p.max_abs_moment_n_m.to_string(),
                p.moment_time_s.to_string(),
                text(statics),
                text(ratio),
            ])
            .map_err(std::io::Error::from)?;
    }
    writer.flush()
}

/// A sweep as CSV: one row per point, in grid order (the first parameter
/// outer), a column per parameter and per result, units in the names; an
/// undefined result (λ_I at a held end) is left empty. The last two columns
/// say whether the point was computed (`status`: ok or failed) and, for a
/// failed one, why (`reason`).
pub fn write_sweep(path: &Path, result: &SweepResult) -> std::io::Result<()> {
    crate::files::write_atomically(path, |file| {
        let mut writer = csv::Writer::from_writer(file);
        write_sweep_to(&mut writer, result)?;
        writer.flush()
    })
}

/// The same rows into any CSV writer (stdout for `--format csv`).
pub fn write_sweep_to<W: std::io::Write>(
    writer: &mut csv::Writer<W>,
    result: &SweepResult,
) -> std::io::Result<()> {
    let header: Vec<String> = result
        .axes
        .iter()
        .map(|a| a.parameter.column())
        .chain(result.columns.iter().map(|c| c.name.clone()))
        .chain(["status".to_string(), "reason".to_string()])
        .collect();
    writer.write_record(&header).map_err(std::io::Error::from)?;
    for p in &result.points {
        let mut row: Vec<String> = p
            .values
            .iter()
            .chain(&p.outputs)
            .map(|v| {
                if v.is_finite() {
                    v.to_string()
                } else {
                    String::new()
                }
            })
            .collect();
        row.push(if p.failure.is_some() { "failed" } else { "ok" }.into());
        row.push(p.failure.clone().unwrap_or_default());
        writer.write_record(&row).map_err(std::io::Error::from)?;
    }
    Ok(())
}
