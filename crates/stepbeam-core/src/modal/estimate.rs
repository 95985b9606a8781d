//! How many natural frequencies lie below ω, estimated from the waves alone
//! (Weyl's law): z(ω) = Σ L·k(ω)/π over the segments, k the wavenumbers that
//! propagate at ω. The n-th frequency of a uniform beam sits near z = n − ½
//! (clamped–free), z = n (pinned–pinned) or z = n + ½ (clamped–clamped);
//! the first 20 of every built-in beam lie within z = n − 2.1 (a heavy
//! muzzle brake) to n + 1.05 (intermediate supports). The search takes its
//! first trial frequencies from this and then counts exactly: a poor
//! estimate costs counts, never a mode.

use crate::field::FieldEquations;
use crate::model::{Beam, BeamTheory};

/// The segments' lengths and equations, as the estimate reads them.
pub(super) struct ModeCountEstimate {
    segments: Vec<(f64, FieldEquations)>,
}

impl ModeCountEstimate {
    pub(super) fn new(beam: &Beam, theory: BeamTheory) -> ModeCountEstimate {
        let segments = beam
            .segments
            .iter()
            .map(|s| (s.length_m, FieldEquations::new(&s.section(), theory)))
            .collect();
        ModeCountEstimate { segments }
    }

    /// z(ω): the wavelengths' halves that fit along the beam.
    pub(super) fn at(&self, omega: f64) -> f64 {
        self.at_and_slope(omega).0
    }

    /// z(ω) and its slope d ln z / d ln ω. Per segment, with u = ω²,
    /// b = 1/EI, f = 1/kGA: the wavenumbers are k² = q₂ = ½Gu + √(H²u² + Eu)
    /// and, above the cut-off, q₁ = Eu(fρI·u − 1)/q₂ (the roots of the
    /// characteristic equation, as [`FieldEquations::waves`] takes them),
    /// G = bρI + μf, H = ½(bρI − μf), E = μb; their derivatives in u by
    /// hand.
    fn at_and_slope(&self, omega: f64) -> (f64, f64) {
        let u = omega * omega;
        let (mut z, mut dz_du) = (0.0, 0.0);
        for (length_m, eq) in &self.segments {
            let b = eq.bending_compliance;
            let f = eq.shear_compliance;
            let g = b * eq.rotary_inertia + eq.mass_per_length * f;
            let h = 0.5 * (b * eq.rotary_inertia - eq.mass_per_length * f);
            let e = eq.mass_per_length * b;
            let root = (h * h * u * u + e * u).sqrt();
            let q2 = 0.5 * g * u + root;
            let dq2 = 0.5 * g + (2.0 * h * h * u + e) / (2.0 * root);
            let k2 = q2.sqrt();
            let (mut k, mut dk) = (k2, dq2 / (2.0 * k2));
            let shear_rotary = f * eq.rotary_inertia;
            let q1 = e * u * (shear_rotary * u - 1.0) / q2;
            if q1 > 0.0 {
                let dq1 = (e * (2.0 * shear_rotary * u - 1.0) - q1 * dq2) / q2;
                let k1 = q1.sqrt();
                k += k1;
                dk += dq1 / (2.0 * k1);
            }
            z += length_m * k;
            dz_du += length_m * dk;
        }
        let z = z / std::f64::consts::PI;
        let slope = 2.0 * u * dz_du / std::f64::consts::PI / z;
        (z, slope)
    }

    /// The ω where z(ω) ≈ `z` (to about a part in 10³: a trial needs no more),
    /// searched from `start` (rad/s), or `None` where none is found (a beam
    /// whose waves the estimate cannot read). z(ω) is increasing, nearly a
    /// power of ω (√ω below the cut-off, steeper with shear): Newton's
    /// method in log ω–log z, kept inside the bracket it has found, halving
    /// it (in log ω) where a step would leave it (the second wave's onset at
    /// the cut-off, where the slope jumps).
    pub(super) fn frequency_at(&self, z: f64, start: f64) -> Option<f64> {
        if !(z > 0.0 && z.is_finite() && start > 0.0 && start.is_finite()) {
            return None;
        }
        let (mut below, mut above) = (0.0_f64, f64::INFINITY);
        let mut omega = start;
        for _ in 0..40 {
            let (here, slope) = self.at_and_slope(omega);
            if !(here > 0.0 && here.is_finite()) {
                return None;
            }
            let residual = (here / z - 1.0).abs();
            if residual < 1e-3 {
                return Some(omega);
            }
            if here < z {
                below = below.max(omega);
            } else {
                above = above.min(omega);
            }
            let step = omega * (z / here).powf(1.0 / slope);
            let inside = step > below && step < above;
            // Newton's error is of the residual's square: from within 3 %
            // the step is within 10⁻³, unevaluated.
            if inside && residual < 0.03 {
                return Some(step);
            }
            omega = if inside {
                step
            } else if above.is_finite() && below > 0.0 {
                (below * above).sqrt()
            } else if above.is_finite() {
                0.5 * above
            } else {
                2.0 * below
            };
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Beam, BeamTheory};

    /// Euler's uniform cantilever: βₙL → (n − ½)π, so z at its n-th
    /// frequency, from the exact roots of cos βL cosh βL = −1, is within
    /// 0.1 of n − ½ (0.60 for n = 1, 1.49 for n = 2, then closer), and the
    /// inverse returns the frequency it is asked for.
    #[test]
    fn a_uniform_cantilever_s_frequencies_sit_at_half_wavelengths() {
        let mut beam = Beam::paper_table1();
        beam.segments.truncate(1);
        let estimate = ModeCountEstimate::new(&beam, BeamTheory::Euler);
        let section = beam.segments[0].section();
        let length = beam.segments[0].length_m;
        let scale = (section.bending_stiffness_n_m2 / section.mass_per_length_kg_per_m).sqrt()
            / (length * length);
        for (n, beta_l) in [
            1.875_104_068_711_961,
            4.694_091_132_974_175,
            7.854_757_438_237_613,
        ]
        .into_iter()
        .enumerate()
        {
            let omega = beta_l * beta_l * scale;
            let z = estimate.at(omega);
            assert!(
                (z - (n as f64 + 0.5)).abs() < 0.11,
                "mode {}: z = {z}",
                n + 1
            );
            let back = estimate.frequency_at(z, 1.0).expect("an estimate");
            assert!(
                (estimate.at(back) / z - 1.0).abs() < 1e-3,
                "{back} for {omega}"
            );
        }
    }

    /// Timoshenko's z grows faster than √ω (shear), and the inverse still
    /// finds the frequency it is asked for, below and above the cut-off,
    /// from far below and far above; the slope is z's own (a central
    /// difference).
    #[test]
    fn the_inverse_holds_with_shear() {
        let beam = Beam::paper_table1();
        let estimate = ModeCountEstimate::new(&beam, BeamTheory::Timoshenko);
        for z in [0.4, 3.0, 9.0, 40.0, 200.0] {
            for start in [1.0, 1e4, 1e7] {
                let omega = estimate.frequency_at(z, start).expect("an estimate");
                let (_, slope) = estimate.at_and_slope(omega);
                let h = 1e-5;
                let difference = (estimate.at(omega * (1.0 + h)).ln()
                    - estimate.at(omega * (1.0 - h)).ln())
                    / ((1.0 + h).ln() - (1.0 - h).ln());
                assert!(
                    (slope / difference - 1.0).abs() < 1e-6,
                    "{slope} {difference}"
                );
                assert!((estimate.at(omega) / z - 1.0).abs() < 1e-3, "z = {z}");
            }
        }
    }

    /// How good the estimate is where it is used: the n-th frequency of
    /// every built-in beam, both theories, the first 20, between z = n − 2.1
    /// (the heaviest muzzle brake lowers them; seen −2.08) and z = n + 1.05
    /// (intermediate supports raise them; seen +1.03). The search is exact
    /// whatever it is; this holds the claim its trials rest on.
    #[test]
    fn built_in_beams_frequencies_sit_within_two_modes_of_the_estimate() {
        use crate::scenario::{Draft, PRESETS};
        for preset in PRESETS {
            let scenario = Draft::preset(preset.name)
                .and_then(|d| d.validate())
                .expect("a built-in scenario");
            for theory in [BeamTheory::Timoshenko, BeamTheory::Euler] {
                let estimate = ModeCountEstimate::new(&scenario.beam, theory);
                let (omegas, _) =
                    super::super::natural_frequencies(&scenario.beam, theory, 20).expect("modes");
                for (i, &omega) in omegas.iter().enumerate() {
                    let offset = estimate.at(omega) - (i + 1) as f64;
                    assert!(
                        (-2.1..=1.05).contains(&offset),
                        "{} {theory:?} mode {}: z − n = {offset}",
                        preset.name,
                        i + 1
                    );
                }
            }
        }
    }
}
