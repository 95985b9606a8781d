//! What a model of the beam gives the moving mass (docs/theory.md §3): its
//! own equations and its rows at the load. The modes implement it
//! (`modal_basis`), and the finite elements (`fem::transit`).

use super::load::Kinematics;

/// One of the rows a basis gives at the load.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Row {
    /// N_w: the deflection.
    Deflection,
    /// N_ψ: the path's slope (the rotation θ, or the centreline slope y′).
    PathSlope,
    /// N_w″: the centreline's curvature.
    Curvature,
}

/// The muzzle (x = L) at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MuzzleSample {
    pub deflection_m: f64,
    /// ∂y/∂x of the centreline.
    pub slope_rad: f64,
    /// ∂y/∂t.
    pub velocity_m_per_s: f64,
}

/// What the moving mass needs of a model of the beam: its own equations
/// M q̈ + C q̇ + K q = 0, and its rows at the load.
pub trait LoadBasis {
    /// The number of coordinates.
    fn dimension(&self) -> usize;
    fn length_m(&self) -> f64;
    /// Where the rows jump along the beam, increasing: the steps of a
    /// stepped beam, a mesh's nodes. They split the beam into regions
    /// 0 ..= len.
    fn discontinuities_m(&self) -> Vec<f64>;
    /// Evaluates the rows at s, in region `region` (a crossing's left or
    /// right limit), or with `None` in the region holding s.
    fn locate(&mut self, s_m: f64, region: Option<usize>, kinematics: Kinematics);
    /// row · x for the rows last located.
    fn dot(&self, row: Row, x: &[f64]) -> f64;
    /// x += c · row.
    fn scatter(&self, row: Row, c: f64, x: &mut [f64]);
    /// ‖N_w‖ in the M⁻¹ norm, or a bound on it.
    fn deflection_norm(&self) -> f64;
    /// out = −(K q + C v).
    fn internal_forces(&mut self, q: &[f64], v: &[f64], out: &mut [f64]);
    /// x ← M⁻¹ x.
    fn solve_mass(&mut self, x: &mut [f64]);
    /// x = M w_m + C w_c.
    fn effective_load(&mut self, c_m: f64, c_c: f64, w_m: &[f64], w_c: &[f64], x: &mut [f64]);
    /// x ← (K + c_m M + c_c C)⁻¹ x.
    fn solve_effective(&mut self, c_m: f64, c_c: f64, x: &mut [f64]);
    /// The highest natural frequency (rad/s), or a bound on it.
    fn highest_frequency_rad_s(&self) -> f64;
    /// ½q̇ᵀMq̇ + ½qᵀKq.
    fn energy(&mut self, q: &[f64], v: &[f64]) -> f64;
    fn muzzle(&self, q: &[f64], v: &[f64]) -> MuzzleSample;
}
