//! Attachments — a lumped mass with rotary inertia, springs to the ground —
//! against closed forms, their limits, and the finite elements over random
//! beams (no mode missed by the count with them).

use proptest::prelude::*;
use stepbeam_core::analysis::BeamModel;
use stepbeam_core::dynamics::{LoadComparison, LoadModel, MovingLoad, TransitSettings};
use stepbeam_core::fem::FemBeam;
use stepbeam_core::modal::ModeSet;
use stepbeam_core::model::{Attachment, Beam, BeamTheory, Material, Support, Supports};
use stepbeam_core::numerics::brent;
use stepbeam_core::statics::StaticBeam;

use crate::support::{assert_relative, first_six_against_elements, random_segment, uniform_beam};

const L: f64 = 2.0;
const D: f64 = 0.1;

fn cantilever() -> Beam {
    uniform_beam(&[L], 0.0, D, Supports::CANTILEVER)
}

/// EI and ρA of the uniform test beam.
fn stiffness_and_mass_per_length() -> (f64, f64) {
    let m = Material::PAPER_STEEL;
    let area = std::f64::consts::PI * D * D / 4.0;
    let second_moment = std::f64::consts::PI * D.powi(4) / 64.0;
    (
        m.youngs_modulus_pa * second_moment,
        m.density_kg_per_m3 * area,
    )
}

/// ω of βL on the uniform Euler beam.
fn omega_of(beta_l: f64) -> f64 {
    let (ei, mu) = stiffness_and_mass_per_length();
    beta_l * beta_l * (ei / (mu * L.powi(4))).sqrt()
}

fn at(x_m: f64) -> Attachment {
    Attachment {
        x_m,
        ..Attachment::default()
    }
}

fn with(beam: &Beam, attachments: &[Attachment]) -> Beam {
    Beam {
        attachments: attachments.to_vec(),
        ..beam.clone()
    }
}

fn omegas(beam: &Beam, count: usize) -> Vec<f64> {
    ModeSet::compute(beam, BeamTheory::Euler, count)
        .unwrap()
        .omegas_rad_s()
}

/// The check: a uniform Euler cantilever with a tip mass M = μρAL
/// has βL at the roots of 1 + cos βL cosh βL + μβL(cos βL sinh βL −
/// sin βL cosh βL) = 0 (found here by Brent to rounding; μ = 1 gives 1.24792
/// and 4.03114, as tabulated). Within 1e-9; and the modes are
/// mass-orthonormal with the tip mass in the inner product (1e-9).
#[test]
fn a_tip_mass_gives_the_roots_of_the_closed_form() {
    let (_, mu_per_length) = stiffness_and_mass_per_length();
    for ratio in [0.2, 1.0, 5.0] {
        let f = |b: f64| {
            1.0 + b.cos() * b.cosh() + ratio * b * (b.cos() * b.sinh() - b.sin() * b.cosh())
        };
        let roots: Vec<f64> = [(0.5, 2.0), (3.0, 5.0), (6.0, 8.0)]
            .iter()
            .map(|&(a, b)| brent(f, a, b, f(a), f(b), 1e-15, 200).unwrap())
            .collect();
        if ratio == 1.0 {
            assert!((roots[0] - 1.24792).abs() < 1e-5 && (roots[1] - 4.03114).abs() < 1e-5);
        }
        let tip = Attachment {
            mass_kg: ratio * mu_per_length * L,
            ..at(L)
        };
        let beam = with(&cantilever(), &[tip]);
        let found = omegas(&beam, 3);
        for (k, root) in roots.iter().enumerate() {
            assert_relative(
                &format!("μ = {ratio}, mode {}", k + 1),
                found[k],
                omega_of(*root),
                1e-9,
            );
        }
        let modes = ModeSet::compute(&beam, BeamTheory::Euler, 3).unwrap();
        for i in 0..3 {
            for j in 0..3 {
                let expected = if i == j { 1.0 } else { 0.0 };
                assert!(
                    (modes.mass_product(i, j) - expected).abs() < 1e-9,
                    "({i}, {j}): {}",
                    modes.mass_product(i, j)
                );
            }
        }
    }
}

/// The limits: a spring at the free end of a cantilever, soft,
/// leaves the cantilever's frequencies; stiff, makes the propped cantilever
/// (clamped–pinned, βL = 3.92660, 7.06858); a rotational spring there,
/// stiff, makes it clamped–sliding (tan βL + tanh βL = 0: 2.36502,
/// 5.49780). Within 1e-6 (the springs are 10⁻⁸ and 10⁸ times EI/L³).
#[test]
fn springs_at_the_free_end_have_the_cantilever_and_the_held_limits() {
    let (ei, _) = stiffness_and_mass_per_length();
    let k = ei / L.powi(3);
    let beam = cantilever();
    let free = omegas(&beam, 2);
    let soft = omegas(
        &with(
            &beam,
            &[Attachment {
                stiffness_n_per_m: 1e-8 * k,
                rotational_stiffness_n_m_per_rad: 1e-8 * k * L * L,
                ..at(L)
            }],
        ),
        2,
    );
    for i in 0..2 {
        assert_relative("soft springs: the cantilever", soft[i], free[i], 1e-6);
    }
    let propped = omegas(
        &with(
            &beam,
            &[Attachment {
                stiffness_n_per_m: 1e8 * k,
                ..at(L)
            }],
        ),
        2,
    );
    assert_relative("propped, mode 1", propped[0], omega_of(3.926602312), 1e-6);
    assert_relative("propped, mode 2", propped[1], omega_of(7.068582745), 1e-6);
    let guided = omegas(
        &with(
            &beam,
            &[Attachment {
                rotational_stiffness_n_m_per_rad: 1e8 * k * L * L,
                ..at(L)
            }],
        ),
        2,
    );
    assert_relative(
        "clamped–sliding, mode 1",
        guided[0],
        omega_of(2.365020372),
        1e-6,
    );
    assert_relative(
        "clamped–sliding, mode 2",
        guided[1],
        omega_of(5.497803905),
        1e-6,
    );
    // A free–free beam on two springs has no rigid-body modes left; on one
    // at its middle it keeps the rocking one.
    let free_free = Supports {
        left: Support::Free,
        right: Support::Free,
    };
    let beam = uniform_beam(&[L], 0.0, D, free_free);
    let spring = |x: f64| Attachment {
        stiffness_n_per_m: k,
        ..at(x)
    };
    let two = ModeSet::compute(
        &with(&beam, &[spring(0.0), spring(L)]),
        BeamTheory::Euler,
        3,
    )
    .unwrap();
    assert_eq!(two.rigid_body_mode_count(), 0);
    assert!(two.omegas_rad_s()[0] > 0.0);
    let one = ModeSet::compute(&with(&beam, &[spring(0.5 * L)]), BeamTheory::Euler, 3).unwrap();
    assert_eq!(one.rigid_body_mode_count(), 1);
}

/// The static deflection under a tip force with a spring at the tip:
/// F/(k + 3EI/L³) (Euler), to 1e-10; the spring holds a free–free beam.
#[test]
fn a_spring_carries_its_share_of_a_static_load() {
    let (ei, _) = stiffness_and_mass_per_length();
    let k = 2.0 * ei / L.powi(3);
    let beam = with(
        &cantilever(),
        &[Attachment {
            stiffness_n_per_m: k,
            ..at(L)
        }],
    );
    let statics = StaticBeam::new(&beam, BeamTheory::Euler);
    let y = statics.deflection_m(1000.0, L, L).unwrap();
    assert_relative("tip", y, 1000.0 / (k + 3.0 * ei / L.powi(3)), 1e-10);
}

/// Random stepped beams, any supports (free–free too), with up to three random
/// attachments anywhere (at the ends included); 600 cases passed when
/// this was written, 32 run each time.
fn beam_with_attachments() -> impl Strategy<Value = Beam> {
    (
        prop::collection::vec(random_segment(), 1..=5),
        (0usize..4, 0usize..4),
        prop::collection::vec(
            (
                0.0_f64..=1.0,
                0.0_f64..3.0,
                0.0_f64..3.0,
                0.0_f64..3.0,
                0.0_f64..3.0,
            ),
            1..=3,
        ),
    )
        .prop_map(|(segments, (left, right), raw)| {
            let supports = Supports {
                left: Support::ALL[left],
                right: Support::ALL[right],
            };
            let mut beam = Beam {
                segments,
                supports,
                attachments: Vec::new(),
                intermediate_supports: Vec::new(),
            };
            let length = beam.length_m();
            let mass = beam
                .segments
                .iter()
                .map(|s| {
                    let (a, _) = s.area_and_second_moment();
                    a * s.material.density_kg_per_m3 * s.length_m
                })
                .sum::<f64>();
            let (ei, _) = stiffness_and_mass_per_length();
            let k = ei / length.powi(3);
            // Exponents to 10^±1.5 of the beam's own scales, or nothing.
            let scaled = |e: f64, unit: f64| {
                if e < 0.5 {
                    0.0
                } else {
                    unit * 10f64.powf(e - 2.0)
                }
            };
            beam.attachments = raw
                .into_iter()
                .map(|(x, m, j, kk, kr)| Attachment {
                    x_m: x * length,
                    mass_kg: scaled(m, mass),
                    rotary_inertia_kg_m2: scaled(j, mass * length * length / 12.0),
                    stiffness_n_per_m: scaled(kk, k),
                    rotational_stiffness_n_m_per_rad: scaled(kr, k * length * length),
                })
                .collect();
            beam
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, .. ProptestConfig::default() })]

    /// The property: with random attachments, the count misses no
    /// mode — the first six frequencies of the transfer matrices are those
    /// of a fine finite-element mesh, one to one (2e-3: the mesh's error
    /// at 40 elements a segment).
    #[test]
    fn attachments_miss_no_mode_against_the_elements(beam in beam_with_attachments()) {
        let compared = first_six_against_elements(&beam, 40);
        prop_assume!(compared.is_some());
        if let Some(Err(message)) = compared {
            prop_assert!(false, "{}", message);
        }
    }
}

/// The check of the transit: the paper's barrel with a 40 kg muzzle
/// brake (J = 0.3 kg·m²) and an elastic bearing at 2 m, modes against the
/// elements within 1 %: gravity-only with both converged, inertial at
/// matched resolution (48 modes, 10 elements a segment).
#[test]
fn modal_and_element_transits_agree_with_attachments() {
    let mut beam = Beam::paper_table1();
    beam.attachments = vec![
        Attachment {
            mass_kg: 40.0,
            rotary_inertia_kg_m2: 0.3,
            ..at(4.0)
        },
        Attachment {
            stiffness_n_per_m: 5e7,
            ..at(2.0)
        },
    ];
    let settings = TransitSettings {
        time_step_s: 2e-5,
        ..TransitSettings::default()
    };
    let load = MovingLoad::paper();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 60).unwrap();
    let pair = |count: usize, per_segment: usize| {
        let mesh = FemBeam::new(&beam, BeamTheory::Timoshenko, per_segment).unwrap();
        (
            LoadComparison::run(&modes.truncated(count), &load, &settings).unwrap(),
            BeamModel::Elements(mesh)
                .transits(&load, &settings)
                .unwrap(),
        )
    };
    let (modal, fem) = pair(60, 20);
    let (m, f) = (
        modal.of(LoadModel::GravityOnly).exit().deflection_m,
        fem.of(LoadModel::GravityOnly).exit().deflection_m,
    );
    assert_relative("gravity-only", m, f, 1e-2);
    let (modal, fem) = pair(48, 10);
    assert_relative(
        "inertial",
        modal.of(LoadModel::Inertial).exit().deflection_m,
        fem.of(LoadModel::Inertial).exit().deflection_m,
        1e-2,
    );
    // The brake alone lowers the barrel's first frequency; the bearing
    // raises it again.
    let first = |attachments: &[Attachment]| {
        let beam = with(&Beam::paper_table1(), attachments);
        ModeSet::compute(&beam, BeamTheory::Timoshenko, 1)
            .unwrap()
            .frequencies_hz()[0]
    };
    let (bare, braked) = (first(&[]), first(&beam.attachments[..1]));
    assert!(
        braked < bare && modes.frequencies_hz()[0] > braked,
        "{bare} {braked}"
    );
}

/// `[[attachment]]` in a scenario: read (what is left out is 0), written
/// back the same, refused off the beam or without its x, each with its
/// line; and the preset of the barrel with its brake reads.
#[test]
fn attachments_in_a_scenario_file() {
    use stepbeam_core::scenario::Draft;
    let paper = Draft::preset("paper").unwrap().scenario.to_toml().unwrap();
    let (head, rest) = paper.split_once("[load]").unwrap();
    let file = |attachments: &str| format!("{head}{attachments}\n[load]{rest}");
    let read = |text: &str| Draft::from_toml(text, "t.toml").and_then(Draft::validate);
    let scenario = read(&file(
        "[[attachment]]\nx = 4.0\nmass = 40.0\nrotary_inertia = 0.5\n\n[[attachment]]\nx = 2.0\nstiffness = 1e7\n",
    ))
    .unwrap();
    assert_eq!(scenario.beam.attachments.len(), 2);
    assert_eq!(scenario.beam.attachments[1].mass_kg, 0.0);
    assert_eq!(scenario.beam.attachments[1].stiffness_n_per_m, 1e7);
    let again = read(&scenario.to_toml().unwrap()).unwrap();
    assert_eq!(again, scenario);
    let off = read(&file("[[attachment]]\nx = 5.0\nmass = 1.0\n"))
        .unwrap_err()
        .to_string();
    assert!(
        off.contains("attachment.1.x = 5: must lie on the beam"),
        "{off}"
    );
    let missing = read(&file("[[attachment]]\nmass = 1.0\n"))
        .unwrap_err()
        .to_string();
    assert!(
        missing.contains("t.toml:") && missing.contains("needs its x"),
        "{missing}"
    );
    let brake = Draft::preset("muzzle-brake").unwrap().validate().unwrap();
    assert_eq!(brake.beam.attachments[0].mass_kg, 40.0);
}
