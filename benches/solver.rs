#![allow(clippy::unwrap_used)] // a benchmark that cannot run has nothing to measure
//! The solver's hot paths, which the window redoes on every slider move:
//! the modal analysis of the paper's Table 1 beam and one transit on it.
//!
//! cargo bench --bench solver

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};

/// The program's allocator (its `main.rs` sets it): measured as it runs.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;
use stepbeam::dynamics::{
    Envelope, LoadComparison, MovingLoad, ProbeHistory, TransitSettings, simulate,
};
use stepbeam::fem::{self, FemBeam, fem_modes};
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

/// The finite-element reference beside the transfer-matrix path, in one run,
/// so that the README's ratios compare like with like.
fn finite_elements(c: &mut Criterion) {
    let beam = Beam::paper_table1();
    let load = MovingLoad::paper();
    let settings = TransitSettings::default();
    let mut group = c.benchmark_group("transfer matrices vs finite elements, Table 1 beam");
    group.bench_function("modes, transfer matrices, 8", |b| {
        b.iter(|| ModeSet::compute(black_box(&beam), BeamTheory::Timoshenko, 8).expect("modes"))
    });
    for per_segment in [5, 10, 20, 40] {
        group.bench_function(
            format!("modes, FEM, 8 of {} elements", 5 * per_segment),
            |b| {
                b.iter(|| {
                    let model = FemBeam::new(black_box(&beam), BeamTheory::Timoshenko, per_segment)
                        .expect("mesh");
                    fem_modes(&model, 8).expect("modes")
                })
            },
        );
    }
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    group.bench_function("transit, modal, 8 modes", |b| {
        b.iter(|| simulate(black_box(&modes), &load, &settings).expect("transit"))
    });
    for per_segment in [10, 20] {
        let model = FemBeam::new(&beam, BeamTheory::Timoshenko, per_segment).expect("mesh");
        group.bench_function(format!("transit, FEM, {} elements", 5 * per_segment), |b| {
            b.iter(|| fem::simulate(black_box(&model), &load, &settings).expect("transit"))
        });
    }
    group.finish();
}

/// Results along the beam from one transit (what `stepbeam run` adds to
/// it): one probe's five histories, the 200-station envelope, both with the
/// mode-acceleration recovery; and the plain transit beside them.
fn along_the_beam(c: &mut Criterion) {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    let load = MovingLoad::paper();
    let result = simulate(&modes, &load, &TransitSettings::default()).expect("transit");
    let mut group = c.benchmark_group("along the beam, 8 modes, 200 steps");
    group.bench_function("transit", |b| {
        b.iter(|| simulate(black_box(&modes), &load, &TransitSettings::default()).expect("transit"))
    });
    group.bench_function("one probe history", |b| {
        b.iter(|| ProbeHistory::of(black_box(&result), &modes, 2.0))
    });
    group.bench_function("envelope, 201 stations", |b| {
        b.iter(|| Envelope::of(black_box(&result), &modes, 200))
    });
    group.finish();
}

criterion_group!(
    benches,
    modal_analysis,
    transit,
    finite_elements,
    along_the_beam
);
criterion_main!(benches);
