//! The modes as the basis the moving mass runs on (docs/theory.md §3): in
//! modal coordinates M = I, C = diag(2ζᵢωᵢ), K = diag(ωᵢ²), and the rows at
//! the load are the mode values φᵢ(s), ψᵢ(s) (rotation or slope by the
//! kinematics) and φᵢ″(s). Every solve of the beam's own is diagonal, so a
//! step costs O(n).

use super::basis::{LoadBasis, MuzzleSample, PointMassTerms, Row};
use super::load::Kinematics;
use crate::modal::{ModalValue, ModeRows, ModeSet, ShapeTable};
use crate::numerics::dot;

/// A mode set with modal damping ζ, as a basis.
#[derive(Debug, Clone)]
pub struct ModalBasis<'m> {
    modes: &'m ModeSet,
    omega_sq: Vec<f64>,
    /// 2ζᵢωᵢ.
    damping: Vec<f64>,
    /// The modes at the muzzle (x = L).
    muzzle_values: Vec<ModalValue>,
    /// The shapes tabulated (`None` where the table is too large: the
    /// modes are then evaluated exactly).
    table: Option<&'m ShapeTable>,
    /// The modes under the load, as last located.
    rows: ModeRows,
    /// Scratch for the exact evaluation.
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
            table: modes.table(),
            rows: ModeRows::zeros(n),
            values: vec![ModalValue::default(); n],
            kinematics: Kinematics::Paper,
            inverse_diagonal: vec![0.0; n],
            inverse_for: (f64::NAN, f64::NAN),
        }
    }

    pub fn modes(&self) -> &'m ModeSet {
        self.modes
    }

    /// A row under the load, one value per mode.
    #[inline]
    fn row(&self, row: Row) -> &[f64] {
        match row {
            Row::Deflection => &self.rows.deflection,
            Row::PathSlope => &self.rows.path_slope,
            Row::Curvature => &self.rows.curvature,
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
        let centreline = kinematics == Kinematics::Centreline;
        if let Some(table) = self.table {
            table.evaluate(segment, s_m, centreline, &mut self.rows);
            return;
        }
        let location = self.modes.locate_in(segment, s_m);
        self.modes.values_at_location(location, &mut self.values);
        for (i, v) in self.values.iter().enumerate() {
            self.rows.deflection[i] = v.deflection;
            self.rows.path_slope[i] = if centreline { v.slope } else { v.rotation };
            self.rows.curvature[i] = v.curvature;
        }
    }

    #[inline]
    fn dot(&self, row: Row, x: &[f64]) -> f64 {
        dot(self.row(row), x)
    }

    #[inline]
    fn scatter(&self, row: Row, c: f64, x: &mut [f64]) {
        for (xi, r) in x.iter_mut().zip(self.row(row)) {
            *xi += c * r;
        }
    }

    /// |φ(s)|: M is the identity in modal coordinates.
    fn deflection_norm(&self) -> f64 {
        dot(&self.rows.deflection, &self.rows.deflection).sqrt()
    }

    fn internal_forces(&mut self, q: &[f64], v: &[f64], out: &mut [f64]) {
        for ((o, (&c, &k)), (&qi, &vi)) in out
            .iter_mut()
            .zip(self.damping.iter().zip(&self.omega_sq))
            .zip(q.iter().zip(v))
        {
            *o = -c * vi - k * qi;
        }
    }

    fn solve_mass(&mut self, _x: &mut [f64]) {}

    fn effective_load(&mut self, _c_m: f64, _c_c: f64, w_m: &[f64], w_c: &[f64], x: &mut [f64]) {
        for ((xi, &c), (&m, &wc)) in x.iter_mut().zip(&self.damping).zip(w_m.iter().zip(w_c)) {
            *xi = m + c * wc;
        }
    }

    fn solve_effective(&mut self, c_m: f64, c_c: f64, x: &mut [f64]) {
        self.refresh_inverse_diagonal(c_m, c_c);
        for (xi, d) in x.iter_mut().zip(&self.inverse_diagonal) {
            *xi *= d;
        }
    }

    /// The same in three passes over the modes: the two products the
    /// load's coefficient needs, then the diagonal solves of the load and
    /// of N_w with the correction's two products, then the correction.
    fn solve_point_mass(
        &mut self,
        c_m: f64,
        c_c: f64,
        point: &PointMassTerms,
        (w_m, w_c): (&[f64], &[f64]),
        x: &mut [f64],
        scratch: &mut [f64],
    ) {
        self.refresh_inverse_diagonal(c_m, c_c);
        let n = x.len();
        let r = &self.rows;
        let (deflection, path_slope, curvature) =
            (&r.deflection[..n], &r.path_slope[..n], &r.curvature[..n]);
        let (w_m, w_c, z) = (&w_m[..n], &w_c[..n], &mut scratch[..n]);
        let (inverse, damping) = (&self.inverse_diagonal[..n], &self.damping[..n]);
        // Four modes at a time (array lanes the compiler keeps in
        // registers), the rest one by one.
        let whole = n / 4;
        fn lanes(v: &[f64], whole: usize) -> &[[f64; 4]] {
            &v.as_chunks::<4>().0[..whole]
        }
        let (dw, dp, dk) = (
            lanes(deflection, whole),
            lanes(path_slope, whole),
            lanes(curvature, whole),
        );
        let (wm, wc) = (lanes(w_m, whole), lanes(w_c, whole));
        let (inv, damp) = (lanes(inverse, whole), lanes(damping, whole));
        let mut partial = [[0.0; 4]; 2];
        for c in 0..whole {
            for l in 0..4 {
                partial[0][l] += dw[c][l] * wm[c][l];
                partial[1][l] += dp[c][l] * wc[c][l];
            }
        }
        let [mut along_w, mut along_c] = [lane_sum(partial[0]), lane_sum(partial[1])];
        for i in whole * 4..n {
            along_w += deflection[i] * w_m[i];
            along_c += path_slope[i] * w_c[i];
        }
        let coefficient =
            point.force_n + point.mass_kg * (along_w + 2.0 * point.speed_m_per_s * along_c);
        let [p0, p1, p2] = point.parts;
        let mut partial = [[0.0; 4]; 2];
        {
            let x4 = &mut x.as_chunks_mut::<4>().0[..whole];
            let z4 = &mut z.as_chunks_mut::<4>().0[..whole];
            for c in 0..whole {
                for l in 0..4 {
                    let d = inv[c][l];
                    let xi = d * (wm[c][l] + damp[c][l] * wc[c][l] + coefficient * dw[c][l]);
                    let zi = d * dw[c][l];
                    let u = p0 * dw[c][l] + p1 * dp[c][l] + p2 * dk[c][l];
                    x4[c][l] = xi;
                    z4[c][l] = zi;
                    partial[0][l] += u * xi;
                    partial[1][l] += u * zi;
                }
            }
        }
        let [mut ux, mut uz] = [lane_sum(partial[0]), lane_sum(partial[1])];
        for i in whole * 4..n {
            let d = inverse[i];
            x[i] = d * (w_m[i] + damping[i] * w_c[i] + coefficient * deflection[i]);
            z[i] = d * deflection[i];
            let u = p0 * deflection[i] + p1 * path_slope[i] + p2 * curvature[i];
            ux += u * x[i];
            uz += u * z[i];
        }
        let factor = ux / (1.0 + uz);
        for (xi, zi) in x.iter_mut().zip(z.iter()) {
            *xi -= factor * zi;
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

/// The sum of four partial sums, pairwise.
#[inline(always)]
fn lane_sum(p: [f64; 4]) -> f64 {
    (p[0] + p[2]) + (p[1] + p[3])
}
