//! The solvers on hostile beams: a differential test over random stepped
//! beams with the extremes in them (segments from 1e-9 to 10 m, diameter
//! ratios to 1000, so stiffness ratios to 1e12, close pairs, all 16
//! supports). Wherever a solver answers, the answer must hold against
//! independent facts:
//!
//! - asking k of 50 modes gives the first k of the 50 (the count does not
//!   depend on how many are asked), finite and sorted;
//! - Euler–Bernoulli frequencies are never below Timoshenko's, mode by mode
//!   (Euler is Timoshenko with the shear strain constrained to 0 and no
//!   rotary inertia: both raise every eigenvalue, by the min–max principle);
//! - a fine finite-element mesh, whose count is proved by Sylvester's law,
//!   finds the same first ten modes one to one.
//!
//! A solver may refuse (an error is not a wrong number); it may not answer
//! wrongly. `STEPBEAM_CASES` sets the number of cases (the default keeps CI
//! quick; `STEPBEAM_CASES=5000 cargo test --release reliability` is the
//! longer run the README mentions).

use proptest::prelude::*;
use stepbeam_core::fem::{FemBeam, fem_modes};
use stepbeam_core::field::FieldEquations;
use stepbeam_core::modal::ModeSet;
use stepbeam_core::model::{Beam, BeamTheory, Material, Segment, Support, Supports};

fn cases() -> u32 {
    std::env::var("STEPBEAM_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(160)
}

/// Log-uniform in [lo, hi].
fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

fn segment() -> impl Strategy<Value = Segment> {
    // Lengths mostly ordinary, one case in six down to a nanometre.
    let length = prop_oneof![5 => log_uniform(0.05, 10.0), 1 => log_uniform(1e-9, 0.05)];
    (length, log_uniform(1e-3, 1.0), 0.0_f64..0.95).prop_map(|(length_m, outer, bore)| Segment {
        length_m,
        inner_diameter_m: outer * bore,
        outer_diameter_m: outer,
        section: stepbeam_core::model::Section::Tube,
        material: Material::PAPER_STEEL,
    })
}

fn supports() -> impl Strategy<Value = Supports> {
    (0usize..4, 0usize..4).prop_map(|(l, r)| Supports {
        left: Support::ALL[l],
        right: Support::ALL[r],
    })
}

/// Random beams, and dumbbells (two near-equal segments joined by a thin
/// link: close pairs of frequencies).
fn beam() -> impl Strategy<Value = Beam> {
    let random =
        (prop::collection::vec(segment(), 1..=8), supports()).prop_map(|(segments, supports)| {
            Beam {
                segments,
                supports,
                attachments: Vec::new(),
                intermediate_supports: Vec::new(),
            }
        });
    let dumbbell = (
        segment(),
        log_uniform(1e-3, 0.3),
        0.999_f64..1.001,
        supports(),
    )
        .prop_map(|(a, link, twin, supports)| Beam {
            segments: vec![
                a,
                Segment {
                    length_m: 0.5,
                    inner_diameter_m: 0.0,
                    outer_diameter_m: a.outer_diameter_m * link,
                    section: stepbeam_core::model::Section::Tube,
                    material: a.material,
                },
                Segment {
                    length_m: a.length_m * twin,
                    ..a
                },
            ],
            supports,
            attachments: Vec::new(),
            intermediate_supports: Vec::new(),
        });
    prop_oneof![3 => random, 1 => dumbbell]
}

/// The first k frequencies of a set of n: the same, to 1e-9.
fn assert_prefix(what: &str, all: &[f64], some: &[f64]) -> Result<(), TestCaseError> {
    for (i, (a, b)) in all.iter().zip(some).enumerate() {
        let scale = a.abs().max(b.abs()).max(f64::MIN_POSITIVE);
        prop_assert!(
            (a - b).abs() <= 1e-9 * scale,
            "{what}: mode {} is {a} of all but {b} of the first {}",
            i + 1,
            some.len()
        );
    }
    Ok(())
}

fn finite_and_sorted(what: &str, omegas: &[f64]) -> Result<(), TestCaseError> {
    prop_assert!(
        omegas.iter().all(|w| w.is_finite() && *w >= 0.0),
        "{what}: {omegas:?}"
    );
    prop_assert!(
        omegas.windows(2).all(|w| w[0] <= w[1]),
        "{what}: not sorted: {omegas:?}"
    );
    Ok(())
}

/// Elements per segment for the first modes up to ω: λ₂h ≤ 0.15, capped.
fn fine_mesh(beam: &Beam, omega: f64) -> Vec<usize> {
    beam.segments
        .iter()
        .map(|s| {
            let eq = FieldEquations::new(&s.section(), BeamTheory::Timoshenko);
            let wavenumber = (-eq.waves(omega).p2).sqrt();
            ((s.length_m * wavenumber / 0.15).ceil() as usize).clamp(1, 400)
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn solvers_answer_right_or_refuse(beam in beam(), k in 1usize..50) {
        // STEPBEAM_TRACE=FILE: each case written before it runs, to name
        // the one a hang is in.
        if let Ok(path) = std::env::var("STEPBEAM_TRACE") {
            let _ = std::fs::write(path, format!("{beam:?} k={k}"));
        }
        let mut answers = [None, None];
        for (slot, theory) in answers.iter_mut().zip([BeamTheory::Timoshenko, BeamTheory::Euler]) {
            let Ok(all) = ModeSet::compute(&beam, theory, 50) else { continue };
            let all = all.omegas_rad_s();
            prop_assert_eq!(all.len(), 50);
            finite_and_sorted(&format!("{theory}"), &all)?;
            if let Ok(some) = ModeSet::compute(&beam, theory, k) {
                assert_prefix(&format!("{theory}, {k} of 50"), &all, &some.omegas_rad_s())?;
            }
            *slot = Some(all);
        }
        if let [Some(timoshenko), Some(euler)] = &answers {
            for (i, (t, e)) in timoshenko.iter().zip(euler).enumerate() {
                prop_assert!(
                    *t <= e * (1.0 + 1e-9) + 1e-9,
                    "mode {}: Timoshenko {t} above Euler {e}", i + 1
                );
            }
        }
        // The elements, where they accept the mesh, find the same modes.
        if let Some(tmm) = &answers[0] {
            let count = 10;
            let mesh = fine_mesh(&beam, tmm[count - 1] * 1.05);
            if let Ok(model) = FemBeam::with_elements(&beam, BeamTheory::Timoshenko, &mesh)
                && let Ok(fem) = fem_modes(&model, count)
            {
                for (i, (&f, &t)) in fem.omegas_rad_s.iter().zip(tmm).enumerate().take(count) {
                    if t == 0.0 || f == 0.0 {
                        prop_assert_eq!(f, t, "rigid-body mode {}", i + 1);
                        continue;
                    }
                    prop_assert!(
                        (f - t).abs() <= 3e-3 * t,
                        "mode {}: elements {f} rad/s, transfer matrices {t} rad/s; {:?}",
                        i + 1, beam
                    );
                }
            }
        }
    }
}
