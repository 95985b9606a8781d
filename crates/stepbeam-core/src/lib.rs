//! stepbeam-core: the physics of stepbeam, without a window, a GPU or a
//! plot — the transverse vibration of stepped Timoshenko beams under a
//! moving load that carries inertia.
//!
//! The data flow is the module order: a [`scenario`] becomes a beam
//! [`model`]; [`field`] solves one uniform segment in closed form; [`modal`]
//! analysis gives the beam's natural modes; [`dynamics`]
//! steps the moving-load transit on them and reads results anywhere along
//! the beam, with [`statics`] for the exact static solution; [`fem`] is
//! the independent finite-element reference; [`analysis`] runs one
//! scenario for every front end; [`studies`] sweeps parameters over grids;
//! [`export`] and [`files`] write results whole. The theory is in
//! `docs/theory.md`, its checks in `docs/verification.md`.

pub mod analysis;
pub mod derived;
pub mod dynamics;
pub mod export;
pub mod fem;
pub mod field;
pub mod files;
pub mod modal;
pub mod model;
pub mod numerics;
pub mod provenance;
pub mod scenario;
pub mod statics;
pub mod studies;
pub mod text;
