//! Forced vibration: Newmark against exact solutions, the moving-load
//! matrices against a dense solve, convergence, and the paper's statements.

use nalgebra::{DMatrix, DVector};
use stepbeam_core::dynamics::{
    Kinematics, LoadComparison, LoadModel, ModalBasis, MovingLoad, MovingMass, Newmark,
    NewmarkParameters, NewmarkState, SecondOrderSystem, StepConstants, TransitResult,
    TransitSettings, simulate,
};
use stepbeam_core::modal::{ModalValue, ModeSet};
use stepbeam_core::model::{Beam, BeamTheory, Support, Supports};

use crate::support::{assert_relative, uniform_beam};

/// q̈ + ω²q = f: one mode under a constant force.
struct OneMode {
    omega: f64,
    force: f64,
}

impl SecondOrderSystem for OneMode {
    fn dimension(&self) -> usize {
        1
    }
    fn acceleration(&mut self, _t: f64, q: &[f64], _v: &[f64], a: &mut [f64]) {
        a[0] = self.force - self.omega * self.omega * q[0];
    }
    fn solve_effective(
        &mut self,
        _t: f64,
        c_m: f64,
        _c_c: f64,
        w_m: &[f64],
        _w_c: &[f64],
        x: &mut [f64],
    ) {
        x[0] = (self.force + w_m[0]) / (self.omega * self.omega + c_m);
    }
}

fn one_mode_history(dt: f64, steps: usize) -> Vec<f64> {
    let mut system = OneMode {
        omega: 2.0 * std::f64::consts::PI,
        force: 3.0,
    };
    let mut state = NewmarkState::at_rest(&mut system, 0.0);
    let mut newmark = Newmark::new(NewmarkParameters::default(), 1);
    let mut q = vec![0.0];
    for k in 1..=steps {
        newmark.step(&mut system, &mut state, k as f64 * dt);
        q.push(state.q[0]);
    }
    q
}

/// The average-acceleration rule maps (q − f/ω², q̇/ω) by an exact rotation
/// of angle ω̃Δt, tan(ω̃Δt/2) = ωΔt/2, so from rest q_n = f/ω²(1 − cos nω̃Δt)
/// exactly: to 1e-11 of f/ω² over 400 steps (rounding accumulates).
#[test]
fn newmark_reproduces_its_exact_discrete_solution_for_one_mode() {
    let (omega, force, dt) = (2.0 * std::f64::consts::PI, 3.0, 0.01);
    let omega_tilde = 2.0 * (omega * dt / 2.0).atan() / dt;
    let q = one_mode_history(dt, 400);
    for (n, qn) in q.iter().enumerate() {
        let exact = force / (omega * omega) * (1.0 - (omega_tilde * n as f64 * dt).cos());
        assert!(
            (qn - exact).abs() < 1e-11 * force / (omega * omega),
            "step {n}: {qn} vs {exact}"
        );
    }
}

/// Against the continuous solution f/ω²(1 − cos ωt) at t = 2.3 s: the error
/// falls as Δt² (ratio 4 ± 0.1 per halving); at Δt = T/200 it is the
/// expected phase error (ωΔt)²ωt/12 ≈ 1.2e-3 rad of the static deflection,
/// below 1.5e-3 of it.
#[test]
fn newmark_converges_to_the_continuous_solution_at_second_order() {
    let (omega, force, t_end) = (2.0 * std::f64::consts::PI, 3.0, 2.3);
    let exact = force / (omega * omega) * (1.0 - (omega * t_end).cos());
    let error = |steps: usize| (one_mode_history(t_end / steps as f64, steps)[steps] - exact).abs();
    let errors: Vec<f64> = [230, 460, 920, 1840].iter().map(|&n| error(n)).collect();
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(
            (ratio - 4.0).abs() < 0.1,
            "error ratio {ratio} (errors {errors:?})"
        );
    }
    assert!(
        errors[1] < 1.5e-3 * force / (omega * omega),
        "Δt = T/200: error {}",
        errors[1]
    );
}

/// The effective solve (Sherman–Morrison on diagonal + rank one) and the
/// initial acceleration against a dense LU of the docs/theory.md §3 matrices built
/// term by term, for both kinematics, with damping, while the load
/// accelerates: to 1e-11.
#[test]
fn moving_load_solve_equals_a_dense_solve_of_the_spec_matrices() {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    let n = modes.len();
    let omegas = modes.omegas_rad_s();
    let zeta = 0.02;
    for kinematics in [Kinematics::Paper, Kinematics::Centreline] {
        let mut load = MovingLoad::paper();
        load.mass_kg = 80.0;
        load.kinematics = kinematics;
        load.motion.acceleration_m_per_s2 = 1500.0;
        let t = 0.021;
        let mut system = MovingMass::new(ModalBasis::new(&modes, zeta), load.clone());

        let s = load.motion.position_m(t);
        let mut values = vec![ModalValue::default(); n];
        modes.values_at(s, &mut values);
        let phi = DVector::from_iterator(n, values.iter().map(|v| v.deflection));
        let psi = DVector::from_iterator(
            n,
            values.iter().map(|v| match kinematics {
                Kinematics::Paper => v.rotation,
                Kinematics::Centreline => v.slope,
            }),
        );
        let curvature = DVector::from_iterator(n, values.iter().map(|v| v.curvature));
        let (m, speed, accel, g) = (load.mass_kg, load.motion.speed_at_m_per_s(t), 1500.0, 9.81);
        let mass = DMatrix::identity(n, n) + &phi * phi.transpose() * m;
        let damping = DMatrix::from_diagonal(&DVector::from_iterator(
            n,
            omegas.iter().map(|w| 2.0 * zeta * w),
        )) + &phi * psi.transpose() * (2.0 * m * speed);
        let stiffness =
            DMatrix::from_diagonal(&DVector::from_iterator(n, omegas.iter().map(|w| w * w)))
                + &phi * curvature.transpose() * (m * speed * speed)
                + &phi * psi.transpose() * (m * accel);
        let force = &phi * (m * g);

        let (c_m, c_c) = (1.0 / (0.25 * 2e-4 * 2e-4), 0.5 / (0.25 * 2e-4));
        let w_m = DVector::from_fn(n, |i, _| (i as f64 * 0.7).sin() * 1e-3);
        let w_c = DVector::from_fn(n, |i, _| (i as f64 * 1.3).cos() * 1e-2);
        let effective = &stiffness + &mass * c_m + &damping * c_c;
        let rhs = &force + &mass * &w_m + &damping * &w_c;
        let dense = effective.clone().lu().solve(&rhs).expect("regular");
        let mut ours = vec![0.0; n];
        system.solve_effective(t, c_m, c_c, w_m.as_slice(), w_c.as_slice(), &mut ours);
        for i in 0..n {
            assert!(
                (ours[i] - dense[i]).abs() <= 1e-11 * dense.amax(),
                "{kinematics:?}, x[{i}]"
            );
        }

        let q = DVector::from_fn(n, |i, _| 1e-6 / (1.0 + i as f64));
        let v = DVector::from_fn(n, |i, _| 1e-4 * (i as f64).cos());
        let dense_a = mass
            .clone()
            .lu()
            .solve(&(&force - &damping * &v - &stiffness * &q))
            .expect("regular");
        let mut a = vec![0.0; n];
        system.acceleration(t, q.as_slice(), v.as_slice(), &mut a);
        for i in 0..n {
            assert!(
                (a[i] - dense_a[i]).abs() <= 1e-11 * dense_a.amax(),
                "{kinematics:?}, a[{i}]"
            );
        }

        // The whole step in one pass: Newmark's predictor, the dense solve
        // and the corrector written out.
        let step = StepConstants::new(NewmarkParameters::default(), 2e-4);
        let a_old = DVector::from_vec(a.clone());
        let w_m = &q * step.a0 + &v * step.a2 + &a_old * step.a3;
        let w_c = &q * step.a1 + &v * step.a4 + &a_old * step.a5;
        let rhs = &force + &mass * &w_m + &damping * &w_c;
        let q_next = effective.lu().solve(&rhs).expect("regular");
        let a_next = (&q_next - &q) * step.a0 - &v * step.a2 - &a_old * step.a3;
        let v_next = &v + &a_old * step.old_share + &a_next * step.new_share;
        let (mut qs, mut vs, mut as_) = (q.as_slice().to_vec(), v.as_slice().to_vec(), a.clone());
        assert!(system.step_in_one_pass(t, &step, (&mut qs, &mut vs, &mut as_)));
        for (ours, dense, name) in [
            (&qs, &q_next, "q"),
            (&vs, &v_next, "q̇"),
            (&as_, &a_next, "q̈"),
        ] {
            for i in 0..n {
                assert!(
                    (ours[i] - dense[i]).abs() <= 1e-11 * dense.amax(),
                    "{kinematics:?}, one-pass step, {name}[{i}]"
                );
            }
        }

        // What the transit reads after a step, in one call, against the
        // calls one by one: the same sums (the energy summed in another
        // order).
        let mut forces = [0.0];
        let (load_norm, step_energy) = system.after_step(t, (&qs, &vs, &as_), &mut forces);
        let mut one_by_one = [0.0];
        system.load_forces_n(t, &qs, &vs, &as_, &mut one_by_one);
        assert_eq!(forces, one_by_one, "{kinematics:?}, the force");
        assert_eq!(load_norm, system.load_vector_norm(t), "{kinematics:?}");
        let energy = system.energy(&qs, &vs);
        assert!(
            (step_energy - energy).abs() <= 1e-14 * energy,
            "{kinematics:?}: energy {step_energy} against {energy}"
        );
        assert!(
            forces[0] != m * g,
            "{kinematics:?}: the inertia terms left out"
        );
    }
}

fn paper_transit(mass_kg: f64, speed: f64, acceleration: f64, modes: usize) -> LoadComparison {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, modes).expect("modes");
    let mut load = MovingLoad::paper();
    load.mass_kg = mass_kg;
    load.motion.speed_m_per_s = speed;
    load.motion.acceleration_m_per_s2 = acceleration;
    LoadComparison::run(&modes, &load, &TransitSettings::default()).expect("transit")
}

fn lambda(c: &LoadComparison) -> f64 {
    c.inertia_coefficient_percent().expect("a free muzzle")
}

/// The paper (§3.3): λ_I exceeds 5 % for 50 kg at 120 m/s, and stays below
/// 2 % for 10 and 20 kg at 100 m/s (8 modes, the paper's Δt).
#[test]
fn paper_statements_on_the_inertia_coefficient_hold() {
    let heavy = lambda(&paper_transit(50.0, 120.0, 0.0, 8));
    assert!(heavy > 5.0, "50 kg at 120 m/s: λ_I = {heavy:.3} %");
    for mass in [10.0, 20.0] {
        let light = lambda(&paper_transit(mass, 100.0, 0.0, 8));
        assert!(light < 2.0, "{mass} kg at 100 m/s: λ_I = {light:.3} %");
    }
}

/// An independent computation (6 modes, paper kinematics, 10 kg,
/// v₀ = 100 m/s): λ_I = 0.70 % at 0 and 1.63 % at 2000 m/s² (to the printed
/// 0.005 %); the exit response up 0.8 % at 500 m/s² and down 6 % at
/// 2000 m/s². Those two are the gravity-only response's (+0.79 %, −5.7 %;
/// tolerance ±0.05 and ±0.5 points); the inertial one moves +0.46 % and
/// −6.6 %, the same shape.
#[test]
fn spec_reference_figures_for_the_acceleration_study() {
    let base = paper_transit(10.0, 100.0, 0.0, 6);
    let mid = paper_transit(10.0, 100.0, 500.0, 6);
    let high = paper_transit(10.0, 100.0, 2000.0, 6);
    assert!(
        (lambda(&base) - 0.70).abs() <= 0.005,
        "λ_I at 0: {:.4} %",
        lambda(&base)
    );
    assert!(
        (lambda(&high) - 1.63).abs() <= 0.005,
        "λ_I at 2000: {:.4} %",
        lambda(&high)
    );
    let change = |c: &LoadComparison, model: LoadModel| {
        (c.of(model).exit().deflection_m / base.of(model).exit().deflection_m - 1.0) * 100.0
    };
    let (g_mid, g_high) = (
        change(&mid, LoadModel::GravityOnly),
        change(&high, LoadModel::GravityOnly),
    );
    assert!(
        (g_mid - 0.8).abs() <= 0.05,
        "gravity-only, 500 m/s²: {g_mid:+.3} %"
    );
    assert!(
        (g_high + 6.0).abs() <= 0.5,
        "gravity-only, 2000 m/s²: {g_high:+.3} %"
    );
    let (i_mid, i_high) = (
        change(&mid, LoadModel::Inertial),
        change(&high, LoadModel::Inertial),
    );
    assert!(
        (i_mid - 0.46).abs() <= 0.05 && (i_high + 6.6).abs() <= 0.1,
        "inertial: {i_mid:+.3} %, {i_high:+.3} %"
    );
}

/// The inertial response stays below the gravity-only one (paper §3.2.1),
/// here for 5, 50 and 500 kg.
#[test]
fn inertial_exit_response_is_below_the_gravity_only_one() {
    for mass in [5.0, 50.0, 500.0] {
        let c = paper_transit(mass, 100.0, 0.0, 8);
        let (i, g) = (
            c.inertial.exit().deflection_m,
            c.gravity_only.exit().deflection_m,
        );
        assert!(
            0.0 < i && i < g,
            "{mass} kg: inertial {i:e} m, gravity-only {g:e} m"
        );
    }
}

fn exit_with(theory: BeamTheory, modes: usize, time_step_s: f64) -> f64 {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, theory, modes).expect("modes");
    let settings = TransitSettings {
        time_step_s,
        ..TransitSettings::default()
    };
    simulate(&modes, &MovingLoad::paper(), &settings)
        .expect("transit")
        .exit()
        .deflection_m
}

/// Convergence in the number of modes (10 kg, 100 m/s, Δt = 2e-5 s so that
/// time integration error stays below the differences).
/// Euler converges fast: 8 modes within 0.05 % and 16 within 0.005 % of 48.
/// Timoshenko converges slowly, as 1/n: at exit the load stands on the
/// muzzle, and the shear deflection under a point load (PL/kGA) is carried
/// by modes whose φᵢ(L)²/ωᵢ² falls only as 1/i². Its exit deflection rises
/// monotonically with n, each doubling of n adds half the previous increment
/// (the 1/n tail: ratio 1.6 to 2.6), and 8 modes are within 0.3 % of 60.
#[test]
fn exit_response_converges_in_the_number_of_modes() {
    let dt = 2e-5;
    let euler: Vec<f64> = [4, 8, 16, 48]
        .iter()
        .map(|&n| exit_with(BeamTheory::Euler, n, dt))
        .collect();
    let reference = euler[3];
    let error = |y: f64| ((y - reference) / reference).abs();
    assert!(
        error(euler[1]) < 5e-4 && error(euler[2]) < 5e-5,
        "Euler: {euler:?}"
    );
    assert!(
        error(euler[0]) > error(euler[1]) && error(euler[1]) > error(euler[2]),
        "Euler: {euler:?}"
    );

    let counts = [2, 4, 8, 16, 32, 60];
    let timoshenko: Vec<f64> = counts
        .iter()
        .map(|&n| exit_with(BeamTheory::Timoshenko, n, dt))
        .collect();
    assert!(
        timoshenko.windows(2).all(|w| w[0] < w[1]),
        "monotone: {timoshenko:?}"
    );
    let reference = timoshenko[5];
    let error = |y: f64| ((y - reference) / reference).abs();
    assert!(
        error(timoshenko[2]) < 3e-3,
        "8 modes: {:.2e}",
        error(timoshenko[2])
    );
    // y(8) → y(16) → y(32): increments in the ratio 2 of a 1/n tail.
    let ratio = (timoshenko[3] - timoshenko[2]) / (timoshenko[4] - timoshenko[3]);
    assert!(
        (1.6..=2.6).contains(&ratio),
        "increment ratio {ratio}: {timoshenko:?}"
    );
}

/// Convergence in Δt. With 4 modes (ω₄Δt ≤ 0.15 over the range) the
/// successive differences shrink by 4 per halving, second order (ratio 3.3 to
/// 4.4). With 8 modes the highest one's phase error at exit,
/// (ωΔt)²ωt/12, is still 38 rad at Δt = 1e-4, so the sum is not yet in its
/// asymptotic range; the paper's Δt = 2e-4 s is nevertheless within 0.02 %
/// of Δt = 3.125e-6 s.
#[test]
fn exit_response_converges_in_the_time_step_at_second_order() {
    let steps = [5e-5, 2.5e-5, 1.25e-5, 6.25e-6, 3.125e-6];
    let y: Vec<f64> = steps
        .iter()
        .map(|&dt| exit_with(BeamTheory::Timoshenko, 4, dt))
        .collect();
    let differences: Vec<f64> = y.windows(2).map(|w| (w[0] - w[1]).abs()).collect();
    for pair in differences.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(
            (3.3..=4.4).contains(&ratio),
            "ratio {ratio} ({differences:?})"
        );
    }
    let paper = exit_with(BeamTheory::Timoshenko, 8, 2e-4);
    let fine = exit_with(BeamTheory::Timoshenko, 8, 3.125e-6);
    assert_relative("Δt = 2e-4 against 3.125e-6", paper, fine, 2e-4);
}

/// With the inertial load the equations jump where the load crosses a step
/// (φ″ jumps with EI): the grid lands on each crossing, so a load that
/// accelerates (crossings off the grid) converges at second order too
/// (ratio ≥ 3 per halving, 8 modes, centreline kinematics).
#[test]
fn crossing_a_step_does_not_cost_an_order_of_accuracy() {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    let mut load = MovingLoad::paper();
    load.mass_kg = 50.0;
    load.motion.acceleration_m_per_s2 = 1300.0;
    load.kinematics = Kinematics::Centreline;
    let y: Vec<f64> = [5e-5, 2.5e-5, 1.25e-5, 6.25e-6]
        .iter()
        .map(|&time_step_s| {
            let settings = TransitSettings {
                time_step_s,
                ..TransitSettings::default()
            };
            simulate(&modes, &load, &settings)
                .expect("transit")
                .exit()
                .deflection_m
        })
        .collect();
    let differences: Vec<f64> = y.windows(2).map(|w| (w[0] - w[1]).abs()).collect();
    for pair in differences.windows(2) {
        assert!(pair[0] / pair[1] >= 3.0, "differences {differences:?}");
    }
}

/// The last loaded step lands exactly on the exit time, even when Δt does not
/// divide it, and no step is longer than Δt.
#[test]
fn last_step_lands_exactly_on_the_exit() {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 4).expect("modes");
    let settings = TransitSettings {
        time_step_s: 3e-4,
        free_vibration_s: 0.01,
        ..TransitSettings::default()
    };
    let mut load = MovingLoad::paper();
    load.motion.acceleration_m_per_s2 = 777.0;
    let r = simulate(&modes, &load, &settings).expect("transit");
    assert_eq!(r.times_s[r.exit_index], r.exit_time_s);
    assert_relative("s(exit)", load.motion.position_m(r.exit_time_s), 4.0, 1e-14);
    assert!(
        r.times_s
            .windows(2)
            .all(|w| w[1] - w[0] <= 3e-4 * (1.0 + 1e-12) && w[1] > w[0])
    );
    assert!((r.times_s.last().expect("steps") - (r.exit_time_s + 0.01)).abs() < 1e-15);
}

fn modal_energy(r: &TransitResult, omegas: &[f64], index: usize) -> f64 {
    let (q, v) = (r.coordinates(index), r.coordinate_velocities(index));
    (0..omegas.len())
        .map(|i| 0.5 * (v[i] * v[i] + omegas[i] * omegas[i] * q[i] * q[i]))
        .sum()
}

/// After the exit the beam vibrates freely, and the average-acceleration
/// rule's energy identity holds step by step: E(n+1) − E(n) =
/// −Δt Σ 2ζᵢωᵢ((q̇ᵢ(n) + q̇ᵢ(n+1))/2)², with E = Σ(q̇² + ω²q²)/2. Undamped
/// the energy is conserved (to 1e-12); damped it falls by exactly the
/// dissipated work (to 1e-9 of E).
#[test]
fn free_vibration_after_the_exit_obeys_the_discrete_energy_identity() {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    let omegas = modes.omegas_rad_s();
    for zeta in [0.0, 0.02] {
        let settings = TransitSettings {
            free_vibration_s: 0.05,
            damping_ratio: zeta,
            ..TransitSettings::default()
        };
        let r = simulate(&modes, &MovingLoad::paper(), &settings).expect("transit");
        let first = modal_energy(&r, &omegas, r.exit_index);
        for n in r.exit_index..r.times_s.len() - 1 {
            let dt = r.times_s[n + 1] - r.times_s[n];
            let (v0, v1) = (r.coordinate_velocities(n), r.coordinate_velocities(n + 1));
            let dissipated: f64 = (0..omegas.len())
                .map(|i| dt * 2.0 * zeta * omegas[i] * (0.5 * (v0[i] + v1[i])).powi(2))
                .sum();
            let change = modal_energy(&r, &omegas, n + 1) - modal_energy(&r, &omegas, n);
            assert!(
                (change + dissipated).abs() <= 1e-9 * first,
                "ζ = {zeta}, step {n}: ΔE = {change:e}, dissipated {dissipated:e}"
            );
        }
        let last = modal_energy(&r, &omegas, r.times_s.len() - 1);
        if zeta == 0.0 {
            assert_relative("undamped energy after the exit", last, first, 1e-12);
        } else {
            assert!(last < first, "ζ = {zeta}: the energy falls");
        }
    }
}

/// A free–free beam keeps its two rigid-body modes: under gravity alone its
/// centre of mass falls as m g t² / (2 M_beam), which the translation mode
/// and Newmark (exact for constant acceleration) give to 1e-9.
#[test]
fn free_free_beam_falls_as_a_rigid_body_under_the_load() {
    let supports = Supports {
        left: Support::Free,
        right: Support::Free,
    };
    let beam = uniform_beam(&[4.0], 0.1, 0.3, supports);
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 6).expect("modes");
    assert_eq!(modes.rigid_body_mode_count(), 2);
    let mut load = MovingLoad::paper();
    load.model = LoadModel::GravityOnly;
    let r = simulate(&modes, &load, &TransitSettings::default()).expect("transit");
    let beam_mass = beam.segments[0].section().mass_per_length_kg_per_m * 4.0;
    let t = r.exit_time_s;
    // The centre of mass of a uniform beam falls as the mean deflection:
    // Simpson's rule on 2000 intervals (exact to ~1e-13 here).
    let intervals = 2000;
    let xs: Vec<f64> = (0..=intervals)
        .map(|k| 4.0 * k as f64 / intervals as f64)
        .collect();
    let shape = r.shape_at(&modes, t, &xs);
    let weighted: f64 = shape
        .iter()
        .enumerate()
        .map(|(k, (y, _))| {
            y * if k == 0 || k == intervals {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            }
        })
        .sum();
    let mean = weighted / (3.0 * intervals as f64);
    assert_relative(
        "centre of mass",
        mean,
        load.mass_kg * 9.81 * t * t / (2.0 * beam_mass),
        1e-9,
    );
}

/// A load that starts from rest at the breech and accelerates (a gun) and one
/// that starts part-way along both run, and exit at the end.
#[test]
fn accelerating_from_rest_and_starting_part_way_both_work() {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    let mut gun = MovingLoad::paper();
    gun.motion.speed_m_per_s = 0.0;
    gun.motion.acceleration_m_per_s2 = 50_000.0;
    let r = simulate(&modes, &gun, &TransitSettings::default()).expect("transit");
    assert_relative(
        "exit time",
        r.exit_time_s,
        (2.0 * 4.0 / 50_000.0_f64).sqrt(),
        1e-14,
    );
    assert_relative(
        "exit speed",
        r.exit().load_speed_m_per_s,
        (2.0 * 50_000.0 * 4.0_f64).sqrt(),
        1e-12,
    );
    let mut late = MovingLoad::paper();
    late.motion.start_m = 2.5;
    let r = simulate(&modes, &late, &TransitSettings::default()).expect("transit");
    assert_relative("exit time", r.exit_time_s, 1.5 / 100.0, 1e-14);
    assert!(r.exit().deflection_m > 0.0);
}

/// The deflected shape at a step time equals the modal sum of that step, and
/// at the muzzle it equals the recorded muzzle history.
#[test]
fn deflected_shape_matches_the_muzzle_history() {
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    let r = simulate(&modes, &MovingLoad::paper(), &TransitSettings::default()).expect("transit");
    for index in [50, 120, r.exit_index] {
        let t = r.times_s[index];
        let shape = r.shape_at(&modes, t, &[4.0]);
        assert_relative(
            "muzzle deflection",
            shape[0].0,
            r.muzzle[index].deflection_m,
            1e-12,
        );
    }
}

/// The refusal of a load so heavy that rounding would be the answer: past
/// MAX_MASS_COUPLING times the beam's modal mass under it. On the modes
/// that modal mass is 1/Σφᵢ², least at the muzzle of a cantilever, so the
/// largest mass the refusal names is MAX_MASS_COUPLING/Σφᵢ(L)², from the
/// exact evaluation of the shapes (not the table the transit reads); a
/// mass just below it runs, as a point or spread over a patch, and a load
/// without inertia has no such limit (it is linear in its mass, to
/// rounding).
#[test]
fn a_load_too_heavy_for_double_precision_is_refused_with_the_mass_that_runs() {
    use stepbeam_core::dynamics::{MAX_MASS_COUPLING, TransitError};
    let beam = Beam::paper_table1();
    let modes = ModeSet::compute(&beam, BeamTheory::Timoshenko, 8).expect("modes");
    let length = beam.length_m();
    let mut at_muzzle = vec![ModalValue::default(); modes.len()];
    modes.values_at(length, &mut at_muzzle);
    let norm_squared: f64 = at_muzzle.iter().map(|v| v.deflection * v.deflection).sum();
    let largest = MAX_MASS_COUPLING / norm_squared;
    let settings = TransitSettings::default();
    let mut load = MovingLoad::paper();
    load.mass_kg = 3.0 * largest;
    match simulate(&modes, &load, &settings) {
        Err(TransitError::IllConditioned {
            coupling,
            largest_mass_kg,
            most_coupled_x_m,
            mass_kg,
            ..
        }) => {
            assert!(coupling > MAX_MASS_COUPLING, "{coupling}");
            assert_eq!(mass_kg, load.mass_kg);
            assert_relative("largest mass", largest_mass_kg, largest, 1e-9);
            assert_eq!(most_coupled_x_m, length);
        }
        other => panic!("refused as ill-conditioned, not {other:?}"),
    }
    load.mass_kg = 0.999 * largest;
    simulate(&modes, &load, &settings).expect("just within the limit");
    // Spread over a patch, its points' couplings add up to the same check.
    load.contact_length_m = 0.1;
    simulate(&modes, &load, &settings).expect("a patch within the limit");
    load.mass_kg = 3.0 * largest;
    let refused = simulate(&modes, &load, &settings);
    assert!(
        matches!(refused, Err(TransitError::IllConditioned { .. })),
        "a patch past the limit: {refused:?}"
    );
    load.contact_length_m = 0.0;
    // Without inertia the mass is a factor of the answer.
    load.model = LoadModel::GravityOnly;
    load.mass_kg = 1e20;
    let heavy = simulate(&modes, &load, &settings)
        .expect("no limit")
        .exit()
        .deflection_m;
    load.mass_kg = 10.0;
    let light = simulate(&modes, &load, &settings)
        .expect("paper")
        .exit()
        .deflection_m;
    assert_relative("linear in the mass", heavy / 1e20, light / 10.0, 1e-12);
}

/// On the elements the basis's norm is only a bound, |N|/√λ_min(M), far
/// above N_wᵀM⁻¹N_w at the muzzle; the refusal solves for the norm where
/// the bound would refuse, so a mass the bound alone would refuse runs, and
/// the largest mass named is MAX_MASS_COUPLING/(M⁻¹)ₜₜ at the muzzle's
/// deflection, from a dense inverse of the mass matrix.
#[test]
fn on_the_elements_the_heavy_load_limit_is_the_solved_norm_not_its_bound() {
    use stepbeam_core::dynamics::{MAX_MASS_COUPLING, TransitError};
    use stepbeam_core::fem::{self, FemBeam};
    let beam = Beam::paper_table1();
    let model = FemBeam::new(&beam, BeamTheory::Timoshenko, 4).expect("mesh");
    let mass = model.mass.to_dense();
    let tip = model.elements.last().expect("elements").dofs[2].expect("a free muzzle");
    let inverse = mass
        .clone()
        .try_inverse()
        .expect("a mass matrix is invertible");
    let largest = MAX_MASS_COUPLING / inverse[(tip, tip)];
    let least_eigenvalue = mass.symmetric_eigenvalues().min();
    // The bound's limit (|N_w| = 1 at a node) is well below: the check
    // that only the bound would refuse 0.99 of the largest.
    assert!(MAX_MASS_COUPLING * least_eigenvalue < 0.5 * largest);
    let settings = TransitSettings::default();
    let mut load = MovingLoad::paper();
    load.mass_kg = 0.99 * largest;
    fem::simulate(&model, &load, &settings).expect("within the solved limit");
    load.mass_kg = 3.0 * largest;
    match fem::simulate(&model, &load, &settings) {
        Err(fem::FemError::Transit(TransitError::IllConditioned {
            largest_mass_kg,
            most_coupled_x_m,
            ..
        })) => {
            assert_relative("largest mass", largest_mass_kg, largest, 1e-9);
            assert_eq!(most_coupled_x_m, beam.length_m());
        }
        other => panic!("refused as ill-conditioned, not {other:?}"),
    }
}
