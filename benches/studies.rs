#![allow(clippy::unwrap_used)] // a benchmark that cannot run has nothing to measure
//! The paper's studies as sweeps: all of its grids (the mass, speed and
//! acceleration sweeps, the two two-parameter grids and the two convergence
//! studies), one 100-point mass sweep, and a million-point load study
//! streamed as `stepbeam sweep --no-plots` writes it (about three minutes).
//! Points per second are the point count over these times.
//!
//! cargo bench --bench studies

use std::hint::black_box;
use std::sync::atomic::AtomicBool;

use criterion::{Criterion, criterion_group, criterion_main};

/// The program's allocator (its `main.rs` sets it): measured as it runs.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;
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

/// A million-point load study on the paper's beam (the modes once), each
/// point handed on in grid order as `stepbeam sweep --no-plots` streams it
/// to its CSV: mass 1–1000 kg × speed 100–1099 m/s.
fn million_points(c: &mut Criterion) {
    use stepbeam::analysis::Method;
    use stepbeam::model::BeamTheory;
    use stepbeam::scenario::Scenario;
    use stepbeam::studies::{Axis, Sweep};
    let sweep = Sweep::new(
        Scenario::default(),
        Method::TransferMatrix(BeamTheory::Timoshenko),
        vec![
            Axis::parse("mass=1:1000:1").unwrap(),
            Axis::parse("speed=100:1099:1").unwrap(),
        ],
    )
    .expect("the study");
    let cancel = AtomicBool::new(false);
    let mut group = c.benchmark_group("load study, 8 modes");
    group.sample_size(10);
    group.measurement_time(std::time::Duration::from_secs(160));
    group.bench_function("1,000,000 points, streamed", |b| {
        b.iter(|| {
            let mut rows = 0_usize;
            let summary = sweep.run_in_order(&|_| {}, &cancel, &|_| (), &mut |p, ()| {
                rows += black_box(p.outputs.len());
                true
            });
            assert_eq!(summary.done, sweep.len());
            rows
        })
    });
    group.finish();
}

criterion_group!(benches, papers_grids, million_points);
criterion_main!(benches);
