//! The two exceptions stepbeam raises, and what becomes which.

use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

create_exception!(
    stepbeam,
    ScenarioError,
    PyValueError,
    "A scenario's value refused (a ValueError): the message names the field, the value and where it came from, as the command line prints it."
);

create_exception!(
    stepbeam,
    RefusedError,
    PyRuntimeError,
    "A computation stepbeam refuses because it cannot be sure of the answer (an unstable scheme, an unresolved count of frequencies, a budget it would blow): the message says why and what would work."
);

/// A scenario that does not read or does not pass its checks.
pub fn scenario(e: stepbeam_core::ScenarioError) -> PyErr {
    ScenarioError::new_err(e.to_string())
}

/// A computation refused.
pub fn refused(e: impl std::fmt::Display) -> PyErr {
    RefusedError::new_err(e.to_string())
}
