//! Products of short vectors, written so that the compiler vectorises them.

/// a · b with four partial sums, so that the sum vectorises.
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    let len = a.len().min(b.len());
    let (a, b) = (&a[..len], &b[..len]);
    let mut partial = [0.0; 4];
    let (a4, a_rest) = a.split_at(len / 4 * 4);
    let (b4, b_rest) = b.split_at(len / 4 * 4);
    for (ca, cb) in a4.chunks_exact(4).zip(b4.chunks_exact(4)) {
        for k in 0..4 {
            partial[k] += ca[k] * cb[k];
        }
    }
    let rest: f64 = a_rest.iter().zip(b_rest).map(|(x, y)| x * y).sum();
    lanes_total(partial) + rest
}

/// Four partial sums added as [`dot`] adds them, lanes 0 and 2, 1 and 3,
/// then the pair: the one order every kernel that sums like `dot` uses, so
/// that its sums are `dot`'s to the bit.
#[inline(always)]
pub(crate) fn lanes_total(partial: [f64; 4]) -> f64 {
    (partial[0] + partial[2]) + (partial[1] + partial[3])
}

/// Whether this CPU has AVX2 and fused multiply-adds: the hot loops then
/// run a version compiled for them (four doubles a register, a
/// multiply-add one instruction), chosen at run time so that the program
/// still runs on a CPU without.
#[inline]
pub fn has_avx2_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Whether this CPU has AVX-512F and fused multiply-adds: the kernels
/// written for eight lanes then hold them in one register, and cost about
/// what four lanes cost in AVX2.
#[inline]
pub fn has_avx512() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx512f") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// `sum[j] += Σᵢ coefficients[i] · columns[i·p + j]`, p = sum.len(): a
/// matrix stored by columns times a vector, added. With AVX2 and fused
/// multiply-adds where the CPU has them.
pub fn add_columns(sum: &mut [f64], columns: &[f64], coefficients: &[f64]) {
    assert!(columns.len() >= sum.len() * coefficients.len());
    #[cfg(target_arch = "x86_64")]
    if has_avx2_fma() {
        // SAFETY: the CPU has just been found to have both features.
        unsafe { add_columns_fma(sum, columns, coefficients) };
        return;
    }
    add_columns_with(sum, columns, coefficients, |a, b, c| a * b + c);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn add_columns_fma(sum: &mut [f64], columns: &[f64], coefficients: &[f64]) {
    add_columns_with(sum, columns, coefficients, f64::mul_add);
}

/// Four columns at a time, so that each pass over `sum` does four
/// multiply-adds per load and store.
#[inline(always)]
fn add_columns_with(
    sum: &mut [f64],
    columns: &[f64],
    coefficients: &[f64],
    multiply_add: impl Fn(f64, f64, f64) -> f64,
) {
    let p = sum.len();
    let column = |i: usize| &columns[i * p..(i + 1) * p];
    let mut quads = coefficients.chunks_exact(4);
    let mut i = 0;
    for c in &mut quads {
        let (c0, c1, c2, c3) = (column(i), column(i + 1), column(i + 2), column(i + 3));
        for (s, ((&w0, &w1), (&w2, &w3))) in
            sum.iter_mut().zip(c0.iter().zip(c1).zip(c2.iter().zip(c3)))
        {
            let t = multiply_add(c[0], w0, *s);
            let t = multiply_add(c[1], w1, t);
            let t = multiply_add(c[2], w2, t);
            *s = multiply_add(c[3], w3, t);
        }
        i += 4;
    }
    for &c in quads.remainder() {
        for (s, &w) in sum.iter_mut().zip(column(i)) {
            *s = multiply_add(c, w, *s);
        }
        i += 1;
    }
}

/// The four polynomials Σⱼ cⱼ[lane] xʲ of `coefficients` (cⱼ at index j)
/// at one x, by Horner's rule: one multiply-add a term for all four, with
/// AVX2 and fused multiply-adds where the CPU has them.
#[inline]
pub fn horner_four(coefficients: &[[f64; 4]], x: f64) -> [f64; 4] {
    #[cfg(target_arch = "x86_64")]
    if has_avx2_fma() {
        // SAFETY: the CPU has just been found to have both features.
        return unsafe { horner_four_fma(coefficients, x) };
    }
    horner_four_with(coefficients, x, |a, b, c| a * b + c)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn horner_four_fma(coefficients: &[[f64; 4]], x: f64) -> [f64; 4] {
    horner_four_with(coefficients, x, f64::mul_add)
}

#[inline(always)]
fn horner_four_with(
    coefficients: &[[f64; 4]],
    x: f64,
    multiply_add: impl Fn(f64, f64, f64) -> f64,
) -> [f64; 4] {
    let mut sum = [0.0; 4];
    for term in coefficients.iter().rev() {
        for (s, &c) in sum.iter_mut().zip(term) {
            *s = multiply_add(*s, x, c);
        }
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each lane is its own polynomial: against Σ cⱼxʲ term by term, with
    /// every coefficient positive (no cancellation), 12 terms, x from 0 to 2.
    /// Tolerance 1e-15 relative.
    #[test]
    fn horner_four_evaluates_each_lane_s_polynomial() {
        let coefficients: Vec<[f64; 4]> = (0..12)
            .map(|j| std::array::from_fn(|lane| 1.0 / ((j + 1) * (lane + 2)) as f64))
            .collect();
        for step in 0..=20 {
            let x = 0.1 * step as f64;
            let values = horner_four(&coefficients, x);
            for (lane, value) in values.iter().enumerate() {
                let direct: f64 = coefficients
                    .iter()
                    .enumerate()
                    .map(|(j, c)| c[lane] * x.powi(j as i32))
                    .sum();
                assert!(
                    (value - direct).abs() <= 1e-15 * direct.abs(),
                    "lane {lane} at {x}: {value} against {direct}"
                );
            }
        }
        assert_eq!(horner_four(&[], 1.0), [0.0; 4]);
    }
}
