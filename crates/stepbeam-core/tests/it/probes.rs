//! Results along the beam: the exact static solution against closed forms,
//! virtual work and the finite elements; Frýba's moving force against the
//! exact modal series; probes and the envelope against each other.

use std::f64::consts::PI;

use stepbeam_core::analysis::{Analysis, Method, Request};
use stepbeam_core::dynamics::{
    Envelope, Field, LoadModel, MovingLoad, PointFields, ProbeHistory, TransitSettings,
    default_probes, simulate, summarise,
};
use stepbeam_core::fem::{BandedCholesky, FemBeam, simulate as fem_simulate};
use stepbeam_core::modal::ModeSet;
use stepbeam_core::model::{Beam, BeamTheory, Material, Segment, Support, Supports};
use stepbeam_core::scenario::{Draft, Scenario};
use stepbeam_core::statics::{StandingLoad, StateSums, StaticBeam, StaticError};

use crate::support::{assert_relative, uniform_beam};

const PINNED: Supports = Supports {
    left: Support::Pinned,
    right: Support::Pinned,
};

/// A three-step simply supported girder, stiffest in the middle.
fn stepped_girder(supports: Supports) -> Beam {
    let segment = |length_m, outer_diameter_m| Segment {
        length_m,
        inner_diameter_m: 0.1,
        outer_diameter_m,
        section: stepbeam_core::model::Section::Tube,
        material: Material::PAPER_STEEL,
    };
    Beam {
        segments: vec![segment(3.0, 0.3), segment(4.0, 0.45), segment(3.0, 0.3)],
        supports,
        attachments: Vec::new(),
        intermediate_supports: Vec::new(),
    }
}

#[test]
fn static_deflection_matches_the_closed_forms() {
    // A centred force on a simply supported beam, PL³/48EI (+ PL/4kGA with
    // shear); a tip force on a cantilever, PL³/3EI (+ PL/kGA). The field
    // matrix at ω = 0 is exact, so only rounding separates them: 1e-10.
    let (force, length) = (1.0e3, 4.0);
    for theory in [BeamTheory::Euler, BeamTheory::Timoshenko] {
        let shear = |s: f64| {
            if theory == BeamTheory::Timoshenko {
                s
            } else {
                0.0
            }
        };
        let simply = uniform_beam(&[length], 0.1, 0.3, PINNED);
        let section = simply.segments[0].section();
        let (ei, kga) = (section.bending_stiffness_n_m2, section.shear_stiffness_n);
        let y = StaticBeam::new(&simply, theory)
            .deflection_m(force, 0.5 * length, 0.5 * length)
            .unwrap();
        let exact = force * length.powi(3) / (48.0 * ei) + shear(force * length / (4.0 * kga));
        assert_relative(&format!("{theory} PL³/48EI"), y, exact, 1e-10);

        let cantilever = uniform_beam(&[length], 0.1, 0.3, Supports::CANTILEVER);
        let y = StaticBeam::new(&cantilever, theory)
            .deflection_m(force, length, length)
            .unwrap();
        let exact = force * length.powi(3) / (3.0 * ei) + shear(force * length / kga);
        assert_relative(&format!("{theory} PL³/3EI"), y, exact, 1e-10);
    }
}

/// Simpson's rule on [a, b], split into `n` panels.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    (0..n)
        .map(|k| {
            let x = a + k as f64 * h;
            h / 6.0 * (f(x) + 4.0 * f(x + 0.5 * h) + f(x + h))
        })
        .sum()
}

#[test]
fn stepped_static_deflection_matches_virtual_work() {
    // A simply supported beam is statically determinate: the moment and shear
    // under a force P at a, and under a unit force at x, are known in closed
    // form, and y(x) = ∫ M m / EI + ∫ V v / kGA (the unit-load method). The
    // integrands are piecewise quadratic, and Simpson's rule on panels that
    // end at a, x and the steps integrates them exactly: 1e-10.
    let beam = stepped_girder(PINNED);
    let length = beam.length_m();
    let (force, a, x) = (2.0e4, 2.2, 6.5);
    // Moment and shear at ξ of a unit force at c, reactions (L−c)/L and c/L.
    let moment = |c: f64, xi: f64| {
        if xi <= c {
            (length - c) / length * xi
        } else {
            c / length * (length - xi)
        }
    };
    let shear = |c: f64, xi: f64| {
        if xi < c {
            (length - c) / length
        } else {
            -c / length
        }
    };
    for theory in [BeamTheory::Euler, BeamTheory::Timoshenko] {
        let mut cuts = beam.segment_boundaries_m();
        cuts.extend([a, x]);
        cuts.sort_by(f64::total_cmp);
        let section_at = |xi: f64| {
            let mut start = 0.0;
            for s in &beam.segments {
                if xi <= start + s.length_m {
                    return s.section();
                }
                start += s.length_m;
            }
            beam.segments[beam.segments.len() - 1].section()
        };
        let mut expected = 0.0;
        for pair in cuts.windows(2) {
            let mid = 0.5 * (pair[0] + pair[1]);
            let section = section_at(mid);
            expected += simpson(
                |xi| force * moment(a, xi) * moment(x, xi) / section.bending_stiffness_n_m2,
                pair[0],
                pair[1],
                4,
            );
            if theory == BeamTheory::Timoshenko {
                // V is constant on each panel: take it at the panel's middle.
                expected += (pair[1] - pair[0]) * force * shear(a, mid) * shear(x, mid)
                    / section.shear_stiffness_n;
            }
        }
        let y = StaticBeam::new(&beam, theory)
            .deflection_m(force, a, x)
            .unwrap();
        assert_relative(
            &format!("{theory} stepped, virtual work"),
            y,
            expected,
            1e-10,
        );
        // Maxwell's reciprocity: the deflection at x under a force at a is
        // the deflection at a under the force at x.
        let swapped = StaticBeam::new(&beam, theory)
            .deflection_m(force, x, a)
            .unwrap();
        assert_relative("reciprocity", swapped, y, 1e-10);
    }
}

#[test]
fn stepped_static_deflection_matches_the_finite_elements_when_indeterminate() {
    // Clamped–pinned: statically indeterminate. The interdependent
    // interpolation element is exact for a uniform Timoshenko beam under
    // nodal loads, so K u = f on a mesh with a node under the force gives the
    // exact deflections at the nodes: 1e-8 (the banded solve's rounding).
    let supports = Supports {
        left: Support::Clamped,
        right: Support::Pinned,
    };
    let beam = stepped_girder(supports);
    let model = FemBeam::with_elements(&beam, BeamTheory::Timoshenko, &[10, 10, 10]).unwrap();
    let (force, a) = (5.0e4, 3.0 + 1.2); // a node: 3 elements into segment 2
    let at_node = |x: f64, k: usize| {
        let e = &model.elements[model.element_at(x)];
        assert!((e.x_start_m - x).abs() < 1e-12, "x = {x} is not a node");
        e.dofs[k]
    };
    let mut f = vec![0.0; model.size];
    f[at_node(a, 0).unwrap()] = force;
    BandedCholesky::factor(&model.stiffness)
        .unwrap()
        .solve_in_place(&mut f);
    let statics = StaticBeam::new(&beam, BeamTheory::Timoshenko);
    for x in [0.9, 3.0, a, 7.0, 9.1] {
        let fem = f[at_node(x, 0).unwrap()];
        let exact = statics.deflection_m(force, a, x).unwrap();
        assert_relative(&format!("y({x}) by elements"), fem, exact, 1e-8);
    }
}

#[test]
fn the_static_line_added_field_by_field_is_the_states_along() {
    // add_states_along is states_along's arithmetic written over slices
    // (the envelope's path): the same expressions in the same order, so
    // the same values to the bit, with or without the rotation, wherever
    // the force stands (an end, a step, inside a segment, between stations).
    let stations: Vec<f64> = (0..=40).map(|k| 0.25 * k as f64).collect();
    let start = |k: usize| {
        (0..stations.len())
            .map(|j| (j * 7 + k) as f64 * 0.1)
            .collect::<Vec<_>>()
    };
    let clamped_pinned = Supports {
        left: Support::Clamped,
        right: Support::Pinned,
    };
    for supports in [PINNED, clamped_pinned] {
        let statics = StaticBeam::new(&stepped_girder(supports), BeamTheory::Timoshenko);
        for a in [0.0, 1.1, 3.0, 5.125, 7.0, 9.99, 10.0] {
            let line = statics.states_along(2.5e4, a, &stations).unwrap();
            for with_rotation in [true, false] {
                let mut fields = [start(0), start(1), start(2), start(3)];
                let [deflection, rotation, moment, shear] = &mut fields;
                let sums = StateSums {
                    deflection,
                    rotation: with_rotation.then_some(&mut rotation[..]),
                    moment,
                    shear,
                };
                statics.add_states_along(2.5e4, a, &stations, sums).unwrap();
                for (j, z) in line.iter().enumerate() {
                    for (field, component) in [(0, 0), (1, 1), (2, 2), (3, 3)] {
                        let expected = if component == 1 && !with_rotation {
                            start(field)[j]
                        } else {
                            start(field)[j] + z[component]
                        };
                        assert_eq!(
                            fields[field][j], expected,
                            "field {field} at x = {} with the force at {a}",
                            stations[j]
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn a_beam_free_to_move_has_no_static_deflection() {
    let free = uniform_beam(
        &[2.0],
        0.0,
        0.1,
        Supports {
            left: Support::Free,
            right: Support::Free,
        },
    );
    let result = StaticBeam::new(&free, BeamTheory::Timoshenko).deflection_m(1.0, 1.0, 1.0);
    assert!(
        matches!(result, Err(StaticError::NotHeld { .. })),
        "{result:?}"
    );
    let pinned_free = uniform_beam(
        &[2.0],
        0.0,
        0.1,
        Supports {
            left: Support::Pinned,
            right: Support::Free,
        },
    );
    assert!(
        StaticBeam::new(&pinned_free, BeamTheory::Euler)
            .deflection_m(1.0, 1.0, 2.0)
            .is_err()
    );
}

#[test]
fn the_static_envelope_is_the_refined_maximum_at_each_point() {
    // The sampled envelope (400 load positions) and the refined maximum of
    // one point's influence line agree to the sampling error, 1e-5.
    let beam = stepped_girder(PINNED);
    let statics = StaticBeam::new(&beam, BeamTheory::Timoshenko);
    let xs = [1.0, 3.0, 5.0, 7.0, 9.0];
    let envelope = statics
        .deflection_envelope_m(1e4, &xs, 0.0, 10.0, 400)
        .unwrap();
    for (x, e) in xs.iter().zip(&envelope) {
        let (refined, _) = statics
            .max_deflection_over_path(
                &StandingLoad {
                    forces: &[(0.0, 1e4)],
                    patch_m: None,
                },
                *x,
                0.0,
                10.0,
            )
            .unwrap();
        assert_relative(&format!("static envelope at {x}"), *e, refined, 1e-5);
    }
    // The girder is symmetric, and so is its envelope.
    assert_relative("symmetry 1 m / 9 m", envelope[0], envelope[4], 1e-9);
    assert_relative("symmetry 3 m / 7 m", envelope[1], envelope[3], 1e-9);
}

/// Frýba's exact solution for a constant force crossing a simply supported
/// Euler beam, undamped: the midspan deflection over the static PL³/48EI,
/// as a function of τ = ωt = πct/L ∈ [0, π]; α = c/c_cr (Frýba 1999, §1.3).
fn fryba_midspan_ratio(alpha: f64, tau: f64) -> f64 {
    let mut sum = 0.0;
    for j in (1..400).step_by(2) {
        let j = j as f64;
        let sign = if (j as i64 / 2) % 2 == 0 { 1.0 } else { -1.0 }; // sin(jπ/2)
        sum += sign / (j * j * (j * j - alpha * alpha))
            * ((j * tau).sin() - alpha / j * (j * j * tau / alpha).sin());
    }
    // v₀ = 2PL³/(π⁴EI) over PL³/48EI.
    96.0 / PI.powi(4) * sum
}

/// The largest value of the series over the passage: dense samples, then a
/// golden-section refinement around the best.
fn fryba_amplification(alpha: f64) -> f64 {
    let n = 4000;
    let (mut best, mut at) = (0.0, 0);
    for k in 0..=n {
        let v = fryba_midspan_ratio(alpha, PI * k as f64 / n as f64);
        if v > best {
            (best, at) = (v, k);
        }
    }
    let (mut lo, mut hi) = (
        PI * (at.max(1) - 1) as f64 / n as f64,
        PI * (at + 1).min(n) as f64 / n as f64,
    );
    let phi = 0.5 * (5.0_f64.sqrt() - 1.0);
    for _ in 0..60 {
        let (c, d) = (hi - phi * (hi - lo), lo + phi * (hi - lo));
        if fryba_midspan_ratio(alpha, c) > fryba_midspan_ratio(alpha, d) {
            hi = d;
        } else {
            lo = c;
        }
    }
    best.max(fryba_midspan_ratio(alpha, 0.5 * (lo + hi)))
}

#[test]
fn fryba_moving_force_amplification_at_midspan() {
    // Frýba's problem: a constant force (the gravity-only load) crossing a
    // uniform simply supported Euler beam. The midspan amplification against
    // the exact modal series, and that against Frýba's printed values
    // (α = 0.5: 1.705; α = 0.6: 1.731), to the printed digit: 1e-3. The
    // program, 20 modes and 2000 steps per period of mode 1, is within 2e-4
    // of the series.
    let beam = uniform_beam(&[10.0], 0.0, 0.3, PINNED);
    let modes = ModeSet::compute(&beam, BeamTheory::Euler, 20).unwrap();
    let omega_1 = modes.omegas_rad_s()[0];
    let critical_speed = omega_1 * beam.length_m() / PI;
    let statics = StaticBeam::new(&beam, BeamTheory::Euler);
    let probe = default_probes(beam.supports, beam.length_m());
    assert_eq!(
        probe,
        vec![5.0],
        "the default probe of a beam held at both ends is midspan"
    );
    for (alpha, printed) in [(0.5, 1.705), (0.6, 1.731)] {
        let series = fryba_amplification(alpha);
        assert!(
            (series - printed).abs() < 1e-3,
            "series {series} vs Frýba's {printed}"
        );
        let mut load = MovingLoad::paper();
        load.model = LoadModel::GravityOnly;
        load.motion.speed_m_per_s = alpha * critical_speed;
        let settings = TransitSettings {
            time_step_s: 2.0 * PI / omega_1 / 2000.0,
            ..TransitSettings::default()
        };
        let result = simulate(&modes, &load, &settings).unwrap();
        let history = ProbeHistory::of(&result, &modes, probe[0]);
        let summary = &summarise(&result, &[history], &statics)[0];
        let daf = summary.dynamic_amplification.unwrap();
        assert!(
            (daf - series).abs() < 2e-4,
            "α = {alpha}: program {daf} vs series {series}"
        );
        assert!(
            (daf - printed).abs() < 1e-3,
            "α = {alpha}: program {daf} vs Frýba's {printed}"
        );
        // The static maximum at midspan is PL³/48EI, the force at midspan.
        let ei = beam.segments[0].section().bending_stiffness_n_m2;
        let p = load.mass_kg * load.gravity_m_per_s2;
        assert_relative(
            "static max",
            summary.static_max_deflection_m.unwrap(),
            p * 1e3 / (48.0 * ei),
            1e-9,
        );
    }
}

#[test]
fn a_slow_load_gives_the_static_fields_at_every_probe() {
    // At α = 0.01 the response is quasi-static: with the load at a, the
    // deflection, rotation, moment and shear at x are the static ones from
    // the field matrices, to the small dynamic part (under 0.3 %): 5e-3.
    // The modal fields (mode-acceleration recovery) and the elements' agree
    // with each other closer, 5e-4. A plain modal sum of 30 modes would be
    // 12 % off in the shear here; this pins the recovery and the sign
    // conventions of M and Q in the modes and the elements alike.
    let beam = stepped_girder(PINNED);
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 30).unwrap();
    let omega_1 = modes.omegas_rad_s()[0];
    let mut load = MovingLoad::paper();
    load.model = LoadModel::GravityOnly;
    load.mass_kg = 1000.0;
    load.motion.speed_m_per_s = 0.01 * omega_1 * beam.length_m() / PI;
    let settings = TransitSettings {
        time_step_s: 2.0 * PI / omega_1 / 20.0,
        damping_ratio: 0.05,
        ..TransitSettings::default()
    };
    let statics = StaticBeam::new(&beam, BeamTheory::Timoshenko);
    let force = load.mass_kg * load.gravity_m_per_s2;
    let fem = FemBeam::new(&beam, BeamTheory::Timoshenko, 40).unwrap();
    let modal_result = simulate(&modes, &load, &settings).unwrap();
    let fem_result = fem_simulate(&fem, &load, &settings).unwrap();
    let x = 6.0;
    let modal = ProbeHistory::of(&modal_result, &modes, x);
    let elements = ProbeHistory::of(&fem_result, &fem, x);
    // The step at which the load has reached a (the grids differ: the
    // elements' lands on their nodes).
    let step_at = |result: &stepbeam_core::dynamics::TransitResult, a: f64| {
        result
            .times_s
            .iter()
            .position(|&t| load.motion.position_m(t) >= a - 1e-9)
            .unwrap()
    };
    // The load at 2.5 m (left of x) and at 8.5 m (right of it): grid points
    // of both models.
    for a in [2.5, 8.5] {
        let (k, j) = (step_at(&modal_result, a), step_at(&fem_result, a));
        let static_at = |result: &stepbeam_core::dynamics::TransitResult, step: usize| {
            let s = load.motion.position_m(result.times_s[step]);
            statics.state_at(force, s, x).unwrap()
        };
        let (zk, zj) = (static_at(&modal_result, k), static_at(&fem_result, j));
        let fields = [
            ("y", &modal.deflection_m, &elements.deflection_m, 0),
            ("θ", &modal.rotation_rad, &elements.rotation_rad, 1),
            ("M", &modal.moment_n_m, &elements.moment_n_m, 2),
            ("Q", &modal.shear_n, &elements.shear_n, 3),
        ];
        for (field, by_modes, by_elements, c) in fields {
            let what = |s: &str| format!("{field} {s}, load at {a} m");
            assert_relative(&what("by modes vs static"), by_modes[k], zk[c], 5e-3);
            assert_relative(&what("by elements vs static"), by_elements[j], zj[c], 5e-3);
            // Each over the static value at its own load position.
            let (rm, re) = (by_modes[k] / zk[c], by_elements[j] / zj[c]);
            assert!(
                (rm - re).abs() < 5e-4,
                "{}: {rm} vs {re}",
                what("modes vs elements")
            );
        }
        // What the recovery adds: the plain modal sum of the shear is far off.
        let plain: f64 = modes
            .weights_at(x)
            .iter()
            .map(|w| w.shear * modal_result.coordinates(k)[w.coordinate])
            .sum();
        let error = (plain / zk[3] - 1.0).abs();
        assert!(
            error > 0.01,
            "plain modal shear {plain} vs {}: {error:.2e}",
            zk[3]
        );
    }
}

#[test]
fn the_envelope_is_the_largest_of_the_histories() {
    // At each of its points the envelope is the maximum over the record of
    // that point's history; its overall maximum bounds every probe's peak;
    // with free vibration after the exit it can only grow.
    let beam = stepped_girder(PINNED);
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 10).unwrap();
    let mut load = MovingLoad::paper();
    load.mass_kg = 2000.0;
    load.motion.speed_m_per_s = 60.0;
    let transit = TransitSettings::default();
    let result = simulate(&modes, &load, &transit).unwrap();
    let envelope = Envelope::of(&result, &modes, 40);
    // 41 stations, the two steps (which fall on stations here), and a
    // point a hair to the left of each step (its left side).
    assert_eq!(envelope.points.len(), 43);
    for p in envelope.points.iter().step_by(7) {
        let h = ProbeHistory::of(&result, &modes, p.x_m);
        let highest = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let lowest = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
        // The same recovery, for one point or many, and the signed extremes
        // of each field its history has: equal to rounding.
        for (field, history, extremes) in [
            ("deflection", &h.deflection_m, p.deflection_m),
            ("moment", &h.moment_n_m, p.moment_n_m),
            ("shear", &h.shear_n, p.shear_n),
        ] {
            let scale = history.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            // A held point's deflection is rounding (the pinned ends'):
            // nothing to compare there.
            let beam_scale = envelope
                .points
                .iter()
                .map(|q| match field {
                    "deflection" => q.deflection_m.largest_abs(),
                    "moment" => q.moment_n_m.largest_abs(),
                    _ => q.shear_n.largest_abs(),
                })
                .fold(0.0_f64, f64::max);
            if scale <= 1e-9 * beam_scale {
                continue;
            }
            let what = format!("{field} envelope at {}", p.x_m);
            assert!(
                (extremes.max - highest(history)).abs() <= 1e-12 * scale,
                "{what}: max {} against {}",
                extremes.max,
                highest(history)
            );
            assert!(
                (extremes.min - lowest(history)).abs() <= 1e-12 * scale,
                "{what}: min {} against {}",
                extremes.min,
                lowest(history)
            );
            // And when: the history has that value at that time.
            let at = result
                .times_s
                .iter()
                .position(|t| *t == extremes.max_time_s)
                .unwrap();
            assert!(
                (history[at] - extremes.max).abs() <= 1e-12 * scale,
                "{what}: when"
            );
        }
    }
    let top = envelope.largest(Field::Deflection).unwrap();
    for x in [2.0, 5.0, 7.3] {
        let (peak, _) = ProbeHistory::of(&result, &modes, x).peak();
        assert!(
            peak <= top.deflection_m.largest_abs(),
            "probe {x}: {peak} above the envelope"
        );
    }
    // Under a load crossing the span the shear changes sign at a point as
    // the load passes it: the envelope has both signs, and the largest
    // positive and negative shear come near the two supports.
    let mid = envelope
        .points
        .iter()
        .find(|p| (p.x_m - 5.0).abs() < 1e-9)
        .unwrap();
    assert!(
        mid.shear_n.max > 0.0 && mid.shear_n.min < 0.0,
        "{:?}",
        mid.shear_n
    );
    // A symmetric girder deflects most near midspan, and is held at the ends.
    assert!(
        (top.x_m - 5.0).abs() < 1.5,
        "largest deflection at {}",
        top.x_m
    );
    assert_eq!(envelope.points[0].deflection_m.largest_abs(), 0.0);
    let longer = TransitSettings {
        free_vibration_s: 0.2,
        ..transit
    };
    let with_free = Envelope::of(&simulate(&modes, &load, &longer).unwrap(), &modes, 40);
    for (a, b) in envelope.points.iter().zip(&with_free.points) {
        assert!(b.deflection_m.largest_abs() >= a.deflection_m.largest_abs());
        assert!(b.shear_n.max >= a.shear_n.max && b.shear_n.min <= a.shear_n.min);
    }
}

#[test]
fn finite_elements_and_modes_agree_on_the_midspan_amplification() {
    // The same heavy inertial load on the stepped girder by the modal model
    // and by direct integration on 20 elements per segment: the midspan
    // amplification to 1 %, on the centreline (the paper's point mass has
    // no limit in either).
    let beam = stepped_girder(PINNED);
    let scenario = Scenario {
        beam,
        load: MovingLoad {
            mass_kg: 5000.0,
            kinematics: stepbeam_core::dynamics::Kinematics::Centreline,
            ..MovingLoad::paper()
        },
        ..Scenario::default()
    };
    let mut scenario = scenario;
    scenario.load.motion.speed_m_per_s = 50.0;
    scenario.solver.mode_count = 16;
    scenario.solver.transit.time_step_s = 5e-5;
    let amplification = |method| {
        let request = Request {
            method,
            ..Request::of(&scenario)
        };
        let analysis = Analysis::run(&scenario, &request).unwrap();
        let probe = &analysis.probes[0];
        assert_eq!(probe.x_m, 5.0);
        probe
            .summary(LoadModel::Inertial)
            .dynamic_amplification
            .unwrap()
    };
    let modal = amplification(Method::TransferMatrix(BeamTheory::Timoshenko));
    let fem = amplification(Method::FiniteElements {
        elements_per_segment: 20,
    });
    assert_relative("amplification, elements vs modes", fem, modal, 1e-2);
    assert!(modal > 1.0, "a load at 50 m/s amplifies: {modal}");
}

#[test]
fn scenario_probes_are_read_checked_and_saved() {
    let text = |probes: &str| format!("{probes}\n{}", stepbeam_core::scenario::PRESETS[0].toml);
    let draft = Draft::from_toml(&text("probes = [1.5, 4]"), "s.toml").unwrap();
    let scenario = draft.validate().unwrap();
    assert_eq!(scenario.probes_m, vec![1.5, 4.0]);
    assert_eq!(scenario.probe_positions_m(), vec![1.5, 4.0]);
    let again = Draft::from_toml(&scenario.to_toml().unwrap(), "saved")
        .unwrap()
        .validate()
        .unwrap();
    assert_eq!(again, scenario);

    // Off the beam, located to its line and column.
    let error = Draft::from_toml(&text("probes = [1.5, 4.5]"), "s.toml")
        .unwrap()
        .validate()
        .unwrap_err()
        .to_string();
    assert_eq!(
        error,
        "s.toml:1:16: probes.2 = 4.5: must lie on the beam, from 0 to L = 4 m"
    );

    // Below a table the key lands in it: the message says where it goes.
    let misplaced = format!(
        "{}\nprobes = [1.0]\n",
        stepbeam_core::scenario::PRESETS[0].toml
    );
    let error = Draft::from_toml(&misplaced, "s.toml")
        .unwrap_err()
        .to_string();
    assert!(error.contains("top-level key"), "{error}");

    // None given: the muzzle of a cantilever.
    assert_eq!(Scenario::default().probe_positions_m(), vec![4.0]);
}
