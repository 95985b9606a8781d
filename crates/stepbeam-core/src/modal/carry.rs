//! The modes' bases on the evaluation pieces, and their mass products,
//! for several modes at once (docs/theory.md §2).
//!
//! At its natural frequency a mode is known at the joints of the count's
//! pieces; every evaluation piece inside one of those takes the joint's
//! state carried to its start, T(ω, ξ) z = W·p(ξ), and keeps its own
//! W = [z, Az, A²z, A³z]. The mass product then weighs the pieces by one
//! Gram matrix of p per segment. Both follow the same steps for every
//! mode (the pieces are the same), so they are written for N lanes, one
//! mode in each, every lane the one-mode arithmetic, bit for bit: a single
//! mode is one lane, several run in vector registers.

use nalgebra::{Matrix4, Vector4};

use super::pieces::{Discretization, SegmentPieces};
use crate::field::{TabulatedWaves, WavesInLanes};
use crate::numerics::{GaussLegendre, Lanes, Real};

/// A 4×4 matrix in lanes, by rows.
type Rows<const N: usize> = [[Lanes<N>; 4]; 4];

/// N modes to carry to the evaluation pieces `fine`: lane l at
/// `omegas[l]`, from its states at the left end of every piece of `disc`
/// (`states[l]`), with its waves of each segment (`waves[l]`).
pub(super) struct Carry<'a, const N: usize> {
    pub disc: &'a Discretization,
    pub fine: &'a [SegmentPieces],
    pub omegas: [f64; N],
    pub states: [&'a [Vector4<f64>]; N],
    pub waves: [&'a [TabulatedWaves]; N],
}

/// Each lane's bases on the evaluation pieces, and whether they are all
/// finite.
pub(super) fn carried<const N: usize>(job: &Carry<N>) -> ([Vec<Matrix4<f64>>; N], [bool; N]) {
    // The same operations either way (nothing is fused): AVX2 where the
    // CPU has it.
    #[cfg(target_arch = "x86_64")]
    if crate::numerics::has_avx2_fma() {
        // SAFETY: the CPU has just been found to have both features.
        return unsafe { carried_avx2(job) };
    }
    carried_with(job)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn carried_avx2<const N: usize>(job: &Carry<N>) -> ([Vec<Matrix4<f64>>; N], [bool; N]) {
    carried_with(job)
}

#[inline(always)]
fn carried_with<const N: usize>(job: &Carry<N>) -> ([Vec<Matrix4<f64>>; N], [bool; N]) {
    let &Carry {
        disc,
        fine,
        omegas,
        states,
        waves,
    } = job;
    let total: usize = fine.iter().map(|s| s.piece_count).sum();
    // Filled piece by piece, in order (not zeroed first).
    let mut pieces: [Vec<Matrix4<f64>>; N] = std::array::from_fn(|_| Vec::with_capacity(total));
    // Σ 0·v over every entry: 0 where all are finite, NaN otherwise.
    let mut poison = Lanes::splat(0.0);
    let mut first_state = 0;
    for (k, (coarse, fine)) in disc.segments.iter().zip(fine).enumerate() {
        let a = to_rows(omegas.map(|w| coarse.equations.system_matrix(w)));
        let segment_waves = waves.map(|w| &w[k]);
        let series = WavesInLanes::new(segment_waves);
        // The basis of the coarse piece the last fine one started in:
        // consecutive fine pieces mostly share it.
        let mut coarse_basis: Option<(usize, Rows<N>)> = None;
        for p in 0..fine.piece_count {
            let local = p as f64 * fine.piece_length_m;
            let c = ((local / coarse.piece_length_m) as usize).min(coarse.piece_count - 1);
            let xi = local - c as f64 * coarse.piece_length_m;
            let basis = match coarse_basis {
                Some((held, basis)) if held == c => basis,
                _ => {
                    let mut z = [Lanes::splat(0.0); 4];
                    for (l, states) in states.iter().enumerate() {
                        for (zi, &v) in z.iter_mut().zip(states[first_state + c].iter()) {
                            zi.0[l] = v;
                        }
                    }
                    krylov_basis(&a, &z)
                }
            };
            coarse_basis = Some((c, basis));
            let propagation = propagation(&series, segment_waves, [xi; N]);
            let z = times(&basis, &propagation);
            let basis = krylov_basis(&a, &z);
            for row in &basis {
                for &v in row {
                    poison = poison + v * 0.0;
                }
            }
            for (l, modes) in pieces.iter_mut().enumerate() {
                modes.push(Matrix4::from_fn(|r, c| basis[r][c].0[l]));
            }
        }
        first_state += coarse.piece_count;
    }
    (pieces, poison.0.map(|v| v == 0.0))
}

/// One mode's pieces and waves, as the mass product reads them.
#[derive(Clone, Copy)]
pub(super) struct Weighed<'a> {
    pub waves: &'a [TabulatedWaves],
    pub pieces: &'a [Matrix4<f64>],
}

/// ∫ (μ y_a y_b + ρI θ_a θ_b) dx over the beam for N pairs of modes, lane
/// l the pair (a[l], b[l]). On a piece, [y, θ] = R p(ξ): R the first two
/// rows of the piece's basis, and p = [α₀, β₀, α₁, β₁](ξ) of the segment's
/// waves, the same on all its pieces. So a piece gives μ R₀ᵃ G R₀ᵇᵀ +
/// ρI R₁ᵃ G R₁ᵇᵀ with the segment's G = ∫ p_a p_bᵀ dξ, taken by Gauss–
/// Legendre with points to spare for both modes' wavelengths (exact to
/// rounding: a piece is shorter than a wavelength).
pub(super) fn distributed_mass_products<const N: usize>(
    fine: &[SegmentPieces],
    first_piece: &[usize],
    a: [Weighed; N],
    b: [Weighed; N],
) -> [f64; N] {
    let pairs = Pairs {
        fine,
        first_piece,
        a,
        b,
    };
    #[cfg(target_arch = "x86_64")]
    if crate::numerics::has_avx2_fma() {
        // SAFETY: the CPU has just been found to have both features.
        return unsafe { mass_products_avx2(&pairs) };
    }
    mass_products_with(&pairs)
}

/// What [`distributed_mass_products`] weighs.
struct Pairs<'a, const N: usize> {
    fine: &'a [SegmentPieces],
    first_piece: &'a [usize],
    a: [Weighed<'a>; N],
    b: [Weighed<'a>; N],
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn mass_products_avx2<const N: usize>(pairs: &Pairs<N>) -> [f64; N] {
    mass_products_with(pairs)
}

#[inline(always)]
fn mass_products_with<const N: usize>(pairs: &Pairs<N>) -> [f64; N] {
    let &Pairs {
        fine,
        first_piece,
        a,
        b,
    } = pairs;
    // A mode's own norm (the common case) evaluates it once.
    let same = (0..N).all(|l| std::ptr::eq(a[l].pieces, b[l].pieces));
    let mut total = [0.0; N];
    for (si, s) in fine.iter().enumerate() {
        let length = s.piece_length_m;
        let rules: [&GaussLegendre; N] =
            std::array::from_fn(|l| piece_rule(&a[l].waves[si], &b[l].waves[si], length));
        let most = rules.iter().map(|r| r.nodes.len()).max().unwrap_or(0);
        let (wa, wb) = (a.map(|m| &m.waves[si]), b.map(|m| &m.waves[si]));
        let sa = WavesInLanes::new(wa);
        let sb = (!same).then(|| WavesInLanes::new(wb));
        let half = 0.5 * length;
        let mut gram: Rows<N> = [[Lanes::splat(0.0); 4]; 4];
        for i in 0..most {
            // Lane l's i-th point of its own rule; past its last, a point
            // of weight 0, which adds +0 or −0 to sums that are never −0
            // (they start at +0): nothing, exactly.
            let xi =
                std::array::from_fn(|l| rules[l].nodes.get(i).map_or(0.0, |&t| half * (t + 1.0)));
            let w = Lanes(std::array::from_fn(|l| {
                rules[l].weights.get(i).map_or(0.0, |&w| half * w)
            }));
            let pa = propagation(&sa, wa, xi);
            let pb = match &sb {
                Some(sb) => propagation(sb, wb, xi),
                None => pa,
            };
            for (row, &p) in gram.iter_mut().zip(&pa) {
                let weighted = p * w;
                for (g, &q) in row.iter_mut().zip(&pb) {
                    *g = *g + weighted * q;
                }
            }
        }
        let eq = &s.equations;
        let first = first_piece[si];
        for piece in first..first + s.piece_count {
            let mass = along(&a, &b, piece, 0, &gram) * eq.mass_per_length;
            let rotary = (eq.rotary_inertia != 0.0)
                .then(|| along(&a, &b, piece, 1, &gram) * eq.rotary_inertia);
            for (l, total) in total.iter_mut().enumerate() {
                *total += mass.0[l];
                if let Some(rotary) = rotary {
                    *total += rotary.0[l];
                }
            }
        }
    }
    total
}

/// R_a G R_bᵀ on row `row` of each lane's basis of `piece`: (R_a G)
/// first, as nalgebra does.
#[inline(always)]
fn along<const N: usize>(
    a: &[Weighed; N],
    b: &[Weighed; N],
    piece: usize,
    row: usize,
    gram: &Rows<N>,
) -> Lanes<N> {
    let (mut ra, mut rb) = ([Lanes::splat(0.0); 4], [Lanes::splat(0.0); 4]);
    for l in 0..N {
        for c in 0..4 {
            ra[c].0[l] = a[l].pieces[piece][(row, c)];
            rb[c].0[l] = b[l].pieces[piece][(row, c)];
        }
    }
    dot(&row_times(&ra, gram), &rb)
}

/// The Gauss–Legendre rule on a piece of length `length_m` for two modes'
/// waves there: points to spare for both wavelengths (exact to rounding:
/// a piece is shorter than a wavelength).
pub(super) fn piece_rule(
    a: &TabulatedWaves,
    b: &TabulatedWaves,
    length_m: f64,
) -> &'static GaussLegendre {
    let wavenumber = (-a.waves.p2).sqrt().max((-b.waves.p2).sqrt());
    let points = ((wavenumber * length_m).ceil() as usize + 8).clamp(8, 64);
    GaussLegendre::get(points)
}

/// N matrices as one in lanes.
#[inline(always)]
fn to_rows<const N: usize>(m: [Matrix4<f64>; N]) -> Rows<N> {
    std::array::from_fn(|r| std::array::from_fn(|c| Lanes(std::array::from_fn(|l| m[l][(r, c)]))))
}

/// p of each lane's waves at its own x: in lanes where every one takes
/// its series, else lane by lane.
#[inline(always)]
fn propagation<const N: usize>(
    series: &WavesInLanes<N>,
    waves: [&TabulatedWaves; N],
    x: [f64; N],
) -> [Lanes<N>; 4] {
    if let Some(p) = series.propagation(x) {
        return p;
    }
    let each = std::array::from_fn::<_, N, _>(|l| waves[l].propagation(x[l]).as_vector());
    std::array::from_fn(|i| Lanes(std::array::from_fn(|l| each[l][i])))
}

/// [z, Az, A²z, A³z].
#[inline(always)]
fn krylov_basis<const N: usize>(a: &Rows<N>, z: &[Lanes<N>; 4]) -> Rows<N> {
    let az = times(a, z);
    let a2z = times(a, &az);
    let a3z = times(a, &a2z);
    std::array::from_fn(|r| [z[r], az[r], a2z[r], a3z[r]])
}

/// M v, each row summed in order (nalgebra's order, so that a lane is the
/// one-mode product bit for bit). `dot` of each row in lanes would be the
/// same arithmetic; written lane by lane, the compiler vectorises it.
#[inline(always)]
fn times<const N: usize>(m: &Rows<N>, v: &[Lanes<N>; 4]) -> [Lanes<N>; 4] {
    let mut out = [Lanes::splat(0.0); 4];
    for (o, row) in out.iter_mut().zip(m) {
        for l in 0..N {
            o.0[l] = ((row[0].0[l] * v[0].0[l] + row[1].0[l] * v[1].0[l])
                + row[2].0[l] * v[2].0[l])
                + row[3].0[l] * v[3].0[l];
        }
    }
    out
}

/// r M for a row r, each column summed in order.
#[inline(always)]
fn row_times<T: Real>(r: &[T; 4], m: &[[T; 4]; 4]) -> [T; 4] {
    std::array::from_fn(|c| ((r[0] * m[0][c] + r[1] * m[1][c]) + r[2] * m[2][c]) + r[3] * m[3][c])
}

#[inline(always)]
fn dot<T: Real>(a: &[T; 4], b: &[T; 4]) -> T {
    ((a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]) + a[3] * b[3]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Beam, BeamTheory};

    /// A lane whose states hold an infinity or a NaN is flagged, and only
    /// that lane: the flag is what refuses a shape that is not finite.
    #[test]
    fn a_lane_that_is_not_finite_is_flagged_alone() {
        let beam = Beam::paper_table1();
        let omega = 2000.0;
        let disc = Discretization::new(&beam, BeamTheory::Timoshenko, 1.2 * omega).expect("pieces");
        let waves: Vec<TabulatedWaves> = disc
            .segments
            .iter()
            .map(|s| TabulatedWaves::new(s.equations.waves(omega)))
            .collect();
        let good = vec![Vector4::new(1.0, 0.5, -2.0, 3.0); disc.piece_count()];
        let mut infinite = good.clone();
        infinite[2][2] = f64::INFINITY;
        let mut not_a_number = good.clone();
        not_a_number[4][0] = f64::NAN;
        let (pieces, finite) = carried(&Carry {
            disc: &disc,
            fine: &disc.segments,
            omegas: [omega; 4],
            states: [&good, &infinite, &good, &not_a_number],
            waves: [&waves, &waves, &waves, &waves],
        });
        assert_eq!(finite, [true, false, true, false]);
        assert!(pieces[0].iter().all(|p| p.iter().all(|v| v.is_finite())));
        assert_eq!(pieces[0], pieces[2]);
    }
}
