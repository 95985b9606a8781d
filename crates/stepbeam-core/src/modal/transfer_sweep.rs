//! The transfer matrices swept over the pieces with the basis of admissible
//! states re-orthonormalised after each piece (Godunov's method).
//!
//! The left support leaves a 2-D space of states z(0); T carries it along
//! the beam. Multiplied out, its two columns grow like e^{λx} and align; a QR
//! step after each piece keeps them orthonormal. The frequency equation is
//! then det B = 0, B the rows of the final basis that the right support sets
//! to zero: well conditioned at any frequency, and (R having a positive
//! diagonal) of the sign of the classical det H_block, so it changes sign at
//! each simple natural frequency. Its null vector, carried back through the
//! R factors, is the mode.
//!
//! An attachment's point matrix (det 1) multiplies the piece that ends at
//! it; an intermediate support reduces the states reaching it (see
//! [`reduce`]), a clamped one multiplying the equation by its left part's
//! condition det U.

use nalgebra::{Matrix2, Matrix4, Matrix4x2, Vector2, Vector4};

use super::pieces::Discretization;
use crate::model::{Attachment, Hold};

/// The result of one sweep at one ω.
pub struct TransferSweep {
    /// The orthonormal basis at each joint (pieces + 1), in scaled units.
    pub bases: Vec<Matrix4x2<f64>>,
    /// Per piece p, the coefficients at its left end from those at its
    /// right: c_p = back_p c_{p+1} (R_p⁻¹ where T̃ Z_p = Z_{p+1} R_p; through
    /// an intermediate support, the reduction it made).
    pub back: Vec<Matrix2<f64>>,
    /// [y, θ, M, Q] → [y, ℓθ, ℓ²M/EI, ℓ³Q/EI]: comparable magnitudes.
    pub scale: Vector4<f64>,
    /// Where a clamped intermediate support ends a span: the piece that
    /// ends there and the displacement rows U of the states reaching it.
    pub clamped: Vec<(usize, Matrix2<f64>)>,
}

impl TransferSweep {
    /// The final basis.
    pub fn last(&self) -> &Matrix4x2<f64> {
        &self.bases[self.bases.len() - 1]
    }
}

/// The state scaling of a discretization: ℓ the mean piece length, EI of the
/// first segment.
pub(super) fn state_scale(disc: &Discretization) -> Vector4<f64> {
    let ell = disc.length_m() / disc.piece_count() as f64;
    let ei = disc.segments[0].equations.bending_stiffness();
    Vector4::new(1.0, ell, ell * ell / ei, ell * ell * ell / ei)
}

/// What an intermediate support does to the states W reaching it (in the
/// scaled units): the admissible states after it, and how coefficients
/// there map back to W's.
pub(super) enum Reduced {
    /// Pinned: y = 0 keeps the combination W c₀ (c₀ ⊥ W's y row), and the
    /// reaction adds e_Q; c = [c₀ 0] R⁻¹ c⁺.
    Pinned {
        basis: Matrix4x2<f64>,
        back: Matrix2<f64>,
    },
    /// Clamped: the states after it are [e_M, e_Q] (the reactions), and W's
    /// coefficients must satisfy U c = 0: det U is the left part's condition.
    Clamped { u: Matrix2<f64> },
}

pub(super) fn reduce(w: &Matrix4x2<f64>, hold: Hold) -> Reduced {
    match hold {
        Hold::Pinned => {
            let c0 = Vector2::new(-w[(0, 1)], w[(0, 0)]);
            let kept = w * c0;
            let mut q = Vector4::zeros();
            q[3] = 1.0;
            let (basis, r) = orthonormalise(&Matrix4x2::from_columns(&[kept, q]));
            let inverse = r.try_inverse().unwrap_or_else(Matrix2::zeros);
            let back = Matrix2::from_columns(&[c0, Vector2::zeros()]) * inverse;
            Reduced::Pinned { basis, back }
        }
        Hold::Clamped => Reduced::Clamped {
            u: Matrix2::new(w[(0, 0)], w[(0, 1)], w[(1, 0)], w[(1, 1)]),
        },
    }
}

/// The states just after a clamped support: its two reactions.
pub(super) fn reactions_basis() -> Matrix4x2<f64> {
    let mut basis = Matrix4x2::zeros();
    basis[(2, 0)] = 1.0;
    basis[(3, 1)] = 1.0;
    basis
}

/// Sweeps at ω, keeping every joint's basis and the way back (a shape's
/// sweep; the root finder's evaluations take [`super::compound`]).
pub fn sweep(disc: &Discretization, omega: f64) -> TransferSweep {
    // The same operations either way (nothing is fused): AVX2 where the
    // CPU has it.
    #[cfg(target_arch = "x86_64")]
    if crate::numerics::has_avx2_fma() {
        // SAFETY: the CPU has just been found to have both features.
        return unsafe { sweep_avx2(disc, omega) };
    }
    sweep_with(disc, omega)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn sweep_avx2(disc: &Discretization, omega: f64) -> TransferSweep {
    sweep_with(disc, omega)
}

#[inline(always)]
fn sweep_with(disc: &Discretization, omega: f64) -> TransferSweep {
    let scale = state_scale(disc);
    let mut basis = left_basis(disc, omega, &scale);
    let pieces = disc.piece_count();
    let mut bases = Vec::with_capacity(pieces + 1);
    let mut back = Vec::with_capacity(pieces + 1);
    let mut clamped = Vec::new();
    bases.push(basis);
    let mut piece_index = 0;
    for (k, s) in disc.segments.iter().enumerate() {
        let scaled = scaled_field_matrix(disc, k, omega, &scale);
        let at_end = scaled_point_matrix(&disc.joints[k + 1], omega, &scale).map(|p| p * scaled);
        for piece in 0..s.piece_count {
            let last = piece + 1 == s.piece_count;
            let step = match at_end {
                Some(with_point) if last => with_point,
                _ => scaled,
            };
            let w = step * basis;
            let (q, back_p) = match disc.holds[k + 1].filter(|_| last) {
                None => {
                    let (q, r) = orthonormalise(&w);
                    (q, r.try_inverse().unwrap_or_else(Matrix2::zeros))
                }
                Some(hold) => match reduce(&w, hold) {
                    Reduced::Pinned { basis, back } => (basis, back),
                    Reduced::Clamped { u } => {
                        clamped.push((piece_index, u));
                        (reactions_basis(), Matrix2::zeros())
                    }
                },
            };
            basis = q;
            bases.push(q);
            back.push(back_p);
            piece_index += 1;
        }
    }
    TransferSweep {
        bases,
        back,
        scale,
        clamped,
    }
}

/// The states the left support admits: the unit vectors of its two free
/// components, through what is attached at x = 0.
pub(super) fn left_basis(
    disc: &Discretization,
    omega: f64,
    scale: &Vector4<f64>,
) -> Matrix4x2<f64> {
    let mut basis = Matrix4x2::zeros();
    for (col, &component) in disc.supports.left.free_components().iter().enumerate() {
        basis[(component, col)] = 1.0;
    }
    match scaled_point_matrix(&disc.joints[0], omega, scale) {
        Some(p) => p * basis,
        None => basis,
    }
}

/// The point matrix of an attachment at ω in the scaled units: the shear
/// jumps by (k − mω²)·y and the moment by (k_r − Jω²)·θ (the dynamic
/// stiffness of the point, in the sign of the forces conjugate to y and θ
/// at a joint); `None` for nothing attached.
pub(super) fn scaled_point_matrix(
    attachment: &Attachment,
    omega: f64,
    scale: &Vector4<f64>,
) -> Option<Matrix4<f64>> {
    let [k_y, k_theta] = attachment.dynamic_stiffness(omega);
    if k_y == 0.0 && k_theta == 0.0 {
        return None;
    }
    let mut p = Matrix4::identity();
    p[(3, 0)] = k_y * scale[3] / scale[0];
    p[(2, 1)] = k_theta * scale[2] / scale[1];
    Some(p)
}

/// The field matrix of a piece of segment `k` at ω in the scaled units.
pub(super) fn scaled_field_matrix(
    disc: &Discretization,
    k: usize,
    omega: f64,
    scale: &Vector4<f64>,
) -> Matrix4<f64> {
    in_scaled_units(&disc.field_matrix(k, omega), scale)
}

/// A matrix acting on states [y, θ, M, Q], in the scaled units.
#[inline]
pub(super) fn in_scaled_units(t: &Matrix4<f64>, scale: &Vector4<f64>) -> Matrix4<f64> {
    // The reciprocals once: sixteen divisions cost more than the rest.
    let inverse = scale.map(|v| 1.0 / v);
    Matrix4::from_fn(|r, c| t[(r, c)] * scale[r] * inverse[c])
}

/// The rows of a basis that the right support sets to zero.
pub fn boundary_block(disc: &Discretization, basis: &Matrix4x2<f64>) -> Matrix2<f64> {
    let [r0, r1] = disc.supports.right.zero_components();
    Matrix2::new(
        basis[(r0, 0)],
        basis[(r0, 1)],
        basis[(r1, 0)],
        basis[(r1, 1)],
    )
}

/// Thin QR of a 4×2 matrix by modified Gram–Schmidt with one
/// re-orthogonalisation; R has a positive diagonal.
pub(super) fn orthonormalise(w: &Matrix4x2<f64>) -> (Matrix4x2<f64>, Matrix2<f64>) {
    let a = w.column(0).into_owned();
    let b = w.column(1).into_owned();
    let r11 = a.norm();
    let q1 = a / r11;
    let mut r12 = q1.dot(&b);
    let mut v = b - q1 * r12;
    let again = q1.dot(&v);
    v -= q1 * again;
    r12 += again;
    let r22 = v.norm();
    let q2 = v / r22;
    (
        Matrix4x2::from_columns(&[q1, q2]),
        Matrix2::new(r11, r12, 0.0, r22),
    )
}
