//! `stepbeam.sweep`: a study over a grid of one or two parameters, run in
//! parallel in Rust with the GIL released, interruptible with Ctrl-C; its
//! columns are those of `stepbeam sweep`'s CSV. A range of the grid's
//! points runs alone, for a study split across a Dask cluster.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use numpy::PyArray1;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use stepbeam_core::studies::{Axis, Sweep, SweepError};

use crate::analyses::chosen;
use crate::errors;
use crate::scenario::PyScenario;

/// The most a sweep's columns may take in memory; a larger study is split
/// in chunks (`stepbeam.dask.sweep`) or streamed to a file (`stepbeam sweep`).
const MAX_COLUMN_BYTES: usize = 2 << 30;

/// How often a running sweep looks for Ctrl-C.
const SIGNAL_POLL: Duration = Duration::from_millis(20);

/// The axes of a grid: `{name: values}`, one or two, in order; values a
/// number, a sequence or a numpy array.
fn axes(grid: &Bound<'_, PyDict>, scenario: &PyScenario) -> PyResult<Vec<Axis>> {
    grid.iter()
        .map(|(key, values)| {
            let name: String = key
                .extract()
                .map_err(|_| PyTypeError::new_err("the grid's keys are names (str)"))?;
            let values: Vec<f64> = match values.extract::<f64>() {
                Ok(v) => vec![v],
                Err(_) => values.extract().map_err(|_| {
                    PyTypeError::new_err(format!(
                        "grid {name:?}: expected numbers (a list, a tuple or a numpy array)"
                    ))
                })?,
            };
            let axis = Axis::new(&name, values)
                .and_then(|axis| axis.check(&scenario.scenario).map(|()| axis))
                .map_err(|e| errors::ScenarioError::new_err(format!("grid {name:?}: {e}")))?;
            Ok(axis)
        })
        .collect()
}

fn sweep_error(e: SweepError) -> PyErr {
    match e {
        SweepError::TooManyPoints { .. } => errors::refused(e),
        other => errors::ScenarioError::new_err(other.to_string()),
    }
}

/// The grid's size and its column names (the axes', the results', then
/// `status` and `reason`), the grid checked but not its points: what a
/// cluster's client needs to split it.
#[pyfunction]
#[pyo3(signature = (scenario, grid, model=None, elements_per_segment=None))]
pub fn sweep_plan(
    scenario: &PyScenario,
    grid: &Bound<'_, PyDict>,
    model: Option<&str>,
    elements_per_segment: Option<usize>,
) -> PyResult<(usize, Vec<String>)> {
    let (sc, method) = chosen(scenario, model, elements_per_segment, "stepbeam.sweep")?;
    let axes = axes(grid, &sc)?;
    let sweep = Sweep::new_in(sc.scenario, method, axes, 0..0).map_err(sweep_error)?;
    Ok((
        sweep.len(),
        stepbeam_core::export::sweep_header(sweep.axes(), &sweep.columns()),
    ))
}

/// The points from `start` to `stop` of a grid (all by default): the
/// columns by name, in `stepbeam sweep`'s order, as numpy arrays (`status`
/// and `reason` as lists of str).
#[pyfunction]
#[pyo3(signature = (scenario, grid, model=None, elements_per_segment=None, start=None, stop=None))]
pub fn sweep<'py>(
    py: Python<'py>,
    scenario: &PyScenario,
    grid: &Bound<'_, PyDict>,
    model: Option<&str>,
    elements_per_segment: Option<usize>,
    start: Option<usize>,
    stop: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let (sc, method) = chosen(scenario, model, elements_per_segment, "stepbeam.sweep")?;
    let axes = axes(grid, &sc)?;
    let total: usize = axes.iter().map(|a| a.values.len()).product();
    let (start, stop) = (start.unwrap_or(0), stop.unwrap_or(total));
    if start > stop || stop > total {
        return Err(PyValueError::new_err(format!(
            "start={start}, stop={stop}: a range of the grid's {total} points, 0 ≤ start ≤ stop ≤ {total}"
        )));
    }
    let sweep = py
        .detach(|| Sweep::new_in(sc.scenario.clone(), method, axes, start..stop))
        .map_err(sweep_error)?;
    let names = stepbeam_core::export::sweep_header(sweep.axes(), &sweep.columns());
    let numbers = names.len() - 2;
    let points = stop - start;
    let bytes = points.saturating_mul(numbers).saturating_mul(8);
    if bytes > MAX_COLUMN_BYTES {
        return Err(errors::refused(format!(
            "the sweep's {points} points would take {} in memory, more than the {} kept: split the grid in chunks (stepbeam.dask.sweep, or start= and stop=), or stream it to a file with `stepbeam sweep`",
            stepbeam_core::text::bytes(bytes as f64),
            stepbeam_core::text::bytes(MAX_COLUMN_BYTES as f64)
        )));
    }
    let cancel = AtomicBool::new(false);
    let mut columns: Vec<Vec<f64>> = vec![Vec::with_capacity(points); numbers];
    let mut status: Vec<&'static str> = Vec::with_capacity(points);
    let mut reason: Vec<String> = Vec::with_capacity(points);
    // The sweep runs on a thread of its own; this one, detached from
    // Python, wakes every SIGNAL_POLL to let Python's signal handlers run
    // (Ctrl-C raises KeyboardInterrupt), and cancels the sweep on one.
    let interrupted: (bool, Option<PyErr>) = py.detach(|| {
        std::thread::scope(|scope| {
            let worker = scope.spawn(|| {
                sweep.run_range_in_order(start..stop, &|_| (), &cancel, &|_| (), &mut |p, ()| {
                    for (column, v) in columns.iter_mut().zip(p.values.iter().chain(&p.outputs)) {
                        column.push(*v);
                    }
                    status.push(p.status());
                    reason.push(p.reason().to_string());
                    true
                })
            });
            let mut interrupted = None;
            while !worker.is_finished() {
                std::thread::sleep(SIGNAL_POLL);
                if interrupted.is_none()
                    && let Err(e) = Python::attach(|py| py.check_signals())
                {
                    cancel.store(true, Ordering::Relaxed);
                    interrupted = Some(e);
                }
            }
            (worker.join().is_ok(), interrupted)
        })
    });
    match interrupted {
        (_, Some(e)) => return Err(e),
        (false, None) => {
            return Err(errors::refused(
                "the sweep stopped on an internal error; please report it with the scenario",
            ));
        }
        (true, None) => {}
    }
    let out = PyDict::new(py);
    for (name, column) in names.iter().zip(columns) {
        out.set_item(name, PyArray1::from_vec(py, column))?;
    }
    out.set_item("status", PyList::new(py, status)?)?;
    out.set_item("reason", PyList::new(py, reason)?)?;
    Ok(out)
}
