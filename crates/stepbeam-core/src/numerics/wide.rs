//! Eight doubles in one AVX-512 register, for the frequency search's
//! determinants: eight searches' frequencies swept together cost about
//! what four cost in AVX2, where the compiler's own vectorisation of
//! eight lanes (two registers a value) spills, or with AVX-512 enabled
//! gathers and scatters.
//!
//! Every operation is the scalar one in each lane, so a lane is the
//! one-frequency sweep bit for bit. An `F64x8` is made only inside a
//! function compiled for AVX-512F and FMA, reached after
//! [`super::has_avx512`] said yes; its operations are unsafe anywhere
//! else.

use std::arch::x86_64::{
    __m512d, _CMP_UNORD_Q, _mm512_abs_pd, _mm512_add_pd, _mm512_castpd_si512, _mm512_castsi512_pd,
    _mm512_cmp_pd_mask, _mm512_div_pd, _mm512_fmadd_pd, _mm512_loadu_pd, _mm512_mask_blend_pd,
    _mm512_max_pd, _mm512_mul_pd, _mm512_set1_epi64, _mm512_set1_pd, _mm512_sqrt_pd,
    _mm512_storeu_pd, _mm512_sub_pd, _mm512_xor_si512,
};
use std::ops::{Add, Mul, Neg, Sub};

use super::lanewise::{InLanes, Real};

/// Eight lanes of f64.
#[derive(Clone, Copy)]
pub(crate) struct F64x8(__m512d);

impl F64x8 {
    /// self · b + c in each lane, rounded once (as [`f64::mul_add`]).
    #[inline(always)]
    pub(crate) fn mul_add(self, b: F64x8, c: F64x8) -> F64x8 {
        // SAFETY: an F64x8 exists only where AVX-512F and FMA do.
        F64x8(unsafe { _mm512_fmadd_pd(self.0, b.0, c.0) })
    }
}

impl Add for F64x8 {
    type Output = F64x8;
    #[inline(always)]
    fn add(self, other: F64x8) -> F64x8 {
        // SAFETY: as for `mul_add`.
        F64x8(unsafe { _mm512_add_pd(self.0, other.0) })
    }
}

impl Sub for F64x8 {
    type Output = F64x8;
    #[inline(always)]
    fn sub(self, other: F64x8) -> F64x8 {
        // SAFETY: as for `mul_add`.
        F64x8(unsafe { _mm512_sub_pd(self.0, other.0) })
    }
}

impl Mul for F64x8 {
    type Output = F64x8;
    #[inline(always)]
    fn mul(self, other: F64x8) -> F64x8 {
        // SAFETY: as for `mul_add`.
        F64x8(unsafe { _mm512_mul_pd(self.0, other.0) })
    }
}

impl Mul<f64> for F64x8 {
    type Output = F64x8;
    #[inline(always)]
    fn mul(self, x: f64) -> F64x8 {
        self * F64x8::splat(x)
    }
}

impl Neg for F64x8 {
    type Output = F64x8;
    /// The sign bit flipped, as −x does (0 − x would give +0 for +0).
    #[inline(always)]
    fn neg(self) -> F64x8 {
        // SAFETY: as for `mul_add`.
        F64x8(unsafe {
            _mm512_castsi512_pd(_mm512_xor_si512(
                _mm512_castpd_si512(self.0),
                _mm512_set1_epi64(i64::MIN),
            ))
        })
    }
}

impl Real for F64x8 {
    #[inline(always)]
    fn splat(x: f64) -> F64x8 {
        // SAFETY: as for `mul_add`.
        F64x8(unsafe { _mm512_set1_pd(x) })
    }
}

impl InLanes<8> for F64x8 {
    #[inline(always)]
    fn from_lanes(v: [f64; 8]) -> F64x8 {
        // SAFETY: eight doubles read from an array of eight; and as for
        // `mul_add`.
        F64x8(unsafe { _mm512_loadu_pd(v.as_ptr()) })
    }

    #[inline(always)]
    fn lanes(self) -> [f64; 8] {
        let mut out = [0.0; 8];
        // SAFETY: eight doubles written to an array of eight; and as for
        // `mul_add`.
        unsafe { _mm512_storeu_pd(out.as_mut_ptr(), self.0) };
        out
    }

    /// floor.max(|self|) in each lane, f64::max's NaN rule included: a
    /// NaN lane of either gives the other.
    #[inline(always)]
    fn abs_max(self, floor: F64x8) -> F64x8 {
        // SAFETY: as for `mul_add`.
        unsafe {
            let size = _mm512_abs_pd(self.0);
            // MAXPD gives its second operand where either is NaN: the
            // floor where |self| is, and |self| where the floor is.
            let largest = _mm512_max_pd(size, floor.0);
            let floor_nan = _mm512_cmp_pd_mask::<_CMP_UNORD_Q>(floor.0, floor.0);
            F64x8(_mm512_mask_blend_pd(floor_nan, largest, size))
        }
    }

    #[inline(always)]
    fn divided_by(self, other: F64x8) -> F64x8 {
        // SAFETY: as for `mul_add`.
        F64x8(unsafe { _mm512_div_pd(self.0, other.0) })
    }

    #[inline(always)]
    fn sqrt(self) -> F64x8 {
        // SAFETY: as for `mul_add`.
        F64x8(unsafe { _mm512_sqrt_pd(self.0) })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::has_avx512;
    use crate::numerics::lanes::test_values;

    /// Each operation of eight lanes at once against the scalar one in
    /// each lane, bit for bit, on numbers of mixed signs and sizes and on
    /// the edge cases: the sign of −0, and f64::max's rule for a NaN.
    #[test]
    fn each_lane_is_the_scalar_operation() {
        if !has_avx512() {
            eprintln!("no AVX-512F and FMA on this CPU: the kernels of eight lanes are not run");
            return;
        }
        let values = test_values(3 * 8 * 16, 11);
        let mut cases: Vec<[[f64; 8]; 3]> = values
            .chunks_exact(24)
            .map(|c| std::array::from_fn(|k| std::array::from_fn(|l| c[8 * k + l])))
            .collect();
        cases.push([
            [0.0, -0.0, f64::NAN, 1.0, f64::NAN, -3.0, f64::INFINITY, 0.0],
            [
                f64::NAN,
                2.0,
                0.5,
                -0.0,
                f64::NAN,
                f64::NEG_INFINITY,
                1e-310,
                -0.0,
            ],
            [-0.0, 0.0, 1.0, f64::NAN, 2.0, 3.0, -1e300, 0.0],
        ]);
        for [a, b, c] in cases {
            // SAFETY: the CPU has just been found to have both features.
            let wide = unsafe { operations(a, b, c) };
            for l in 0..8 {
                let (x, y, z) = (a[l], b[l], c[l]);
                let scalar = [
                    x + y,
                    x - y,
                    x * y,
                    x * 3.5,
                    -x,
                    x.mul_add(y, z),
                    y.max(x.abs()),
                    x / y,
                    x.sqrt(),
                ];
                for (k, s) in scalar.iter().enumerate() {
                    let w = wide[k][l];
                    // A NaN's payload is not an operation's result.
                    let same = w.to_bits() == s.to_bits() || (w.is_nan() && s.is_nan());
                    assert!(same, "operation {k}, lane {l}: {w} wide, {s} scalar");
                }
            }
        }
    }

    #[target_feature(enable = "avx512f,fma")]
    fn operations(a: [f64; 8], b: [f64; 8], c: [f64; 8]) -> [[f64; 8]; 9] {
        let (x, y, z) = (
            F64x8::from_lanes(a),
            F64x8::from_lanes(b),
            F64x8::from_lanes(c),
        );
        [
            (x + y).lanes(),
            (x - y).lanes(),
            (x * y).lanes(),
            (x * 3.5).lanes(),
            (-x).lanes(),
            x.mul_add(y, z).lanes(),
            x.abs_max(y).lanes(),
            x.divided_by(y).lanes(),
            x.sqrt().lanes(),
        ]
    }
}
