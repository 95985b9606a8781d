//! The finite-element reference against the transfer-matrix method: the
//! frequencies converge at the element's rate, a property test over random
//! stepped beams finds the same first ten modes one to one, and the two
//! transits agree where the model is well posed.

use proptest::prelude::*;
use stepbeam_core::analysis::BeamModel;
use stepbeam_core::dynamics::{LoadComparison, MovingLoad, TransitSettings, simulate};
use stepbeam_core::fem::{self, FemBeam, fem_modes};
use stepbeam_core::field::FieldEquations;
use stepbeam_core::modal::ModeSet;
use stepbeam_core::model::{Beam, BeamTheory, Material, Segment, Support, Supports};

use crate::support::assert_relative;

fn relative_errors(beam: &Beam, theory: BeamTheory, per_segment: usize, count: usize) -> Vec<f64> {
    let exact = ModeSet::compute(beam, theory, count)
        .expect("modes")
        .omegas_rad_s();
    let uniform = vec![per_segment; beam.segments.len()];
    let model = FemBeam::with_elements(beam, theory, &uniform).expect("mesh");
    let fem = fem_modes(&model, count).expect("fem modes").omegas_rad_s;
    fem.iter().zip(&exact).map(|(f, e)| (f - e) / e).collect()
}

/// docs/theory.md §5: the FEM frequencies converge to the transfer-matrix values as the
/// mesh is refined, for all six Table 4 beams, first four modes, from above
/// (a consistent-mass Rayleigh–Ritz method). The rate is the element's: the
/// Timoshenko element has a shear strain constant in each element, so its
/// frequency error falls as h² (ratio 4 per halving from 16 to 32 elements
/// per segment, 3.6 to 4.4, wherever the error is above the dense
/// eigen-solver's rounding, 1e-7); the Euler limit is the Hermite cubic, h⁴
/// (ratio 16 from 2 to 4, 13 to 19). With 32 elements per segment the
/// Timoshenko error is below 1e-4.
#[test]
fn fem_frequencies_converge_to_the_transfer_matrix_values_at_the_element_rate() {
    for (lf, df) in [
        (1.0, 2.0),
        (1.0, 1.0),
        (1.0, 0.5),
        (2.0, 2.0),
        (2.0, 1.0),
        (2.0, 0.5),
    ] {
        let beam = Beam::paper_table1().scaled(lf, df);
        let coarse = relative_errors(&beam, BeamTheory::Timoshenko, 16, 4);
        let fine = relative_errors(&beam, BeamTheory::Timoshenko, 32, 4);
        for i in 0..4 {
            assert!(coarse[i] > 0.0, "from above: {coarse:?}");
            assert!(
                fine[i] < 1e-4,
                "Timoshenko ×{lf},{df} mode {}: {:.2e}",
                i + 1,
                fine[i]
            );
            if coarse[i] > 1e-7 {
                let ratio = coarse[i] / fine[i];
                assert!(
                    (3.6..=4.4).contains(&ratio),
                    "Timoshenko ×{lf},{df} mode {}: ratio {ratio}",
                    i + 1
                );
            }
        }
        let coarse = relative_errors(&beam, BeamTheory::Euler, 2, 4);
        let fine = relative_errors(&beam, BeamTheory::Euler, 4, 4);
        for i in 0..4 {
            let ratio = coarse[i] / fine[i];
            assert!(
                (13.0..=19.0).contains(&ratio),
                "Euler ×{lf},{df} mode {}: ratio {ratio}",
                i + 1
            );
        }
    }
}

/// Elements per segment fine enough for the first `count` modes: the FE
/// error of a mode is about 0.012 (λ₂h)², so λ₂h ≤ 0.15 keeps it below 3e-4.
fn mesh_for(beam: &Beam, omega_max: f64) -> Vec<usize> {
    beam.segments
        .iter()
        .map(|s| {
            let eq = FieldEquations::new(&s.section(), BeamTheory::Timoshenko);
            let wavenumber = (-eq.waves(omega_max).p2).sqrt();
            ((s.length_m * wavenumber / 0.15).ceil() as usize).clamp(2, 400)
        })
        .collect()
}

/// A beam with `elements[k]` equal elements in segment k: cut each segment
/// into that many equal segments and mesh with one element each.
fn refined(beam: &Beam, elements: &[usize]) -> Beam {
    let segments = beam
        .segments
        .iter()
        .zip(elements)
        .flat_map(|(s, &n)| {
            std::iter::repeat_n(
                Segment {
                    length_m: s.length_m / n as f64,
                    ..*s
                },
                n,
            )
        })
        .collect();
    Beam {
        segments,
        supports: beam.supports,
        attachments: Vec::new(),
        intermediate_supports: Vec::new(),
    }
}

fn segment_strategy() -> impl Strategy<Value = Segment> {
    (0.2_f64..2.0, 0.05_f64..0.5, 0.0_f64..0.9).prop_map(|(length_m, outer, inner_fraction)| {
        Segment {
            length_m,
            inner_diameter_m: outer * inner_fraction,
            outer_diameter_m: outer,
            section: stepbeam_core::model::Section::Tube,
            material: Material::PAPER_STEEL,
        }
    })
}

fn support_strategy() -> impl Strategy<Value = Supports> {
    (0usize..4, 0usize..4).prop_map(|(l, r)| Supports {
        left: Support::ALL[l],
        right: Support::ALL[r],
    })
}

/// Random stepped beams, plus "dumbbells": a segment, a thin link, and a
/// near copy of the first segment, whose two halves vibrate almost alone
/// and give close pairs of frequencies.
fn beam_strategy() -> impl Strategy<Value = Beam> {
    let random = (
        prop::collection::vec(segment_strategy(), 1..=12),
        support_strategy(),
    )
        .prop_map(|(segments, supports)| Beam {
            segments,
            supports,
            attachments: Vec::new(),
            intermediate_supports: Vec::new(),
        });
    let dumbbell = (
        segment_strategy(),
        0.05_f64..0.2,
        0.995_f64..1.005,
        support_strategy(),
    )
        .prop_map(|(a, link_fraction, twin, supports)| {
            let link = Segment {
                length_m: 0.5,
                inner_diameter_m: 0.0,
                outer_diameter_m: a.outer_diameter_m * link_fraction,
                section: stepbeam_core::model::Section::Tube,
                material: a.material,
            };
            let b = Segment {
                length_m: a.length_m * twin,
                ..a
            };
            Beam {
                segments: vec![a, link, b],
                supports,
                attachments: Vec::new(),
                intermediate_supports: Vec::new(),
            }
        });
    prop_oneof![3 => random, 1 => dumbbell]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// docs/theory.md §2 and §5: on random stepped beams (1 to 12 segments, 0.2–2 m,
    /// outer diameters 0.05–0.5 m, any bore, any supports) and on dumbbells
    /// with close pairs, the transfer-matrix solver's first ten frequencies
    /// are a fine FE mesh's first ten, one to one: none missed, none extra.
    /// Tolerance 1e-3 relative (the mesh's error is below 3e-4), rigid-body
    /// modes exactly 0 in both.
    #[test]
    fn transfer_matrix_modes_match_a_fine_mesh_one_to_one(beam in beam_strategy()) {
        let count = 10;
        let tmm = ModeSet::compute(&beam, BeamTheory::Timoshenko, count).expect("modes").omegas_rad_s();
        prop_assert_eq!(tmm.len(), count);
        let elements = mesh_for(&beam, tmm[count - 1] * 1.05);
        let fine = refined(&beam, &elements);
        let model = FemBeam::with_elements(&fine, BeamTheory::Timoshenko, &vec![1; fine.segments.len()]).expect("mesh");
        // A link far thinner than its ends (a dumbbell's 2.5 mm between two
        // 50 mm ends) puts λ_max/λ_min of the fine mesh beyond what double
        // precision resolves: the elements refuse, as they must, and there is
        // nothing to compare with. The transfer matrices answered above; such
        // a case is drawn again (proptest fails the test if too many are).
        let fem = match fem_modes(&model, count + 1) {
            Ok(modes) => modes.omegas_rad_s,
            Err(fem::FemError::IllConditioned { .. }) => {
                prop_assume!(false, "the fine mesh is too ill-conditioned to answer");
                unreachable!("prop_assume returns")
            }
            Err(e) => panic!("fem: {e}"),
        };
        for i in 0..count {
            if tmm[i] == 0.0 || fem[i] == 0.0 {
                prop_assert_eq!(tmm[i], fem[i], "rigid-body mode {}", i + 1);
                continue;
            }
            let error = (tmm[i] - fem[i]).abs() / fem[i];
            prop_assert!(
                error < 1e-3,
                "mode {}: transfer matrix {} rad/s, FEM {} rad/s (FEM's next: {}), {:?}",
                i + 1, tmm[i], fem[i], fem[i + 1], beam
            );
        }
    }
}

fn transit_pair(
    load: &MovingLoad,
    modal: ModeSet,
    per_segment: usize,
) -> (LoadComparison, LoadComparison) {
    let settings = TransitSettings {
        time_step_s: 2e-5,
        ..TransitSettings::default()
    };
    let beam = Beam::paper_table1();
    let model = FemBeam::new(&beam, modal.theory(), per_segment).expect("mesh");
    (
        LoadComparison::run(&modal, load, &settings).expect("modal transit"),
        BeamModel::Elements(model)
            .transits(load, &settings)
            .expect("FEM transit"),
    )
}

fn paper_load(mass_kg: f64, speed: f64) -> MovingLoad {
    let mut load = MovingLoad::paper();
    load.mass_kg = mass_kg;
    load.motion.speed_m_per_s = speed;
    load
}

/// The check: the FE transit's exit response agrees with the modal
/// transit within 1 %, for 10 kg at 100 m/s and 100 kg at 150 m/s, inertial
/// and gravity-only, on the Table 1 beam (Timoshenko).
///
/// The gravity-only response converges in both (modes, mesh): 60 modes
/// against 20 elements per segment. The inertial one, whose centripetal
/// term mṡ²y″ (docs/theory.md §3) does not converge (see the next test), is
/// compared at matched resolution: 48 modes against 10 elements on a
/// segment of mean length (51 elements), where both describe nearly the
/// same discretised model.
#[test]
fn fem_transit_agrees_with_the_modal_transit_within_one_percent() {
    let beam = Beam::paper_table1();
    let many = ModeSet::compute(&beam, BeamTheory::Timoshenko, 60).expect("modes");
    for (mass, speed) in [(10.0, 100.0), (100.0, 150.0)] {
        let load = paper_load(mass, speed);
        let (modal, fem) = transit_pair(&load, many.clone(), 20);
        let (m, f) = (
            modal.gravity_only.exit().deflection_m,
            fem.gravity_only.exit().deflection_m,
        );
        assert_relative(
            &format!("{mass} kg at {speed} m/s, gravity-only"),
            m,
            f,
            1e-2,
        );
        assert_relative(&format!("{mass} kg, gravity-only, converged"), m, f, 5e-4);
        let (modal, fem) = transit_pair(&load, many.truncated(48), 10);
        let (m, f) = (
            modal.inertial.exit().deflection_m,
            fem.inertial.exit().deflection_m,
        );
        assert_relative(&format!("{mass} kg at {speed} m/s, inertial"), m, f, 1e-2);
    }
}

/// For Euler beams the inertial model is well posed and both methods
/// converge to the same exit response: 32 modes against 20 elements per
/// segment, to 1e-5, for the heavy fast load.
#[test]
fn fem_and_modal_inertial_transits_agree_on_an_euler_beam() {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Euler, 32).expect("modes");
    let (modal, fem) = transit_pair(&paper_load(100.0, 150.0), modes, 20);
    assert_relative(
        "Euler, 100 kg at 150 m/s, inertial",
        modal.inertial.exit().deflection_m,
        fem.inertial.exit().deflection_m,
        1e-5,
    );
}

/// A property of the model of docs/theory.md §3 that a user must know: on a Timoshenko beam
/// the centreline has a kink under a point force (y′ = θ + Q/kGA, and Q jumps
/// by the load), so y″ at the load — the centripetal term mṡ²y″ — is
/// singular, and the inertial exit response keeps growing as the resolution
/// grows, in modes and in elements alike (100 kg at 150 m/s: +0.6 % from 8 to
/// 32 modes, +1.6 % more to 96). The growth does not slow down.
#[test]
fn timoshenko_inertial_response_does_not_converge_with_resolution() {
    let beam = Beam::paper_table1();
    let load = paper_load(100.0, 150.0);
    let settings = TransitSettings {
        time_step_s: 1e-5,
        ..TransitSettings::default()
    };
    let all = ModeSet::compute(&beam, BeamTheory::Timoshenko, 96).expect("modes");
    let modal: Vec<f64> = [8, 32, 96]
        .iter()
        .map(|&n| {
            simulate(&all.truncated(n), &load, &settings)
                .expect("transit")
                .exit()
                .deflection_m
        })
        .collect();
    assert!(
        modal[1] - modal[0] > 0.0 && modal[2] - modal[1] > modal[1] - modal[0],
        "modal: {modal:?}"
    );
    let fem: Vec<f64> = [10, 20, 40]
        .iter()
        .map(|&e| {
            let model = FemBeam::new(&beam, BeamTheory::Timoshenko, e).expect("mesh");
            fem::simulate(&model, &load, &settings)
                .expect("transit")
                .exit()
                .deflection_m
        })
        .collect();
    assert!(
        fem[1] - fem[0] > 0.0 && fem[2] - fem[1] > fem[1] - fem[0],
        "FEM: {fem:?}"
    );
}

/// A load bearing over a contact length: a vanishing one is the point mass
/// (a contact under 10⁻⁹ L is taken as the point, to the bit; 1 µm differs
/// by its own size, 10⁻⁶); a 0.3 m patch makes the inertial Timoshenko
/// transit converge in the modes under the paper's kinematics (32 to 96
/// modes: under 0.3 %), where a 0.1 m patch converges more slowly and a
/// point drifts (shown, not hidden); and the modes and the finite elements
/// agree on the patch's transit (1 %).
#[test]
fn a_contact_length_makes_the_inertial_transit_converge() {
    let beam = Beam::paper_table1();
    let all = ModeSet::compute(&beam, BeamTheory::Timoshenko, 96).expect("modes");
    let settings = TransitSettings::default();
    let with = |contact_length_m: f64| MovingLoad {
        contact_length_m,
        ..paper_load(100.0, 150.0)
    };
    let exit = |load: &MovingLoad, modes: usize| {
        simulate(&all.truncated(modes), load, &settings)
            .expect("transit")
            .exit()
            .deflection_m
    };
    let point = exit(&with(0.0), 8);
    assert_eq!(
        exit(&with(1e-12), 8),
        point,
        "a contact of 10⁻¹² m is the point"
    );
    // A patch shorter than a step's travel would come off the beam within
    // one step: it is run as the point.
    let gap = |dt: f64| {
        let fine = TransitSettings {
            time_step_s: dt,
            ..settings
        };
        let run = |l: f64| {
            simulate(&all.truncated(8), &with(l), &fine)
                .expect("transit")
                .exit()
                .deflection_m
        };
        (run(1e-6) / run(0.0) - 1.0).abs()
    };
    let (coarse, fine) = (gap(2e-4), gap(2e-5));
    assert!(
        coarse == 0.0 && fine == 0.0,
        "1 µm patch: {coarse:.1e} at 0.2 ms, {fine:.1e} at 0.02 ms"
    );

    let change = |l: f64| exit(&with(l), 96) / exit(&with(l), 32) - 1.0;
    let (patch, narrow, point) = (change(0.3), change(0.1), change(0.0));
    assert!(
        patch.abs() < 3e-3,
        "0.3 m patch: {patch:+.2e} from 32 to 96 modes"
    );
    assert!(
        narrow.abs() > patch.abs() && narrow.abs() < 1.5e-2,
        "0.1 m patch: {narrow:+.2e}"
    );
    assert!(point > 1.5e-2, "a point drifts: {point:+.2e}");

    let load = with(0.3);
    let (modal, fem) = transit_pair(&load, all.truncated(48), 10);
    for (what, m, f) in [
        (
            "inertial",
            modal.inertial.exit().deflection_m,
            fem.inertial.exit().deflection_m,
        ),
        (
            "gravity-only",
            modal.gravity_only.exit().deflection_m,
            fem.gravity_only.exit().deflection_m,
        ),
    ] {
        assert_relative(
            &format!("0.3 m patch, {what}: modes against elements"),
            m,
            f,
            1e-2,
        );
    }
}
