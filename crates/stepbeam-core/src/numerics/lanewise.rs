//! Arithmetic on a few independent problems at once, lane by lane: the
//! root finder's searches for several modes evaluate their determinants
//! together (docs/theory.md §2), through code written once for [`f64`]
//! and for [`Lanes`].
//!
//! Each operation is the scalar one in every lane, so a lane's result is
//! the scalar code's bit for bit; the compiler turns the loops over lanes
//! into vector instructions (AVX2 inside a function compiled for it).

use std::ops::{Add, Mul, Neg, Sub};

use nalgebra::Matrix4;

/// What the shared code needs of a number: the field operations, a scale
/// by a plain f64, and a plain f64 made one.
pub(crate) trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
    + Mul<f64, Output = Self>
{
    fn splat(x: f64) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn splat(x: f64) -> f64 {
        x
    }
}

/// N values in lanes, to and from plain arrays: what a sweep written for
/// any number of lanes reads and writes lane by lane.
pub(crate) trait InLanes<const N: usize>: Real {
    fn from_lanes(v: [f64; N]) -> Self;
    fn lanes(self) -> [f64; N];
    /// The lane-wise largest of |self| and `floor` (f64::max in each lane).
    fn abs_max(self, floor: Self) -> Self;
    /// self / other in each lane, correctly rounded.
    fn divided_by(self, other: Self) -> Self;
    /// √self in each lane, correctly rounded.
    fn sqrt(self) -> Self;
}

/// `N` independent values, one per lane.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Lanes<const N: usize>(pub [f64; N]);

impl<const N: usize> Lanes<N> {
    #[inline(always)]
    fn each(self, op: impl Fn(f64) -> f64) -> Lanes<N> {
        let mut out = self.0;
        for a in &mut out {
            *a = op(*a);
        }
        Lanes(out)
    }

    #[inline(always)]
    fn zip(self, other: Lanes<N>, op: impl Fn(f64, f64) -> f64) -> Lanes<N> {
        let mut out = self.0;
        for (a, b) in out.iter_mut().zip(other.0) {
            *a = op(*a, b);
        }
        Lanes(out)
    }

    /// self · b + c in each lane, rounded once ([`f64::mul_add`]): the
    /// tables' Horner step where the CPU fuses it.
    #[inline(always)]
    pub(crate) fn mul_add(self, b: Lanes<N>, c: Lanes<N>) -> Lanes<N> {
        let mut out = self.0;
        for (o, (b, c)) in out.iter_mut().zip(b.0.iter().zip(c.0)) {
            *o = o.mul_add(*b, c);
        }
        Lanes(out)
    }
}

impl<const N: usize> InLanes<N> for Lanes<N> {
    #[inline(always)]
    fn from_lanes(v: [f64; N]) -> Lanes<N> {
        Lanes(v)
    }

    #[inline(always)]
    fn lanes(self) -> [f64; N] {
        self.0
    }

    #[inline(always)]
    fn abs_max(self, floor: Lanes<N>) -> Lanes<N> {
        self.zip(floor, |v, m| m.max(v.abs()))
    }

    #[inline(always)]
    fn divided_by(self, other: Lanes<N>) -> Lanes<N> {
        self.zip(other, |a, b| a / b)
    }

    #[inline(always)]
    fn sqrt(self) -> Lanes<N> {
        self.each(f64::sqrt)
    }
}

impl<const N: usize> Add for Lanes<N> {
    type Output = Lanes<N>;
    #[inline(always)]
    fn add(self, other: Lanes<N>) -> Lanes<N> {
        self.zip(other, |a, b| a + b)
    }
}

impl<const N: usize> Sub for Lanes<N> {
    type Output = Lanes<N>;
    #[inline(always)]
    fn sub(self, other: Lanes<N>) -> Lanes<N> {
        self.zip(other, |a, b| a - b)
    }
}

impl<const N: usize> Mul for Lanes<N> {
    type Output = Lanes<N>;
    #[inline(always)]
    fn mul(self, other: Lanes<N>) -> Lanes<N> {
        self.zip(other, |a, b| a * b)
    }
}

impl<const N: usize> Mul<f64> for Lanes<N> {
    type Output = Lanes<N>;
    #[inline(always)]
    fn mul(self, x: f64) -> Lanes<N> {
        self.zip(Lanes([x; N]), |a, x| a * x)
    }
}

impl<const N: usize> Neg for Lanes<N> {
    type Output = Lanes<N>;
    #[inline(always)]
    fn neg(self) -> Lanes<N> {
        self.each(|a| -a)
    }
}

impl<const N: usize> Real for Lanes<N> {
    #[inline(always)]
    fn splat(x: f64) -> Lanes<N> {
        Lanes([x; N])
    }
}

/// The values' lanes as arrays. Loops, not `map`: the compiler leaves a
/// `map` out of line here, and the sweep around it unvectorised.
#[inline(always)]
pub(crate) fn in_arrays<const N: usize, const M: usize, V: InLanes<N>>(
    values: &[V; M],
) -> [[f64; N]; M] {
    let mut out = [[0.0; N]; M];
    for (o, v) in out.iter_mut().zip(values) {
        *o = v.lanes();
    }
    out
}

/// [`in_arrays`] back.
#[inline(always)]
pub(crate) fn in_vectors<const N: usize, const M: usize, V: InLanes<N>>(
    values: &[[f64; N]; M],
) -> [V; M] {
    let mut out = [V::splat(0.0); M];
    for (o, &v) in out.iter_mut().zip(values) {
        *o = V::from_lanes(v);
    }
    out
}

/// Lane `lane` of each of the values.
pub(crate) fn lane_of<const N: usize, const M: usize>(
    values: &[[f64; N]; M],
    lane: usize,
) -> [f64; M] {
    let mut out = [0.0; M];
    for (o, v) in out.iter_mut().zip(values) {
        *o = v[lane];
    }
    out
}

/// Lane `lane` of a 4×4 matrix in lanes (by rows).
pub(crate) fn lane_matrix<const N: usize>(t: &[[[f64; N]; 4]; 4], lane: usize) -> Matrix4<f64> {
    Matrix4::from_fn(|r, c| t[r][c][lane])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same expression in f64 and in lanes: each lane equal bit for bit.
    #[test]
    fn each_lane_is_the_scalar_result() {
        fn expression<T: Real>(a: T, b: T, c: T) -> T {
            -(a * b - c * 3.0) * (a + c) - b
        }
        let (a, b, c) = (
            [0.1, -2.5, 1e300, 7.0],
            [3.3, 0.7, 1e10, -0.0],
            [1e-7, 4.0, -2.0, 5.5],
        );
        let lanes = expression(Lanes(a), Lanes(b), Lanes(c));
        for l in 0..4 {
            assert_eq!(lanes.0[l].to_bits(), expression(a[l], b[l], c[l]).to_bits());
        }
        let floor = Lanes([0.5, 3.0, 0.0, f64::NAN]).abs_max(Lanes::splat(1.0));
        assert_eq!(floor.0, [1.0, 3.0, 1.0, 1.0]);
    }
}
