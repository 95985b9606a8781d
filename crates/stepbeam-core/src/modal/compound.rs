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
use super::transfer_sweep::{
    in_scaled_units_in_lanes, left_basis, scaled_point_matrix, state_scale,
};
use crate::model::Hold;
use crate::numerics::{InLanes, Lanes, Real, in_arrays, in_vectors, lane_matrix, lane_of};

/// The index pairs (i, j), i < j, in the order of the coordinates.
const PAIRS: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];

/// The Plücker coordinates of a 2-D subspace of [y, θ, M, Q].
type Plucker = [f64; 6];

/// C₂(T), by rows.
type Compound = [[f64; 6]; 6];

/// How many frequencies [`boundary_determinants`] takes at once.
pub const DETERMINANTS_AT_ONCE: usize = 4;

/// det B(ω), the frequency equation in orthonormalised form, times the
/// clamped intermediate supports' det U: the orthonormalised sweep's
/// value, to rounding.
pub fn boundary_determinant(disc: &Discretization, omega: f64) -> f64 {
    let [value] = in_lanes::<1>(disc, &[omega]);
    value
}

/// [`boundary_determinant`] at several frequencies at once, each the
/// same value bit for bit.
pub fn boundary_determinants(
    disc: &Discretization,
    omegas: &[f64; DETERMINANTS_AT_ONCE],
) -> [f64; DETERMINANTS_AT_ONCE] {
    in_lanes(disc, omegas)
}

/// [`boundary_determinant`] at eight frequencies, each the same value bit
/// for bit: in one AVX-512 register where the CPU has it (about the cost
/// of a call of four), else in two calls of four.
pub fn boundary_determinants_eight(disc: &Discretization, omegas: &[f64; 8]) -> [f64; 8] {
    #[cfg(target_arch = "x86_64")]
    if crate::numerics::has_avx512() {
        // SAFETY: the CPU has just been found to have both features.
        return unsafe { determinants_avx512(disc, omegas) };
    }
    let (low, high) = omegas.split_at(DETERMINANTS_AT_ONCE);
    let [low, high] = [low, high].map(|half| {
        let half: [f64; DETERMINANTS_AT_ONCE] = std::array::from_fn(|l| half[l]);
        in_lanes(disc, &half)
    });
    std::array::from_fn(|l| if l < 4 { low[l] } else { high[l - 4] })
}

/// The sweep in `N` plain lanes (vectorised by the compiler).
fn in_lanes<const N: usize>(disc: &Discretization, omegas: &[f64; N]) -> [f64; N] {
    // The tables' Horner sweep fuses its multiply-adds where the CPU can,
    // as `horner_four` does.
    #[cfg(target_arch = "x86_64")]
    if crate::numerics::has_avx2_fma() {
        // SAFETY: the CPU has just been found to have both features.
        return unsafe { determinants_fma(disc, omegas) };
    }
    determinants_with::<N, Lanes<N>>(disc, omegas, |a, b, c| a * b + c)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn determinants_fma<const N: usize>(disc: &Discretization, omegas: &[f64; N]) -> [f64; N] {
    determinants_with::<N, Lanes<N>>(disc, omegas, Lanes::mul_add)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
fn determinants_avx512(disc: &Discretization, omegas: &[f64; 8]) -> [f64; 8] {
    use crate::numerics::wide::F64x8;
    determinants_with::<8, F64x8>(disc, omegas, F64x8::mul_add)
}

/// The sweep in lanes: the field matrices, their compounds and the
/// products in lanes, the supports' and attachments' matrices lane by
/// lane. `multiply_add` is the tables' Horner step.
#[inline(always)]
fn determinants_with<const N: usize, V: InLanes<N>>(
    disc: &Discretization,
    omegas: &[f64; N],
    multiply_add: impl Fn(V, V, V) -> V + Copy,
) -> [f64; N] {
    let scale = state_scale(disc);
    let inverse = scale.map(|v| 1.0 / v);
    let starts: [Plucker; N] =
        std::array::from_fn(|lane| plucker(&left_basis(disc, omegas[lane], &scale)));
    let mut p = [[0.0; N]; 6];
    for (lane, start) in starts.iter().enumerate() {
        for (v, &x) in p.iter_mut().zip(start) {
            v[lane] = x;
        }
    }
    let mut p: [V; 6] = in_vectors(&p);
    let mut factor = [1.0; N];
    for (k, s) in disc.segments.iter().enumerate() {
        let t: [V; 16] = disc.field_entries(k, omegas, multiply_add);
        let scaled = in_scaled_units_in_lanes(&t, &scale, &inverse);
        let step = compound_of_rows(&scaled);
        let joint = &disc.joints[k + 1];
        for piece in 0..s.piece_count {
            let last = piece + 1 == s.piece_count;
            let w = if last && !joint.is_nothing() {
                // The point matrix of what is attached, lane by lane (in
                // one, its dynamic stiffness may vanish).
                let (scaled, step, p) = (
                    scaled.map(|row| in_arrays(&row)),
                    step.map(|row| in_arrays(&row)),
                    in_arrays(&p),
                );
                let mut w = [[0.0; N]; 6];
                for (lane, &omega) in omegas.iter().enumerate() {
                    let c = match scaled_point_matrix(joint, omega, &scale) {
                        Some(point) => compound(&(point * lane_matrix(&scaled, lane))),
                        None => step.map(|row| lane_of(&row, lane)),
                    };
                    for (v, x) in w.iter_mut().zip(apply(&c, &lane_of(&p, lane))) {
                        v[lane] = x;
                    }
                }
                in_vectors(&w)
            } else {
                apply(&step, &p)
            };
            p = match disc.holds[k + 1].filter(|_| last) {
                None => rescaled(w),
                // y = 0 keeps the states W c₀, c₀ = (−W₀₁, W₀₀), whose
                // components are p₀ᵢ; the reaction adds e_Q: the span of
                // the two has p₁₃ = p₀₁, p₂₃ = p₀₂ and nothing else.
                Some(Hold::Pinned) => {
                    let zero = V::splat(0.0);
                    rescaled([zero, zero, zero, zero, w[0], w[1]])
                }
                // det U of the states reaching it from an orthonormal
                // basis (‖p‖ = 1); after it, the reactions e_M, e_Q.
                Some(Hold::Clamped) => {
                    let (w0, p) = (w[0].lanes(), in_arrays(&p));
                    for (lane, f) in factor.iter_mut().enumerate() {
                        *f *= w0[lane] / norm(&lane_of(&p, lane));
                    }
                    let mut reactions = [V::splat(0.0); 6];
                    reactions[5] = V::splat(1.0);
                    reactions
                }
            };
        }
    }
    let [r0, r1] = disc.supports.right.zero_components();
    let held = PAIRS.iter().position(|&pair| pair == (r0, r1)).unwrap_or(0);
    let p = in_arrays(&p);
    std::array::from_fn(|lane| {
        let p = lane_of(&p, lane);
        factor[lane] * p[held] / norm(&p)
    })
}

fn plucker(z: &Matrix4x2<f64>) -> Plucker {
    let mut p = [0.0; 6];
    for (v, &(i, j)) in p.iter_mut().zip(&PAIRS) {
        *v = z[(i, 0)] * z[(j, 1)] - z[(j, 0)] * z[(i, 1)];
    }
    p
}

fn compound(t: &Matrix4<f64>) -> Compound {
    compound_of_rows(&t.transpose().into())
}

/// C₂ of the matrix with rows `t`, in f64 or in lanes.
#[inline(always)]
fn compound_of_rows<T: Real>(t: &[[T; 4]; 4]) -> [[T; 6]; 6] {
    let mut c = [[T::splat(0.0); 6]; 6];
    for (row, &(i, j)) in c.iter_mut().zip(&PAIRS) {
        for (entry, &(k, l)) in row.iter_mut().zip(&PAIRS) {
            *entry = t[i][k] * t[j][l] - t[i][l] * t[j][k];
        }
    }
    c
}

/// C p, each row summed as a tree (three levels, not six).
#[inline(always)]
fn apply<T: Real>(c: &[[T; 6]; 6], p: &[T; 6]) -> [T; 6] {
    let mut out = [T::splat(0.0); 6];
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
/// In lanes, the largest is found in lanes, and only a lane that strayed
/// is scaled, by its own power of two.
#[inline(always)]
fn rescaled<const N: usize, V: InLanes<N>>(p: [V; 6]) -> [V; 6] {
    let largest = p.iter().fold(V::splat(0.0), |m, &v| v.abs_max(m)).lanes();
    const FAR: f64 = 2.6e120; // 2^400
    let strayed = |l: f64| l > FAR || (l < 1.0 / FAR && l > 0.0);
    if !largest.iter().any(|&l| strayed(l)) {
        return p;
    }
    let mut out = in_arrays(&p);
    for (lane, &l) in largest.iter().enumerate() {
        if strayed(l) {
            let factor = 2f64.powi(-(l.log2().floor() as i32));
            for v in &mut out {
                v[lane] *= factor;
            }
        }
    }
    in_vectors(&out)
}
