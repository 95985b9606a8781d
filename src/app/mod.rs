//! The interactive window (docs/theory.md §6): a simulation thread feeding frames over
//! a channel ([`simulation`]), the panels that change everything live
//! ([`panels`]), a background parameter study ([`studies`]), and the winit + wgpu + egui shell around them ([`window`]).
//! The 3D view is the renderer of `render` drawing into a texture the
//! central panel shows, so the window and `stepbeam render` draw alike.

pub mod editor;
pub mod messages;
pub mod panels;
pub mod simulation;
pub mod studies;
pub mod view;
pub mod window;
