//! The single point mass's path: its terms in the effective solve, its
//! force on the beam and what it reads back, where the load is one point.

use super::{AtLoad, MovingMass};
use crate::dynamics::basis::{LoadBasis, PointMassMeasures, PointMassTerms};

impl<B: LoadBasis> MovingMass<B> {
    /// The single point mass's force on the beam from the products of its
    /// riding acceleration N_w·q̈, N_ψ·q̇, N_w″·q, N_ψ·q: m g, less m ÿ
    /// where it is inertial.
    #[inline]
    pub(super) fn point_mass_force_n(&self, at: &AtLoad, [n_a, p_v, k_q, p_q]: [f64; 4]) -> f64 {
        let m = self.load.mass_kg;
        let mut force = m * self.gravity;
        if self.inertial() {
            let convective = Self::convective(at, [p_v, k_q, p_q]);
            force -= m * (n_a + convective + at.over_droop(at.lead_path));
        }
        force
    }

    /// The single point mass's force on the beam, its load vector's norm
    /// and the beam's energy, from the basis's measures after a step: what
    /// [`Self::after_step`] and each step of [`Self::run_plain`] read.
    #[inline]
    pub(super) fn point_mass_readout(
        &self,
        at: &AtLoad,
        measures: &PointMassMeasures,
    ) -> (f64, f64, f64) {
        (
            self.point_mass_force_n(at, measures.riding),
            self.load.mass_kg * measures.deflection_norm,
            measures.energy,
        )
    }

    /// The single point mass's terms in the effective solve at (c_m, c_c):
    /// its weight less what running over the droop adds, and u's parts
    /// m(c_m, s̈ + 2c_cṡ, ṡ²) where it has inertia.
    #[inline]
    pub(super) fn point_mass_terms(&self, at: &AtLoad, c_m: f64, c_c: f64) -> PointMassTerms {
        let m = self.load.mass_kg;
        if self.inertial() {
            PointMassTerms {
                force_n: m * self.gravity - m * at.over_droop(at.lead_path),
                mass_kg: m,
                speed_m_per_s: at.speed,
                parts: [
                    m * c_m,
                    m * (at.acceleration + 2.0 * c_c * at.speed),
                    m * at.speed * at.speed,
                ],
            }
        } else {
            PointMassTerms {
                force_n: m * self.gravity,
                mass_kg: 0.0,
                speed_m_per_s: at.speed,
                parts: [0.0; 3],
            }
        }
    }
}
