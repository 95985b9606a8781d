//! The boundary determinant by the second compound of the transfer
//! matrices (the compound-matrix method), for the root finder's many
//! evaluations.
//!
//! The 2-D space of admissible states is carried as its six Plücker
//! coordinates, the 2×2 minors p_ij = z_i0 z_j1 − z_j0 z_i1 (i < j) of any
//! basis Z of it, which a transfer matrix maps linearly: p ← C₂(T) p with
//! C₂(T)_(ij)(kl) = T_ik T_jl − T_il T_jk (Cauchy–Binet). No basis is kept,
//! so no two columns can align and nothing is re-orthonormalised: a piece
//! costs one 6×6 product, where the orthonormalised sweep's QR step, with
//! its square roots and divisions on the chain from piece to piece, cost
//! several times more.
//!
//! It is the same function as the orthonormalised sweep's det B: for an
//! orthonormal Z, ‖p‖ = 1 (Cauchy–Binet again), and Z R has the coordinates
//! det R · p with det R > 0, so det B = p_(r₀r₁)/‖p‖ whatever basis carried
//! p there. p is rescaled by powers of two on the way (exact, and the
//! quotient does not see it).

use nalgebra::{Matrix4, Matrix4x2};

use super::pieces::Discretization;
use super::transfer_sweep::{left_basis, scaled_field_matrix, scaled_point_matrix, state_scale};
use crate::model::Hold;

/// The index pairs (i, j), i < j, in the order of the coordinates.
const PAIRS: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

/// The Plücker coordinates of a 2-D subspace of [y, θ, M, Q].
type Plucker = [f64; 6];

/// C₂(T), by rows.
type Compound = [[f64; 6]; 6];

/// det B(ω), the frequency equation in orthonormalised form, times the
/// clamped intermediate supports' det U: the orthonormalised sweep's
/// value, to rounding.
pub fn boundary_determinant(disc: &Discretization, omega: f64) -> f64 {
    let scale = state_scale(disc);
    let mut p = plucker(&left_basis(disc, omega, &scale));
    let mut factor = 1.0;
    for (k, s) in disc.segments.iter().enumerate() {
        let scaled = scaled_field_matrix(disc, k, omega, &scale);
        let step = compound(&scaled);
        let at_end = scaled_point_matrix(&disc.joints[k + 1], omega, &scale)
            .map(|point| compound(&(point * scaled)));
        for piece in 0..s.piece_count {
            let last = piece + 1 == s.piece_count;
            let c = match &at_end {
                Some(with_point) if last => with_point,
                _ => &step,
            };
            let w = apply(c, &p);
            p = match disc.holds[k + 1].filter(|_| last) {
                None => rescaled(w),
                // y = 0 keeps the states W c₀, c₀ = (−W₀₁, W₀₀), whose
                // components are p₀ᵢ; the reaction adds e_Q: the span of
                // the two has p₁₃ = p₀₁, p₂₃ = p₀₂ and nothing else.
                Some(Hold::Pinned) => rescaled([0.0, 0.0, 0.0, 0.0, w[0], w[1]]),
                // det U of the states reaching it from an orthonormal
                // basis (‖p‖ = 1); after it, the reactions e_M, e_Q.
                Some(Hold::Clamped) => {
                    factor *= w[0] / norm(&p);
                    [0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
                }
            };
        }
    }
    let [r0, r1] = disc.supports.right.zero_components();
    let held = PAIRS.iter().position(|&pair| pair == (r0, r1)).unwrap_or(0);
    factor * p[held] / norm(&p)
}

fn plucker(z: &Matrix4x2<f64>) -> Plucker {
    let mut p = [0.0; 6];
    for (v, &(i, j)) in p.iter_mut().zip(&PAIRS) {
        *v = z[(i, 0)] * z[(j, 1)] - z[(j, 0)] * z[(i, 1)];
    }
    p
}

fn compound(t: &Matrix4<f64>) -> Compound {
    let t: [[f64; 4]; 4] = t.transpose().into();
    let mut c = [[0.0; 6]; 6];
    for (row, &(i, j)) in c.iter_mut().zip(&PAIRS) {
        for (entry, &(k, l)) in row.iter_mut().zip(&PAIRS) {
            *entry = t[i][k] * t[j][l] - t[i][l] * t[j][k];
        }
    }
    c
}

/// C p, each row summed as a tree (three levels, not six).
#[inline]
fn apply(c: &Compound, p: &Plucker) -> Plucker {
    let mut out = [0.0; 6];
    for (o, r) in out.iter_mut().zip(c) {
        *o =
            (r[0] * p[0] + r[1] * p[1]) + (r[2] * p[2] + r[3] * p[3]) + (r[4] * p[4] + r[5] * p[5]);
    }
    out
}

fn norm(p: &Plucker) -> f64 {
    p.iter().map(|v| v * v).sum::<f64>().sqrt()
}

/// p times the power of two that brings its largest coordinate to [1, 2),
/// once it has strayed beyond 2^±400: exact, and kept far from overflow.
fn rescaled(p: Plucker) -> Plucker {
    let largest = p.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    const FAR: f64 = 2.6e120; // 2^400
    if largest > FAR || (largest < 1.0 / FAR && largest > 0.0) {
        let exponent = largest.log2().floor() as i32;
        let factor = 2f64.powi(-exponent);
        let mut scaled = p;
        scaled.iter_mut().for_each(|v| *v *= factor);
        return scaled;
    }
    p
}
