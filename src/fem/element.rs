//! The two-node Timoshenko beam element with interdependent interpolation
//! (cubic deflection, quadratic rotation): the exact static solution of a
//! uniform Timoshenko beam under end loads, so it is free of shear locking
//! and exact for such a beam (Reddy 1997). Euler–Bernoulli is its limit
//! EI/kGA → 0, which gives the Hermite cubic.
//!
//! With no distributed load, kGA(w″ − θ′) = 0 and EIθ″ + kGA(w′ − θ) = 0
//! give, for w = a₀ + a₁x + a₂x² + a₃x³, θ = w′ + 6(EI/kGA)a₃. The four
//! coefficients follow from the nodal values [w₁, θ₁, w₂, θ₂]; the stiffness
//! and consistent mass (rotary inertia included) are integrated exactly.

use nalgebra::{Matrix4, RowVector4};

use crate::modal::FieldEquations;
use crate::numerics::GaussLegendre;

/// One element: its shape functions and matrices, in [w₁, θ₁, w₂, θ₂].
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    pub length_m: f64,
    /// Maps nodal values to the coefficients a₀…a₃.
    coefficients: Matrix4<f64>,
    /// 6·EI/kGA (0 for Euler): the constant part of θ − w′.
    shear_term: f64,
    pub bending_stiffness_n_m2: f64,
    pub stiffness: Matrix4<f64>,
    pub mass: Matrix4<f64>,
}

impl Element {
    pub fn new(eq: &FieldEquations, length_m: f64) -> Element {
        let l = length_m;
        let ei = eq.bending_stiffness();
        // EI/kGA; the shear compliance is 0 for Euler.
        let s = ei * eq.shear_compliance;
        let nodal = Matrix4::new(
            1.0,
            0.0,
            0.0,
            0.0,
            0.0,
            1.0,
            0.0,
            6.0 * s,
            1.0,
            l,
            l * l,
            l * l * l,
            0.0,
            1.0,
            2.0 * l,
            3.0 * l * l + 6.0 * s,
        );
        // Invertible for every l > 0: det = l⁴(l² + 12 EI/kGA) (up to sign).
        let coefficients = nodal.try_inverse().unwrap_or_else(Matrix4::zeros);
        let mut element = Element {
            length_m,
            coefficients,
            shear_term: 6.0 * s,
            bending_stiffness_n_m2: ei,
            stiffness: Matrix4::zeros(),
            mass: Matrix4::zeros(),
        };
        // Degree ≤ 6 integrands: 4 Gauss points are exact.
        let rule = GaussLegendre::get(4);
        // w′ − θ = −6(EI/kGA)a₃ = s·g: the shear strain per unit s.
        let g = RowVector4::new(0.0, 0.0, 0.0, -6.0) * coefficients;
        let mut stiffness = Matrix4::zeros();
        let mut mass = Matrix4::zeros();
        for (x, w) in rule.on_interval(l) {
            let bending = element.curvature(x); // θ′ = w″
            stiffness += bending.transpose() * bending * (ei * w);
            let (nw, nt) = (element.deflection(x), element.rotation(x));
            mass += nw.transpose() * nw * (eq.mass_per_length * w)
                + nt.transpose() * nt * (eq.rotary_inertia * w);
        }
        // ∫kGA(w′ − θ)² = kGA·s²·l·gᵀg = EI·s·l·gᵀg (constant strain; 0 for Euler).
        stiffness += g.transpose() * g * (ei * s * l);
        element.stiffness = symmetric(&stiffness);
        element.mass = symmetric(&mass);
        element
    }

    /// N_w(x): w(x) = N_w · [w₁, θ₁, w₂, θ₂].
    pub fn deflection(&self, x: f64) -> RowVector4<f64> {
        RowVector4::new(1.0, x, x * x, x * x * x) * self.coefficients
    }

    /// N_θ(x), the section rotation.
    pub fn rotation(&self, x: f64) -> RowVector4<f64> {
        RowVector4::new(0.0, 1.0, 2.0 * x, 3.0 * x * x + self.shear_term) * self.coefficients
    }

    /// N_w′(x), the slope of the centreline.
    pub fn slope(&self, x: f64) -> RowVector4<f64> {
        RowVector4::new(0.0, 1.0, 2.0 * x, 3.0 * x * x) * self.coefficients
    }

    /// N_w″(x) = N_θ′(x).
    pub fn curvature(&self, x: f64) -> RowVector4<f64> {
        RowVector4::new(0.0, 0.0, 2.0, 6.0 * x) * self.coefficients
    }

    /// The bending moment M = EIθ′.
    pub fn moment(&self, x: f64) -> RowVector4<f64> {
        self.curvature(x) * self.bending_stiffness_n_m2
    }

    /// The shear force Q = kGA(w′ − θ) = −M′ = −6EI·a₃, constant in the
    /// element (the form that holds for Euler too, where kGA is infinite).
    pub fn shear(&self) -> RowVector4<f64> {
        RowVector4::new(0.0, 0.0, 0.0, -6.0 * self.bending_stiffness_n_m2) * self.coefficients
    }
}

fn symmetric(m: &Matrix4<f64>) -> Matrix4<f64> {
    (m + m.transpose()) * 0.5
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Beam, BeamTheory};

    /// The element's stiffness, integrated from its shape functions, is the
    /// closed form EI/((1+Φ)l³)·[[12, 6l, −12, 6l], [6l, (4+Φ)l², −6l,
    /// (2−Φ)l²], …], Φ = 12EI/(kGA l²) (Φ = 0: Euler), to 1e-12.
    #[test]
    fn stiffness_is_the_closed_form_of_the_interdependent_element() {
        let segment = Beam::paper_table1().segments[0];
        for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
            let eq = FieldEquations::new(&segment.section(), theory);
            let l = 0.3;
            let e = Element::new(&eq, l);
            let ei = eq.bending_stiffness();
            let phi = 12.0 * ei * eq.shear_compliance / (l * l);
            let k = ei / ((1.0 + phi) * l * l * l);
            let expected = Matrix4::new(
                12.0,
                6.0 * l,
                -12.0,
                6.0 * l,
                6.0 * l,
                (4.0 + phi) * l * l,
                -6.0 * l,
                (2.0 - phi) * l * l,
                -12.0,
                -6.0 * l,
                12.0,
                -6.0 * l,
                6.0 * l,
                (2.0 - phi) * l * l,
                -6.0 * l,
                (4.0 + phi) * l * l,
            ) * k;
            let error = (e.stiffness - expected).amax() / expected.amax();
            assert!(error < 1e-12, "{theory}: relative error {error:e}");
        }
    }

    /// The shape functions reproduce rigid motion exactly: w = a + b x,
    /// θ = b for nodal values (a, b, a + b l, b).
    #[test]
    fn shape_functions_carry_rigid_motion() {
        let segment = Beam::paper_table1().segments[2];
        let eq = FieldEquations::new(&segment.section(), BeamTheory::Timoshenko);
        let l = 0.4;
        let e = Element::new(&eq, l);
        let (a, b) = (0.003, -0.02);
        let nodal = nalgebra::Vector4::new(a, b, a + b * l, b);
        for x in [0.0, 0.1, 0.25, 0.4] {
            assert!(((e.deflection(x) * nodal)[0] - (a + b * x)).abs() < 1e-15);
            assert!(((e.rotation(x) * nodal)[0] - b).abs() < 1e-15);
        }
        // And no strain energy: K·d = 0.
        assert!((e.stiffness * nodal).amax() < 1e-9 * e.stiffness.amax() * nodal.amax());
    }
}
