//! Helpers shared by the physics tests.

use stepbeam_core::model::{Beam, Material, Segment, Supports};
use stepbeam_core::scenario::{Draft, PRESETS};

/// Every built-in scenario's beam, with the scenario's name.
pub fn preset_beams() -> impl Iterator<Item = (&'static str, Beam)> {
    PRESETS.iter().map(|preset| {
        let beam = Draft::preset(preset.name)
            .expect("preset")
            .validate()
            .expect("valid")
            .beam;
        (preset.name, beam)
    })
}

/// A uniform beam of one or more equal-section segments with the given lengths.
pub fn uniform_beam(lengths_m: &[f64], inner_m: f64, outer_m: f64, supports: Supports) -> Beam {
    Beam {
        segments: lengths_m
            .iter()
            .map(|&length_m| Segment {
                length_m,
                inner_diameter_m: inner_m,
                outer_diameter_m: outer_m,
                section: stepbeam_core::model::Section::Tube,
                material: Material::PAPER_STEEL,
            })
            .collect(),
        supports,
        attachments: Vec::new(),
        intermediate_supports: Vec::new(),
    }
}

/// |a − b| ≤ tolerance · |b|, with a message naming what is compared.
#[track_caller]
pub fn assert_relative(what: &str, actual: f64, expected: f64, tolerance: f64) {
    let error = ((actual - expected) / expected).abs();
    assert!(
        error <= tolerance,
        "{what}: {actual} vs {expected}, relative error {error:.3e} > {tolerance:.1e}"
    );
}

/// A random tube segment of the paper's steel: 0.3–1.5 m long, 50–300 mm
/// across, solid to thin-walled.
pub fn random_segment() -> impl proptest::strategy::Strategy<Value = Segment> {
    use proptest::strategy::Strategy;
    (0.3_f64..1.5, 0.05_f64..0.3, 0.0_f64..0.8).prop_map(|(length_m, outer, inner)| Segment {
        length_m,
        inner_diameter_m: outer * inner,
        outer_diameter_m: outer,
        section: stepbeam_core::model::Section::Tube,
        material: Material::PAPER_STEEL,
    })
}

/// The first six frequencies of the transfer matrices against a mesh of
/// `elements` a mean segment, one to one within 2e-3 (a rigid-body mode,
/// 0 Hz in both, held to the sixth's scale). `None` where the elements
/// refuse the mesh, as ill-conditioned (a sliver element beside a point
/// placed a hair from a step) or for the round-off their first mode
/// carries (a nearly free beam on a soft spring, whose lowest frequency
/// is far below the mesh's highest): nothing to compare then.
pub fn first_six_against_elements(beam: &Beam, elements: usize) -> Option<Result<(), String>> {
    use stepbeam_core::fem::{FemBeam, FemError, fem_modes};
    use stepbeam_core::modal::ModeSet;
    use stepbeam_core::model::BeamTheory;
    let tmm = ModeSet::compute(beam, BeamTheory::Timoshenko, 6)
        .expect("modes")
        .frequencies_hz();
    let mesh = FemBeam::new(beam, BeamTheory::Timoshenko, elements).expect("mesh");
    let fem = match fem_modes(&mesh, 6) {
        Err(FemError::IllConditioned { .. } | FemError::RoundOff { .. }) => return None,
        other => other.expect("element modes").frequencies_hz(),
    };
    let floor = 1e-6 * tmm[5];
    Some((0..6).try_for_each(|i| {
        if (fem[i] - tmm[i]).abs() <= 2e-3 * tmm[i].max(floor) {
            Ok(())
        } else {
            Err(format!(
                "mode {}: {} Hz (transfer matrices) against {} Hz (elements) on {beam:?}",
                i + 1,
                tmm[i],
                fem[i]
            ))
        }
    }))
}
