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
use crate::numerics::{InLanes, Lanes, Real, in_arrays, in_vectors, lane_matrix};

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
/// sweep; the root finder's evaluations take the compound matrices, `compound.rs`).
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

/// Sweeps at N frequencies at once, lane l [`sweep`] at `omegas[l]` bit for
/// bit (its arithmetic in lanes, in nalgebra's order of operations); `None`
/// where the beam has an intermediate support, whose reductions the caller
/// then sweeps one frequency at a time. The chain from piece to piece (a QR
/// step's square roots and divisions) is the same at every frequency: side
/// by side, several run in about the time of one.
pub(super) fn sweeps<const N: usize>(
    disc: &Discretization,
    omegas: &[f64; N],
) -> Option<[TransferSweep; N]> {
    if disc.holds.iter().any(Option::is_some) {
        return None;
    }
    #[cfg(target_arch = "x86_64")]
    {
        if N == 8 && crate::numerics::has_avx512() {
            let eight: [f64; 8] = std::array::from_fn(|l| omegas[l]);
            // SAFETY: the CPU has just been found to have both features.
            let swept: Vec<TransferSweep> = unsafe { sweeps_avx512(disc, &eight) }.into();
            return swept.try_into().ok();
        }
        if crate::numerics::has_avx2_fma() {
            // SAFETY: the CPU has just been found to have both features.
            return Some(unsafe { sweeps_avx2(disc, omegas) });
        }
    }
    Some(sweeps_with::<N, Lanes<N>>(disc, omegas, |a, b, c| {
        a * b + c
    }))
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn sweeps_avx2<const N: usize>(disc: &Discretization, omegas: &[f64; N]) -> [TransferSweep; N] {
    sweeps_with::<N, Lanes<N>>(disc, omegas, Lanes::mul_add)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
fn sweeps_avx512(disc: &Discretization, omegas: &[f64; 8]) -> [TransferSweep; 8] {
    use crate::numerics::wide::F64x8;
    sweeps_with::<8, F64x8>(disc, omegas, F64x8::mul_add)
}

/// A 4×2 basis in lanes, by rows.
type BasisInLanes<V> = [[V; 2]; 4];

/// [`sweep_with`] in lanes; `multiply_add` is the tables' Horner step.
#[inline(always)]
fn sweeps_with<const N: usize, V: InLanes<N>>(
    disc: &Discretization,
    omegas: &[f64; N],
    multiply_add: impl Fn(V, V, V) -> V + Copy,
) -> [TransferSweep; N] {
    let scale = state_scale(disc);
    let inverse = scale.map(|v| 1.0 / v);
    let pieces = disc.piece_count();
    let mut bases: [Vec<Matrix4x2<f64>>; N] =
        std::array::from_fn(|_| Vec::with_capacity(pieces + 1));
    let mut back: [Vec<Matrix2<f64>>; N] = std::array::from_fn(|_| Vec::with_capacity(pieces));
    let mut start = [[[0.0; N]; 2]; 4];
    for (l, &omega) in omegas.iter().enumerate() {
        let left = left_basis(disc, omega, &scale);
        for (r, row) in start.iter_mut().enumerate() {
            for (c, entry) in row.iter_mut().enumerate() {
                entry[l] = left[(r, c)];
            }
        }
        bases[l].push(left);
    }
    let mut basis: BasisInLanes<V> = start.map(|row| in_vectors(&row));
    for (k, s) in disc.segments.iter().enumerate() {
        let t: [V; 16] = disc.field_entries(k, omegas, multiply_add);
        let scaled = in_scaled_units_in_lanes(&t, &scale, &inverse);
        // The last piece's matrix after what is attached at its end, lane
        // by lane (in one, the attachment's dynamic stiffness may vanish).
        let joint = &disc.joints[k + 1];
        let with_point = (!joint.is_nothing()).then(|| {
            let pieces = scaled.map(|row| in_arrays(&row));
            let mut product = [[[0.0; N]; 4]; 4];
            for (l, &omega) in omegas.iter().enumerate() {
                let piece = lane_matrix(&pieces, l);
                let m = match scaled_point_matrix(joint, omega, &scale) {
                    Some(point) => point * piece,
                    None => piece,
                };
                for (r, row) in product.iter_mut().enumerate() {
                    for (c, entry) in row.iter_mut().enumerate() {
                        entry[l] = m[(r, c)];
                    }
                }
            }
            product.map(|row| in_vectors(&row))
        });
        for piece in 0..s.piece_count {
            let step = match &with_point {
                Some(m) if piece + 1 == s.piece_count => m,
                _ => &scaled,
            };
            let (q, [r11, r12, r22]) = orthonormalised(&times_basis(step, &basis));
            let q_lanes = q.map(|row| in_arrays(&row));
            for (l, bases) in bases.iter_mut().enumerate() {
                bases.push(Matrix4x2::from_fn(|i, j| q_lanes[i][j][l]));
            }
            // R⁻¹ as nalgebra's `try_inverse` takes it (zeros where R is
            // singular), R = [r₁₁ r₁₂; 0 r₂₂].
            let zero = V::splat(0.0);
            let determinant = r11 * r22 - zero * r12;
            let entries = [
                r22.divided_by(determinant).lanes(),
                (-r12).divided_by(determinant).lanes(),
                (-zero).divided_by(determinant).lanes(),
                r11.divided_by(determinant).lanes(),
            ];
            let determinant = determinant.lanes();
            for (l, back) in back.iter_mut().enumerate() {
                back.push(if determinant[l] == 0.0 {
                    Matrix2::zeros()
                } else {
                    Matrix2::new(entries[0][l], entries[1][l], entries[2][l], entries[3][l])
                });
            }
            basis = q;
        }
    }
    let (mut bases, mut back) = (bases.into_iter(), back.into_iter());
    std::array::from_fn(|_| TransferSweep {
        bases: bases.next().unwrap_or_default(),
        back: back.next().unwrap_or_default(),
        scale,
        clamped: Vec::new(),
    })
}

/// T Z in lanes, each entry summed from the first column on, as nalgebra's
/// product sums it.
#[inline(always)]
fn times_basis<V: Real>(t: &[[V; 4]; 4], z: &BasisInLanes<V>) -> BasisInLanes<V> {
    let mut out = [[V::splat(0.0); 2]; 4];
    for (o, row) in out.iter_mut().zip(t) {
        for (j, entry) in o.iter_mut().enumerate() {
            *entry = ((row[0] * z[0][j] + row[1] * z[1][j]) + row[2] * z[2][j]) + row[3] * z[3][j];
        }
    }
    out
}

/// [`orthonormalise`] in lanes: Q, and R's r₁₁, r₁₂, r₂₂.
#[inline(always)]
fn orthonormalised<const N: usize, V: InLanes<N>>(
    w: &BasisInLanes<V>,
) -> (BasisInLanes<V>, [V; 3]) {
    // nalgebra's dot product of four: (x₀y₀ + x₂y₂) + (x₁y₁ + x₃y₃); its
    // norm √(0 + x·x).
    let dot = |x: [V; 4], y: [V; 4]| (x[0] * y[0] + x[2] * y[2]) + (x[1] * y[1] + x[3] * y[3]);
    let norm = |x: [V; 4]| (V::splat(0.0) + dot(x, x)).sqrt();
    let a = [w[0][0], w[1][0], w[2][0], w[3][0]];
    let b = [w[0][1], w[1][1], w[2][1], w[3][1]];
    let r11 = norm(a);
    let q1 = a.map(|x| x.divided_by(r11));
    let mut r12 = dot(q1, b);
    let mut v = [V::splat(0.0); 4];
    for ((v, &b), &q) in v.iter_mut().zip(&b).zip(&q1) {
        *v = b - q * r12;
    }
    let again = dot(q1, v);
    for (v, &q) in v.iter_mut().zip(&q1) {
        *v = *v - q * again;
    }
    r12 = r12 + again;
    let r22 = norm(v);
    let q2 = v.map(|x| x.divided_by(r22));
    let mut q = [[V::splat(0.0); 2]; 4];
    for (row, (&x, &y)) in q.iter_mut().zip(q1.iter().zip(&q2)) {
        *row = [x, y];
    }
    (q, [r11, r12, r22])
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

/// [`in_scaled_units`] in lanes, on T's entries row by row: in each lane
/// the same products; `inverse` holds the reciprocals of `scale`.
#[inline(always)]
pub(super) fn in_scaled_units_in_lanes<V: Real>(
    t: &[V; 16],
    scale: &Vector4<f64>,
    inverse: &Vector4<f64>,
) -> [[V; 4]; 4] {
    let mut scaled = [[V::splat(0.0); 4]; 4];
    for (r, row) in scaled.iter_mut().enumerate() {
        for (c, entry) in row.iter_mut().enumerate() {
            *entry = t[4 * r + c] * scale[r] * inverse[c];
        }
    }
    scaled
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
/// re-orthogonalisation; R has a positive diagonal. Inlined: out of line,
/// the count's sweep, compiled for AVX2, calls a copy compiled without.
#[inline(always)]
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Attachment, BeamTheory};
    use crate::scenario::{Draft, PRESETS};

    /// The sweeps taken four and eight at a time (eight in one AVX-512
    /// register where the CPU has it), each lane against the sweep at its
    /// own ω alone: every basis and every way back, bit for bit, on every
    /// built-in beam and on the paper's beam with a sprung mass and a
    /// rotary inertia at a joint, both theories, the pieces tabulated and
    /// not, the frequencies spread past the table's limit in one call;
    /// and no answer where the beam has an intermediate support.
    #[test]
    fn sweeps_side_by_side_are_each_frequency_s_own() {
        let mut beams: Vec<_> = PRESETS
            .iter()
            .map(|p| {
                Draft::preset(p.name)
                    .expect("preset")
                    .validate()
                    .expect("valid")
                    .beam
            })
            .collect();
        let mut attached = Draft::preset("paper")
            .expect("preset")
            .validate()
            .expect("valid")
            .beam;
        attached.attachments.push(Attachment {
            x_m: attached.segments[0].length_m,
            mass_kg: 3.0,
            rotary_inertia_kg_m2: 0.02,
            stiffness_n_per_m: 2e5,
            rotational_stiffness_n_m_per_rad: 0.0,
        });
        beams.push(attached);
        let mut compared = 0;
        for beam in &beams {
            for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
                let top = 12_000.0;
                let mut disc = Discretization::new(beam, theory, top).expect("pieces");
                for tabulated in [false, true] {
                    if tabulated {
                        disc.tabulate_fields();
                    }
                    for i in 0..6 {
                        let eight: [f64; 8] = std::array::from_fn(|l| {
                            top * (0.02 + (i as f64 + 6.0 * l as f64) / 46.0)
                        });
                        let four: [f64; 4] = std::array::from_fn(|l| eight[2 * l + 1]);
                        let together = (sweeps(&disc, &eight), sweeps(&disc, &four));
                        let held = disc.holds.iter().any(Option::is_some);
                        let (Some(eight_swept), Some(four_swept)) = together else {
                            assert!(
                                held,
                                "no sweeps side by side on a beam without supports inside"
                            );
                            continue;
                        };
                        assert!(!held);
                        let pairs = eight
                            .iter()
                            .zip(&eight_swept)
                            .chain(four.iter().zip(&four_swept));
                        for (&omega, lane) in pairs {
                            let alone = sweep(&disc, omega);
                            let bits =
                                |m: &[f64]| m.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                            assert_eq!(lane.bases.len(), alone.bases.len());
                            assert_eq!(lane.back.len(), alone.back.len());
                            for (a, b) in lane.bases.iter().zip(&alone.bases) {
                                assert_eq!(bits(a.as_slice()), bits(b.as_slice()), "ω = {omega}");
                            }
                            for (a, b) in lane.back.iter().zip(&alone.back) {
                                assert_eq!(bits(a.as_slice()), bits(b.as_slice()), "ω = {omega}");
                            }
                            assert!(alone.clamped.is_empty() && lane.clamped.is_empty());
                            compared += 1;
                        }
                    }
                }
            }
        }
        assert!(compared > 1000, "{compared}");
    }
}
