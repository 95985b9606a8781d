//! The shape table the transit evaluates the modes from, against the exact
//! evaluation by the field matrix: every mode, every row, within 1e-10 of
//! the mode's amplitude in that row (the table's truncation bound is
//! 1.8e-11 of each wave's amplitude, docs/theory.md §2). A row's amplitude
//! is the largest of its own magnitude and what the other rows imply at
//! the mode's wavenumber k (φ ~ ψ/k ~ φ″/k²): a thickness-shear mode has
//! φ ≡ 0 to rounding, and its φ's error is judged against ψ/k.

use proptest::prelude::*;
use stepbeam_core::field::FieldEquations;
use stepbeam_core::modal::{ModeRows, ModeSet};
use stepbeam_core::model::{
    Attachment, Beam, BeamTheory, Hold, IntermediateSupport, Support, Supports,
};

use super::support::{random_segment, uniform_beam};

/// The largest error of the table over `samples` points, relative to each
/// mode's row's largest magnitude among them, as (error, mode, row, x).
fn worst_table_error(
    beam: &Beam,
    modes: &ModeSet,
    samples: usize,
) -> (f64, usize, &'static str, f64) {
    let n = modes.len();
    let table = modes.table().expect("a table this size is built");
    let length = modes.length_m();
    let mut exact = vec![Default::default(); n];
    let mut rows = ModeRows::zeros(n);
    // Points spread by the golden ratio (every piece is hit, off its
    // centre), with both ends and every step, from both sides.
    let mut xs: Vec<(f64, Option<usize>)> = (0..samples)
        .map(|k| ((k as f64 * 0.618_033_988_749_895).fract() * length, None))
        .collect();
    xs.push((0.0, None));
    xs.push((length, None));
    for (k, &step) in modes.steps_m().iter().enumerate() {
        xs.push((step, Some(k)));
        xs.push((step, Some(k + 1)));
    }
    let mut records: Vec<[Vec<f64>; 7]> = Vec::new();
    let mut alone = vec![0.0; n];
    for &(x, segment) in &xs {
        let segment = segment.unwrap_or_else(|| modes.segment_at(x));
        modes.values_at_location(modes.locate_in(segment, x), &mut exact);
        let mut record: [Vec<f64>; 7] = Default::default();
        for centreline in [false, true] {
            table.evaluate(segment, x, centreline, &mut rows);
            let slope: Vec<f64> = exact
                .iter()
                .map(|v| if centreline { v.slope } else { v.rotation })
                .collect();
            let k = if centreline { 3 } else { 0 };
            record[k] = (0..n)
                .map(|i| rows.deflection[i] - exact[i].deflection)
                .collect();
            record[k + 1] = (0..n).map(|i| rows.path_slope[i] - slope[i]).collect();
            record[k + 2] = (0..n)
                .map(|i| rows.curvature[i] - exact[i].curvature)
                .collect();
        }
        // The deflections alone (the static completion's φ(s)).
        table.deflections(segment, x, &mut alone);
        record[6] = (0..n).map(|i| alone[i] - exact[i].deflection).collect();
        records.push(record);
    }
    // Each mode's largest exact magnitude of φ, ψ, φ′, φ″, then its
    // amplitude in each row.
    let mut largest = vec![[0.0_f64; 4]; n];
    for &(x, _) in &xs {
        modes.values_at(x, &mut exact);
        for (s, v) in largest.iter_mut().zip(&exact) {
            s[0] = s[0].max(v.deflection.abs());
            s[1] = s[1].max(v.rotation.abs());
            s[2] = s[2].max(v.slope.abs());
            s[3] = s[3].max(v.curvature.abs());
        }
    }
    let scale: Vec<[f64; 4]> = modes
        .omegas_rad_s()
        .iter()
        .zip(&largest)
        .map(|(&omega, &[y, psi, slope, curvature])| {
            let k = wavenumber(beam, modes.theory(), omega);
            let angle = psi.max(slope);
            let amplitude = y.max(angle / k).max(curvature / (k * k));
            [amplitude, amplitude * k, amplitude * k, amplitude * k * k]
        })
        .collect();
    let names = ["φ", "ψ", "φ″", "φ", "φ′", "φ″", "φ alone"];
    let scale_of = [0, 1, 3, 0, 2, 3, 0];
    let mut worst = (0.0, 0, "", 0.0);
    for (record, &(x, _)) in records.iter().zip(&xs) {
        for (r, errors) in record.iter().enumerate() {
            for (i, e) in errors.iter().enumerate() {
                let relative = e.abs() / scale[i][scale_of[r]].max(f64::MIN_POSITIVE);
                if relative > worst.0 {
                    worst = (relative, i + 1, names[r], x);
                }
            }
        }
    }
    worst
}

/// The largest wavenumber √|p| of a mode at ω on any segment of the beam
/// (1/L at ω = 0, a rigid-body mode's scale).
fn wavenumber(beam: &Beam, theory: BeamTheory, omega: f64) -> f64 {
    beam.segments
        .iter()
        .map(|s| {
            let waves = FieldEquations::new(&s.section(), theory).waves(omega);
            waves.p1.abs().max(waves.p2.abs()).sqrt()
        })
        .fold(1.0 / beam.length_m(), f64::max)
}

#[track_caller]
fn assert_table_exact(beam: &Beam, theory: BeamTheory, count: usize) {
    let modes = ModeSet::compute(beam, theory, count).expect("modes");
    let (error, mode, row, x) = worst_table_error(beam, &modes, 3000);
    assert!(
        error <= 1e-10,
        "{theory:?}, {count} modes: mode {mode}'s {row} at x = {x} m is {error:.2e} off"
    );
}

#[test]
fn the_table_is_the_exact_shapes_on_the_papers_beam() {
    let beam = Beam::paper_table1();
    assert_table_exact(&beam, BeamTheory::Timoshenko, 8);
    assert_table_exact(&beam, BeamTheory::Timoshenko, 40);
    assert_table_exact(&beam, BeamTheory::Euler, 20);
}

/// A stubby solid beam whose upper modes are above the shear cut-off
/// ω_c = √(kGA/ρI) (both wave pairs oscillate there), pinned at both ends.
#[test]
fn the_table_holds_above_the_shear_cut_off() {
    let supports = Supports {
        left: Support::Pinned,
        right: Support::Pinned,
    };
    let beam = uniform_beam(&[0.3, 0.2], 0.0, 0.2, supports);
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 20).expect("modes");
    // Beyond the cut-off: 3,190/R rad/s for a solid steel round, R = 0.1 m.
    assert!(modes.omegas_rad_s().last().unwrap() > &40_000.0);
    assert_table_exact(&beam, BeamTheory::Timoshenko, 20);
}

#[test]
fn the_table_holds_with_attachments_and_supports() {
    let mut beam = Beam::paper_table1();
    beam.attachments.push(Attachment {
        x_m: beam.length_m(),
        mass_kg: 12.0,
        rotary_inertia_kg_m2: 0.05,
        stiffness_n_per_m: 0.0,
        rotational_stiffness_n_m_per_rad: 0.0,
    });
    beam.intermediate_supports.push(IntermediateSupport {
        x_m: 1.3,
        hold: Hold::Pinned,
    });
    assert_table_exact(&beam, BeamTheory::Timoshenko, 12);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    #[test]
    fn the_table_holds_on_random_stepped_beams(
        segments in proptest::collection::vec(random_segment(), 1..5),
        free_free in any::<bool>(),
    ) {
        let supports = if free_free {
            Supports { left: Support::Free, right: Support::Free }
        } else {
            Supports::CANTILEVER
        };
        let beam = Beam {
            segments,
            supports,
            attachments: Vec::new(),
            intermediate_supports: Vec::new(),
        };
        let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 12).expect("modes");
        let (error, mode, row, x) = worst_table_error(&beam, &modes, 1000);
        prop_assert!(error <= 1e-10, "mode {mode}'s {row} at x = {x} m is {error:.2e} off");
    }
}
