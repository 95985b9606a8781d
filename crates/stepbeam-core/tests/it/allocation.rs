//! The transit's time loop allocates nothing for a point load: a counting
//! allocator, per thread, counts the allocations of each step. (A patch,
//! a train or a sprung mass takes the general path, which still builds its
//! Gauss points and Woodbury rows each step; the README says so.)

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use stepbeam_core::dynamics::{
    Kinematics, LoadModel, LoadMotion, MovingLoad, Transit, TransitSettings, run_to_end,
};
use stepbeam_core::modal::ModeSet;
use stepbeam_core::model::{Beam, BeamTheory};

/// The system allocator, counting each thread's allocations.
struct Counting;

thread_local! {
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

fn count() {
    // A thread being torn down has no counter left: not counted.
    let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
}

// SAFETY: every call is passed to the system allocator unchanged.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

fn allocations() -> u64 {
    ALLOCATIONS.with(Cell::get)
}

/// The allocations of every step of a transit, after it is set up.
fn allocations_while_stepping(modes: &ModeSet, load: &MovingLoad) -> (u64, usize) {
    let settings = TransitSettings::default();
    let mut transit = Transit::modal(modes, load, &settings).expect("transit");
    let before = allocations();
    let mut steps = 0;
    while transit.step().expect("step") {
        steps += 1;
    }
    (allocations() - before, steps)
}

#[test]
fn the_time_loop_allocates_nothing() {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    // The table is built on first use; build it before counting.
    assert!(modes.table().is_some());
    let paper = MovingLoad::paper();
    let mut loads = vec![
        ("the paper's load", paper.clone()),
        ("gravity-only", paper.with_model(LoadModel::GravityOnly)),
    ];
    let mut centreline = paper.clone();
    centreline.kinematics = Kinematics::Centreline;
    loads.push(("centreline kinematics", centreline));
    for (name, load) in loads {
        let (count, steps) = allocations_while_stepping(&modes, &load);
        assert!(steps >= 200, "{name}: {steps} steps");
        assert_eq!(count, 0, "{name}: {count} allocations in {steps} steps");
    }
}

#[test]
fn the_record_of_a_transit_is_allocated_once() {
    // Every landing off the time grid (a step of section crossed, the
    // exit) adds a step beyond the grid's; a record sized for the grid
    // alone outgrew its vectors and copied them over. Sized for the bound
    // the transit is checked against, each vector is allocated once,
    // whatever the speed puts off the grid.
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    assert!(modes.table().is_some());
    let settings = TransitSettings::default();
    let mut counts = Vec::new();
    for speed_m_per_s in [100.0, 333.3, 757.0, 1099.0] {
        let mut load = MovingLoad::paper();
        load.motion = LoadMotion::uniform(0.0, speed_m_per_s, 0.0);
        let transit = Transit::modal(&modes, &load, &settings).expect("transit");
        let before = allocations();
        let result = run_to_end(transit).expect("transit");
        counts.push((speed_m_per_s, allocations() - before, result.times_s.len()));
    }
    // times, q, q̇, the muzzle, the force, each load's force, and the
    // clone of the load that the result keeps (its followers: none).
    for &(speed, count, steps) in &counts {
        assert!(
            count <= 6,
            "{speed} m/s: {count} allocations for {steps} steps"
        );
    }
    assert!(counts.iter().all(|c| c.1 == counts[0].1), "{counts:?}");
}
