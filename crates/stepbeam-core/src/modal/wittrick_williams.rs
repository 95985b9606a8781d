//! The Wittrick–Williams count: how many natural frequencies lie below a trial ω.
//!
//! Attachments (point masses and springs) add their dynamic stiffness to
//! their joint's pivot, read off the sweep after their point matrix;
//! intermediate supports remove their held displacements from it, as an
//! end's do. Neither has a freedom of its own, so J₀ is unchanged.
//!
//! J(ω) = J₀(ω) + s{K(ω)}, where K is the dynamic stiffness of the joints
//! between the pieces, s{K} its number of negative eigenvalues, and J₀ the
//! number of natural frequencies below ω of the pieces with their ends
//! clamped (Wittrick & Williams, 1971). The pieces ([`Discretization`]) are
//! short enough that J₀ = 0 up to `omega_max`: the count is then exactly
//! s{K}.
//!
//! s{K} is the sum of the inertias of the pivots of a block LDLᵀ
//! elimination of the block-tridiagonal K from the left, one 2×2 block
//! [y, θ] per joint (Sylvester's law of inertia). The pivot at joint j is
//! D_j = K_L(j) + K_aa(j): the dynamic stiffness at joint j of all the beam
//! to its left, plus that of the next piece with its far end clamped. The
//! elimination itself would compute K_L(j) by Schur complements, which
//! cancel catastrophically where the stiffnesses differ by many orders (a
//! segment far shorter than its neighbours, an Euler piece of a micrometre,
//! a thin segment beside a thick one). Here K_L(j) is read off the
//! orthonormalised transfer sweep instead: with Z = [U; F] the admissible
//! states at joint j (displacements U = (y, θ), forces (M, Q)),
//! K_L(j) = P F U⁻¹, P swapping (M, Q) to (Q, M). The sweep is well
//! conditioned at any contrast, and D_j is a sum, not a difference.
//!
//! The count isolates each frequency; it does not locate it finely. Near a
//! frequency of a part of the beam (the beam clamped at a joint) U is nearly
//! singular, and for some uniform beams such a frequency coincides with a
//! natural one (pinned–free and pinned–clamped share tan βL = tanh βL). The
//! search refines on the transfer sweep's boundary determinant instead.

use nalgebra::{Matrix2, Matrix4x2, Vector4};

pub use super::pieces::Discretization;
use super::stiffness::PieceStiffness;
use super::transfer_sweep::{
    Reduced, boundary_block, in_scaled_units, left_basis, orthonormalise, reactions_basis, reduce,
    scaled_point_matrix, state_scale,
};

/// Below this |det U| (U from an orthonormal basis in scaled units) the
/// left part of the beam, clamped at the joint, is at a natural frequency
/// to rounding: the count there is undefined.
const SINGULAR_DISPLACEMENTS: f64 = 1e-13;

impl Discretization {
    /// s{K(ω)}: for ω ≤ omega_max, the number of natural frequencies below ω.
    /// `None` when a part of the beam clamped at a joint is at a natural
    /// frequency to rounding (the count is undefined there): try a nearby ω.
    pub fn count_below(&self, omega: f64) -> Option<usize> {
        self.count_and_determinant(omega).map(|(count, _)| count)
    }

    /// The count at ω and, from the same sweep, the boundary determinant
    /// there: det B of the orthonormalised basis times the clamped
    /// intermediate supports' det U, the function
    /// [`super::boundary_determinant`] evaluates by compound matrices (to
    /// rounding). A count's point is so a root finder's bracket end at no
    /// further cost.
    pub fn count_and_determinant(&self, omega: f64) -> Option<(usize, f64)> {
        // The same operations either way (nothing is fused): AVX2 where the
        // CPU has it.
        #[cfg(target_arch = "x86_64")]
        if crate::numerics::has_avx2_fma() {
            // SAFETY: the CPU has just been found to have both features.
            return unsafe { self.count_and_determinant_avx2(omega) };
        }
        self.count_and_determinant_with(omega)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn count_and_determinant_avx2(&self, omega: f64) -> Option<(usize, f64)> {
        self.count_and_determinant_with(omega)
    }

    #[inline(always)]
    fn count_and_determinant_with(&self, omega: f64) -> Option<(usize, f64)> {
        let scale = state_scale(self);
        let held_left = self.supports.left.holds_displacements();
        let held_right = self.supports.right.holds_displacements();
        let mut basis = left_basis(self, omega, &scale);
        let mut negatives = 0usize;
        // The clamped intermediate supports' det U, as the sweep takes it.
        let mut factor = 1.0;
        let mut at_left_end = true;
        // At an intermediate support: the states reaching it (the left
        // part's stiffness is read off them), and what it holds.
        let mut held_here: Option<(Matrix4x2<f64>, [bool; 2])> = None;
        for (k, s) in self.segments.iter().enumerate() {
            let t = self.field_matrix(k, omega);
            let next_piece = PieceStiffness::from_field_matrix(&t)?;
            let scaled = in_scaled_units(&t, &scale);
            // What is attached at the segment's right end joins the beam
            // to the left of that joint: its basis there has crossed it.
            let at_end =
                scaled_point_matrix(&self.joints[k + 1], omega, &scale).map(|p| p * scaled);
            for piece in 0..s.piece_count {
                // The pivot at the joint before this piece.
                let pivot = if at_left_end {
                    let [k_y, k_theta] = self.joints[0].dynamic_stiffness(omega);
                    let mut pivot = next_piece.aa + Matrix2::new(k_y, 0.0, 0.0, k_theta);
                    hold(&mut pivot, held_left);
                    pivot
                } else if let Some((reaching, held)) = held_here.take() {
                    // The held displacements are removed from the joint, as
                    // at an end (a pinned support keeps K_L's θθ term, a
                    // clamped one nothing: its left part's frequencies were
                    // counted by the pivots before it); the states after it
                    // already obey them.
                    let mut pivot = condensed_stiffness(&reaching, &scale, held)? + next_piece.aa;
                    hold(&mut pivot, held);
                    pivot
                } else {
                    condensed_stiffness(&basis, &scale, [false, false])? + next_piece.aa
                };
                negatives += negative_eigenvalues(&symmetrise(&pivot));
                at_left_end = false;
                let last = piece + 1 == s.piece_count;
                let step = match at_end {
                    Some(with_point) if last => with_point,
                    _ => scaled,
                };
                let w = step * basis;
                basis = match self.holds[k + 1].filter(|_| last) {
                    None => orthonormalise(&w).0,
                    Some(h) => {
                        held_here = Some((orthonormalise(&w).0, h.holds()));
                        match reduce(&w, h) {
                            Reduced::Pinned { basis, .. } => basis,
                            Reduced::Clamped { u } => {
                                factor *= u.determinant();
                                reactions_basis()
                            }
                        }
                    }
                };
            }
        }
        // The last joint, at the right support.
        let pivot = condensed_stiffness(&basis, &scale, held_right)?;
        let count = negatives + negative_eigenvalues(&symmetrise(&pivot));
        Some((count, factor * boundary_block(self, &basis).determinant()))
    }
}

/// K_L at a joint from the admissible states there (`basis`, scaled by
/// `scale`), restricted to the displacements not `held`: each held one's row
/// and column are those of the identity, which adds a positive eigenvalue
/// and changes no count. `None` where the free displacements cannot be
/// imposed independently (U singular to rounding). Inlined into the count's
/// sweep, compiled for AVX2, as [`orthonormalise`] is.
#[inline(always)]
fn condensed_stiffness(
    basis: &Matrix4x2<f64>,
    scale: &Vector4<f64>,
    held: [bool; 2],
) -> Option<Matrix2<f64>> {
    let row = |r: usize| basis.row(r).into_owned();
    let scaled_u = Matrix2::from_rows(&[row(0), row(1)]);
    // Unscaled: displacements (y, θ), and the forces conjugate to them (Q, M).
    let u = Matrix2::from_rows(&[row(0) / scale[0], row(1) / scale[1]]);
    let f = Matrix2::from_rows(&[row(3) / scale[3], row(2) / scale[2]]);
    match held {
        [false, false] => {
            if !(scaled_u.determinant().abs() > SINGULAR_DISPLACEMENTS) {
                return None;
            }
            Some(f * u.try_inverse()?)
        }
        [true, true] => Some(Matrix2::identity()),
        [held_y, _] => {
            let (h, free) = if held_y { (0, 1) } else { (1, 0) };
            // The admissible state with the held displacement 0.
            let c = nalgebra::Vector2::new(-scaled_u[(h, 1)], scaled_u[(h, 0)]);
            let scaled_free = (scaled_u.row(free) * c)[0];
            if !(scaled_free.abs() > SINGULAR_DISPLACEMENTS) {
                return None;
            }
            let k = (f.row(free) * c)[0] / (u.row(free) * c)[0];
            let mut out = Matrix2::identity();
            out[(free, free)] = k;
            k.is_finite().then_some(out)
        }
    }
}

/// A held degree of freedom is removed: its row and column become those of
/// the identity, which adds a positive eigenvalue and changes no count.
fn hold(block: &mut Matrix2<f64>, held: [bool; 2]) {
    for (d, &is_held) in held.iter().enumerate() {
        if is_held {
            block.row_mut(d).fill(0.0);
            block.column_mut(d).fill(0.0);
            block[(d, d)] = 1.0;
        }
    }
}

fn symmetrise(m: &Matrix2<f64>) -> Matrix2<f64> {
    let off = 0.5 * (m[(0, 1)] + m[(1, 0)]);
    Matrix2::new(m[(0, 0)], off, off, m[(1, 1)])
}

/// The number of negative eigenvalues of a symmetric 2×2 matrix.
fn negative_eigenvalues(pivot: &Matrix2<f64>) -> usize {
    let (a, b, d) = (pivot[(0, 0)], pivot[(0, 1)], pivot[(1, 1)]);
    let det = a * d - b * b;
    if det < 0.0 {
        1
    } else if det > 0.0 && a + d < 0.0 {
        2
    } else if det == 0.0 && a + d < 0.0 {
        1
    } else {
        0
    }
}
