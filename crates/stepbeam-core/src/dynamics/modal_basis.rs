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
        let n = self.omega_sq.len();
        match row {
            Row::Deflection => &self.rows.deflection[..n],
            Row::PathSlope => &self.rows.path_slope[..n],
            Row::Curvature => &self.rows.curvature[..n],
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
        let deflection = self.row(Row::Deflection);
        dot(deflection, deflection).sqrt()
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

    /// The same in one pass over the modes and a correction. With
    /// y = D⁻¹(w_m + C w_c) and z = D⁻¹N_w (D the diagonal of A), the
    /// solution is x = y + z·(f′ − u·y)/(1 + u·z), f′ the load's
    /// coefficient f + m(N_w·w_m + 2ṡN_ψ·w_c): every product comes from
    /// one pass, and the division depends on the position alone, not on
    /// the state the step carries.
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
        let solve = PointMassSolve {
            rows: [&r.deflection[..n], &r.path_slope[..n], &r.curvature[..n]],
            diagonal: [&self.inverse_diagonal[..n], &self.damping[..n]],
            w: [&w_m[..n], &w_c[..n]],
            parts: point.parts,
        };
        let z = &mut scratch[..n];
        #[cfg(target_arch = "x86_64")]
        if crate::numerics::has_avx2_fma() {
            // SAFETY: the CPU has just been found to have both features.
            unsafe { point_mass_avx(&solve, point, x, z) };
            return;
        }
        point_mass_with(&solve, point, x, z, |a, b, c| a * b + c);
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

/// A slice's whole groups of four.
fn chunks(v: &[f64]) -> &[[f64; 4]] {
    v.as_chunks::<4>().0
}

/// What [`ModalBasis::solve_point_mass`] works on, all of one length n.
struct PointMassSolve<'a> {
    /// N_w, N_ψ, N_w″ at the load.
    rows: [&'a [f64]; 3],
    /// D⁻¹ and C's diagonal 2ζω.
    diagonal: [&'a [f64]; 2],
    /// The right-hand side's w_m and w_c.
    w: [&'a [f64]; 2],
    /// The load's parts of u along N_w, N_ψ, N_w″.
    parts: [f64; 3],
}

/// y = D⁻¹(w_m + C w_c) into x and z = D⁻¹N_w into z, mode by mode, with
/// the four products N_w·w_m, N_ψ·w_c, u·y and u·z, each summed in four
/// lanes over the whole groups of four modes (added pairwise), the rest
/// one by one.
#[inline(always)]
fn point_mass_products(
    solve: &PointMassSolve,
    x: &mut [f64],
    z: &mut [f64],
    whole_groups: impl FnOnce(&PointMassSolve, &mut [[f64; 4]], &mut [[f64; 4]]) -> [f64; 4],
    multiply_add: impl Fn(f64, f64, f64) -> f64,
) -> [f64; 4] {
    let n = x.len();
    let [deflection, path_slope, curvature] = solve.rows.map(|r| &r[..n]);
    let [inverse, damping] = solve.diagonal.map(|r| &r[..n]);
    let [w_m, w_c] = solve.w.map(|r| &r[..n]);
    let z = &mut z[..n];
    let [p0, p1, p2] = solve.parts;
    let mut sums = whole_groups(solve, x.as_chunks_mut::<4>().0, z.as_chunks_mut::<4>().0);
    for i in n / 4 * 4..n {
        x[i] = inverse[i] * multiply_add(damping[i], w_c[i], w_m[i]);
        z[i] = inverse[i] * deflection[i];
        let u = multiply_add(
            p0,
            deflection[i],
            multiply_add(p1, path_slope[i], p2 * curvature[i]),
        );
        sums[0] = multiply_add(deflection[i], w_m[i], sums[0]);
        sums[1] = multiply_add(path_slope[i], w_c[i], sums[1]);
        sums[2] = multiply_add(u, x[i], sums[2]);
        sums[3] = multiply_add(u, z[i], sums[3]);
    }
    sums
}

/// [`point_mass_products`]' whole groups, lane by lane.
#[inline(always)]
fn point_mass_groups(
    solve: &PointMassSolve,
    x4: &mut [[f64; 4]],
    z4: &mut [[f64; 4]],
    multiply_add: impl Fn(f64, f64, f64) -> f64,
) -> [f64; 4] {
    let [dw, dp, dk] = solve.rows.map(chunks);
    let [inv, damp] = solve.diagonal.map(chunks);
    let [wm, wc] = solve.w.map(chunks);
    let [p0, p1, p2] = solve.parts;
    let mut lanes = [[0.0; 4]; 4];
    for (c, (xc, zc)) in x4.iter_mut().zip(z4.iter_mut()).enumerate() {
        for l in 0..4 {
            xc[l] = inv[c][l] * multiply_add(damp[c][l], wc[c][l], wm[c][l]);
            zc[l] = inv[c][l] * dw[c][l];
            let u = multiply_add(p0, dw[c][l], multiply_add(p1, dp[c][l], p2 * dk[c][l]));
            lanes[0][l] = multiply_add(dw[c][l], wm[c][l], lanes[0][l]);
            lanes[1][l] = multiply_add(dp[c][l], wc[c][l], lanes[1][l]);
            lanes[2][l] = multiply_add(u, xc[l], lanes[2][l]);
            lanes[3][l] = multiply_add(u, zc[l], lanes[3][l]);
        }
    }
    lanes.map(|p| (p[0] + p[2]) + (p[1] + p[3]))
}

/// [`point_mass_groups`] four lanes a register.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn point_mass_groups_avx(
    solve: &PointMassSolve,
    x4: &mut [[f64; 4]],
    z4: &mut [[f64; 4]],
) -> [f64; 4] {
    use crate::numerics::lanes::F64x4;
    let [dw, dp, dk] = solve.rows.map(chunks);
    let [inv, damp] = solve.diagonal.map(chunks);
    let [wm, wc] = solve.w.map(chunks);
    let [p0, p1, p2] = solve.parts;
    let (p0, p1, p2) = (F64x4::splat(p0), F64x4::splat(p1), F64x4::splat(p2));
    let mut lanes = [F64x4::zero(); 4];
    for (c, (xc, zc)) in x4.iter_mut().zip(z4.iter_mut()).enumerate() {
        let (deflection, path_slope, curvature) = (
            F64x4::load(&dw[c]),
            F64x4::load(&dp[c]),
            F64x4::load(&dk[c]),
        );
        let (w_m, w_c, inverse) = (
            F64x4::load(&wm[c]),
            F64x4::load(&wc[c]),
            F64x4::load(&inv[c]),
        );
        let y = inverse.mul(F64x4::load(&damp[c]).mul_add(w_c, w_m));
        let zi = inverse.mul(deflection);
        let u = p0.mul_add(deflection, p1.mul_add(path_slope, p2.mul(curvature)));
        y.store(xc);
        zi.store(zc);
        lanes[0] = deflection.mul_add(w_m, lanes[0]);
        lanes[1] = path_slope.mul_add(w_c, lanes[1]);
        lanes[2] = u.mul_add(y, lanes[2]);
        lanes[3] = u.mul_add(zi, lanes[3]);
    }
    [
        lanes[0].sum(),
        lanes[1].sum(),
        lanes[2].sum(),
        lanes[3].sum(),
    ]
}

/// x = y + z·(f′ − u·y)/(1 + u·z) from the products.
#[inline(always)]
fn point_mass_finish(
    point: &PointMassTerms,
    [along_w, along_c, u_y, u_z]: [f64; 4],
    x: &mut [f64],
    z: &[f64],
    multiply_add: impl Fn(f64, f64, f64) -> f64,
) {
    let coefficient = multiply_add(
        point.mass_kg,
        multiply_add(2.0 * point.speed_m_per_s, along_c, along_w),
        point.force_n,
    );
    let k = (coefficient - u_y) / (1.0 + u_z);
    for (xi, zi) in x.iter_mut().zip(z) {
        *xi = multiply_add(k, *zi, *xi);
    }
}

/// The whole solve, its groups by `multiply_add` in lanes (the scalar
/// path, and the AVX path's reference in the tests).
#[inline(always)]
fn point_mass_with(
    solve: &PointMassSolve,
    point: &PointMassTerms,
    x: &mut [f64],
    z: &mut [f64],
    multiply_add: impl Fn(f64, f64, f64) -> f64 + Copy,
) {
    let groups = |s: &PointMassSolve, x4: &mut [[f64; 4]], z4: &mut [[f64; 4]]| {
        point_mass_groups(s, x4, z4, multiply_add)
    };
    let sums = point_mass_products(solve, x, z, groups, multiply_add);
    point_mass_finish(point, sums, x, z, multiply_add);
}

/// The whole solve with AVX2 and fused multiply-adds.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn point_mass_avx(solve: &PointMassSolve, point: &PointMassTerms, x: &mut [f64], z: &mut [f64]) {
    // A closure inherits the function's features.
    let groups = |s: &PointMassSolve, x4: &mut [[f64; 4]], z4: &mut [[f64; 4]]| {
        point_mass_groups_avx(s, x4, z4)
    };
    let sums = point_mass_products(solve, x, z, groups, f64::mul_add);
    point_mass_finish(point, sums, x, z, f64::mul_add);
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::numerics::lanes::{runs_the_kernels, test_values};

    #[test]
    fn the_avx_point_mass_solve_is_the_scalar_one_with_fused_multiply_adds() {
        if !runs_the_kernels("the scalar solve") {
            return;
        }
        for n in 0..=13 {
            let inputs: Vec<Vec<f64>> = (0..7)
                .map(|k| test_values(n, 100 + 7 * n as u64 + k))
                .collect();
            let solve = PointMassSolve {
                rows: [&inputs[0], &inputs[1], &inputs[2]],
                diagonal: [&inputs[3], &inputs[4]],
                w: [&inputs[5], &inputs[6]],
                parts: [1.5e6, -3.0, 2.5e4],
            };
            let point = PointMassTerms {
                force_n: 98.1,
                mass_kg: 10.0,
                speed_m_per_s: 300.0,
                parts: solve.parts,
            };
            let (mut x, mut z) = (vec![0.0; n], vec![0.0; n]);
            let (mut x_ref, mut z_ref) = (vec![0.0; n], vec![0.0; n]);
            // SAFETY: the CPU has both features (checked above).
            unsafe { point_mass_avx(&solve, &point, &mut x, &mut z) };
            point_mass_with(&solve, &point, &mut x_ref, &mut z_ref, f64::mul_add);
            assert_eq!((&x, &z), (&x_ref, &z_ref), "{n} modes");
            assert!(
                x.iter().all(|v| v.is_finite() && *v != 0.0),
                "{n} modes: {x:?}"
            );
        }
    }
}
