//! How strongly the loads couple to the beam: the load vector's size and
//! the mass the loads add on the beam's own scale (the transit's check
//! that double precision carries the solve).

use super::MovingMass;
use crate::dynamics::basis::{LoadBasis, Row};
use crate::numerics::dot;

/// The points [`MovingMass::most_coupled_point`] looks at, evenly along the
/// beam (and its end).
const COUPLING_SAMPLES: usize = 400;

/// rowᵀM⁻¹row.
fn mass_norm_squared<B: LoadBasis>(basis: &mut B, row: &[f64]) -> f64 {
    let mut solved = row.to_vec();
    basis.solve_mass(&mut solved);
    dot(row, &solved)
}

/// ‖N_w‖²_{M⁻¹} at the rows the basis last located, `row` the room for N_w.
fn located_norm_squared<B: LoadBasis>(basis: &mut B, row: &mut [f64]) -> f64 {
    row.fill(0.0);
    basis.scatter(Row::Deflection, 1.0, row);
    mass_norm_squared(basis, row)
}

impl<B: LoadBasis> MovingMass<B> {
    /// Σ m‖N_w(s)‖_{M⁻¹} over the loads at t (the sprung mass at its lead):
    /// with g, the most force-norm they can press with; 0 with none on.
    pub fn load_vector_norm(&mut self, t_s: f64) -> f64 {
        if self.at(t_s).is_none() {
            return 0.0;
        }
        if !self.general {
            return self.load.mass_kg * self.basis.deflection_norm();
        }
        // ‖Σ m_g N_g‖ ≤ Σ m_g‖N_g‖.
        let points: f64 = self
            .contacts
            .iter()
            .map(|(_, p)| p.mass_kg * p.deflection_norm)
            .sum();
        let sprung = match (self.load.sprung(), &self.spring_rows) {
            (Some(s), Some(rows)) => s.sprung_mass_kg * rows.norm,
            _ => 0.0,
        };
        points + sprung
    }

    /// Σ m‖N_w‖²_{M⁻¹} over the points that bear with inertia, as last
    /// located: what they add to the mass matrix, on its own scale. With
    /// M⁻¹ the scale, M + Σ m N_w N_wᵀ is conditioned at most one more than
    /// this, and every solve with it loses as many times double
    /// precision. 0 for a load without inertia. From the basis's norm, so a
    /// bound where that is one ([`Self::exact_mass_coupling`] is not);
    /// `load_norm` is the point mass's m‖N_w‖ where it bears alone.
    #[inline]
    pub fn mass_coupling(&self, load_norm: f64) -> f64 {
        if !self.inertial() {
            return 0.0;
        }
        if self.general {
            return self.contacts_coupling();
        }
        let m = self.load.mass_kg;
        if m > 0.0 {
            load_norm * load_norm / m
        } else {
            0.0
        }
    }

    /// [`Self::mass_coupling`] of the points bearing.
    fn contacts_coupling(&self) -> f64 {
        self.contacts
            .iter()
            .map(|(_, p)| p.mass_kg * p.deflection_norm * p.deflection_norm)
            .sum()
    }

    /// [`Self::mass_coupling`] with each ‖N_w‖²_{M⁻¹} = N_wᵀM⁻¹N_w solved
    /// for, at the rows the basis holds (the step's, where it steps one by
    /// one): what the check asks where the bound alone would refuse.
    pub fn exact_mass_coupling(&mut self) -> f64 {
        if !self.inertial() {
            return 0.0;
        }
        let mut row = vec![0.0; self.basis.dimension()];
        if !self.general {
            return self.load.mass_kg * located_norm_squared(&mut self.basis, &mut row);
        }
        let mut total = 0.0;
        for (_, p) in &self.contacts {
            row.fill(0.0);
            p.scatter(Row::Deflection, 1.0, &mut row);
            total += p.mass_kg * mass_norm_squared(&mut self.basis, &row);
        }
        total
    }

    /// Where on the beam its modal mass is least, and ‖N_w‖²_{M⁻¹} there
    /// (its reciprocal): the most a unit point mass couples, sought over
    /// `COUPLING_SAMPLES` (400) points and the beam's end. The rows are located
    /// afresh after.
    pub fn most_coupled_point(&mut self) -> (f64, f64) {
        let length_m = self.basis.length_m();
        let kinematics = self.load.kinematics;
        let mut row = vec![0.0; self.basis.dimension()];
        let mut most = (length_m, 0.0);
        for k in 0..=COUPLING_SAMPLES {
            let x_m = length_m * k as f64 / COUPLING_SAMPLES as f64;
            self.basis.locate(x_m, None, kinematics);
            let squared = located_norm_squared(&mut self.basis, &mut row);
            if squared > most.1 {
                most = (x_m, squared);
            }
        }
        self.located_for = None;
        most
    }
}
