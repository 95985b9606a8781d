//! Small numerical tools the physics needs: Gauss–Legendre quadrature, a
//! bracketing root finder, the dot product of short vectors, four
//! polynomials at once, four lanes of AVX2 arithmetic for the transit's
//! per-step kernels, and eight of AVX-512 for the modal analysis's.

#[cfg(target_arch = "x86_64")]
pub(crate) mod lanes;
mod lanewise;
mod quadrature;
mod roots;
mod vector;
#[cfg(target_arch = "x86_64")]
pub(crate) mod wide;

pub(crate) use lanewise::{InLanes, Lanes, Real, in_arrays, in_vectors, lane_matrix, lane_of};
pub use quadrature::GaussLegendre;
pub use roots::brent;
pub(crate) use roots::{Brent, BrentStep};
pub(crate) use vector::lanes_total;
pub(crate) use vector::{add_columns, dot, has_avx2_fma, has_avx512, horner_four};
