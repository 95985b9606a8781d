//! Parameter studies (docs/theory.md §4): sweeps over one or two parameters of a
//! scenario, their plots, and the paper's own studies with a report of its
//! claims.

pub mod figures;
pub mod paper;
pub mod parameter;
pub mod plot;
pub mod sweep;

pub use figures::{Metric, default_metrics, write_figures};
pub use parameter::{Axis, Parameter, ParameterError};
pub use sweep::{Column, Point, Sweep, SweepError, SweepResult};
