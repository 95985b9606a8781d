//! stepbeam: the transverse vibration of stepped Timoshenko beams under a
//! moving load that carries inertia.
//!
//! The data flow is the module order: a [`scenario`] file becomes a beam
//! [`model`]; [`modal`] analysis gives its natural modes; [`dynamics`] steps the
//! moving-load transit on them and reads results anywhere along the beam,
//! with [`statics`] for the exact static solution; [`analysis`] runs either
//! method for the front ends; [`studies`] sweeps parameters over grids; the
//! [`cli`] prints and writes the results, the [`app`] shows them live.

pub mod analysis;
pub mod app;
pub mod cli;
pub mod dynamics;
pub mod export;
pub mod fem;
pub mod files;
pub mod modal;
pub mod model;
pub mod numerics;
pub mod render;
pub mod scenario;
pub mod statics;
pub mod studies;
pub mod text;
