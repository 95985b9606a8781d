//! The studies' plots: PNG line plots, curve families and heat maps of a
//! sweep's results (plotters, software-drawn, written whole).

pub mod chart;
pub mod figures;

pub use chart::PlotError;
pub use figures::{Metric, default_metrics, write_figures};
