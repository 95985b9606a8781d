//! A study as a record (`stepbeam sweep --format json`): the parameters,
//! and each point's values under the names of the sweep's CSV columns.

use std::collections::BTreeMap;

use serde::Serialize;

use crate::studies::SweepResult;

/// One point of a study: each parameter's and each result's value by its
/// column's name (`load.mass` as `mass_kg`, `inertia_coefficient_percent`;
/// null where undefined), its status, and why where it is not `ok`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepPointRecord {
    /// The values, by the names of `stepbeam sweep`'s CSV columns.
    #[serde(flatten)]
    pub values: BTreeMap<String, f64>,
    /// `ok`, `unresolved` (Δt does not resolve it) or `failed`.
    pub status: &'static str,
    /// Why a point is not `ok`; absent where it is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}

/// A study's record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepRecord {
    /// The parameters varied, by their paths (`load.mass`).
    pub parameters: Vec<String>,
    /// The grid's points, done or not.
    pub points_total: usize,
    /// Whether the study was interrupted (then only the points done).
    pub cancelled: bool,
    /// The points done, in grid order.
    pub points: Vec<SweepPointRecord>,
}

impl SweepRecord {
    /// The record of `result`.
    pub fn of(result: &SweepResult) -> SweepRecord {
        let names: Vec<String> = result
            .axes
            .iter()
            .map(|a| a.parameter.column())
            .chain(result.columns.iter().map(|c| c.name.clone()))
            .collect();
        SweepRecord {
            parameters: result.axes.iter().map(|a| a.parameter.path()).collect(),
            points_total: result.total,
            cancelled: result.cancelled,
            points: result
                .points
                .iter()
                .map(|p| SweepPointRecord {
                    values: names
                        .iter()
                        .cloned()
                        .zip(p.values.iter().chain(&p.outputs).copied())
                        .collect(),
                    status: p.status(),
                    reason: (!p.reason().is_empty()).then(|| p.reason().to_string()),
                })
                .collect(),
        }
    }
}
