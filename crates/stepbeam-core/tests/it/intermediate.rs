//! Intermediate supports: continuous beams over several spans, against the
//! closed forms of equal spans, the finite elements on random beams, and
//! the statics of a two-span beam.

use proptest::prelude::*;
use stepbeam_core::fem::FemBeam;
use stepbeam_core::modal::ModeSet;
use stepbeam_core::model::{
    Beam, BeamTheory, Hold, IntermediateSupport, Material, Support, Supports,
};
use stepbeam_core::statics::StaticBeam;

use crate::support::{assert_relative, first_six_against_elements, random_segment, uniform_beam};

const D: f64 = 0.1;

fn pinned_pinned() -> Supports {
    Supports {
        left: Support::Pinned,
        right: Support::Pinned,
    }
}

fn with_supports(beam: &Beam, supports: &[(f64, Hold)]) -> Beam {
    Beam {
        intermediate_supports: supports
            .iter()
            .map(|&(x_m, hold)| IntermediateSupport { x_m, hold })
            .collect(),
        ..beam.clone()
    }
}

/// ω of βl on a uniform Euler span of length l.
fn omega_of(beta_l: f64, span_m: f64) -> f64 {
    let m = Material::PAPER_STEEL;
    let (area, second) = (
        std::f64::consts::PI * D * D / 4.0,
        std::f64::consts::PI * D.powi(4) / 64.0,
    );
    beta_l
        * beta_l
        * (m.youngs_modulus_pa * second / (m.density_kg_per_m3 * area * span_m.powi(4))).sqrt()
}

/// The check: two equal spans, pinned–pinned–pinned, have
/// βl = π, 3.92660, 2π, 7.06858 (the antisymmetric modes of one simply
/// supported span, the symmetric ones of a propped cantilever), within
/// 1e-9 — also with the middle support on a step of section between two
/// equal segments, and with the beam cut anywhere else.
#[test]
fn two_equal_spans_have_the_closed_form_frequencies() {
    let l = 1.5;
    let expected = [
        std::f64::consts::PI,
        3.926_602_312_047_919,
        std::f64::consts::TAU,
        7.068_582_745_628_732,
    ];
    for lengths in [vec![2.0 * l], vec![l, l], vec![0.7, 1.9, 0.4]] {
        let beam = with_supports(
            &uniform_beam(&lengths, 0.0, D, pinned_pinned()),
            &[(l, Hold::Pinned)],
        );
        let found = ModeSet::compute(&beam, BeamTheory::Euler, 4)
            .unwrap()
            .omegas_rad_s();
        for (k, beta) in expected.iter().enumerate() {
            assert_relative(
                &format!("{lengths:?}: mode {}", k + 1),
                found[k],
                omega_of(*beta, l),
                1e-9,
            );
        }
    }
}

/// A clamped support in the middle makes two propped cantilevers that
/// vibrate apart: every frequency twice (3.92660, 7.06858), each pair's
/// shapes mass-orthonormal and each on one span; with unequal spans, each
/// span's own frequencies. Within 1e-9.
#[test]
fn a_clamped_support_splits_the_beam_into_spans_that_vibrate_apart() {
    let l = 1.5;
    let beam = with_supports(
        &uniform_beam(&[2.0 * l], 0.0, D, pinned_pinned()),
        &[(l, Hold::Clamped)],
    );
    let modes = ModeSet::compute(&beam, BeamTheory::Euler, 4).unwrap();
    let found = modes.omegas_rad_s();
    for (k, beta) in [3.926_602_312_047_919, 7.068_582_745_628_732]
        .iter()
        .enumerate()
    {
        assert_relative("first of the pair", found[2 * k], omega_of(*beta, l), 1e-9);
        assert_relative(
            "second of the pair",
            found[2 * k + 1],
            omega_of(*beta, l),
            1e-9,
        );
    }
    for i in 0..4 {
        for j in 0..4 {
            let expected = if i == j { 1.0 } else { 0.0 };
            assert!(
                (modes.mass_product(i, j) - expected).abs() < 1e-9,
                "({i}, {j})"
            );
        }
        // Zero at the support, in deflection and rotation.
        let at = modes.value(i, l);
        assert!(
            at.deflection.abs() < 1e-9 && at.rotation.abs() < 1e-9,
            "{at:?}"
        );
    }
    // Unequal spans: 1 m and 2 m, each a propped cantilever.
    let beam = with_supports(
        &uniform_beam(&[3.0], 0.0, D, pinned_pinned()),
        &[(1.0, Hold::Clamped)],
    );
    let found = ModeSet::compute(&beam, BeamTheory::Euler, 3)
        .unwrap()
        .omegas_rad_s();
    let beta = 3.926_602_312_047_919;
    assert_relative("long span", found[0], omega_of(beta, 2.0), 1e-9);
    assert_relative(
        "long span, 2",
        found[1],
        omega_of(7.068_582_745_628_732, 2.0),
        1e-9,
    );
    assert_relative("short span", found[2], omega_of(beta, 1.0), 1e-9);
}

/// A force P at the middle of one of two equal spans L (Euler): the
/// deflection under it is 23PL³/1536EI (the continuous beam's closed
/// form), to 1e-10, and 0 at the middle support.
#[test]
fn a_two_span_beam_carries_a_force_as_the_closed_form() {
    let l = 1.5;
    let beam = with_supports(
        &uniform_beam(&[2.0 * l], 0.0, D, pinned_pinned()),
        &[(l, Hold::Pinned)],
    );
    let statics = StaticBeam::new(&beam, BeamTheory::Euler);
    let m = Material::PAPER_STEEL;
    let ei = m.youngs_modulus_pa * std::f64::consts::PI * D.powi(4) / 64.0;
    let p = 1000.0;
    let under = statics.deflection_m(p, 0.5 * l, 0.5 * l).unwrap();
    assert_relative(
        "under the force",
        under,
        23.0 * p * l.powi(3) / (1536.0 * ei),
        1e-10,
    );
    assert!(statics.deflection_m(p, 0.5 * l, l).unwrap().abs() < 1e-15);
}

fn beam_with_supports() -> impl Strategy<Value = Beam> {
    (
        prop::collection::vec(random_segment(), 1..=4),
        (0usize..4, 0usize..4),
        prop::collection::vec((0.05_f64..0.95, any::<bool>()), 1..=3),
    )
        .prop_map(|(segments, (left, right), raw)| {
            let mut beam = Beam {
                segments,
                supports: Supports {
                    left: Support::ALL[left],
                    right: Support::ALL[right],
                },
                attachments: Vec::new(),
                intermediate_supports: Vec::new(),
            };
            let length = beam.length_m();
            beam.intermediate_supports = raw
                .into_iter()
                .map(|(x, clamped)| IntermediateSupport {
                    x_m: x * length,
                    hold: if clamped { Hold::Clamped } else { Hold::Pinned },
                })
                .collect();
            beam
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, .. ProptestConfig::default() })]

    /// Random stepped beams on random intermediate supports (pinned and
    /// clamped, any end supports; 1600 cases passed when written, 32 run
    /// each time): the first six frequencies of the
    /// transfer matrices are a fine mesh's, one to one (2e-3), so the count
    /// misses none and finds none twice. 80 elements a mean segment: a
    /// short span among long ones gets few, and its high modes lie above
    /// the exact ones by the mesh's error (the elements converge from
    /// above).
    #[test]
    fn intermediate_supports_miss_no_mode_against_the_elements(beam in beam_with_supports()) {
        let compared = first_six_against_elements(&beam, 80);
        prop_assume!(compared.is_some());
        if let Some(Err(message)) = compared {
            prop_assert!(false, "{}", message);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    /// The root finder's determinant, carried as Plücker coordinates by
    /// compound matrices, is the orthonormalised sweep's det B (the one the
    /// count's sweep gives beside it), to rounding: on random stepped beams
    /// on random intermediate supports, pinned and clamped, with a mass on
    /// a spring attached, at 60 frequencies up to past the sixth mode, both
    /// theories. det B is bounded by 1 (the rows of an orthonormal basis);
    /// a clamped intermediate support's det U is of the states reaching it,
    /// which the piece before it has grown (6500 seen). So the difference
    /// is held to 1e-10 of the larger of 1 and the value: ten thousand
    /// roundings. The frequencies are the midpoints of 60 equal steps up to
    /// 1.2 ω₆, so that none is ω₆ itself: at a root both are rounding alone,
    /// which on a free–free shaft on three close bearings reached 10⁻⁹ (the
    /// bearings' reductions keep two of six coordinates), that is, a
    /// frequency to 10⁻¹⁰ of itself, not a disagreement of the two methods.
    /// 5000 cases passed when this was changed; 24 run each time. The same
    /// frequencies taken four, and eight, at a time give each one's value bit
    /// for bit.
    #[test]
    fn the_compound_determinant_is_the_orthonormalised_one(
        beam in beam_with_supports(),
        at in 0.05_f64..0.95,
    ) {
        use stepbeam_core::modal::{
            Discretization, boundary_determinant, boundary_determinants, boundary_determinants_eight,
        };
        use stepbeam_core::model::Attachment;
        let mut beam = beam;
        let length = beam.length_m();
        beam.attachments.push(Attachment {
            x_m: at * length,
            mass_kg: 3.0,
            rotary_inertia_kg_m2: 0.01,
            stiffness_n_per_m: 1e5,
            rotational_stiffness_n_m_per_rad: 0.0,
        });
        for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
            let Ok(modes) = ModeSet::compute(&beam, theory, 6) else {
                continue;
            };
            let top = modes.omegas_rad_s()[5] * 1.2;
            let mut disc = Discretization::new(&beam, theory, top).expect("pieces");
            for k in 1..=60 {
                let w = top * (k as f64 - 0.5) / 60.0;
                let Some((_, orthonormalised)) = disc.count_and_determinant(w) else {
                    continue;
                };
                let compound = boundary_determinant(&disc, w);
                prop_assert!(
                    (compound - orthonormalised).abs() <= 1e-10 * orthonormalised.abs().max(1.0),
                    "ω = {w}: {compound} by compound matrices, {orthonormalised} orthonormalised"
                );
            }
            // Taken four at a time, closed form and tabulated, each
            // frequency's value is its own, bit for bit.
            for tabulated in [false, true] {
                if tabulated {
                    disc.tabulate_fields();
                }
                for k in 0..15 {
                    let omegas = std::array::from_fn(|lane| top * (k as f64 + 15.0 * lane as f64 + 0.5) / 60.0);
                    let together = boundary_determinants(&disc, &omegas);
                    for (lane, &w) in omegas.iter().enumerate() {
                        prop_assert_eq!(together[lane].to_bits(), boundary_determinant(&disc, w).to_bits(), "ω = {}", w);
                    }
                    // Eight at a time (one AVX-512 register where the CPU has it).
                    let eight: [f64; 8] = std::array::from_fn(|lane| top * (k as f64 + 7.5 * lane as f64 + 0.25) / 60.0);
                    let together = boundary_determinants_eight(&disc, &eight);
                    for (lane, &w) in eight.iter().enumerate() {
                        prop_assert_eq!(together[lane].to_bits(), boundary_determinant(&disc, w).to_bits(), "ω = {}", w);
                    }
                }
            }
        }
    }
}

/// The check of the transit: the two-span girder preset, its pier
/// and a 2 t attachment at the first span's middle, modes against the
/// elements within 1 % on the largest deflection there (gravity-only and
/// inertial on the centreline, both converged); and the scenario keys
/// read, write back, and refuse a support at an end.
#[test]
fn a_continuous_girder_transit_agrees_between_modes_and_elements() {
    use stepbeam_core::analysis::BeamModel;
    use stepbeam_core::dynamics::{LoadModel, ProbeHistory, TransitSettings};
    use stepbeam_core::model::Attachment;
    use stepbeam_core::scenario::Draft;
    let scenario = Draft::preset("two-span-girder")
        .unwrap()
        .validate()
        .unwrap();
    let mut beam = scenario.beam.clone();
    beam.attachments.push(Attachment {
        x_m: 7.5,
        mass_kg: 2000.0,
        ..Attachment::default()
    });
    let settings = TransitSettings {
        time_step_s: 5e-4,
        free_vibration_s: 0.0,
        ..TransitSettings::default()
    };
    let at_quarter = |model: &BeamModel, load_model: LoadModel| {
        // The centreline kinematics, on which both converge (the paper's
        // point mass has no limit in either).
        let load = stepbeam_core::dynamics::MovingLoad {
            kinematics: stepbeam_core::dynamics::Kinematics::Centreline,
            ..scenario.load.with_model(load_model)
        };
        let result = model.transit(&load, &settings).unwrap();
        let history = ProbeHistory::of(&result, model.fields(), 7.5);
        history
            .deflection_m
            .iter()
            .fold(0.0_f64, |m, y| m.max(y.abs()))
    };
    for (load_model, modes, per_segment) in [
        (LoadModel::GravityOnly, 40, 60),
        (LoadModel::Inertial, 24, 24),
    ] {
        let modal =
            BeamModel::Modes(ModeSet::compute(&beam, BeamTheory::Timoshenko, modes).unwrap());
        let fem =
            BeamModel::Elements(FemBeam::new(&beam, BeamTheory::Timoshenko, per_segment).unwrap());
        assert_relative(
            &format!("{}: largest |y| at 7.5 m", load_model.name()),
            at_quarter(&modal, load_model),
            at_quarter(&fem, load_model),
            1e-2,
        );
    }
    // The keys: read back as written, and a support at an end refused.
    let again = Draft::from_toml(&scenario.to_toml().unwrap(), "t.toml")
        .and_then(Draft::validate)
        .unwrap();
    assert_eq!(again, scenario);
    let at_end = scenario.to_toml().unwrap().replace("x = 15.0", "x = 30.0");
    let error = Draft::from_toml(&at_end, "t.toml")
        .and_then(Draft::validate)
        .unwrap_err()
        .to_string();
    assert!(error.contains("must lie between the ends"), "{error}");
}

/// The reactions under a slow crossing of two equal spans are the static
/// ones: with the load at the middle of the first span, 13/32, 11/16 and
/// −3/32 of its weight at the left end, the pier and the right end (the
/// continuous beam's closed form), within 1 %; over the crossing the pier
/// carries the whole weight as the load passes over it.
#[test]
fn a_slow_crossing_gives_the_static_reactions() {
    use stepbeam_core::analysis::{Analysis, Request};
    use stepbeam_core::dynamics::LoadModel;
    use stepbeam_core::scenario::Draft;
    let mut scenario = Draft::preset("two-span-girder")
        .unwrap()
        .validate()
        .unwrap();
    scenario.load.model = LoadModel::GravityOnly;
    scenario.load.motion.speed_m_per_s = 0.3;
    scenario.solver.transit.time_step_s = 0.005;
    scenario.solver.transit.free_vibration_s = 0.0;
    let analysis = Analysis::run(&scenario, &Request::of(&scenario)).unwrap();
    let reactions = analysis.support_reactions();
    assert_eq!(reactions.len(), 3);
    let weight = scenario.load.mass_kg * scenario.load.gravity_m_per_s2;
    let times = &analysis.shown().times_s;
    // The load at 7.5 m, midway along the first span.
    let k = times.partition_point(|&t| t < 7.5 / 0.3);
    for (r, share) in reactions
        .iter()
        .zip([13.0 / 32.0, 11.0 / 16.0, -3.0 / 32.0])
    {
        let value = r.history_n[k];
        assert!(
            (value - share * weight).abs() < 1e-2 * weight,
            "{} at {}: {value} against {}",
            r.which,
            r.x_m,
            share * weight
        );
    }
    assert!(
        (reactions[1].max_n / weight - 1.0).abs() < 1e-2,
        "{}",
        reactions[1].max_n
    );
}
