//! Finding the natural frequencies: Wittrick–Williams bisection to isolate
//! each one, then Brent's method on the boundary determinant (at the
//! bracket's ends from the counts' sweeps, inside it by compound matrices).
//!
//! The count makes the search exact in the sense that matters: mode i is the
//! i-th value of ω at which the count steps up, so no mode is skipped and none
//! is found twice, however close two frequencies are.

use super::compound::{
    DETERMINANTS_AT_ONCE, boundary_determinant, boundary_determinants, boundary_determinants_eight,
};
use super::estimate::ModeCountEstimate;
use super::pieces::Discretization;
use super::{MAX_MODES, ModalError};
use crate::model::{Beam, BeamTheory, rigid_body_mode_count};
use crate::numerics::{Brent, BrentStep, brent, has_avx512};

/// Two roots closer than this (relative) are one repeated root: the
/// determinant's own rounding moves a root of a repeated frequency (two
/// identical spans either side of a clamped support) by a few parts in
/// 10¹¹, and shapes taken apart at two such roots would be taken on one
/// span twice.
pub const REPEATED_ROOT_RELATIVE: f64 = 1e-9;

/// The first `count` natural frequencies (rad/s), lowest first, rigid-body
/// modes included as 0, and the discretization valid up to the highest.
///
/// A repeated frequency is given once per mode, every copy the same
/// value; where the `count`-th frequency is repeated, every copy is
/// given (the list is then longer than `count`), so that the shapes of a
/// repeated root can be chosen whole, the same whatever the count.
pub fn natural_frequencies(
    beam: &Beam,
    theory: BeamTheory,
    count: usize,
) -> Result<(Vec<f64>, Discretization), ModalError> {
    let rigid = rigid_body_mode_count(beam);
    let estimate = ModeCountEstimate::new(beam, theory);
    let mut omega_hi = first_trial(&estimate, beam, count);
    if count <= rigid {
        // Only rigid-body modes asked: they are 0, and nothing is counted.
        return Ok((vec![0.0; count], cut(beam, theory, omega_hi, count)?));
    }
    // Grow the bracket until it holds `count` frequencies; the pieces are
    // re-cut for each trial so that the count is exact up to it.
    let (disc, top) = loop {
        let disc = cut(beam, theory, omega_hi, count)?;
        let top = count_near(&disc, omega_hi, count)?;
        if top.1 >= count {
            break (disc, top);
        }
        omega_hi = next_trial_above(&estimate, omega_hi, count - top.1);
        if !omega_hi.is_finite() {
            return Err(ModalError::NoUpperBound {
                mode: count,
                frequency_hz: omega_hi / std::f64::consts::TAU,
            });
        }
    };

    // Every evaluated (ω, count below, boundary determinant), sorted by ω;
    // ω = 0 counts the rigid-body modes (the eigenvalues ≤ 0), and its
    // determinant is not needed (no bracket starts there).
    let mut known: Vec<Known> = vec![(0.0, rigid, f64::NAN), top];

    // The guess can be far above the highest frequency sought, and the
    // pieces are cut for it: narrow it to within 10 % by counting (cheap),
    // then cut the pieces again for the narrower bound. The first few
    // trials are taken where the estimate puts the count-th frequency,
    // then the bracket is halved (in log ω once lo is above 0), whatever
    // the estimate says.
    let (mut lo_w, mut hi_w, mut hi_count) = (0.0, top.0, top.1);
    let mut narrowings = 0;
    while hi_w > 1.1 * lo_w && hi_w - lo_w > 1e-9 * hi_w {
        narrowings += 1;
        let guided = (narrowings <= GUIDED_NARROWINGS)
            .then(|| just_above(&estimate, hi_w, hi_count, count))
            .filter(|&w| lo_w < w && w < hi_w);
        let mid = match guided {
            Some(w) => w,
            None if lo_w == 0.0 => 0.5 * hi_w,
            None => lo_w.sqrt() * hi_w.sqrt(),
        };
        // No progress (the bracket at the resolution of the numbers), or a
        // frequency so low its square underflows: the bracket is as narrow
        // as counting makes it.
        if mid <= lo_w || mid >= hi_w || mid < 1e-100 {
            break;
        }
        let evaluated = count_near(&disc, mid, count)?;
        insert_known(&mut known, evaluated);
        if evaluated.1 >= count {
            (hi_w, hi_count) = (evaluated.0, evaluated.1);
        } else {
            lo_w = evaluated.0;
        }
    }
    let mut disc = cut(beam, theory, hi_w, count)?;
    // Every evaluation from here on is on these pieces.
    disc.tabulate_fields();
    // The count at hi_w may have been taken a few parts in 10⁹ above it.
    known.retain(|&(w, _, _)| w <= hi_w * (1.0 + 1e-8));
    // The counts hold on the new pieces; the determinants, of the old
    // pieces, are not those the root finder will take: taken again there.
    for k in &mut known {
        k.2 = f64::NAN;
    }
    // The counts the loop below takes until its root finder is needed,
    // taken first, and the roots of all the brackets they make found side
    // by side: what the loop then finds ready, it takes.
    let presolved = presolve(&disc, &mut known, rigid + 1, count)?;
    let mut frequencies = vec![0.0; rigid.min(count)];
    let mut mode = rigid + 1;
    let mut bisections = 0;
    // Grows where the count-th frequency turns out to be repeated.
    let mut count = count;
    // Counting splits a repeated root into copies a rounding apart only
    // where spans vibrate apart (a clamped intermediate support between
    // them); elsewhere a repeated root is one count step of two, found whole.
    let apart = beam
        .intermediate_supports
        .iter()
        .any(|s| s.hold == crate::model::Hold::Clamped);
    loop {
        if mode > count {
            // Every copy of a repeated count-th frequency is wanted: is
            // there a frequency within rounding above the last?
            merge_repeated(&mut frequencies);
            if !apart {
                break;
            }
            let Some(&top) = frequencies.last().filter(|&&w| w > 0.0) else {
                break;
            };
            let above = top * (1.0 + 2.0 * REPEATED_ROOT_RELATIVE);
            let known_above = known
                .iter()
                .any(|&(w, c, _)| w >= above && c <= frequencies.len());
            if known_above {
                break;
            }
            if above > disc.omega_max {
                // The pieces were cut for just below: cut for above.
                disc = cut(beam, theory, above, count)?;
                disc.tabulate_fields();
                for k in &mut known {
                    k.2 = f64::NAN;
                }
            }
            let evaluated = count_near(&disc, above, mode)?;
            insert_known(&mut known, evaluated);
            if evaluated.1 <= frequencies.len() || evaluated.1 > MAX_MODES {
                break;
            }
            count = evaluated.1;
            continue;
        }
        bisections += 1;
        if bisections > bisection_limit(count) {
            return Err(ModalError::NotResolved {
                mode,
                frequency_hz: frequencies.last().copied().unwrap_or(0.0) / std::f64::consts::TAU,
                reason: "the count of frequencies below a trial one does not settle there".into(),
            });
        }
        let (lo, hi) = bracket(&known, mode);
        let (lo_w, lo_count, lo_det) = known[lo];
        let (hi_w, hi_count, hi_det) = known[hi];
        if isolates(known[lo], known[hi], mode) {
            let f = |w: f64| boundary_determinant(&disc, w);
            // The root is in (lo, hi]: a count is of the frequencies strictly
            // below. Where hi is itself a root it is the next mode's (this
            // one is below it), so it is not taken as this one. The ends'
            // determinants came with their counts.
            let ready = presolved
                .iter()
                .find(|p| p.mode == mode && p.lo_w == lo_w && p.hi_w == hi_w);
            let (f_hi, root) = match ready {
                Some(p) => (p.f_hi, p.root),
                None => {
                    let known_or = |det: f64, w: f64| if det.is_nan() { f(w) } else { det };
                    let (f_lo, f_hi) = (known_or(lo_det, lo_w), known_or(hi_det, hi_w));
                    let root = (f_hi != 0.0)
                        .then(|| brent(f, lo_w, hi_w, f_lo, f_hi, 0.0, 200))
                        .flatten();
                    (f_hi, root)
                }
            };
            if f_hi != 0.0
                && let Some(w) = root
                && w.is_finite()
            {
                frequencies.push(w);
                mode += 1;
                continue;
            }
            // No sign change: a count off by one within rounding of a root.
            // That happens where the part of the beam clamped at a joint has
            // a frequency within rounding of this one (a uniform cantilever's
            // high modes sit within e^{−βL} of the clamped–clamped ones), and
            // the count is noise in a band around it. Once bisection has
            // narrowed into such a band, the determinant, which has no such
            // noise, finds the root just outside it.
            if hi_w - lo_w <= 1e-9 * hi_w
                && let Some(w) = root_near(&f, lo_w, hi_w, frequencies.last().copied())
            {
                frequencies.push(w);
                mode += 1;
                continue;
            }
            // Else bisect on; the bracket shrinks to the root either way.
        }
        let Some(mid) = bisection_point(lo_w, hi_w) else {
            // Frequencies closer together than rounding can separate are one
            // multiple frequency.
            let w = 0.5 * (lo_w + hi_w);
            if hi_count < mode || lo_count >= mode {
                // No bracket: the counts around here contradict each other.
                return Err(ModalError::NotResolved {
                    mode,
                    frequency_hz: w / std::f64::consts::TAU,
                    reason:
                        "the counts of frequencies below nearby trial ones contradict each other"
                            .into(),
                });
            }
            // Every copy, also past `count`: a repeated root is taken whole.
            let multiplicity = hi_count + 1 - mode;
            frequencies.extend(std::iter::repeat_n(w, multiplicity));
            mode += multiplicity;
            continue;
        };
        let evaluated = count_near(&disc, mid, mode)?;
        if !(lo_w < evaluated.0 && evaluated.0 < hi_w) {
            // The count is undefined at the middle and the nudge left the
            // bracket: within rounding of a repeated root (a span clamped
            // at its support is at its own frequency there), which
            // counting can narrow no further. Where the bracket is that
            // narrow, it holds one repeated root, every copy of it.
            if hi_w - lo_w <= REPEATED_ROOT_RELATIVE * hi_w && lo_count + 1 == mode {
                frequencies.extend(std::iter::repeat_n(mid, hi_count - lo_count));
                mode = hi_count + 1;
                continue;
            }
            return Err(ModalError::NotResolved {
                mode,
                frequency_hz: mid / std::f64::consts::TAU,
                reason: "the count of frequencies below a trial one is undefined there".into(),
            });
        }
        insert_known(&mut known, evaluated);
    }
    Ok((frequencies, disc))
}

/// Each run of frequencies within [`REPEATED_ROOT_RELATIVE`] of its first
/// made one repeated root: every copy its mean.
fn merge_repeated(frequencies: &mut [f64]) {
    let mut start = 0;
    while start < frequencies.len() {
        let first = frequencies[start];
        let end = start
            + frequencies[start..]
                .iter()
                .take_while(|&&w| w - first <= REPEATED_ROOT_RELATIVE * w)
                .count();
        if end - start > 1 {
            let mean = frequencies[start..end].iter().sum::<f64>() / (end - start) as f64;
            frequencies[start..end].fill(mean);
        }
        start = end;
    }
}

/// A mode's bracket and what Brent's method found in it.
struct Presolved {
    mode: usize,
    lo_w: f64,
    hi_w: f64,
    /// The determinant at hi (0: hi is a root, the next mode's).
    f_hi: f64,
    root: Option<f64>,
}

/// What `natural_frequencies`' loop does up to its first call of the root
/// finder, for every mode from `first`: bisected by counting until its
/// bracket holds it alone (the same counts, in the same order, since the
/// root finder adds none), until a mode needs more than counting. Then
/// Brent's method in all those brackets side by side, their determinants
/// evaluated several frequencies at a time ([`determinants_into`]): each search
/// takes the iterates it would take alone, so the roots are the same, bit
/// for bit. What needs more (no sign change in a bracket, frequencies
/// closer than counting separates) the loop does as before.
fn presolve(
    disc: &Discretization,
    known: &mut Vec<Known>,
    first: usize,
    count: usize,
) -> Result<Vec<Presolved>, ModalError> {
    let mut brackets: Vec<(usize, Known, Known)> = Vec::new();
    let mut mode = first;
    let mut bisections = 0;
    // As many passes as the loop allows itself before it gives up.
    while mode <= count && bisections < bisection_limit(count) {
        bisections += 1;
        let (lo, hi) = bracket(known, mode);
        if isolates(known[lo], known[hi], mode) {
            brackets.push((mode, known[lo], known[hi]));
            mode += 1;
            continue;
        }
        let Some(mid) = bisection_point(known[lo].0, known[hi].0) else {
            break;
        };
        let evaluated = count_near(disc, mid, mode)?;
        if !(known[lo].0 < evaluated.0 && evaluated.0 < known[hi].0) {
            // Nudged out of the bracket: the loop decides what that is.
            break;
        }
        insert_known(known, evaluated);
    }
    // The ends' determinants the counts did not give (a mode's upper end
    // is often the next one's lower: once).
    let mut missing: Vec<f64> = brackets
        .iter()
        .flat_map(|(_, lo, hi)| [lo, hi])
        .filter(|k| k.2.is_nan())
        .map(|k| k.0)
        .collect();
    missing.sort_by(f64::total_cmp);
    missing.dedup();
    let mut values = Vec::with_capacity(missing.len());
    determinants_into(disc, &missing, &mut values);
    let end = |k: &Known| match missing.binary_search_by(|w| w.total_cmp(&k.0)) {
        Ok(i) if k.2.is_nan() => values[i],
        _ => k.2,
    };
    let mut searches: Vec<(Presolved, Option<Brent>)> = brackets
        .iter()
        .map(|(mode, lo, hi)| {
            let (f_lo, f_hi) = (end(lo), end(hi));
            let search = (f_hi != 0.0).then(|| Brent::new(lo.0, hi.0, f_lo, f_hi, 0.0, 200));
            let presolved = Presolved {
                mode: *mode,
                lo_w: lo.0,
                hi_w: hi.0,
                f_hi,
                root: None,
            };
            (presolved, search)
        })
        .collect();
    // Every running search's next frequency, evaluated together, round
    // after round (the buffers kept from one to the next).
    let (mut asked, mut omegas, mut values) = (Vec::new(), Vec::new(), Vec::new());
    loop {
        asked.clear();
        for (i, (presolved, search)) in searches.iter_mut().enumerate() {
            if let Some(s) = search {
                match s.step() {
                    BrentStep::Evaluate(w) => asked.push((i, w)),
                    BrentStep::Done(root) => {
                        presolved.root = root;
                        *search = None;
                    }
                }
            }
        }
        if asked.is_empty() {
            break;
        }
        omegas.clear();
        omegas.extend(asked.iter().map(|&(_, w)| w));
        determinants_into(disc, &omegas, &mut values);
        for (&(i, _), &value) in asked.iter().zip(&values) {
            if let Some(s) = &mut searches[i].1 {
                s.supply(value);
            }
        }
    }
    Ok(searches.into_iter().map(|(p, _)| p).collect())
}

/// The boundary determinant at each ω into `values`: eight at a time
/// where a call of eight costs about one of four ([`has_avx512`]),
/// else [`DETERMINANTS_AT_ONCE`] at a time; one left over alone (a call
/// padded with copies would cost more).
fn determinants_into(disc: &Discretization, omegas: &[f64], values: &mut Vec<f64>) {
    values.clear();
    let widest = if has_avx512() {
        8
    } else {
        DETERMINANTS_AT_ONCE
    };
    for chunk in omegas.chunks(widest) {
        let padded = |l: usize| chunk.get(l).copied().unwrap_or(chunk[0]);
        match chunk.len() {
            1 => values.push(boundary_determinant(disc, chunk[0])),
            n if n <= DETERMINANTS_AT_ONCE => {
                let batch: [f64; DETERMINANTS_AT_ONCE] = std::array::from_fn(padded);
                values.extend_from_slice(&boundary_determinants(disc, &batch)[..n]);
            }
            n => {
                let batch: [f64; 8] = std::array::from_fn(padded);
                values.extend_from_slice(&boundary_determinants_eight(disc, &batch)[..n]);
            }
        }
    }
}

/// A sign change of `f` just outside [lo, hi] (a bracket inside a band of
/// count noise), refined by Brent: the bracket widened by 1e-10 up to 1e-6
/// of itself on each side, never back to the previous mode.
fn root_near(f: &impl Fn(f64) -> f64, lo: f64, hi: f64, previous: Option<f64>) -> Option<f64> {
    let floor = previous.map_or(0.0, |p| p * (1.0 + 1e-12));
    let mut widening = 1e-10;
    while widening <= 1e-6 {
        let a = (lo * (1.0 - widening)).max(floor);
        let b = hi * (1.0 + widening);
        let (fa, fb) = (f(a), f(b));
        if fa.signum() != fb.signum()
            && let Some(w) = brent(f, a, b, fa, fb, 0.0, 200)
            && w.is_finite()
            && w > floor
        {
            return Some(w);
        }
        widening *= 10.0;
    }
    None
}

/// Whether the counts at `lo` and `hi` leave mode `mode` alone between
/// them, with lo above 0, where Brent's method can take it.
fn isolates(lo: Known, hi: Known, mode: usize) -> bool {
    lo.1 == mode - 1 && hi.1 == mode && lo.0 > 0.0
}

/// The midpoint of (lo, hi), or `None` where the two are as close as
/// rounding lets them be.
fn bisection_point(lo_w: f64, hi_w: f64) -> Option<f64> {
    let mid = 0.5 * (lo_w + hi_w);
    let unsplittable = hi_w - lo_w <= 8.0 * f64::EPSILON * hi_w || mid <= lo_w || mid >= hi_w;
    (!unsplittable).then_some(mid)
}

/// Each bisection halves a bracket: 64 per mode reach rounding from any
/// start; more means counts that do not settle.
fn bisection_limit(count: usize) -> usize {
    64 * count + 256
}

/// A count taken, in its place by ω.
fn insert_known(known: &mut Vec<Known>, evaluated: Known) {
    known.insert(
        known.partition_point(|(w, _, _)| *w < evaluated.0),
        evaluated,
    );
}

/// Indices into `known` of the tightest bracket of mode `mode`:
/// lo = the largest ω with count ≤ mode − 1, hi = the smallest ω with count ≥ mode.
fn bracket(known: &[Known], mode: usize) -> (usize, usize) {
    let hi = known
        .iter()
        .position(|&(_, c, _)| c >= mode)
        .unwrap_or(known.len() - 1);
    let lo = known[..hi]
        .iter()
        .rposition(|&(_, c, _)| c < mode)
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

/// (ω, the count below it, the boundary determinant there).
type Known = (f64, usize, f64);

/// The count at ω (and the determinant there), or at ω nudged by a few
/// parts in 10¹² to 10⁹ where a part of the beam clamped at a joint is at a
/// natural frequency to rounding (a set of measure zero); `mode` names the
/// mode sought.
fn count_near(disc: &Discretization, omega: f64, mode: usize) -> Result<Known, ModalError> {
    let mut w = omega;
    for attempt in 0..12 {
        if let Some((c, det)) = disc.count_and_determinant(w) {
            return Ok((w, c, det));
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

/// How many of the narrowing's trials the estimate places.
const GUIDED_NARROWINGS: usize = 3;

/// The first trial: where the estimate puts 1.3 modes more than `count`
/// (above the count-th frequency of every uniform beam, and of most
/// stepped ones), else the bound below. Off the estimate's whole, half and
/// quarter numbers: at those lie a uniform beam's natural frequencies
/// exactly (pinned–pinned at whole ones, clamped–clamped at halves), and
/// a bracket whose top is a root to rounding lost that root's neighbour (a
/// pinned–pinned beam of 1.45 µm gave its 37th frequency as its 36th), or
/// a part clamped at a joint could not be counted there.
fn first_trial(estimate: &ModeCountEstimate, beam: &Beam, count: usize) -> f64 {
    estimate
        .frequency_at(count as f64 + TRIAL_OFFSET, 1.0)
        .unwrap_or_else(|| initial_upper_bound(beam, count))
}

/// How far above a whole count of half-wavelengths the trials are put: no
/// multiple of a quarter (see [`first_trial`]).
const TRIAL_OFFSET: f64 = 1.3;

/// The next trial above `omega`, where `missing` more frequencies were
/// wanted: that many more half-wavelengths and 1.3 to spare (off the
/// estimate's quarter numbers, as [`first_trial`]) where that is at least
/// 10 % higher, else twice `omega` (the trials grow without bound).
fn next_trial_above(estimate: &ModeCountEstimate, omega: f64, missing: usize) -> f64 {
    let wanted = estimate.at(omega).round() + missing as f64 + TRIAL_OFFSET;
    match estimate.frequency_at(wanted, omega) {
        Some(w) if w > 1.1 * omega => w,
        _ => 2.0 * omega,
    }
}

/// A trial just above the `count`-th frequency, from a count `hi_count` ≥
/// `count` at `hi_w`: that point taken to sit halfway between two of the
/// estimate's modes, the count-th a quarter mode above its own place, and
/// no higher than 9 % below `hi_w` (a count below `count` there closes the
/// 10 % bracket at once).
fn just_above(estimate: &ModeCountEstimate, hi_w: f64, hi_count: usize, count: usize) -> f64 {
    let place = estimate.at(hi_w) - (hi_count - count) as f64 - 0.5;
    let guess = estimate
        .frequency_at(place + 0.25, hi_w)
        .unwrap_or(f64::INFINITY);
    guess.min(hi_w / 1.09)
}

/// A first guess above the `count`-th frequency, from the Euler frequency of a
/// uniform free–free beam with the stiffest section and the least mass,
/// ((n + 1)π/L)² √(EI/μ), where the estimate of the mode count finds none.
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
    // A factor that is no ratio of closed-form roots, so that the first
    // trial frequencies do not land on a uniform beam's natural ones.
    1.0371 * k * k * ratio.sqrt()
}
