//! The paper's Table 4: the first four frequencies of six stepped cantilevers,
//! Timoshenko and Euler columns (docs/theory.md §2, verified there against OpenSees).

use stepbeam_core::modal::ModeSet;
use stepbeam_core::model::{Beam, BeamTheory};

use crate::support::assert_relative;

/// One row of the paper's Table 4, as printed.
struct Row {
    beam: &'static str,
    /// Table 1's lengths times this.
    length_factor: f64,
    /// Table 1's diameters times this.
    diameter_factor: f64,
    timoshenko_hz: [f64; 4],
    euler_hz: [f64; 4],
}

const TABLE4: [Row; 6] = [
    Row {
        beam: "4 m thick",
        length_factor: 1.0,
        diameter_factor: 2.0,
        timoshenko_hz: [55.62, 215.94, 464.18, 749.94],
        euler_hz: [57.57, 247.36, 599.25, 1089.49],
    },
    Row {
        beam: "4 m middling",
        length_factor: 1.0,
        diameter_factor: 1.0,
        timoshenko_hz: [28.54, 119.13, 276.88, 479.57],
        euler_hz: [28.78, 123.68, 299.63, 544.75],
    },
    Row {
        beam: "4 m slender",
        length_factor: 1.0,
        diameter_factor: 0.5,
        timoshenko_hz: [14.36, 61.24, 146.65, 262.77],
        euler_hz: [14.39, 61.84, 149.81, 272.37],
    },
    Row {
        beam: "8 m thick",
        length_factor: 2.0,
        diameter_factor: 2.0,
        timoshenko_hz: [14.26, 59.54, 138.37, 239.66],
        euler_hz: [14.39, 61.84, 149.81, 272.37],
    },
    Row {
        beam: "8 m middling",
        length_factor: 2.0,
        diameter_factor: 1.0,
        timoshenko_hz: [7.18, 30.61, 73.33, 131.39],
        euler_hz: [7.2, 30.92, 74.91, 136.19],
    },
    Row {
        beam: "8 m slender",
        length_factor: 2.0,
        diameter_factor: 0.5,
        timoshenko_hz: [3.59, 15.42, 37.25, 67.46],
        euler_hz: [3.6, 15.46, 37.45, 68.09],
    },
];

fn frequencies_hz(length_factor: f64, diameter_factor: f64, theory: BeamTheory) -> Vec<f64> {
    let beam = Beam::paper_table1().scaled(length_factor, diameter_factor);
    ModeSet::compute(&beam, theory, 4)
        .expect("modes")
        .frequencies_hz()
}

/// docs/theory.md §2: "within 0.1 % but for the last digit of rounding". The paper
/// prints two decimals, so the tolerance is the larger of 0.1 % and 0.01 Hz
/// (which covers e.g. 3.5959 Hz printed as 3.59).
#[test]
fn timoshenko_and_euler_columns_match_the_paper() {
    for Row {
        beam: name,
        length_factor: lf,
        diameter_factor: df,
        timoshenko_hz: timoshenko,
        euler_hz: euler,
    } in TABLE4
    {
        for (theory, printed) in [
            (BeamTheory::Timoshenko, timoshenko),
            (BeamTheory::Euler, euler),
        ] {
            let ours = frequencies_hz(lf, df, theory);
            for (i, (&f, &p)) in ours.iter().zip(&printed).enumerate() {
                let tolerance = (1e-3 * p).max(0.01);
                assert!(
                    (f - p).abs() <= tolerance,
                    "{name}, {theory}, mode {}: {f:.4} Hz vs printed {p} (tolerance {tolerance:.3})",
                    i + 1
                );
            }
        }
    }
}

/// Every row but the 4 m middling Timoshenko one agrees to the printed digit
/// (|Δ| ≤ 0.0105 Hz: the last digit, rounded either way). That row is 0.05 %
/// low in our program, and the paper contradicts itself there: the 8 m thick
/// beam is the 4 m middling beam with every dimension doubled, so its
/// frequencies are exactly half (see the next test), and the paper's 8 m thick
/// row, 14.26, 59.54, 138.37, 239.66, is not half of 28.54, 119.13, 276.88,
/// 479.57. We agree with the 8 m thick row.
#[test]
fn every_other_row_matches_to_the_printed_digit() {
    for Row {
        beam: name,
        length_factor: lf,
        diameter_factor: df,
        timoshenko_hz: timoshenko,
        euler_hz: euler,
    } in TABLE4
    {
        for (theory, printed) in [
            (BeamTheory::Timoshenko, timoshenko),
            (BeamTheory::Euler, euler),
        ] {
            if name == "4 m middling" && theory == BeamTheory::Timoshenko {
                continue;
            }
            for (i, (&f, &p)) in frequencies_hz(lf, df, theory)
                .iter()
                .zip(&printed)
                .enumerate()
            {
                assert!(
                    (f - p).abs() <= 0.0105,
                    "{name}, {theory}, mode {}: {f:.4} Hz vs printed {p}",
                    i + 1
                );
            }
        }
    }
}

/// Scaling every length of a beam by s scales its frequencies by 1/s, for
/// both theories (dimensional analysis): to rounding, 1e-10.
#[test]
fn doubling_every_dimension_halves_every_frequency() {
    for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
        let small = frequencies_hz(1.0, 1.0, theory);
        let large = frequencies_hz(2.0, 2.0, theory);
        for (s, l) in small.iter().zip(&large) {
            assert_relative("f(4 m middling)/2 vs f(8 m thick)", s / 2.0, *l, 1e-10);
        }
    }
}

/// docs/theory.md §2: with Cowper's k the 4 m thick fourth frequency moves from 5.7 %
/// above the paper's FEM value (709.51 Hz) to about 1.3 %.
#[test]
fn cowper_shear_coefficient_moves_the_thick_beam_towards_the_fem_column() {
    use stepbeam_core::model::ShearCoefficient;
    let fem_hz = 709.51;
    let mut beam = Beam::paper_table1().scaled(1.0, 2.0);
    let paper_k = ModeSet::compute(&beam, BeamTheory::Timoshenko, 4)
        .expect("modes")
        .frequencies_hz()[3];
    for s in &mut beam.segments {
        s.material.shear_coefficient = ShearCoefficient::Cowper;
    }
    let cowper = ModeSet::compute(&beam, BeamTheory::Timoshenko, 4)
        .expect("modes")
        .frequencies_hz()[3];
    let above = |f: f64| (f / fem_hz - 1.0) * 100.0;
    assert!(
        (above(paper_k) - 5.70).abs() < 0.01,
        "k = 3/4: {:.3} % above FEM",
        above(paper_k)
    );
    assert!(
        (above(cowper) - 1.3).abs() < 0.1,
        "Cowper: {:.3} % above FEM",
        above(cowper)
    );
}
