//! The moving mass on the finite-element beam, integrated directly by
//! Newmark: the independent check of the modal transit (docs/theory.md §5).
//!
//! The mass at s acts on the element under it through that element's shape
//! functions, with the terms of docs/theory.md §3: with N_w, N_ψ (N_θ or N_w′ by
//! kinematics) and N_w″ at s,
//!
//! ```text
//! M(t) = M + m N_wᵀN_w,  C(t) = C + 2mṡ N_wᵀN_ψ,
//! K(t) = K + mṡ² N_wᵀN_w″ + m s̈ N_wᵀN_ψ,  F(t) = m g N_wᵀ.
//! ```
//!
//! Every load term is N_wᵀ times a row, so the effective matrix is the
//! constant banded K + c_m M + c_c C (factored once per step length) plus
//! rank one: two banded solves and Sherman–Morrison per step. Damping is
//! Rayleigh's, C = αM + βK, with the scenario's ζ at the first two flexible
//! frequencies.

use nalgebra::RowVector4;

use super::banded::{BandedCholesky, SymmetricBanded};
use super::modal::{fem_modes, highest_eigenvalue_bound};
use super::model::{FemBeam, FemError};
use crate::dynamics::{
    Kinematics, LoadComparison, LoadModel, LoadedModel, MovingLoad, MuzzleSample,
    SecondOrderSystem, Transit, TransitResult, TransitSettings, run_to_end,
};
use crate::modal::rigid_body_mode_count;

/// C = αM + βK.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RayleighDamping {
    pub alpha: f64,
    pub beta: f64,
}

impl RayleighDamping {
    pub const NONE: RayleighDamping = RayleighDamping {
        alpha: 0.0,
        beta: 0.0,
    };

    /// ζ at ω₁ and ω₂ (exactly there; between them slightly less).
    pub fn matching(zeta: f64, omega_1: f64, omega_2: f64) -> RayleighDamping {
        RayleighDamping {
            alpha: 2.0 * zeta * omega_1 * omega_2 / (omega_1 + omega_2),
            beta: 2.0 * zeta / (omega_1 + omega_2),
        }
    }
}

/// The load's element and shape-function rows at one time.
struct UnderLoad {
    dofs: [Option<usize>; 4],
    deflection: RowVector4<f64>,
    path_slope: RowVector4<f64>,
    curvature: RowVector4<f64>,
    speed: f64,
    acceleration: f64,
}

/// The finite-element equations of a beam carrying a moving load.
pub struct FemLoadSystem<'a> {
    model: &'a FemBeam,
    load: MovingLoad,
    damping: RayleighDamping,
    on_beam_until_s: f64,
    pinned_element: Option<usize>,
    mass_factor: BandedCholesky,
    /// K + c_m M + c_c C factored, for the (c_m, c_c) it was built for.
    effective: Option<((f64, f64), BandedCholesky)>,
    /// Work vectors, taken out of the struct while a call uses them.
    work: [Vec<f64>; 3],
    /// √ of Irons' bound on the highest eigenvalue.
    highest_frequency_rad_s: f64,
    /// A lower bound on M's least eigenvalue: the least of its elements'.
    least_mass_eigenvalue: f64,
}

impl<'a> FemLoadSystem<'a> {
    pub fn new(
        model: &'a FemBeam,
        load: MovingLoad,
        damping: RayleighDamping,
    ) -> Result<Self, FemError> {
        let mass_factor = BandedCholesky::factor(&model.mass).ok_or(FemError::SingularMass)?;
        Ok(FemLoadSystem {
            model,
            load,
            damping,
            on_beam_until_s: load
                .motion
                .exit_time_s(model.length_m)
                .unwrap_or(f64::INFINITY),
            pinned_element: None,
            mass_factor,
            effective: None,
            work: std::array::from_fn(|_| vec![0.0; model.size]),
            highest_frequency_rad_s: highest_eigenvalue_bound(model).0.sqrt(),
            least_mass_eigenvalue: model
                .elements
                .iter()
                .map(|e| e.element.mass.symmetric_eigenvalues().min())
                .fold(f64::INFINITY, f64::min),
        })
    }

    fn under_load(&self, t_s: f64) -> Option<UnderLoad> {
        if t_s > self.on_beam_until_s * (1.0 + 1e-12) {
            return None;
        }
        let motion = &self.load.motion;
        let s = motion.position_m(t_s);
        let e = self
            .pinned_element
            .unwrap_or_else(|| self.model.element_at(s));
        let placed = &self.model.elements[e];
        let xi = (s - placed.x_start_m).clamp(0.0, placed.element.length_m);
        let element = &placed.element;
        Some(UnderLoad {
            dofs: placed.dofs,
            deflection: element.deflection(xi),
            path_slope: match self.load.kinematics {
                Kinematics::Paper => element.rotation(xi),
                Kinematics::Centreline => element.slope(xi),
            },
            curvature: element.curvature(xi),
            speed: motion.speed_at_m_per_s(t_s),
            acceleration: motion.acceleration_m_per_s2,
        })
    }

    /// Factors K + c_m M + c_c C unless it is factored for these constants.
    fn refresh_effective(&mut self, c_m: f64, c_c: f64) {
        let stale = self
            .effective
            .as_ref()
            .is_none_or(|(key, _)| *key != (c_m, c_c));
        if stale {
            let d = self.damping;
            let matrix: SymmetricBanded = self
                .model
                .stiffness
                .plus_scaled(c_c * d.beta, &self.model.stiffness)
                .plus_scaled(c_m + c_c * d.alpha, &self.model.mass);
            self.effective = BandedCholesky::factor(&matrix).map(|f| ((c_m, c_c), f));
        }
    }
}

/// out = (αM + βK) v, using `scratch`.
fn damping_times(
    model: &FemBeam,
    d: RayleighDamping,
    v: &[f64],
    out: &mut [f64],
    scratch: &mut [f64],
) {
    model.mass.multiply(v, out);
    model.stiffness.multiply(v, scratch);
    for (o, k) in out.iter_mut().zip(scratch.iter()) {
        *o = d.alpha * *o + d.beta * k;
    }
}

/// Σ row[k]·x[dof k] over the free dofs of an element.
fn gather(dofs: &[Option<usize>; 4], row: &RowVector4<f64>, x: &[f64]) -> f64 {
    dofs.iter()
        .zip(row.iter())
        .filter_map(|(d, r)| d.map(|i| r * x[i]))
        .sum()
}

/// x[dof k] += c·row[k] over the free dofs.
fn scatter(dofs: &[Option<usize>; 4], row: &RowVector4<f64>, c: f64, x: &mut [f64]) {
    for (d, r) in dofs.iter().zip(row.iter()) {
        if let Some(i) = d {
            x[*i] += c * r;
        }
    }
}

impl SecondOrderSystem for FemLoadSystem<'_> {
    fn dimension(&self) -> usize {
        self.model.size
    }

    fn acceleration(&mut self, t_s: f64, q: &[f64], v: &[f64], a: &mut [f64]) {
        let [mut kq, mut cv, mut z] = std::mem::take(&mut self.work);
        self.model.stiffness.multiply(q, &mut kq);
        damping_times(self.model, self.damping, v, &mut cv, &mut z);
        for ((ai, k), c) in a.iter_mut().zip(&kq).zip(&cv) {
            *ai = -k - c;
        }
        if let Some(u) = self.under_load(t_s) {
            let m = self.load.mass_kg;
            let inertial = self.load.model == LoadModel::Inertial;
            let mut coefficient = m * self.load.gravity_m_per_s2;
            if inertial {
                coefficient -= m
                    * (2.0 * u.speed * gather(&u.dofs, &u.path_slope, v)
                        + u.speed * u.speed * gather(&u.dofs, &u.curvature, q)
                        + u.acceleration * gather(&u.dofs, &u.path_slope, q));
            }
            scatter(&u.dofs, &u.deflection, coefficient, a);
            self.mass_factor.solve_in_place(a);
            if inertial {
                // (M + m NᵀN)⁻¹b = y − z m(N·y)/(1 + m N·z), y = M⁻¹b, z = M⁻¹Nᵀ.
                z.iter_mut().for_each(|v| *v = 0.0);
                scatter(&u.dofs, &u.deflection, 1.0, &mut z);
                self.mass_factor.solve_in_place(&mut z);
                let factor = m * gather(&u.dofs, &u.deflection, a)
                    / (1.0 + m * gather(&u.dofs, &u.deflection, &z));
                for (ai, zi) in a.iter_mut().zip(&z) {
                    *ai -= factor * zi;
                }
            }
        } else {
            self.mass_factor.solve_in_place(a);
        }
        self.work = [kq, cv, z];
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
        self.refresh_effective(c_m, c_c);
        let [mut cw, mut scratch, mut z] = std::mem::take(&mut self.work);
        // r = M w_m + C w_c, plus the load's share along N_wᵀ.
        damping_times(self.model, self.damping, w_c, &mut cw, &mut scratch);
        self.model.mass.multiply(w_m, x);
        for (xi, c) in x.iter_mut().zip(&cw) {
            *xi += c;
        }
        let under = self.under_load(t_s);
        let m = self.load.mass_kg;
        let inertial = self.load.model == LoadModel::Inertial;
        if let Some(u) = &under {
            let mut coefficient = m * self.load.gravity_m_per_s2;
            if inertial {
                coefficient += m * gather(&u.dofs, &u.deflection, w_m)
                    + 2.0 * m * u.speed * gather(&u.dofs, &u.path_slope, w_c);
            }
            scatter(&u.dofs, &u.deflection, coefficient, x);
        }
        match &self.effective {
            None => x.iter_mut().for_each(|v| *v = f64::NAN),
            Some((_, factor)) => {
                factor.solve_in_place(x);
                if let Some(u) = under.filter(|_| inertial) {
                    // (K₀ + Nᵀu)x = r: x = K₀⁻¹r − K₀⁻¹Nᵀ (u·K₀⁻¹r)/(1 + u·K₀⁻¹Nᵀ),
                    // u = m(c_m N_w + (s̈ + 2c_c ṡ) N_ψ + ṡ² N_w″).
                    let row = (u.deflection * c_m
                        + u.path_slope * (u.acceleration + 2.0 * c_c * u.speed)
                        + u.curvature * (u.speed * u.speed))
                        * m;
                    z.iter_mut().for_each(|v| *v = 0.0);
                    scatter(&u.dofs, &u.deflection, 1.0, &mut z);
                    factor.solve_in_place(&mut z);
                    let correction = gather(&u.dofs, &row, x) / (1.0 + gather(&u.dofs, &row, &z));
                    for (xi, zi) in x.iter_mut().zip(&z) {
                        *xi -= correction * zi;
                    }
                }
            }
        }
        self.work = [cw, scratch, z];
    }
}

impl LoadedModel for FemLoadSystem<'_> {
    fn length_m(&self) -> f64 {
        self.model.length_m
    }

    /// The nodes: the FE curvature (and slope, across steps) jumps there.
    fn discontinuities_m(&self) -> Vec<f64> {
        self.model.nodes_m()
    }

    fn pin_region(&mut self, region: Option<usize>) {
        self.pinned_element = region;
    }

    fn release_load(&mut self) {
        self.on_beam_until_s = f64::NEG_INFINITY;
    }

    fn load_force_n(&mut self, t_s: f64, q: &[f64], v: &[f64], a: &[f64]) -> f64 {
        let Some(u) = self.under_load(t_s) else {
            return 0.0;
        };
        let m = self.load.mass_kg;
        let mut force = m * self.load.gravity_m_per_s2;
        if self.load.model == LoadModel::Inertial {
            // ÿ at the load = N_w·q̈ + 2ṡN_ψ·q̇ + ṡ²N_w″·q + s̈N_ψ·q.
            force -= m
                * (gather(&u.dofs, &u.deflection, a)
                    + 2.0 * u.speed * gather(&u.dofs, &u.path_slope, v)
                    + u.speed * u.speed * gather(&u.dofs, &u.curvature, q)
                    + u.acceleration * gather(&u.dofs, &u.path_slope, q));
        }
        force
    }

    fn highest_frequency_rad_s(&self) -> f64 {
        self.highest_frequency_rad_s
    }

    fn energy(&mut self, q: &[f64], v: &[f64]) -> f64 {
        let [mut kq, mut mv, z] = std::mem::take(&mut self.work);
        self.model.stiffness.multiply(q, &mut kq);
        self.model.mass.multiply(v, &mut mv);
        let e = 0.5
            * (q.iter().zip(&kq).map(|(a, b)| a * b).sum::<f64>()
                + v.iter().zip(&mv).map(|(a, b)| a * b).sum::<f64>());
        self.work = [kq, mv, z];
        e
    }

    /// ‖N_w‖_{M⁻¹} ≤ |N_w| / √λ_min(M).
    fn load_vector_norm(&mut self, t_s: f64) -> f64 {
        let Some(u) = self.under_load(t_s) else {
            return 0.0;
        };
        let squared: f64 = u
            .dofs
            .iter()
            .zip(u.deflection.iter())
            .filter_map(|(d, n)| d.map(|_| n * n))
            .sum();
        (squared / self.least_mass_eigenvalue).sqrt()
    }

    fn muzzle(&self, q: &[f64], v: &[f64]) -> MuzzleSample {
        let last = &self.model.elements[self.model.elements.len() - 1];
        let h = last.element.length_m;
        MuzzleSample {
            deflection_m: gather(&last.dofs, &last.element.deflection(h), q),
            slope_rad: gather(&last.dofs, &last.element.slope(h), q),
            velocity_m_per_s: gather(&last.dofs, &last.element.deflection(h), v),
        }
    }
}

/// Rayleigh damping giving ζ at the model's first two flexible frequencies.
/// The modes are computed whatever ζ: their solve checks that the mesh is
/// well conditioned (see `modal`), which a transit needs as much.
pub fn rayleigh_for(model: &FemBeam, zeta: f64) -> Result<RayleighDamping, FemError> {
    let rigid = rigid_body_mode_count(model.supports);
    let modes = fem_modes(model, (rigid + 2).min(model.size))?;
    if zeta == 0.0 || modes.omegas_rad_s.len() < rigid + 2 {
        return Ok(RayleighDamping::NONE);
    }
    Ok(RayleighDamping::matching(
        zeta,
        modes.omegas_rad_s[rigid],
        modes.omegas_rad_s[rigid + 1],
    ))
}

/// One transit on the finite elements, from rest to its end.
pub fn simulate(
    model: &FemBeam,
    load: &MovingLoad,
    settings: &TransitSettings,
) -> Result<TransitResult, FemError> {
    let damping = rayleigh_for(model, settings.damping_ratio)?;
    let system = FemLoadSystem::new(model, *load, damping)?;
    Ok(run_to_end(Transit::new(system, load, settings)?)?)
}

/// The inertial and the gravity-only transit on the finite elements.
pub fn compare_load_models(
    model: &FemBeam,
    load: &MovingLoad,
    settings: &TransitSettings,
) -> Result<LoadComparison, FemError> {
    let with = |model_kind| MovingLoad {
        model: model_kind,
        ..*load
    };
    Ok(LoadComparison {
        inertial: simulate(model, &with(LoadModel::Inertial), settings)?,
        gravity_only: simulate(model, &with(LoadModel::GravityOnly), settings)?,
        muzzle_moves: !model.supports.right.holds_displacements()[0],
    })
}
