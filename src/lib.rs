//! stepbeam: the program around the physics of `stepbeam-core` — the
//! command line ([`cli`]), the window ([`app`]), the renderer that draws a
//! scene to a window or a PNG ([`render`]), and the studies' plots
//! ([`plots`]).
//!
//! The physics modules are re-exported under their own names, so that
//! `stepbeam::modal` is `stepbeam_core::modal`.

pub use stepbeam_core::{
    analysis, dynamics, export, fem, files, modal, model, provenance, records, scenario, statics,
    studies, text,
};

pub mod app;
pub mod cli;
pub mod palette;
pub mod plots;
pub mod present;
pub mod render;
