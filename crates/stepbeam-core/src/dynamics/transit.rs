//! One transit of the load: Newmark from rest, the last loaded step landing
//! exactly on the exit time, then free vibration for as long as asked.
//! Generic over the basis that carries the load ([`LoadBasis`]): the modes
//! ([`ModalBasis`]), or the finite elements (`fem`).

use super::basis::{LoadBasis, MuzzleSample};
use super::load::{LoadModel, MovingLoad};
use super::modal_basis::ModalBasis;
use super::moving_mass::{Event, MovingMass, PlainStep, RUN_STEPS, Side};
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

/// The most the loads' inertia may add to the mass matrix, on its own
/// scale ([`MovingMass::mass_coupling`]): each solve loses that many times
/// double precision, 2·10⁻⁷ of the response here, under the six
/// significant digits the results are given to.
pub const MAX_MASS_COUPLING: f64 = 1e9;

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
        "at t = {} s the response is no longer a number: an input is beyond what double precision carries through the transit (a weight, a stiffness, or a suspension so soft that its static compression m_s·g/k overflows); no result is given",
        text::number(*time_s)
    )]
    NotFinite { time_s: f64 },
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
    #[error(
        "at x = {} m (t = {} s) the {} kg bearing on the beam add {} times the beam's own modal mass under them to the mass matrix, more than the {} up to which double precision still gives the response to six significant digits: its numbers would be rounding noise. Use at most {} kg in all: that much keeps within the limit anywhere on this beam (the modal mass is least at x = {} m; fewer modes or elements raise it)",
        text::number(*x_m),
        text::number(*time_s),
        text::number(*mass_kg),
        text::number(*coupling),
        text::number(MAX_MASS_COUPLING),
        text::number(*largest_mass_kg),
        text::number(*most_coupled_x_m)
    )]
    IllConditioned {
        /// The masses bearing on the beam, in all.
        mass_kg: f64,
        /// Σ m‖N_w‖²_{M⁻¹} there.
        coupling: f64,
        x_m: f64,
        time_s: f64,
        /// The largest point mass within the limit anywhere on the beam.
        largest_mass_kg: f64,
        /// Where the beam's modal mass is least.
        most_coupled_x_m: f64,
    },
    #[error("there are no modes to integrate")]
    NoModes,
    #[error(
        "the sprung mass's own frequency √(k/m_s) = {} Hz needs Δt ≤ {} s to be followed (ω·Δt ≤ {SUSPENSION_STEP}, {} steps a period), and Δt = {} s is longer; use a smaller time step, or a softer suspension",
        text::number(*frequency_hz),
        text::number(*largest_time_step_s),
        (std::f64::consts::TAU / SUSPENSION_STEP).floor(),
        text::number(*time_step_s)
    )]
    SuspensionUnresolved {
        frequency_hz: f64,
        time_step_s: f64,
        largest_time_step_s: f64,
    },
    #[error(
        "Newmark β = {}, γ = {} is only conditionally stable, and a sprung mass adds a frequency (its wheel hop) the check of the time step does not bound; use β = 0.25, γ = 0.5 (the average acceleration rule, stable for every time step) with a suspension",
        text::number(*beta),
        text::number(*gamma)
    )]
    SuspensionNeedsStableScheme { beta: f64, gamma: f64 },
}

/// The largest ω_s·Δt at which the sprung mass's own motion is followed:
/// the average acceleration rule's period error is (ωΔt)²/12, 2 % here.
pub const SUSPENSION_STEP: f64 = 0.5;

/// Refuses a suspension the time grid cannot follow.
fn check_suspension(
    suspension: &super::load::Suspension,
    settings: &TransitSettings,
) -> Result<(), TransitError> {
    let newmark = settings.newmark;
    if !newmark.is_unconditionally_stable() {
        return Err(TransitError::SuspensionNeedsStableScheme {
            beta: newmark.beta,
            gamma: newmark.gamma,
        });
    }
    let omega = suspension.frequency_rad_s();
    if !(omega * settings.time_step_s <= SUSPENSION_STEP) {
        return Err(TransitError::SuspensionUnresolved {
            frequency_hz: omega / std::f64::consts::TAU,
            time_step_s: settings.time_step_s,
            largest_time_step_s: SUSPENSION_STEP / omega,
        });
    }
    Ok(())
}

/// [`Transit::coupling_norm_limit`] for `load`.
fn coupling_norm_limit(load: &MovingLoad) -> f64 {
    if load.model != LoadModel::Inertial {
        return f64::INFINITY;
    }
    let least = load
        .bearing_masses()
        .map(|(_, m)| m)
        .filter(|&m| m > 0.0)
        .fold(f64::INFINITY, f64::min);
    MAX_MASS_COUPLING * least
}

/// The landings of the time grid: each event's time, in order, those
/// closer than [`MERGED_GAP`] Δt merged into one (at the lead's exit where
/// that is one of them, so that the exit lands exactly); and the list of
/// every event, in that order, into which the breaks' ranges point.
fn landing_times<B: LoadBasis>(
    system: &MovingMass<B>,
    load: &MovingLoad,
    exit_time_s: f64,
    time_step_s: f64,
) -> (Vec<Break>, Vec<Event>) {
    let start = load.motion.start_position_m();
    let mut timed: Vec<(f64, Event)> = system
        .landings()
        .into_iter()
        .filter(|&(x, _)| x > start)
        .filter_map(|(x, event)| {
            let t = if event == Event::Leaves(0) {
                Some(exit_time_s)
            } else {
                load.motion.arrival_time_s(x)
            };
            t.map(|t| (t, event))
        })
        .collect();
    timed.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut breaks: Vec<Break> = Vec::with_capacity(timed.len());
    for (k, &(t, event)) in timed.iter().enumerate() {
        match breaks.last_mut() {
            Some(b) if t - b.time_s <= MERGED_GAP * time_step_s => {
                b.events.end = k + 1;
                if event == Event::Leaves(0) {
                    b.time_s = t;
                }
            }
            _ => breaks.push(Break {
                time_s: t,
                events: k..k + 1,
            }),
        }
    }
    (breaks, timed.into_iter().map(|(_, event)| event).collect())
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
#[derive(Debug, Clone, PartialEq)]
struct Break {
    time_s: f64,
    /// What happens then (a load enters, leaves, crosses a discontinuity):
    /// this range of the transit's list of events (one list for all the
    /// breaks, not one each: a study builds millions of transits).
    events: std::ops::Range<usize>,
}

/// A stepping transit, for callers that advance it themselves (the window's
/// simulation thread); [`simulate`] runs one to the end.
///
/// The time grid lands exactly on the exit and on every crossing of a
/// discontinuity of the model (a step in the beam, where φ″ jumps with EI; a
/// mesh node), by every load, and where a follower enters or leaves: a step
/// straddling a jump would lose an order of accuracy. The step that ends on
/// a crossing sees the region being left; the acceleration is then
/// recomputed in the region entered.
pub struct Transit<B: LoadBasis> {
    system: MovingMass<B>,
    load: MovingLoad,
    settings: TransitSettings,
    newmark: Newmark,
    state: NewmarkState,
    /// When the lead leaves the beam: the exit the results are read at.
    exit_time_s: f64,
    /// When the last load leaves it.
    release_time_s: f64,
    end_time_s: f64,
    breaks: Vec<Break>,
    /// Every break's events, in order.
    events: Vec<Event>,
    next_break: usize,
    /// Whether the last step landed on the lead's exit.
    landed_on_exit: bool,
    /// The index k of the last point of the grid kΔt reached: times come
    /// from the count, not a running sum, so that they print as 0.8 and not
    /// 0.799299999999956. A crossing between two grid points is a point of
    /// its own, and the step after it returns to the grid.
    grid_index: u64,
    grid: Grid,
    /// Each load's force on the beam at the current time (0 off it).
    load_forces_n: Vec<f64>,
    /// ∫ g Σ m‖N(s)‖ dt / √2 so far: the most √energy moving weights can
    /// have put in.
    energy_bound: f64,
    /// Σ m‖N(s)‖ at the current time.
    load_norm: f64,
    /// The load vector's norm² past which its mass coupling may pass
    /// [`MAX_MASS_COUPLING`]: Σ m‖N_w‖² ≤ (Σ m‖N_w‖)²/m_least, so below
    /// MAX_MASS_COUPLING·m_least it cannot; ∞ for a load without inertia.
    coupling_norm_limit: f64,
    /// A run's times and what each step of it read ([`Self::run_plain`]),
    /// allocated once.
    run_times: Vec<f64>,
    run_steps: Vec<PlainStep>,
}

/// A step shorter than this share of Δt is merged into the one before:
/// a step of 10⁻⁸ Δt gains nothing and costs Newmark's acceleration its
/// digits (it divides a difference of displacements by Δt²).
const MERGED_GAP: f64 = 1e-6;

/// The k-th point of the grid kΔt. Where Δt divides a second (1/Δt a whole
/// number n, as for 0.2 ms) it is k/n, the double nearest the decimal time,
/// which prints as written (0.0006, where 3 × 0.0002 gives
/// 0.0006000000000000001); else kΔt.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Grid {
    /// k/n for 1/Δt = n.
    PerSecond(f64),
    /// kΔt.
    Step(f64),
}

impl Grid {
    fn new(time_step_s: f64) -> Grid {
        let per_second = (1.0 / time_step_s).round();
        if per_second >= 1.0 && (per_second * time_step_s - 1.0).abs() <= 1e-12 {
            Grid::PerSecond(per_second)
        } else {
            Grid::Step(time_step_s)
        }
    }

    fn time_s(self, k: u64) -> f64 {
        match self {
            Grid::PerSecond(n) => k as f64 / n,
            Grid::Step(dt) => k as f64 * dt,
        }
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
        let as_point;
        let load = if load.patch_shorter_than_a_step(length_m, settings.time_step_s) {
            as_point = load.as_point();
            &as_point
        } else {
            load
        };
        let exit_time_s = load
            .exit_time_s(length_m)
            .ok_or(TransitError::NeverExits { length_m })?;
        let release_time_s = load
            .release_time_s(length_m)
            .ok_or(TransitError::NeverExits {
                length_m: length_m + load.train_length_m(),
            })?
            .max(exit_time_s);
        let end_time_s = release_time_s + settings.free_vibration_s;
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
        if let Some(suspension) = load.sprung() {
            check_suspension(suspension, settings)?;
        }
        let dimension = basis.dimension();
        let mut system = MovingMass::new(basis, load.clone());
        let (breaks, events) = landing_times(&system, load, exit_time_s, settings.time_step_s);
        let steps = step_bound(end_time_s, settings.time_step_s, breaks.len());
        if steps.is_nan() || steps > MAX_STEPS as f64 {
            return Err(TransitError::TooManySteps { steps });
        }
        // Estimated before anything is allocated: q and q̇ per step, plus
        // the muzzle, the force and the time.
        let bytes = steps * (2.0 * dimension as f64 + 5.0 + system.load_count() as f64) * 8.0;
        if bytes > MAX_RECORD_BYTES || steps * dimension as f64 > MAX_COORDINATE_STEPS {
            return Err(TransitError::TooLarge {
                steps,
                dimension,
                bytes,
                crossings: breaks.len(),
            });
        }
        let mut state = NewmarkState::at_rest(&mut system, 0.0);
        if let Some(suspension) = load.sprung() {
            // The sprung mass starts at rest on its spring, compressed by
            // its weight: it enters the beam as a vehicle rolls on, not
            // dropped onto it.
            let droop = load
                .droop
                .as_ref()
                .map_or(0.0, |d| d.at(load.motion.start_position_m()).deflection_m);
            state.q[dimension] = suspension.sprung_mass_kg * load.transverse_gravity_m_per_s2()
                / suspension.stiffness_n_per_m
                + droop;
            state.recompute_acceleration(&mut system);
        }
        let mut load_forces_n = vec![0.0; system.load_count()];
        system.load_forces_n(0.0, &state.q, &state.v, &state.a, &mut load_forces_n);
        let load_norm = system.load_vector_norm(0.0);
        let full_dimension = system.dimension();
        Ok(Transit {
            system,
            load: load.clone(),
            settings: *settings,
            newmark: Newmark::new(settings.newmark, full_dimension),
            state,
            exit_time_s,
            release_time_s,
            end_time_s,
            breaks,
            events,
            next_break: 0,
            landed_on_exit: false,
            grid_index: 0,
            grid: Grid::new(settings.time_step_s),
            load_forces_n,
            energy_bound: 0.0,
            load_norm,
            coupling_norm_limit: coupling_norm_limit(load),
            run_times: Vec::with_capacity(RUN_STEPS),
            run_steps: vec![PlainStep::default(); RUN_STEPS],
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

    /// When the last load leaves the beam (the lead's exit with no followers).
    pub fn release_time_s(&self) -> f64 {
        self.release_time_s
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

    /// Every load's position now, the lead first (`None` off the beam).
    pub fn load_positions_m(&self) -> Vec<Option<f64>> {
        self.system.positions_m(self.state.t_s)
    }

    /// The loads' force on the beam now (0 once they have left).
    pub fn load_force_n(&self) -> f64 {
        self.load_forces_n.iter().sum()
    }

    /// Each load's force on the beam now, the lead first.
    pub fn load_forces_n(&self) -> &[f64] {
        &self.load_forces_n
    }

    /// The sprung mass's displacement z along y, where there is one.
    pub fn sprung_displacement_m(&self) -> Option<f64> {
        let n = self.system.basis().dimension();
        self.load.sprung().map(|_| self.state.q[n])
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

    /// The most states a run to the end records.
    fn step_bound(&self) -> usize {
        step_bound(
            self.end_time_s,
            self.settings.time_step_s,
            self.breaks.len(),
        ) as usize
    }

    fn next_grid_time_s(&self) -> f64 {
        self.grid.time_s(self.grid_index + 1)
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
            .is_some_and(|b| b.time_s == t_next);
        // A step ending on a landing sees the side it leaves.
        if landing {
            self.system.set_side(Some(Side::Before));
        }
        if t_next >= self.next_grid_time_s() - MERGED_GAP * self.settings.time_step_s {
            self.grid_index += 1;
        }
        self.newmark.step(&mut self.system, &mut self.state, t_next);
        self.landed_on_exit = false;
        let (norm, energy) = if landing {
            // Before a load is released at its exit: the force it left with.
            let s = &self.state;
            self.system
                .load_forces_n(t_next, &s.q, &s.v, &s.a, &mut self.load_forces_n);
            // The equations change here (a load crosses a discontinuity,
            // enters, or leaves): restart the acceleration from them so the
            // next step does not carry the old one.
            let events = self.breaks[self.next_break].events.clone();
            for &event in &self.events[events.clone()] {
                self.system.apply(event);
                self.landed_on_exit |= event == Event::Leaves(0);
            }
            self.next_break += 1;
            self.system.set_side(Some(Side::After));
            // A point crossing a jump of the centreline's slope takes its
            // impulse, on the side it enters.
            for &event in &self.events[events] {
                let s = &mut self.state;
                self.system.cross(t_next, event, &s.q, &mut s.v);
            }
            if !self.is_finished() {
                self.state.recompute_acceleration(&mut self.system);
            }
            self.system.set_side(None);
            let energy = self.system.energy(&self.state.q, &self.state.v);
            (self.system.load_vector_norm(t_next), energy)
        } else {
            let s = &self.state;
            self.system
                .after_step(t_next, (&s.q, &s.v, &s.a), &mut self.load_forces_n)
        };
        self.check_step(t_before, t_next, norm, energy)?;
        Ok(true)
    }

    /// The checks after a step from `t_before` to `t_next` that left the
    /// load vector's norm `norm` and the beam's energy `energy`: divergence,
    /// caught as it starts (the energy against the most a moving weight
    /// could have put in, trapezoidal in time, 100 times in amplitude to
    /// spare; the inertia terms may add some, not that), numbers that are
    /// no longer numbers, and a load whose inertia swamps the beam's.
    fn check_step(
        &mut self,
        t_before: f64,
        t_next: f64,
        norm: f64,
        energy: f64,
    ) -> Result<(), TransitError> {
        let g = self.system.transverse_gravity_m_per_s2();
        self.energy_bound +=
            g * 0.5 * (self.load_norm + norm) * (t_next - t_before) / std::f64::consts::SQRT_2;
        self.load_norm = norm;
        let allowed = (DIVERGENCE_MARGIN * self.energy_bound).powi(2);
        if !allowed.is_finite() {
            return Err(TransitError::Overflow {
                force_n: self.load.total_mass_kg() * g,
                time_s: t_next,
            });
        }
        if energy.is_nan() {
            return Err(TransitError::NotFinite { time_s: t_next });
        }
        if !(energy <= allowed) {
            return Err(TransitError::Diverged {
                time_s: t_next,
                ratio: energy / (self.energy_bound * self.energy_bound),
            });
        }
        if norm * norm > self.coupling_norm_limit {
            return self.check_mass_coupling(norm, t_next);
        }
        Ok(())
    }

    /// Refuses a load whose inertia swamps the beam's at t_next, its load
    /// vector's norm `norm` past [`Self::coupling_norm_limit`]: the
    /// coupling from the basis's norm, then solved for where that is a
    /// bound (such a basis steps one by one, so its rows are the step's).
    #[cold]
    #[inline(never)]
    fn check_mass_coupling(&mut self, norm: f64, t_next: f64) -> Result<(), TransitError> {
        let bound = self.system.mass_coupling(norm);
        if !(bound > MAX_MASS_COUPLING) {
            return Ok(());
        }
        let coupling = if self.system.basis().deflection_norm_is_exact() {
            bound
        } else {
            self.system.exact_mass_coupling()
        };
        if !(coupling > MAX_MASS_COUPLING) {
            return Ok(());
        }
        let (most_coupled_x_m, norm_squared) = self.system.most_coupled_point();
        Err(TransitError::IllConditioned {
            mass_kg: self.load.bearing_masses().map(|(_, m)| m).sum(),
            coupling,
            x_m: self
                .load
                .motion
                .position_m(t_next)
                .min(self.system.basis().length_m()),
            time_s: t_next,
            largest_mass_kg: MAX_MASS_COUPLING / norm_squared,
            most_coupled_x_m,
        })
    }

    /// The plain steps ahead — points of the grid before the next landing
    /// and the end, all of the first one's Newmark constants — in one call
    /// where the system runs them ([`MovingMass::run_plain`]), each into
    /// `record` as a step taken alone would go: the same numbers as
    /// [`Self::step`] one by one, without its bookkeeping between them. The
    /// number run; 0 where the steps go one by one.
    fn run_plain(&mut self, record: &mut impl Record) -> Result<usize, TransitError> {
        let dt = self.settings.time_step_s;
        let target = self
            .breaks
            .get(self.next_break)
            .map_or(self.end_time_s, |b| b.time_s);
        let mut t_before = self.state.t_s;
        let first = self.next_grid_time_s();
        // Where `step` would land on a break.
        let plain = |t: f64| target - t > MERGED_GAP * dt;
        if !(plain(first) && self.system.runs_plain()) {
            return Ok(0);
        }
        // The first step makes its constants where its length is new (the
        // step back onto the grid after a crossing, or the first of all),
        // as `step` would; the run ends where a step would make others.
        let constants = self.newmark.constants_for(first - t_before);
        self.run_times.clear();
        self.run_times.push(first);
        let mut previous = first;
        while self.run_times.len() < RUN_STEPS {
            let t = self
                .grid
                .time_s(self.grid_index + 1 + self.run_times.len() as u64);
            if !plain(t) || !self.newmark.holds_constants_for(t - previous) {
                break;
            }
            self.run_times.push(t);
            previous = t;
        }
        let count = self.run_times.len();
        let n = self.system.basis().dimension();
        let s = &mut self.state;
        let ran = self.system.run_plain(
            &self.run_times,
            &constants,
            (&mut s.q, &mut s.v, &mut s.a),
            record.run_room(count, n),
            &mut self.run_steps[..count],
        );
        if !ran {
            record.run_refused(count, n);
            return Ok(0);
        }
        // A run is the single point mass's: its force is the loads' total.
        debug_assert_eq!(self.load_forces_n.len(), 1);
        for j in 0..count {
            let (t, step) = (self.run_times[j], self.run_steps[j]);
            self.check_step(t_before, t, step.load_norm, step.energy)?;
            t_before = t;
            self.load_forces_n[0] = step.force_n;
            record.run_step(t, &step);
        }
        self.state.t_s = t_before;
        self.grid_index += count as u64;
        self.landed_on_exit = false;
        Ok(count)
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
    /// The loads' force on the beam at each time (0 after the exit).
    pub load_force_n: Vec<f64>,
    /// The loads that bear (the lead and its followers).
    pub loads: usize,
    /// Each load's force, `loads` per time, the lead first (with its
    /// sprung mass's force).
    pub bearing_forces_n: Vec<f64>,
    /// The sprung mass's displacement z along y at each time, where there
    /// is one (else empty).
    pub sprung_displacement_m: Vec<f64>,
    pub exit_index: usize,
    pub exit_time_s: f64,
}

/// The most states a transit to `end_time_s` records: the grid's points,
/// the start, and one more for every landing (a crossing, an entry or an
/// exit off the grid).
fn step_bound(end_time_s: f64, time_step_s: f64, landings: usize) -> f64 {
    (end_time_s / time_step_s).ceil() + 1.0 + landings as f64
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
pub fn run_to_end<B: LoadBasis>(transit: Transit<B>) -> Result<TransitResult, TransitError> {
    run_to_end_with(transit, true)
}

/// [`run_to_end`], its plain steps run together where `plain_runs`, else
/// one by one (what the tests hold the runs to).
fn run_to_end_with<B: LoadBasis>(
    transit: Transit<B>,
    plain_runs: bool,
) -> Result<TransitResult, TransitError> {
    let n = transit.system.basis().dimension();
    let loads = transit.system.load_count();
    // The bound the transit was checked against: every landing off the
    // grid adds a step, and a record that outgrew its capacity would be
    // copied over again.
    let capacity = transit.step_bound();
    let mut result = TransitResult {
        load: transit.load.clone(),
        settings: transit.settings,
        dimension: n,
        times_s: Vec::with_capacity(capacity),
        displacements: Vec::with_capacity(capacity * n),
        velocities: Vec::with_capacity(capacity * n),
        muzzle: Vec::with_capacity(capacity),
        load_force_n: Vec::with_capacity(capacity),
        loads,
        bearing_forces_n: Vec::with_capacity(capacity * loads),
        sprung_displacement_m: Vec::new(),
        exit_index: 0,
        exit_time_s: transit.exit_time_s,
    };
    drive(transit, plain_runs, &mut result)?;
    Ok(result)
}

/// Runs `transit` to its end, as [`simulate`] does, keeping only the
/// muzzle at exit: what a study reads of it, with no history recorded.
pub fn simulate_exit(
    modes: &ModeSet,
    load: &MovingLoad,
    settings: &TransitSettings,
) -> Result<ExitResponse, TransitError> {
    run_to_exit(Transit::modal(modes, load, settings)?)
}

/// Any transit to its end (every step of [`run_to_end`], every check),
/// keeping only the muzzle at exit.
pub fn run_to_exit<B: LoadBasis>(transit: Transit<B>) -> Result<ExitResponse, TransitError> {
    let (load, exit_time_s) = (transit.load.clone(), transit.exit_time_s);
    let mut record = ExitRecord {
        exit: transit.muzzle(),
        run_q: Vec::new(),
        run_v: Vec::new(),
    };
    drive(transit, true, &mut record)?;
    Ok(exit_response(&load, exit_time_s, record.exit))
}

/// The steps of `transit` to its end, each into `record` (the state it
/// starts from first).
fn drive<B: LoadBasis>(
    mut transit: Transit<B>,
    plain_runs: bool,
    record: &mut impl Record,
) -> Result<(), TransitError> {
    record.step(&transit);
    loop {
        if plain_runs && transit.run_plain(record)? > 0 {
            continue;
        }
        if !transit.step()? {
            break;
        }
        record.step(&transit);
    }
    Ok(())
}

/// Where a transit's steps go: the whole history ([`TransitResult`]), or
/// only the muzzle at exit ([`ExitRecord`]).
trait Record {
    /// A step taken alone (or the start): the transit as it ends.
    fn step<B: LoadBasis>(&mut self, transit: &Transit<B>);
    /// Room for the q and q̇ of the `count` steps of a run, n values each,
    /// which the basis writes.
    fn run_room(&mut self, count: usize, n: usize) -> (&mut [f64], &mut [f64]);
    /// The basis refused the run: the room made for it is taken back.
    fn run_refused(&mut self, count: usize, n: usize);
    /// One step of a run, its q and q̇ written, at time t.
    fn run_step(&mut self, t_s: f64, step: &PlainStep);
}

impl Record for TransitResult {
    fn step<B: LoadBasis>(&mut self, t: &Transit<B>) {
        let n = self.dimension;
        self.times_s.push(t.state.t_s);
        self.displacements.extend_from_slice(&t.state.q[..n]);
        self.velocities.extend_from_slice(&t.state.v[..n]);
        self.muzzle.push(t.muzzle());
        self.load_force_n.push(t.load_force_n());
        self.bearing_forces_n.extend_from_slice(&t.load_forces_n);
        if let Some(z) = t.sprung_displacement_m() {
            self.sprung_displacement_m.push(z);
        }
        if t.landed_on_exit {
            self.exit_index = self.times_s.len() - 1;
        }
    }

    fn run_room(&mut self, count: usize, n: usize) -> (&mut [f64], &mut [f64]) {
        let start = self.displacements.len();
        self.displacements.resize(start + count * n, 0.0);
        self.velocities.resize(start + count * n, 0.0);
        (
            &mut self.displacements[start..],
            &mut self.velocities[start..],
        )
    }

    fn run_refused(&mut self, count: usize, n: usize) {
        for x in [&mut self.displacements, &mut self.velocities] {
            x.truncate(x.len() - count * n);
        }
    }

    // Inlined into the run's loop, as the pushes were before a record
    // took them (called apart, they cost some 10 instructions a step more).
    #[inline(always)]
    fn run_step(&mut self, t_s: f64, step: &PlainStep) {
        self.times_s.push(t_s);
        self.muzzle.push(step.muzzle);
        self.load_force_n.push(step.force_n);
        self.bearing_forces_n.push(step.force_n);
    }
}

/// The muzzle as the load left it, and the room a run writes its steps
/// into (reused by every run).
struct ExitRecord {
    exit: MuzzleSample,
    run_q: Vec<f64>,
    run_v: Vec<f64>,
}

impl Record for ExitRecord {
    fn step<B: LoadBasis>(&mut self, t: &Transit<B>) {
        // As the history's exit index: the last step that landed on it.
        if t.landed_on_exit {
            self.exit = t.muzzle();
        }
    }

    fn run_room(&mut self, count: usize, n: usize) -> (&mut [f64], &mut [f64]) {
        self.run_q.resize(count * n, 0.0);
        self.run_v.resize(count * n, 0.0);
        (&mut self.run_q, &mut self.run_v)
    }

    fn run_refused(&mut self, _count: usize, _n: usize) {}

    fn run_step(&mut self, _t_s: f64, _step: &PlainStep) {}
}

/// The exit response of `load` leaving at t with the muzzle `m`.
fn exit_response(load: &MovingLoad, exit_time_s: f64, m: MuzzleSample) -> ExitResponse {
    ExitResponse {
        time_s: exit_time_s,
        deflection_m: m.deflection_m,
        slope_rad: m.slope_rad,
        velocity_m_per_s: m.velocity_m_per_s,
        load_speed_m_per_s: load.motion.speed_at_m_per_s(exit_time_s),
    }
}

impl TransitResult {
    /// The muzzle as the load leaves it.
    pub fn exit(&self) -> ExitResponse {
        exit_response(&self.load, self.exit_time_s, self.muzzle[self.exit_index])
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

    /// The sprung mass's displacement from where it started on its spring
    /// at any time within the transit (linear between steps), where there
    /// is one.
    pub fn sprung_displacement_at(&self, t_s: f64) -> Option<f64> {
        let z = &self.sprung_displacement_m;
        let (first, last) = (*z.first()?, z.len() - 1);
        let t = t_s.clamp(self.times_s[0], self.times_s[last]);
        let k = self
            .times_s
            .partition_point(|&ti| ti <= t)
            .clamp(1, last.max(1));
        if last == 0 {
            return Some(0.0);
        }
        let (t0, t1) = (self.times_s[k - 1], self.times_s[k]);
        let u = if t1 > t0 { (t - t0) / (t1 - t0) } else { 1.0 };
        Some(z[k - 1] + u * (z[k] - z[k - 1]) - first)
    }

    /// Where each load bears at step `index` and with what force, for the
    /// loads pressing on the beam then: (x, N).
    pub fn bearing_at(&self, index: usize) -> Vec<(f64, f64)> {
        let s = self.load.motion.position_m(self.times_s[index]);
        let forces = &self.bearing_forces_n[index * self.loads..(index + 1) * self.loads];
        self.load
            .bearing_masses()
            .zip(forces)
            .filter(|(_, f)| **f != 0.0)
            .map(|((d, _), f)| (s - d, *f))
            .collect()
    }
}

/// λ_I = |y_I − y_g| / |y_g| × 100 % (paper Eq. 38); `None` where y_g = 0.
pub fn inertia_coefficient_percent(inertial_m: f64, gravity_only_m: f64) -> Option<f64> {
    (gravity_only_m != 0.0).then(|| ((inertial_m - gravity_only_m) / gravity_only_m).abs() * 100.0)
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::dynamics::{Follower, Kinematics, LoadModel, LoadMotion, Suspension};
    use crate::model::{Beam, BeamTheory};
    use crate::statics::SelfWeight;

    /// Loads that take each branch of the plain run: the paper's, without
    /// inertia, on the centreline, accelerating from a standstill with a
    /// mass of its own, over the droop of the self-weight, damped and
    /// followed after the exit, and on a time step whose grid misses the
    /// crossings, with other Newmark constants.
    fn cases(beam: &Beam) -> Vec<(&'static str, MovingLoad, TransitSettings)> {
        let paper = MovingLoad::paper();
        let default = TransitSettings::default();
        let mut centreline = paper.clone();
        centreline.kinematics = Kinematics::Centreline;
        let mut accelerating = paper.clone();
        accelerating.motion = LoadMotion::uniform(0.0, 0.0, 1.25e4);
        accelerating.mass_kg = 40.0;
        let drooped = MovingLoad {
            self_weight: true,
            droop: Some(Arc::new(
                SelfWeight::new(beam, BeamTheory::Timoshenko, 9.81).expect("droop"),
            )),
            ..paper.clone()
        };
        let damped = TransitSettings {
            damping_ratio: 0.02,
            free_vibration_s: 0.01,
            ..default
        };
        let off_grid = TransitSettings {
            time_step_s: 1.7e-4,
            newmark: NewmarkParameters {
                beta: 0.3025,
                gamma: 0.6,
            },
            ..default
        };
        vec![
            ("the paper's", paper.clone(), default),
            (
                "gravity-only",
                paper.with_model(LoadModel::GravityOnly),
                default,
            ),
            ("centreline", centreline, default),
            ("accelerating", accelerating, default),
            ("over the droop", drooped, default),
            ("damped, then free", paper.clone(), damped),
            ("off the grid", paper, off_grid),
        ]
    }

    #[test]
    fn a_run_of_plain_steps_is_the_steps_one_by_one_to_the_bit() {
        let beam = Beam::paper_table1();
        // 4, 8, 12 and 16 modes take the kernel that holds the state in
        // registers; 3 and 6 the single step's calls one after another.
        for count in [3, 4, 6, 8, 12, 16] {
            for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
                let modes = ModeSet::compute(&beam, theory, count).expect("modes");
                for (name, load, settings) in cases(&beam) {
                    let transit = || Transit::modal(&modes, &load, &settings).expect("transit");
                    let together = run_to_end_with(transit(), true).expect("transit");
                    let one_by_one = run_to_end_with(transit(), false).expect("transit");
                    // Debug prints each number to its last bit, and −0 apart.
                    assert_eq!(
                        format!("{together:?}"),
                        format!("{one_by_one:?}"),
                        "{name}, {count} modes, {}",
                        theory.name()
                    );
                    // And the runs did run, the first from the start.
                    let mut stepping = transit();
                    let mut record = run_to_end_with(transit(), true).expect("transit");
                    let steps = stepping.run_plain(&mut record).expect("run");
                    assert!(steps > 10, "{name}, {count} modes: {steps} steps run");
                }
            }
        }
    }

    /// A study's transit keeps only the muzzle at exit: it is the whole
    /// record's exit to the bit, for every case above, a train of loads, a
    /// sprung mass and a patch, on the modes (run together and one by one)
    /// and on the elements.
    #[test]
    fn the_exit_kept_alone_is_the_whole_record_s() {
        let beam = Beam::paper_table1();
        let mut cases = cases(&beam);
        let paper = MovingLoad::paper();
        let default = TransitSettings::default();
        let train = MovingLoad {
            followers: vec![Follower {
                offset_m: 0.7,
                mass_kg: 3.0,
            }],
            ..paper.clone()
        };
        let sprung = MovingLoad {
            suspension: Suspension {
                sprung_mass_kg: 2.0,
                stiffness_n_per_m: 4e5,
                damping_n_s_per_m: 50.0,
            },
            ..paper.clone()
        };
        let patch = MovingLoad {
            contact_length_m: 0.05,
            ..paper.clone()
        };
        cases.extend([
            ("a train", train, default),
            ("sprung", sprung, default),
            ("a patch", patch, default),
        ]);
        let mesh = crate::fem::FemBeam::new(&beam, BeamTheory::Timoshenko, 4).expect("mesh");
        for count in [3, 8] {
            for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
                let modes = ModeSet::compute(&beam, theory, count).expect("modes");
                for (name, load, settings) in &cases {
                    let transit = || Transit::modal(&modes, load, settings).expect("transit");
                    let alone = simulate_exit(&modes, load, settings).expect("transit");
                    let whole = run_to_end_with(transit(), true).expect("transit").exit();
                    let one_by_one = run_to_end_with(transit(), false).expect("transit").exit();
                    let what = format!("{name}, {count} modes, {}", theory.name());
                    assert_eq!(format!("{alone:?}"), format!("{whole:?}"), "{what}");
                    assert_eq!(format!("{alone:?}"), format!("{one_by_one:?}"), "{what}");
                    // The exit is the load's, not the start's.
                    assert!(alone.deflection_m != 0.0 && alone.time_s > 0.0, "{what}");
                }
            }
        }
        for (name, load, settings) in &cases[..2] {
            let alone = crate::fem::simulate_exit(&mesh, load, settings).expect("transit");
            let whole = crate::fem::simulate(&mesh, load, settings).expect("transit");
            assert_eq!(
                format!("{alone:?}"),
                format!("{:?}", whole.exit()),
                "{name}, elements"
            );
        }
    }
}
