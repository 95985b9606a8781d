//! The modes as the basis the moving mass runs on (docs/theory.md §3): in
//! modal coordinates M = I, C = diag(2ζᵢωᵢ), K = diag(ωᵢ²), and the rows at
//! the load are the mode values φᵢ(s), ψᵢ(s) (rotation or slope by the
//! kinematics) and φᵢ″(s). Every solve of the beam's own is diagonal, so a
//! step costs O(n).

use super::basis::{LoadBasis, MuzzleSample, Row};
use super::load::Kinematics;
use crate::modal::{ModalValue, ModeSet};

/// A mode set with modal damping ζ, as a basis.
#[derive(Debug, Clone)]
pub struct ModalBasis<'m> {
    modes: &'m ModeSet,
    omega_sq: Vec<f64>,
    /// 2ζᵢωᵢ.
    damping: Vec<f64>,
    /// The modes at the muzzle (x = L).
    muzzle_values: Vec<ModalValue>,
    /// The modes under the load, as last located.
    values: Vec<ModalValue>,
    kinematics: Kinematics,
    /// D⁻¹ = (ωᵢ² + c_m + 2ζᵢωᵢc_c)⁻¹ for the (c_m, c_c) in `inverse_for`:
    /// recomputed only when the step length changes.
    inverse_diagonal: Vec<f64>,
    inverse_for: (f64, f64),
}

impl<'m> ModalBasis<'m> {
    pub fn new(modes: &'m ModeSet, damping_ratio: f64) -> ModalBasis<'m> {
        let n = modes.len();
        let omegas = modes.omegas_rad_s();
        let mut muzzle_values = vec![ModalValue::default(); n];
        modes.values_at(modes.length_m(), &mut muzzle_values);
        ModalBasis {
            modes,
            omega_sq: omegas.iter().map(|w| w * w).collect(),
            damping: omegas.iter().map(|w| 2.0 * damping_ratio * w).collect(),
            muzzle_values,
            values: vec![ModalValue::default(); n],
            kinematics: Kinematics::Paper,
            inverse_diagonal: vec![0.0; n],
            inverse_for: (f64::NAN, f64::NAN),
        }
    }

    pub fn modes(&self) -> &'m ModeSet {
        self.modes
    }

    #[inline]
    fn row_value(&self, row: Row, v: &ModalValue) -> f64 {
        match row {
            Row::Deflection => v.deflection,
            Row::PathSlope => match self.kinematics {
                Kinematics::Paper => v.rotation,
                Kinematics::Centreline => v.slope,
            },
            Row::Curvature => v.curvature,
        }
    }

    fn refresh_inverse_diagonal(&mut self, c_m: f64, c_c: f64) {
        if self.inverse_for != (c_m, c_c) {
            for i in 0..self.omega_sq.len() {
                self.inverse_diagonal[i] = 1.0 / (self.omega_sq[i] + c_m + c_c * self.damping[i]);
            }
            self.inverse_for = (c_m, c_c);
        }
    }
}

impl LoadBasis for ModalBasis<'_> {
    fn dimension(&self) -> usize {
        self.omega_sq.len()
    }

    fn length_m(&self) -> f64 {
        self.modes.length_m()
    }

    /// The steps between segments: φ″ (and φ′) jump there.
    fn discontinuities_m(&self) -> Vec<f64> {
        self.modes.steps_m()
    }

    /// On a step the two sides' fields differ (φ″, φ′ jump), and s(t) at a
    /// crossing is only known to rounding: the region is the segment.
    fn locate(&mut self, s_m: f64, region: Option<usize>, kinematics: Kinematics) {
        self.kinematics = kinematics;
        let segment = region.unwrap_or_else(|| self.modes.segment_at(s_m));
        let location = self.modes.locate_in(segment, s_m);
        self.modes.values_at_location(location, &mut self.values);
    }

    #[inline]
    fn dot(&self, row: Row, x: &[f64]) -> f64 {
        self.values
            .iter()
            .zip(x)
            .map(|(v, xi)| self.row_value(row, v) * xi)
            .sum()
    }

    #[inline]
    fn scatter(&self, row: Row, c: f64, x: &mut [f64]) {
        for (xi, v) in x.iter_mut().zip(&self.values) {
            *xi += c * self.row_value(row, v);
        }
    }

    /// |φ(s)|: M is the identity in modal coordinates.
    fn deflection_norm(&self) -> f64 {
        self.values
            .iter()
            .map(|v| v.deflection * v.deflection)
            .sum::<f64>()
            .sqrt()
    }

    fn internal_forces(&mut self, q: &[f64], v: &[f64], out: &mut [f64]) {
        for i in 0..out.len() {
            out[i] = -self.damping[i] * v[i] - self.omega_sq[i] * q[i];
        }
    }

    fn solve_mass(&mut self, _x: &mut [f64]) {}

    fn effective_load(&mut self, _c_m: f64, _c_c: f64, w_m: &[f64], w_c: &[f64], x: &mut [f64]) {
        for i in 0..x.len() {
            x[i] = w_m[i] + self.damping[i] * w_c[i];
        }
    }

    fn solve_effective(&mut self, c_m: f64, c_c: f64, x: &mut [f64]) {
        self.refresh_inverse_diagonal(c_m, c_c);
        for (xi, d) in x.iter_mut().zip(&self.inverse_diagonal) {
            *xi *= d;
        }
    }

    fn highest_frequency_rad_s(&self) -> f64 {
        self.omega_sq
            .iter()
            .fold(0.0_f64, |a, &w2| a.max(w2))
            .sqrt()
    }

    fn energy(&mut self, q: &[f64], v: &[f64]) -> f64 {
        let mut e = 0.0;
        for ((w2, qi), vi) in self.omega_sq.iter().zip(q).zip(v) {
            e += vi * vi + w2 * qi * qi;
        }
        0.5 * e
    }

    fn muzzle(&self, q: &[f64], v: &[f64]) -> MuzzleSample {
        let mut sample = MuzzleSample {
            deflection_m: 0.0,
            slope_rad: 0.0,
            velocity_m_per_s: 0.0,
        };
        for ((m, qi), vi) in self.muzzle_values.iter().zip(q).zip(v) {
            sample.deflection_m += m.deflection * qi;
            sample.slope_rad += m.slope * qi;
            sample.velocity_m_per_s += m.deflection * vi;
        }
        sample
    }
}
