//! The transit's time loop allocates nothing for a point load: a counting
//! allocator, per thread, counts the allocations of each step. (A patch,
//! a train or a sprung mass takes the general path, which still builds its
//! Gauss points and Woodbury rows each step; the README says so.)

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use stepbeam_core::dynamics::{Kinematics, LoadModel, MovingLoad, Transit, TransitSettings};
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
