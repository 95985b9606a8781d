//! Results to files other programs read.

use std::path::Path;

use crate::dynamics::TransitResult;

/// The muzzle history of one transit as CSV, one row per time step: time,
/// load position (empty once it has left), deflection, slope, velocity.
pub fn write_muzzle_history(path: &Path, result: &TransitResult) -> std::io::Result<()> {
    let mut writer = csv::Writer::from_path(path).map_err(std::io::Error::from)?;
    writer
        .write_record([
            "time_s",
            "load_position_m",
            "muzzle_deflection_m",
            "muzzle_slope_rad",
            "muzzle_velocity_m_per_s",
        ])
        .map_err(std::io::Error::from)?;
    for (i, (t, m)) in result.times_s.iter().zip(&result.muzzle).enumerate() {
        let position = result
            .load_position_m(i)
            .map_or(String::new(), |s| s.to_string());
        writer
            .write_record([
                t.to_string(),
                position,
                m.deflection_m.to_string(),
                m.slope_rad.to_string(),
                m.velocity_m_per_s.to_string(),
            ])
            .map_err(std::io::Error::from)?;
    }
    writer.flush()
}
