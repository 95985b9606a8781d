//! One transit of the load: Newmark from rest, the last loaded step landing
//! exactly on the exit time, then free vibration for as long as asked.
//! Generic over the basis that carries the load ([`LoadBasis`]): the modes
//! ([`ModalBasis`]), or the finite elements (`fem`).

use super::basis::{LoadBasis, MuzzleSample};
use super::load::MovingLoad;
use super::modal_basis::ModalBasis;
use super::moving_mass::MovingMass;
use super::newmark::{Newmark, NewmarkParameters, NewmarkState, SecondOrderSystem};
use crate::modal::{ModalValue, ModeSet};
use crate::text;

/// The most time steps one transit may take (with its free vibration).
pub const MAX_STEPS: usize = 1_000_000;

/// The most memory one transit's record may take: its coordinates and
/// velocities at every step (1 GiB; a run keeps two, one per load model).
pub const MAX_RECORD_BYTES: f64 = (1u64 << 30) as f64;

/// The most work one transit may take, in coordinate-steps (steps × the
/// model's size): about a minute of integration.
pub const MAX_COORDINATE_STEPS: f64 = 2e9;

/// How the transit is integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransitSettings {
    pub time_step_s: f64,
    pub newmark: NewmarkParameters,
    /// ζ, the same for every mode.
    pub damping_ratio: f64,
    /// How long to follow the free vibration after the exit.
    pub free_vibration_s: f64,
}

impl Default for TransitSettings {
    /// The paper's: Δt = 2e-4 s, β = 1/4, γ = 1/2, no damping.
    fn default() -> Self {
        TransitSettings {
            time_step_s: 2e-4,
            newmark: NewmarkParameters::default(),
            damping_ratio: 0.0,
            free_vibration_s: 0.0,
        }
    }
}

/// How far the response may exceed the energy the load can put in (see
/// [`Transit::step`]): 100 times in amplitude.
const DIVERGENCE_MARGIN: f64 = 100.0;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TransitError {
    #[error("the load never reaches the end of the beam (x = {} m)", text::number(*length_m))]
    NeverExits { length_m: f64 },
    #[error(
        "the transit would take {} time steps, more than the limit of {MAX_STEPS}; use a larger time step",
        text::number(*steps)
    )]
    TooManySteps { steps: f64 },
    #[error(
        "the response grows without bound: at t = {} s the beam's energy is {} times what the load's weight could have put in; the moving mass makes the coupled system unstable here (a speed beyond a critical one, or Δt too large for the load's inertia terms), so there is no result to give",
        text::number(*time_s),
        text::number(*ratio)
    )]
    Diverged { time_s: f64, ratio: f64 },
    #[error(
        "at t = {} s the load's weight ({} N) has driven the response beyond what double precision holds; use a smaller mass or gravity",
        text::number(*time_s),
        text::number(*force_n)
    )]
    Overflow { force_n: f64, time_s: f64 },
    #[error(
        "Newmark β = {}, γ = {} is stable for every time step only where 2β ≥ γ ≥ ½; otherwise Δt must keep ω·Δt below {} for the highest mode in use ({} Hz), and Δt = {} s does not: the largest stable time step is {} s. Use a smaller time step, or β = 0.25, γ = 0.5 (the average acceleration rule)",
        text::number(*beta),
        text::number(*gamma),
        text::number(*limit),
        text::number(*highest_hz),
        text::number(*time_step_s),
        text::number(*largest_stable_time_step_s)
    )]
    Unstable {
        beta: f64,
        gamma: f64,
        time_step_s: f64,
        /// The largest stable ω·Δt.
        limit: f64,
        highest_hz: f64,
        largest_stable_time_step_s: f64,
    },
    #[error(
        "the transit would {} ({} steps × {} coordinates), more than the {}; {}",
        if *bytes > MAX_RECORD_BYTES { format!("store {} of results", text::bytes(*bytes)) } else { "take too long to integrate".to_string() },
        text::number(*steps),
        dimension,
        if *bytes > MAX_RECORD_BYTES { format!("{} a transit may keep", text::bytes(MAX_RECORD_BYTES)) } else { format!("{} coordinate-steps allowed", text::number(MAX_COORDINATE_STEPS)) },
        if *crossings as f64 > 0.5 * *steps { "every node of the mesh is a crossing the time grid lands on: use fewer elements (--elements-per-segment), or the modes (--model timoshenko)" } else { "use a larger time step, or fewer modes" }
    )]
    TooLarge {
        steps: f64,
        dimension: usize,
        bytes: f64,
        /// Steps forced by crossings of the model's discontinuities.
        crossings: usize,
    },
    #[error("there are no modes to integrate")]
    NoModes,
}

/// The muzzle when the load leaves it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExitResponse {
    pub time_s: f64,
    pub deflection_m: f64,
    pub slope_rad: f64,
    pub velocity_m_per_s: f64,
    pub load_speed_m_per_s: f64,
}

impl ExitResponse {
    /// The direction the load leaves in, from the bore axis: the muzzle slope
    /// plus the transverse velocity over the exit speed (positive along y,
    /// i.e. with gravity).
    pub fn launch_angle_disturbance_rad(&self) -> f64 {
        self.slope_rad + self.velocity_m_per_s / self.load_speed_m_per_s
    }
}

/// A time the grid lands on: where the equations change.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Break {
    time_s: f64,
    /// The region the load enters, or `None` when it leaves the beam.
    enters: Option<usize>,
}

/// A stepping transit, for callers that advance it themselves (the window's
/// simulation thread); [`simulate`] runs one to the end.
///
/// The time grid lands exactly on the exit and on every crossing of a
/// discontinuity of the model (a step in the beam, where φ″ jumps with EI; a
/// mesh node): a step straddling a jump would lose an order of accuracy. The
/// step that ends on a crossing sees the region being left; the acceleration
/// is then recomputed in the region entered.
pub struct Transit<B: LoadBasis> {
    system: MovingMass<B>,
    load: MovingLoad,
    settings: TransitSettings,
    newmark: Newmark,
    state: NewmarkState,
    exit_time_s: f64,
    end_time_s: f64,
    breaks: Vec<Break>,
    next_break: usize,
    /// The index k of the last point of the grid kΔt reached: times come
    /// from the count, not a running sum, so that they print as 0.8 and not
    /// 0.799299999999956. A crossing between two grid points is a point of
    /// its own, and the step after it returns to the grid.
    grid_index: u64,
    /// The load's force on the beam at the current time (0 once it has left).
    load_force_n: f64,
    /// ∫ m g ‖N(s)‖ dt / √2 so far: the most √energy a moving weight can
    /// have put in.
    energy_bound: f64,
    /// ‖N(s)‖ at the current time.
    load_norm: f64,
}

/// A step shorter than this share of Δt is merged into the one before:
/// a step of 10⁻⁸ Δt gains nothing and costs Newmark's acceleration its
/// digits (it divides a difference of displacements by Δt²).
const MERGED_GAP: f64 = 1e-6;

/// The k-th point of the grid kΔt. Where Δt divides a second (1/Δt a whole
/// number n, as for 0.2 ms) it is k/n, the double nearest the decimal time,
/// which prints as written (0.0006, where 3 × 0.0002 gives
/// 0.0006000000000000001); else kΔt.
fn grid_time_s(k: u64, time_step_s: f64) -> f64 {
    let per_second = (1.0 / time_step_s).round();
    if per_second >= 1.0 && (per_second * time_step_s - 1.0).abs() <= 1e-12 {
        k as f64 / per_second
    } else {
        k as f64 * time_step_s
    }
}

impl<'m> Transit<ModalBasis<'m>> {
    /// A transit on the modal model.
    pub fn modal(
        modes: &'m ModeSet,
        load: &MovingLoad,
        settings: &TransitSettings,
    ) -> Result<Self, TransitError> {
        if modes.is_empty() {
            return Err(TransitError::NoModes);
        }
        Transit::new(
            ModalBasis::new(modes, settings.damping_ratio),
            load,
            settings,
        )
    }
}

impl<B: LoadBasis> Transit<B> {
    /// A transit of `load` on the beam `basis` models.
    pub fn new(
        basis: B,
        load: &MovingLoad,
        settings: &TransitSettings,
    ) -> Result<Transit<B>, TransitError> {
        let length_m = basis.length_m();
        let exit_time_s = load
            .exit_time_s(length_m)
            .ok_or(TransitError::NeverExits { length_m })?;
        let end_time_s = exit_time_s + settings.free_vibration_s;
        let newmark = settings.newmark;
        let limit = newmark.stability_limit(0.0);
        let highest = basis.highest_frequency_rad_s();
        if highest * settings.time_step_s > limit {
            return Err(TransitError::Unstable {
                beta: newmark.beta,
                gamma: newmark.gamma,
                time_step_s: settings.time_step_s,
                limit,
                highest_hz: highest / std::f64::consts::TAU,
                largest_stable_time_step_s: limit / highest,
            });
        }
        let discontinuities = basis.discontinuities_m();
        // Every crossing adds at most one step.
        let steps = (end_time_s / settings.time_step_s).ceil() + 1.0 + discontinuities.len() as f64;
        if steps.is_nan() || steps > MAX_STEPS as f64 {
            return Err(TransitError::TooManySteps { steps });
        }
        // Estimated before anything is allocated: q and q̇ per step, plus
        // the muzzle, the force and the time.
        let dimension = basis.dimension();
        let bytes = steps * (2.0 * dimension as f64 + 5.0) * 8.0;
        if bytes > MAX_RECORD_BYTES || steps * dimension as f64 > MAX_COORDINATE_STEPS {
            return Err(TransitError::TooLarge {
                steps,
                dimension,
                bytes,
                crossings: discontinuities.len(),
            });
        }
        let mut breaks: Vec<Break> = discontinuities
            .into_iter()
            .enumerate()
            .filter(|&(_, x)| x > load.motion.start_m)
            .filter_map(|(k, x)| {
                load.motion.arrival_time_s(x).map(|time_s| Break {
                    time_s,
                    enters: Some(k + 1),
                })
            })
            .collect();
        breaks.push(Break {
            time_s: exit_time_s,
            enters: None,
        });
        let mut system = MovingMass::new(basis, *load);
        let state = NewmarkState::at_rest(&mut system, 0.0);
        let load_force_n = system.load_force_n(0.0, &state.q, &state.v, &state.a);
        let load_norm = system.load_vector_norm(0.0);
        let dimension = system.dimension();
        Ok(Transit {
            system,
            load: *load,
            settings: *settings,
            newmark: Newmark::new(settings.newmark, dimension),
            state,
            exit_time_s,
            end_time_s,
            breaks,
            next_break: 0,
            grid_index: 0,
            load_force_n,
            energy_bound: 0.0,
            load_norm,
        })
    }

    pub fn system(&self) -> &MovingMass<B> {
        &self.system
    }

    pub fn state(&self) -> &NewmarkState {
        &self.state
    }

    pub fn time_s(&self) -> f64 {
        self.state.t_s
    }

    pub fn exit_time_s(&self) -> f64 {
        self.exit_time_s
    }

    pub fn end_time_s(&self) -> f64 {
        self.end_time_s
    }

    pub fn is_finished(&self) -> bool {
        self.state.t_s >= self.end_time_s
    }

    /// The load's position, or `None` once it has left the beam.
    pub fn load_position_m(&self) -> Option<f64> {
        (self.state.t_s <= self.exit_time_s).then(|| {
            self.load
                .motion
                .position_m(self.state.t_s)
                .min(self.system.basis().length_m())
        })
    }

    pub fn muzzle(&self) -> MuzzleSample {
        self.system.muzzle(&self.state.q, &self.state.v)
    }

    /// The load's force on the beam now (0 once it has left).
    pub fn load_force_n(&self) -> f64 {
        self.load_force_n
    }

    /// The next time: the next point of the grid kΔt, or the next crossing,
    /// the exit or the end where that comes first. A gap under 10⁻⁶ Δt
    /// between the two is merged: the step lands on the crossing.
    fn next_time_s(&self) -> f64 {
        let dt = self.settings.time_step_s;
        let next = self.next_grid_time_s();
        let target = self
            .breaks
            .get(self.next_break)
            .map_or(self.end_time_s, |b| b.time_s);
        if target - next <= MERGED_GAP * dt {
            target
        } else {
            next
        }
    }

    fn next_grid_time_s(&self) -> f64 {
        grid_time_s(self.grid_index + 1, self.settings.time_step_s)
    }

    /// One step; `false` (and nothing done) once the transit is finished.
    pub fn step(&mut self) -> Result<bool, TransitError> {
        if self.is_finished() {
            return Ok(false);
        }
        let t_next = self.next_time_s();
        let t_before = self.state.t_s;
        let landing = self
            .breaks
            .get(self.next_break)
            .copied()
            .filter(|b| b.time_s == t_next);
        // A step ending on a crossing sees the region it leaves.
        if let Some(Break {
            enters: Some(region),
            ..
        }) = landing
        {
            self.system.pin_region(Some(region - 1));
        }
        if t_next >= self.next_grid_time_s() - MERGED_GAP * self.settings.time_step_s {
            self.grid_index += 1;
        }
        self.newmark.step(&mut self.system, &mut self.state, t_next);
        // Before the load is released at the exit: the force it left with.
        let s = &self.state;
        self.load_force_n = self.system.load_force_n(t_next, &s.q, &s.v, &s.a);
        if let Some(b) = landing {
            self.next_break += 1;
            // The equations change here (the load crosses a discontinuity,
            // or its force vanishes as it leaves): restart the acceleration
            // from them so the next step does not carry the old one.
            match b.enters {
                Some(region) => self.system.pin_region(Some(region)),
                None => self.system.release_load(),
            }
            if !self.is_finished() {
                self.state.recompute_acceleration(&mut self.system);
            }
            self.system.pin_region(None);
        }
        // Divergence, caught as it starts: the energy against the most a
        // moving weight could have put in (trapezoidal in time, 100 times
        // in amplitude to spare). The inertia terms may add some, not that.
        let norm = self.system.load_vector_norm(t_next);
        let weight = self.load.mass_kg * self.load.gravity_m_per_s2;
        self.energy_bound +=
            weight * 0.5 * (self.load_norm + norm) * (t_next - t_before) / std::f64::consts::SQRT_2;
        self.load_norm = norm;
        let energy = self.system.energy(&self.state.q, &self.state.v);
        let allowed = (DIVERGENCE_MARGIN * self.energy_bound).powi(2);
        if !allowed.is_finite() {
            return Err(TransitError::Overflow {
                force_n: weight,
                time_s: t_next,
            });
        }
        if !(energy <= allowed) {
            return Err(TransitError::Diverged {
                time_s: t_next,
                ratio: energy / (self.energy_bound * self.energy_bound),
            });
        }
        Ok(true)
    }
}

/// The whole history of one transit.
#[derive(Debug, Clone, PartialEq)]
pub struct TransitResult {
    pub load: MovingLoad,
    pub settings: TransitSettings,
    /// Coordinates per time: modes, or the free dofs of a mesh.
    pub dimension: usize,
    pub times_s: Vec<f64>,
    /// The coordinates q, `dimension` per time.
    pub displacements: Vec<f64>,
    /// q̇, `dimension` per time.
    pub velocities: Vec<f64>,
    pub muzzle: Vec<MuzzleSample>,
    /// The load's force on the beam at each time (0 after the exit).
    pub load_force_n: Vec<f64>,
    pub exit_index: usize,
    pub exit_time_s: f64,
}

/// Runs a transit on the modal model from rest to its end.
pub fn simulate(
    modes: &ModeSet,
    load: &MovingLoad,
    settings: &TransitSettings,
) -> Result<TransitResult, TransitError> {
    run_to_end(Transit::modal(modes, load, settings)?)
}

/// Runs any transit to its end, recording every step.
pub fn run_to_end<B: LoadBasis>(mut transit: Transit<B>) -> Result<TransitResult, TransitError> {
    let n = transit.system.dimension();
    let capacity = (transit.end_time_s / transit.settings.time_step_s).ceil() as usize + 2;
    let mut result = TransitResult {
        load: transit.load,
        settings: transit.settings,
        dimension: n,
        times_s: Vec::with_capacity(capacity),
        displacements: Vec::with_capacity(capacity * n),
        velocities: Vec::with_capacity(capacity * n),
        muzzle: Vec::with_capacity(capacity),
        load_force_n: Vec::with_capacity(capacity),
        exit_index: 0,
        exit_time_s: transit.exit_time_s,
    };
    let record = |t: &Transit<B>, r: &mut TransitResult| {
        r.times_s.push(t.state.t_s);
        r.displacements.extend_from_slice(&t.state.q);
        r.velocities.extend_from_slice(&t.state.v);
        r.muzzle.push(t.muzzle());
        r.load_force_n.push(t.load_force_n);
        if t.state.t_s == t.exit_time_s {
            r.exit_index = r.times_s.len() - 1;
        }
    };
    record(&transit, &mut result);
    while transit.step()? {
        record(&transit, &mut result);
    }
    Ok(result)
}

impl TransitResult {
    /// The muzzle as the load leaves it.
    pub fn exit(&self) -> ExitResponse {
        let m = self.muzzle[self.exit_index];
        ExitResponse {
            time_s: self.exit_time_s,
            deflection_m: m.deflection_m,
            slope_rad: m.slope_rad,
            velocity_m_per_s: m.velocity_m_per_s,
            load_speed_m_per_s: self.load.motion.speed_at_m_per_s(self.exit_time_s),
        }
    }

    /// The coordinates q at step `index`.
    pub fn coordinates(&self, index: usize) -> &[f64] {
        &self.displacements[index * self.dimension..(index + 1) * self.dimension]
    }

    /// q̇ at step `index`.
    pub fn coordinate_velocities(&self, index: usize) -> &[f64] {
        &self.velocities[index * self.dimension..(index + 1) * self.dimension]
    }

    /// q at any time within the transit, by cubic Hermite interpolation of
    /// (q, q̇) between the two steps around it (exact at the steps).
    pub fn coordinates_at_time(&self, t_s: f64) -> Vec<f64> {
        let last = self.times_s.len() - 1;
        if last == 0 {
            return self.coordinates(0).to_vec();
        }
        let t = t_s.clamp(self.times_s[0], self.times_s[last]);
        let k = self.times_s.partition_point(|&ti| ti <= t).clamp(1, last);
        let (t0, t1) = (self.times_s[k - 1], self.times_s[k]);
        let h = t1 - t0;
        let u = (t - t0) / h;
        let (h00, h10, h01, h11) = (
            (1.0 + 2.0 * u) * (1.0 - u) * (1.0 - u),
            u * (1.0 - u) * (1.0 - u),
            u * u * (3.0 - 2.0 * u),
            u * u * (u - 1.0),
        );
        let (q0, q1) = (self.coordinates(k - 1), self.coordinates(k));
        let (v0, v1) = (
            self.coordinate_velocities(k - 1),
            self.coordinate_velocities(k),
        );
        (0..self.dimension)
            .map(|i| h00 * q0[i] + h10 * h * v0[i] + h01 * q1[i] + h11 * h * v1[i])
            .collect()
    }

    /// The deflected shape at time t of a modal transit: (deflection, section
    /// rotation) at each x.
    pub fn shape_at(&self, modes: &ModeSet, t_s: f64, xs_m: &[f64]) -> Vec<(f64, f64)> {
        let q = self.coordinates_at_time(t_s);
        let mut values = vec![ModalValue::default(); modes.len()];
        xs_m.iter()
            .map(|&x| {
                modes.values_at(x, &mut values);
                values.iter().zip(&q).fold((0.0, 0.0), |(y, r), (v, qi)| {
                    (y + v.deflection * qi, r + v.rotation * qi)
                })
            })
            .collect()
    }

    /// The load's position at each recorded time (`None` once it has left).
    pub fn load_position_m(&self, index: usize) -> Option<f64> {
        (index <= self.exit_index).then(|| self.load.motion.position_m(self.times_s[index]))
    }
}

/// λ_I = |y_I − y_g| / |y_g| × 100 % (paper Eq. 38); `None` where y_g = 0.
pub fn inertia_coefficient_percent(inertial_m: f64, gravity_only_m: f64) -> Option<f64> {
    (gravity_only_m != 0.0).then(|| ((inertial_m - gravity_only_m) / gravity_only_m).abs() * 100.0)
}
