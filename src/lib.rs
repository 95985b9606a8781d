//! stepbeam: the program around the physics of `stepbeam-core` — the
//! command line ([`cli`]), the window ([`app`]), the renderer that draws a
//! scene to a window or a PNG ([`render`]), and the studies' plots
//! ([`plots`]).
//!
//! The physics modules are re-exported under their own names, so that
//! `stepbeam::modal` is `stepbeam_core::modal`.

pub use stepbeam_core::{
    analysis, dynamics, export, fem, files, modal, model, numerics, provenance, scenario, statics,
    studies, text,
};

pub mod app;
pub mod cli;
pub mod palette;
pub mod plots;
pub mod present;
pub mod render;

/// The program's allocator, in every binary built on this crate (the
/// command line, the window, the benchmarks and the tests): a study runs
/// millions of short transits, each setting up and dropping some thirty
/// small buffers, and mimalloc's per-thread free lists serve those at about a
/// tenth of a study's instructions less than the system allocator (glibc's
/// spills them past its per-thread cache). `stepbeam-core` leaves the
/// choice to whoever embeds it.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;
