//! Free vibration by the transfer matrix method (SPEC §2): the closed-form
//! field matrix of each segment, the Wittrick–Williams count that finds every
//! natural frequency exactly once, and mass-normalised mode shapes evaluated
//! from the state vector.

mod field;
mod rigid;
mod search;
mod shapes;
mod stiffness;
mod transfer_sweep;
mod wittrick_williams;

pub use field::{FieldEquations, Propagation, TabulatedWaves, Waves};
pub use rigid::{rigid_body_mode_count, rigid_body_motions};
pub use search::natural_frequencies;
pub use shapes::{Location, ModalValue, Mode, ModeSet};
pub use stiffness::{PieceStiffness, longest_piece_without_clamped_modes_m};
pub use transfer_sweep::boundary_determinant;
pub use wittrick_williams::{Discretization, MAX_PIECES, SegmentPieces};

/// The most modes the program computes for one beam.
pub const MAX_MODES: usize = 100;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModalError {
    #[error(
        "{requested} modes of this beam need a finer subdivision than the program supports; ask for fewer modes"
    )]
    TooFine { requested: usize },
    #[error("mode {mode} could not be resolved: {reason}")]
    NotResolved { mode: usize, reason: String },
}
