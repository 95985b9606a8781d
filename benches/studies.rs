#![allow(clippy::unwrap_used)] // a benchmark that cannot run has nothing to measure
//! The paper's studies as sweeps: all of its grids (898 points: the mass,
//! speed and acceleration sweeps, the two two-parameter grids and the two
//! convergence studies), and one 100-point mass sweep. Points per second
//! are the point count over these times.
//!
//! cargo bench --bench studies

use std::hint::black_box;
use std::sync::atomic::AtomicBool;

use criterion::{Criterion, criterion_group, criterion_main};
use stepbeam::studies::paper;

fn papers_grids(c: &mut Criterion) {
    let studies = paper::studies(8).expect("the paper's studies");
    let points: usize = studies.iter().map(|s| s.sweep.len()).sum();
    let cancel = AtomicBool::new(false);
    let mut group = c.benchmark_group("the paper's studies, 8 modes");
    group.sample_size(10);
    group.bench_function(format!("all grids, {points} points"), |b| {
        b.iter(|| {
            for s in &studies {
                black_box(s.sweep.run(&|_| {}, &cancel).expect("runs"));
            }
        })
    });
    let mass = &studies[0];
    group.bench_function(format!("mass sweep, {} points", mass.sweep.len()), |b| {
        b.iter(|| black_box(mass.sweep.run(&|_| {}, &cancel).expect("runs")))
    });
    group.finish();
}

criterion_group!(benches, papers_grids);
criterion_main!(benches);
