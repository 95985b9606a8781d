//! Free vibration: the closed-form field matrix, closed forms for uniform
//! beams, every support combination, orthogonality of the normalised modes.

use std::f64::consts::PI;

use nalgebra::Matrix4;
use stepbeam_core::field::FieldEquations;
use stepbeam_core::modal::{
    DETERMINANTS_AT_ONCE, Discretization, ModalValue, ModeSet, boundary_determinant,
    boundary_determinants, boundary_determinants_eight, natural_frequencies,
};
use stepbeam_core::model::{Beam, BeamTheory, Support, Supports};
use stepbeam_core::numerics::GaussLegendre;
use stepbeam_core::scenario::Draft;

use crate::support::{assert_relative, preset_beams, uniform_beam};

fn all_supports() -> impl Iterator<Item = Supports> {
    Support::ALL.into_iter().flat_map(|left| {
        Support::ALL
            .into_iter()
            .map(move |right| Supports { left, right })
    })
}

/// S T S⁻¹ with S = diag(1, ℓ, ℓ²/EI, ℓ³/EI): the field matrix with its
/// entries made dimensionless and comparable.
fn dimensionless(t: &Matrix4<f64>, ell: f64, ei: f64) -> Matrix4<f64> {
    let s = [1.0, ell, ell * ell / ei, ell * ell * ell / ei];
    Matrix4::from_fn(|r, c| t[(r, c)] * s[r] / s[c])
}

/// docs/theory.md §2: the closed form against exp(A(ω)·l) (nalgebra's Padé), below
/// and above the shear cut-off, right at it, and for Euler. Tolerance 1e-10
/// of the largest dimensionless entry (the Padé exponential itself carries
/// ~1e-11 at the lowest frequencies).
#[test]
fn field_matrix_equals_the_matrix_exponential_below_at_and_above_the_cutoff() {
    let beam = Beam::paper_table1();
    for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
        for segment in &beam.segments {
            let eq = FieldEquations::new(&segment.section(), theory);
            let cutoff = FieldEquations::new(&segment.section(), BeamTheory::Timoshenko)
                .cutoff_rad_per_s()
                .expect("Timoshenko has a cut-off");
            let fractions = [
                0.0,
                1e-3,
                0.05,
                0.3,
                0.9,
                1.0 - 1e-9,
                1.0,
                1.0 + 1e-9,
                1.2,
                2.0,
                3.0,
            ];
            for fraction in fractions {
                let omega = fraction * cutoff;
                let l = segment.length_m;
                let closed = eq.field_matrix(omega, l);
                let exact = (eq.system_matrix(omega) * l).exp();
                let ei = eq.bending_stiffness();
                let (c, e) = (dimensionless(&closed, l, ei), dimensionless(&exact, l, ei));
                let scale = e.amax();
                let error = (c - e).amax() / scale;
                assert!(
                    error < 1e-10,
                    "{theory}, ω = {fraction} ω_c: relative error {error:.2e}"
                );
            }
        }
    }
}

/// The field matrix composes: T(x₁ + x₂) = T(x₂) T(x₁), and T(−x) = T(x)⁻¹.
#[test]
fn field_matrix_is_a_one_parameter_group() {
    let segment = Beam::paper_table1().segments[0];
    let eq = FieldEquations::new(&segment.section(), BeamTheory::Timoshenko);
    let omega = 9_000.0;
    let (a, b) = (0.37, 0.55);
    let whole = eq.field_matrix(omega, a + b);
    let composed = eq.field_matrix(omega, b) * eq.field_matrix(omega, a);
    let ei = eq.bending_stiffness();
    let error = (dimensionless(&whole, 1.0, ei) - dimensionless(&composed, 1.0, ei)).amax();
    assert!(error < 1e-12, "T(a + b) − T(b)T(a): {error:.2e}");
    let identity = eq.field_matrix(omega, -a) * eq.field_matrix(omega, a);
    let error = (dimensionless(&identity, 1.0, ei) - Matrix4::identity()).amax();
    assert!(error < 1e-12, "T(−a)T(a) − I: {error:.2e}");
}

/// docs/theory.md §2: the field matrix the search takes at its many ω, tabulated
/// as polynomials in ω² per piece length, against the closed form (the
/// series, or past |p₂|h² = 1 the sines, cosines and exponentials) on every
/// built-in beam, both theories, the pieces cut for 8, 30 and 100 modes,
/// at 401 ω from 0 to the table's limit. Tolerance 1e-13 of the largest
/// dimensionless entry (seen: 2.4e-14, a thick Timoshenko beam's 30th mode).
#[test]
fn the_tabulated_field_matrix_equals_the_closed_form_over_its_range() {
    let mut worst = 0.0_f64;
    for (name, beam) in preset_beams() {
        for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
            for count in [8, 30, 100] {
                let (frequencies, _) =
                    natural_frequencies(&beam, theory, count).expect("frequencies");
                let omega_max = frequencies.last().copied().unwrap_or(0.0);
                let mut disc = Discretization::new(&beam, theory, omega_max).expect("pieces");
                disc.tabulate_fields();
                for (k, s) in disc.segments.iter().enumerate() {
                    let (h, ei) = (s.piece_length_m, s.equations.bending_stiffness());
                    for i in 0..=400 {
                        let omega = 1.01 * omega_max * i as f64 / 400.0;
                        let tabulated = dimensionless(&disc.field_matrix(k, omega), h, ei);
                        let closed = dimensionless(&s.equations.field_matrix(omega, h), h, ei);
                        let error = (tabulated - closed).amax() / closed.amax();
                        worst = worst.max(error);
                        assert!(
                            error < 1e-13,
                            "{}, {theory}, {count} modes, segment {k}, ω = {omega}: {error:.2e}",
                            name
                        );
                    }
                }
            }
        }
    }
    // The two ways are not the same arithmetic: they differ by rounding.
    assert!(worst > 0.0);
}

/// The root finder's determinants taken several frequencies at once are
/// each frequency's own, bit for bit: on every built-in beam (the pier of
/// the two-span girder, the shaft's bearings and the attachments among
/// them), both theories, the pieces cut and tabulated for 8 and 30 modes,
/// at 4 × 101 ω from 0 past the table's limit (where lanes on either side
/// of it share a call), and before tabulation. One frequency is the same
/// sweep in one lane, so what this catches is lanes that mix (a lane's
/// value taken from, or scaled by, another's); the sweep itself is held
/// to the orthonormalised one in `intermediate`, also four at a time.
#[test]
fn determinants_taken_together_are_each_frequency_s_own() {
    let mut compared = 0;
    for (name, beam) in preset_beams() {
        for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
            for count in [8, 30] {
                let (frequencies, tabulated) =
                    natural_frequencies(&beam, theory, count).expect("frequencies");
                let omega_max = frequencies.last().copied().unwrap_or(0.0);
                let untabulated =
                    Discretization::new(&beam, theory, tabulated.omega_max).expect("pieces");
                for disc in [&tabulated, &untabulated] {
                    for i in 0..=100 {
                        // Four frequencies spread over the range, so that a
                        // call holds very different ones.
                        let omegas: [f64; DETERMINANTS_AT_ONCE] = std::array::from_fn(|lane| {
                            1.1 * omega_max * ((i as f64 + 0.37 * lane as f64) / 100.0) % 1.1
                        });
                        // And eight at a time, in one register where the
                        // CPU has AVX-512 (else two calls of four).
                        let eight: [f64; 8] = std::array::from_fn(|lane| {
                            1.1 * omega_max * ((i as f64 + 0.23 * lane as f64) / 100.0) % 1.1
                        });
                        let together = boundary_determinants(disc, &omegas);
                        let together_eight = boundary_determinants_eight(disc, &eight);
                        let pairs = omegas
                            .iter()
                            .zip(together)
                            .chain(eight.iter().zip(together_eight));
                        for (&omega, together) in pairs {
                            let alone = boundary_determinant(disc, omega);
                            assert_eq!(
                                together.to_bits(),
                                alone.to_bits(),
                                "{}, {theory}, {count} modes, ω = {omega}: {together} together, {alone} alone",
                                name,
                            );
                            compared += 1;
                        }
                    }
                }
            }
        }
    }
    assert!(compared > 10_000);
}

/// Above the range it was made for, and before it is made at all, the
/// field matrix of a piece is the closed form itself, bit for bit.
#[test]
fn outside_the_table_the_field_matrix_is_the_closed_form() {
    let beam = Beam::paper_table1();
    let omega_max = 10_000.0;
    let mut disc = Discretization::new(&beam, BeamTheory::Timoshenko, omega_max).expect("pieces");
    let closed = |disc: &Discretization, k: usize, omega: f64| {
        let s = &disc.segments[k];
        s.equations.field_matrix(omega, s.piece_length_m)
    };
    for k in 0..disc.segments.len() {
        assert_eq!(
            disc.field_matrix(k, 0.7 * omega_max),
            closed(&disc, k, 0.7 * omega_max)
        );
    }
    disc.tabulate_fields();
    let mut differ = 0;
    for k in 0..disc.segments.len() {
        for omega in [1.0101 * omega_max, 2.0 * omega_max, 1e9] {
            assert_eq!(disc.field_matrix(k, omega), closed(&disc, k, omega));
        }
        // Inside the range the table answers (other arithmetic, other rounding).
        for i in 1..=10 {
            let omega = 0.1 * i as f64 * omega_max;
            differ += usize::from(disc.field_matrix(k, omega) != closed(&disc, k, omega));
        }
    }
    assert!(differ > 0);
}

/// docs/theory.md §2: the mass inner product the modes are normalised with
/// (per segment, one Gram matrix of the propagation scalars for all its
/// pieces) against a fine quadrature of the evaluated shapes: 16-point
/// Gauss–Legendre on 64 intervals of every segment, of μφᵢφⱼ + ρIψᵢψⱼ,
/// on three stepped beams without attachments, both theories, 12 modes.
/// Tolerance 1e-11.
#[test]
fn the_mass_inner_product_equals_a_fine_quadrature_of_the_shapes() {
    let rule = GaussLegendre::get(16);
    for name in ["paper", "stepped-girder", "two-span-girder"] {
        let beam = Draft::preset(name)
            .expect("preset")
            .validate()
            .expect("valid")
            .beam;
        for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
            let modes = ModeSet::compute(&beam, theory, 12).expect("modes");
            let n = modes.len();
            let mut fine = vec![vec![0.0; n]; n];
            let mut values = vec![ModalValue::default(); n];
            let mut x0 = 0.0;
            for segment in &beam.segments {
                let section = segment.section();
                let mu = section.mass_per_length_kg_per_m;
                let rho_i = match theory {
                    BeamTheory::Timoshenko => section.rotary_inertia_kg_m,
                    BeamTheory::Euler => 0.0,
                };
                let h = segment.length_m / 64.0;
                for interval in 0..64 {
                    let start = x0 + interval as f64 * h;
                    for (xi, w) in rule.on_interval(h) {
                        modes.values_at(start + xi, &mut values);
                        for (row, vi) in fine.iter_mut().zip(&values) {
                            for (entry, vj) in row.iter_mut().zip(&values) {
                                *entry += w
                                    * (mu * vi.deflection * vj.deflection
                                        + rho_i * vi.rotation * vj.rotation);
                            }
                        }
                    }
                }
                x0 += segment.length_m;
            }
            for (i, row) in fine.iter().enumerate() {
                for (j, &by_quadrature) in row.iter().enumerate() {
                    let product = modes.mass_product(i, j);
                    assert!(
                        (product - by_quadrature).abs() < 1e-11,
                        "{name}, {theory}, ⟨{i}, {j}⟩: {product:e} against {by_quadrature:e}"
                    );
                }
            }
        }
    }
}

/// βL = (μω²/EI)^¼ L of the first `count` modes of a 3 m uniform Euler
/// cantilever, 300 mm across with a bore of `bore_m`.
fn euler_cantilever_beta_l(bore_m: f64, count: usize) -> Vec<f64> {
    let length_m = 3.0;
    let beam = uniform_beam(&[length_m], bore_m, 0.3, Supports::CANTILEVER);
    let modes = ModeSet::compute(&beam, BeamTheory::Euler, count).expect("modes");
    let p = beam.segments[0].section();
    modes
        .omegas_rad_s()
        .into_iter()
        .map(|omega| {
            (p.mass_per_length_kg_per_m * omega * omega / p.bending_stiffness_n_m2).powf(0.25)
                * length_m
        })
        .collect()
}

/// β_iL of the uniform Euler cantilever: the roots of cos βL cosh βL = −1.
/// Printed in the issue as 1.8751, 4.6941, 7.8548, 10.9955 (to 5e-5); to
/// 1e-10 against the roots to 16 digits.
#[test]
fn euler_cantilever_matches_cos_cosh_equal_minus_one() {
    let roots = [
        1.875_104_068_711_961,
        4.694_091_132_974_175,
        7.854_757_438_237_613,
        10.995_540_734_875_47,
    ];
    let printed = [1.8751, 4.6941, 7.8548, 10.9955];
    for (i, beta_l) in euler_cantilever_beta_l(0.1, 4).into_iter().enumerate() {
        assert!(
            (beta_l - printed[i]).abs() <= 5e-5,
            "mode {}: βL = {beta_l}",
            i + 1
        );
        assert_relative(&format!("βL of mode {}", i + 1), beta_l, roots[i], 1e-10);
    }
}

/// Far up the spectrum, where the sweep crosses a hundred pieces and the
/// root finder's Plücker coordinates grow past 2^400 and are rescaled on
/// the way: the uniform Euler cantilever's modes 1–120 against the roots of
/// cos βL cosh βL = −1, found here by bisection on cos x + 1/cosh x
/// (no overflow) about (2n − 1)π/2, to 1e-9.
#[test]
fn euler_cantilever_matches_cos_cosh_far_up_the_spectrum() {
    let root_near = |n: usize| {
        let g = |x: f64| x.cos() + 1.0 / x.cosh();
        let centre = (2 * n - 1) as f64 * PI / 2.0;
        let (mut a, mut b) = (centre - 0.5, centre + 0.5);
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if g(m).signum() == g(a).signum() {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    };
    for (i, beta_l) in euler_cantilever_beta_l(0.0, 120).into_iter().enumerate() {
        assert_relative(
            &format!("βL of mode {}", i + 1),
            beta_l,
            root_near(i + 1),
            1e-9,
        );
    }
}

/// The effective mass of a uniform Euler cantilever's modes in transverse
/// translation, closed form: Γₙ²/(μL) = 4σₙ²/(βₙL)² with
/// σₙ = (sinh βₙL − sin βₙL)/(cosh βₙL + cos βₙL) (0.6131, 0.1883, 0.0647,
/// 0.0331 of the mass, as handbooks print); and the effective masses of
/// many modes sum to the whole mass. Tolerance 1e-9 on the first four.
#[test]
fn effective_masses_of_a_uniform_cantilever_match_the_closed_form() {
    let roots: [f64; 4] = [
        1.875_104_068_711_961,
        4.694_091_132_974_175,
        7.854_757_438_237_613,
        10.995_540_734_875_47,
    ];
    let beam = uniform_beam(&[3.0], 0.1, 0.3, Supports::CANTILEVER);
    let modes = ModeSet::compute(&beam, BeamTheory::Euler, 60).expect("modes");
    let mass = modes.mass_kg();
    let p = beam.segments[0].section();
    assert_relative("beam mass", mass, p.mass_per_length_kg_per_m * 3.0, 1e-12);
    for (i, b) in roots.iter().enumerate() {
        let sigma = (b.sinh() - b.sin()) / (b.cosh() + b.cos());
        let expected = 4.0 * sigma * sigma / (b * b);
        let gamma = modes.translation_participation(i);
        assert_relative(
            &format!("effective mass share of mode {}", i + 1),
            gamma * gamma / mass,
            expected,
            1e-9,
        );
    }
    let total: f64 = (0..modes.len())
        .map(|i| modes.translation_participation(i).powi(2))
        .sum();
    // The remainder of n modes falls as 1/n for a cantilever (the shear at
    // the clamp): 60 modes hold all but a fraction of a percent.
    assert!(
        total / mass > 0.99 && total / mass <= 1.0 + 1e-9,
        "{}",
        total / mass
    );
}

/// The simply supported uniform Timoshenko beam has modes y = sin(nπx/L),
/// θ = cos(nπx/L) exactly; each n gives a quadratic in ω² whose two roots
/// are a bending and a shear ("second spectrum") frequency, and n = 0 gives
/// pure rotation at the cut-off √(kGA/ρI). Sorted together they are the whole
/// spectrum: the first 16 computed frequencies must be exactly these, none
/// missed, none doubled, across the cut-off. Tolerance 1e-10.
#[test]
fn simply_supported_timoshenko_beam_has_the_whole_spectrum_of_the_formula() {
    let length_m = 1.0;
    let supports = Supports {
        left: Support::Pinned,
        right: Support::Pinned,
    };
    let beam = uniform_beam(&[length_m], 0.2, 0.4, supports);
    let p = beam.segments[0].section();
    let (ei, kga, mu, rho_i) = (
        p.bending_stiffness_n_m2,
        p.shear_stiffness_n,
        p.mass_per_length_kg_per_m,
        p.rotary_inertia_kg_m,
    );
    // (ρI μ/kGA) ω⁴ − (μ + ρI α² + μEIα²/kGA) ω² + EI α⁴ = 0, α = nπ/L.
    let mut expected = vec![(kga / rho_i).sqrt()];
    for n in 1..=20 {
        let alpha = n as f64 * PI / length_m;
        let a = rho_i * mu / kga;
        let b = -(mu + rho_i * alpha * alpha + mu * ei * alpha * alpha / kga);
        let c = ei * alpha.powi(4);
        let root = (b * b - 4.0 * a * c).sqrt();
        expected.push(((-b - root) / (2.0 * a)).sqrt());
        expected.push(((-b + root) / (2.0 * a)).sqrt());
    }
    expected.sort_by(f64::total_cmp);
    let count = 16;
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, count).expect("modes");
    let cutoff = expected[expected
        .iter()
        .position(|&w| w == (kga / rho_i).sqrt())
        .unwrap_or(0)];
    assert!(
        modes.omegas_rad_s().iter().filter(|&&w| w > cutoff).count() >= 4,
        "the test must reach above the cut-off"
    );
    for (i, (w, e)) in modes.omegas_rad_s().iter().zip(&expected).enumerate() {
        assert_relative(&format!("mode {}", i + 1), *w, *e, 1e-10);
    }
}

/// The first two flexible βL of a uniform Euler beam for every pair of
/// supports, and its rigid-body modes at 0 (16 combinations). Tolerance 1e-9.
#[test]
fn uniform_euler_beam_for_all_sixteen_support_combinations() {
    use Support::*;
    // Frequency equations: CC and FF cos cosh = 1; CF cos cosh = −1;
    // CP and PF tan = tanh; CS and FS tan + tanh = 0; PP and SS sin = 0;
    // PS cos = 0.
    let cc = [4.730_040_744_862_704, 7.853_204_624_095_838];
    let cf = [1.875_104_068_711_961, 4.694_091_132_974_175];
    let cp = [3.926_602_312_047_919, 7.068_582_745_628_732];
    let cs = [2.365_020_372_431_352, 5.497_803_919_000_836];
    let pp = [PI, 2.0 * PI];
    let ps = [0.5 * PI, 1.5 * PI];
    let expected = |a: Support, b: Support| -> ([f64; 2], usize) {
        let pair = |x, y| (a == x && b == y) || (a == y && b == x);
        match () {
            _ if pair(Clamped, Clamped) => (cc, 0),
            _ if pair(Free, Free) => (cc, 2),
            _ if pair(Clamped, Free) => (cf, 0),
            _ if pair(Clamped, Pinned) => (cp, 0),
            _ if pair(Pinned, Free) => (cp, 1),
            _ if pair(Clamped, Sliding) => (cs, 0),
            _ if pair(Free, Sliding) => (cs, 1),
            _ if pair(Pinned, Pinned) => (pp, 0),
            _ if pair(Sliding, Sliding) => (pp, 1),
            _ => (ps, 0), // pinned–sliding
        }
    };
    let length_m = 2.5;
    for supports in all_supports() {
        let beam = uniform_beam(&[length_m], 0.0, 0.2, supports);
        let p = beam.segments[0].section();
        let (beta_l, rigid) = expected(supports.left, supports.right);
        let modes = ModeSet::compute(&beam, BeamTheory::Euler, rigid + 2).expect("modes");
        let name = format!("{}–{}", supports.left, supports.right);
        assert_eq!(
            modes.rigid_body_mode_count(),
            rigid,
            "{name}: rigid-body modes"
        );
        let omegas = modes.omegas_rad_s();
        assert!(
            omegas[..rigid].iter().all(|&w| w == 0.0),
            "{name}: rigid modes at 0"
        );
        for (k, &w) in omegas[rigid..].iter().enumerate() {
            let ours = (p.mass_per_length_kg_per_m * w * w / p.bending_stiffness_n_m2).powf(0.25)
                * length_m;
            assert_relative(
                &format!("{name}, flexible mode {}", k + 1),
                ours,
                beta_l[k],
                1e-9,
            );
        }
    }
}

/// docs/theory.md §2: ∫(μφᵢφⱼ + ρIψᵢψⱼ)dx = δᵢⱼ (Euler: ∫μφᵢφⱼ dx), on the stepped
/// Table 1 beam with every support combination, 12 modes each (rigid-body
/// modes included). Tolerance 1e-9.
#[test]
fn normalised_modes_are_mass_orthonormal_for_every_support_combination() {
    for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
        for supports in all_supports() {
            let mut beam = Beam::paper_table1();
            beam.supports = supports;
            let modes = ModeSet::compute(&beam, theory, 12).expect("modes");
            for i in 0..modes.len() {
                for j in 0..=i {
                    let product = modes.mass_product(i, j);
                    let expected = if i == j { 1.0 } else { 0.0 };
                    assert!(
                        (product - expected).abs() < 1e-9,
                        "{theory}, {}–{}: ⟨{i}, {j}⟩ = {product:e}",
                        supports.left,
                        supports.right
                    );
                }
            }
        }
    }
}

/// Each mode satisfies its supports: the two state components each end holds
/// at zero are zero (to 1e-9 of the mode's scale).
#[test]
fn mode_shapes_satisfy_the_boundary_conditions() {
    for supports in all_supports() {
        let mut beam = Beam::paper_table1();
        beam.supports = supports;
        let length_m = beam.length_m();
        let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
        for i in 0..modes.len() {
            let scale = |v: &stepbeam_core::modal::ModalValue| {
                [v.deflection, v.rotation, v.moment, v.shear]
            };
            let samples: Vec<[f64; 4]> = (0..=40)
                .map(|k| scale(&modes.value(i, length_m * k as f64 / 40.0)))
                .collect();
            let largest: Vec<f64> = (0..4)
                .map(|c| samples.iter().map(|s| s[c].abs()).fold(0.0, f64::max))
                .collect();
            for (support, x) in [(supports.left, 0.0), (supports.right, length_m)] {
                let state = scale(&modes.value(i, x));
                for c in support.zero_components() {
                    assert!(
                        state[c].abs() <= 1e-9 * largest[c].max(1e-300),
                        "{}–{}, mode {}: component {c} = {} at x = {x}",
                        supports.left,
                        supports.right,
                        i + 1,
                        state[c]
                    );
                }
            }
        }
    }
}

/// z is continuous across a step: cutting a uniform beam into unequal
/// segments changes nothing (frequencies to 1e-10, shapes to 1e-9).
#[test]
fn cutting_a_uniform_beam_into_segments_changes_nothing() {
    let supports = Supports::CANTILEVER;
    let whole = uniform_beam(&[4.0], 0.15, 0.3, supports);
    let cut = uniform_beam(&[0.7, 1.9, 0.4, 1.0], 0.15, 0.3, supports);
    for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
        let a = ModeSet::compute(&whole, theory, 10).expect("modes");
        let b = ModeSet::compute(&cut, theory, 10).expect("modes");
        for i in 0..10 {
            assert_relative("frequency", b.omegas_rad_s()[i], a.omegas_rad_s()[i], 1e-10);
            let tip = a.value(i, 4.0).deflection.abs();
            for k in 0..=16 {
                let x = 4.0 * k as f64 / 16.0;
                let (va, vb) = (a.value(i, x), b.value(i, x));
                assert!(
                    (va.deflection - vb.deflection).abs() < 1e-9 * tip,
                    "mode {i}, x = {x}"
                );
                assert!(
                    (va.moment - vb.moment).abs() < 1e-9 * a.value(i, 0.0).moment.abs().max(1.0)
                );
            }
        }
    }
}

/// docs/theory.md §2: slope and curvature come from the state, not by differencing.
/// They must still be the derivatives: a central difference of φ and φ′
/// agrees to 1e-6 inside each segment (the difference's own error).
#[test]
fn slope_and_curvature_from_the_state_are_the_derivatives_of_the_deflection() {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 6).expect("modes");
    let h = 1e-5;
    for i in 0..modes.len() {
        let scale_slope = (0..=40)
            .map(|k| modes.value(i, 0.1 * k as f64).slope.abs())
            .fold(0.0, f64::max);
        let scale_curv = (0..=40)
            .map(|k| modes.value(i, 0.1 * k as f64).curvature.abs())
            .fold(0.0, f64::max);
        for x in [0.3, 0.77, 1.5, 2.2, 3.25, 3.8] {
            let v = modes.value(i, x);
            let slope =
                (modes.value(i, x + h).deflection - modes.value(i, x - h).deflection) / (2.0 * h);
            let curvature = (modes.value(i, x + h).slope - modes.value(i, x - h).slope) / (2.0 * h);
            assert!(
                (v.slope - slope).abs() < 1e-6 * scale_slope,
                "mode {i}, x = {x}: slope"
            );
            assert!(
                (v.curvature - curvature).abs() < 1e-6 * scale_curv,
                "mode {i}, x = {x}: curvature"
            );
        }
    }
}

/// The Wittrick–Williams count agrees with the frequencies found: at points
/// between and around them it equals the number below.
#[test]
fn the_count_equals_the_number_of_frequencies_found_below() {
    for supports in all_supports() {
        let mut beam = Beam::paper_table1().scaled(1.0, 2.0);
        beam.supports = supports;
        let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 10).expect("modes");
        let omegas = modes.omegas_rad_s();
        let top = omegas[9] * 1.01;
        let disc = Discretization::new(&beam, BeamTheory::Timoshenko, top).expect("pieces");
        for k in 1..200 {
            let w = top * k as f64 / 200.0;
            let below = omegas.iter().filter(|&&f| f < w).count();
            let count = disc.count_below(w).expect("a regular point");
            assert_eq!(
                count, below,
                "{}–{} at ω = {w}",
                supports.left, supports.right
            );
        }
    }
}

/// The static carry written out (statics and the envelope use it at every
/// station) is the field matrix at ω = 0 applied: both theories, lengths
/// from a millimetre to a segment, to 1e-13 of the state's scale.
#[test]
fn the_static_carry_is_the_field_matrix_at_rest() {
    use nalgebra::Vector4;
    use stepbeam_core::field::FieldEquations;
    let beam = Beam::paper_table1();
    for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
        for segment in &beam.segments {
            let eq = FieldEquations::new(&segment.section(), theory);
            let z = Vector4::new(1e-3, -2e-4, 5e3, -7e4);
            for x in [1e-3, 0.1, 0.37, segment.length_m] {
                let by_matrix = eq.field_matrix(0.0, x) * z;
                let carried = eq.carry_static(x, &z);
                for c in 0..4 {
                    let scale = by_matrix[c].abs().max(z[c].abs());
                    assert!(
                        (carried[c] - by_matrix[c]).abs() <= 1e-13 * scale,
                        "{theory:?}, x = {x}: component {c} is {} by the carry, {} by the matrix",
                        carried[c],
                        by_matrix[c]
                    );
                }
            }
        }
    }
}

/// A mode's sign is a convention (the right end up, or where that is held,
/// the largest deflection among the joints up), and rounding must not pick
/// it: on symmetric beams, whose antinodes tie, the same beam with its
/// modulus changed by parts in 10¹³ (which moves every rounding) gives
/// every mode the same sign, for both theories, the shear modes that
/// hardly deflect included. Before ties were broken by position, and those
/// modes signed by their rotations, some modes of these beams came out
/// flipped.
#[test]
fn rounding_does_not_pick_a_mode_s_sign() {
    let pinned = Supports {
        left: Support::Pinned,
        right: Support::Pinned,
    };
    let simply_supported = uniform_beam(&[2.0, 2.0, 2.0, 2.0, 2.0], 0.1, 0.3, pinned);
    let two_spans = stepbeam_core::scenario::Draft::preset("two-span-girder")
        .and_then(|d| d.validate())
        .expect("the preset")
        .beam;
    for beam in [simply_supported, two_spans] {
        for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
            let reference = ModeSet::compute(&beam, theory, 30).expect("modes");
            let xs = reference.stations_m(400);
            for k in 1..=3 {
                let mut nudged = beam.clone();
                for s in &mut nudged.segments {
                    s.material.youngs_modulus_pa *= 1.0 + k as f64 * 1e-13;
                }
                let other = ModeSet::compute(&nudged, theory, 30).expect("modes");
                let length = beam.length_m();
                for i in 0..reference.len() {
                    // φ and Lψ together: a Timoshenko beam's shear modes
                    // hardly deflect, and their rotations carry the sign.
                    let agreement: f64 = xs
                        .iter()
                        .map(|&x| {
                            let (a, b) = (reference.value(i, x), other.value(i, x));
                            a.deflection * b.deflection + length * length * a.rotation * b.rotation
                        })
                        .sum();
                    assert!(
                        agreement > 0.0,
                        "{theory:?} mode {} flipped by E × (1 + {k}e-13)",
                        i + 1
                    );
                }
            }
        }
    }
}

/// However many modes are asked, the last is the beam's own: a uniform
/// pinned–pinned Euler beam's n-th frequency is (nπ/L)²√(EI/μ), so its
/// estimate lands the search's first trial on a natural frequency; from
/// there the 36 modes of a 1.45 µm beam once came out as modes 1–35 and
/// 37. Every count from 1 to 40, on it and on a beam of 2.5 m, against the
/// closed form (1e-9).
#[test]
fn the_last_mode_asked_is_the_beams_own_whatever_the_count() {
    let pinned = Supports {
        left: Support::Pinned,
        right: Support::Pinned,
    };
    for (length_m, inner_m, outer_m) in [
        (
            1.449_444_523_461_367_7e-6,
            3.640_630_963_733_246e-4,
            2.190_676_016_475_244e-3,
        ),
        (2.5, 0.1, 0.2),
    ] {
        let beam = uniform_beam(&[length_m], inner_m, outer_m, pinned);
        let p = beam.segments[0].section();
        let scale = (p.bending_stiffness_n_m2 / p.mass_per_length_kg_per_m).sqrt();
        for count in 1..=40 {
            let modes = ModeSet::compute(&beam, BeamTheory::Euler, count).expect("modes");
            let last = modes.omegas_rad_s()[count - 1];
            let exact = (count as f64 * PI / length_m).powi(2) * scale;
            assert!(
                ((last - exact) / exact).abs() < 1e-9,
                "L = {length_m} m, {count} modes: the last is {last}, mode {count} is {exact}"
            );
        }
    }
}
