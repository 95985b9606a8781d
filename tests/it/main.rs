//! The integration tests, one binary so that CI links the crate once.
//! Each test states its tolerance and where the reference comes from.

mod app;
mod cli;
mod dynamics;
mod fem;
mod fuzz;
mod modal;
mod probes;
mod reliability;
mod render;
mod scenario;
mod studies;
mod support;
mod table4;
mod trust;
