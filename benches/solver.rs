//! The solver's hot paths, which the window redoes on every slider move:
//! the modal analysis of the paper's Table 1 beam and one transit on it.
//!
//! cargo bench --bench solver

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use stepbeam::dynamics::{LoadComparison, MovingLoad, TransitSettings, simulate};
use stepbeam::modal::ModeSet;
use stepbeam::model::{Beam, BeamTheory};

fn modal_analysis(c: &mut Criterion) {
    let beam = Beam::paper_table1();
    let mut group = c.benchmark_group("modal analysis, Table 1 beam, 8 modes");
    for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
        group.bench_function(theory.name(), |b| {
            b.iter(|| ModeSet::compute(black_box(&beam), theory, 8).expect("modes"))
        });
    }
    group.finish();
}

fn transit(c: &mut Criterion) {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    let load = MovingLoad::paper(); // 4 m at 100 m/s with Δt = 2e-4 s: 200 steps
    let settings = TransitSettings::default();
    let mut group = c.benchmark_group("transit, 8 modes, 200 steps");
    group.bench_function("inertial", |b| {
        b.iter(|| simulate(black_box(&modes), &load, &settings).expect("transit"))
    });
    group.bench_function("inertial + gravity-only (stepbeam run)", |b| {
        b.iter(|| LoadComparison::run(black_box(&modes), &load, &settings).expect("transit"))
    });
    group.finish();
}

criterion_group!(benches, modal_analysis, transit);
criterion_main!(benches);
