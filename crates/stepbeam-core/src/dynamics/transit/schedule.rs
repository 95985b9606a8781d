//! When the steps fall: the grid of Δt, the landings of the load's events
//! (its exit, a follower's arrival) on it, and the bound on their number.

use crate::dynamics::basis::LoadBasis;
use crate::dynamics::load::MovingLoad;
use crate::dynamics::moving_mass::{Event, MovingMass};

/// The landings of the time grid: each event's time, in order, those
/// closer than [`MERGED_GAP`] Δt merged into one (at the lead's exit where
/// that is one of them, so that the exit lands exactly); and the list of
/// every event, in that order, into which the breaks' ranges point.
pub(super) fn landing_times<B: LoadBasis>(
    system: &MovingMass<B>,
    load: &MovingLoad,
    exit_time_s: f64,
    time_step_s: f64,
) -> (Vec<Break>, Vec<Event>) {
    let start = load.motion.start_position_m();
    let mut timed: Vec<(f64, Event)> = system
        .landings()
        .into_iter()
        .filter(|&(x, _)| x > start)
        .filter_map(|(x, event)| {
            let t = if event == Event::Leaves(0) {
                Some(exit_time_s)
            } else {
                load.motion.arrival_time_s(x)
            };
            t.map(|t| (t, event))
        })
        .collect();
    timed.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut breaks: Vec<Break> = Vec::with_capacity(timed.len());
    for (k, &(t, event)) in timed.iter().enumerate() {
        match breaks.last_mut() {
            Some(b) if t - b.time_s <= MERGED_GAP * time_step_s => {
                b.events.end = k + 1;
                if event == Event::Leaves(0) {
                    b.time_s = t;
                }
            }
            _ => breaks.push(Break {
                time_s: t,
                events: k..k + 1,
            }),
        }
    }
    (breaks, timed.into_iter().map(|(_, event)| event).collect())
}

/// A time the grid lands on: where the equations change.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Break {
    pub(super) time_s: f64,
    /// What happens then (a load enters, leaves, crosses a discontinuity):
    /// this range of the transit's list of events (one list for all the
    /// breaks, not one each: a study builds millions of transits).
    pub(super) events: std::ops::Range<usize>,
}

/// A step shorter than this share of Δt is merged into the one before:
/// a step of 10⁻⁸ Δt gains nothing and costs Newmark's acceleration its
/// digits (it divides a difference of displacements by Δt²).
pub(super) const MERGED_GAP: f64 = 1e-6;

/// The k-th point of the grid kΔt. Where Δt divides a second (1/Δt a whole
/// number n, as for 0.2 ms) it is k/n, the double nearest the decimal time,
/// which prints as written (0.0006, where 3 × 0.0002 gives
/// 0.0006000000000000001); else kΔt.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Grid {
    /// k/n for 1/Δt = n.
    PerSecond(f64),
    /// kΔt.
    Step(f64),
}

impl Grid {
    pub(super) fn new(time_step_s: f64) -> Grid {
        let per_second = (1.0 / time_step_s).round();
        if per_second >= 1.0 && (per_second * time_step_s - 1.0).abs() <= 1e-12 {
            Grid::PerSecond(per_second)
        } else {
            Grid::Step(time_step_s)
        }
    }

    pub(super) fn time_s(self, k: u64) -> f64 {
        match self {
            Grid::PerSecond(n) => k as f64 / n,
            Grid::Step(dt) => k as f64 * dt,
        }
    }
}

/// The most states a transit to `end_time_s` records: the grid's points,
/// the start, and one more for every landing (a crossing, an entry or an
/// exit off the grid).
pub(super) fn step_bound(end_time_s: f64, time_step_s: f64, landings: usize) -> f64 {
    (end_time_s / time_step_s).ceil() + 1.0 + landings as f64
}
