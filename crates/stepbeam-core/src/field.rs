//! The field equations of one uniform segment and their closed-form solution,
//! the field matrix T(ω, x) (docs/theory.md §2).
//!
//! State z = [y, θ, M, Q]. Inside a segment z' = A(ω) z with
//!
//! ```text
//!        ⎡  0     1     0    1/kGA ⎤
//! A(ω) = ⎢  0     0   1/EI    0    ⎥
//!        ⎢  0   −ρIω²   0    −1    ⎥
//!        ⎣ −μω²   0     0     0    ⎦
//! ```
//!
//! A's characteristic polynomial is s⁴ + g²s² − a⁴ with g² = ρIω²/EI + μω²/kGA
//! and a⁴ = (μω²/EI)(1 − ρIω²/kGA), so A² has the two eigenvalues p₁ > p₂
//! (p₂ < 0 always; p₁ < 0 above the shear cut-off ω_c = √(kGA/ρI)). Writing e^{Ax} = C(A²) + A·S(A²) with
//! C(p) = cosh(√p x), S(p) = sinh(√p x)/√p and interpolating both on {p₁, p₂}:
//!
//! ```text
//! T(ω, x) = α₀ I + β₀ A + α₁ A² + β₁ A³
//! α₁ = (C(p₁) − C(p₂))/(p₁ − p₂),  α₀ = C(p₂) − p₂ α₁
//! β₁ = (S(p₁) − S(p₂))/(p₁ − p₂),  β₀ = S(p₂) − p₂ β₁
//! ```
//!
//! For p < 0 the same C and S are cos and sin/√−p, so the one formula holds
//! below and above the cut-off, and for Euler (1/kGA = ρI = 0) as well.

use nalgebra::{Matrix4, Vector4};

use crate::model::{BeamTheory, SectionProperties};

/// The constant coefficients of one segment's field equations under one theory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldEquations {
    /// 1/EI.
    pub bending_compliance: f64,
    /// 1/kGA; 0 for Euler.
    pub shear_compliance: f64,
    /// μ = ρA.
    pub mass_per_length: f64,
    /// ρI; 0 for Euler.
    pub rotary_inertia: f64,
}

impl FieldEquations {
    pub fn new(section: &SectionProperties, theory: BeamTheory) -> FieldEquations {
        let (shear_compliance, rotary_inertia) = match theory {
            BeamTheory::Timoshenko => {
                (1.0 / section.shear_stiffness_n, section.rotary_inertia_kg_m)
            }
            BeamTheory::Euler => (0.0, 0.0),
        };
        FieldEquations {
            bending_compliance: 1.0 / section.bending_stiffness_n_m2,
            shear_compliance,
            mass_per_length: section.mass_per_length_kg_per_m,
            rotary_inertia,
        }
    }

    pub fn bending_stiffness(&self) -> f64 {
        1.0 / self.bending_compliance
    }

    /// A(ω): z' = A z.
    pub fn system_matrix(&self, omega: f64) -> Matrix4<f64> {
        let w2 = omega * omega;
        Matrix4::new(
            0.0,
            1.0,
            0.0,
            self.shear_compliance,
            0.0,
            0.0,
            self.bending_compliance,
            0.0,
            0.0,
            -self.rotary_inertia * w2,
            0.0,
            -1.0,
            -self.mass_per_length * w2,
            0.0,
            0.0,
            0.0,
        )
    }

    /// ω_c = √(kGA/ρI), above which both wave pairs oscillate; `None` for Euler.
    pub fn cutoff_rad_per_s(&self) -> Option<f64> {
        (self.shear_compliance > 0.0 && self.rotary_inertia > 0.0)
            .then(|| (1.0 / (self.shear_compliance * self.rotary_inertia)).sqrt())
    }

    /// The eigenvalues of A(ω)² and what propagation needs of them.
    pub fn waves(&self, omega: f64) -> Waves {
        let w2 = omega * omega;
        let m = self.mass_per_length * w2;
        let r = self.rotary_inertia * w2;
        let b = self.bending_compliance;
        let fs = self.shear_compliance;
        // X² + g²X − a⁴ = 0 for X = s², the characteristic equation of A.
        let g2 = b * r + m * fs;
        let a4 = m * b * (1.0 - fs * r);
        // (g²/2)² + a⁴ written without the cancellation near the cut-off.
        let half_difference = 0.5 * (b * r - m * fs);
        let root = (half_difference * half_difference + m * b).sqrt();
        let p2 = -0.5 * g2 - root;
        let p1 = if root > 0.0 {
            a4 / (0.5 * g2 + root)
        } else {
            0.0
        };
        Waves {
            p1,
            p2,
            g2,
            a4,
            inverse_separation: if root > 0.0 {
                0.5 / root
            } else {
                f64::INFINITY
            },
        }
    }

    /// T(ω, x): z(x) = T z(0). Exact for any x; meant for x up to a few wavelengths.
    ///
    /// α₀I + β₀A + α₁A² + β₁A³ written out: with f = 1/kGA, b = 1/EI,
    /// r = ρIω², m = μω², A² and A³ are sparse and T has the checkerboard
    /// structure of the paper's Eq. 22.
    pub fn field_matrix(&self, omega: f64, x: f64) -> Matrix4<f64> {
        let w2 = omega * omega;
        let (f, b) = (self.shear_compliance, self.bending_compliance);
        let (r, m) = (self.rotary_inertia * w2, self.mass_per_length * w2);
        let Propagation {
            alpha0: a0,
            beta0: b0,
            alpha1: a1,
            beta1: b1,
        } = self.waves(omega).propagation(x);
        Matrix4::new(
            a0 - a1 * f * m,
            b0 - b1 * (f * m + b * r),
            a1 * b,
            b0 * f - b1 * (f * f * m + b),
            b1 * b * m,
            a0 - a1 * b * r,
            b0 * b - b1 * b * b * r,
            -a1 * b,
            a1 * m,
            -b0 * r + b1 * (m + r * r * b),
            a0 - a1 * r * b,
            -b0 + b1 * (m * f + r * b),
            -b0 * m + b1 * m * m * f,
            -a1 * m,
            -b1 * m * b,
            a0 - a1 * m * f,
        )
    }

    /// T(0, x) z, the static field matrix applied, written out: at ω = 0,
    /// A⁴ = 0 and T = I + Ax + A²x²/2 + A³x³/6, a cubic in x. The same as
    /// `field_matrix(0.0, x) * z`, in a tenth of the work.
    #[inline]
    pub fn carry_static(&self, x: f64, z: &Vector4<f64>) -> Vector4<f64> {
        let (f, b) = (self.shear_compliance, self.bending_compliance);
        let (y, theta, m, q) = (z[0], z[1], z[2], z[3]);
        let x2 = 0.5 * x * x;
        Vector4::new(
            y + x * theta + b * x2 * m + (f * x - b * x2 * x * (1.0 / 3.0)) * q,
            theta + b * x * m - b * x2 * q,
            m - x * q,
            q,
        )
    }

    /// [z, Az, A²z, A³z]: with it, T(ω, x) z = W·[α₀, β₀, α₁, β₁] costs 16
    /// multiplications once the four scalars are known.
    pub fn krylov_basis(&self, omega: f64, z: &Vector4<f64>) -> Matrix4<f64> {
        krylov_basis_of(&self.system_matrix(omega), z)
    }
}

/// [z, Az, A²z, A³z] for a system matrix A already formed (a caller that
/// takes many bases at one ω forms it once).
#[inline]
pub fn krylov_basis_of(a: &Matrix4<f64>, z: &Vector4<f64>) -> Matrix4<f64> {
    let az = a * z;
    let a2z = a * az;
    let a3z = a * a2z;
    Matrix4::from_columns(&[*z, az, a2z, a3z])
}

/// p₁ > p₂, the eigenvalues of A(ω)², and what propagation needs of them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waves {
    /// λ₁² below the cut-off (e^{±λ₁x} waves), −κ₁² above it.
    pub p1: f64,
    /// −λ₂² (e^{±iλ₂x} waves); always negative for ω > 0.
    pub p2: f64,
    pub g2: f64,
    pub a4: f64,
    /// 1/(p₁ − p₂); infinite at ω = 0.
    pub inverse_separation: f64,
}

/// Waves with their power series tabulated, for evaluating one mode at many
/// points (the series then costs one Horner sweep).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TabulatedWaves {
    pub waves: Waves,
    series: Series,
}

impl TabulatedWaves {
    pub fn new(waves: Waves) -> TabulatedWaves {
        TabulatedWaves {
            waves,
            series: series_coefficients(waves.g2, waves.a4),
        }
    }

    /// The same as [`Waves::propagation`].
    #[inline]
    pub fn propagation(&self, x: f64) -> Propagation {
        if self.waves.uses_series(x) {
            horner_fixed(&self.series, self.waves.series_terms(x), x)
        } else {
            self.waves.closed_form(x)
        }
    }
}

/// The power series of [α₀, β₀/x, α₁, β₁/x] in x², term k at index k.
type Series = [[f64; 4]; SERIES_TERMS + 1];

/// The four scalars of T(ω, x) = α₀ I + β₀ A + α₁ A² + β₁ A³.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Propagation {
    pub alpha0: f64,
    pub beta0: f64,
    pub alpha1: f64,
    pub beta1: f64,
}

impl Propagation {
    pub fn as_vector(&self) -> Vector4<f64> {
        Vector4::new(self.alpha0, self.beta0, self.alpha1, self.beta1)
    }
}

impl Waves {
    /// The largest |p| x² below which the power series is used: there the divided
    /// differences would cancel, and 10 terms of the series are exact to rounding.
    const SERIES_LIMIT: f64 = 1.0;

    pub fn propagation(&self, x: f64) -> Propagation {
        if self.uses_series(x) {
            horner_fixed(
                &series_coefficients(self.g2, self.a4),
                self.series_terms(x),
                x,
            )
        } else {
            self.closed_form(x)
        }
    }

    #[inline]
    fn uses_series(&self, x: f64) -> bool {
        -self.p2 * x * x <= Self::SERIES_LIMIT
    }

    /// How many terms of the series this x needs: the k-th is about uᵏ/(2k)!
    /// of the first, u = |p₂|x² ≤ 1.
    #[inline]
    fn series_terms(&self, x: f64) -> usize {
        let u = -self.p2 * x * x;
        if u <= 1e-2 {
            5
        } else if u <= 1e-1 {
            7
        } else {
            SERIES_TERMS
        }
    }

    /// The interpolation on {p₁, p₂} of the module notes.
    #[inline]
    fn closed_form(&self, x: f64) -> Propagation {
        let (c1, s1) = cosh_and_sinh_over_root(self.p1, x);
        let (c2, s2) = cosh_and_sinh_over_root(self.p2, x);
        let alpha1 = (c1 - c2) * self.inverse_separation;
        let beta1 = (s1 - s2) * self.inverse_separation;
        Propagation {
            alpha0: c2 - self.p2 * alpha1,
            beta0: s2 - self.p2 * beta1,
            alpha1,
            beta1,
        }
    }
}

/// Horner's rule on the first `terms` + 1 terms of a series, with the three
/// lengths [`Waves::series_terms`] gives as constants (so the loops unroll).
#[inline(always)]
fn horner_fixed(series: &Series, terms: usize, x: f64) -> Propagation {
    match terms {
        5 => horner::<6>(series, x),
        7 => horner::<8>(series, x),
        _ => horner::<{ SERIES_TERMS + 1 }>(series, x),
    }
}

/// Horner's rule on the first N terms of a series from [`series_coefficients`].
#[inline(always)]
fn horner<const N: usize>(series: &Series, x: f64) -> Propagation {
    let x2 = x * x;
    let mut sum = [0.0; 4];
    // N is a constant ≤ SERIES_TERMS + 1: the slice is checked away and the
    // loop unrolled.
    for term in series[..N].iter().rev() {
        for (s, c) in sum.iter_mut().zip(term) {
            *s = *s * x2 + c;
        }
    }
    Propagation {
        alpha0: sum[0],
        beta0: sum[1] * x,
        alpha1: sum[2],
        beta1: sum[3] * x,
    }
}

/// e^{Ax} = Σ Aⁿxⁿ/n! grouped as T = α₀I + β₀A + α₁A² + β₁A³ by
/// (A²)ᵏ = PₖA² + QₖI, which follows from A⁴ = −g²A² + a⁴I:
/// α₀ = Σ Qₖ x^{2k}/(2k)!, α₁ = Σ Pₖ x^{2k}/(2k)!, and β₀, β₁ the same with
/// x^{2k+1}/(2k+1)!. Used where |p₂|x² ≤ 1: there term k is about 1/(2k)! of
/// the first, so ten terms reach rounding.
fn series_coefficients(g2: f64, a4: f64) -> Series {
    let mut table = [[0.0; 4]; SERIES_TERMS + 1];
    let (mut pk, mut qk) = (0.0, 1.0);
    for (k, row) in table.iter_mut().enumerate() {
        if k > 0 {
            (pk, qk) = (-g2 * pk + qk, a4 * pk);
        }
        let (even, odd) = (INVERSE_FACTORIAL[2 * k], INVERSE_FACTORIAL[2 * k + 1]);
        *row = [qk * even, qk * odd, pk * even, pk * odd];
    }
    table
}

/// The highest power of x² in the series (enough for |p₂|x² = 1: 1/20! ≈ 4e-19).
const SERIES_TERMS: usize = 10;

/// 1/n! for n = 0..=2·SERIES_TERMS + 1.
const INVERSE_FACTORIAL: [f64; 2 * SERIES_TERMS + 2] = {
    let mut table = [1.0; 2 * SERIES_TERMS + 2];
    let mut n = 1;
    while n < table.len() {
        table[n] = table[n - 1] / n as f64;
        n += 1;
    }
    table
};

/// (cosh(√p x), sinh(√p x)/√p), which are (cos(√−p x), sin(√−p x)/√−p) for p < 0.
#[inline]
fn cosh_and_sinh_over_root(p: f64, x: f64) -> (f64, f64) {
    if p > 0.0 {
        let k = p.sqrt();
        let z = k * x;
        if z.abs() < 0.5 {
            (z.cosh(), z.sinh() / k)
        } else {
            let e = z.exp();
            let inv = 1.0 / e;
            (0.5 * (e + inv), 0.5 * (e - inv) / k)
        }
    } else if p < 0.0 {
        let k = (-p).sqrt();
        let (s, c) = (k * x).sin_cos();
        (c, s / k)
    } else {
        (1.0, x)
    }
}
