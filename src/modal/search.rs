//! Finding the natural frequencies: Wittrick–Williams bisection to isolate
//! each one, then Brent's method on the boundary determinant of the
//! orthonormalised transfer sweep.
//!
//! The count makes the search exact in the sense that matters: mode i is the
//! i-th value of ω at which the count steps up, so no mode is skipped and none
//! is found twice, however close two frequencies are.

use super::ModalError;
use super::rigid::rigid_body_mode_count;
use super::transfer_sweep::boundary_determinant;
use super::wittrick_williams::Discretization;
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
        let disc = Discretization::new(beam, theory, omega_hi)
            .ok_or(ModalError::TooFine { requested: count })?;
        let top = count_near(&disc, omega_hi)?;
        if top.1 >= count {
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
        let evaluated = count_near(&disc, mid)?;
        known.insert(known.partition_point(|(w, _)| *w < evaluated.0), evaluated);
        if evaluated.1 >= count {
            hi_w = evaluated.0;
        } else {
            lo_w = evaluated.0;
        }
    }
    let disc =
        Discretization::new(beam, theory, hi_w).ok_or(ModalError::TooFine { requested: count })?;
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
        let evaluated = count_near(&disc, 0.5 * (lo_w + hi_w))?;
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

/// The count at ω, or at ω nudged by a few parts in 10¹² where the
/// elimination meets a singular pivot (a set of measure zero).
fn count_near(disc: &Discretization, omega: f64) -> Result<(f64, usize), ModalError> {
    let mut w = omega;
    for attempt in 0..8 {
        if let Some(c) = disc.count_below(w) {
            return Ok((w, c));
        }
        w = omega * (1.0 + 3e-12 * (attempt as f64 + 1.0));
    }
    Err(ModalError::NotResolved {
        mode: 0,
        reason: format!("the dynamic stiffness stays singular near ω = {omega} rad/s"),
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
