//! stepbeam from Python: the extension module `stepbeam._native`, on the
//! front door of `stepbeam-core`. The Python package (`python/stepbeam`)
//! wraps what it returns — the core's records as dictionaries, their
//! columns as numpy arrays — in typed, documented results.
//!
//! Every value a user gives is checked by the core's own rules, and every
//! refusal is a Python exception: `ScenarioError` (a `ValueError`) for a
//! value, `RefusedError` for a computation that cannot be sure.

mod analyses;
mod errors;
mod scenario;
mod sweep;

use pyo3::prelude::*;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("ScenarioError", py.get_type::<errors::ScenarioError>())?;
    m.add("RefusedError", py.get_type::<errors::RefusedError>())?;
    m.add_class::<scenario::PyScenario>()?;
    m.add_class::<analyses::RunOutput>()?;
    m.add_function(wrap_pyfunction!(analyses::modes, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::run, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::shape, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::compare, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::_bench_run, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep_plan, m)?)?;
    Ok(())
}
