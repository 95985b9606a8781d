//! Reading a travel curve's table: CSV with the columns `time_s` and
//! `position_m` (in any order, among others an interior ballistics code
//! may write), `#` lines skipped; a problem names the file's line.

use std::path::Path;

use crate::dynamics::{TravelCurve, TravelError};

/// The most rows a travel table may have.
pub const MAX_TRAVEL_ROWS: usize = 1_000_000;

/// The curve in `path`, or what is wrong with it, saying where.
pub fn read_travel(path: &Path) -> Result<TravelCurve, String> {
    let shown = path.display();
    let bytes = crate::files::read_input(path, super::MAX_FILE_BYTES * 8)
        .map_err(|e| format!("cannot read the travel table {shown}: {e}"))?;
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(bytes.as_slice());
    let headers = reader
        .headers()
        .map_err(|e| format!("{shown}: {e}"))?
        .clone();
    let column = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            format!(
                "{shown}: no column {name:?}; a travel table has the columns time_s,position_m (its header says: {})",
                headers.iter().collect::<Vec<_>>().join(",")
            )
        })
    };
    let (time, position) = (column("time_s")?, column("position_m")?);
    let mut rows = Vec::new();
    let mut lines = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| format!("{shown}: {e}"))?;
        let line = record.position().map_or(0, |p| p.line());
        let number = |k: usize, what: &str| {
            let text = record.get(k).unwrap_or("");
            text.parse::<f64>()
                .map_err(|_| format!("{shown} line {line}: {what} {text:?} is not a number"))
        };
        rows.push((number(time, "time_s")?, number(position, "position_m")?));
        lines.push(line);
        if rows.len() > MAX_TRAVEL_ROWS {
            return Err(format!(
                "{shown}: more than {MAX_TRAVEL_ROWS} rows; a travel table needs a few hundred"
            ));
        }
    }
    let line_of = |row: usize| lines.get(row - 1).copied().unwrap_or(0);
    TravelCurve::new(&rows)
        .map(|mut curve| {
            curve.source = Some(std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf()));
            curve
        })
        .map_err(|e| match e {
            TravelError::TooFewRows { .. } => format!("{shown}: {e}"),
            TravelError::NotFinite { row, .. }
            | TravelError::TimeNotIncreasing { row, .. }
            | TravelError::PositionNotIncreasing { row, .. } => {
                format!("{shown} line {}: {e}", line_of(row))
            }
        })
}
