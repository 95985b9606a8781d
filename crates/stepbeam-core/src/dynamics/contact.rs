//! A mass that bears over a length ℓ centred on s(t) (docs/theory.md §3):
//! its load terms integrated over the patch by Gauss–Legendre, and the
//! rank-k update of the beam's equations that follows, solved by the
//! Woodbury identity.
//!
//! Each Gauss point g at x_g carries the mass m_g = (m/ℓ)·w_g and sees the
//! kinematics of a point mass there, so the terms of the point mass become
//! sums: M(t) = M + Σ m_g N_gᵀN_g, and so on. A patch smooths what a point
//! puts into the modes shorter than itself: the inertial Timoshenko transit
//! converges in the number of modes once they resolve the patch, where a
//! point's kink under the load makes the paper's kinematics drift.
//!
//! Entering at the left end and leaving at the right, only the part of the
//! patch on the beam bears (m/ℓ per metre of it), so the load comes on and
//! goes off smoothly, with no sudden force to set the beam ringing; it has
//! left once its trailing edge has (see
//! [`super::load::MovingLoad::exit_time_s`]). The patch is cut at every discontinuity
//! of the rows (a step, a mesh node), each piece no longer than L/n (half a
//! wavelength of the n-th mode, about), with four Gauss points each; at
//! most [`MAX_POINTS`] points in all.

use nalgebra::{DMatrix, DVector};

use super::basis::{LoadBasis, Row};
use super::load::Kinematics;
use crate::numerics::{GaussLegendre, dot};

/// Gauss points per piece of the patch.
const POINTS_PER_PIECE: usize = 4;

/// The most Gauss points over a patch: beyond them the pieces grow longer
/// than L/n (the modes they then miss are filtered by the patch anyway).
pub const MAX_POINTS: usize = 64;

/// One Gauss point of the patch: its mass and the basis's rows there,
/// dense (one value per coordinate).
#[derive(Debug, Clone)]
pub struct PatchPoint {
    pub x_m: f64,
    pub mass_kg: f64,
    pub deflection: Vec<f64>,
    pub path_slope: Vec<f64>,
    pub curvature: Vec<f64>,
    /// ‖N_w‖ in the M⁻¹ norm (or the basis's bound on it).
    pub deflection_norm: f64,
    /// The static droop's curvature and path slope here, (y″, ψ), where
    /// the beam's own weight loads it; zeros else.
    pub static_path: [f64; 2],
}

impl PatchPoint {
    pub fn row(&self, row: Row) -> &[f64] {
        match row {
            Row::Deflection => &self.deflection,
            Row::PathSlope => &self.path_slope,
            Row::Curvature => &self.curvature,
        }
    }

    pub fn dot(&self, row: Row, x: &[f64]) -> f64 {
        dot(self.row(row), x)
    }

    pub fn scatter(&self, row: Row, c: f64, x: &mut [f64]) {
        for (xi, r) in x.iter_mut().zip(self.row(row)) {
            *xi += c * r;
        }
    }
}

/// The Gauss points of a patch of `length_m` centred on `s_m` carrying
/// `mass_kg`, with the basis's rows at each (the basis is left located at
/// the last of them).
pub fn locate_patch<B: LoadBasis>(
    basis: &mut B,
    s_m: f64,
    length_m: f64,
    mass_kg: f64,
    kinematics: Kinematics,
) -> Vec<PatchPoint> {
    let beam = basis.length_m();
    let (lo, hi) = (
        (s_m - 0.5 * length_m).max(0.0),
        (s_m + 0.5 * length_m).min(beam),
    );
    if !(length_m > 0.0) || !(hi - lo > 1e-12 * beam) {
        return Vec::new();
    }
    let cuts = basis.discontinuities_m();
    let mut edges = vec![lo];
    edges.extend(cuts.iter().copied().filter(|&c| c > lo && c < hi));
    edges.push(hi);
    let n = basis.dimension();
    let longest =
        (beam / n.max(1) as f64).max((hi - lo) * POINTS_PER_PIECE as f64 / MAX_POINTS as f64);
    let rule = GaussLegendre::get(POINTS_PER_PIECE);
    let per_length = mass_kg / length_m;
    let mut points = Vec::new();
    for w in edges.windows(2) {
        let (a, b) = (w[0], w[1]);
        if !(b > a) {
            continue;
        }
        // The region of this interval: the discontinuities left of it.
        let middle = 0.5 * (a + b);
        let region = cuts.iter().filter(|&&c| c <= middle).count();
        let pieces = ((b - a) / longest).ceil().max(1.0) as usize;
        let h = (b - a) / pieces as f64;
        for p in 0..pieces {
            let start = a + p as f64 * h;
            for (xi, weight) in rule.on_interval(h) {
                points.push(patch_point(
                    basis,
                    start + xi,
                    region,
                    per_length * weight,
                    kinematics,
                ));
            }
        }
    }
    points
}

/// One point carrying `mass_kg` at x, with the basis's rows there.
pub fn patch_point<B: LoadBasis>(
    basis: &mut B,
    x_m: f64,
    region: usize,
    mass_kg: f64,
    kinematics: Kinematics,
) -> PatchPoint {
    let n = basis.dimension();
    basis.locate(x_m, Some(region), kinematics);
    let mut point = PatchPoint {
        x_m,
        mass_kg,
        deflection: vec![0.0; n],
        path_slope: vec![0.0; n],
        curvature: vec![0.0; n],
        deflection_norm: basis.deflection_norm(),
        static_path: [0.0; 2],
    };
    basis.scatter(Row::Deflection, 1.0, &mut point.deflection);
    basis.scatter(Row::PathSlope, 1.0, &mut point.path_slope);
    basis.scatter(Row::Curvature, 1.0, &mut point.curvature);
    point
}

/// x ← (A + Σ_g N_gᵀ u_g)⁻¹ x, given x = A⁻¹b already and z_g = A⁻¹N_gᵀ:
/// the Woodbury identity, x − Z (I + U Z)⁻¹ U x, the rows u_g dense. A
/// singular capacitance matrix (it is not, for a positive mass on a stable
/// beam) leaves x as it is.
pub fn woodbury(u: &[Vec<f64>], z: &[Vec<f64>], x: &mut [f64]) {
    let k = z.len();
    if k == 0 {
        return;
    }
    let capacitance = DMatrix::from_fn(k, k, |a, b| f64::from(a == b) + dot(&u[a], &z[b]));
    let ux = DVector::from_fn(k, |a, _| dot(&u[a], x));
    if let Some(y) = capacitance.lu().solve(&ux) {
        for (zb, yb) in z.iter().zip(y.iter()) {
            for (xi, zi) in x.iter_mut().zip(zb) {
                *xi -= yb * zi;
            }
        }
    }
}

impl PatchPoint {
    /// m_g (c_w N_w + c_ψ N_ψ + c_κ N_w″), dense.
    pub fn combination(&self, [c_w, c_psi, c_kappa]: [f64; 3]) -> Vec<f64> {
        self.deflection
            .iter()
            .zip(&self.path_slope)
            .zip(&self.curvature)
            .map(|((w, p), k)| self.mass_kg * (c_w * w + c_psi * p + c_kappa * k))
            .collect()
    }
}
