//! Finding the natural frequencies: Wittrick–Williams bisection to isolate
//! each one, then Brent's method on the boundary determinant of the
//! orthonormalised transfer sweep.
//!
//! The count makes the search exact in the sense that matters: mode i is the
//! i-th value of ω at which the count steps up, so no mode is skipped and none
//! is found twice, however close two frequencies are.

use super::ModalError;
use super::pieces::Discretization;
use super::rigid::rigid_body_mode_count;
use super::transfer_sweep::boundary_determinant;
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
    let mut omega_hi = initial_upper_bound(beam, count);
    // Grow the bracket until it holds `count` frequencies; the pieces are
    // re-cut for each trial so that the count is exact up to it.
    let (disc, top) = loop {
        let disc = cut(beam, theory, omega_hi, count)?;
        let top = count_near(&disc, omega_hi, count)?;
        if top.1 >= count {
            break (disc, top);
        }
        omega_hi *= 2.0;
        if !omega_hi.is_finite() {
            return Err(ModalError::NoUpperBound {
                mode: count,
                frequency_hz: omega_hi / std::f64::consts::TAU,
            });
        }
    };

    // Every evaluated (ω, count below), sorted by ω; ω = 0 counts the
    // rigid-body modes (the eigenvalues ≤ 0).
    let mut known: Vec<(f64, usize)> = vec![(0.0, rigid), top];

    // The guess can be far above the highest frequency sought, and the
    // pieces are cut for it: narrow it to within 10 % by counting (cheap),
    // then cut the pieces again for the narrower bound.
    let (mut lo_w, mut hi_w) = (0.0, top.0);
    while hi_w > 1.1 * lo_w && hi_w - lo_w > 1e-9 * hi_w {
        let mid = if lo_w == 0.0 {
            0.5 * hi_w
        } else {
            (lo_w * hi_w).sqrt()
        };
        let evaluated = count_near(&disc, mid, count)?;
        known.insert(known.partition_point(|(w, _)| *w < evaluated.0), evaluated);
        if evaluated.1 >= count {
            hi_w = evaluated.0;
        } else {
            lo_w = evaluated.0;
        }
    }
    let disc = cut(beam, theory, hi_w, count)?;
    known.retain(|&(w, _)| w <= hi_w);
    let mut frequencies = vec![0.0; rigid.min(count)];
    let mut mode = rigid + 1;
    while mode <= count {
        let (lo, hi) = bracket(&known, mode);
        let (lo_w, lo_count) = known[lo];
        let (hi_w, hi_count) = known[hi];
        if lo_count == mode - 1 && hi_count == mode && lo_w > 0.0 {
            let f = |w: f64| boundary_determinant(&disc, w);
            if let Some(w) = brent(f, lo_w, hi_w, f(lo_w), f(hi_w), 0.0, 200)
                && w.is_finite()
            {
                frequencies.push(w);
                mode += 1;
                continue;
            }
            // No sign change: a count off by one within rounding of a root.
            // Bisect on; the bracket shrinks to the root either way.
        }
        if hi_w - lo_w <= 8.0 * f64::EPSILON * hi_w {
            // Frequencies closer together than rounding can separate are one
            // multiple frequency.
            let w = 0.5 * (lo_w + hi_w);
            let multiplicity = hi_count.min(count) + 1 - mode;
            frequencies.extend(std::iter::repeat_n(w, multiplicity));
            mode += multiplicity;
            continue;
        }
        let evaluated = count_near(&disc, 0.5 * (lo_w + hi_w), mode)?;
        let at = known.partition_point(|(w, _)| *w < evaluated.0);
        known.insert(at, evaluated);
    }
    Ok((frequencies, disc))
}

/// Indices into `known` of the tightest bracket of mode `mode`:
/// lo = the largest ω with count ≤ mode − 1, hi = the smallest ω with count ≥ mode.
fn bracket(known: &[(f64, usize)], mode: usize) -> (usize, usize) {
    let hi = known
        .iter()
        .position(|&(_, c)| c >= mode)
        .unwrap_or(known.len() - 1);
    let lo = known[..hi]
        .iter()
        .rposition(|&(_, c)| c < mode)
        .unwrap_or(0);
    (lo, hi)
}

/// The pieces valid up to `omega`, or why there would be too many.
fn cut(
    beam: &Beam,
    theory: BeamTheory,
    omega: f64,
    requested: usize,
) -> Result<Discretization, ModalError> {
    Discretization::new(beam, theory, omega).map_err(|e| ModalError::TooFine {
        requested,
        frequency_hz: omega / std::f64::consts::TAU,
        segment: e.segment + 1,
        segment_length_m: beam.segments[e.segment].length_m,
        pieces: e.pieces,
    })
}

/// The count at ω, or at ω nudged by a few parts in 10¹² to 10⁹ where a
/// part of the beam clamped at a joint is at a natural frequency to
/// rounding (a set of measure zero); `mode` names the mode sought.
fn count_near(disc: &Discretization, omega: f64, mode: usize) -> Result<(f64, usize), ModalError> {
    let mut w = omega;
    for attempt in 0..12 {
        if let Some(c) = disc.count_below(w) {
            return Ok((w, c));
        }
        // Alternating sides, growing: 3e-12, −6e-12, 1.2e-11, … 6e-9.
        let size = 3e-12 * 2f64.powi(attempt);
        let side = if attempt % 2 == 0 { 1.0 } else { -1.0 };
        w = omega * (1.0 + side * size);
    }
    Err(ModalError::NotResolved {
        mode,
        frequency_hz: omega / std::f64::consts::TAU,
        reason: "a part of the beam, clamped at a joint, stays at a natural frequency there to rounding, so the modes below cannot be counted; changing a length or diameter by a part in a million moves it away".into(),
    })
}

/// A first guess above the `count`-th frequency, from the Euler frequency of a
/// uniform free–free beam with the stiffest section and the least mass,
/// ((n + 1)π/L)² √(EI/μ); doubled by the caller as long as it is too low.
fn initial_upper_bound(beam: &Beam, count: usize) -> f64 {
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
