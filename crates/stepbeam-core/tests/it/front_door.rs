//! The crate's front door: what a program needs at the root, a beam built
//! and checked in one call, and the example program of the crate's
//! documentation run as a test.

use stepbeam_core::{
    Beam, BeamTheory, ModalError, ModeSet, MovingLoad, Segment, Supports, TransitSettings,
};

#[path = "../../examples/two_segments.rs"]
mod two_segments;

/// `examples/two_segments.rs` runs (it is also the documentation's example).
#[test]
fn the_example_program_runs() {
    two_segments::main().expect("the example runs");
}

/// The example's numbers, held to independent ones: its first three
/// frequencies to a fine mesh of Euler elements (1e-5: the elements
/// converge as h⁴), and its tip's exit deflection under a slow load to the
/// exact static one under the load's weight at the tip (2 %: the small
/// dynamic part of a 1 m/s crossing).
#[test]
fn a_beam_built_at_the_front_door_is_the_physics() {
    let beam = Beam::new(
        vec![Segment::tube(1.5, 0.1, 0.2), Segment::tube(1.0, 0.08, 0.15)],
        Supports::CANTILEVER,
    )
    .expect("a valid beam");
    let modes = ModeSet::compute(&beam, BeamTheory::Euler, 8).expect("modes");
    let mesh = stepbeam_core::fem::FemBeam::new(&beam, BeamTheory::Euler, 40).expect("mesh");
    let elements = stepbeam_core::fem::fem_modes(&mesh, 3).expect("element modes");
    for (i, (a, b)) in modes
        .frequencies_hz()
        .iter()
        .zip(elements.frequencies_hz())
        .enumerate()
    {
        assert!(
            ((a - b) / b).abs() < 1e-5,
            "mode {}: {a} against {b}",
            i + 1
        );
    }
    let slow = MovingLoad::at_speed(10.0, 1.0);
    let settings = TransitSettings {
        time_step_s: 1e-3,
        ..TransitSettings::default()
    };
    let exit = stepbeam_core::simulate(&modes, &slow, &settings)
        .expect("transit")
        .exit();
    let statics = stepbeam_core::statics::StaticBeam::new(&beam, BeamTheory::Euler);
    let length = beam.length_m();
    let tip = statics
        .deflection_m(10.0 * 9.81, length, length)
        .expect("held");
    assert!(
        ((exit.deflection_m - tip) / tip).abs() < 2e-2,
        "{} against {tip}",
        exit.deflection_m
    );
}

/// A beam that is not valid cannot be built, nor analysed when built by
/// hand: every problem named as a scenario file names it.
#[test]
fn an_invalid_beam_is_refused_at_the_door() {
    let e =
        Beam::new(vec![Segment::tube(-1.0, 0.3, 0.2)], Supports::CANTILEVER).expect_err("refused");
    let text = e.to_string();
    assert!(
        text.contains("segment.1.length") && text.contains("segment.1.inner_diameter"),
        "{text}"
    );
    let by_hand = Beam {
        segments: vec![Segment::tube(f64::NAN, 0.0, 0.2)],
        ..Beam::paper_table1()
    };
    assert!(matches!(
        ModeSet::compute(&by_hand, BeamTheory::Timoshenko, 4),
        Err(ModalError::Invalid(_))
    ));
}
