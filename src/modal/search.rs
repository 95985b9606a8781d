//! Finding the natural frequencies: Wittrick–Williams bisection to isolate
//! each one, then Brent's method on the scaled determinant of K(ω).
//!
//! The count makes the search exact in the sense that matters: mode i is the
//! i-th value of ω at which the count steps up, so no mode is skipped and none
//! is found twice, however close two frequencies are.

use super::ModalError;
use super::rigid::rigid_body_mode_count;
use super::wittrick_williams::{Discretization, Sweep};
use crate::model::{Beam, BeamTheory};
use crate::numerics::brent;

/// The first `count` natural frequencies (rad/s), lowest first, rigid-body
/// modes included as 0, and the discretization valid up to the highest.
pub fn natural_frequencies(
    beam: &Beam,
    theory: BeamTheory,
    count: usize,
) -> Result<(Vec<f64>, Discretization), ModalError> {
    let rigid = rigid_body_mode_count(beam.supports);
    let mut omega_hi = initial_upper_bound(beam, theory, count);
    // Grow the bracket until it holds `count` frequencies; the pieces are
    // re-cut for each trial so that the count is exact up to it.
    let (disc, top) = loop {
        let disc = Discretization::new(beam, theory, omega_hi)
            .ok_or(ModalError::TooFine { requested: count })?;
        let top = sweep_near(&disc, omega_hi)?;
        if top.1.count_below >= count {
            break (disc, top);
        }
        omega_hi *= 2.0;
        if !omega_hi.is_finite() {
            return Err(ModalError::NotResolved {
                mode: count,
                reason: "no upper bound on the frequencies was found".into(),
            });
        }
    };

    // Every evaluated (ω, sweep), sorted by ω; ω = 0 counts the rigid-body modes.
    let mut known: Vec<(f64, Sweep)> = vec![
        (
            0.0,
            Sweep {
                count_below: rigid,
                scaled_determinant: f64::NAN,
            },
        ),
        top,
    ];
    let mut frequencies = vec![0.0; rigid.min(count)];
    let mut mode = rigid + 1;
    while mode <= count {
        let (lo, hi) = bracket(&known, mode);
        let (lo_w, lo_s) = known[lo];
        let (hi_w, hi_s) = known[hi];
        let isolated = lo_s.count_below == mode - 1 && hi_s.count_below == mode;
        if isolated && lo_w > 0.0 {
            let f = |w: f64| {
                sweep_near(&disc, w)
                    .map(|s| s.1.scaled_determinant)
                    .unwrap_or(f64::NAN)
            };
            let root = brent(
                f,
                lo_w,
                hi_w,
                lo_s.scaled_determinant,
                hi_s.scaled_determinant,
                0.0,
                200,
            );
            match root {
                Some(w) if w.is_finite() => {
                    frequencies.push(w);
                    mode += 1;
                    continue;
                }
                // No clean sign change (a double root to rounding): bisect on.
                _ => {}
            }
        }
        if hi_w - lo_w <= 8.0 * f64::EPSILON * hi_w {
            // Several frequencies closer together than rounding can separate:
            // they are one multiple frequency.
            let w = 0.5 * (lo_w + hi_w);
            let multiplicity = hi_s.count_below.min(count) + 1 - mode;
            frequencies.extend(std::iter::repeat_n(w, multiplicity));
            mode += multiplicity;
            continue;
        }
        let mid = 0.5 * (lo_w + hi_w);
        let evaluated = sweep_near(&disc, mid)?;
        let at = known.partition_point(|(w, _)| *w < evaluated.0);
        known.insert(at, evaluated);
    }
    Ok((frequencies, disc))
}

/// Indices into `known` of the tightest bracket of mode `mode`:
/// lo = the largest ω with count ≤ mode − 1, hi = the smallest ω with count ≥ mode.
fn bracket(known: &[(f64, Sweep)], mode: usize) -> (usize, usize) {
    let hi = known
        .iter()
        .position(|(_, s)| s.count_below >= mode)
        .expect("the upper bound holds every mode sought");
    let lo = known[..hi]
        .iter()
        .rposition(|(_, s)| s.count_below < mode)
        .unwrap_or(0);
    (lo, hi)
}

/// A sweep at ω, or at ω nudged by a few parts in 10¹² where the elimination
/// meets a singular pivot (a set of measure zero).
fn sweep_near(disc: &Discretization, omega: f64) -> Result<(f64, Sweep), ModalError> {
    let mut w = omega;
    for attempt in 0..8 {
        if let Some(s) = disc.sweep(w) {
            return Ok((w, s));
        }
        w = omega * (1.0 + 3e-12 * (attempt as f64 + 1.0));
    }
    Err(ModalError::NotResolved {
        mode: 0,
        reason: format!("the dynamic stiffness stays singular near ω = {omega} rad/s"),
    })
}

/// A first guess above the `count`-th frequency, from the Euler frequency of a
/// uniform free–free beam with the stiffest section and the least mass
/// ((n + 1)π/L)² √(EI/μ); doubled by the caller as long as it is too low.
fn initial_upper_bound(beam: &Beam, _theory: BeamTheory, count: usize) -> f64 {
    let length = beam.length_m();
    let ratio = beam
        .segments
        .iter()
        .map(|s| {
            let p = s.section();
            p.bending_stiffness_n_m2 / p.mass_per_length_kg_per_m
        })
        .fold(0.0_f64, f64::max);
    let k = (count as f64 + 1.0) * std::f64::consts::PI / length;
    k * k * ratio.sqrt()
}
