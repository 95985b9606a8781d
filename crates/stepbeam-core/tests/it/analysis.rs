//! One analysis, its beams kept from one change to the next (as the window
//! keeps them): the same numbers as the analysis afresh, whatever changed.

use stepbeam_core::analysis::{Analysis, BeamCache, Compared, Comparisons, Request};
use stepbeam_core::model::BeamTheory;
use stepbeam_core::scenario::Scenario;

/// Everything the two analyses give, compared to the bit: frequencies,
/// transits, observation points and the envelope, of the scenario's
/// model and of both comparisons.
fn assert_same(what: &str, kept: &Analysis, afresh: &Analysis) {
    assert_eq!(
        kept.beam.frequencies_hz, afresh.beam.frequencies_hz,
        "{what}: frequencies"
    );
    assert_eq!(kept.transits, afresh.transits, "{what}: transits");
    assert_eq!(kept.envelope, afresh.envelope, "{what}: envelope");
    let probes = |a: &Analysis| -> Vec<_> {
        a.probes
            .iter()
            .map(|p| (p.x_m, p.histories.clone(), p.summaries.clone()))
            .collect()
    };
    assert_eq!(probes(kept), probes(afresh), "{what}: observation points");
    // (The Euler comparison is skipped where the scenario is Euler's.)
    let numbers = |c: &Option<Compared>| {
        c.as_ref()
            .map(|c| (c.method, c.frequencies_hz.clone(), c.transits.clone()))
    };
    for (kept, afresh) in [(&kept.euler, &afresh.euler), (&kept.fem, &afresh.fem)] {
        assert_eq!(numbers(kept), numbers(afresh), "{what}: a comparison");
    }
}

/// A change to a scenario.
type Change = fn(&mut Scenario);

/// A load, a time step, a beam, a number of modes and a theory changed in
/// turn, then the first scenario again: every analysis on the kept beams
/// is the analysis afresh (a kept beam taken for a changed one would fail
/// at the beam's or the modes' change).
#[test]
fn an_analysis_on_kept_beams_is_the_analysis_afresh() {
    let mut scenario = Scenario::default();
    let request = |scenario: &Scenario| Request {
        comparisons: Comparisons {
            euler: true,
            fem: Some(4),
            ..Comparisons::default()
        },
        envelope: true,
        probes: true,
        ..Request::of(scenario)
    };
    let changes: [(&str, Change); 7] = [
        ("as it is", |_| {}),
        ("the load's mass", |s| s.load.mass_kg = 20.0),
        ("the time step", |s| s.solver.transit.time_step_s = 1e-4),
        ("a diameter", |s| s.beam.segments[4].outer_diameter_m = 0.21),
        ("the number of modes", |s| s.solver.mode_count = 6),
        ("the theory", |s| s.solver.theory = BeamTheory::Euler),
        ("everything back", |s| *s = Scenario::default()),
    ];
    let mut beams = BeamCache::new();
    for (what, change) in changes {
        change(&mut scenario);
        let kept = Analysis::run_with(&scenario, &request(&scenario), &mut beams).expect("runs");
        let afresh = Analysis::run(&scenario, &request(&scenario)).expect("runs");
        assert_same(what, &kept, &afresh);
    }
}
