#![allow(clippy::unwrap_used)] // a benchmark that cannot run has nothing to measure
//! The window's responsiveness: from a slider change to the first frame of
//! the new transit (target: within one 16 ms frame, Table 1 beam, 8 modes),
//! and the CPU cost of one UI frame with every panel open.
//!
//! cargo bench --bench window

use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use stepbeam::app::panels::AppState;
use stepbeam::app::simulation::{Command, Simulation};
use stepbeam::scenario::Scenario;

fn slider_to_frame(c: &mut Criterion) {
    let simulation = Simulation::spawn(Scenario::default(), || {}).unwrap();
    let mut generation = 1;
    simulation
        .wait_for_frame(Duration::from_secs(10), |f| f.generation == 1)
        .expect("running");
    c.bench_function("slider change to the first frame of the new transit", |b| {
        b.iter_custom(|iterations| {
            let mut total = Duration::ZERO;
            for i in 0..iterations {
                let mut scenario = Scenario::default();
                scenario.load.mass_kg = 10.0 + (i % 7) as f64;
                generation += 1;
                let started = Instant::now();
                simulation.send(Command::SetScenario(Box::new(scenario)));
                simulation
                    .wait_for_frame(Duration::from_secs(10), |f| f.generation == generation)
                    .expect("a frame of the new scenario");
                total += started.elapsed();
            }
            total
        })
    });
}

fn ui_frame(c: &mut Criterion) {
    let simulation = Simulation::spawn(Scenario::default(), || {}).unwrap();
    let mut state = AppState::new(Scenario::default());
    state.frame = simulation.wait_for_frame(Duration::from_secs(10), |_| true);
    let context = egui::Context::default();
    let input = || egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(1440.0, 900.0),
        )),
        ..Default::default()
    };
    c.bench_function(
        "UI frame CPU, every panel open (layout + tessellation)",
        |b| {
            b.iter(|| {
                let output = context.run_ui(input(), |ui| state.ui(ui, None));
                state.take_actions();
                context.tessellate(output.shapes, output.pixels_per_point)
            })
        },
    );
}

criterion_group!(benches, slider_to_frame, ui_frame);
criterion_main!(benches);
