//! Whether Δt resolves the transit ([`Analysis::time_step_spread`]): the
//! check against transits with steps many times finer, run here apart.

use stepbeam_core::analysis::{Analysis, Checked, Request, TIME_STEP_SPREAD, TimeStepSpread};
use stepbeam_core::dynamics::{LoadModel, LoadMotion};
use stepbeam_core::scenario::{Draft, Scenario};

fn analysis(scenario: &Scenario) -> Analysis {
    Analysis::run(scenario, &Request::of(scenario)).expect("analysis")
}

/// The paper's barrel with the load at `speed` m/s and the time step
/// `time_step_s`.
fn paper_at(speed: f64, time_step_s: f64) -> Scenario {
    let mut s = Scenario::default();
    s.load.motion = LoadMotion::uniform(0.0, speed, 0.0);
    s.solver.transit.time_step_s = time_step_s;
    s
}

/// The muzzle's exit deflection (m) and λ_I (%) of `scenario`.
fn exit_and_inertia(scenario: &Scenario) -> (f64, f64) {
    let a = analysis(scenario);
    (
        a.exit(LoadModel::Inertial).deflection_m,
        a.inertia_coefficient_percent().expect("a muzzle"),
    )
}

/// The paper's 100 m/s transit at its Δt = 0.2 ms is within 0.02 % of one
/// with steps 40 times finer, and the check says nothing; nor at 500 m/s
/// (0.07 %).
#[test]
fn the_papers_time_step_resolves_its_transit_and_is_not_flagged() {
    for speed in [100.0, 500.0] {
        let at = paper_at(speed, 2e-4);
        let (y, _) = exit_and_inertia(&at);
        let (fine, _) = exit_and_inertia(&paper_at(speed, 5e-6));
        assert!(
            ((y - fine) / fine).abs() < TIME_STEP_SPREAD,
            "{speed} m/s: {y} against {fine}"
        );
        assert_eq!(analysis(&at).time_step_spread(), None, "{speed} m/s");
    }
}

/// At 750 m/s the paper's Δt leaves λ_I 6.6 % high (9.41 % against 8.83 %
/// with steps 40 times finer). The check flags it with the numbers of the
/// same scenario at Δt/2, to the bit, and the error it implies (4/3 of the
/// change, for an error that falls as Δt²) is the real one within a factor
/// of 2. Ten times finer steps are not flagged.
#[test]
fn a_fast_load_at_the_papers_time_step_is_flagged_with_what_halving_it_moves() {
    let at = paper_at(750.0, 2e-4);
    let spread: TimeStepSpread = analysis(&at).time_step_spread().expect("flagged");
    let (y_halved, lambda_halved) = exit_and_inertia(&paper_at(750.0, 1e-4));
    let (y, lambda) = exit_and_inertia(&at);
    assert_eq!(spread.time_step_s, 2e-4);
    let deflection = spread.change(Checked::ExitDeflection).expect("compared");
    assert_eq!((deflection.value, deflection.halved), (y, y_halved));
    assert!(deflection.beyond());
    let inertia = spread
        .change(Checked::InertiaCoefficient)
        .expect("compared");
    assert_eq!((inertia.value, inertia.halved), (lambda, lambda_halved));
    assert_eq!(
        deflection.change_percent(),
        (y_halved - y) / y.abs() * 100.0
    );

    let (y_fine, lambda_fine) = exit_and_inertia(&paper_at(750.0, 5e-6));
    assert!(
        (lambda - lambda_fine) / lambda_fine > 0.05,
        "{lambda} against {lambda_fine}"
    );
    for (at, halved, fine) in [(y, y_halved, y_fine), (lambda, lambda_halved, lambda_fine)] {
        let estimate = 4.0 / 3.0 * (at - halved);
        let ratio = estimate / (at - fine);
        assert!(
            (0.5..=2.0).contains(&ratio),
            "{at}: estimate {estimate}, error {}",
            at - fine
        );
    }

    assert_eq!(analysis(&paper_at(750.0, 2e-5)).time_step_spread(), None);
}

/// Where the right end is held, the result is the first observation
/// point's largest deflection: the axle train's midspan at Δt = 1 ms
/// moves 0.19 % with the step halved (0.26 % from steps ten times finer),
/// and with 0.25 ms (the preset's) it is resolved.
#[test]
fn on_a_bridge_the_midspans_largest_deflection_is_checked() {
    let mut train = Draft::preset("axle-train").expect("preset").scenario;
    train.solver.transit.time_step_s = 1e-3;
    let largest = |s: &Scenario| analysis(s).probes[0].summaries[0].max_abs_deflection_m;
    let spread = analysis(&train).time_step_spread().expect("flagged");
    assert_eq!(spread.changes.len(), 1);
    let peak = spread.change(Checked::PeakDeflection).expect("compared");
    assert_eq!(peak.value.abs(), largest(&train));
    let coarse = train.solver.transit.time_step_s;
    train.solver.transit.time_step_s = coarse / 2.0;
    assert_eq!(peak.halved.abs(), largest(&train));
    train.solver.transit.time_step_s = coarse / 10.0;
    let fine = largest(&train);
    assert!(((peak.value.abs() - fine) / fine).abs() > 2e-3);
    train.solver.transit.time_step_s = coarse / 4.0;
    assert_eq!(analysis(&train).time_step_spread(), None);
}

/// A study checks each of its points as `run` checks a transit (Δt
/// halved, the same thresholds): over a grid of speeds and masses on
/// barrels and bridges (the right end free or held) a point is flagged
/// exactly where `run` flags it, with the same numbers.
#[test]
fn a_study_flags_every_point_halving_flags() {
    use stepbeam_core::analysis::Method;
    use stepbeam_core::studies::{Axis, Sweep};
    let mut flagged = 0;
    for (preset, speeds) in [
        ("paper", "100,250,400,550,700,850,1000"),
        ("table4-4m-thick", "100,300,500,700,900"),
        ("table4-8m-slender", "50,150,300,600"),
        ("stepped-girder", "10,25,50,100"),
        ("fryba", "20,50,100,200"),
    ] {
        let mut base = Draft::preset(preset)
            .expect("preset")
            .validate()
            .expect("valid");
        // The thick beam at the paper's Δt, which leaves points to flag.
        if preset == "table4-4m-thick" {
            base.solver.transit.time_step_s = 2e-4;
        }
        let masses = format!(
            "{},{},{}",
            base.load.mass_kg * 0.1,
            base.load.mass_kg,
            base.load.mass_kg * 5.0
        );
        let axes = vec![
            Axis::parse(&format!("speed={speeds}")).expect("axis"),
            Axis::parse(&format!("mass={masses}")).expect("axis"),
        ];
        let method = Method::TransferMatrix(base.solver.theory);
        let sweep = Sweep::new(base.clone(), method, axes).expect("sweep");
        let cancel = std::sync::atomic::AtomicBool::new(false);
        let result = sweep.run(&|_| {}, &cancel).expect("runs");
        for point in &result.points {
            assert!(point.failure.is_none(), "{preset}: {:?}", point.failure);
            let mut s = sweep.scenario(point.index);
            s.probes_m = sweep.probes_m().to_vec();
            let halving = analysis(&s).time_step_spread();
            let study = point.unresolved.is_some();
            assert_eq!(
                halving.is_some(),
                study,
                "{preset}, {}: halving {halving:?}, the study {:?}",
                sweep.describe(point.index),
                point.unresolved
            );
            if study {
                flagged += 1;
            }
        }
    }
    assert!(flagged > 10, "{flagged}");
}
