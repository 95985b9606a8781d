#![allow(clippy::unwrap_used)] // a benchmark that cannot run has nothing to measure
//! The window's responsiveness: from a slider change to the first frame of
//! the new transit (target: within one 16 ms frame, Table 1 beam, 8 modes),
//! and the CPU cost of one UI frame with every panel open.
//!
//! cargo bench --bench window

use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use stepbeam::app::panels::AppState;
use stepbeam::app::simulation::{Command, Comparisons, Simulation};
use stepbeam::scenario::Scenario;

fn slider_to_frame(c: &mut Criterion) {
    slider_change(
        c,
        "slider change to the first frame of the new transit",
        false,
    );
    slider_change(
        c,
        "slider change to the first frame, finite-element comparison on (100 elements)",
        true,
    );
}

/// From a change of the load's mass to the first frame of the new
/// analysis, with or without the finite elements beside the modes.
fn slider_change(c: &mut Criterion, name: &str, fem: bool) {
    let simulation = Simulation::spawn(Scenario::default(), || {}).unwrap();
    let mut generation = 1;
    simulation
        .wait_for_frame(Duration::from_secs(10), |f| f.generation == 1)
        .expect("running");
    if fem {
        simulation.send(Command::SetComparisons(Comparisons {
            fem: Some(stepbeam::fem::DEFAULT_ELEMENTS_PER_SEGMENT),
            ..stepbeam::app::simulation::SHOWN_AT_START
        }));
        generation += 1;
        simulation
            .wait_for_frame(Duration::from_secs(10), |f| f.generation == generation)
            .expect("a frame with the comparison");
    }
    c.bench_function(name, |b| {
        b.iter_custom(|iterations| {
            let mut total = Duration::ZERO;
            for i in 0..iterations {
                let mut scenario = Scenario::default();
                scenario.load.mass_kg = 10.0 + (i % 7) as f64;
                generation += 1;
                // The worker sends at most a frame each 8 ms (a 120 Hz
                // display's worth): changes closer than that would time the
                // pacing, not the analysis.
                std::thread::sleep(Duration::from_millis(9));
                // Frames of the old transit still queued are taken first,
                // as the window takes them: the queue holds two.
                let _ = simulation.wait_for_frame(Duration::from_millis(1), |_| false);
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
