//! Small numerical tools the physics needs: Gauss–Legendre quadrature, a
//! bracketing root finder and the dot product of short vectors.

mod quadrature;
mod roots;
mod vector;

pub use quadrature::GaussLegendre;
pub use roots::brent;
pub use vector::{add_columns, dot};
