//! The moving mass on any model of the beam, written once (docs/theory.md
//! §3): the modes, or the finite elements.
//!
//! P(x,t) = m [g − ÿ − 2ṡ ψ̇ − ṡ² y″ − s̈ ψ] δ(x − s) with y = N_w·q,
//! ψ = N_ψ·q, y″ = N_w″·q — N the rows of the basis at s: the mode values
//! φ, ψ, φ″ (modal), or the shape functions of the element under the load
//! (finite elements) — gives, on the beam's own M, C, K,
//!
//! ```text
//! M(t) = M + m N_wᵀN_w
//! C(t) = C + 2mṡ N_wᵀN_ψ
//! K(t) = K + mṡ² N_wᵀN_w″ + m s̈ N_wᵀN_ψ
//! F(t) = m g N_wᵀ
//! ```
//!
//! Row i is the test function, so every load term is N_wᵀ times a row: the
//! effective Newmark matrix is the beam's own (diagonal for the modes,
//! banded for the elements) plus rank one, and Sherman–Morrison solves the
//! non-symmetric system exactly with two solves of the beam's own.

use super::basis::{LoadBasis, MuzzleSample, Row};
use super::contact::{PatchPoint, locate_patch, woodbury};
use super::load::{LoadModel, MovingLoad};
use super::newmark::SecondOrderSystem;

/// The load's kinematic state at one time, with the rows located for it.
struct AtLoad {
    speed: f64,
    acceleration: f64,
}

/// A beam (its basis) carrying the moving mass: the equations Newmark steps.
pub struct MovingMass<B: LoadBasis> {
    basis: B,
    load: MovingLoad,
    /// The load acts while t ≤ this (the exit time).
    on_beam_until_s: f64,
    /// Where set, the region whose rows the load sees, whatever s says.
    pinned_region: Option<usize>,
    /// The (time, region) the rows were last located for.
    located_for: Option<(f64, Option<usize>)>,
    /// M⁻¹N_w or K₀⁻¹N_w, made by the solves.
    scratch: Vec<f64>,
    /// Where the load bears over a length: its Gauss points, located with
    /// the rows (see [`super::contact`]); empty for a point mass.
    patch: Vec<PatchPoint>,
}

impl<B: LoadBasis> MovingMass<B> {
    pub fn new(basis: B, load: MovingLoad) -> MovingMass<B> {
        let n = basis.dimension();
        let on_beam_until_s = load.exit_time_s(basis.length_m()).unwrap_or(f64::INFINITY);
        MovingMass {
            basis,
            load,
            on_beam_until_s,
            pinned_region: None,
            located_for: None,
            scratch: vec![0.0; n],
            patch: Vec::new(),
        }
    }

    pub fn basis(&self) -> &B {
        &self.basis
    }

    pub fn load(&self) -> &MovingLoad {
        &self.load
    }

    /// The rows at the load at t, located once per (t, region); `None` once
    /// the load has left.
    fn at(&mut self, t_s: f64) -> Option<AtLoad> {
        if t_s > self.on_beam_until_s * (1.0 + 1e-12) {
            return None;
        }
        let key = (t_s, self.pinned_region);
        let motion = &self.load.motion;
        if self.located_for != Some(key) {
            let s = motion.position_m(t_s);
            if self.has_patch() {
                self.patch = locate_patch(
                    &mut self.basis,
                    s,
                    self.load.contact_length_m,
                    self.load.mass_kg,
                    self.load.kinematics,
                );
            } else {
                self.basis
                    .locate(s, self.pinned_region, self.load.kinematics);
            }
            self.located_for = Some(key);
        }
        Some(AtLoad {
            speed: motion.speed_at_m_per_s(t_s),
            acceleration: motion.acceleration_m_per_s2,
        })
    }

    fn inertial(&self) -> bool {
        self.load.model == LoadModel::Inertial
    }

    /// Whether the load bears over a length (else it is the paper's point).
    fn has_patch(&self) -> bool {
        self.load.patch_length_m(self.basis.length_m()).is_some()
    }

    /// The mass's kinematic terms at one point, 2ṡN_ψ·v + ṡ²N_w″·q + s̈N_ψ·q:
    /// its transverse acceleration less N_w·a.
    fn convective(at: &AtLoad, dot: impl Fn(Row, &[f64]) -> f64, q: &[f64], v: &[f64]) -> f64 {
        2.0 * at.speed * dot(Row::PathSlope, v)
            + at.speed * at.speed * dot(Row::Curvature, q)
            + at.acceleration * dot(Row::PathSlope, q)
    }

    /// From now on the load sees region `region`'s rows, or with `None` the
    /// region holding s(t).
    pub fn pin_region(&mut self, region: Option<usize>) {
        self.pinned_region = region;
    }

    /// From now on the load is off the beam (it has left at the exit).
    pub fn release_load(&mut self) {
        self.on_beam_until_s = f64::NEG_INFINITY;
    }

    /// The force the load presses on the beam with at t, along y: m g, less
    /// m times its transverse acceleration where it is inertial,
    /// ÿ = N_w·q̈ + 2ṡN_ψ·q̇ + ṡ²N_w″·q + s̈N_ψ·q; 0 once it has left.
    pub fn load_force_n(&mut self, t_s: f64, q: &[f64], v: &[f64], a: &[f64]) -> f64 {
        let Some(at) = self.at(t_s) else {
            return 0.0;
        };
        let g = self.load.gravity_m_per_s2;
        let inertial = self.inertial();
        if self.has_patch() {
            return self
                .patch
                .iter()
                .map(|p| {
                    let mut f = p.mass_kg * g;
                    if inertial {
                        let dot = |r, x: &[f64]| p.dot(r, x);
                        f -= p.mass_kg
                            * (p.dot(Row::Deflection, a) + Self::convective(&at, dot, q, v));
                    }
                    f
                })
                .sum();
        }
        let m = self.load.mass_kg;
        let mut force = m * g;
        if inertial {
            let b = &self.basis;
            let dot = |r, x: &[f64]| b.dot(r, x);
            force -= m * (b.dot(Row::Deflection, a) + Self::convective(&at, dot, q, v));
        }
        force
    }

    /// ‖N_w(s)‖_{M⁻¹} at t; 0 once the load has left.
    pub fn load_vector_norm(&mut self, t_s: f64) -> f64 {
        match self.at(t_s) {
            // ‖Σ m_g N_g‖ ≤ m Σ (m_g/m)‖N_g‖.
            Some(_) if self.has_patch() => {
                let m = self.load.mass_kg;
                self.patch
                    .iter()
                    .map(|p| p.mass_kg / m * p.deflection_norm)
                    .sum()
            }
            Some(_) => self.basis.deflection_norm(),
            None => 0.0,
        }
    }

    pub fn energy(&mut self, q: &[f64], v: &[f64]) -> f64 {
        self.basis.energy(q, v)
    }

    pub fn muzzle(&self, q: &[f64], v: &[f64]) -> MuzzleSample {
        self.basis.muzzle(q, v)
    }

    /// x −= z · (row_u · x)/(1 + row_u · z), row_u = u given by its parts
    /// (c₀N_w + c₁N_ψ + c₂N_w″): Sherman–Morrison for (A + N_wᵀu).
    fn rank_one_correction(&self, parts: [f64; 3], z: &[f64], x: &mut [f64]) {
        let b = &self.basis;
        let u_dot = |v: &[f64]| {
            parts[0] * b.dot(Row::Deflection, v)
                + parts[1] * b.dot(Row::PathSlope, v)
                + parts[2] * b.dot(Row::Curvature, v)
        };
        let factor = u_dot(x) / (1.0 + u_dot(z));
        for (xi, zi) in x.iter_mut().zip(z) {
            *xi -= factor * zi;
        }
    }
}

/// The patch's versions of the two solves: a sum over its Gauss points
/// where the point mass has one term, Woodbury where it has
/// Sherman–Morrison.
impl<B: LoadBasis> MovingMass<B> {
    /// a = M(t)⁻¹(F − C(t)v − K(t)q), M(t) = M + Σ m_g N_gᵀN_g; `a` holds
    /// −(Kq + Cv) on entry.
    fn patch_acceleration(&mut self, at: &AtLoad, q: &[f64], v: &[f64], a: &mut [f64]) {
        let g = self.load.gravity_m_per_s2;
        let inertial = self.inertial();
        for p in &self.patch {
            let mut coefficient = p.mass_kg * g;
            if inertial {
                let dot = |r, x: &[f64]| p.dot(r, x);
                coefficient -= p.mass_kg * Self::convective(at, dot, q, v);
            }
            p.scatter(Row::Deflection, coefficient, a);
        }
        self.basis.solve_mass(a);
        if inertial {
            let z: Vec<Vec<f64>> = self
                .patch
                .iter()
                .map(|p| {
                    let mut z = p.deflection.clone();
                    self.basis.solve_mass(&mut z);
                    z
                })
                .collect();
            let u: Vec<Vec<f64>> = self
                .patch
                .iter()
                .map(|p| p.combination([1.0, 0.0, 0.0]))
                .collect();
            woodbury(&u, &z, a);
        }
    }

    /// (K(t) + c_m M(t) + c_c C(t)) x = F + M(t) w_m + C(t) w_c, with `x`
    /// holding M w_m + C w_c on entry.
    fn patch_solve_effective(
        &mut self,
        at: Option<&AtLoad>,
        c_m: f64,
        c_c: f64,
        w_m: &[f64],
        w_c: &[f64],
        x: &mut [f64],
    ) {
        let g = self.load.gravity_m_per_s2;
        let inertial = self.inertial();
        if let Some(at) = at {
            for p in &self.patch {
                let mut coefficient = p.mass_kg * g;
                if inertial {
                    coefficient += p.mass_kg
                        * (p.dot(Row::Deflection, w_m)
                            + 2.0 * at.speed * p.dot(Row::PathSlope, w_c));
                }
                p.scatter(Row::Deflection, coefficient, x);
            }
        }
        self.basis.solve_effective(c_m, c_c, x);
        let Some(at) = at.filter(|_| inertial) else {
            return;
        };
        let z: Vec<Vec<f64>> = self
            .patch
            .iter()
            .map(|p| {
                let mut z = p.deflection.clone();
                self.basis.solve_effective(c_m, c_c, &mut z);
                z
            })
            .collect();
        let u: Vec<Vec<f64>> = self
            .patch
            .iter()
            .map(|p| {
                p.combination([
                    c_m,
                    at.acceleration + 2.0 * c_c * at.speed,
                    at.speed * at.speed,
                ])
            })
            .collect();
        woodbury(&u, &z, x);
    }
}

impl<B: LoadBasis> SecondOrderSystem for MovingMass<B> {
    fn dimension(&self) -> usize {
        self.basis.dimension()
    }

    /// a = M(t)⁻¹ (F − C(t)v − K(t)q), M(t) = M + mN_wᵀN_w by Sherman–Morrison.
    fn acceleration(&mut self, t_s: f64, q: &[f64], v: &[f64], a: &mut [f64]) {
        self.basis.internal_forces(q, v, a);
        let Some(at) = self.at(t_s) else {
            self.basis.solve_mass(a);
            return;
        };
        if self.has_patch() {
            self.patch_acceleration(&at, q, v, a);
            return;
        }
        let m = self.load.mass_kg;
        let inertial = self.inertial();
        let mut coefficient = m * self.load.gravity_m_per_s2;
        if inertial {
            let b = &self.basis;
            let dot = |r, x: &[f64]| b.dot(r, x);
            coefficient -= m * Self::convective(&at, dot, q, v);
        }
        self.basis.scatter(Row::Deflection, coefficient, a);
        self.basis.solve_mass(a);
        if inertial {
            let mut z = std::mem::take(&mut self.scratch);
            z.iter_mut().for_each(|v| *v = 0.0);
            self.basis.scatter(Row::Deflection, 1.0, &mut z);
            self.basis.solve_mass(&mut z);
            self.rank_one_correction([m, 0.0, 0.0], &z, a);
            self.scratch = z;
        }
    }

    /// (K(t) + c_m M(t) + c_c C(t)) x = F + M(t) w_m + C(t) w_c: the beam's
    /// own solve, then Sherman–Morrison for N_wᵀu with
    /// u = m(c_m N_w + (s̈ + 2c_c ṡ) N_ψ + ṡ² N_w″).
    fn solve_effective(
        &mut self,
        t_s: f64,
        c_m: f64,
        c_c: f64,
        w_m: &[f64],
        w_c: &[f64],
        x: &mut [f64],
    ) {
        self.basis.effective_load(c_m, c_c, w_m, w_c, x);
        let at = self.at(t_s);
        if self.has_patch() {
            self.patch_solve_effective(at.as_ref(), c_m, c_c, w_m, w_c, x);
            return;
        }
        let m = self.load.mass_kg;
        let inertial = self.inertial();
        if let Some(at) = &at {
            let b = &self.basis;
            let mut coefficient = m * self.load.gravity_m_per_s2;
            if inertial {
                coefficient += m * b.dot(Row::Deflection, w_m)
                    + 2.0 * m * at.speed * b.dot(Row::PathSlope, w_c);
            }
            self.basis.scatter(Row::Deflection, coefficient, x);
        }
        self.basis.solve_effective(c_m, c_c, x);
        if let Some(at) = at.filter(|_| inertial) {
            let mut z = std::mem::take(&mut self.scratch);
            z.iter_mut().for_each(|v| *v = 0.0);
            self.basis.scatter(Row::Deflection, 1.0, &mut z);
            self.basis.solve_effective(c_m, c_c, &mut z);
            let parts = [
                m * c_m,
                m * (at.acceleration + 2.0 * c_c * at.speed),
                m * at.speed * at.speed,
            ];
            self.rank_one_correction(parts, &z, x);
            self.scratch = z;
        }
    }
}
