//! Parameter studies (docs/theory.md §4): sweeps over one or two parameters
//! of a scenario, and the paper's own studies with a report of its claims.
//! Their plots are drawn by the program (`stepbeam`'s `plots`), not here.

pub mod paper;
pub mod parameter;
pub mod sweep;

pub use parameter::{Axis, Parameter, ParameterError, parameter_names};
pub use sweep::{
    Column, MAX_POINTS, MAX_STREAMED_POINTS, Point, StreamSummary, Sweep, SweepError, SweepResult,
};
