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
use crate::numerics::{InLanes, Lanes, Real, horner_four};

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
        self.field_matrix_from(omega * omega, &self.waves(omega).propagation(x))
    }

    /// T = α₀I + β₀A + α₁A² + β₁A³ at ω² = `w2`, from its four scalars.
    #[inline]
    fn field_matrix_from(&self, w2: f64, propagation: &Propagation) -> Matrix4<f64> {
        let &Propagation {
            alpha0,
            beta0,
            alpha1,
            beta1,
        } = propagation;
        let [
            t00,
            t01,
            t02,
            t03,
            t10,
            t11,
            t12,
            t13,
            t20,
            t21,
            t22,
            t23,
            t30,
            t31,
            t32,
            t33,
        ] = self.field_entries(w2, [alpha0, beta0, alpha1, beta1]);
        Matrix4::new(
            t00, t01, t02, t03, t10, t11, t12, t13, t20, t21, t22, t23, t30, t31, t32, t33,
        )
    }

    /// T's entries row by row, from ω² and [α₀, β₀, α₁, β₁]: in f64, or
    /// in lanes for several frequencies at once (the same operations).
    #[inline(always)]
    fn field_entries<T: Real>(&self, w2: T, [a0, b0, a1, b1]: [T; 4]) -> [T; 16] {
        let (f, b) = (self.shear_compliance, self.bending_compliance);
        let (r, m) = (w2 * self.rotary_inertia, w2 * self.mass_per_length);
        [
            a0 - a1 * f * m,
            b0 - b1 * (m * f + r * b),
            a1 * b,
            b0 * f - b1 * (m * (f * f) + T::splat(b)),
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
        ]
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

/// N waves' series side by side, for their [α₀, β₀, α₁, β₁] in lanes: lane
/// l is [`TabulatedWaves::propagation`] of the l-th, bit for bit.
#[derive(Debug, Clone, Copy)]
pub(crate) struct WavesInLanes<const N: usize> {
    waves: [Waves; N],
    /// Term j of every lane's series.
    series: [[Lanes<N>; 4]; SERIES_TERMS + 1],
}

impl<const N: usize> WavesInLanes<N> {
    #[inline(always)]
    pub(crate) fn new(waves: [&TabulatedWaves; N]) -> WavesInLanes<N> {
        WavesInLanes {
            waves: waves.map(|w| w.waves),
            series: std::array::from_fn(|j| {
                std::array::from_fn(|k| Lanes(waves.map(|w| w.series[j][k])))
            }),
        }
    }

    /// Lane l at `x[l]`; `None` unless every lane takes its series. A lane
    /// that needs fewer terms than another sweeps zeros first, which leave
    /// its sum at zero until its own last term (0·x² + c = c, exactly).
    #[inline(always)]
    pub(crate) fn propagation(&self, x: [f64; N]) -> Option<[Lanes<N>; 4]> {
        // u = |p₂|x² as `Waves::uses_series` and `series_terms` take it
        // (their thresholds), and which of the longer sweeps each lane
        // needs (1) or not (0).
        let mut u = [0.0; N];
        let (mut past_5, mut past_7) = ([0.0; N], [0.0; N]);
        for l in 0..N {
            u[l] = -self.waves[l].p2 * x[l] * x[l];
            past_5[l] = if u[l] <= Waves::FIVE_TERMS_UP_TO {
                0.0
            } else {
                1.0
            };
            past_7[l] = if u[l] <= Waves::SEVEN_TERMS_UP_TO {
                0.0
            } else {
                1.0
            };
        }
        if !u.iter().all(|&u| u <= Waves::SERIES_LIMIT) {
            return None;
        }
        let most = if past_7.contains(&1.0) {
            horner_length(SERIES_TERMS)
        } else if past_5.contains(&1.0) {
            horner_length(7)
        } else {
            horner_length(5)
        };
        let (past_5, past_7) = (Lanes(past_5), Lanes(past_7));
        let x2 = Lanes(x) * Lanes(x);
        let mut sum = [Lanes::splat(0.0); 4];
        for (j, term) in self.series[..most].iter().enumerate().rev() {
            let mask = if j >= horner_length(7) {
                Some(past_7)
            } else if j >= horner_length(5) {
                Some(past_5)
            } else {
                None
            };
            for (s, &c) in sum.iter_mut().zip(term) {
                *s = *s * x2 + mask.map_or(c, |m| c * m);
            }
        }
        let [a0, b0, a1, b1] = sum;
        let x = Lanes(x);
        Some([a0, b0 * x, a1, b1 * x])
    }
}

/// T(ω, h) at one length h for many ω: its four scalars as polynomials in
/// λ = ω², for the root finder, which takes a piece's field matrix at some
/// hundred frequencies and never at another length.
///
/// The series of `series_coefficients` at x = h, regrouped by powers of
/// λ: g² and a⁴ are polynomials in λ (of degree 1 and 2), so Pₖ and Qₖ are
/// of degree ≤ k, and each scalar is Σⱼ cⱼλʲ with cⱼ fixed by the segment
/// and h. Evaluating it is one Horner sweep, where the series at each ω
/// first builds its terms and, past |p₂|h² = 1, the closed form takes a
/// sine, a cosine and an exponential. It is written in λ̂ = λ/λ_max and in
/// units of h (g²h² and a⁴h⁴ are then numbers of the order of |p₂|h² and
/// its square), so nothing overflows or underflows on the way. The terms
/// are kept until the next is below 2⁻⁶⁰ of each scalar's first at λ_max,
/// (1.01 ω_max)², ω_max the frequency the pieces were cut for; above it the
/// closed form answers, so the polynomials are never evaluated where their
/// tail was not bounded.
#[derive(Debug, Clone, PartialEq)]
pub struct FieldAtLength {
    equations: FieldEquations,
    length_m: f64,
    /// λ_max, the largest ω² at which the polynomials are used, and 1/λ_max.
    omega2_limit: f64,
    inverse_limit: f64,
    /// [α₀, β₀, α₁, β₁]'s coefficients of λ̂ʲ at index j, j < `terms`.
    coefficients: [[f64; 4]; Self::MOST_TERMS + 1],
    terms: usize,
}

impl FieldAtLength {
    /// The most powers of x² kept: a piece cut for the count has |p₂|h²
    /// below about π² at the ω it was cut for, where 20 suffice.
    const MOST_TERMS: usize = 30;

    /// The polynomials of T(ω, `length_m`) for ω up to 1.01 `omega_max`.
    pub fn new(equations: &FieldEquations, length_m: f64, omega_max: f64) -> FieldAtLength {
        // The same operations either way (nothing is fused): the sums along
        // the coefficients four wide where the CPU has AVX2.
        #[cfg(target_arch = "x86_64")]
        if crate::numerics::has_avx2_fma() {
            // SAFETY: the CPU has just been found to have both features.
            return unsafe { Self::new_avx2(equations, length_m, omega_max) };
        }
        Self::new_with(equations, length_m, omega_max)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    fn new_avx2(equations: &FieldEquations, length_m: f64, omega_max: f64) -> FieldAtLength {
        Self::new_with(equations, length_m, omega_max)
    }

    #[inline(always)]
    fn new_with(equations: &FieldEquations, length_m: f64, omega_max: f64) -> FieldAtLength {
        let omega2_limit = (1.01 * omega_max).powi(2);
        let mut table = FieldAtLength {
            equations: *equations,
            length_m,
            omega2_limit: f64::NEG_INFINITY,
            inverse_limit: 0.0,
            coefficients: [[0.0; 4]; Self::MOST_TERMS + 1],
            terms: 0,
        };
        let usable = |v: f64| v.is_finite() && v > 0.0;
        if !(usable(omega2_limit) && usable(length_m)) {
            return table;
        }
        let eq = equations;
        let h2 = length_m * length_m;
        // g²h² = gλ̂ and a⁴h⁴ = a₁λ̂ − a₂λ̂², from `FieldEquations::waves`.
        let g = (eq.bending_compliance * eq.rotary_inertia
            + eq.mass_per_length * eq.shear_compliance)
            * omega2_limit
            * h2;
        let a1 = eq.mass_per_length * eq.bending_compliance * omega2_limit * h2 * h2;
        let a2 = a1 * eq.shear_compliance * eq.rotary_inertia * omega2_limit;
        // First the number of terms, from a bound on each term at every
        // λ̂ ≤ 1: Pₖ and Qₖ with every coefficient's size, by the same
        // recurrence with |g|, |a₁|, |a₂| (the triangle inequality, term by
        // term), at λ̂ = 1. Past its largest term the series falls faster
        // than a quarter a term, so the tail is below 4/3 of the first left
        // out. Each term is against its scalar's first: 1, h, h²/2, h³/6.
        let (mut p_bound, mut q_bound) = (0.0, 1.0);
        let a_bound = a1.abs() + a2.abs();
        let mut previous_size = f64::INFINITY;
        let mut terms = None;
        for k in 0..=Self::MOST_TERMS {
            if k > 0 {
                (p_bound, q_bound) = (q_bound + g.abs() * p_bound, a_bound * p_bound);
            }
            let (even, odd) = (INVERSE_FACTORIAL[2 * k], INVERSE_FACTORIAL[2 * k + 1]);
            let size = (q_bound * even)
                .max(2.0 * p_bound * even)
                .max(6.0 * p_bound * odd);
            if k >= 2 && size <= ROUNDING_BELOW && size <= 0.25 * previous_size {
                terms = Some(k + 1);
                break;
            }
            previous_size = size;
        }
        // Not converged within the terms kept (or not finite): the closed
        // form everywhere.
        let Some(terms) = terms else {
            return table;
        };
        // Then the coefficients of Pₖ and Qₖ (degrees k − 1 and k in λ̂),
        // each scalar's in a row of its own while they are summed.
        const N: usize = FieldAtLength::MOST_TERMS + 1;
        let (mut p, mut q) = ([0.0; N], [0.0; N]);
        q[0] = 1.0;
        let mut sums = [[0.0; N]; 4];
        for k in 0..terms {
            if k > 0 {
                // (Pₖ, Qₖ) = (Qₖ₋₁ − g²Pₖ₋₁, a⁴Pₖ₋₁) in place, from the
                // bottom up, with the two coefficients of Pₖ₋₁ below j kept.
                let (mut below, mut two_below) = (0.0, 0.0);
                for (p, q) in p[..=k].iter_mut().zip(&mut q[..=k]) {
                    let old = *p;
                    *p = *q - g * below;
                    *q = a1 * below - a2 * two_below;
                    (two_below, below) = (below, old);
                }
            }
            let (even, odd) = (INVERSE_FACTORIAL[2 * k], INVERSE_FACTORIAL[2 * k + 1]);
            let [alpha0, beta0, alpha1, beta1] = &mut sums;
            for (j, (&p, &q)) in p[..=k].iter().zip(&q[..=k]).enumerate() {
                alpha0[j] += q * even;
                beta0[j] += q * odd;
                alpha1[j] += p * even;
                beta1[j] += p * odd;
            }
        }
        // Back from units of h: α₀ ~ 1, β₀ ~ h, α₁ ~ h², β₁ ~ h³.
        let units = [1.0, length_m, h2, h2 * length_m];
        for (j, row) in table.coefficients[..terms].iter_mut().enumerate() {
            *row = std::array::from_fn(|lane| sums[lane][j] * units[lane]);
        }
        table.terms = terms;
        table.omega2_limit = omega2_limit;
        table.inverse_limit = 1.0 / omega2_limit;
        table
    }

    /// T(ω, h).
    #[inline]
    pub fn field_matrix(&self, omega: f64) -> Matrix4<f64> {
        let w2 = omega * omega;
        if !(w2 <= self.omega2_limit) {
            return self.equations.field_matrix(omega, self.length_m);
        }
        let sum = horner_four(&self.coefficients[..self.terms], w2 * self.inverse_limit);
        let propagation = Propagation {
            alpha0: sum[0],
            beta0: sum[1],
            alpha1: sum[2],
            beta1: sum[3],
        };
        self.equations.field_matrix_from(w2, &propagation)
    }

    /// T at N frequencies at once, its entries row by row, each lane
    /// `field_matrix`'s bit for bit where `multiply_add` does in each lane
    /// what [`horner_four`] does on this CPU; `None` unless every ω is
    /// within the table (then the caller takes them one by one).
    #[inline(always)]
    pub(crate) fn field_entries_at<const N: usize, V: InLanes<N>>(
        &self,
        omegas: &[f64; N],
        multiply_add: impl Fn(V, V, V) -> V,
    ) -> Option<[V; 16]> {
        let mut w2 = *omegas;
        for w in &mut w2 {
            *w = *w * *w;
        }
        if !w2.iter().all(|&v| v <= self.omega2_limit) {
            return None;
        }
        let mut x = w2;
        for v in &mut x {
            *v *= self.inverse_limit;
        }
        let x = V::from_lanes(x);
        let mut sum = [V::splat(0.0); 4];
        for term in self.coefficients[..self.terms].iter().rev() {
            for (s, &c) in sum.iter_mut().zip(term) {
                *s = multiply_add(*s, x, V::splat(c));
            }
        }
        Some(self.equations.field_entries(V::from_lanes(w2), sum))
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

    /// The largest |p| x² at which 5, and 7, terms of the series do.
    const FIVE_TERMS_UP_TO: f64 = 1e-2;
    const SEVEN_TERMS_UP_TO: f64 = 1e-1;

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
        if u <= Self::FIVE_TERMS_UP_TO {
            5
        } else if u <= Self::SEVEN_TERMS_UP_TO {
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
    match horner_length(terms) {
        6 => horner::<6>(series, x),
        8 => horner::<8>(series, x),
        _ => horner::<{ SERIES_TERMS + 1 }>(series, x),
    }
}

/// The coefficients `horner_fixed` sweeps for `terms` (the one place that
/// says so; the sweep in lanes reads it too).
fn horner_length(terms: usize) -> usize {
    match terms {
        5 => 6,
        7 => 8,
        _ => SERIES_TERMS + 1,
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

/// A term of [`FieldAtLength`]'s series below this part of the first is left out.
const ROUNDING_BELOW: f64 = 1.0 / (1u64 << 60) as f64;

/// 1/n! for n = 0..=2·`FieldAtLength::MOST_TERMS` + 1 (the series in x
/// reads the first 2·SERIES_TERMS + 2).
const INVERSE_FACTORIAL: [f64; 2 * FieldAtLength::MOST_TERMS + 2] = {
    let mut table = [1.0; 2 * FieldAtLength::MOST_TERMS + 2];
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Beam;

    /// Four modes' waves in lanes, each at its own x, against each one
    /// alone, bit for bit: x spread so that one call mixes the 5-, 7- and
    /// 10-term sweeps, on every segment of the paper's beam, both
    /// theories; and a lane past the series gives `None` (the caller then
    /// takes each alone).
    #[test]
    fn waves_in_lanes_are_each_wave_s_own_series() {
        let beam = Beam::paper_table1();
        let mut compared = 0;
        for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
            for segment in &beam.segments {
                let eq = FieldEquations::new(&segment.section(), theory);
                let waves: Vec<TabulatedWaves> = [200.0, 1900.0, 4700.0, 9000.0]
                    .map(|omega| TabulatedWaves::new(eq.waves(omega)))
                    .to_vec();
                let lanes = WavesInLanes::new([&waves[0], &waves[1], &waves[2], &waves[3]]);
                // The shortest wavelength's |p₂|x² = 1 at x_max.
                let x_max = 1.0 / (-waves[3].waves.p2).sqrt();
                for i in 0..=200 {
                    let x: [f64; 4] = std::array::from_fn(|l| {
                        x_max * ((i as f64 / 200.0 + 0.29 * l as f64) % 1.0)
                    });
                    let together = lanes.propagation(x).expect("every lane in its series");
                    for l in 0..4 {
                        let alone = waves[l].propagation(x[l]).as_vector();
                        for k in 0..4 {
                            assert_eq!(
                                together[k].0[l].to_bits(),
                                alone[k].to_bits(),
                                "x = {}",
                                x[l]
                            );
                        }
                        compared += 1;
                    }
                }
                assert!(lanes.propagation([0.0, 0.0, 0.0, 1.01 * x_max]).is_none());
            }
        }
        assert!(compared > 3000);
    }
}
