//! The program's tests — the binary run as users run it, the window, the
//! renderer and the studies' files — one binary so that CI links the crate
//! once. The physics is tested in `crates/stepbeam-core/tests/`.

#![allow(clippy::unwrap_used)] // a failed unwrap is a failed test

mod app;
mod cli;
mod files_and_messages;
mod panels;
mod present;
mod readme;
mod render;
mod studies;
mod support;
mod trust;
