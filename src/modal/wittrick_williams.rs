//! The Wittrick–Williams count: how many natural frequencies lie below a trial ω.
//!
//! J(ω) = J₀(ω) + s{K(ω)}, where K is the dynamic stiffness of the joints,
//! s{K} its number of negative eigenvalues, and J₀ the number of natural
//! frequencies below ω of the members with their ends clamped (Wittrick &
//! Williams, 1971). Each segment is cut into equal pieces short enough that
//! J₀ = 0 for every piece up to `omega_max` (see
//! [`longest_piece_without_clamped_modes_m`]): the count is then exactly
//! s{K}.
//!
//! The count isolates each frequency; it does not locate it finely. Near a
//! frequency of a part of the beam (the beam clamped at a joint) a pivot of
//! the elimination is nearly singular, and for some uniform beams such a
//! frequency coincides with a natural one (pinned–free and pinned–clamped
//! share tan βL = tanh βL), where det K is rounding noise. The search refines
//! on the transfer sweep's boundary determinant instead.
//!
//! s{K} is read off a block LDLᵀ elimination of the block-tridiagonal K, one
//! 2×2 block [y, θ] per joint (Sylvester's law of inertia: the inertia of K is
//! the sum of the inertias of the Schur complements).

use nalgebra::Matrix2;

use super::field::FieldEquations;
use super::stiffness::{PieceStiffness, longest_piece_without_clamped_modes_m};
use crate::model::{Beam, BeamTheory, Supports};

/// The most pieces a beam may be cut into; more means a request beyond what
/// the program resolves (an absurd number of modes for the geometry).
pub const MAX_PIECES: usize = 200_000;

/// One segment's equations and how it is cut.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentPieces {
    pub equations: FieldEquations,
    pub x_start_m: f64,
    pub piece_length_m: f64,
    pub piece_count: usize,
}

/// The beam cut into pieces that are valid for every ω ≤ `omega_max`.
#[derive(Debug, Clone, PartialEq)]
pub struct Discretization {
    pub segments: Vec<SegmentPieces>,
    pub supports: Supports,
    pub omega_max: f64,
}

impl Discretization {
    /// `None` when the beam would need more than [`MAX_PIECES`] pieces.
    pub fn new(beam: &Beam, theory: BeamTheory, omega_max: f64) -> Option<Discretization> {
        let mut segments = Vec::with_capacity(beam.segments.len());
        let mut x = 0.0;
        let mut total = 0usize;
        for segment in &beam.segments {
            let equations = FieldEquations::new(&segment.section(), theory);
            let longest = longest_piece_without_clamped_modes_m(&equations, omega_max);
            // Strictly shorter than the longest admissible piece.
            let ratio = segment.length_m / longest;
            if !ratio.is_finite() || ratio > MAX_PIECES as f64 {
                return None;
            }
            let piece_count = ratio.floor() as usize + 1;
            total += piece_count;
            if total > MAX_PIECES {
                return None;
            }
            segments.push(SegmentPieces {
                equations,
                x_start_m: x,
                piece_length_m: segment.length_m / piece_count as f64,
                piece_count,
            });
            x += segment.length_m;
        }
        Some(Discretization {
            segments,
            supports: beam.supports,
            omega_max,
        })
    }

    pub fn piece_count(&self) -> usize {
        self.segments.iter().map(|s| s.piece_count).sum()
    }

    /// s{K(ω)}: for ω ≤ omega_max, the number of natural frequencies below ω.
    /// `None` when an intermediate Schur complement is singular to rounding
    /// (its inverse, and so the inertia of what follows, is undefined there):
    /// try a nearby ω.
    pub fn count_below(&self, omega: f64) -> Option<usize> {
        let mut stiffness = Vec::with_capacity(self.segments.len());
        for s in &self.segments {
            let t = s.equations.field_matrix(omega, s.piece_length_m);
            stiffness.push(PieceStiffness::from_field_matrix(&t)?);
        }
        let held_left = self.supports.left.holds_displacements();
        let held_right = self.supports.right.holds_displacements();

        let mut negatives = 0usize;
        let mut joint = 0usize;
        // The Schur complement at the current joint: its own stiffness less
        // what elimination of the joints to its left has taken.
        let mut schur = stiffness[0].aa;
        hold(&mut schur, held_left);
        for (si, (s, k)) in self.segments.iter().zip(&stiffness).enumerate() {
            for p in 0..s.piece_count {
                let next_aa = if p + 1 < s.piece_count {
                    Some(k.aa)
                } else {
                    stiffness.get(si + 1).map(|n| n.aa)
                };
                // The coupling between this joint and the next, less held rows and columns.
                let mut coupling = k.ab;
                if joint == 0 {
                    clear(&mut coupling, held_left, Axis::Rows);
                }
                if next_aa.is_none() {
                    clear(&mut coupling, held_right, Axis::Columns);
                }
                let (inverse, neg) = eliminate(&schur);
                let inverse = inverse?;
                negatives += neg;
                joint += 1;
                let mut next = k.bb;
                match next_aa {
                    Some(aa) => next += aa,
                    None => hold(&mut next, held_right),
                }
                schur = symmetrise(&(next - coupling.transpose() * inverse * coupling));
            }
        }
        let (_, neg) = eliminate(&schur);
        Some(negatives + neg)
    }
}

enum Axis {
    Rows,
    Columns,
}

fn clear(block: &mut Matrix2<f64>, held: [bool; 2], axis: Axis) {
    for (d, &is_held) in held.iter().enumerate() {
        if is_held {
            match axis {
                Axis::Rows => block.row_mut(d).fill(0.0),
                Axis::Columns => block.column_mut(d).fill(0.0),
            }
        }
    }
}

/// A held degree of freedom is removed: its row and column become those of
/// the identity, which adds a positive eigenvalue and changes no count.
fn hold(block: &mut Matrix2<f64>, held: [bool; 2]) {
    for (d, &is_held) in held.iter().enumerate() {
        if is_held {
            block.row_mut(d).fill(0.0);
            block.column_mut(d).fill(0.0);
            block[(d, d)] = 1.0;
        }
    }
}

fn symmetrise(m: &Matrix2<f64>) -> Matrix2<f64> {
    let off = 0.5 * (m[(0, 1)] + m[(1, 0)]);
    Matrix2::new(m[(0, 0)], off, off, m[(1, 1)])
}

/// Inverse (`None` when singular to rounding) and number of negative
/// eigenvalues of a symmetric 2×2 pivot.
fn eliminate(pivot: &Matrix2<f64>) -> (Option<Matrix2<f64>>, usize) {
    let (a, b, d) = (pivot[(0, 0)], pivot[(0, 1)], pivot[(1, 1)]);
    let det = a * d - b * b;
    let size = a.abs() * d.abs() + b * b;
    let negatives = if det < 0.0 {
        1
    } else if det > 0.0 && a + d < 0.0 {
        2
    } else if det == 0.0 && a + d < 0.0 {
        1
    } else {
        0
    };
    let inverse =
        (det.is_finite() && det.abs() > 1e-13 * size).then(|| Matrix2::new(d, -b, -b, a) / det);
    (inverse, negatives)
}
