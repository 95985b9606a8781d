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
    __m256d, _mm256_add_pd, _mm256_fmadd_pd, _mm256_loadu_pd, _mm256_mul_pd, _mm256_set1_pd,
    _mm256_setzero_pd, _mm256_storeu_pd, _mm256_sub_pd, _mm256_xor_pd,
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
        let mut l = [0.0; 4];
        self.store(&mut l);
        super::lanes_total(l)
    }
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
