//! Natural frequencies and modes of the finite-element beam: K φ = ω² M φ,
//! solved as the symmetric problem L⁻¹ K L⁻ᵀ v = ω² v with M = L Lᵀ.

use nalgebra::{DMatrix, SymmetricEigen};

use super::model::{FemBeam, FemError};
use crate::modal::rigid_body_mode_count;

/// The lowest modes of the finite-element model.
#[derive(Debug, Clone, PartialEq)]
pub struct FemModes {
    /// ω, lowest first; rigid-body modes exactly 0.
    pub omegas_rad_s: Vec<f64>,
    /// Mass-normalised shapes, one column per mode, in the reduced dofs.
    pub shapes: DMatrix<f64>,
}

impl FemModes {
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.omegas_rad_s
            .iter()
            .map(|w| w / std::f64::consts::TAU)
            .collect()
    }
}

pub fn fem_modes(model: &FemBeam, count: usize) -> Result<FemModes, FemError> {
    if count > model.size {
        return Err(FemError::TooFewDegreesOfFreedom {
            requested: count,
            available: model.size,
        });
    }
    let k = model.stiffness.to_dense();
    let m = model.mass.to_dense();
    let l = m.cholesky().ok_or(FemError::SingularMass)?.l();
    // A = L⁻¹ K L⁻ᵀ: two triangular solves (K symmetric).
    let x = l.solve_lower_triangular(&k).ok_or(FemError::SingularMass)?;
    let a = l
        .solve_lower_triangular(&x.transpose())
        .ok_or(FemError::SingularMass)?;
    let a = (&a + a.transpose()) * 0.5;
    let eigen = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..eigen.eigenvalues.len()).collect();
    order.sort_by(|&i, &j| eigen.eigenvalues[i].total_cmp(&eigen.eigenvalues[j]));
    let rigid = rigid_body_mode_count(model.supports);
    let mut omegas = Vec::with_capacity(count);
    let mut shapes = DMatrix::zeros(model.size, count);
    let lt = l.transpose();
    for (c, &i) in order.iter().take(count).enumerate() {
        // The element represents rigid motion exactly: its eigenvalue is 0 to rounding.
        omegas.push(if c < rigid {
            0.0
        } else {
            eigen.eigenvalues[i].max(0.0).sqrt()
        });
        let v = eigen.eigenvectors.column(i).into_owned();
        let phi = lt
            .solve_upper_triangular(&v)
            .ok_or(FemError::SingularMass)?;
        shapes.set_column(c, &phi);
    }
    Ok(FemModes {
        omegas_rad_s: omegas,
        shapes,
    })
}
