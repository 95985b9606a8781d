//! The moving mass on the modal model (docs/theory.md §3).
//!
//! P(x,t) = m [g − ÿ − 2ṡ θ̇ − ṡ² y″ − s̈ θ] δ(x − s) with y = Σφᵢqᵢ gives
//!
//! ```text
//! M(t) = I + m φφᵀ
//! C(t) = diag(2ζᵢωᵢ) + 2mṡ φψᵀ
//! K(t) = diag(ωᵢ²) + mṡ² φφ″ᵀ + m s̈ φψᵀ
//! F(t) = m g φ
//! ```
//!
//! φ, ψ, φ″ the mode values at s(t); ψ is the section rotation (`paper`
//! kinematics) or the centreline slope φ′ (`centreline`). Row i is the test
//! mode, so every moving-load term is φ times a row vector: the effective
//! Newmark matrix is diagonal plus rank one, and Sherman–Morrison solves it
//! exactly in O(n) — the general (non-symmetric) solve the equations need,
//! without forming a matrix.

use super::motion::LoadMotion;
use super::newmark::SecondOrderSystem;
use super::transit::{LoadedModel, MuzzleSample};
use crate::modal::{ModalValue, ModeSet};

/// What the moving load puts on the beam.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum LoadModel {
    /// Gravity plus the transverse, Coriolis, centripetal and tangential
    /// inertia of the mass.
    Inertial,
    /// Gravity alone: a moving constant force m·g.
    GravityOnly,
}

/// Which slope the load's path follows in the Coriolis and tangential terms.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Kinematics {
    /// The section rotation θ, as in the paper.
    Paper,
    /// The centreline slope y′ = θ + γ, the exact path of a point on the axis.
    Centreline,
}

impl LoadModel {
    pub fn name(self) -> &'static str {
        match self {
            LoadModel::Inertial => "inertial",
            LoadModel::GravityOnly => "gravity",
        }
    }
}

impl Kinematics {
    pub fn name(self) -> &'static str {
        match self {
            Kinematics::Paper => "paper",
            Kinematics::Centreline => "centreline",
        }
    }
}

/// A point mass running along the beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MovingLoad {
    pub mass_kg: f64,
    pub gravity_m_per_s2: f64,
    pub motion: LoadMotion,
    pub model: LoadModel,
    pub kinematics: Kinematics,
}

impl MovingLoad {
    /// The paper's load: 10 kg at 100 m/s from the breech, inertial.
    pub fn paper() -> MovingLoad {
        MovingLoad {
            mass_kg: 10.0,
            gravity_m_per_s2: 9.81,
            motion: LoadMotion {
                start_m: 0.0,
                speed_m_per_s: 100.0,
                acceleration_m_per_s2: 0.0,
            },
            model: LoadModel::Inertial,
            kinematics: Kinematics::Paper,
        }
    }
}

/// The modal equations of a beam carrying a moving load, for Newmark.
#[derive(Debug, Clone)]
pub struct ModalLoadSystem<'m> {
    modes: &'m ModeSet,
    load: MovingLoad,
    /// The load acts while t ≤ this (the exit time).
    on_beam_until_s: f64,
    /// The modes at the muzzle (x = L).
    muzzle_values: Vec<ModalValue>,
    /// Where set, the segment whose field the load sees, whatever s says: on
    /// a step the two sides' fields differ (φ″, φ′ jump), and s(t) at a
    /// crossing is only known to rounding.
    pinned_segment: Option<usize>,
    omega_sq: Vec<f64>,
    /// 2ζᵢωᵢ.
    damping: Vec<f64>,
    /// The modes under the load, refreshed at each evaluation.
    values: Vec<ModalValue>,
    /// The (time, segment) `values` were evaluated for: the load's force
    /// after a step is asked at the time the step's solve just used.
    values_for: Option<(f64, usize)>,
    /// D⁻¹ = (ωᵢ² + c_m + 2ζᵢωᵢc_c)⁻¹ for the (c_m, c_c) in `inverse_for`:
    /// recomputed only when the step length changes.
    inverse_diagonal: Vec<f64>,
    inverse_for: (f64, f64),
    scratch: Vec<f64>,
}

/// The load's kinematic state at one time.
struct LoadState {
    mass_kg: f64,
    speed: f64,
    acceleration: f64,
    inertial: bool,
}

impl<'m> ModalLoadSystem<'m> {
    pub fn new(modes: &'m ModeSet, load: MovingLoad, damping_ratio: f64) -> Self {
        let n = modes.len();
        let omegas = modes.omegas_rad_s();
        let mut muzzle_values = vec![ModalValue::default(); n];
        modes.values_at(modes.length_m(), &mut muzzle_values);
        ModalLoadSystem {
            modes,
            load,
            on_beam_until_s: load
                .motion
                .exit_time_s(modes.length_m())
                .unwrap_or(f64::INFINITY),
            muzzle_values,
            pinned_segment: None,
            omega_sq: omegas.iter().map(|w| w * w).collect(),
            damping: omegas.iter().map(|w| 2.0 * damping_ratio * w).collect(),
            values: vec![ModalValue::default(); n],
            values_for: None,
            inverse_diagonal: vec![0.0; n],
            inverse_for: (f64::NAN, f64::NAN),
            scratch: vec![0.0; n],
        }
    }

    /// Evaluates the modes under the load at t; `None` once it has left.
    fn load_at(&mut self, t_s: f64) -> Option<LoadState> {
        if t_s > self.on_beam_until_s * (1.0 + 1e-12) {
            return None;
        }
        let motion = &self.load.motion;
        let s = motion.position_m(t_s);
        let segment = self
            .pinned_segment
            .unwrap_or_else(|| self.modes.segment_at(s));
        if self.values_for != Some((t_s, segment)) {
            let location = self.modes.locate_in(segment, s);
            self.modes.values_at_location(location, &mut self.values);
            self.values_for = Some((t_s, segment));
        }
        Some(LoadState {
            mass_kg: self.load.mass_kg,
            speed: motion.speed_at_m_per_s(t_s),
            acceleration: motion.acceleration_m_per_s2,
            inertial: self.load.model == LoadModel::Inertial,
        })
    }

    /// ψ of the kinematics chosen: the rotation (paper) or the slope (centreline).
    #[inline]
    fn path_slope(&self, v: &ModalValue) -> f64 {
        match self.load.kinematics {
            Kinematics::Paper => v.rotation,
            Kinematics::Centreline => v.slope,
        }
    }

    fn refresh_inverse_diagonal(&mut self, c_m: f64, c_c: f64) {
        if self.inverse_for != (c_m, c_c) {
            for i in 0..self.omega_sq.len() {
                self.inverse_diagonal[i] = 1.0 / (self.omega_sq[i] + c_m + c_c * self.damping[i]);
            }
            self.inverse_for = (c_m, c_c);
        }
    }
}

impl SecondOrderSystem for ModalLoadSystem<'_> {
    fn dimension(&self) -> usize {
        self.omega_sq.len()
    }

    fn acceleration(&mut self, t_s: f64, q: &[f64], v: &[f64], a: &mut [f64]) {
        for i in 0..a.len() {
            a[i] = -self.damping[i] * v[i] - self.omega_sq[i] * q[i];
        }
        let Some(load) = self.load_at(t_s) else {
            return;
        };
        let m = load.mass_kg;
        let mut coefficient = m * self.load.gravity_m_per_s2;
        if load.inertial {
            let (mut slope_v, mut curvature_q, mut slope_q) = (0.0, 0.0, 0.0);
            for (i, value) in self.values.iter().enumerate() {
                let psi = self.path_slope(value);
                slope_v += psi * v[i];
                slope_q += psi * q[i];
                curvature_q += value.curvature * q[i];
            }
            coefficient -= m
                * (2.0 * load.speed * slope_v
                    + load.speed * load.speed * curvature_q
                    + load.acceleration * slope_q);
        }
        for (ai, value) in a.iter_mut().zip(&self.values) {
            *ai += coefficient * value.deflection;
        }
        if load.inertial {
            // (I + mφφᵀ)⁻¹ b = b − φ m(φ·b)/(1 + m φ·φ).
            let (phi_b, phi_phi) = self
                .values
                .iter()
                .zip(a.iter())
                .fold((0.0, 0.0), |(pb, pp), (v, ai)| {
                    (pb + v.deflection * ai, pp + v.deflection * v.deflection)
                });
            let factor = m * phi_b / (1.0 + m * phi_phi);
            for (ai, value) in a.iter_mut().zip(&self.values) {
                *ai -= factor * value.deflection;
            }
        }
    }

    fn solve_effective(
        &mut self,
        t_s: f64,
        c_m: f64,
        c_c: f64,
        w_m: &[f64],
        w_c: &[f64],
        x: &mut [f64],
    ) {
        let n = x.len();
        self.refresh_inverse_diagonal(c_m, c_c);
        let Some(load) = self.load_at(t_s) else {
            for i in 0..n {
                x[i] = (w_m[i] + self.damping[i] * w_c[i]) * self.inverse_diagonal[i];
            }
            return;
        };
        let m = load.mass_kg;
        let mut rhs_coefficient = m * self.load.gravity_m_per_s2;
        if load.inertial {
            let (mut phi_w, mut slope_w) = (0.0, 0.0);
            for (i, value) in self.values.iter().enumerate() {
                phi_w += value.deflection * w_m[i];
                slope_w += self.path_slope(value) * w_c[i];
            }
            rhs_coefficient += m * phi_w + 2.0 * m * load.speed * slope_w;
        }
        // D⁻¹ r, r = w_m + diag(2ζω) w_c + φ·(the load's share).
        for i in 0..n {
            let phi = self.values[i].deflection;
            x[i] = (w_m[i] + self.damping[i] * w_c[i] + rhs_coefficient * phi)
                * self.inverse_diagonal[i];
        }
        if !load.inertial {
            return;
        }
        // (D + φuᵀ)x = r with u = m(ṡ²φ″ + (s̈ + 2c_c ṡ)ψ + c_m φ):
        // x = D⁻¹r − D⁻¹φ (u·D⁻¹r)/(1 + u·D⁻¹φ).
        let (speed, accel) = (load.speed, load.acceleration);
        let (mut u_dot_y, mut u_dot_z) = (0.0, 0.0);
        for (i, xi) in x.iter().enumerate() {
            let value = &self.values[i];
            let u = m
                * (speed * speed * value.curvature
                    + (accel + 2.0 * c_c * speed) * self.path_slope(value)
                    + c_m * value.deflection);
            let z = self.inverse_diagonal[i] * value.deflection;
            self.scratch[i] = z;
            u_dot_y += u * xi;
            u_dot_z += u * z;
        }
        let factor = u_dot_y / (1.0 + u_dot_z);
        for (xi, z) in x.iter_mut().zip(&self.scratch) {
            *xi -= factor * z;
        }
    }
}

impl LoadedModel for ModalLoadSystem<'_> {
    fn length_m(&self) -> f64 {
        self.modes.length_m()
    }

    /// The steps between segments: φ″ (and φ′) jump there.
    fn discontinuities_m(&self) -> Vec<f64> {
        self.modes.steps_m()
    }

    fn pin_region(&mut self, region: Option<usize>) {
        self.pinned_segment = region;
    }

    fn release_load(&mut self) {
        self.on_beam_until_s = f64::NEG_INFINITY;
    }

    fn load_force_n(&mut self, t_s: f64, q: &[f64], v: &[f64], a: &[f64]) -> f64 {
        let Some(load) = self.load_at(t_s) else {
            return 0.0;
        };
        let m = load.mass_kg;
        let mut force = m * self.load.gravity_m_per_s2;
        if load.inertial {
            // ÿ at the load = φ·q̈ + 2ṡψ·q̇ + ṡ²φ″·q + s̈ψ·q.
            let mut y_dd = 0.0;
            for (i, value) in self.values.iter().enumerate() {
                let psi = self.path_slope(value);
                y_dd += value.deflection * a[i]
                    + 2.0 * load.speed * psi * v[i]
                    + load.speed * load.speed * value.curvature * q[i]
                    + load.acceleration * psi * q[i];
            }
            force -= m * y_dd;
        }
        force
    }

    fn highest_frequency_rad_s(&self) -> f64 {
        self.omega_sq
            .iter()
            .fold(0.0_f64, |a, &w2| a.max(w2))
            .sqrt()
    }

    fn energy(&mut self, q: &[f64], v: &[f64]) -> f64 {
        let mut e = 0.0;
        for ((w2, qi), vi) in self.omega_sq.iter().zip(q).zip(v) {
            e += vi * vi + w2 * qi * qi;
        }
        0.5 * e
    }

    /// |φ(s)|: M is the identity in modal coordinates.
    fn load_vector_norm(&mut self, t_s: f64) -> f64 {
        if self.load_at(t_s).is_none() {
            return 0.0;
        }
        self.values
            .iter()
            .map(|v| v.deflection * v.deflection)
            .sum::<f64>()
            .sqrt()
    }

    fn muzzle(&self, q: &[f64], v: &[f64]) -> MuzzleSample {
        let mut sample = MuzzleSample {
            deflection_m: 0.0,
            slope_rad: 0.0,
            velocity_m_per_s: 0.0,
        };
        for ((m, qi), vi) in self.muzzle_values.iter().zip(q).zip(v) {
            sample.deflection_m += m.deflection * qi;
            sample.slope_rad += m.slope * qi;
            sample.velocity_m_per_s += m.deflection * vi;
        }
        sample
    }
}
