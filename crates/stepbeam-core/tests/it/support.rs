//! Helpers shared by the physics tests.

use stepbeam_core::model::{Beam, Material, Segment, Supports};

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
