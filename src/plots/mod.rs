//! The PNG plots (plotters, software-drawn, written whole): a sweep's line
//! plots, curve families and heat maps; the mode shapes; a transit's
//! histories and envelope.

pub mod chart;
pub mod figures;
pub mod shapes;
mod smooth;

pub use chart::PlotError;
pub use figures::{Metric, XAxis, default_metrics, write_figures};
