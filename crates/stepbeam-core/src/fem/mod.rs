//! The finite-element reference (docs/theory.md §5): Timoshenko beam elements for the
//! natural frequencies and, by direct Newmark integration, for the
//! moving-mass transit. An independent check of the transfer-matrix modes
//! and the modal transit, as the paper's ANSYS column was.

mod banded;
mod eigen;
mod element;
mod fields;
mod modal;
mod model;
mod transit;

pub use banded::{BandedCholesky, SymmetricBanded};
pub use eigen::{EigenError, Eigenpairs, count_below, lowest_eigenpairs};
pub use element::Element;
pub use modal::{FemModes, MAX_CONDITION, MAX_ROUND_OFF, fem_modes, highest_eigenvalue_bound};
pub use model::{
    DEFAULT_ELEMENTS_PER_SEGMENT, FemBeam, FemError, MAX_ELEMENTS, PlacedElement,
    elements_by_length,
};
pub use transit::{FemBasis, RayleighDamping, rayleigh_for, simulate, simulate_exit};
