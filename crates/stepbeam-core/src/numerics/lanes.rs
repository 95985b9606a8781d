//! Four doubles in one AVX2 register, for the transit's per-step kernels
//! (the step runs a few hundred thousand times a second in a study, over
//! a handful of modes, where the compiler's own vectorisation splits the
//! work into halves and spills them).
//!
//! Every function has the features it needs enabled, so that it inlines
//! into a kernel compiled with them and is unsafe to call from anywhere
//! else: a kernel is reached only after [`super::has_avx2_fma`] said yes.
//! Each kernel keeps a scalar twin for other CPUs, written in the same
//! order of operations (four partial sums, added pairwise), which the
//! tests hold it to, bit for bit.

use std::arch::x86_64::{
    __m256d, _mm_add_pd, _mm_add_sd, _mm_cvtsd_f64, _mm_unpackhi_pd, _mm256_add_pd,
    _mm256_castpd256_pd128, _mm256_extractf128_pd, _mm256_fmadd_pd, _mm256_hadd_pd,
    _mm256_loadu_pd, _mm256_mul_pd, _mm256_permute2f128_pd, _mm256_set1_pd, _mm256_setzero_pd,
    _mm256_storeu_pd, _mm256_sub_pd, _mm256_xor_pd,
};

/// A slice's whole groups of four: what a kernel loads a register at a
/// time (the rest, fewer than four, it takes one by one).
pub(crate) fn whole_groups(v: &[f64]) -> &[[f64; 4]] {
    v.as_chunks::<4>().0
}

/// [`whole_groups`], to write.
pub(crate) fn whole_groups_mut(v: &mut [f64]) -> &mut [[f64; 4]] {
    v.as_chunks_mut::<4>().0
}

/// Four lanes of f64.
#[derive(Clone, Copy)]
pub(crate) struct F64x4(__m256d);

impl F64x4 {
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn load(v: &[f64; 4]) -> F64x4 {
        // SAFETY: four doubles are read from an array of four.
        F64x4(unsafe { _mm256_loadu_pd(v.as_ptr()) })
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn store(self, out: &mut [f64; 4]) {
        // SAFETY: four doubles are written to an array of four.
        unsafe { _mm256_storeu_pd(out.as_mut_ptr(), self.0) }
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn splat(x: f64) -> F64x4 {
        F64x4(_mm256_set1_pd(x))
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn zero() -> F64x4 {
        F64x4(_mm256_setzero_pd())
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn add(self, other: F64x4) -> F64x4 {
        F64x4(_mm256_add_pd(self.0, other.0))
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn sub(self, other: F64x4) -> F64x4 {
        F64x4(_mm256_sub_pd(self.0, other.0))
    }

    /// −self, exactly (the sign bit flipped).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn neg(self) -> F64x4 {
        F64x4(_mm256_xor_pd(self.0, _mm256_set1_pd(-0.0)))
    }

    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn mul(self, other: F64x4) -> F64x4 {
        F64x4(_mm256_mul_pd(self.0, other.0))
    }

    /// self · b + c, rounded once (as [`f64::mul_add`]).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn mul_add(self, b: F64x4, c: F64x4) -> F64x4 {
        F64x4(_mm256_fmadd_pd(self.0, b.0, c.0))
    }

    /// (l₀ + l₂) + (l₁ + l₃): four partial sums added as the scalar
    /// kernels add theirs.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn sum(self) -> f64 {
        // In registers (a round trip through memory would stall a step's
        // chain): [l₀ + l₂, l₁ + l₃], then the pair.
        let pairs = _mm_add_pd(
            _mm256_castpd256_pd128(self.0),
            _mm256_extractf128_pd::<1>(self.0),
        );
        _mm_cvtsd_f64(_mm_add_sd(pairs, _mm_unpackhi_pd(pairs, pairs)))
    }
}

/// [`F64x4::sum`] of four registers at once, each added in its order
/// ((l₀ + l₂) + (l₁ + l₃)), so each is that sum to the bit: the lanes two
/// and two across the pairs, then each pair's halves side by side.
#[inline]
#[target_feature(enable = "avx2,fma")]
pub(crate) fn sums4([a, b, c, d]: [F64x4; 4]) -> [f64; 4] {
    // [a₀ + a₂, a₁ + a₃, b₀ + b₂, b₁ + b₃], and c's and d's.
    let ab = _mm256_add_pd(
        _mm256_permute2f128_pd::<0x20>(a.0, b.0),
        _mm256_permute2f128_pd::<0x31>(a.0, b.0),
    );
    let cd = _mm256_add_pd(
        _mm256_permute2f128_pd::<0x20>(c.0, d.0),
        _mm256_permute2f128_pd::<0x31>(c.0, d.0),
    );
    // [a, c, b, d].
    let totals = _mm256_hadd_pd(ab, cd);
    let (low, high) = (
        _mm256_castpd256_pd128(totals),
        _mm256_extractf128_pd::<1>(totals),
    );
    [
        _mm_cvtsd_f64(low),
        _mm_cvtsd_f64(high),
        _mm_cvtsd_f64(_mm_unpackhi_pd(low, low)),
        _mm_cvtsd_f64(_mm_unpackhi_pd(high, high)),
    ]
}

/// Whether this CPU runs the AVX kernels, for their tests: where it does
/// not, the scalar twin (`twin`) is the only one run, and the test says so.
#[cfg(test)]
pub(crate) fn runs_the_kernels(twin: &str) -> bool {
    let runs = super::has_avx2_fma();
    if !runs {
        eprintln!("no AVX2 and FMA on this CPU: {twin} is the only one run");
    }
    runs
}

/// Numbers of mixed signs and sizes (10⁻³ to 10³), the same on every run:
/// inputs for the tests that hold each AVX kernel to its scalar twin.
#[cfg(test)]
pub(crate) fn test_values(count: usize, seed: u64) -> Vec<f64> {
    let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    (0..count)
        .map(|_| {
            // xorshift64*: enough spread for arithmetic, not a statistic.
            state ^= state >> 12;
            state ^= state << 25;
            state ^= state >> 27;
            let bits = state.wrapping_mul(0x2545_F491_4F6C_DD1D);
            let unit = (bits >> 11) as f64 / (1u64 << 53) as f64;
            let sign = if bits & 1 == 0 { 1.0 } else { -1.0 };
            sign * 10f64.powf(6.0 * unit - 3.0)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_sums_in_registers_are_the_lanes_added_as_dot_adds_them() {
        if !runs_the_kernels("no sum in registers") {
            return;
        }
        for seed in 0..50 {
            let values = test_values(16, 900 + seed);
            let lanes: Vec<[f64; 4]> = whole_groups(&values).to_vec();
            let expected = lanes.iter().map(|&l| super::super::lanes_total(l));
            // SAFETY: the CPU has both features (checked above).
            let (one_by_one, four): (Vec<f64>, [f64; 4]) = unsafe {
                let registers: [F64x4; 4] = std::array::from_fn(|k| F64x4::load(&lanes[k]));
                (
                    registers.iter().map(|r| r.sum()).collect(),
                    sums4(registers),
                )
            };
            let expected: Vec<f64> = expected.collect();
            assert_eq!(one_by_one, expected, "seed {seed}");
            assert_eq!(four.to_vec(), expected, "seed {seed}");
        }
    }
}
