//! Small numerical tools the physics needs: Gauss–Legendre quadrature and a
//! bracketing root finder.

mod quadrature;
mod roots;

pub use quadrature::GaussLegendre;
pub use roots::brent;
