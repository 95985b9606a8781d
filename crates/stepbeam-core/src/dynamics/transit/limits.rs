//! How far a transit may go: its steps, its record, its work, the response
//! against the energy put in, the loads' coupling, a suspension's step.

/// The most time steps one transit may take (with its free vibration).
pub const MAX_STEPS: usize = 1_000_000;

/// The most memory one transit's record may take: its coordinates and
/// velocities at every step (1 GiB; a run keeps two, one per load model).
pub const MAX_RECORD_BYTES: f64 = (1u64 << 30) as f64;

/// The most work one transit may take, in coordinate-steps (steps × the
/// model's size): about a minute of integration.
pub const MAX_COORDINATE_STEPS: f64 = 2e9;

/// How far the response may exceed the energy the load can put in (see
/// [`Transit::step`]): 100 times in amplitude.
pub(super) const DIVERGENCE_MARGIN: f64 = 100.0;

/// The most the loads' inertia may add to the mass matrix, on its own
/// scale (`MovingMass::mass_coupling`): each solve loses that many times
/// double precision, 2·10⁻⁷ of the response here, under the six
/// significant digits the results are given to.
pub const MAX_MASS_COUPLING: f64 = 1e9;

/// The largest ω_s·Δt at which the sprung mass's own motion is followed:
/// the average acceleration rule's period error is (ωΔt)²/12, 2 % here.
pub const SUSPENSION_STEP: f64 = 0.5;
